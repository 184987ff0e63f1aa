"""Real planners on the probe and Kautham warehouse tasks: Fast Downward, kauthpy's search, Kairos."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from kauthpy.task import ground, pddl, plan_task, registry
from kauthpy.task.engine import TaskStatus
from kauthpy.task.errors import (UnknownTaskPlannerError, UnsolvableTaskError,
                                 UnsupportedFeaturesError)
from kauthpy.task.fast_downward import find_driver
from kauthpy.task.kairos import find_kairos
from kauthpy.task.plan import GroundAction

from test_task_pddl import BAR_DOMAIN, BAR_PROBLEM, PROBE, WAREHOUSE, corpus

needs_fd = pytest.mark.skipif(find_driver() is None,
                              reason="up-fast-downward is not installed (pip install up-fast-downward)")
needs_kairos = pytest.mark.skipif(find_kairos() is None,
                                  reason="kairos-planner is not installed (pip install kairos-planner)")

CLASSICAL = [pytest.param(None, None, id="probe-classical"),
             pytest.param("manipulationdomain.pddl", "manipulation_problem_picklist", id="picklist"),
             pytest.param("manipulationdomain.pddl", "manipulation_problem_warehouse_can", id="redcan")]
PLANNERS = [pytest.param("fast-downward", marks=needs_fd),
            pytest.param("fast-downward-opt", marks=needs_fd),
            "kauthpy-gbfs", "kauthpy-astar", "kauthpy-bfs",
            pytest.param("kairos", marks=needs_kairos)]

UNSOLVABLE = """(define (problem stuck) (:domain kitchen-classical)
  (:objects tiago - robot counterA counterB - location can1 - item)
  (:init (at tiago counterA) (busy counterA) (busy counterB) (handempty tiago) (obj-at can1 counterB))
  (:goal (holding tiago can1)))"""


def files(dname, pname) -> tuple[Path, Path]:
    if dname is None:
        return corpus(PROBE / "classical_domain.pddl"), corpus(PROBE / "classical_problem.pddl")
    return corpus(WAREHOUSE / dname), corpus(WAREHOUSE / pname)


@pytest.mark.parametrize("planner", PLANNERS)
@pytest.mark.parametrize("dname, pname", CLASSICAL)
def test_classical_tasks_are_solved_and_the_plans_validate(planner, dname, pname):
    dfile, pfile = files(dname, pname)
    result = registry.get(planner).solve(dfile, pfile, time_limit=60)
    assert result.solved, result.message
    domain, problem = pddl.load(dfile, pfile)
    assert ground.validate_plan(domain, problem, result.plan) == []
    if planner in ("fast-downward-opt", "kauthpy-astar", "kauthpy-bfs"):
        assert result.status is TaskStatus.SOLVED_OPTIMALLY
        assert len(result.plan) == {"probe-classical": 7, "manipulation_problem_picklist": 11,
                                    "manipulation_problem_warehouse_can": 4}[pname or "probe-classical"]


@pytest.mark.parametrize("planner", PLANNERS)
def test_unsolvable_task_is_reported_as_unsolvable(planner, tmp_path):
    problem = tmp_path / "stuck.pddl"
    problem.write_text(UNSOLVABLE)
    result = registry.get(planner).solve(corpus(PROBE / "classical_domain.pddl"), problem, 60)
    assert result.status is TaskStatus.UNSOLVABLE_PROVEN, result.message
    with pytest.raises(UnsolvableTaskError) as info:
        result.raise_for_status()
    assert info.value.exit_code == 1


@pytest.mark.parametrize("planner", PLANNERS)
def test_own_domain_with_constants_equality_and_negative_preconditions(planner):
    domain = pddl.parse_domain(BAR_DOMAIN, "bar.pddl")
    problem = pddl.parse_problem(BAR_PROBLEM, domain, "bar_problem.pddl")
    assert {"typing", "negative-preconditions", "equality"} <= pddl.features(domain, problem)
    result = registry.get(planner).solve(domain, problem, 60)
    assert result.solved, result.message
    assert ground.validate_plan(domain, problem, result.plan) == []
    assert GroundAction("prepare_drink", ("glass1",)) in result.plan.actions


@needs_kairos
@pytest.mark.parametrize("name", ["temporal", "temporal_noforall", "temporal_prop"])
def test_kairos_temporal_probe_gives_a_valid_concurrent_plan(name):
    dfile, pfile = corpus(PROBE / f"{name}_domain.pddl"), corpus(PROBE / f"{name}_problem.pddl")
    result = registry.get("kairos").solve(dfile, pfile, 30)
    assert result.solved and result.plan.temporal
    assert [t.start for t in result.plan.timed] == [0.0, 0.0]         # human and robot at once
    domain, problem = pddl.load(dfile, pfile)
    assert ground.validate_plan(domain, problem, result.plan) == []
    assert sorted(map(str, result.plan.actions)) == ["(assemble human fine)", "(assemble robot heavy)"]


@needs_kairos
@pytest.mark.parametrize("name", ["numeric", "numeric_noforall"])
def test_kairos_numeric_probe(name):
    dfile, pfile = corpus(PROBE / f"{name}_domain.pddl"), corpus(PROBE / f"{name}_problem.pddl")
    result = plan_task(dfile, pfile, planner="kairos", time_limit=30)
    assert sorted(map(str, result.plan.actions)) == ["(assemble human fine)", "(assemble robot heavy)"]


def test_kauthpy_search_plans_numeric_capabilities():
    dfile, pfile = corpus(PROBE / "numeric_domain.pddl"), corpus(PROBE / "numeric_problem.pddl")
    result = plan_task(dfile, pfile, planner="kauthpy-gbfs")
    assert sorted(map(str, result.plan.actions)) == ["(assemble human fine)", "(assemble robot heavy)"]


@needs_fd
def test_unsupported_features_give_a_planner_by_feature_table():
    dfile, pfile = corpus(PROBE / "temporal_domain.pddl"), corpus(PROBE / "temporal_problem.pddl")
    result = registry.get("fast-downward").solve(dfile, pfile, 10)
    assert result.status is TaskStatus.UNSUPPORTED
    with pytest.raises(UnsupportedFeaturesError) as info:
        result.raise_for_status()
    text = str(info.value)
    assert "durative-actions" in text and "numeric" in text
    table = [row for row in text.splitlines() if row.startswith(("fast-downward ", "kairos "))]
    assert any("NO" in row for row in table)


def test_choose_picks_by_features():
    classical = registry.choose(frozenset({"strips", "typing", "negative-preconditions"}))
    assert classical.name == ("fast-downward" if find_driver() else "kauthpy-gbfs")
    if find_kairos():
        assert registry.choose(frozenset({"strips", "durative-actions"})).name == "kairos"
    with pytest.raises(UnsupportedFeaturesError) as info:
        registry.choose(frozenset({"strips", "quantum-effects"}))
    assert "quantum-effects" in str(info.value) and "kauthpy-gbfs" in str(info.value)


def test_registry_names_and_errors():
    assert set(registry.PLANNERS) >= {"fast-downward", "kauthpy-gbfs", "kairos"}
    with pytest.raises(UnknownTaskPlannerError) as info:
        registry.get("lama")
    assert "fast-downward" in str(info.value)
    for name, value in registry.available().items():
        assert isinstance(value, (str, registry.TaskPlanner)), name


def test_plan_task_default_planner_and_validation():
    dfile = corpus(WAREHOUSE / "manipulationdomain.pddl")
    result = plan_task(dfile, corpus(WAREHOUSE / "manipulation_problem_warehouse_can"), time_limit=60)
    assert result.planner in ("fast-downward", "kauthpy-gbfs")
    assert [a.name for a in result.plan.actions] == ["move", "pick", "move", "place"]


def _won_task(name: str, actions: str, objects: int, init: str = ""):
    """A domain over (on ?x) and (won) with the given actions, and a problem of `objects` objects s0, s1, ...
    whose goal is (won)."""
    domain = pddl.parse_domain(f"(define (domain {name}) (:predicates (on ?x) (won)) {actions})")
    objs = " ".join(f"s{i}" for i in range(objects))
    problem = pddl.parse_problem(f"(define (problem p) (:domain {name}) (:objects {objs}) (:init {init})"
                                 f" (:goal (won)))", domain)
    return domain, problem


def test_kauthpy_search_timeout(tmp_path):
    # 12 independent switches, goal unreachable: BFS must exhaust 4096 states; 0 s gives up at once
    domain, problem = _won_task("sw", "(:action flip :parameters (?x) :precondition (not (on ?x))"
                                " :effect (on ?x)) (:action unflip :parameters (?x)"
                                " :precondition (on ?x) :effect (not (on ?x)))"
                                " (:action win :parameters (?x) :precondition (and (on ?x) (not (on ?x)))"
                                " :effect (won))", 12)
    result = registry.get("kauthpy-bfs").solve(domain, problem, time_limit=0.0)
    assert result.status is TaskStatus.TIMEOUT
    assert registry.get("kauthpy-gbfs").solve(domain, problem, 0.0).status is \
        TaskStatus.UNSOLVABLE_PROVEN                     # h^FF is infinite at once


@pytest.mark.parametrize("planner", ["kauthpy-astar", "kauthpy-gbfs", "kauthpy-bfs"])
def test_kauthpy_search_time_limit_covers_grounding(planner):
    """40 objects and a 6-parameter action: 4e9 bindings to ground; the time limit stops it there."""
    import time

    domain, problem = _won_task("big", "(:action go :parameters (?a) :precondition (won) :effect (on ?a))"
                                " (:action hop :parameters (?a ?b ?c ?d ?e ?f) :precondition (on ?a)"
                                " :effect (won))", 40, init="(on s0)")
    t0 = time.monotonic()
    result = registry.get(planner).solve(domain, problem, time_limit=0.5)
    assert result.status is TaskStatus.TIMEOUT and time.monotonic() - t0 < 10.0


def test_a_planner_that_is_not_installed_is_a_clear_error(monkeypatch, tmp_path):
    from kauthpy.task import fast_downward, kairos
    from kauthpy.task.errors import PlannerNotFoundError
    monkeypatch.setattr(fast_downward, "find_driver", lambda: None)
    monkeypatch.setattr(kairos, "find_kairos", lambda: None)
    for name, package in (("fast-downward", "up-fast-downward"), ("kairos", "kairos-planner")):
        with pytest.raises(PlannerNotFoundError) as info:
            registry.get(name)
        assert name in str(info.value) and f"pip install {package}" in str(info.value)
        assert "not installed" in registry.available()[name]
    assert registry.choose(frozenset({"strips"})).name == "kauthpy-gbfs"     # the fallback
    with pytest.raises(PlannerNotFoundError):
        kairos.Kairos(executable=tmp_path / "no-kairos").solve(
            corpus(PROBE / "classical_domain.pddl"), PROBE / "classical_problem.pddl", 5)


def test_task_result_invariants():
    from kauthpy.task.engine import TaskResult
    from kauthpy.task.plan import Plan
    with pytest.raises(ValueError):
        TaskResult(TaskStatus.SOLVED_SATISFICING, None, "x", 0.0)
    with pytest.raises(ValueError):
        TaskResult(TaskStatus.TIMEOUT, Plan(), "x", 0.0)
    ok = TaskResult(TaskStatus.SOLVED_OPTIMALLY, Plan.sequential([GroundAction("a")]), "x", 0.1)
    assert ok.to_dict()["plan"] == ["(a)"] and ok.raise_for_status() is ok.plan


@needs_fd
@pytest.mark.parametrize("old, new, words", [
    (":negative-preconditions)", ":negative-preconditions :fluents)",
     "does not accept the requirement :fluents"),
    (":negative-preconditions)", ":negative-preconditions :durative-actions :preferences)",
     "does not accept the requirement :durative-actions"),
])
def test_fast_downward_names_a_requirement_it_refuses_before_it_runs(tmp_path, old, new, words):
    """Declared but unused, still fatal to FD's translator: refused with the domain file named, while
    kauthpy's own search plans the same task."""
    dfile = tmp_path / "domain.pddl"
    text = corpus(PROBE / "classical_domain.pddl").read_text()
    assert old in text
    dfile.write_text(text.replace(old, new))
    pfile = corpus(PROBE / "classical_problem.pddl")
    result = registry.get("fast-downward").solve(dfile, pfile, 60)
    assert result.status is TaskStatus.UNSUPPORTED and words in result.message
    assert result.error.file == str(dfile) and "kauthpy-gbfs" in result.message
    assert registry.get("kauthpy-gbfs").solve(dfile, pfile, 60).solved


@needs_fd
def test_fast_downward_refuses_a_metric_other_than_total_cost_and_plans_an_empty_goal(tmp_path):
    pfile = tmp_path / "problem.pddl"
    text = corpus(PROBE / "classical_problem.pddl").read_text().rstrip()
    assert text.endswith(")")
    pfile.write_text(text[:-1] + "\n  (:metric minimize (total-time)))\n")
    dfile = corpus(PROBE / "classical_domain.pddl")
    result = registry.get("fast-downward").solve(dfile, pfile, 60)
    assert result.status is TaskStatus.UNSUPPORTED and "(:metric minimize (total-cost))" in result.message
    assert result.error.file == str(pfile) and result.error.line == len(text.splitlines()) + 1
    empty = tmp_path / "empty.pddl"
    empty.write_text(re.sub(r"\(:goal .*?\)\)\s*\)\s*$", "(:goal (and)))", text + "\n", flags=re.S))
    for name in ("fast-downward", "kauthpy-gbfs"):
        result = registry.get(name).solve(dfile, empty, 60)
        assert result.solved and len(result.plan) == 0, result.message


def test_a_component_killed_at_its_cpu_limit_is_a_timeout_not_a_crash():
    from kauthpy.task.fast_downward import XCPU_EXIT, FastDownward

    assert XCPU_EXIT == 232                     # what the driver returns when translate gets SIGXCPU
    assert FastDownward().status(XCPU_EXIT, None, "translate exit code: -24") is TaskStatus.TIMEOUT
