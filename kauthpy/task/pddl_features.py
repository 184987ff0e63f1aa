"""What a PDDL domain and problem use: the requirement-like features a planner must support."""

from __future__ import annotations

import dataclasses
from typing import Iterator

from .pddl_ast import (And, Assign, Atom, Compare, Domain, DurativeAction, Equals, Exists, FHead, Forall, Imply, Not, Num,
                       Or, Problem, Timed, TimedLiteral, When)


_QUANT = (Exists, Forall)


def walk(node) -> Iterator:
    """Every AST node under `node` (itself first), depth first."""
    yield node
    if dataclasses.is_dataclass(node) and not isinstance(node, type):
        for f in dataclasses.fields(node):
            value = getattr(node, f.name)
            if isinstance(value, tuple):
                for v in value:
                    yield from walk(v)
            elif dataclasses.is_dataclass(value):
                yield from walk(value)


def _condition_features(f, out: set[str], positive: bool = True) -> None:
    if f is None:
        return
    if isinstance(f, Not):
        if not isinstance(f.arg, (Atom, Equals, Compare)):
            out.add("disjunctive-preconditions")
        elif isinstance(f.arg, Atom):
            out.add("negative-preconditions")
        _condition_features(f.arg, out, not positive)
    elif isinstance(f, (Or, Imply)):
        out.add("disjunctive-preconditions")
        for kid in (f.args if isinstance(f, Or) else (f.cond, f.then)):
            _condition_features(kid, out, positive)
    elif isinstance(f, And):
        for a in f.args:
            _condition_features(a, out, positive)
    elif isinstance(f, (Exists, Forall)):
        out.add("existential-preconditions" if isinstance(f, Exists) == positive
                else "universal-preconditions")
        _condition_features(f.body, out, positive)
    elif isinstance(f, Equals):
        out.add("equality")
    elif isinstance(f, Compare):
        out.add("numeric")
    elif isinstance(f, Timed):
        _condition_features(f.body, out, positive)


def _effect_features(f, out: set[str], cost_functions: set[str]) -> None:
    for node in walk(f):
        if isinstance(node, When):
            out.add("conditional-effects")
            _condition_features(node.cond, out)
        elif isinstance(node, Forall):
            out.add("conditional-effects")          # universal effects: ADL, as FD calls them
        elif isinstance(node, Assign):
            if node.fluent.function in cost_functions and node.op == "increase":
                out.add("action-costs")
            else:
                out.add("numeric")


def cost_functions(domain: Domain) -> frozenset[str]:
    """Functions used only as action costs (total-cost): only increased, by numbers or static
    fluents, and read by no condition, so planners with action costs can handle them."""
    assigns = [n for n in walk(domain) if isinstance(n, Assign)]
    assigned = {n.fluent.function for n in assigns}
    read = {h.function for n in walk(domain) if isinstance(n, (Compare, Assign))
            for h in walk(n.left if isinstance(n, Compare) else n.value) if isinstance(h, FHead)}
    read |= {h.function for n in walk(domain) if isinstance(n, Compare)
             for h in walk(n.right) if isinstance(h, FHead)}
    return frozenset(
        f for f in assigned - read
        if all(n.op == "increase" and (isinstance(n.value, Num) or
                                       (isinstance(n.value, FHead) and n.value.function not in assigned))
               for n in assigns if n.fluent.function == f))


def features(domain: Domain, problem: Problem | None = None) -> frozenset[str]:
    """The PDDL features a task really uses (not what it declares): strips, typing, numeric, ..."""
    out = {"strips"}
    if domain.types or any(t.type for t in domain.constants) or \
            (problem is not None and any(o.type for o in problem.objects)):
        out.add("typing")
    costs = cost_functions(domain)
    for a in domain.actions:
        if isinstance(a, DurativeAction):
            out.add("durative-actions")
            dur = a.duration
            if isinstance(dur, And) or (isinstance(dur, Compare) and dur.op != "="):
                out.add("duration-inequalities")
            for node in walk(a.duration):
                if isinstance(node, FHead):
                    out.add("numeric")
            _condition_features(a.condition, out)
        else:
            _condition_features(a.precondition, out)
        _effect_features(a.effect, out, costs)
    if domain.derived:
        out.add("derived-predicates")
    if problem is not None:
        _condition_features(problem.goal, out)
        if any(isinstance(e, TimedLiteral) for e in problem.init):
            out.add("timed-initial-literals")
        if problem.metric is not None:
            heads = {h.function for h in walk(problem.metric.expr) if isinstance(h, FHead)}
            if heads - costs - {"total-time"}:
                out.add("numeric")
    if "numeric" in out:
        out.discard("action-costs")
    return frozenset(out)

