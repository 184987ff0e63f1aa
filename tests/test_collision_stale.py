"""is_valid's fast paths (recently colliding pairs, Bullet's persistent contact manifolds) never let an
earlier state decide a later one: random walks that mix colliding and free states, compared at every
step with a stateless all-pairs query (a fresh getClosestPoints of every pair Kautham checks)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from kauthpy.collision.pybullet_world import PybulletWorld
from kauthpy.model.problem import load_problem

from corpus import DEMOS, MODELS, ROOT, needs_corpus

BAR = ROOT / "problems" / "bar"


@pytest.fixture(scope="module")
def cache(tmp_path_factory) -> Path:
    """One convex-piece cache for the module."""
    return tmp_path_factory.mktemp("stale-cache")


def fresh_verdict(world: PybulletWorld, row) -> bool:
    """Stateless verdict: fresh queries of every robot-obstacle, robot-robot and checked self pair,
    on exact hulls (the copies of robots whose pieces were simplified)."""
    world.set_conf(row)
    world._sync_exact()
    p, cid = world._p, world._cid
    exact = world._exact_of

    def points(a, b, *links):
        return p.getClosestPoints(exact.get(a, a), exact.get(b, b), 0.0, *links, physicsClientId=cid)

    def limit(a, b, pt):
        return world._limit(a, b, pt[3], pt[4])

    holding = {(a.body, world._robots[a.robot].body): world._robots[a.robot].pyb(a.link)
               for a in world._attached.values() if a.body >= 0}
    for rob in world._robots:
        for other, (kind, _) in world._owner.items():
            if other == rob.body:
                continue
            skip = holding.get((other, rob.body))
            for pt in points(rob.body, other):
                if pt[8] <= limit(rob.body, other, pt) and not (skip is not None and pt[3] == skip):
                    return False
        links = rob.model.links
        for b in range(2, len(links)):
            for a in range(b - 1):
                if links[b].parent != a and any(pt[8] <= limit(rob.body, rob.body, pt)
                                                for pt in points(rob.body, rob.body, rob.pyb(a), rob.pyb(b))):
                    return False
    for att in world._attached.values():
        if att.body < 0:
            continue
        for other, (kind, _) in world._owner.items():
            if kind == "obstacle" and any(pt[8] <= limit(att.body, other, pt) for pt in points(att.body, other)):
                return False
    return not world._always


def control_walk(size: int, steps: int, seed: int) -> np.ndarray:
    """Control vectors in [0, 1]: jumps, small and large steps, one-coordinate moves, returns to old states."""
    rng = np.random.default_rng(seed)
    c = rng.random(size)
    out = [c]
    for _ in range(steps - 1):
        kind = rng.integers(5)
        if kind == 0:
            c = rng.random(size)
        elif kind == 1:
            c = c + rng.normal(0.0, 0.005, size)
        elif kind == 2:
            c = c + rng.normal(0.0, 0.05, size)
        elif kind == 3:                       # one coordinate only: motion along one joint's axis
            c = c.copy()
            k = rng.integers(size)
            c[k] = c[k] + rng.normal(0.0, 0.05) if rng.random() < 0.5 else rng.random()
        else:                                 # back to an earlier state (free after colliding, or not)
            c = out[rng.integers(len(out))]
        c = np.clip(c, 0.0, 1.0)
        out.append(c)
    return np.array(out)


def _compare(world: PybulletWorld, rows: np.ndarray) -> np.ndarray:
    """Assert is_valid == the fresh verdict at every step, then the batch calls on the same rows."""
    ref = []
    for i, row in enumerate(rows):
        got = world.is_valid(row)
        want = fresh_verdict(world, row)
        assert got == want, f"step {i}: is_valid {got}, fresh queries {want}"
        ref.append(want)
    ref = np.array(ref)
    assert np.array_equal(world.is_valid_batch(rows), ref)
    bad = np.flatnonzero(~ref)
    assert world.first_invalid(rows) == (bad[0] if bad.size else -1)
    return ref


def test_bar_fingers_through_the_glass_wall(cache):
    """The issue's case: fingers closed into glass1's wall, then open again, must be valid again."""
    problem = load_problem(BAR / "bar.xml")
    problem.set_robot_controls(ROOT / "controls" / "madar_left_hand_shelf_1.cntr")
    with PybulletWorld(problem, cache_dir=cache) as world:
        ok = problem.conf([1.0])
        bad = ok.copy()
        bad[16] = bad[17] = 0.005
        assert [world.is_valid(ok), world.is_valid(bad), world.is_valid(ok)] == [True, False, True]
        assert [fresh_verdict(world, r) for r in (ok, bad, ok)] == [True, False, True]


def bar_walk(grasp: np.ndarray, steps: int, seed: int) -> np.ndarray:
    """Rows near a grasp of glass1: finger-only moves (along their axis), small arm moves, returns."""
    rng = np.random.default_rng(seed)
    row = grasp.copy()
    out = [row]
    for _ in range(steps - 1):
        kind = rng.integers(4)
        row = row.copy()
        if kind <= 1:
            row[16] = row[17] = 0.05 * rng.random()
        elif kind == 2:
            row[9:15] = np.clip(row[9:15] + rng.normal(0.0, 0.004, 6), grasp[9:15] - 0.02, grasp[9:15] + 0.02)
        else:
            row = out[rng.integers(len(out))]
        out.append(row)
    return np.array(out)


@pytest.mark.parametrize("hot_pairs", [2, 0])
def test_bar_random_walk_of_arm_and_fingers(hot_pairs, cache):
    """Fingers opening and closing on glass1 (in and out of its wall) while the arm moves a little."""
    problem = load_problem(BAR / "bar.xml")
    problem.set_robot_controls(ROOT / "controls" / "madar_left_hand_shelf_1.cntr")
    rows = bar_walk(problem.conf([1.0]), 200, seed=3)
    with PybulletWorld(problem, cache_dir=cache) as world:
        world.hot_pairs = hot_pairs
        ref = _compare(world, rows)
    assert 0.1 < ref.mean() < 0.9, ref.mean()                # both kinds of state were visited


CORPUS_WALKS = [
    "UR5/ur5_table.xml",
    "coupledminicubes/OMPL_RRTStar_4minicubes-TwoObstacle.xml",
    "Cube-sPassage_R2/OMPL_RRTconnect_bigcube-s-passage_R2_0.05.xml",
    "chess/OMPL_RRTconnect_chess_ur3_gripper_2_simple.xml",
    "Tiago_warehouse/tiago_warehouse_counterABC.xml",
    "TX90_R6_mobileBase/OMPL_RRTConnect_Staubli_R6_mobileBase_two_columns.xml",
]


@needs_corpus
@pytest.mark.parametrize("hot_pairs", [2, 0])
@pytest.mark.parametrize("name", CORPUS_WALKS)
def test_corpus_random_walks(name, hot_pairs, cache):
    """On corpus problems, random walks through the control set with returns and one-axis moves."""
    problem = load_problem(DEMOS / name, models=(MODELS,))
    walk = control_walk(problem.robot_controls.size, 200, seed=11)
    rows = np.array([problem.conf(c) for c in walk])
    with PybulletWorld(problem, cache_dir=cache) as world:
        world.hot_pairs = hot_pairs
        ref = _compare(world, rows)
    assert 0.0 < ref.mean() < 1.0, ref.mean()


def _cp(a, b, la, lb, on_a, on_b, distance):
    """A getContactPoints tuple (the fields sort_points reads)."""
    return (0, a, b, la, lb, on_a, on_b, (0.0, 0.0, 1.0), distance)


def test_only_new_deep_points_on_obstacles_decide_alone():
    """A deep point on an obstacle pair decides when its obstacle-side position is new since the last
    pass; a repeated position (a possibly stale manifold point), an unknown last pass, or a pair of two
    moving bodies sends the pair to a fresh query instead."""
    from kauthpy.collision.contacts import TRUST, sort_points

    margin = {1: 0.001, 2: 0.0, 3: 0.001}
    concave = {2}
    deep = -0.001 - 10 * TRUST
    key = (1, 2, 0, -1, -0.001)
    pt = _cp(1, 2, 0, -1, (0.1, 0.0, 0.0), (0.1, 0.0, 0.01), deep)
    record: dict = {}
    pairs, found = sort_points([pt], margin, 0.0, concave, {}, record)
    assert found == key and record == {key: {(0.1, 0.0, 0.01)}}
    pairs, found = sort_points([pt], margin, 0.0, concave, record, {})      # the same point again
    assert found is None and key in pairs
    pairs, found = sort_points([pt], margin, 0.0, concave, None, {})        # last pass unknown
    assert found is None and key in pairs
    shallow = _cp(1, 2, 0, -1, (0.1, 0.0, 0.0), (0.2, 0.0, 0.0), -0.001 - TRUST / 2)
    pairs, found = sort_points([shallow], margin, 0.0, concave, {}, {})
    assert found is None and key in pairs
    robots = _cp(1, 3, 0, 0, (0.0, 0.0, 0.0), (0.0, 0.0, 0.1), deep - 0.001)  # two moving bodies
    pairs, found = sort_points([robots], margin, 0.0, concave, {}, {})
    assert found is None and (1, 3, 0, 0, -0.002) in pairs
