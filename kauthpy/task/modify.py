"""Modified tasks for the TAMP loop: a new initial state, forbidden grounded actions, validation.

`forbid` compiles "never use (pick tiago can1 countera)" into the PDDL itself: each affected
schema gets a `kauthpy_forbidden_<action>` predicate over its parameters as a negative
precondition, and the forbidden groundings become facts of the initial state. Every planner that
supports negative preconditions (Fast Downward, Kairos, kauthpy's search) then plans around them,
with no planner-specific option.
"""

from __future__ import annotations

import dataclasses
from typing import Iterable

from .errors import InvalidPlanError
from .ground import Issue, State, validate_plan
from .pddl import (And, Action, Atom, Domain, FluentInit, FHead, Name, Not, Num,
                   Predicate, Problem, Timed, TypedName, check_domain, check_problem, spelled)
from .plan import GroundAction, Plan

FORBIDDEN_PREFIX = "kauthpy_forbidden_"


def _fact(item) -> tuple:
    if isinstance(item, Atom):
        return (item.predicate,) + item.args
    if isinstance(item, str):
        words = item.strip().strip("()").split()
        return tuple(w.lower() for w in words)
    return tuple(str(x).lower() for x in item)


def with_initial_state(problem: Problem, facts: State | Iterable, values: dict | None = None,
                       domain: Domain | None = None) -> Problem:
    """The problem with its :init replaced by these facts (a State, tuples, Atoms or '(p a)').

    Numeric fluents keep their values unless `values` (fluent tuple -> number) or a State with
    values is given. With `domain`, the new problem is checked against it.
    """
    if isinstance(facts, State):
        values = dict(facts.values) if values is None and facts.values else values
        facts = facts.facts
    atoms = [Atom(f[0], tuple(f[1:])) for f in sorted(_fact(x) for x in facts)]
    if values is None:
        numeric = [el for el in problem.init if isinstance(el, FluentInit)]
    else:
        numeric = [FluentInit(FHead(k[0], tuple(k[1:])), Num(v)) for k, v in sorted(values.items())]
    out = dataclasses.replace(problem, init=tuple(atoms) + tuple(numeric))
    return check_problem(out, domain) if domain is not None else out


def with_goal(problem: Problem, goal) -> Problem:
    """The problem with another goal formula."""
    return dataclasses.replace(problem, goal=goal)


def forbidden_predicate(action: str) -> str:
    """The predicate name that marks forbidden groundings of `action`."""
    return FORBIDDEN_PREFIX + action.lower().replace("-", "_")


def _guard(schema) -> Not:
    return Not(Atom(Name(forbidden_predicate(schema.name)), tuple(p.name for p in schema.parameters)))


def _add_guard(schema):
    guard = _guard(schema)
    if isinstance(schema, Action):
        pre = schema.precondition
        parts = (pre.args if isinstance(pre, And) else (pre,) if pre is not None else ())
        if guard in parts:
            return schema
        return dataclasses.replace(schema, precondition=And(parts + (guard,)))
    timed = Timed("start", guard)
    cond = schema.condition
    parts = (cond.args if isinstance(cond, And) else (cond,) if cond is not None else ())
    if timed in parts:
        return schema
    return dataclasses.replace(schema, condition=And(parts + (timed,)))


def forbid(domain: Domain, problem: Problem,
           actions: Iterable[GroundAction]) -> tuple[Domain, Problem]:
    """(domain', problem') in which these grounded actions can never be applied."""
    actions = list(actions)
    for a in actions:
        schema = domain.action(a.name)
        if schema is None:
            raise InvalidPlanError(f"cannot forbid {a}: the domain has no action {a.name!r}",
                                   file=domain.file)
        if len(a.args) != len(schema.parameters):
            raise InvalidPlanError(f"cannot forbid {a}: {a.name} takes {len(schema.parameters)} "
                                   f"arguments", file=domain.file)
    names = {a.name for a in actions}
    predicates = list(domain.predicates)
    schemas = []
    for schema in domain.actions:
        if schema.name in names:
            pred = forbidden_predicate(schema.name)
            if domain.predicate(pred) is None:
                params = tuple(TypedName(p.name, p.type) for p in schema.parameters)
                predicates.append(Predicate(Name(pred), params))
            schema = _add_guard(schema)
        schemas.append(schema)
    reqs = domain.requirements
    if reqs and ":negative-preconditions" not in reqs and ":adl" not in reqs:
        reqs = reqs + (":negative-preconditions",)
    new_domain = check_domain(dataclasses.replace(domain, requirements=reqs,
                                                  predicates=tuple(predicates),
                                                  actions=tuple(schemas)))
    facts = [Atom(Name(forbidden_predicate(a.name)), a.args) for a in actions]
    init = problem.init + tuple(f for f in dict.fromkeys(facts) if f not in problem.init)
    new_problem = check_problem(dataclasses.replace(problem, init=init), new_domain)
    return new_domain, new_problem


def forbidden(problem: Problem) -> list[GroundAction]:
    """The grounded actions a problem made by `forbid` forbids."""
    return [GroundAction(el.predicate[len(FORBIDDEN_PREFIX):], el.args) for el in problem.init
            if isinstance(el, Atom) and el.predicate.startswith(FORBIDDEN_PREFIX)]


def replan_task(domain: Domain, problem: Problem, state: State | Iterable,
                forbidden_actions: Iterable[GroundAction] = ()) -> tuple[Domain, Problem]:
    """The task to plan again from `state` with some grounded actions forbidden."""
    return forbid(domain, with_initial_state(problem, state), forbidden_actions)


def validate(domain: Domain, problem: Problem, plan: Plan, *, file: str | None = None) -> list[Issue]:
    """The issues of a plan against its task (empty when valid); see ground.validate_plan."""
    return validate_plan(domain, problem, plan, file=file)


def check_plan(domain: Domain, problem: Problem, plan: Plan, *, planner: str = "",
               file: str | None = None) -> Plan:
    """The plan when it is valid, else InvalidPlanError naming the first failing step."""
    issues = validate(domain, problem, plan, file=file)
    if issues:
        who = f" from task planner {planner}" if planner else ""
        raise InvalidPlanError(f"the plan{who} is invalid: {issues[0].message}",
                               file=file or problem.file, issues=issues)
    return plan


__all__ = ["with_initial_state", "with_goal", "forbid", "forbidden", "forbidden_predicate",
           "replan_task", "validate", "check_plan", "spelled"]
