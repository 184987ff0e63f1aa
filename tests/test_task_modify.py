"""Modified tasks for backtracking: forbidden grounded actions, a new initial state, replanning."""

from __future__ import annotations

import pytest

from kauthpy.task import ground, pddl, registry
from kauthpy.task.errors import InvalidPlanError
from kauthpy.task.modify import (check_plan, forbid, forbidden, forbidden_predicate, replan_task,
                                 with_initial_state)
from kauthpy.task.plan import GroundAction, Plan

from test_task_planners import PLANNERS, needs_kairos
from test_task_pddl import PROBE, WAREHOUSE, corpus


def warehouse():
    domain = pddl.load_domain(corpus(WAREHOUSE / "manipulationdomain.pddl"))
    return domain, pddl.load_problem(corpus(WAREHOUSE / "manipulation_problem_warehouse_can"), domain)


@pytest.mark.parametrize("planner", PLANNERS)
def test_forbidding_a_grounded_action_gives_a_different_valid_plan(planner):
    domain, problem = warehouse()
    first = registry.get(planner).solve(domain, problem, 60).raise_for_status()
    banned = next(a for a in first.actions if a.name == "move")
    d2, p2 = forbid(domain, problem, [banned])
    second = registry.get(planner).solve(d2, p2, 60).raise_for_status()
    assert banned not in second.actions and second.actions != first.actions
    assert ground.validate_plan(d2, p2, second) == []
    assert ground.validate_plan(domain, problem, second) == []         # valid in the original too
    assert forbidden(p2) == [banned]


def test_forbid_writes_plain_pddl_that_round_trips():
    domain, problem = warehouse()
    banned = GroundAction("pick", ("tiago", "redcan", "counterb"))
    d2, p2 = forbid(domain, problem, [banned])
    pred = forbidden_predicate("pick")
    text = pddl.write_domain(d2)
    assert f"(not ({pred} ?rob ?obs ?from))" in text and ":negative-preconditions" in text
    assert f"({pred} Tiago redcan counterB)" in pddl.write_problem(p2)
    again = pddl.parse_domain(text)
    assert again == d2 and pddl.parse_problem(pddl.write_problem(p2), again) == p2
    d3, p3 = forbid(d2, p2, [GroundAction("pick", ("tiago", "redcan", "countera"))])
    assert len(d3.predicates) == len(d2.predicates) and len(forbidden(p3)) == 2
    [issue] = ground.validate_plan(d2, p2, Plan.sequential([
        GroundAction("move", ("tiago", "countera", "counterb")), banned]))
    assert issue.step == 2 and pred in issue.message
    with pytest.raises(InvalidPlanError):
        forbid(domain, problem, [GroundAction("teleport", ("tiago",))])


def test_forbidding_the_only_way_makes_the_task_unsolvable():
    domain, problem = warehouse()
    d2, p2 = forbid(domain, problem, [GroundAction("pick", ("tiago", "redcan", "counterb"))])
    assert registry.get("kauthpy-gbfs").solve(d2, p2, 30).status.value == "unsolvable-proven"


@pytest.mark.parametrize("planner", PLANNERS)
def test_replan_from_the_current_state(planner):
    domain, problem = warehouse()
    done = [GroundAction("move", ("tiago", "countera", "counterb")),
            GroundAction("pick", ("tiago", "redcan", "counterb"))]
    state = ground.plan_states(domain, problem, done)[-1]
    assert ("holding", "tiago", "redcan") in state.facts
    banned = GroundAction("move", ("tiago", "counterb", "counterc"))
    d2, p2 = replan_task(domain, problem, state, [banned])
    rest = registry.get(planner).solve(d2, p2, 60).raise_for_status()
    assert banned not in rest.actions and rest.actions[-1].name == "place"
    check_plan(d2, p2, rest, planner=planner)
    full = Plan.sequential(done + list(rest.actions))
    assert ground.validate_plan(domain, problem, full) == []


def test_with_initial_state_accepts_facts_in_any_form():
    domain, problem = warehouse()
    p2 = with_initial_state(problem, ["(at tiago counterc)", ("in", "redcan", "counterc"),
                                      pddl.Atom("handempty")], domain=domain)
    assert ground.validate_plan(domain, p2, Plan.sequential([])) == []
    with pytest.raises(InvalidPlanError, match="precondition fails"):
        check_plan(domain, p2, Plan.sequential([GroundAction("move", ("tiago", "countera",
                                                                        "counterb"))]))


@needs_kairos
def test_forbid_in_a_temporal_domain_with_kairos():
    dfile, pfile = corpus(PROBE / "temporal_prop_domain.pddl"), PROBE / "temporal_prop_problem.pddl"
    domain, problem = pddl.load(dfile, pfile)
    problem = with_initial_state(problem, ground.initial_state(domain, problem).facts
                                 | {("capable", "human", "heavy")}, domain=domain)
    first = registry.get("kairos").solve(domain, problem, 30).raise_for_status()
    banned = next(a for a in first.actions if a.args[1] == "heavy")
    d2, p2 = forbid(domain, problem, [banned])
    second = registry.get("kairos").solve(d2, p2, 30).raise_for_status()
    assert banned not in second.actions and second.temporal
    assert ground.validate_plan(d2, p2, second) == []
