"""Grounding PDDL into operators with pre/add/del, applying them, and validating plans.

Two independent halves. `ground()` compiles a classical task (STRIPS, typing, constants, negative
preconditions, equality, or/imply/exists/forall preconditions, forall/when effects, numeric fluents
as conditions and effects, action costs) into a `Task` of `Operator`s whose preconditions are
conjunctions: disjunctions are split into several operators, quantifiers expanded over the
objects, static facts and static numeric fluents evaluated away, and operators unreachable in the
delete relaxation dropped. `validate_plan()` does not use that: it evaluates the lifted schemas of
the domain directly, step by step, and explains the first failure, so it checks a plan
independently of the planner that made it (and of kauthpy's own grounder). Temporal plans are
replayed as start/end happenings with at-start, over-all and at-end conditions.
"""

from __future__ import annotations

import itertools
import math
import operator as _op
from dataclasses import dataclass, field
from typing import Iterable, Iterator, Mapping

from ..errors import FormatError
from . import pddl
from .pddl import (And, Arith, Assign, Atom, Compare, Domain, DurativeAction, Equals, Exists, FHead,
                   FluentInit, Forall, Imply, Not, Num, Or, Problem, TimedLiteral, Timed, When,
                   spelled)
from .plan import GroundAction, Plan

Fact = tuple  # ("at", "tiago", "countera"); a numeric fluent key has the same shape


def fact_text(fact: Fact) -> str:
    """`(at tiago countera)`."""
    return f"({' '.join(fact)})"


@dataclass(frozen=True)
class State:
    """True facts (closed world) and the values of numeric fluents, hashable."""

    facts: frozenset = frozenset()
    values: tuple = ()                               # sorted ((fluent, value), ...)

    def value(self, fluent: Fact) -> float | None:
        return dict(self.values).get(fluent)


@dataclass(frozen=True)
class Issue:
    """One problem found by a check: file, line, element (e.g. the plan step) and message."""

    file: str | None
    line: int | None
    element: str | None
    message: str
    step: int | None = None

    def __str__(self) -> str:
        loc = ":".join(str(x) for x in (self.file, self.line) if x)
        return f"{loc}: {self.message}" if loc else self.message


# --------------------------------------------------------------------------- context

class _Context:
    """Objects by type, static predicates and functions, the initial state of one task."""

    def __init__(self, domain: Domain, problem: Problem):
        self.domain, self.problem = domain, problem
        self.types = pddl.TypeHierarchy(domain)
        self.object_types = pddl.object_types(domain, problem)
        self._by_type: dict[tuple[str, ...], tuple[str, ...]] = {}
        changed_preds, changed_funcs = set(), set()
        for node in pddl.walk(domain):
            if isinstance(node, Assign):
                changed_funcs.add(node.fluent.function)
        for a in domain.actions:
            for node in pddl.walk(a.effect):
                if isinstance(node, Atom):
                    changed_preds.add(node.predicate)
        self.changed_predicates = frozenset(changed_preds)
        self.changed_functions = frozenset(changed_funcs)
        self.derived = {d.predicate.name: d for d in domain.derived}
        facts, values = set(), {}
        for el in problem.init:
            if isinstance(el, Atom):
                facts.add((el.predicate,) + el.args)
            elif isinstance(el, FluentInit):
                if not isinstance(el.value, Num):
                    raise _unsupported("object fluents", el.line, problem.file)
                values[(el.fluent.function,) + el.fluent.args] = el.value.value
        self.timed_literals = tuple(el for el in problem.init if isinstance(el, TimedLiteral))
        self.init = State(frozenset(facts), tuple(sorted(values.items())))
        self.init_values = values

    def objects(self, types: tuple[str, ...]) -> tuple[str, ...]:
        """Every object and constant of one of these types (subtypes included)."""
        if types not in self._by_type:
            self._by_type[types] = tuple(sorted(
                o for o, ts in self.object_types.items()
                if any(t in self.types.ancestors(x) for x in ts for t in types)))
        return self._by_type[types]


def _unsupported(what: str, line: int | None, file: str | None) -> FormatError:
    from .errors import UnsupportedFeaturesError
    return UnsupportedFeaturesError(f"kauthpy's grounder does not support {what}", file=file,
                                    line=line or None, planner="kauthpy")


def _term(t: str, binding: Mapping[str, str]) -> str:
    return binding.get(t, t) if t.startswith("?") else t


_COMPARE = {"<": _op.lt, "<=": _op.le, "=": _op.eq, ">=": _op.ge, ">": _op.gt, "!=": _op.ne}
_NEGATED = {"<": ">=", "<=": ">", "=": "!=", ">=": "<", ">": "<=", "!=": "="}
_ARITH = {"+": _op.add, "-": _op.sub, "*": _op.mul, "/": _op.truediv}


def _arith(op: str, values: list[float]) -> float | None:
    if op == "-" and len(values) == 1:
        return -values[0]
    if op == "/" and values[1] == 0:
        return None
    out = values[0]
    for v in values[1:]:
        out = _ARITH[op](out, v)
    return out


# --------------------------------------------------------------------------- lifted evaluation

class _Evaluator:
    """Evaluates lifted formulas under a binding in a state; explains why one is false."""

    def __init__(self, ctx: _Context):
        self.ctx = ctx

    def value(self, e, binding, values: Mapping) -> float | None:
        if isinstance(e, Num):
            return e.value
        if isinstance(e, FHead):
            return values.get((e.function,) + tuple(_term(a, binding) for a in e.args))
        if isinstance(e, Arith):
            vs = [self.value(a, binding, values) for a in e.args]
            return None if any(v is None for v in vs) else _arith(e.op, vs)
        if isinstance(e, str) and e.startswith("?") and e in binding:
            return binding[e]
        return None

    def _fluent_text(self, e, binding) -> str:
        if isinstance(e, FHead):
            return fact_text((e.function,) + tuple(_term(a, binding) for a in e.args))
        if isinstance(e, Arith):
            return f"({e.op} {' '.join(self._fluent_text(a, binding) for a in e.args)})"
        if isinstance(e, Num):
            return pddl.format_number(e.value)
        return str(binding.get(e, e))

    def atom_true(self, a: Atom, binding, state: State, values) -> bool:
        fact = (a.predicate,) + tuple(_term(x, binding) for x in a.args)
        if fact in state.facts:
            return True
        d = self.ctx.derived.get(a.predicate)
        if d is not None:                                # derived predicates: evaluate the body
            inner = {p.name: v for p, v in zip(d.predicate.params, fact[1:])}
            return self.holds(d.body, inner, state, values)
        return False

    def holds(self, f, binding, state: State, values: Mapping) -> bool:
        if f is None:
            return True
        if isinstance(f, Atom):
            return self.atom_true(f, binding, state, values)
        if isinstance(f, Equals):
            return _term(f.left, binding) == _term(f.right, binding)
        if isinstance(f, Not):
            return not self.holds(f.arg, binding, state, values)
        if isinstance(f, And):
            return all(self.holds(a, binding, state, values) for a in f.args)
        if isinstance(f, Or):
            return any(self.holds(a, binding, state, values) for a in f.args)
        if isinstance(f, Imply):
            return not self.holds(f.cond, binding, state, values) or \
                self.holds(f.then, binding, state, values)
        if isinstance(f, (Exists, Forall)):
            test = any if isinstance(f, Exists) else all
            return test(self.holds(f.body, b, state, values) for b in self.bindings(f.params, binding))
        if isinstance(f, Compare):
            left, right = self.value(f.left, binding, values), self.value(f.right, binding, values)
            return left is not None and right is not None and _COMPARE[f.op](left, right)
        raise _unsupported(f"{type(f).__name__} in a condition", getattr(f, "line", None),
                           self.ctx.domain.file)

    def bindings(self, params, binding) -> Iterator[dict]:
        pools = [self.ctx.objects(p.types) for p in params]
        for combo in itertools.product(*pools):
            b = dict(binding)
            b.update({p.name: o for p, o in zip(params, combo)})
            yield b

    def why_not(self, f, binding, state: State, values: Mapping) -> str:
        """A short reason why `f` is false (assumes it is)."""
        if isinstance(f, Atom):
            return f"{fact_text((f.predicate,) + tuple(_term(x, binding) for x in f.args))} is false"
        if isinstance(f, Equals):
            return f"{_term(f.left, binding)} = {_term(f.right, binding)} is false"
        if isinstance(f, Not):
            inner = f.arg
            if isinstance(inner, Atom):
                fact = (inner.predicate,) + tuple(_term(x, binding) for x in inner.args)
                return f"(not {fact_text(fact)}) is false: {fact_text(fact)} holds"
            if isinstance(inner, Equals):
                return f"{_term(inner.left, binding)} and {_term(inner.right, binding)} are equal"
            return f"(not ...) is false on line {getattr(f, 'line', '?')}"
        if isinstance(f, And):
            bad = next(a for a in f.args if not self.holds(a, binding, state, values))
            return self.why_not(bad, binding, state, values)
        if isinstance(f, Or):
            return "none of the alternatives holds: " + "; ".join(
                self.why_not(a, binding, state, values) for a in f.args)
        if isinstance(f, Imply):
            return self.why_not(f.then, binding, state, values) + " although the condition holds"
        if isinstance(f, Forall):
            for b in self.bindings(f.params, binding):
                if not self.holds(f.body, b, state, values):
                    names = ", ".join(f"{p.name} = {b[p.name]}" for p in f.params)
                    return f"for {names}: {self.why_not(f.body, b, state, values)}"
        if isinstance(f, Exists):
            return f"no {', '.join(p.name for p in f.params)} makes the condition on line {f.line} true"
        if isinstance(f, Compare):
            left, right = self.value(f.left, binding, values), self.value(f.right, binding, values)
            text = f"({f.op} {self._fluent_text(f.left, binding)} {self._fluent_text(f.right, binding)})"
            if left is None or right is None:
                return f"{text} has an undefined fluent"
            return f"{text} is false: {pddl.format_number(left)} {f.op} {pddl.format_number(right)}"
        return "the condition is false"

    def effects(self, f, binding, state: State, values, out: "_Delta") -> None:
        """Collect the effects of `f` (conditions read in `state`) into `out`."""
        if f is None:
            return
        if isinstance(f, Atom):
            out.add.add((f.predicate,) + tuple(_term(x, binding) for x in f.args))
        elif isinstance(f, Not):
            a = f.arg
            out.delete.add((a.predicate,) + tuple(_term(x, binding) for x in a.args))
        elif isinstance(f, And):
            for a in f.args:
                self.effects(a, binding, state, values, out)
        elif isinstance(f, Forall):
            for b in self.bindings(f.params, binding):
                self.effects(f.body, b, state, values, out)
        elif isinstance(f, When):
            if self.holds(f.cond, binding, state, values):
                self.effects(f.effect, binding, state, values, out)
        elif isinstance(f, Assign):
            fluent = (f.fluent.function,) + tuple(_term(a, binding) for a in f.fluent.args)
            out.numeric.append((f.op, fluent, self.value(f.value, binding, values), f.line))
        else:
            raise _unsupported(f"{type(f).__name__} in an effect", getattr(f, "line", None),
                               self.ctx.domain.file)


@dataclass
class _Delta:
    add: set = field(default_factory=set)
    delete: set = field(default_factory=set)
    numeric: list = field(default_factory=list)


_UPDATE = {"assign": lambda old, v: v, "increase": _op.add, "decrease": _op.sub,
           "scale-up": _op.mul, "scale-down": lambda old, v: None if v == 0 else old / v}


def _apply_delta(state: State, delta: _Delta) -> tuple[State, str | None]:
    """Delete, then add; numeric updates from the old values. Returns (state, error)."""
    old = dict(state.values)
    new = dict(old)
    for op, fluent, value, _line in delta.numeric:
        if value is None:
            return state, f"the value for {fact_text(fluent)} is undefined"
        if op == "assign":
            new[fluent] = value
            continue
        if old.get(fluent) is None:
            return state, f"{op} of {fact_text(fluent)}, which has no value"
        result = _UPDATE[op](old[fluent], value)
        if result is None:
            return state, f"{op} of {fact_text(fluent)} divides by zero"
        new[fluent] = result
    facts = (state.facts - frozenset(delta.delete)) | frozenset(delta.add)
    return State(frozenset(facts), tuple(sorted(new.items()))), None


# --------------------------------------------------------------------------- plan validation

def _binding(ctx: _Context, action: GroundAction) -> tuple:
    """(schema, binding) for a plan step, or raise _StepError with the reason."""
    schema = ctx.domain.action(action.name)
    if schema is None:
        raise _StepError(f"unknown action {action.name!r} (the domain has "
                         f"{', '.join(a.name for a in ctx.domain.actions) or 'none'})")
    if len(action.args) != len(schema.parameters):
        raise _StepError(f"{action.name} takes {len(schema.parameters)} arguments, found "
                         f"{len(action.args)}")
    binding = {}
    for param, arg in zip(schema.parameters, action.args):
        if arg not in ctx.object_types:
            raise _StepError(f"{arg!r} is not an object of the problem")
        if not ctx.types.subtype(ctx.object_types[arg], param.types):
            raise _StepError(f"{arg} is a {' or '.join(ctx.object_types[arg])}, but "
                             f"{param.name} must be a {' or '.join(param.types)}")
        binding[param.name] = arg
    return schema, binding


class _StepError(Exception):
    pass


def _goal_issue(ctx, ev, state, file) -> list[Issue]:
    values = dict(state.values)
    if ctx.problem.goal is not None and not ev.holds(ctx.problem.goal, {}, state, values):
        reason = ev.why_not(ctx.problem.goal, {}, state, values)
        return [Issue(file, None, "goal", f"the plan ends without reaching the goal: {reason}")]
    return []


def _validate_sequential(ctx: _Context, plan: Plan, file) -> list[Issue]:
    ev = _Evaluator(ctx)
    state = ctx.init
    for i, action in enumerate(plan.actions, 1):
        where = f"step {i} {action}"
        try:
            schema, binding = _binding(ctx, action)
        except _StepError as e:
            return [Issue(file, None, str(action), f"{where}: {e}", i)]
        if isinstance(schema, DurativeAction):
            return [Issue(file, None, str(action), f"{where}: {action.name} is a durative action; "
                          "the plan needs start times and durations", i)]
        values = dict(state.values)
        if not ev.holds(schema.precondition, binding, state, values):
            reason = ev.why_not(schema.precondition, binding, state, values)
            return [Issue(file, None, str(action), f"{where}: precondition fails: {reason}", i)]
        delta = _Delta()
        ev.effects(schema.effect, binding, state, values, delta)
        state, error = _apply_delta(state, delta)
        if error:
            return [Issue(file, None, str(action), f"{where}: {error}", i)]
    return _goal_issue(ctx, ev, state, file)


def _split_timed(f, when: str) -> list:
    """The parts of a durative condition/effect that belong to 'start', 'end' or 'all'."""
    if f is None:
        return []
    if isinstance(f, And):
        return [x for a in f.args for x in _split_timed(a, when)]
    if isinstance(f, Timed):
        return [f.body] if f.when == when else []
    if isinstance(f, Forall):
        return [Forall(f.params, And(tuple(parts)), f.line)
                for parts in [_split_timed(f.body, when)] if parts]
    if isinstance(f, When):
        raise _unsupported("conditional effects in durative actions", f.line, None)
    raise _unsupported(f"an untimed {type(f).__name__} in a durative action",
                       getattr(f, "line", None), None)


def _validate_temporal(ctx: _Context, plan: Plan, file, epsilon: float = 1e-9) -> list[Issue]:
    ev = _Evaluator(ctx)
    steps = []
    for i, t in enumerate(plan.timed, 1):
        where = f"step {i} {t.action} at {t.start:g}"
        try:
            schema, binding = _binding(ctx, t.action)
        except _StepError as e:
            return [Issue(file, None, str(t.action), f"{where}: {e}", i)]
        if isinstance(schema, DurativeAction):
            if t.duration is None:
                return [Issue(file, None, str(t.action), f"{where}: no [duration] given", i)]
            binding = {**binding, "?duration": t.duration}
        steps.append((t, schema, binding))
    events = []
    for i, (t, schema, binding) in enumerate(steps):
        if isinstance(schema, DurativeAction):
            events.append((t.start, 1, i, "start"))
            events.append((t.start + t.duration, 0, i, "end"))
        else:
            events.append((t.start, 1, i, "instant"))
    for el in ctx.timed_literals:
        events.append((el.time, -1, el, "literal"))
    events.sort(key=lambda e: (e[0], e[1], e[2] if isinstance(e[2], int) else -1))
    state = ctx.init
    active: dict[int, list] = {}
    for time, _, i, kind in events:
        if kind == "literal":
            delta = _Delta()
            ev.effects(i.literal, {}, state, dict(state.values), delta)
            state, _ = _apply_delta(state, delta)
        else:
            t, schema, binding = steps[i]
            where = f"step {i + 1} {t.action}"
            values = dict(state.values)
            if kind == "instant":
                conds, effects = [schema.precondition], [schema.effect]
            else:
                conds = _split_timed(schema.condition, kind)
                effects = _split_timed(schema.effect, kind)
                if kind == "start" and schema.duration is not None and \
                        not ev.holds(schema.duration, binding, state, values):
                    reason = ev.why_not(schema.duration, binding, state, values)
                    return [Issue(file, None, str(t.action), f"{where}: duration "
                                  f"{t.duration:g} violates :duration: {reason}", i + 1)]
                if kind == "end":
                    active.pop(i, None)
            for c in conds:
                if not ev.holds(c, binding, state, values):
                    reason = ev.why_not(c, binding, state, values)
                    label = {"start": "at start", "end": "at end", "instant": "precondition"}[kind]
                    return [Issue(file, None, str(t.action), f"{where} at {time:g}: {label} "
                                  f"condition fails: {reason}", i + 1)]
            delta = _Delta()
            for e in effects:
                ev.effects(e, binding, state, values, delta)
            state, error = _apply_delta(state, delta)
            if error:
                return [Issue(file, None, str(t.action), f"{where}: {error}", i + 1)]
            if kind == "start":
                active[i] = _split_timed(schema.condition, "all")
        values = dict(state.values)
        for j, invariants in active.items():
            t, _, binding = steps[j]
            if time + epsilon >= t.start + t.duration:
                continue
            for c in invariants:
                if not ev.holds(c, binding, state, values):
                    reason = ev.why_not(c, binding, state, values)
                    return [Issue(file, None, str(t.action), f"step {j + 1} {t.action}: over all "
                                  f"condition fails at {time:g}: {reason}", j + 1)]
    return _goal_issue(ctx, ev, state, file)


def validate_plan(domain: Domain, problem: Problem, plan: Plan, *,
                  file: str | None = None) -> list[Issue]:
    """Replay the plan on the lifted domain; the first failing step (and why) or an unmet goal."""
    ctx = _Context(domain, problem)
    if plan.temporal or any(isinstance(a, DurativeAction) for a in domain.actions):
        if not plan.temporal and plan.actions:
            return [Issue(file, None, None, "the domain has durative actions; the plan needs "
                          "start times and durations (0.000: (a x) [1.000])")]
        return _validate_temporal(ctx, plan, file)
    return _validate_sequential(ctx, plan, file)


# --------------------------------------------------------------------------- grounding

@dataclass(frozen=True)
class NumCond:
    """A ground numeric comparison; `left`/`right` are ground expressions (see `_gexpr`)."""

    op: str
    left: tuple
    right: tuple

    def holds(self, values: Mapping) -> bool:
        a, b = _geval(self.left, values), _geval(self.right, values)
        return a is not None and b is not None and _COMPARE[self.op](a, b)

    def __str__(self) -> str:
        return f"({self.op} {_gtext(self.left)} {_gtext(self.right)})"


@dataclass(frozen=True)
class NumEffect:
    op: str
    fluent: Fact
    value: tuple


@dataclass(frozen=True)
class Conj:
    """A conjunction of ground literals: true facts, false facts, numeric comparisons."""

    pos: frozenset = frozenset()
    neg: frozenset = frozenset()
    num: tuple = ()

    def holds(self, state: State, values: Mapping | None = None) -> bool:
        if not self.pos <= state.facts or self.neg & state.facts:
            return False
        if self.num:
            values = dict(state.values) if values is None else values
            return all(c.holds(values) for c in self.num)
        return True


@dataclass(frozen=True)
class CondEffect:
    cond: Conj
    add: frozenset = frozenset()
    delete: frozenset = frozenset()
    num: tuple = ()


@dataclass(frozen=True)
class Operator:
    """A grounded action (one disjunct of its precondition)."""

    action: GroundAction
    pre: Conj
    add: frozenset = frozenset()
    delete: frozenset = frozenset()
    num: tuple = ()
    conditional: tuple = ()
    cost: float = 1.0

    @property
    def name(self) -> str:
        return str(self.action)


@dataclass(frozen=True)
class Task:
    """A grounded task: initial state, goal (a disjunction of conjunctions), operators."""

    init: State
    goal: tuple
    operators: tuple
    facts: frozenset
    numeric: bool = False
    domain: Domain | None = field(default=None, compare=False, repr=False)
    problem: Problem | None = field(default=None, compare=False, repr=False)

    def goal_reached(self, state: State) -> bool:
        """Whether some disjunct of the goal holds in the state."""
        values = dict(state.values) if self.numeric else None
        return any(g.holds(state, values) for g in self.goal)


def applicable(op: Operator, state: State) -> bool:
    """Whether the operator's precondition holds in the state."""
    return op.pre.holds(state)


def apply(op: Operator, state: State) -> State:
    """The successor state (conditional effects read the old state; delete before add)."""
    add, delete, num = set(op.add), set(op.delete), list(op.num)
    if op.conditional:
        values = dict(state.values)
        for ce in op.conditional:
            if ce.cond.holds(state, values):
                add |= ce.add
                delete |= ce.delete
                num.extend(ce.num)
    facts = (state.facts - delete) | add
    if not num:
        return State(frozenset(facts), state.values)
    old = dict(state.values)
    new = dict(old)
    for e in num:
        v = _geval(e.value, old)
        cur = old.get(e.fluent)
        if v is None or (cur is None and e.op != "assign"):
            new[e.fluent] = math.nan
            continue
        result = v if e.op == "assign" else _UPDATE[e.op](cur, v)
        new[e.fluent] = math.nan if result is None else result
    return State(frozenset(facts), tuple(sorted(new.items())))


def successors(task: Task, state: State) -> Iterator[tuple[Operator, State]]:
    """Every applicable operator with its successor state."""
    for op in task.operators:
        if op.pre.holds(state):
            yield op, apply(op, state)


# ground expressions: ("n", value) | ("f", fluent) | (op, e1, e2, ...)

def _geval(e: tuple, values: Mapping) -> float | None:
    if e[0] == "n":
        return e[1]
    if e[0] == "f":
        v = values.get(e[1])
        return None if v is None or (isinstance(v, float) and math.isnan(v)) else v
    vs = [_geval(x, values) for x in e[1:]]
    return None if any(v is None for v in vs) else _arith(e[0], vs)


def _gtext(e: tuple) -> str:
    if e[0] == "n":
        return pddl.format_number(e[1])
    if e[0] == "f":
        return fact_text(e[1])
    return f"({e[0]} {' '.join(_gtext(x) for x in e[1:])})"


TRUE: tuple = (frozenset(),)        # DNF of a true formula: one empty conjunction
FALSE: tuple = ()                    # DNF of a false formula: no disjunct
_MAX_DISJUNCTS = 4096


class _Grounder:
    """Compiles lifted formulas into DNF over ground literals, with statics evaluated."""

    def __init__(self, ctx: _Context, cost_functions: frozenset):
        self.ctx = ctx
        self.cost_functions = cost_functions
        self.static = {p.name for p in ctx.domain.predicates} - ctx.changed_predicates
        if ctx.derived:
            raise _unsupported("derived predicates", ctx.domain.derived[0].line, ctx.domain.file)
        if ctx.timed_literals:
            raise _unsupported("timed initial literals", ctx.timed_literals[0].line,
                               ctx.problem.file)

    def gexpr(self, e, binding) -> tuple | None:
        """A ground expression; static fluents become numbers, undefined ones None."""
        if isinstance(e, Num):
            return ("n", e.value)
        if isinstance(e, FHead):
            fluent = (e.function,) + tuple(_term(a, binding) for a in e.args)
            if e.function not in self.ctx.changed_functions:
                v = self.ctx.init_values.get(fluent)
                return None if v is None else ("n", v)
            return ("f", fluent)
        if isinstance(e, Arith):
            parts = [self.gexpr(a, binding) for a in e.args]
            if any(p is None for p in parts):
                return None
            if all(p[0] == "n" for p in parts):
                v = _arith(e.op, [p[1] for p in parts])
                return None if v is None else ("n", v)
            return (e.op, *parts)
        raise _unsupported(f"the term {e!r} in a numeric expression", None, self.ctx.domain.file)

    def dnf(self, f, binding, negated: bool = False) -> tuple:
        """Disjunctive normal form: a list of frozensets of ('+'|'-', fact) / ('n', NumCond)."""
        if f is None:
            return FALSE if negated else TRUE
        if isinstance(f, Atom):
            fact = (f.predicate,) + tuple(_term(a, binding) for a in f.args)
            if f.predicate in self.static:
                return TRUE if (fact in self.ctx.init.facts) != negated else FALSE
            return (frozenset({("-" if negated else "+", fact)}),)
        if isinstance(f, Equals):
            same = _term(f.left, binding) == _term(f.right, binding)
            return TRUE if same != negated else FALSE
        if isinstance(f, Not):
            return self.dnf(f.arg, binding, not negated)
        if isinstance(f, Imply):
            return self.dnf(Or((Not(f.cond), f.then)), binding, negated)
        if isinstance(f, (And, Or)):
            conj = isinstance(f, And) != negated
            parts = [self.dnf(a, binding, negated) for a in f.args]
            return self._and(parts) if conj else self._or(parts)
        if isinstance(f, (Exists, Forall)):
            conj = isinstance(f, Forall) != negated
            ev = _Evaluator(self.ctx)
            parts = [self.dnf(f.body, b, negated) for b in ev.bindings(f.params, binding)]
            return self._and(parts) if conj else self._or(parts)
        if isinstance(f, Compare):
            left, right = self.gexpr(f.left, binding), self.gexpr(f.right, binding)
            op = _NEGATED[f.op] if negated else f.op
            if left is None or right is None:
                return FALSE                      # undefined fluents make comparisons false
            if left[0] == "n" and right[0] == "n":
                return TRUE if _COMPARE[op](left[1], right[1]) else FALSE
            return (frozenset({("n", NumCond(op, left, right))}),)
        raise _unsupported(f"{type(f).__name__} in a condition", getattr(f, "line", None),
                           self.ctx.domain.file)

    def _or(self, parts: list) -> tuple:
        out = tuple(dict.fromkeys(d for p in parts for d in p))
        return TRUE if frozenset() in out else out

    def _and(self, parts: list) -> tuple:
        out = TRUE
        for p in parts:
            if not p:
                return FALSE
            out = tuple(dict.fromkeys(a | b for a in out for b in p if not _contradicts(a | b)))
            if len(out) > _MAX_DISJUNCTS:
                raise _unsupported(f"a precondition with more than {_MAX_DISJUNCTS} disjuncts",
                                   None, self.ctx.domain.file)
        return out

    def effects(self, f, binding, cond: frozenset, out: list) -> None:
        """Append (condition, adds, deletes, numeric effects, cost) tuples to `out`."""
        if f is None:
            return
        if isinstance(f, Atom):
            out.append((cond, {(f.predicate,) + tuple(_term(a, binding) for a in f.args)}, set(), [], 0))
        elif isinstance(f, Not):
            a = f.arg
            out.append((cond, set(), {(a.predicate,) + tuple(_term(x, binding) for x in a.args)}, [], 0))
        elif isinstance(f, And):
            for a in f.args:
                self.effects(a, binding, cond, out)
        elif isinstance(f, Forall):
            for b in _Evaluator(self.ctx).bindings(f.params, binding):
                self.effects(f.body, b, cond, out)
        elif isinstance(f, When):
            for d in self.dnf(f.cond, binding):
                if not _contradicts(cond | d):
                    self.effects(f.effect, binding, cond | d, out)
        elif isinstance(f, Assign):
            value = self.gexpr(f.value, binding)
            if f.fluent.function in self.cost_functions and value is not None and value[0] == "n":
                out.append((cond, set(), set(), [], value[1]))
                return
            fluent = (f.fluent.function,) + tuple(_term(a, binding) for a in f.fluent.args)
            out.append((cond, set(), set(), [NumEffect(f.op, fluent, value or ("n", math.nan))], 0))
        else:
            raise _unsupported(f"{type(f).__name__} in an effect", getattr(f, "line", None),
                               self.ctx.domain.file)


def _contradicts(d: frozenset) -> bool:
    return any(lit[0] == "+" and ("-", lit[1]) in d for lit in d)


def _conj(d: frozenset) -> Conj:
    return Conj(frozenset(l[1] for l in d if l[0] == "+"), frozenset(l[1] for l in d if l[0] == "-"),
                tuple(sorted((l[1] for l in d if l[0] == "n"), key=str)))


def _cost_functions(domain: Domain, problem: Problem) -> frozenset:
    """The action-cost functions (see pddl.cost_functions), unless the task is numeric anyway."""
    if "action-costs" not in pddl.features(domain, problem):
        return frozenset()
    return pddl.cost_functions(domain)


def _early_checks(pre, params, static: set) -> dict[int, list]:
    """Top-level conjuncts decided by statics or equality, keyed by their last parameter's index."""
    conjuncts = list(pre.args) if isinstance(pre, And) else ([pre] if pre is not None else [])
    index = {p.name: i for i, p in enumerate(params)}
    out: dict[int, list] = {}
    for c in conjuncts:
        inner = c.arg if isinstance(c, Not) else c
        if isinstance(inner, Equals) or (isinstance(inner, Atom) and inner.predicate in static):
            terms = inner.args if isinstance(inner, Atom) else (inner.left, inner.right)
            vars_ = [index[t] for t in terms if t in index]
            if all(t in index or not t.startswith("?") for t in terms):
                out.setdefault(max(vars_, default=-1), []).append(c)
    return out


def ground(domain: Domain, problem: Problem, *, prune: bool = True, tick=None) -> Task:
    """Ground a classical (or simple numeric) task into operators; see the module docstring.
    tick: called at every parameter binding tried (a planner's timer raises there when time is up)."""
    ctx = _Context(domain, problem)
    for a in domain.actions:
        if isinstance(a, DurativeAction):
            raise _unsupported("durative actions", a.line, domain.file)
    costs = _cost_functions(domain, problem)
    g = _Grounder(ctx, costs)
    operators: list[Operator] = []
    for schema in domain.actions:
        checks = _early_checks(schema.precondition, schema.parameters, g.static)
        pools = [ctx.objects(p.types) for p in schema.parameters]
        names = [p.name for p in schema.parameters]

        def static_ok(c, binding) -> bool:
            return bool(g.dnf(c, binding))

        if not all(static_ok(c, {}) for c in checks.get(-1, [])):
            continue

        def assign(i: int, binding: dict) -> Iterator[dict]:
            if i == len(names):
                yield dict(binding)
                return
            for obj in pools[i]:
                if tick is not None:
                    tick()
                binding[names[i]] = obj
                if all(static_ok(c, binding) for c in checks.get(i, ())):
                    yield from assign(i + 1, binding)
            binding.pop(names[i], None)

        for binding in assign(0, {}):
            action = GroundAction(schema.name, tuple(binding[n] for n in names))
            pres = g.dnf(schema.precondition, binding)
            if not pres:
                continue
            parts: list = []
            g.effects(schema.effect, binding, frozenset(), parts)
            add, delete, num, cost, conditional = set(), set(), [], 0.0, {}
            for cond, a_, d_, n_, c_ in parts:
                cost += c_
                if not cond:
                    add |= a_
                    delete |= d_
                    num += n_
                else:
                    entry = conditional.setdefault(cond, (set(), set(), []))
                    entry[0].update(a_)
                    entry[1].update(d_)
                    entry[2].extend(n_)
            conds = tuple(CondEffect(_conj(c), frozenset(a_), frozenset(d_), tuple(n_))
                          for c, (a_, d_, n_) in conditional.items())
            for pre in pres:
                operators.append(Operator(action, _conj(pre), frozenset(add), frozenset(delete),
                                          tuple(num), conds, cost if costs else 1.0))
    goal = tuple(_conj(d) for d in g.dnf(problem.goal, {}))
    numeric = any(op.num or op.pre.num or any(c.num or c.cond.num for c in op.conditional)
                  for op in operators) or any(c.num for c in goal)
    facts = set(ctx.init.facts)
    if prune:
        operators, facts = _relaxed_prune(operators, ctx.init.facts)
    return Task(ctx.init if numeric else State(ctx.init.facts), goal, tuple(operators),
                frozenset(facts), numeric, domain, problem)


def _relaxed_prune(operators: list[Operator], init: frozenset) -> tuple[list[Operator], set]:
    """Keep the operators whose positive preconditions are reachable in the delete relaxation."""
    reached = set(init)
    pending = list(operators)
    kept: list[Operator] = []
    changed = True
    while changed:
        changed = False
        rest = []
        for op in pending:
            if op.pre.pos <= reached:
                kept.append(op)
                new = op.add - reached
                if new:
                    reached |= new
                    changed = True
            else:
                rest.append(op)
        pending = rest
        for op in kept:
            for ce in op.conditional:
                if ce.cond.pos <= reached and not ce.add <= reached:
                    reached |= ce.add
                    changed = True
    order = {id(op): i for i, op in enumerate(operators)}
    kept.sort(key=lambda op: order[id(op)])
    return kept, reached


def initial_state(domain: Domain, problem: Problem) -> State:
    """The problem's initial state (facts and numeric values)."""
    return _Context(domain, problem).init


def plan_states(domain: Domain, problem: Problem, actions: Iterable[GroundAction]) -> list[State]:
    """The states a valid sequential plan passes through (the initial state first)."""
    ctx = _Context(domain, problem)
    ev = _Evaluator(ctx)
    state, out = ctx.init, [ctx.init]
    for i, action in enumerate(actions, 1):
        try:
            schema, binding = _binding(ctx, action)
        except _StepError as e:
            raise FormatError(f"step {i} {action}: {e}") from None
        values = dict(state.values)
        if not ev.holds(schema.precondition, binding, state, values):
            raise FormatError(f"step {i} {action}: precondition fails: "
                              f"{ev.why_not(schema.precondition, binding, state, values)}")
        delta = _Delta()
        ev.effects(schema.effect, binding, state, values, delta)
        state, error = _apply_delta(state, delta)
        if error:
            raise FormatError(f"step {i} {action}: {error}")
        out.append(state)
    return out


def state_facts(state: State) -> list[str]:
    """The true facts of a state as sorted PDDL text."""
    return sorted(fact_text(f) for f in state.facts)


__all__ = ["Fact", "State", "Issue", "Task", "Operator", "Conj", "CondEffect", "NumCond",
           "NumEffect", "ground", "applicable", "apply", "successors", "validate_plan",
           "initial_state", "plan_states", "fact_text", "state_facts", "spelled"]
