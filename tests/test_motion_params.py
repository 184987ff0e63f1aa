"""kauthpy's ParamSet: Kautham keys, defaults, ranges, underscore variants, unknown keys."""

from __future__ import annotations

import warnings

import re

import pytest
from ompl import base as ob
from ompl import geometric as og

from kauthpy.errors import PlannerError
from kauthpy.motion.params import (PLANNER_KEYS, KauthpyWarning, defaults, param_specs, resolve_params,
                                   simplify_mode)
from kauthpy.motion.planner import solve
from test_motion_toys import point2d


@pytest.fixture(scope="module")
def si():
    rn = ob.RealVectorStateSpace(2)
    rn.setBounds(0.0, 1.0)
    si = ob.SpaceInformation(rn)
    si.setup()
    return si


def test_kautham_defaults():
    d = defaults("omplPRM")
    assert d["_Max Planning Time"] == 10 and d["_Simplify Solution"] == 2 and d["_Speed Factor"] == 1
    assert d["MinGrowTime"] == 0.4 and d["MinExpandTime"] == 0.2 and d["DistanceThreshold"] == 10.0
    assert d["BounceDistanceThreshold"] == 10.0 and d["BounceSteps"] == 5 and d["MaxNearestNeighbors"] == 10
    assert d["Sampler 0(r) 1(h) 2(sdk) 3(g)"] == 0
    assert defaults("omplRRTConnect")["Range"] == 0.05 and "Goal Bias" not in defaults("omplRRTConnect")
    assert defaults("omplKPIECE")["maxNumSteps"] == 4
    assert defaults("omplRRTStar")["Range"] is None  # OMPL's automatic range


def test_ompl_defaults_match_the_wheel(si):
    """Defaults Kautham takes from OMPL getters equal this OMPL's."""
    assert defaults("omplRRT")["Goal Bias"] == og.RRT(si).getGoalBias()
    k = og.KPIECE1(si)
    assert defaults("omplKPIECE")["Goal Bias"] == k.getGoalBias()
    assert defaults("omplKPIECE")["failedExpansionScoreFactor"] == k.getFailedExpansionCellScoreFactor()
    b = og.BKPIECE1(si)
    d = defaults("omplBKPIECE")
    assert (d["BorderFraction"], d["FailedExpansionScoreFactor"], d["MinValidPathFraction"]) == (
        b.getBorderFraction(), b.getFailedExpansionCellScoreFactor(), b.getMinValidPathFraction())
    s = og.RRTstar(si)
    d = defaults("omplRRTStar")
    assert d["Goal Bias"] == s.getGoalBias() and d["Rewire Factor"] == s.getRewireFactor()
    assert bool(d["Use K-Nearest (0/1)"]) == s.getKNearest() and bool(d["Delay CC (0/1)"]) == s.getDelayCC()
    assert d["Prune Threshold"] == s.getPruneThreshold() and d["Num Sampling Attempts"] == s.getNumSamplingAttempts()
    assert bool(d["Admissible Cost2Come (0/1)"]) == s.getAdmissibleCostToCome()
    for key, getter in (("Pruning (0/1)", s.getTreePruning), ("Informed Sampling (0/1)", s.getInformedSampling),
                        ("Sample Rejection (0/1)", s.getSampleRejection), ("Focus Search (0/1)", s.getFocusSearch),
                        ("New State Rejection (0/1)", s.getNewStateRejection),
                        ("Pruned Measure (0/1)", s.getPrunedMeasure)):
        assert bool(d[key]) == getter(), key
    bit = og.BITstar(si)
    d = defaults("omplBITstar")
    assert d["Rewire Factor"] == bit.getRewireFactor() and d["Samples Per Batch"] == bit.getSamplesPerBatch()
    assert bool(d["Pruning (0/1)"]) == bit.getPruning()
    assert d["Prune Threshold Fraction"] == bit.getPruneThresholdFraction()
    f = og.FMT(si)
    d = defaults("omplFMT")
    assert d["Num Samples"] == f.getNumSamples() and d["Radius Multiplier"] == f.getRadiusMultiplier()
    assert bool(d["Nearest K (0/1)"]) == f.getNearestK() and bool(d["Extended FMT (0/1)"]) == f.getExtendedFMT()


def test_setters_exist_on_the_ompl_classes():
    classes = {"omplKPIECE": og.KPIECE1, "omplBKPIECE": og.BKPIECE1, "omplLBKPIECE": og.LBKPIECE1,
               "omplBITstar": og.BITstar, "omplFMT": og.FMT}
    for name, cls in classes.items():
        for spec in param_specs(name).values():
            if spec.setter and spec.setter.startswith("set"):
                assert hasattr(cls, spec.setter), (name, spec.key, spec.setter)


def test_keys_with_and_without_underscore():
    p = resolve_params("omplRRT", {"Simplify Solution": 0, "Max Planning Time": "2.5", "_Speed Factor": 3,
                                   "Range": 0.02})
    assert p["_Simplify Solution"] == 0 and p["_Max Planning Time"] == 2.5 and p["_Speed Factor"] == 3
    assert p["Range"] == 0.02 and p["Goal Bias"] == 0.05
    assert resolve_params("omplRRTStar", {"_Range": 0.1})["Range"] == 0.1


@pytest.mark.parametrize("key,value,pattern", [
    ("Range", -0.1, r"'Range' = -0.1 is not valid; valid range \(0, inf\)"),
    ("Goal Bias", 1.5, r"'Goal Bias' = 1.5 .* \[0, 1\]"),
    ("Range", "abc", r"'Range' = 'abc' is not valid"),
    ("_Max Planning Time", 0, r"_Max Planning Time"),
    ("Range", float("nan"), r"'Range' = nan"),
])
def test_bad_values_name_key_value_and_range(key, value, pattern):
    with pytest.raises(PlannerError, match=pattern):
        resolve_params("omplRRT", {key: value})


@pytest.mark.parametrize("planner,key,value", [
    ("omplBITstar", "Samples Per Batch", 100_000),   # one batch runs whole: minutes past a 1 s limit
    ("omplBITstar", "Samples Per Batch", 2 ** 40),   # beyond OMPL's unsigned int (was a raw TypeError)
    ("omplFMT", "Num Samples", 2 ** 33),
    ("omplBKPIECE", "BorderFraction", 1e-300),       # OMPL refuses less than machine epsilon (was a RuntimeError)
    ("omplPRM", "MaxNearestNeighbors", 2 ** 40),
])
def test_values_ompl_would_refuse_or_never_finish_are_refused_first(planner, key, value):
    with pytest.raises(PlannerError, match=re.escape(f"'{key}'")):
        resolve_params(planner, {key: value}, strict=True)


def test_a_file_asking_for_a_batch_bit_star_cannot_interrupt_is_warned_not_refused():
    """Kautham runs such a file (its solve overruns the limit): a file's value is a warning, a user's an error."""
    with pytest.warns(KauthpyWarning, match="above 10000"):
        assert resolve_params("omplBITstar", {"Samples Per Batch": "100000"})["Samples Per Batch"] == 100000
    with pytest.raises(PlannerError, match=r"valid range \[1, 4294967295\] integer"):
        resolve_params("omplBITstar", {"Samples Per Batch": 2 ** 40})


def test_integer_and_boolean_kinds():
    with pytest.raises(PlannerError, match=r"BounceSteps.*integer"):
        resolve_params("omplPRM", {"BounceSteps": 2.5})
    with pytest.raises(PlannerError, match=r"\{0, 1\}"):
        resolve_params("omplRRTStar", {"Delay CC (0/1)": 0.5})
    with pytest.raises(PlannerError, match="not implemented by kauthpy"):
        resolve_params("omplRRTStar", {"Informed Sampling (0/1)": 1})
    assert resolve_params("omplPRM", {"Sampler 0(r) 1(h) 2(sdk) 3(g)": 7})["Sampler 0(r) 1(h) 2(sdk) 3(g)"] == 7


def test_unknown_keys_from_files_warn_and_are_ignored():
    with pytest.warns(KauthpyWarning, match=r"unknown parameter\(s\) 'Duration'.*valid keys: .*'Range'"):
        p = resolve_params("omplRRTConnect", {"Duration": 3, "Range": 0.1})
    assert p["Range"] == 0.1 and "Duration" not in p
    with pytest.warns(KauthpyWarning, match="'Goal Bias'"):  # Kautham's RRTConnect ignores it too
        resolve_params("omplRRTConnect", {"Goal Bias": 0.1})


def test_unknown_keys_given_programmatically_raise():
    with pytest.raises(PlannerError, match=r"unknown parameter\(s\) 'Duration'; valid keys: .*'Range'"):
        resolve_params("omplRRTConnect", {"Duration": 3}, strict=True)
    with pytest.raises(PlannerError, match="Duration"):
        solve(point2d(), "omplRRTConnect", {"Duration": 3}, strict_params=True, time_limit=0.1)


def test_no_warning_for_known_keys():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        resolve_params("omplPRM", {"_Speed Factor": 1, "Speed Factor": 2, "MinGrowTime": 0.2})


def test_simplify_modes():
    assert [simplify_mode(v) for v in (0, 1, 2, 3, -1)] == ["none", "bspline", "simplify", "simplify", "simplify"]


def test_every_planner_has_a_table():
    for name, keys in PLANNER_KEYS.items():
        specs = param_specs(name)
        assert "_Max Planning Time" in specs and len(specs) == 6 + len(keys)
    with pytest.raises(PlannerError):
        param_specs("omplNothing")


@pytest.mark.parametrize("planner, key, value", [
    ("omplFMT", "Radius Multiplier", "0.3"),               # OMPL 2.0.1's FMT segfaults (UR5)
    ("omplKPIECE", "failedExpansionScoreFactor", "1e-20"),  # OMPL refuses below machine epsilon at setup
    ("omplLBKPIECE", "MinValidPathFraction", "0"),
])
def test_values_ompl_would_crash_on_or_refuse_late_are_refused_up_front(planner, key, value):
    from kauthpy.motion.params import resolve_params

    with pytest.raises(PlannerError, match=f"parameter '{key}' = '{value}' is not valid"):
        resolve_params(planner, {key: value}, strict=True)
    resolve_params(planner, {key: "1"}, strict=True)
