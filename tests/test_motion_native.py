"""OMPL's C++ RRT / RRTConnect on the exact reduced space of axis-separable control maps (native.py):
which problems reduce, that the reduced map, metric and edge checks equal the full space's, and
that solve() runs it (deterministically per seed) with paths that pass the independent validator."""

from __future__ import annotations

import numpy as np
import pytest

from kauthpy.errors import PlannerError
from kauthpy.motion.native import BACKEND, ReducedSpace, reduce_problem
from kauthpy.motion.planner import solve
from kauthpy.motion.space import Layout
from kauthpy.motion.validate import validate_path
from kauthpy.planning import planner_params

from corpus import DEMOS


pytestmark = pytest.mark.skipif(not DEMOS.is_dir(), reason="the shared Kautham corpus is not present")

SPASSAGE = "Cube-sPassage_R2/OMPL_RRTconnect_bigcube-s-passage_R2_0.05.xml"
TX90 = "TX90_R6_mobileBase/OMPL_RRTConnect_Staubli_R6_mobileBase_two_columns.xml"   # base turned by pi
REDUCIBLE = {SPASSAGE: 2, "UR5/ur5_table.xml": 6, "chess/OMPL_RRTconnect_chess_ur3_gripper_2_simple.xml": 14,
             "coupledminicubes/OMPL_RRTStar_4minicubes-TwoObstacle.xml": 8, TX90: 8}
NOT_REDUCIBLE = {"Ele_hole_SE3/OMPL_RRTConnect_ele_hole_SE3.xml": "rotates the base"}


@pytest.mark.parametrize("name", sorted(NOT_REDUCIBLE))
def test_problems_that_do_not_reduce_say_why(name, loaded):
    _, _, mp = loaded(name)
    why = reduce_problem(mp, Layout(mp.robots))
    assert isinstance(why, str) and NOT_REDUCIBLE[name] in why


@pytest.mark.parametrize("name", sorted(REDUCIBLE))
def test_reduced_map_metric_and_segment_counts_equal_the_full_space(name, loaded):
    """On random controls within Kautham's bounds: the same conf rows, distances and segment counts."""
    _, _, mp = loaded(name)
    lay = Layout(mp.robots)
    red = reduce_problem(mp, lay)
    assert not isinstance(red, str), red
    assert red.dim == REDUCIBLE[name]
    rsp = ReducedSpace(red)
    # the TX90's Home turns its base by 3.1415926536: a 1e-11 coupling kept in the map, not the metric
    rel = 1e-12 if red.minor is None else 1e-9
    rng = np.random.default_rng(4)
    rows, zs = [], []
    while len(rows) < 60:
        c = rng.random(mp.num_controls)
        if mp.frozen_controls is not None:
            c[mp.frozen_controls] = 0.5
        q = mp.controls_to_conf(c)
        if not (mp.controls_within_bounds(c) and lay.in_bounds(q)):
            continue
        z = red.scales * c[red.controls]
        assert np.allclose(red.conf(z), q, rtol=0, atol=1e-12)
        assert np.allclose(red.reduced(q), z, rtol=0, atol=1e-9)
        rows.append(q)
        zs.append(z)
    states = []
    for z in zs:
        s = rsp.si.allocState()
        rsp.buf[:] = z
        rsp._deser(s, rsp._cap)
        states.append(s)
    lengths = [0.05] * len(lay.leaves)
    for i in range(len(rows) - 1):
        a, b = rows[i], rows[i + 1]
        assert rsp.space.distance(states[i], states[i + 1]) == pytest.approx(lay.distance(a, b), rel=rel)
        mid = rsp.si.allocState()
        rsp.space.interpolate(states[i], states[i + 1], 0.3, mid)
        assert np.allclose(rsp.conf(mid), lay.interpolate(a, b, 0.3), rtol=0, atol=1e-12)
        # per reduced leaf, the Euclidean distance equals the full leaf's (what segment counts use)
        full = lay.leaf_distances(a, b)[0]
        k = 0
        for leaf in red.leaves:
            n = len(leaf.controls)
            li = [x.name for x in lay.leaves].index(leaf.name)
            assert np.linalg.norm(zs[i][k:k + n] - zs[i + 1][k:k + n]) == pytest.approx(full[li], rel=rel)
            k += n
        assert lay.segment_count(a, b, lengths) >= 1


@pytest.mark.parametrize("resolution", ["kautham", "default"])
def test_spassage_rrtconnect_runs_native_validates_and_repeats(resolution, loaded):
    pr, _, mp = loaded(SPASSAGE)
    params = planner_params(pr)
    runs = [solve(mp, pr.planner.name, params, seed=3, resolution=resolution, time_limit=5.0) for _ in range(2)]
    r = runs[0]
    assert r.backend == BACKEND and r.solved, (r.backend, r.status)
    assert np.array_equal(r.raw_path[0], mp.init) and np.array_equal(r.raw_path[-1], mp.goal)
    assert validate_path(mp, r.raw_path, r.edge_resolution) == []
    assert validate_path(mp, r.path, r.edge_resolution) == []
    assert r.stats["reduced_dimension"] == 2
    # the same seed, the same tree and path (OMPL's RNG reseeded by solve)
    assert np.array_equal(runs[1].raw_path, r.raw_path)
    assert runs[1].collision_checks == r.collision_checks


def test_rrt_native_on_the_ur5(loaded):
    pr, _, mp = loaded("UR5/ur5_table.xml")
    r = solve(mp, "omplRRT", planner_params(pr), seed=0, resolution="kautham", time_limit=5.0)
    assert r.backend == BACKEND
    if r.solved:
        assert validate_path(mp, r.raw_path, r.edge_resolution) == []
    else:
        assert len(r.approx_path) and np.array_equal(r.approx_path[0], mp.init)


def test_backend_choice(loaded):
    pr, _, mp = loaded(SPASSAGE)
    params = planner_params(pr)
    assert solve(mp, pr.planner.name, params, seed=1, time_limit=2.0, backend="python").backend == "kauthpy"
    with pytest.raises(PlannerError, match="no C\\+\\+ counterpart"):
        solve(mp, "omplPRM", {}, seed=1, time_limit=0.1, backend="native")
    with pytest.raises(PlannerError, match="backend must be"):
        solve(mp, pr.planner.name, params, seed=1, backend="fast")
    _, _, ele = loaded("Ele_hole_SE3/OMPL_RRTConnect_ele_hole_SE3.xml")     # full space, OMPL's sampler
    assert solve(ele, "omplRRTConnect", {}, seed=1, time_limit=0.1, backend="native").backend == "ompl"
    _, _, coupled = loaded("coupledminicubes/OMPL_RRTStar_2mincubes-wall_xy.xml")
    with pytest.raises(PlannerError, match="no reduced-space OMPL planner.*nor does OMPL's sampler"):
        solve(coupled, "omplRRTConnect", {}, seed=1, time_limit=0.1, backend="native")


def test_weak_coupling_of_a_rounded_rotation_stays_in_the_map(loaded):
    """The TX90's base turned by 3.1415926536 couples x to the Y control by sin(pi) ~ 1e-11."""
    _, _, mp = loaded(TX90)
    red = reduce_problem(mp, Layout(mp.robots))
    assert red.minor is not None
    assert 0 < np.abs(red.minor).max() < 1e-9 * np.abs(red.coef).max()
    lo, hi = np.full(mp.num_controls, 0.5), np.full(mp.num_controls, 0.5)
    lo[1], hi[1] = 0.1, 0.9                # the Y control alone
    qlo, qhi = mp.controls_to_conf(lo), mp.controls_to_conf(hi)
    assert 0 < abs(qhi[0] - qlo[0]) < 1e-9  # Kautham's x moves (by ~1e-11) with Y ...
    for c, q in ((lo, qlo), (hi, qhi)):     # ... and so does the reduced map's
        assert red.conf(red.scales * c[red.controls])[0] == pytest.approx(q[0], abs=1e-15)


@pytest.mark.parametrize("name", sorted(REDUCIBLE))
def test_hot_path_rows_and_segment_counts_are_the_full_spaces(name, loaded):
    """conf_list gives conf()'s numbers bit for bit, and OMPL's validSegmentCount on reduced states
    (leaves given the full leaves' lengths) is Layout.segment_count on the full rows."""
    _, _, mp = loaded(name)
    lay = Layout(mp.robots)
    red = reduce_problem(mp, lay)
    lengths = {leaf.name: 0.013 * (k + 1) for k, leaf in enumerate(lay.leaves)}
    rsp = ReducedSpace(red, lengths)
    rsp.space.setup()
    leaf_lengths = [lengths[leaf.name] for leaf in lay.leaves]
    rng = np.random.default_rng(7)
    low, high = rsp.low, rsp.high
    prev, prev_state = None, None
    agree = 0
    for i in range(200):
        z = low + (high - low) * rng.random(red.dim)
        if i % 3 and prev is not None:      # short edges too, where counts are small
            z = prev + (z - prev) * rng.random() * 0.2
        q = red.conf(z)
        assert red.conf_list(z.tolist()) == q.tolist()
        s = rsp.si.allocState()
        rsp.buf[:] = z
        rsp._deser(s, rsp._cap)
        if prev is not None:
            n_full = lay.segment_count(red.conf(prev), q, leaf_lengths)
            n_red = rsp.space.validSegmentCount(prev_state, s)
            assert abs(n_full - n_red) <= (0 if red.minor is None else 1)
            agree += n_full == n_red
        prev, prev_state = z, s
    assert agree >= 198


@pytest.mark.parametrize("name", sorted(REDUCIBLE))
def test_a_leaf_shorter_than_its_segment_counts_on_full_rows(name, loaded):
    """OMPL refuses a longest-valid-segment fraction of 1 or more (a leaf whose box is shorter than
    its full leaf's segment, as a single joint over a small range): the rows are counted instead."""
    _, _, mp = loaded(name)
    lay = Layout(mp.robots)
    red = reduce_problem(mp, lay)
    rsp = ReducedSpace(red, {leaf.name: 1e6 for leaf in lay.leaves})
    rsp.space.setup()
    assert not rsp.counts_native
    rsp = ReducedSpace(red, {leaf.name: 1e-3 for leaf in lay.leaves})
    assert rsp.counts_native


ELE = "Ele_hole_SE3/OMPL_RRTConnect_ele_hole_SE3.xml"


def test_which_problems_ompl_samples_as_kautham_does(loaded):
    """Only a control set of one control per parameter over the whole box lets OMPL sample itself."""
    from kauthpy.motion.native import uniform_box
    _, _, ele = loaded(ELE)
    assert uniform_box(ele, Layout(ele.robots)) is None
    _, _, cube = loaded(SPASSAGE)
    assert "parameter 2" in uniform_box(cube, Layout(cube.robots))      # Z is a constant there


@pytest.mark.parametrize("planner", ["omplRRTConnect", "omplRRT"])
def test_a_free_flying_body_runs_ompls_own_planner_on_the_full_space(planner, loaded):
    pr, _, mp = loaded(ELE)
    params = planner_params(pr)
    runs = [solve(mp, planner, params, seed=2, resolution="kautham", time_limit=10.0) for _ in range(2)]
    r = runs[0]
    assert r.backend == "ompl" and r.solved, (r.backend, r.status)
    assert validate_path(mp, r.path, r.edge_resolution) == []
    assert np.array_equal(runs[1].raw_path, r.raw_path)              # seeded: the same path again
    assert solve(mp, planner, params, seed=2, resolution="kautham", time_limit=0.05,
                 backend="python").backend == "kauthpy"


BOX_PLANNERS = ["omplKPIECE", "omplLBKPIECE", "omplFMT", "omplBITstar"]


@pytest.mark.parametrize("planner", BOX_PLANNERS)
def test_box_sampling_planners_run_on_the_reduced_space_and_stay_on_the_control_image(planner, loaded):
    """OMPL's own sampler of the reduced box is Kautham's control-set sampler: KPIECE1, LBKPIECE1,
    FMT* and BIT* plan the s-passage, whose 2 controls reach 2 of the 5 dimensions of its full box."""
    pr, _, mp = loaded(SPASSAGE)
    lay = Layout(mp.robots)
    red = reduce_problem(mp, lay)
    limit = 0.5 if planner == "omplBITstar" else 10.0
    runs = [solve(mp, planner, {"_Max Planning Time": limit}, seed=4, time_limit=limit) for _ in range(2)]
    r = runs[0]
    assert r.backend == BACKEND and r.solved, (r.backend, r.status, r.notes)
    assert np.array_equal(r.raw_path[0], mp.init) and np.array_equal(r.raw_path[-1], mp.goal)
    assert validate_path(mp, r.raw_path, r.edge_resolution) == []
    assert validate_path(mp, r.path, r.edge_resolution) == []
    for q in r.raw_path[1:-1]:          # every state is the conf of controls: on the image
        np.testing.assert_allclose(red.conf(red.reduced(q)), q, rtol=0, atol=1e-9)
    assert r.collision_checks > 0
    if planner != "omplBITstar":        # BIT* improves until the clock stops: not repeatable
        assert np.array_equal(runs[1].raw_path, r.raw_path) and runs[1].collision_checks == r.collision_checks
    if planner in ("omplKPIECE", "omplLBKPIECE"):     # the reduced projection's default cells, reported
        rsp = ReducedSpace(red)
        assert r.params["Cell Size"] == pytest.approx((rsp.high - rsp.low)[0] / 20)


def test_box_sampling_planners_are_still_refused_where_the_map_does_not_reduce(loaded):
    _, _, mp = loaded(SPASSAGE)
    with pytest.raises(PlannerError, match="2-dimensional part of the 5-dimensional box, and kauthpy's reduced "
                                           "space of the controls is not used with backend 'python'"):
        solve(mp, "omplFMT", {}, seed=1, time_limit=0.2, backend="python")
    _, _, coupled = loaded("coupledminicubes/OMPL_RRTStar_2mincubes-wall_xy.xml")
    with pytest.raises(PlannerError, match="no exact reduced box .*planners that sample the control set"):
        solve(coupled, "omplKPIECE", {}, seed=1, time_limit=0.2)


def test_bit_star_on_a_compound_reduced_space_is_a_clear_refusal(loaded):
    """BIT*'s informed sampler takes one RealVector (or SE3) space; two robots make a compound one."""
    _, _, mp = loaded("chess/OMPL_RRTconnect_chess_ur3_gripper_2_simple.xml")
    with pytest.raises(PlannerError, match="omplBITstar .*refuses to plan: its informed sampler takes a single "
                                           "RealVector or SE3 space.*PathLengthDirectInfSampler.*"
                                           "alternatives: omplRRTConnect") as e:
        solve(mp, "omplBITstar", {}, seed=1, time_limit=0.2)
    assert "omplBITstar," not in str(e.value).split("alternatives:")[1]


def test_a_cell_size_of_0_keeps_the_projections_own(loaded):
    """OMPL's grid would divide by a 0 cell: <= 0 means the projection's default, as < 0 did."""
    _, _, mp = loaded(SPASSAGE)
    rsp = ReducedSpace(reduce_problem(mp, Layout(mp.robots)))
    r = solve(mp, "omplKPIECE", {"Cell Size": 0}, seed=4, time_limit=5.0)
    assert r.solved and r.params["Cell Size"] == pytest.approx((rsp.high - rsp.low)[0] / 20)
