"""Conformance, planning side: every corpus problem loads as Kautham loads it, and every one whose
planner kauthpy supports solves its own query within its own `_Max Planning Time`.

The full sweep (10 seeded runs per problem) is `-m slow`; the default run plans a small sample.
The sweep validates edges at Kautham's own resolution (1 % of the space's extent: the file as Kautham
runs it), and every path is re-validated at that resolution; KAUTHPY_SWEEP_RESOLUTION=default runs
it at kauthpy's finer default instead.
"""

from __future__ import annotations

import json
import os
import warnings
from pathlib import Path

import pytest

from kauthpy.errors import FormatError, MissingFileError, PlannerError, QueryError
from kauthpy.formats.xmlio import parse_xml
from kauthpy.model.problem import load_problem
from kauthpy.motion.params import resolve_params
from kauthpy.motion.registry import get_planner
from kauthpy.planning import plan, planner_params

from corpus import DEMOS, EXPECTED

pytestmark = pytest.mark.skipif(not DEMOS.is_dir(), reason="../shared/kautham-demos is absent")

MISSING_UPSTREAM = {"chess/OMPL_RRTconnect_chess_ur3_gripper_1_bare.xml": "obstacles/chess/flat_support.urdf",
                    "MADAR/madar_chess.xml": "robots/MADAR/madar_arm_right.urdf"}
# Kautham cannot load these (two visual meshes missing upstream); kauthpy loads them with a warning.
LOAD_WITH_WARNING = ("MADAR/madar_full.xml", "MADAR/madar_chess_full.xml")
# the goal of madar_full.xml puts the base cylinder into the chess table (Kautham never loaded it)
COLLIDING_QUERY = {"MADAR/madar_full.xml": "goal"}


def problems() -> list[str]:
    """Every problem file of the corpus (root <Problem>), relative to OMPL_geo_demos/."""
    if not DEMOS.is_dir():
        return []
    return sorted(str(p.relative_to(DEMOS)) for p in DEMOS.glob("*/*.xml") if _is_problem(p))


def _is_problem(path: Path) -> bool:
    try:
        return parse_xml(path).tag == "Problem"
    except FormatError:               # the corpus keeps two malformed non-problem files as they are
        return False


def kautham_loaded() -> set[str]:
    index = json.loads((EXPECTED / "index.json").read_text())
    return {e["problem"] for e in index["problems"] if e["status"] == "ok"}


def supported(problem) -> bool:
    try:
        get_planner(problem.planner.name)
        return True
    except PlannerError:
        return False


def test_corpus_has_the_expected_problems():
    names = problems()
    assert len(names) == 35       # the 32 Kautham processed or refused, plus three MADAR problems
    assert kautham_loaded() <= set(names) and len(kautham_loaded()) == 31


@pytest.mark.parametrize("name", problems())
def test_every_problem_loads_as_kautham_does(name):
    if name in MISSING_UPSTREAM:
        with pytest.raises(MissingFileError) as e:
            load_problem(DEMOS / name)
        assert MISSING_UPSTREAM[name] in str(e.value)
        return
    problem = load_problem(DEMOS / name)
    if name in LOAD_WITH_WARNING:
        assert any("estructura_asm.dae" in w for w in problem.warnings)
    else:
        assert name in kautham_loaded()
    if supported(problem):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            resolve_params(problem.planner.name, planner_params(problem))
    else:
        with pytest.raises(PlannerError) as e:
            get_planner(problem.planner.name)
        assert "omplRRTConnect" in str(e.value)          # the alternatives are named


def _time_limit(problem) -> float:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        p = resolve_params(problem.planner.name, planner_params(problem))
    return float(p["_Max Planning Time"])


SWEEP_RESOLUTION = os.environ.get("KAUTHPY_SWEEP_RESOLUTION", "kautham")


def _solve_rate(name: str, seeds, resolution: str = "default") -> tuple[int, list]:
    problem = load_problem(DEMOS / name)
    limit = _time_limit(problem)
    runs = []
    for seed in seeds:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            out = plan(problem, seed=seed, resolution=resolution)
        runs.append((seed, out.solved, round(out.result.solve_time, 3), out.result.status.name))
        assert out.result.solve_time <= limit * 1.05 + 0.05
    return sum(r[1] for r in runs), runs


def plannable() -> list[str]:
    out = []
    for name in problems():
        if name in MISSING_UPSTREAM or name in COLLIDING_QUERY:
            continue
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            if supported(load_problem(DEMOS / name)):
                out.append(name)
    return out


def test_colliding_query_is_refused():
    for name, which in COLLIDING_QUERY.items():
        with pytest.raises(QueryError) as e:
            plan(load_problem(DEMOS / name), seed=1)
        assert f"the query {which} is in collision" in str(e.value)


@pytest.mark.parametrize("name", ["chess/OMPL_RRTconnect_chess_ur3_gripper_2_simple.xml",
                                  "Tiago_warehouse/tiago_warehouse_counterABC.xml"])
def test_a_sample_of_problems_solves(name):
    solved, runs = _solve_rate(name, [1, 2])
    assert solved == 2, runs


@pytest.mark.slow
@pytest.mark.parametrize("name", plannable())
def test_solves_within_its_own_time_in_9_of_10_runs(name):
    solved, runs = _solve_rate(name, range(1, 11), SWEEP_RESOLUTION)
    assert solved >= 9, runs
