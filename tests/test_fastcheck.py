"""The compiled collision checker (kauthpy/collision/csrc/) against the pybullet world alone.

A row the compiled checker decides must get the pybullet world's verdict; the rows it leaves
undecided (within its band of touching) are pybullet's, so a world with it gives every verdict a
world without it gives.  Rows bisected onto the pybullet world's own free/colliding boundary are the
hardest there are; benchmarks/fastcheck_agreement.py runs the same comparison over the whole corpus.
"""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

import numpy as np
import pytest

from kauthpy.collision import fastcheck
from kauthpy.collision.pybullet_world import PybulletWorld
from kauthpy.model.problem import load_problem

from corpus import DEMOS, MODELS, needs_corpus

DATA = Path(__file__).resolve().parent / "data" / "collision"

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
from fastcheck_agreement import boundary_rows  # noqa: E402  (the benchmark's bisection, shared)

needs_compiled = pytest.mark.skipif(not fastcheck.available(), reason="built without a C compiler")


def test_the_extension_is_built_where_a_compiler_is():
    """An install with a C compiler must build the checker (setup.py marks it optional)."""
    if shutil.which("cc") or shutil.which("gcc"):
        assert fastcheck.available(), "a C compiler is here, but kauthpy/collision/_fastcheck was not built"


@pytest.fixture(scope="module")
def cache(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("fastcheck-cache")


def _pair(problem, cache):
    return PybulletWorld(problem, cache_dir=cache), PybulletWorld(problem, cache_dir=cache, compiled=False)


@pytest.fixture()
def arm(cache):
    """The toy arm problem, a world with the compiled checker and one on pybullet alone."""
    problem = load_problem(DATA / "arm.xml")
    fast, slow = _pair(problem, cache)
    with fast, slow:
        yield problem, fast, slow


def _rows(problem, world, n: int, seed: int = 0) -> list[list[float]]:
    """n random Conf rows and the rows on both sides of world's boundary along n // 4 segments."""
    rng = np.random.default_rng(seed)
    k = len(problem.robot_controls.names)
    out = [problem.conf(rng.random(k)) for _ in range(n)] + boundary_rows(problem, world, rng, n // 4)
    return [list(map(float, r)) for r in out]


def _agree(problem, cache, n: int) -> tuple[int, int]:
    """(rows, undecided) after asserting every decided row and every world verdict agree."""
    fast, slow = _pair(problem, cache)
    with fast, slow:
        assert fast._fast is not None
        rows = _rows(problem, slow, n)
        truth = [slow.is_valid(r) for r in rows]
        codes = [fast._fast.verdict(r) for r in rows]
        wrong = [(i, c, t) for i, (c, t) in enumerate(zip(codes, truth)) if c >= 0 and (c == 1) != t]
        assert not wrong, f"the compiled checker disagrees with pybullet on rows {wrong[:5]}"
        assert [fast.is_valid(r) for r in rows] == truth
        assert fast.undecided == sum(c < 0 for c in codes)
        assert 0 < sum(truth) < len(truth)               # both verdicts were exercised
        return len(rows), sum(c < 0 for c in codes)


@needs_compiled
def test_toy_arm_agrees_with_pybullet(cache):
    rows, undecided = _agree(load_problem(DATA / "arm.xml"), cache, 200)
    assert undecided < rows / 4


@needs_compiled
@needs_corpus
@pytest.mark.parametrize("name", ["UR5/ur5_table.xml",
                                  "TX90_R6_mobileBase/OMPL_RRTConnect_Staubli_R6_mobileBase_two_columns.xml",
                                  "chess/OMPL_RRTconnect_chess_ur3_gripper_2_simple.xml",
                                  "Table_Rooms_R2/OMPL_RRTconnect_table_rooms_R2_ab.xml",
                                  "coupledminicubes/OMPL_RRTStar_4minicubes-TwoObstacle.xml"])
def test_corpus_rows_agree_with_pybullet(name, cache):
    rows, undecided = _agree(load_problem(DEMOS / name, models=(MODELS,)), cache, 150)
    assert undecided < rows / 3                          # about the boundary rows, not the random ones


@needs_compiled
@needs_corpus
def test_a_clearance_counts_for_every_pair_in_both_checkers(cache):
    """touch > 0: the TX90's wrist links (link_4 and link_6) come within 1 cm of each other; pybullet's
    detection pass reports two robot links only within their 1 mm margins, so the world asks fresh
    queries of the moving pairs (_clear), and both checkers count the clearance for every pair."""
    problem = load_problem(DEMOS / "TX90_R6_mobileBase/OMPL_RRT_Staubli_R6_mobileBase_two_columns.xml",
                           models=(MODELS,))
    fast = PybulletWorld(problem, cache_dir=cache, touch=0.01)
    slow = PybulletWorld(problem, cache_dir=cache, touch=0.01, compiled=False)
    bare = PybulletWorld(problem, cache_dir=cache, compiled=False)
    with fast, slow, bare:
        rows = _rows(problem, slow, 150, seed=9)
        truth = [slow.is_valid(r) for r in rows]
        codes = [fast._fast.verdict(r) for r in rows]
        assert not [i for i, (c, t) in enumerate(zip(codes, truth)) if c >= 0 and (c == 1) != t]
        assert [fast.is_valid(r) for r in rows] == truth
        # some rows are free without a clearance and too close with one, by a self pair alone
        closer = [r for r, t in zip(rows, truth) if not t and bare.is_valid(r)]
        assert any(c.kind == "self" for r in closer for c in slow.check(r).contacts) or not closer
        assert closer


@needs_compiled
@needs_corpus
def test_forward_kinematics_equal_pybullet_links(cache):
    problem = load_problem(DEMOS / "TX90_R6_mobileBase/OMPL_RRT_Staubli_R6_mobileBase_two_columns.xml",
                           models=(MODELS,))
    with PybulletWorld(problem, cache_dir=cache) as world:
        rng = np.random.default_rng(3)
        for _ in range(20):
            row = list(map(float, problem.conf(rng.random(len(problem.robot_controls.names)))))
            world.is_valid(row)                          # a compiled verdict leaves pybullet behind ...
            mine = world._fast.link_frames(row, 0)
            for a, b in zip(world.link_poses(0), mine):  # ... and link_poses brings it to the row
                np.testing.assert_allclose(a, b, atol=1e-5)


@needs_compiled
def test_batches_equal_single_checks(arm):
    problem, fast, slow = arm
    rows = np.array(_rows(problem, slow, 120, seed=4))
    truth = np.array([slow.is_valid(r) for r in rows])
    assert (fast.is_valid_batch(rows) == truth).all()
    first = int(np.argmin(truth)) if not truth.all() else -1
    assert fast.first_invalid(rows) == first
    assert fast.first_invalid(rows[truth]) == -1
    before = fast.checks
    fast.first_invalid(rows)
    assert fast.checks - before == first + 1          # the rows after the first invalid one are not decided


@needs_compiled
def test_moved_obstacles_are_followed(arm):
    """A moved obstacle moves the compiled checker's triangles."""
    problem, fast, slow = arm
    rows = _rows(problem, slow, 80, seed=5)
    truth = [slow.is_valid(r) for r in rows]
    for world in (fast, slow):
        pose = list(world.obstacle_pose("wall"))
        pose[1] -= 0.26                               # into the beam's reach
        world.set_obstacle_pose("wall", pose)
    moved = [slow.is_valid(r) for r in rows]
    assert moved != truth                             # the wall now stops the beam
    assert [fast.is_valid(r) for r in rows] == moved


@needs_compiled
def test_held_obstacles_are_checked_by_the_compiled_checker(arm):
    """An attached obstacle rides on its link in the compiled checker too, and is let go on detach."""
    problem, fast, slow = arm
    rows = _rows(problem, slow, 120, seed=6)
    free = [slow.is_valid(r) for r in rows]
    for world in (fast, slow):
        world.set_conf([0.0])
        world.attach("block", 0, 1)
    held = [slow.is_valid(r) for r in rows]
    assert held != free                               # the held block meets the wall
    assert [fast.is_valid(r) for r in rows] == held
    assert fast._fast.stats()["calls"] == len(rows)   # each row went to the compiled checker first
    assert fast.undecided < len(rows) / 4
    for world in (fast, slow):
        world.set_conf([1.0])
        world.detach("block")                         # left where the beam put it
    assert [fast.is_valid(r) for r in rows] == [slow.is_valid(r) for r in rows]
    assert fast.check([1.0]).collision_free == slow.check([1.0]).collision_free


def test_without_the_extension_the_world_runs_on_pybullet(cache):
    problem = load_problem(DATA / "arm.xml")
    with PybulletWorld(problem, cache_dir=cache, compiled=False) as world:
        assert world._fast is None
        assert world.is_valid(problem.conf(problem.init)) in (True, False)


@needs_compiled
@needs_corpus
@pytest.mark.parametrize("name", ["UR5/ur5_table.xml", "Ele_hole_SE3/OMPL_RRT_ele_hole_SE3.xml",
                                  "TX90_R6_mobileBase/OMPL_RRT_Staubli_R6_mobileBase_two_columns.xml"])
def test_edges_handed_over_by_their_ends_equal_the_motion_checkers_rows(name, cache):
    """first_invalid_between (the compiled edge: rows, slerped quaternions, bounds and verdicts in C)
    answers what the motion checker's own rows (numpy interpolation, bounds, first_invalid) answer,
    edge by edge, and its rows are the motion checker's bit for bit."""
    from kauthpy.motion.space import CheckCounter, Layout, MotionChecker, OmplSpace, edge_resolution
    from kauthpy.planning import motion_problem
    problem = load_problem(DEMOS / name, models=(MODELS,))
    with PybulletWorld(problem, cache_dir=cache) as world:
        mp = motion_problem(problem, world)
        layout = Layout(mp.robots)
        lengths = OmplSpace(layout).apply_resolution(edge_resolution(layout, mode="default", range_value=0.02))
        fast = MotionChecker(layout, mp, lengths, CheckCounter())
        assert fast.between is not None
        plain = MotionChecker(layout, mp, lengths, CheckCounter())
        plain.between = None
        rng = np.random.default_rng(7)
        k = problem.robot_controls.size
        outcomes = set()
        for i in range(120):
            a = problem.conf(rng.random(k))
            c = np.clip(rng.random(k) * 0.2 - 0.1 + problem.robot_controls.check(rng.random(k)), 0, 1)
            b = problem.conf(c) if i % 2 else a + rng.normal(size=a.size) * (0.05 if i % 3 else 2.0)
            al, bl = a.tolist(), b.tolist()                                   # some leave the bounds
            nd = fast.segment_count(a, b)
            if 2 <= nd <= 300:
                ts = fast.fractions(nd)
                mine = np.array([world._fast.row_between(al, bl, t, *fast._bounds[3:]) for t in ts])
                assert np.array_equal(mine, layout.interp_array(a, b, ts), equal_nan=True)
            before = (fast.counter.calls, plain.counter.calls)
            got = fast.interior_valid(al, bl, nd)
            assert got == plain.interior_valid(al, bl, nd), i
            assert fast.counter.calls - before[0] == plain.counter.calls - before[1], i
            outcomes.add(got)
        assert outcomes == {True, False}
        with pytest.raises(ValueError):
            world._fast.between(al, bl[:-1], np.array([0.5]), *fast._bounds)
        assert len(layout.quat_idx) == (0 if name.startswith("UR5") else 1)


@needs_compiled
def test_pybullet_only_sets_the_compiled_checker_aside_for_the_block(cache):
    """The independent re-validation of a path asks pybullet alone; the checker is back after it."""
    problem = load_problem(DATA / "arm.xml")
    with PybulletWorld(problem, cache_dir=cache) as world:
        rows = _rows(problem, world, 40, seed=8)
        truth = [world.is_valid(r) for r in rows]
        calls = world._fast.stats()["calls"]
        with world.pybullet_only():
            assert [world.is_valid(r) for r in rows] == truth
        assert world._fast.stats()["calls"] == calls       # none of them went to the compiled checker
        assert [world.is_valid(r) for r in rows] == truth
        assert world._fast.stats()["calls"] == calls + len(rows)
