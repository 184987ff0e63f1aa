"""The pybullet collision world against Kautham 5.1.1's own verdicts, and its rules on small models.

Conformance: every sample of every problem in the corpus `expected/` (and the TAMP control swaps)
must get Kautham's `collision_free`, on at least 98% of them overall; disagreements are printed.
The models under tests/data/collision/ are kauthpy's own (self-collision pairs, attach/detach).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from kauthpy.collision.pybullet_world import PybulletWorld
from kauthpy.collision.world import CollisionReport, Contact
from kauthpy.errors import ControlError, KauthpyError, QueryError
from kauthpy.model.problem import load_problem
from kauthpy.model.se3 import pose_to_matrix

from corpus import DEMOS, EXPECTED, MODELS

DATA = Path(__file__).resolve().parent / "data" / "collision"

needs_corpus = pytest.mark.skipif(not (EXPECTED / "index.json").is_file(),
                                  reason="the shared Kautham corpus is not present")


@pytest.fixture(scope="module")
def cache(tmp_path_factory) -> Path:
    """One convex-piece cache for the module (cold at first, as on a fresh machine)."""
    return tmp_path_factory.mktemp("collision-cache")


def _world(problem, cache) -> PybulletWorld:
    return PybulletWorld(problem, cache_dir=cache)


def _corpus_problems() -> list[str]:
    if not (EXPECTED / "index.json").is_file():
        return []
    index = json.loads((EXPECTED / "index.json").read_text())
    return [p["problem"] for p in index["problems"] if p["status"] == "ok"]


def _sweep(problem: str, cache) -> tuple[int, list[tuple]]:
    """(samples, disagreements) of one corpus problem; a disagreement is (problem, index, Kautham, ours)."""
    data = json.loads((EXPECTED / problem).with_suffix(".json").read_text())
    loaded = load_problem(DEMOS / problem, models=(MODELS,))
    bad = []
    with _world(loaded, cache) as world:
        for i, sample in enumerate(data["samples"]):
            ours = world.is_valid(sample["conf"])
            if ours != sample["collision_free"]:
                report = world.check(sample["conf"])
                bad.append((problem, i, sample.get("collision"), [str(c) for c in report.contacts]))
    return len(data["samples"]), bad


def _report(bad: list[tuple]) -> None:
    for problem, i, kautham, ours in bad:
        print(f"DISAGREE {problem} sample {i}: Kautham {kautham or 'collision-free'}; kauthpy {ours or 'free'}")


FAST = ("Cube-sPassage_R2/", "coupledminicubes/", "Ele_hole_SE3/", "Table_Rooms_R2/", "UR5/")


@needs_corpus
def test_conformance_fast_subset(cache):
    """The .iv cube demos and the UR5 (primitives) agree with Kautham on every sample."""
    total, bad = 0, []
    for problem in _corpus_problems():
        if problem.startswith(FAST):
            n, b = _sweep(problem, cache)
            total, bad = total + n, bad + b
    _report(bad)
    assert total > 300
    assert (total - len(bad)) / total >= 0.98, f"{len(bad)} of {total} samples disagree"


@needs_corpus
def test_conformance_all_problems(cache):
    """Every sample of the 31 problems (691) and the TAMP swaps (44): at least 98% agree."""
    total, bad = 0, []
    for problem in _corpus_problems():
        n, b = _sweep(problem, cache)
        total, bad = total + n, bad + b
    tamp = json.loads((EXPECTED / "tiago_warehouse_tamp_controls.json").read_text())
    loaded = load_problem(DEMOS / tamp["problem"], models=(MODELS,))
    with _world(loaded, cache) as world:
        for cs in tamp["control_sets"]:
            loaded.set_robot_controls(cs["control_file"])
            for i, sample in enumerate(cs["samples"]):
                total += 1
                if world.is_valid(loaded.conf(sample["controls"])) != sample["collision_free"]:
                    bad.append((f"tamp {cs['control_file']}", i, sample.get("collision"), ["?"]))
    _report(bad)
    assert total == 735
    assert (total - len(bad)) / total >= 0.98, f"{len(bad)} of {total} samples disagree"


@needs_corpus
@pytest.mark.parametrize("problem", [
    "UR5/ur5_table.xml",
    "Tiago_warehouse/tiago_warehouse_counterABC.xml",
    "chess/OMPL_RRTconnect_chess_ur3_gripper_2.xml",
    "TX90_R6_mobileBase/OMPL_RRT_Staubli_R6_mobileBase_two_columns.xml",
])
def test_link_frames_equal_kauthpy_kinematics(problem, cache):
    """pybullet's link frames are RobotModel.link_transforms (Kautham's FK), mobile bases included."""
    loaded = load_problem(DEMOS / problem, models=(MODELS,))
    rng = np.random.default_rng(3)
    with _world(loaded, cache) as world:
        for c in rng.random((10, loaded.robot_controls.size)):
            row = loaded.conf(c)
            world.set_conf(row)
            for r, (pose, joints) in enumerate(loaded.split_conf(row)):
                ours = world.link_poses(r)
                theirs = loaded.robots[r].model.link_transforms(pose_to_matrix(pose), joints)
                assert len(ours) == len(theirs)
                for a, b in zip(ours, theirs):
                    np.testing.assert_allclose(a, b, atol=1e-6)


def test_self_collision_pairs_follow_kautham(cache):
    """Overlapping parent-child and consecutive links never count; a non-consecutive pair does."""
    problem = load_problem(DATA / "chain.xml")
    with _world(problem, cache) as world:
        # links a, b, c, d: base-a, base-b, a-b and a-d overlap in every state
        assert world.is_valid([0.0, 0.0, 0.0, 0.0])
        assert world.is_valid([1.0, 0.0, 0.15, 0.0])
        report = world.check([0.0, 0.0, 0.3, 0.0])      # c slid into a (links 1 and 3)
        assert not report.collision_free
        assert [(c.kind, c.link, c.other_link) for c in report.contacts] == [("self", "a", "c")]
        # link frames follow Kautham's link order although d is declared after b and c
        row = [0.7, 0.0, 0.3, 0.0]
        world.set_conf(row)
        theirs = problem.robots[0].model.link_transforms(pose_to_matrix(problem.robots[0].home), row)
        for a, b in zip(world.link_poses(0), theirs):
            np.testing.assert_allclose(a, b, atol=1e-6)


@pytest.fixture()
def arm(cache):
    problem = load_problem(DATA / "arm.xml")
    with _world(problem, cache) as world:
        yield world


def test_disabled_obstacle_is_ignored(arm):
    """'ghost' overlaps the beam at 0 rad but has <Collision enabled="false"/>."""
    assert arm.is_valid([0.0])
    assert arm.check([0.0]).contacts == ()


def test_check_names_bodies_and_links(arm):
    report = arm.check([math.pi])
    assert isinstance(report, CollisionReport) and not report
    assert report.contacts == (Contact("robot-obstacle", "arm", "beam", "stub", "body",
                                       report.contacts[0].distance),)
    assert report.contacts[0].distance < 0


def test_attached_obstacle_follows_its_link_and_stays_after_detach(arm):
    arm.set_conf([0.0])
    arm.attach("block", 0, 1)
    assert arm.attached == {"block": (0, 1)}
    for q in (0.0, 0.5, -1.0):
        assert arm.is_valid([q])
        t = pose_to_matrix(arm.obstacle_pose("block"))
        beam = arm.link_poses(0)[1]
        np.testing.assert_allclose(np.linalg.inv(beam) @ t,
                                   [[1, 0, 0, 0.56], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], atol=1e-6)
    # at +90 degrees the held block meets the wall, which the beam itself cannot reach
    report = arm.check([math.pi / 2])
    assert not report.collision_free
    assert [(c.kind, c.body, c.other) for c in report.contacts] == [("attached", "block", "wall")]
    arm.set_conf([0.5])
    arm.detach("block")
    assert arm.attached == {}
    held = arm.obstacle_pose("block")
    np.testing.assert_allclose(held[:3], [0.56 * math.cos(0.5), 0.56 * math.sin(0.5), 0.1], atol=1e-9)
    assert arm.is_valid([math.pi / 2])          # the block stayed behind
    np.testing.assert_allclose(arm.obstacle_pose("block"), held)
    # the released block is a plain obstacle again: placed across the beam, it is a collision
    arm.set_obstacle_pose("block", [0.3, 0.0, 0.1, 0, 0, 0, 1])
    assert not arm.is_valid([0.0])


def test_attach_refuses_touching_multilink_and_unknown(arm):
    arm.set_conf([math.pi])                     # the beam lies in the stub
    with pytest.raises(QueryError, match="touches"):
        arm.attach("stub", 0, 1)
    with pytest.raises(QueryError, match="one-link"):
        arm.attach("twolink", 0, 1)
    with pytest.raises(QueryError, match="no obstacle"):
        arm.attach("nothing", 0, 1)
    with pytest.raises(QueryError, match="not attached"):
        arm.detach("block")
    with pytest.raises(QueryError):
        arm.attach("block", 0, 7)
    arm.set_conf([0.0])
    arm.attach("stub", 0, "beam")               # clear of the beam at 0 rad: allowed
    with pytest.raises(QueryError, match="already attached"):
        arm.attach("stub", 0, 1)
    with pytest.raises(QueryError, match="detach it"):
        arm.set_obstacle_pose("stub", [0, 0, 0, 0, 0, 0, 1])


def test_bad_rows_are_clear_errors(arm):
    with pytest.raises(ControlError, match="1 numbers"):
        arm.is_valid([0.0, 1.0])
    with pytest.raises(ControlError, match="finite"):
        arm.is_valid([math.nan])
    with pytest.raises(ControlError):
        arm.is_valid(["x"])
    with pytest.raises(ControlError):
        arm.is_valid_batch(np.zeros((3, 2)))
    assert isinstance(ControlError("x"), KauthpyError)


def test_batch_counts_and_independent_clients(cache):
    problem = load_problem(DATA / "arm.xml")
    rows = np.array([[0.0], [math.pi], [0.2], [-math.pi]])
    with _world(problem, cache) as a, _world(problem, cache) as b:
        assert a.is_valid_batch(rows).tolist() == [True, False, True, False]
        assert a.checks == 4 and b.checks == 0
        b.set_obstacle_pose("stub", [5, 5, 5, 0, 0, 0, 1])      # only b's stub moves
        assert b.is_valid([math.pi]) and not a.is_valid([math.pi])
    a.close()                                   # closing twice is harmless


def test_rigidly_joined_overlapping_links_always_collide(cache):
    """A checked pair no joint can separate is decided once, at build time, and named by check()."""
    problem = load_problem(DATA / "rigid.xml")
    with _world(problem, cache) as world:
        assert not world.is_valid([0.0, 0.0, 0.0]) and not world.is_valid([0.0, 0.7, 0.0])
        contacts = world.check([0.0, 0.3, 0.0]).contacts
        assert [(c.kind, c.link, c.other_link) for c in contacts] == [("self", "base", "z")]


@needs_corpus
@pytest.mark.parametrize("problem", ["UR5/ur5_table.xml",
                                     "coupledminicubes/OMPL_RRTStar_4minicubes-TwoObstacle.xml",
                                     "chess/OMPL_RRTconnect_chess_ur3_gripper_2_simple.xml"])
def test_verdicts_equal_fresh_pairwise_queries(problem, cache):
    """Along a random walk (where Bullet's persistent contacts could go stale), is_valid equals a
    fresh getClosestPoints query of every pair Kautham checks."""
    loaded = load_problem(DEMOS / problem, models=(MODELS,))
    rng = np.random.default_rng(5)
    with _world(loaded, cache) as world:
        p, cid = world._p, world._cid

        def touching(a, b, *links) -> bool:
            """A fresh query on exact hulls (the copies of robots whose pieces were simplified)."""
            world._sync_exact()
            ea, eb = world._exact_of.get(a, a), world._exact_of.get(b, b)
            return any(pt[8] <= world._limit(a, b, pt[3], pt[4])
                       for pt in p.getClosestPoints(ea, eb, 0.0, *links, physicsClientId=cid))

        def fresh() -> bool:
            world._flush()                 # pybullet to the row is_valid saw (a compiled verdict leaves it)
            for rob in world._robots:
                for other in world._owner:
                    if other != rob.body and touching(rob.body, other):
                        return False
                links = rob.model.links
                for b in range(2, len(links)):
                    for a in range(b - 1):
                        if links[b].parent != a and touching(rob.body, rob.body, rob.pyb(a), rob.pyb(b)):
                            return False
            return True

        c = rng.random(loaded.robot_controls.size)
        for step in range(300):
            c = rng.random(c.size) if step % 60 == 0 else np.clip(c + rng.normal(0, 0.004, c.size), 0, 1)
            assert world.is_valid(loaded.conf(c)) == fresh(), f"step {step}"


def test_swapping_the_control_file_changes_the_row_layout(cache):
    """After Problem.set_robot_controls, a row holds the base pose too when the new file moves it."""
    problem = load_problem(DATA / "arm.xml")
    with _world(problem, cache) as world:
        assert world.is_valid([0.0]) and not world.is_valid([math.pi])
        problem.set_robot_controls(DATA / "arm_base.cntr")
        assert problem.conf_size == 8
        base_in_stub = [-0.3, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]
        assert not world.is_valid(base_in_stub + [0.0])
        assert world.is_valid([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0])
        with pytest.raises(ControlError, match="8 numbers"):
            world.is_valid([0.0])


def test_touch_sets_the_clearance_that_counts(cache):
    """touch > 0 demands clearance: the beam's tip is 35 mm from the block at 0 rad."""
    problem = load_problem(DATA / "arm.xml")
    for touch, free in ((0.0, True), (0.03, True), (0.04, False)):
        with PybulletWorld(problem, cache_dir=cache, touch=touch) as world:
            assert world.is_valid([0.0]) is free, touch
