"""The numpy copy of OMPL's metric, interpolation, bounds and segment counting agrees with OMPL."""

from __future__ import annotations

import math

import numpy as np
import pytest

from kauthpy.errors import PlannerError
from kauthpy.motion.problem import MotionProblem, RobotLayout
from kauthpy.motion.space import (DEFAULT_CAPS, default_cap, CheckCounter, Layout, MotionChecker, OmplSpace,
                                  bisection_order, distance, edge_resolution, interpolate,
                                  segment_counts)
from test_motion_toys import point2d

ROBOTS = [
    RobotLayout("a", True, np.array([[0, 1], [0, 2], [0.5, 0.501]]), (1.0, 0.7), np.array([[-1, 1], [0, 3.0]])),
    RobotLayout("b", False, None, (1, 1), np.array([[-2, 2], [-1, 1], [0, 0.001]])),
    RobotLayout("c", True, np.array([[-1, 1], [-1, 1], [0, 1]]), (0.5, 2.0)),
]


def random_conf(rng, robots=ROBOTS):
    out = []
    for r in robots:
        if r.se3:
            b = r.se3_bounds
            out += list(b[:, 0] + rng.random(3) * (b[:, 1] - b[:, 0]))
            q = rng.normal(size=4)
            out += list(q / np.linalg.norm(q))
        jb = r.joint_bounds
        out += list(jb[:, 0] + rng.random(len(jb)) * (jb[:, 1] - jb[:, 0]))
    return np.array(out)


@pytest.fixture(scope="module")
def spaces():
    lay = Layout(ROBOTS)
    osp = OmplSpace(lay)
    res = edge_resolution(lay, mode="kautham", range_value=0.05, range_rule=True)
    return lay, osp, osp.apply_resolution(res)


def test_extent_and_dimension_match_ompl(spaces):
    lay, osp, _ = spaces
    assert lay.max_extent == pytest.approx(osp.space.getMaximumExtent(), rel=1e-14)
    assert lay.state_dimension == osp.si.getStateDimension() == 6 + 5 + 6
    assert lay.dim == 7 + 2 + 3 + 7


def test_distance_interpolation_counts_bounds_match_ompl(spaces):
    lay, osp, leaf_lengths = spaces
    rng = np.random.default_rng(0)
    si, sp = osp.si, osp.space
    for _ in range(300):
        a, b = random_conf(rng), random_conf(rng)
        sa, sb = osp.state(a), osp.state(b)
        assert lay.distance(a, b) == pytest.approx(si.distance(sa, sb), abs=1e-12)
        assert distance(Layout(ROBOTS), a, b) == pytest.approx(si.distance(sa, sb), abs=1e-12)
        t = float(rng.random())
        out = si.allocState()
        sp.interpolate(sa, sb, t, out)
        np.testing.assert_allclose(lay.interpolate(a, b, t), osp.conf(out), atol=1e-14)
        assert lay.segment_count(a, b, leaf_lengths.tolist()) == sp.validSegmentCount(sa, sb)
        assert segment_counts(lay, leaf_lengths, a, b)[0] == sp.validSegmentCount(sa, sb)
        assert lay.in_bounds(a) == si.satisfiesBounds(sa)


def test_vector_interpolation_matches_scalar(spaces):
    lay = spaces[0]
    rng = np.random.default_rng(1)
    a, b = random_conf(rng), random_conf(rng)
    ts = np.linspace(0, 1, 7)
    many = lay.interpolate(a, b, ts)
    for t, row in zip(ts, many):
        np.testing.assert_allclose(row, lay.interpolate(a, b, t), atol=1e-15)
    big = Layout(ROBOTS * 10)  # long rows take the numpy path
    A, B = np.tile(a, 10), np.tile(b, 10)
    np.testing.assert_allclose(big.interpolate(A, B, ts)[:, : lay.dim], many, atol=1e-14)


def test_slerp_takes_the_short_way_like_ompl(spaces):
    lay, osp, _ = spaces
    rng = np.random.default_rng(2)
    a, b = random_conf(rng), random_conf(rng)
    q = a[3:7]
    b[3:7] = -q * 0.999 + 0.0447 * np.array([0, 0, 1.0, 0])  # nearly antipodal: dot < 0
    b[3:7] /= np.linalg.norm(b[3:7])
    out = osp.si.allocState()
    osp.space.interpolate(osp.state(a), osp.state(b), 0.5, out)
    np.testing.assert_allclose(interpolate(lay, a, b, 0.5), osp.conf(out), atol=1e-14)


def test_bounds_edge_cases(spaces):
    lay, osp, _ = spaces
    a = random_conf(np.random.default_rng(3))
    for value, expected in ((1.0 + 1e-17, True), (1.0 + 1e-10, False)):
        a[0] = value
        assert lay.in_bounds(a) is expected is osp.si.satisfiesBounds(osp.state(a))
    a[0] = 0.5
    a[3:7] *= 1 + 5e-10
    assert lay.in_bounds(a) and osp.si.satisfiesBounds(osp.state(a))
    a[3:7] *= 1 + 5e-9
    assert not lay.in_bounds(a) and not osp.si.satisfiesBounds(osp.state(a))
    a[3:7] /= np.linalg.norm(a[3:7])
    a[8] = np.nan
    assert not lay.in_bounds(a)
    assert list(lay.in_bounds(np.array([a, random_conf(np.random.default_rng(4))]))) == [False, True]


def test_codec_round_trip_is_exact(spaces):
    lay, osp, _ = spaces
    a = random_conf(np.random.default_rng(5))
    assert np.array_equal(osp.conf(osp.state(a)), a)


def test_single_subspace_is_planned_flat():
    p = point2d()
    osp = OmplSpace(Layout(p.robots))
    assert osp.space.getName() == "ssRobot0_SE3"
    assert osp.space.getMaximumExtent() == pytest.approx(math.sqrt(2 + 1e-6) + math.pi / 2)


def test_kautham_and_default_resolution_rules():
    lay = Layout(point2d().robots)
    ext = lay.max_extent  # sqrt(1 + 1 + 1e-6) + pi/2 ~ 2.985
    # "kautham": the 1 % of the extent Kautham's binary validates with, whatever the Range
    for rule in (True, False):
        r = edge_resolution(lay, mode="kautham", range_value=0.05, range_rule=rule)
        assert not r.range_rule and r.fraction == 0.01 and r.length == pytest.approx(0.01 * ext)
    # "default": Kautham's documented Range/5 rule for every planner with a Range, then the caps
    d = edge_resolution(lay, mode="default", range_value=0.05)
    assert d.range_rule and d.fraction == pytest.approx(0.05 / 5 / ext)
    assert d.length == pytest.approx(0.01)
    big = edge_resolution(lay, mode="default", range_value=0.2)  # 0.2 > 4 * 0.0299
    assert not big.range_rule and big.fraction == 0.01
    for name, length in big.leaf_lengths:
        assert length <= dict(edge_resolution(lay, mode="kautham").leaf_lengths)[name]
    with pytest.raises(PlannerError, match="resolution mode"):
        edge_resolution(lay, mode="coarse")


@pytest.mark.parametrize("rng_range", [None, 0.02, 0.05, 0.4, 3.0])
def test_default_resolution_is_never_coarser(rng_range):
    for robots in (point2d().robots, ROBOTS, [ROBOTS[1]]):
        lay = Layout(robots)
        k = dict(edge_resolution(lay, mode="kautham", range_value=rng_range, range_rule=True).leaf_lengths)
        d = edge_resolution(lay, mode="default", range_value=rng_range)
        for (name, length), leaf in zip(d.leaf_lengths, lay.leaves):
            assert length <= k[name] + 1e-15
            assert length <= DEFAULT_CAPS[leaf.kind]
            assert length <= default_cap(leaf)


def test_bisection_order_visits_every_intermediate_once():
    for nd in range(2, 40):
        order = bisection_order(nd)
        assert sorted(order) == list(range(1, nd))
    assert bisection_order(5)[0] == 2 and bisection_order(1) == ()


def test_motion_checker_counts_and_finds_thin_walls():
    p = point2d(boxes=[(0.495, 0.0, 0.505, 1.0)])  # a 1 cm wall
    lay = Layout(p.robots)
    counter = CheckCounter()
    fine = MotionChecker(lay, p, np.array([0.005, 0.005]), counter)
    a, b = p.controls_to_conf(np.array([0.1, 0.5])), p.controls_to_conf(np.array([0.3, 0.5]))
    assert fine.check_motion(a, b)
    assert counter.calls == fine.segment_count(a, b) == 40  # end state + 39 intermediates
    c = p.controls_to_conf(np.array([0.9, 0.5]))
    assert not fine.check_motion(a, c)
    coarse = MotionChecker(lay, p, np.array([0.3, 0.3]), CheckCounter())
    assert coarse.check_motion(a, c)  # 0.8 / 0.3 -> 3 segments: samples at x = 0.37, 0.63 miss the wall
    ok, frac = fine.last_valid(a, c)
    assert not ok and 0.45 < lay.interpolate(a, c, frac)[0] < 0.495
    batch = MotionChecker(lay, point2d(boxes=[(0.495, 0.0, 0.505, 1.0)], batch=True), np.array([0.005] * 2),
                          CheckCounter())
    assert not batch.check_motion(a, c) and batch.check_motion(a, b)


def test_problem_shape_errors():
    p = point2d()
    with pytest.raises(PlannerError, match="init conf has 3 numbers"):
        MotionProblem(p.robots, 2, p.controls_to_conf, p.is_valid, np.zeros(3), p.goal)
    with pytest.raises(PlannerError, match="frozen_controls"):
        MotionProblem(p.robots, 2, p.controls_to_conf, p.is_valid, p.init, p.goal, frozen_controls=[True])
    with pytest.raises(PlannerError, match="se3_bounds"):
        RobotLayout("x", True)


def test_r3_cap_scales_with_a_workspace_not_in_metres():
    """A 485-unit workspace (Ele_hole) gets a 0.485 step, not 0.02; a metre-scale one keeps 0.02."""
    from kauthpy.motion.space import Leaf
    big = Leaf("b", "R3", 0, np.arange(3), 484.97)
    small = Leaf("s", "R3", 0, np.arange(3), 6.4)
    assert default_cap(big) == pytest.approx(0.48497)
    assert default_cap(small) == DEFAULT_CAPS["R3"]
    assert default_cap(Leaf("r", "SO3", 0, np.arange(4), 1.57)) == DEFAULT_CAPS["SO3"]
