"""Exact C-obstacle tables of translating robots (collision/cspace.py, PybulletWorld.slice_table):
the polytopes against an independent intersection test, the tables' verdicts against pybullet's on
corpus problems, when no table is given, and that the native planners use them."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import linprog

from kauthpy.collision import cspace
from kauthpy.collision.cspace import EPS, SliceTable, build_table, minkowski_halfspaces, slice_polytopes
from kauthpy.collision.pybullet_world import PybulletWorld
from kauthpy.model.problem import load_problem
from kauthpy.motion.native import ReducedSpace, reduce_problem
from kauthpy.motion.planner import solve
from kauthpy.motion.space import Layout
from kauthpy.motion.validate import validate_path
from kauthpy.planning import motion_problem, planner_params

from corpus import DEMOS, MODELS

corpus = pytest.mark.skipif(not DEMOS.is_dir(), reason="the shared Kautham corpus is not present")

SPASSAGE = "Cube-sPassage_R2/OMPL_RRTconnect_bigcube-s-passage_R2_0.05.xml"
ROOMS = "Table_Rooms_R2/OMPL_RRTconnect_table_rooms_R2_ab.xml"


def hulls_meet(a: np.ndarray, b: np.ndarray) -> bool:
    """Do the convex hulls of point sets a and b intersect?  (An LP, independent of qhull.)"""
    na, nb = len(a), len(b)
    # sum la_i a_i - sum lb_j b_j = 0, sum la = 1, sum lb = 1, la, lb >= 0
    A = np.zeros((5, na + nb))
    A[:3, :na], A[:3, na:] = a.T, -b.T
    A[3, :na], A[4, na:] = 1.0, 1.0
    res = linprog(np.zeros(na + nb), A_eq=A, b_eq=[0, 0, 0, 1, 1], bounds=(0, None), method="highs")
    return res.status == 0


def test_minkowski_halfspaces_are_the_translations_that_touch():
    rng = np.random.default_rng(4)
    box = np.array([[x, y, z] for x in (0, 0.2) for y in (0, 0.1) for z in (0, 0.05)], float)
    tri = np.array([[0.5, 0.5, 0.02], [0.7, 0.45, 0.03], [0.6, 0.7, 0.01]])
    eq = minkowski_halfspaces(tri, box)
    assert eq is not None and np.allclose(np.linalg.norm(eq[:, :3], axis=1), 1.0)
    agree = 0
    for d in rng.uniform([0.1, 0.1, -0.1], [0.9, 0.9, 0.1], (400, 3)):
        slack = (eq[:, :3] @ d + eq[:, 3]).max()
        if abs(slack) <= EPS:
            continue
        assert (slack <= 0) == hulls_meet(box + d, tri), d
        agree += 1
    assert agree > 350
    flat = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float)
    assert minkowski_halfspaces(flat, flat * 0.5) is None          # coplanar: no 3-D polytope


@pytest.mark.parametrize("M", [[[1.0], [1.0], [0.0]],
                               [[1.0, 0.0], [0.0, 1.0], [0.0, 0.0]],
                               [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.2, 0.3]]], ids=["1d", "2d", "3d"])
def test_a_slice_table_decides_like_the_polytopes_it_holds(M):
    """A slice (1-3 dimensions) through a box-triangle C-obstacle: grid answers equal the half-space test."""
    box = np.array([[x, y, z] for x in (0, 0.05) for y in (0, 0.05) for z in (0, 0.01)], float)
    tri = np.array([[0.3, 0.3, -0.1], [0.6, 0.35, 0.2], [0.4, 0.7, 0.05]])
    M = np.array(M)
    k = M.shape[1]
    lo, hi = np.zeros(k), np.ones(k)
    polys = slice_polytopes([box], tri[None], [], M, lo, hi)
    assert polys is not None and len(polys) == 1
    table = SliceTable(polys, lo, hi)
    assert table.mixed > 0
    eq = minkowski_halfspaces(tri, box)
    rng = np.random.default_rng(1)
    verdicts = set()
    for z in rng.random((3000, k)):
        slack = (eq[:, :3] @ (M @ z) + eq[:, 3]).max()
        got = table.free(z.tolist())
        if abs(slack) > EPS:
            assert got is bool(slack > 0), (z, slack)
            verdicts.add(got)
        else:
            assert got is None
    assert verdicts == {True, False}
    assert table.free([-0.5] * k) is None and table.free([1.5] * k) is None      # off the box
    assert build_table(polys, lo, hi) is not None
    # the same table on other coordinates: w = 2 z - 1
    on = table.on(tuple((0.5, i, 0.5) for i in range(k)))
    for z in rng.random((200, k)).tolist():
        assert on([2 * v - 1 for v in z]) == table.free(z)


@pytest.fixture
def sliced(loaded):
    """name -> (Problem, world, MotionProblem, Reduction, ReducedSpace) of a corpus problem."""
    def get(name):
        pr, world, mp = loaded(name)
        red = reduce_problem(mp, Layout(mp.robots))
        return pr, world, mp, red, ReducedSpace(red)
    return get


@corpus
@pytest.mark.parametrize("name", [SPASSAGE, ROOMS])
def test_table_verdicts_are_pybullets(name, sliced):
    """Random states and states along random edges: every verdict the table gives is pybullet's."""
    _, world, _, red, rsp = sliced(name)
    table = world.slice_table(red.base, red.matrix(), rsp.low, rsp.high)
    assert table is not None and table.polytopes > 0
    rng = np.random.default_rng(7)
    Z = rsp.low + (rsp.high - rsp.low) * rng.random((1500, red.dim))
    ends = rsp.low + (rsp.high - rsp.low) * rng.random((30, 2, red.dim))
    Z = np.concatenate([Z] + [a + (b - a) * np.linspace(0, 1, 50)[:, None] for a, b in ends])
    undecided, free = 0, 0
    for z in Z.tolist():
        got = table.free(z)
        truth = world.is_valid(red.conf_list(z))
        free += truth
        if got is None:
            undecided += 1
        else:
            assert got == truth, z
    assert undecided <= 0.01 * len(Z)
    assert 0.1 * len(Z) < free < 0.95 * len(Z)          # both verdicts are exercised


@corpus
def test_no_table_where_more_than_a_translation_varies_or_something_is_held(sliced):
    _, world, mp, red, rsp = sliced(SPASSAGE)
    M = red.matrix()
    assert world.slice_table(red.base, M, rsp.low, rsp.high) is not None
    turned = M.copy()
    turned[4, 0] = 0.1                                   # a quaternion number varies too
    assert world.slice_table(red.base, turned, rsp.low, rsp.high) is None
    assert world.slice_table(red.base, np.zeros((len(red.base), 4)), np.zeros(4), np.ones(4)) is None
    _, ur5, ur5_mp, ur5_red, ur5_rsp = sliced("UR5/ur5_table.xml")
    assert ur5.slice_table(ur5_red.base, ur5_red.matrix(), ur5_rsp.low, ur5_rsp.high) is None
    touching = PybulletWorld(world.problem, touch=0.01)
    try:
        assert touching.slice_table(red.base, M, rsp.low, rsp.high) is None
    finally:
        touching.close()


@corpus
def test_moving_an_obstacle_gives_a_new_table(sliced):
    pr, world, _, red, rsp = sliced(ROOMS)
    name = "bigbox"
    pose = world.obstacle_pose(name)
    try:
        before = world.slice_table(red.base, red.matrix(), rsp.low, rsp.high)
        moved = pose.copy()
        moved[0] += 20.0                                  # the scene is in centimetres
        world.set_obstacle_pose(name, moved)
        after = world.slice_table(red.base, red.matrix(), rsp.low, rsp.high)
        assert after is not None and after is not before
        rng = np.random.default_rng(3)
        differ = 0
        for z in (rsp.low + (rsp.high - rsp.low) * rng.random((800, red.dim))).tolist():
            got = after.free(z)
            if got is not None:
                assert got == world.is_valid(red.conf_list(z))
                differ += got != before.free(z)
        assert differ > 0
    finally:
        world.set_obstacle_pose(name, pose)


@corpus
def test_native_rrtconnect_on_a_table_finds_the_paths_of_the_collision_world(loaded):
    """The same seeds with and without the table: the same verdicts, so the same trees and paths."""
    pr, world, mp = loaded(SPASSAGE)
    params = planner_params(pr)
    bare = motion_problem(pr, world)
    bare.slice_table = None
    for seed in (1, 4):
        fast = solve(mp, pr.planner.name, params, seed=seed, resolution="kautham", time_limit=5.0)
        slow = solve(bare, pr.planner.name, params, seed=seed, resolution="kautham", time_limit=5.0)
        assert fast.stats["slice_table"] and not slow.stats["slice_table"]
        assert fast.solved and slow.solved
        assert np.array_equal(fast.raw_path, slow.raw_path)
        assert validate_path(mp, fast.raw_path, fast.edge_resolution) == []


@corpus
def test_python_planners_on_a_table_find_the_paths_of_the_collision_world(loaded):
    """LazyRRT (kauthpy's Python port) asks the checker, which asks the table first: same paths."""
    pr, world, mp = loaded(SPASSAGE)
    lazy = load_problem(DEMOS / "Cube-sPassage_R2/OMPL_LazyRRT_bigcube-s-passage_R2.xml", models=(MODELS,))
    params = planner_params(lazy)
    bare = motion_problem(pr, world)
    bare.slice_table = None
    calls = []
    counted = motion_problem(pr, world)
    counted.is_valid = lambda row: calls.append(1) or world.is_valid(row)
    fast = solve(counted, lazy.planner.name, params, seed=2, resolution="kautham", time_limit=5.0)
    slow = solve(bare, lazy.planner.name, params, seed=2, resolution="kautham", time_limit=5.0)
    assert fast.solved and slow.solved and fast.backend == "kauthpy"
    assert np.array_equal(fast.raw_path, slow.raw_path)
    assert len(calls) < 0.02 * fast.collision_checks       # the table decided nearly every state


@corpus
def test_robots_that_stay_put_are_c_obstacles_of_the_one_that_moves():
    """Four minicubes, the first moving in x and y, the other three where the init puts them."""
    pr = load_problem(DEMOS / "coupledminicubes/OMPL_RRTStar_4minicubes-TwoObstacle.xml", models=(MODELS,))
    world = PybulletWorld(pr)
    try:
        base = np.asarray(pr.conf(pr.init), float)
        base[:2] = 0.0
        M = np.zeros((len(base), 2))
        M[0, 0] = M[1, 1] = 1.0
        lo, hi = np.zeros(2), np.ones(2)
        table = world.slice_table(base, M, lo, hi)
        assert table is not None
        rng = np.random.default_rng(5)
        hits_robot, undecided = 0, 0
        for z in rng.random((2500, 2)).tolist():
            row = base.copy()
            row[:2] = z
            got = table.free(z)
            if got is None:
                undecided += 1
                continue
            assert got == world.is_valid(row), z
            if not got:
                hits_robot += any(c.kind == "robot-robot" for c in world.check(row).contacts)
        assert hits_robot > 0 and undecided < 25
    finally:
        world.close()


def test_no_table_when_laying_the_polytopes_on_the_grid_costs_too_much(monkeypatch):
    box = np.array([[x, y, z] for x in (0, 0.05) for y in (0, 0.05) for z in (0, 0.01)], float)
    tri = np.array([[0.3, 0.3, -0.1], [0.6, 0.35, 0.2], [0.4, 0.7, 0.05]])
    M = np.array([[1.0, 0.0], [0.0, 1.0], [0.0, 0.0]])
    polys = slice_polytopes([box], tri[None], [], M, np.zeros(2), np.ones(2))
    assert build_table(polys, np.zeros(2), np.ones(2)) is not None
    monkeypatch.setattr(cspace, "GRID_WORK", 100.0)
    assert build_table(polys, np.zeros(2), np.ones(2)) is None
