"""IPC plans: parsing Kautham's .ff and planners' files; validation independent of any planner."""

from __future__ import annotations

import pytest

from kauthpy.errors import FormatError
from kauthpy.task import ground, pddl
from kauthpy.task.plan import GroundAction, Plan, TimedAction, load_plan, parse_plan, write_plan

from test_task_pddl import BAR_DOMAIN, BAR_PROBLEM, PROBE, WAREHOUSE, WAREHOUSE_PROBLEMS, corpus


def test_sequential_plan_case_comments_and_cost():
    text = "; a comment\n(PICK Tiago RedCan CounterB)\n\n  (move tiago counterb counterc)  \n; cost = 2 (unit cost)\n"
    plan = parse_plan(text)
    assert plan.actions == (GroundAction("pick", ("tiago", "redcan", "counterb")),
                            GroundAction("move", ("tiago", "counterb", "counterc")))
    assert plan.cost == 2 and not plan.temporal
    assert parse_plan(write_plan(plan)) == plan


def test_temporal_plan_sorted_by_start():
    text = ("; makespan = 5.000\n0.000: (assemble robot heavy) [4.000]\n"
            "0.0000: (ASSEMBLE human fine)  [5.000]\n3.00300: (move r a b) [1.00000]\n")
    plan = parse_plan(text)
    assert plan.temporal and plan.makespan == pytest.approx(5.0)
    assert plan.timed[2] == TimedAction(3.003, GroundAction("move", ("r", "a", "b")), 1.0)
    assert parse_plan(write_plan(plan)) == plan


@pytest.mark.parametrize("text, line", [("(move a b)\nmove a b\n", 2), ("0.0: (a) [1]\n(b)\n", 2),
                                        ("()\n", 1)])
def test_bad_plan_lines_are_format_errors(text, line):
    with pytest.raises(FormatError) as info:
        parse_plan(text, "plan.txt")
    assert info.value.line == line and info.value.file == "plan.txt"


@pytest.mark.parametrize("name", WAREHOUSE_PROBLEMS)
def test_kautham_ff_plans_validate_against_their_problems(name):
    domain = pddl.load_domain(corpus(WAREHOUSE / "manipulationdomain.pddl"))
    problem = pddl.load_problem(corpus(WAREHOUSE / name), domain)
    plan = load_plan(corpus(WAREHOUSE / f"{name}.ff"))
    assert plan.actions[0].name in ("pick", "move") and plan.actions[0].args[0] == "tiago"
    assert ground.validate_plan(domain, problem, plan) == []


def test_validation_reports_the_failing_precondition_and_the_unreached_goal():
    domain = pddl.load_domain(corpus(WAREHOUSE / "manipulationdomain.pddl"))
    problem = pddl.load_problem(corpus(WAREHOUSE / "manipulation_problem_warehouse_can"), domain)
    plan = load_plan(WAREHOUSE / "manipulation_problem_warehouse_can.ff")
    skipped = Plan.sequential(plan.actions[1:])
    [issue] = ground.validate_plan(domain, problem, skipped)
    assert issue.step == 1 and "(at tiago counterb) is false" in issue.message
    [issue] = ground.validate_plan(domain, problem, Plan.sequential(plan.actions[:-1]))
    assert issue.element == "goal" and "(in redcan counterc) is false" in issue.message
    bad = Plan.sequential([GroundAction("fly", ("tiago",))])
    assert "unknown action 'fly'" in ground.validate_plan(domain, problem, bad)[0].message
    bad = Plan.sequential([GroundAction("move", ("redcan", "countera", "counterb"))])
    assert "?rob must be a robot" in ground.validate_plan(domain, problem, bad)[0].message
    bad = Plan.sequential([GroundAction("move", ("tiago", "countera"))])
    assert "takes 3 arguments" in ground.validate_plan(domain, problem, bad)[0].message


def test_negative_preconditions_equality_constants_in_validation():
    domain = pddl.parse_domain(BAR_DOMAIN)
    problem = pddl.parse_problem(BAR_PROBLEM, domain)
    from kauthpy.task.modify import with_initial_state
    looped = with_initial_state(problem, ground.initial_state(domain, problem).facts
                                | {("connected", "home", "home")}, domain=domain)
    same = Plan.sequential([GroundAction("move", ("home", "home"))])
    [issue] = ground.validate_plan(domain, looped, same)
    assert "home and home are equal" in issue.message
    steps = ["(move home shelf)", "(pick left-hand glass1 shelf)", "(move shelf preparation-table)",
             "(prepare_drink glass1)"]
    [issue] = ground.validate_plan(domain, problem, parse_plan("\n".join(steps)))
    assert issue.step == 4 and "(obj-at glass1 preparation-table) is false" in issue.message


def test_numeric_and_temporal_plans_validate():
    d, p = pddl.load(corpus(PROBE / "numeric_domain.pddl"), PROBE / "numeric_problem.pddl")
    assert ground.validate_plan(d, p, parse_plan("(assemble robot heavy)\n(assemble human fine)")) == []
    [issue] = ground.validate_plan(d, p, parse_plan("(assemble robot fine)"))
    assert "for ?c = dexterity" in issue.message and "3 >= 8" in issue.message
    d, p = pddl.load(corpus(PROBE / "temporal_domain.pddl"), PROBE / "temporal_problem.pddl")
    good = "0.000: (assemble robot heavy) [4.000]\n0.000: (assemble human fine) [5.000]"
    assert ground.validate_plan(d, p, parse_plan(good)) == []
    [issue] = ground.validate_plan(d, p, parse_plan("0.0: (assemble robot heavy) [3.0]\n"
                                                    "0.0: (assemble human fine) [5.0]"))
    assert "violates :duration" in issue.message
    [issue] = ground.validate_plan(d, p, parse_plan("0.0: (assemble robot heavy) [4.0]\n"
                                                    "1.0: (assemble robot heavy) [4.0]\n"))
    assert issue.step == 2 and "at start condition fails" in issue.message
    [issue] = ground.validate_plan(d, p, parse_plan("0.0: (assemble robot heavy) [4.0]"))
    assert "(done fine) is false" in issue.message
    d, p = pddl.load(corpus(PROBE / "temporal_prop_domain.pddl"), PROBE / "temporal_prop_problem.pddl")
    [issue] = ground.validate_plan(d, p, parse_plan("0.0: (assemble human heavy) [5.0]"))
    assert "over all" in issue.message or "at start" in issue.message


def test_grounding_prunes_statics_and_splits_disjunctions():
    domain = pddl.parse_domain(BAR_DOMAIN)
    problem = pddl.parse_problem(BAR_PROBLEM, domain)
    task = ground.ground(domain, problem)
    moves = [op.action for op in task.operators if op.action.name == "move"]
    assert GroundAction("move", ("home", "shelf")) in moves
    assert GroundAction("move", ("home", "table1")) not in moves       # not connected: static
    assert all(a.args[0] != a.args[1] for a in moves)                  # equality
    state = task.init
    op = next(o for o in task.operators if o.action == GroundAction("move", ("home", "shelf")))
    assert ground.applicable(op, state)
    after = ground.apply(op, state)
    assert ("at", "shelf") in after.facts and ("at", "home") not in after.facts
    text = """(define (domain d) (:requirements :adl) (:predicates (p ?x) (q ?x) (r))
      (:action a :parameters (?x) :precondition (or (p ?x) (q ?x))
        :effect (and (r) (forall (?y) (when (p ?y) (not (p ?y)))))))"""
    d2 = pddl.parse_domain(text)
    p2 = pddl.parse_problem("(define (problem x) (:domain d) (:objects o1 o2) (:init (p o1) (q o2))"
                            " (:goal (and (r) (not (p o1)))))", d2)
    task = ground.ground(d2, p2)
    assert len([o for o in task.operators if o.action.args == ("o1",)]) == 1
    op = next(o for o in task.operators if o.action.args == ("o2",))
    assert len(op.conditional) == 2
    after = ground.apply(op, task.init)
    assert ("p", "o1") not in after.facts and ("r",) in after.facts and task.goal_reached(after)
