"""Every planner of the registry on toy problems, with real OMPL underneath."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from kauthpy.errors import PlannerError
from kauthpy.motion.planner import solve
from kauthpy.motion.prm import KauthamPRM
from kauthpy.motion.problem import RobotLayout
from kauthpy.motion.samplers import KauthamConfigMetric
from kauthpy.motion.registry import REGISTRY, UNSUPPORTED, available, get_planner, ompl_geometric_planners
from kauthpy.motion.result import MotionStatus
from kauthpy.motion.space import Layout, edge_resolution
from kauthpy.motion.validate import validate_path
from test_motion_toys import WALL, on_cube_image, planar_arm, point2d, s_passage, two_cubes

ANYTIME = {"omplRRTStar", "omplPRMstar", "omplBITstar"}
CONTROL_SET = sorted(n for n, e in REGISTRY.items() if e.samples_control_set)
BOX = sorted(n for n, e in REGISTRY.items() if not e.samples_control_set)


def limit(name: str) -> float:
    return 0.25 if name in ANYTIME else 5.0


def check_solution(problem, r):
    assert r.status is MotionStatus.EXACT and r.solved
    assert validate_path(problem, r.path, r.edge_resolution) == []
    np.testing.assert_allclose(r.path[0], problem.init, atol=1e-12)
    np.testing.assert_allclose(r.path[-1], problem.goal, atol=1e-12)
    assert r.collision_checks > 0 and r.solve_time > 0
    assert r.num_states >= 2 or r.planner == "omplBITstar"
    assert r.length <= r.raw_length + 1e-9
    assert r.length >= Layout(problem.robots).distance(problem.init, problem.goal) - 1e-9


@pytest.mark.parametrize("name", CONTROL_SET)
def test_control_set_planners_solve_the_cube_and_stay_on_its_image(name):
    p = point2d(WALL)
    r = solve(p, name, {"_Max Planning Time": limit(name)}, seed=11)
    check_solution(p, r)
    assert all(on_cube_image(q) for q in r.raw_path)
    assert all(on_cube_image(q) for q in r.path)


@pytest.mark.parametrize("name", sorted(REGISTRY))
def test_every_planner_solves_the_arm(name):
    p = planar_arm()
    params = {"_Max Planning Time": limit(name)}
    if REGISTRY[name].has_range and name != "omplRRTStar":  # Kautham's 0.05 is tiny for 6.3 rad joints
        params["Range"] = 0.3
    r = solve(p, name, params, seed=3)
    check_solution(p, r)
    assert r.backend == REGISTRY[name].backend


def test_coupled_controls_keep_joints_together():
    p = planar_arm(coupled=True, goal=(2.5, 0.3, 0.3))
    for name in ("omplRRTConnect", "omplPRM", "omplBKPIECE"):
        r = solve(p, name, {"_Max Planning Time": 5}, seed=5)
        check_solution(p, r)
        np.testing.assert_allclose(r.path[:, 1], r.path[:, 2], atol=1e-12)  # the control-set image


def test_frozen_controls_and_locked_links():
    p = two_cubes(frozen=True)
    r = solve(p, "omplRRTConnect", {"_Max Planning Time": 5}, seed=2)
    check_solution(p, r)
    assert np.all(r.path[:, 0] == 0.5) and np.all(r.path[:, 7] == 0.5)
    arm = planar_arm(locked_link=True)
    r = solve(arm, "omplLazyRRT", {"_Max Planning Time": 5, "Range": 0.3}, seed=2)
    check_solution(arm, r)
    assert np.all(r.path[:, 3] == 0.0)


def test_box_sampling_planners_refuse_lower_dimensional_control_sets():
    p = point2d(WALL)
    for name in BOX:
        with pytest.raises(PlannerError, match=r"samples the whole SE3 x R\^n box.*2-dimensional part of the "
                                               r"5-dimensional box.*omplRRTConnect"):
            solve(p, name, {"_Max Planning Time": 0.2}, seed=1)
    r = solve(p, "omplKPIECE", {"_Max Planning Time": 0.3}, seed=1, box_sampling="allow")
    assert any("may leave the control set" in n for n in r.notes)


@pytest.mark.parametrize("name", sorted(UNSUPPORTED)[:8] + ["omplpRRT", "omplTRRT", "omplSBL", "omplcRRTcar",
                                                            "omplFOSRRT", "NF1Planner"])
def test_unsupported_planners_raise_with_alternatives(name):
    with pytest.raises(PlannerError) as e:
        solve(point2d(), name, {})
    msg = str(e.value)
    assert name in msg and "not supported by kauthpy" in msg and "omplRRTConnect" in msg and "omplPRM" in msg


def test_unknown_planner_and_availability():
    with pytest.raises(PlannerError, match="'omplFoo' is unknown.*supported planners: .*omplRRTConnect"):
        get_planner("omplFoo")
    have = available()
    assert set(have) == set(REGISTRY)  # the 2.0.1 wheel has every class we use
    classes = ompl_geometric_planners()
    assert {"RRTConnect", "PRM", "KPIECE1", "BITstar", "FMT"} <= set(classes)
    assert "LazyRRT" not in classes  # hence kauthpy's own


@pytest.mark.parametrize("name", ["omplRRTConnect", "omplRRT", "omplLazyRRT", "omplPRM", "omplBKPIECE"])
def test_same_seed_same_path(name):
    p = point2d(WALL)
    a = solve(p, name, {"_Max Planning Time": 5}, seed=21)
    b = solve(p, name, {"_Max Planning Time": 5}, seed=21)
    c = solve(p, name, {"_Max Planning Time": 5}, seed=22)
    assert a.seed == b.seed == 21
    assert np.array_equal(a.raw_path, b.raw_path) and np.array_equal(a.path, b.path)
    assert a.collision_checks == b.collision_checks
    assert not (a.path.shape == c.path.shape and np.array_equal(a.path, c.path))


def test_box_planner_repeats_with_a_seed_too():
    p = planar_arm()
    a = solve(p, "omplKPIECE", {"_Max Planning Time": 5, "Range": 0.3}, seed=8)
    b = solve(p, "omplKPIECE", {"_Max Planning Time": 5, "Range": 0.3}, seed=8)
    assert np.array_equal(a.path, b.path)


def test_invalid_start_and_goal_are_statuses():
    blocked = point2d(WALL, init=(0.5, 0.5))
    r = solve(blocked, "omplRRTConnect", {}, seed=1)
    assert r.status is MotionStatus.INVALID_START and not r.solved and "in collision" in r.notes[-1]
    p = point2d(WALL)
    out = p.goal.copy()
    out[0] = 1.5
    p.goal = out
    r = solve(p, "omplRRT", {}, seed=1)
    assert r.status is MotionStatus.INVALID_GOAL and "out of bounds" in r.notes[-1]


def test_approximate_is_not_solved():
    p = point2d(s_passage(0.03), init=(0.5, 0.1), goal=(0.5, 0.9))
    r = solve(p, "omplRRT", {"_Max Planning Time": 0.05, "Range": 0.01}, seed=1)
    assert r.status in (MotionStatus.APPROXIMATE, MotionStatus.TIMEOUT)
    assert not r.solved and len(r.path) == 0
    if r.status is MotionStatus.APPROXIMATE:
        assert len(r.approx_path) >= 2 and r.approx_difference > 0


def test_time_limit_and_anytime_planners():
    p = point2d(WALL)
    r = solve(p, "omplRRTStar", {"_Max Planning Time": 10}, time_limit=0.3, seed=1)
    assert r.solved and 0.28 < r.solve_time < 0.6
    assert r.params["Range"] == pytest.approx(0.2 * Layout(p.robots).max_extent)  # OMPL's automatic range


def test_resolution_modes_reach_the_result():
    p = point2d(WALL)
    k = solve(p, "omplRRT", {"Range": 0.05}, seed=1, resolution="kautham")
    assert k.edge_resolution["mode"] == "kautham" and not k.edge_resolution["range_rule"]
    assert k.edge_resolution["length"] == pytest.approx(0.01 * Layout(p.robots).max_extent)
    d = solve(p, "omplRRT", {"Range": 0.05}, seed=1)
    lay = Layout(p.robots)
    ref = dict(edge_resolution(lay, mode="kautham", range_value=0.05, range_rule=True).leaf_lengths)
    for leaf, length in d.edge_resolution["leaf_lengths"].items():
        assert length <= ref[leaf] + 1e-15
    s = solve(p, "omplRRTStar", {"Range": 0.05, "_Max Planning Time": 0.1}, seed=1, resolution="kautham")
    assert not s.edge_resolution["range_rule"]  # Kautham's RRT* keeps 1% of the extent


def test_simplify_modes_and_interpolation():
    p = point2d(WALL)
    raw = solve(p, "omplRRTConnect", {"_Simplify Solution": 0}, seed=4)
    assert raw.simplify == "none" and raw.simplify_time == 0 and raw.length == pytest.approx(raw.raw_length)
    assert len(raw.path) > len(raw.raw_path)  # interpolated
    smooth = solve(p, "omplRRTConnect", {"Simplify Solution": 1}, seed=4)
    assert smooth.simplify == "bspline" and smooth.simplify_time > 0
    full = solve(p, "omplRRTConnect", {}, seed=4)
    assert full.simplify == "simplify" and full.length < raw.length
    for r in (raw, smooth, full):
        assert validate_path(p, r.path, r.edge_resolution) == []


def test_result_is_json_ready_and_batch_checks_work():
    p = point2d(WALL, batch=True)
    r = solve(p, "omplPRM", {"Sampler 0(r) 1(h) 2(sdk) 3(g)": 2}, seed=3)
    assert r.solved and r.sampler == "sdk"
    d = json.loads(json.dumps(r.to_dict()))
    assert d["status"] == "exact" and d["solved"] and d["params"]["Sampler 0(r) 1(h) 2(sdk) 3(g)"] == 2
    assert len(d["path"]) == len(r.path) and d["edge_resolution"]["leaf_lengths"]


@pytest.mark.parametrize("sampler", [0, 1, 2, 3])
def test_prm_samplers(sampler):
    p = point2d(s_passage(0.05), init=(0.5, 0.1), goal=(0.5, 0.9))
    r = solve(p, "omplPRM", {"Sampler 0(r) 1(h) 2(sdk) 3(g)": sampler, "_Max Planning Time": 10}, seed=1)
    check_solution(p, r)
    assert r.stats["milestones"] == r.num_states


def test_prm_connection_filter_keeps_a_forest():
    p = point2d(s_passage(0.05), init=(0.5, 0.1), goal=(0.5, 0.9))
    r = solve(p, "omplPRM", {"_Max Planning Time": 10}, seed=2)
    assert r.solved and r.stats["edges"] < r.stats["milestones"]  # no cycles (DistanceThreshold 10)
    near = solve(p, "omplPRM", {"_Max Planning Time": 10, "DistanceThreshold": 0.2, "BounceDistanceThreshold": 0.2,
                                "MinGrowTime": 0.2, "MinExpandTime": 0.05}, seed=2)
    assert near.solved and near.params["MinGrowTime"] == 0.2


def test_kautham_config_metric_weighs_position_and_raw_joints_but_not_rotation():
    """Kautham's distanceBetweenSamples(CONFIGSPACE): its SE3 term clamps the quaternion dot to +-1."""
    rob = RobotLayout("m", True, np.array([[0.0, 10.0]] * 3), (2.0, 50.0), np.array([[-3.0, 3.0]] * 2),
                      np.array([1.0, 3.0]))
    lay = Layout([rob])
    metric = KauthamConfigMetric(lay)
    a = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0])
    b = np.array([3.0, 4.0, 0.0, 0.0, 0.0, math.sin(0.5), math.cos(0.5), 1.0, 1.0])  # 1 rad about z
    assert metric(a, b) == pytest.approx(math.sqrt((2.0 * 5.0) ** 2 + 1.0 ** 2 + 3.0 ** 2))
    assert metric(a, a) == 0.0
    assert lay.distance(a, b) > metric(a, b) + 20.0  # OMPL's metric adds rho_r x the 0.5 rad arc, and sums


def test_prm_bounces_five_states_within_the_threshold_whatever_bounce_steps(monkeypatch):
    """Kautham's solve sizes its bounce work states with ompl's MAX_RANDOM_BOUNCE_STEPS (5)."""
    p = point2d([(0.0, 0.45, 1.0, 0.55)])  # a closed wall: never solved, so expand phases run
    seen = []
    bounce = KauthamPRM._bounce

    def spy(self, v):
        out = bounce(self, v)
        seen.append([self.bounce_metric(s, self.store.row(v)) for s in out])
        return out

    monkeypatch.setattr(KauthamPRM, "_bounce", spy)
    r = solve(p, "omplPRM", {"_Max Planning Time": 0.8, "MinGrowTime": 0.2, "MinExpandTime": 0.2,
                             "BounceSteps": 12, "BounceDistanceThreshold": 0.05}, seed=4)
    assert not r.solved and r.stats["expand"] >= 1 and len(seen) > 10
    assert max(len(d) for d in seen) == 5
    assert max(max(d) for d in seen if d) <= 0.05 + 1e-12


def test_lazyrrt_solves_a_narrow_s_passage():
    p = point2d(s_passage(0.03), init=(0.5, 0.1), goal=(0.5, 0.9))
    for seed in (0, 1, 2):
        r = solve(p, "omplLazyRRT", {"_Max Planning Time": 10, "Range": 0.05}, seed=seed)
        check_solution(p, r)
        assert "removed" in r.stats


@pytest.mark.slow
def test_lazyrrt_s_passage_like_kautham_range_and_time():
    """Kautham's LazyRRT fails its s-passage every run in 1 s with Range 0.02."""
    p = point2d(s_passage(0.03), init=(0.5, 0.1), goal=(0.5, 0.9))
    solved = sum(solve(p, "omplLazyRRT", {"_Max Planning Time": 1, "Range": 0.02}, seed=s).solved
                 for s in range(10))
    assert solved >= 8


@pytest.mark.slow
@pytest.mark.parametrize("name", CONTROL_SET)
def test_narrow_passage_all_control_set_planners(name):
    p = point2d(s_passage(0.03), init=(0.5, 0.1), goal=(0.5, 0.9))
    params = {"_Max Planning Time": 2 if name in ANYTIME else 20}
    if name == "omplRRTStar":
        params["Range"] = 0.05  # as Kautham's RRT* demos (its automatic 0.6 is slow here)
    r = solve(p, name, params, seed=7)
    check_solution(p, r)
    assert math.isfinite(r.length)


def test_path_simplification_stops_at_its_time_limit():
    """simplify_max (OMPL's simplifyMax has no time limit) stops between steps once its time is up."""
    from kauthpy.motion import simplify

    calls = []

    class Slow:                                  # a simplifier whose every step takes 20 ms
        def __getattr__(self, name):
            def step(path, *args):
                calls.append(name)
                import time as _t
                _t.sleep(0.02)
                return True
            return step

    g = simplify.GuardedSimplifier.__new__(simplify.GuardedSimplifier)
    g.ps, g.stats = Slow(), simplify.SimplifyStats()
    g.valid = lambda path: True

    class Path3:
        def getStateCount(self):
            return 3

        def length(self):
            return 1.0

    import ompl.geometric as og_
    real = og_.PathGeometric
    og_.PathGeometric = lambda p: p               # guarded() copies the path: nothing to copy here
    try:
        g.simplify_max(Path3(), time_limit=0.1)
    finally:
        og_.PathGeometric = real
    assert g.stats.timed_out and 3 <= len(calls) <= 12


@pytest.mark.parametrize("seed", ["a", 1.5, -1, True])
def test_a_seed_that_is_not_a_non_negative_integer_is_refused(seed):
    with pytest.raises(PlannerError, match="seed must be a non-negative integer"):
        solve(point2d(WALL), "omplRRTConnect", {}, seed=seed)
