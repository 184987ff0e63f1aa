"""The motion layer's fast paths give exactly the answers of the plain ones.

* PybulletWorld.is_valid_batch / first_invalid (one detection pass over copies of the robots in a
  second pybullet client) against is_valid state by state, on thousands of corpus states (random and
  along edges, free and colliding), including the two-UR3 chess problem and the TX90 mobile base;
* ControlSet.conf_batch / within_bounds_batch against conf / within_bounds, bit for bit;
* UniformStream and StateSampler's block sampling against drawing from the Generator row by row;
* Layout.interp_array / in_bounds_rows against interp_lists / in_bounds_list, and RowStore.nearest
  against the argmin of its exact distances.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from kauthpy.collision.pybullet_world import PybulletWorld
from kauthpy.model.problem import load_problem
from kauthpy.motion.nearest import RowStore
from kauthpy.motion.samplers import MAX_TRIALS, ControlMap, StateSampler, UniformStream
from kauthpy.motion.space import CheckCounter, Layout, MotionChecker, bisection_order
from kauthpy.planning import motion_problem, robot_layouts

from corpus import DEMOS, MODELS, needs_corpus

DATA = Path(__file__).resolve().parent / "data" / "collision"


PROBLEMS = {  # problem -> states to compare
    "Cube-sPassage_R2/OMPL_RRTconnect_bigcube-s-passage_R2_0.05.xml": 3000,
    "Ele_hole_SE3/OMPL_RRTConnect_ele_hole_SE3.xml": 3000,
    "UR5/ur5_table.xml": 1500,
    "chess/OMPL_RRTconnect_chess_ur3_gripper_2_simple.xml": 1000,
    "TX90_R6_mobileBase/OMPL_RRTConnect_Staubli_R6_mobileBase_two_columns.xml": 1000,
}


def _states(problem, n: int, seed: int = 3) -> np.ndarray:
    """Half random control vectors, half states along straight control segments (edge-like runs)."""
    rng = np.random.default_rng(seed)
    rc = problem.robot_controls
    rows = [rc.conf(c) for c in rng.random((n // 2, rc.size))]
    while len(rows) < n:
        a, b = rng.random((2, rc.size))
        rows.extend(rc.conf(a + (b - a) * t) for t in np.linspace(0.0, 1.0, 25))
    return np.array(rows[:n])


@pytest.fixture(scope="module")
def cache(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("fastpath-cache")


@needs_corpus
@pytest.mark.parametrize("name", sorted(PROBLEMS))
def test_batch_verdicts_equal_single_state_verdicts(name, cache):
    problem = load_problem(DEMOS / name, models=(MODELS,))
    rows = _states(problem, PROBLEMS[name])
    with PybulletWorld(problem, cache_dir=cache) as single, PybulletWorld(problem, cache_dir=cache) as batch:
        batch.batch_slots = 8                      # the copies, whatever the default for this robot
        expected = np.array([single.is_valid(r) for r in rows])
        assert 0.05 < expected.mean() < 0.999 or "chess" in name, expected.mean()
        got = batch.is_valid_batch(rows)
        assert got.dtype == bool and np.array_equal(got, expected), np.flatnonzero(got != expected)[:10]
        perm = np.random.default_rng(1).permutation(len(rows))
        assert np.array_equal(batch.is_valid_batch(rows[perm]), expected[perm])
        # first_invalid on edge-sized runs, in order, against the first False of the single verdicts
        rng = np.random.default_rng(2)
        for _ in range(150):
            a = int(rng.integers(0, len(rows) - 30))
            m = int(rng.integers(1, 30))
            bad = np.flatnonzero(~expected[a:a + m])
            assert batch.first_invalid(rows[a:a + m]) == (int(bad[0]) if len(bad) else -1)
        # single checks still right after batch passes (the batch lives in its own client)
        assert [batch.is_valid(r) for r in rows[:200]] == expected[:200].tolist()


@needs_corpus
def test_planning_uses_the_batch_and_keeps_the_path(cache):
    """The same seed gives the same path whether edges are decided by copies or row by row."""
    from kauthpy.motion.planner import solve
    from kauthpy.planning import planner_params

    name = "Cube-sPassage_R2/OMPL_RRTconnect_bigcube-s-passage_R2_0.05.xml"
    problem = load_problem(DEMOS / name, models=(MODELS,))
    paths = []
    for slots in (8, 1):
        with PybulletWorld(problem, cache_dir=cache) as world:
            world.batch_slots = slots
            mp = motion_problem(problem, world)
            r = solve(mp, problem.planner.name, planner_params(problem), seed=5, resolution="default",
                      time_limit=30.0)
            assert r.solved
            paths.append((r.raw_path, r.path, r.collision_checks))
    assert np.array_equal(paths[0][0], paths[1][0]) and np.array_equal(paths[0][1], paths[1][1])
    assert paths[0][2] == paths[1][2]          # the counter counts what OMPL's validator would test


def test_batch_follows_obstacles_controls_touch_and_attachments(cache):
    problem = load_problem(DATA / "arm.xml")
    rows = np.linspace(-math.pi, math.pi, 73).reshape(-1, 1)
    with PybulletWorld(problem, cache_dir=cache) as w:
        w.batch_slots = 4

        def same() -> bool:
            return w.is_valid_batch(rows).tolist() == [w.is_valid(r) for r in rows]

        assert same() and not w.is_valid_batch(rows).all()
        home = w.obstacle_pose("stub")
        w.set_obstacle_pose("stub", [5, 5, 5, 0, 0, 0, 1])      # mirrored into the batch client
        assert same() and w.is_valid_batch(rows).all()
        w.set_obstacle_pose("stub", home)
        assert same() and not w.is_valid_batch(rows).all()
        w.set_conf([0.0])
        w.attach("stub", 0, "beam")                              # attached: row by row
        assert same()
        w.detach("stub")
        assert same()
    with PybulletWorld(problem, cache_dir=cache, touch=0.04) as w:
        w.batch_slots = 4
        assert w.is_valid_batch(rows).tolist() == [w.is_valid(r) for r in rows]
    problem.set_robot_controls(DATA / "arm_base.cntr")           # the row layout changes
    base = np.array([[-0.3, 0, 0, 0, 0, 0, 1, 0.0], [0, 0, 0, 0, 0, 0, 1, 0.0], [0, 0, 0, 0, 0, 0, 1, math.pi]])
    with PybulletWorld(problem, cache_dir=cache) as w:
        w.batch_slots = 4
        assert w.is_valid_batch(base).tolist() == [w.is_valid(r) for r in base] == [False, True, False]
    rigid = load_problem(DATA / "rigid.xml")
    with PybulletWorld(rigid, cache_dir=cache) as w:
        w.batch_slots = 4
        assert not w.is_valid_batch(np.zeros((3, 3))).any() and w.first_invalid(np.zeros((3, 3))) == 0


@needs_corpus
@pytest.mark.parametrize("name", ["Ele_hole_SE3/OMPL_RRTConnect_ele_hole_SE3.xml",
                                  "TX90_R6_mobileBase/OMPL_RRTConnect_Staubli_R6_mobileBase_two_columns.xml",
                                  "chess/OMPL_RRTconnect_chess_ur3_gripper_2_simple.xml",
                                  "coupledminicubes/OMPL_RRTStar_4minicubes-TwoObstacle_xy.xml"])
def test_batch_control_map_is_bit_for_bit(name):
    rc = load_problem(DEMOS / name, models=(MODELS,)).robot_controls
    rng = np.random.default_rng(0)
    C = rng.random((2000, rc.size))
    C[::5] = rng.uniform(-0.5, 1.5, C[::5].shape)                # outside [0, 1] too
    assert np.array_equal(rc.conf_batch(C), np.array([rc.conf(c) for c in C]), equal_nan=True)
    assert rc.within_bounds_batch(C).tolist() == [rc.within_bounds(c) for c in C]


def test_uniform_stream_hands_out_the_generators_numbers():
    a, b = np.random.default_rng(9), UniformStream(np.random.default_rng(9))
    b.BLOCK = 7                                                   # many refills
    for k in range(300):
        size = [None, 3, (2, 4)][k % 3]
        x, y = a.random(size), b.random(size)
        assert np.array_equal(np.asarray(x), np.asarray(y)) and np.shape(x) == np.shape(y)
        assert type(x) is type(y) or size is not None
    assert b.pos == 100 * (1 + 3 + 8)
    assert b.integers(0, 10) in range(10)                        # other methods: the Generator's


def test_uniform_stream_sequence_with_skips():
    ref = np.random.default_rng(4).random(5000)
    s = UniformStream(np.random.default_rng(4))
    out = []
    pos = 0
    rng = np.random.default_rng(0)
    while pos < 4000:
        k = int(rng.integers(0, 12))
        if k == 0:
            out.append(s.random())
            pos += 1
        elif k == 1:
            assert np.array_equal(s.peek(9), ref[pos:pos + 9])
            s.skip(3)
            pos += 3
            out.extend(ref[pos - 3:pos])
        else:
            out.extend(s.random(k))
            pos += k
    assert np.array_equal(np.array(out), ref[:len(out)]) and s.pos == pos


@needs_corpus
@pytest.mark.parametrize("name", ["Ele_hole_SE3/OMPL_RRTConnect_ele_hole_SE3.xml", "UR5/ur5_table.xml",
                                  "coupledminicubes/OMPL_RRTStar_4minicubes-TwoObstacle_xy.xml"])
def test_block_sampling_gives_the_row_by_row_samples(name, cache):
    """StateSampler maps control vectors in blocks; with scalar draws interleaved at random (RRT's
    goal bias) its samples are those of the row-by-row loop over the same Generator."""
    problem = load_problem(DEMOS / name, models=(MODELS,))
    with PybulletWorld(problem, cache_dir=cache) as world:
        mp = motion_problem(problem, world)
        lay = Layout(mp.robots)
        cmap = ControlMap(mp, lay)
        ref_rng, stream = np.random.default_rng(12), UniformStream(np.random.default_rng(12))
        smp = StateSampler(cmap, stream)
        pattern = np.random.default_rng(1)
        for k in range(600):
            gaps = int(pattern.integers(0, 3)) if k % 50 < 25 else 0
            for _ in range(gaps):
                assert stream.random() == ref_rng.random()
            for _ in range(MAX_TRIALS):                 # Kautham's loop, row by row
                c = cmap.freeze(ref_rng.random(cmap.p))
                q = cmap.conf(c)
                if cmap.within_bounds(c, q):
                    break
            assert np.array_equal(smp.sample_uniform(), q, equal_nan=True), k


@needs_corpus
def test_array_interpolation_bounds_and_counter():
    problem = load_problem(DEMOS / "Ele_hole_SE3/OMPL_RRTConnect_ele_hole_SE3.xml", models=(MODELS,))
    rc = problem.robot_controls
    lay = Layout(robot_layouts(problem))
    rng = np.random.default_rng(1)
    X = rc.conf_batch(rng.random((400, rc.size)))
    for a, b in zip(X[::2], X[1::2]):
        nd = int(rng.integers(2, 40))
        ts = [k / nd for k in bisection_order(nd)]
        A = lay.interp_array(a, b, ts)
        assert np.array_equal(A, np.array(lay.interp_lists(a.tolist(), b.tolist(), ts)).reshape(A.shape))
        noisy = A + rng.normal(scale=float(rng.choice([0.0, 1e-3, 10.0])), size=A.shape)
        assert lay.in_bounds_rows(noisy).tolist() == [lay.in_bounds_list(r) for r in noisy.tolist()]

    # the counter counts the states OMPL's validator tests: up to the first invalid one, in order
    class P:
        is_valid_batch = None
        first_invalid = None

        def is_valid(self, q):
            return q[0] < 0.5

    p = P()
    counter = CheckCounter()
    one = Layout(robot_layouts(load_problem(DATA / "arm.xml")))
    chk = MotionChecker(one, p, np.array([0.01]), counter)
    assert chk.check_motion(np.array([0.0]), np.array([0.2]))
    assert counter.calls == 1 + 19
    counter.calls = 0
    ok = chk.check_motion(np.array([0.0]), np.array([1.0]), check_end=False)
    order = [k / 100 for k in bisection_order(100)]
    first = next(i for i, t in enumerate(order) if t >= 0.5)
    assert not ok and counter.calls == first + 1


@needs_corpus
@pytest.mark.parametrize("name", ["Cube-sPassage_R2/OMPL_RRTconnect_bigcube-s-passage_R2_0.05.xml",
                                  "UR5/ur5_table.xml", "Ele_hole_SE3/OMPL_RRTConnect_ele_hole_SE3.xml",
                                  "TX90_R6_mobileBase/OMPL_RRTConnect_Staubli_R6_mobileBase_two_columns.xml",
                                  "chess/OMPL_RRTconnect_chess_ur3_gripper_2_simple.xml"])
def test_nearest_is_the_exact_argmin(name):
    problem = load_problem(DEMOS / name, models=(MODELS,))
    lay = Layout(robot_layouts(problem))
    rc = problem.robot_controls
    rng = np.random.default_rng(4)
    X = rc.conf_batch(rng.random((900, rc.size)))
    store = RowStore(lay, capacity=64)                           # grows several times
    for x in X[:700]:
        store.add(x)
    store.remove([3, 400])
    for q in np.vstack([X[700:], X[:50]]):
        i, d = store.nearest(q)
        exact = lay.distance_many(store.X[:store.n], q)
        exact[[3, 400]] = math.inf
        assert i == int(exact.argmin()) and d == pytest.approx(float(exact[i]), rel=1e-12, abs=1e-12)
