"""Semantic checks of parsed PDDL: types, declared names, arities, numeric expressions."""

from __future__ import annotations

import dataclasses

from ..errors import FormatError
from .pddl_ast import (Action, And, Arith, Assign, Atom, Compare, Domain, Equals, Exists, FHead, FluentInit, Forall,
                       Function, Imply, Not, Or, Problem, Timed, TimedLiteral, TypedName, When, spelled)


class TypeHierarchy:
    """The type hierarchy of a domain: parents of each type, `object` at the root."""

    def __init__(self, domain: Domain):
        self.file = domain.file
        self.parent: dict[str, tuple[str, ...]] = {"object": (), "number": ()}
        for t in domain.types:
            if t.name in self.parent and t.name != "object":
                raise FormatError(f"type {spelled(t.name)!r} is declared twice", file=self.file,
                                  line=t.line)
            self.parent[t.name] = t.types if t.name != "object" else ()
        for t in domain.types:                          # parents may be declared implicitly
            for p in t.type:
                self.parent.setdefault(p, ("object",))
        for t in domain.types:
            seen, todo = set(), [t.name]
            while todo:
                cur = todo.pop()
                if cur in seen:
                    if cur == t.name:
                        raise FormatError(f"type {spelled(t.name)!r} is its own ancestor",
                                          file=self.file, line=t.line)
                    continue
                seen.add(cur)
                todo.extend(self.parent.get(cur, ()))

    def known(self, name: str) -> bool:
        return name in self.parent

    def ancestors(self, name: str) -> set[str]:
        out, todo = set(), [name]
        while todo:
            cur = todo.pop()
            if cur not in out:
                out.add(cur)
                todo.extend(self.parent.get(cur, ()))
        out.add("object")
        return out

    def subtype(self, sub: tuple[str, ...], sup: tuple[str, ...]) -> bool:
        """Every alternative of `sub` lies under some alternative of `sup`."""
        return all(any(s in self.ancestors(a) for s in sup) for a in sub)

    def overlap(self, a: tuple[str, ...], b: tuple[str, ...]) -> bool:
        """Some object could have both types (one lies under the other, in a tree)."""
        return any(x in self.ancestors(y) or y in self.ancestors(x) for x in a for y in b)

    def check(self, types: tuple[str, ...], line: int, what: str) -> None:
        for t in types:
            if not self.known(t):
                raise FormatError(f"{what}: undeclared type {spelled(t)!r}", file=self.file, line=line)


def _resolve_expr(e, functions: dict[str, Function]):
    if isinstance(e, str) and not e.startswith("?") and e in functions:
        return FHead(e, (), 0)
    if isinstance(e, Arith):
        return dataclasses.replace(e, args=tuple(_resolve_expr(a, functions) for a in e.args))
    return e


def resolve(formula, functions: dict[str, Function]):
    """Turn bare 0-ary function names into FHeads and `(= f x)` on such names into comparisons."""
    if formula is None:
        return None
    if isinstance(formula, Equals) and (formula.left in functions or formula.right in functions):
        return Compare("=", _resolve_expr(formula.left, functions),
                       _resolve_expr(formula.right, functions), formula.line)
    if isinstance(formula, Compare):
        return dataclasses.replace(formula, left=_resolve_expr(formula.left, functions),
                                   right=_resolve_expr(formula.right, functions))
    if isinstance(formula, Assign):
        return dataclasses.replace(formula, value=_resolve_expr(formula.value, functions))
    if isinstance(formula, (And, Or)):
        return dataclasses.replace(formula, args=tuple(resolve(a, functions) for a in formula.args))
    if isinstance(formula, (Not,)):
        return dataclasses.replace(formula, arg=resolve(formula.arg, functions))
    if isinstance(formula, Imply):
        return dataclasses.replace(formula, cond=resolve(formula.cond, functions),
                                   then=resolve(formula.then, functions))
    if isinstance(formula, (Exists, Forall, Timed)):
        return dataclasses.replace(formula, body=resolve(formula.body, functions))
    if isinstance(formula, When):
        return dataclasses.replace(formula, cond=resolve(formula.cond, functions),
                                   effect=resolve(formula.effect, functions))
    return formula


class _Checker:
    """Semantic checks of formulas: declared predicates/functions/objects, arity, types."""

    def __init__(self, domain: Domain, types: TypeHierarchy, objects: dict[str, tuple[str, ...]],
                 file: str | None):
        self.domain, self.types, self.objects, self.file = domain, types, objects, file
        self.predicates = {p.name: p for p in domain.predicates}
        self.predicates.update({d.predicate.name: d.predicate for d in domain.derived})
        self.functions = {f.name: f for f in domain.functions}

    def fail(self, msg: str, line: int):
        raise FormatError(msg, file=self.file, line=line or None)

    def term_type(self, term: str, scope: dict[str, tuple[str, ...]], line: int) -> tuple[str, ...]:
        if term.startswith("?"):
            if term not in scope:
                self.fail(f"variable {spelled(term)} is not a parameter or quantified variable", line)
            return scope[term]
        if term not in self.objects:
            self.fail(f"undeclared object or constant {spelled(term)!r}", line)
        return self.objects[term]

    def args(self, what: str, name: str, params, args, scope, line: int, strict: bool) -> None:
        if len(args) != len(params):
            self.fail(f"{what} {spelled(name)!r} takes {len(params)} argument"
                      f"{'s' if len(params) != 1 else ''}, found {len(args)}", line)
        for arg, param in zip(args, params):
            t = self.term_type(arg, scope, line)
            ok = self.types.subtype(t, param.types) if strict else self.types.overlap(t, param.types)
            if not ok:
                self.fail(f"parameter type mismatch: {spelled(arg)} ({' or '.join(t)}) given for "
                          f"{spelled(param.name)} - {' or '.join(param.types)} of {what} "
                          f"{spelled(name)!r}", line)

    def atom(self, a: Atom, scope, strict: bool = False) -> None:
        pred = self.predicates.get(a.predicate)
        if pred is None:
            self.fail(f"undeclared predicate {spelled(a.predicate)!r}", a.line)
        self.args("predicate", a.predicate, pred.params, a.args, scope, a.line, strict)

    def expr(self, e, scope, line: int) -> None:
        if isinstance(e, FHead):
            if e.function == "total-time":
                return
            f = self.functions.get(e.function)
            if f is None:
                self.fail(f"undeclared function {spelled(e.function)!r}", e.line or line)
            self.args("function", e.function, f.params, e.args, scope, e.line or line, False)
        elif isinstance(e, Arith):
            for a in e.args:
                self.expr(a, scope, e.line or line)
        elif isinstance(e, str):
            if e.startswith("?"):
                if e not in scope:
                    self.fail(f"variable {spelled(e)} is not a parameter", line)
            elif e not in self.objects:
                self.fail(f"{spelled(e)!r} is neither a function nor an object", line)

    def bind(self, params: tuple[TypedName, ...], scope, what: str) -> dict:
        new = dict(scope)
        for p in params:
            self.types.check(p.type, p.line, f"{what} {spelled(p.name)}")
            new[p.name] = p.types
        return new

    def formula(self, f, scope, *, effect: bool = False, timed_ok: bool = False) -> None:
        if f is None:
            return
        if isinstance(f, Atom):
            self.atom(f, scope)
        elif isinstance(f, Equals):
            self.term_type(f.left, scope, f.line)
            self.term_type(f.right, scope, f.line)
        elif isinstance(f, Not):
            if effect and not isinstance(f.arg, Atom):
                self.fail("a negative effect must be (not (predicate ...))", f.line)
            self.formula(f.arg, scope, effect=effect)
        elif isinstance(f, (And, Or)):
            for a in f.args:
                self.formula(a, scope, effect=effect, timed_ok=timed_ok)
        elif isinstance(f, Imply):
            self.formula(f.cond, scope)
            self.formula(f.then, scope)
        elif isinstance(f, (Exists, Forall)):
            self.formula(f.body, self.bind(f.params, scope, "quantified variable"), effect=effect,
                         timed_ok=timed_ok)
        elif isinstance(f, Compare):
            self.expr(f.left, scope, f.line)
            self.expr(f.right, scope, f.line)
        elif isinstance(f, When):
            self.formula(f.cond, scope, timed_ok=timed_ok)
            self.formula(f.effect, scope, effect=True, timed_ok=timed_ok)
        elif isinstance(f, Assign):
            self.expr(f.fluent, scope, f.line)
            self.expr(f.value, scope, f.line)
        elif isinstance(f, Timed):
            if not timed_ok:
                self.fail("'at start', 'at end' and 'over all' belong in durative actions", f.line)
            self.formula(f.body, scope, effect=effect)


REQUIREMENTS = frozenset((
    ":strips", ":typing", ":negative-preconditions", ":disjunctive-preconditions", ":equality",
    ":existential-preconditions", ":universal-preconditions", ":quantified-preconditions",
    ":conditional-effects", ":fluents", ":numeric-fluents", ":object-fluents", ":adl", ":durative-actions",
    ":duration-inequalities", ":continuous-effects", ":derived-predicates", ":timed-initial-literals",
    ":preferences", ":constraints", ":action-costs", ":goal-utilities", ":time"))   # PDDL 1.2 to 3.1


def _requirements(requirements, file, line) -> None:
    unknown = [r for r in requirements if r not in REQUIREMENTS]
    if unknown:
        raise FormatError(f"unknown requirement {unknown[0]} (PDDL names {', '.join(sorted(REQUIREMENTS))})",
                          file=file, line=line or None)


def check_domain(domain: Domain) -> Domain:
    """Check a parsed domain (types, names, arity, parameter types); return it with names resolved."""
    file = domain.file
    _requirements(domain.requirements, file, domain.line)
    types = TypeHierarchy(domain)
    constants: dict[str, tuple[str, ...]] = {}
    for c in domain.constants:
        types.check(c.type, c.line, f"constant {spelled(c.name)}")
        if c.name in constants:
            raise FormatError(f"constant {spelled(c.name)!r} is declared twice", file=file, line=c.line)
        constants[c.name] = c.types
    seen: dict[str, int] = {}
    for p in domain.predicates + tuple(d.predicate for d in domain.derived if
                                       d.predicate.name not in {q.name for q in domain.predicates}):
        if p.name in seen:
            raise FormatError(f"predicate {spelled(p.name)!r} is declared twice (first on line "
                              f"{seen[p.name]})", file=file, line=p.line)
        seen[p.name] = p.line
        for v in p.params:
            types.check(v.type, v.line, f"predicate {spelled(p.name)}")
    fseen: set[str] = set()
    for f in domain.functions:
        if f.name in fseen:
            raise FormatError(f"function {spelled(f.name)!r} is declared twice", file=file, line=f.line)
        fseen.add(f.name)
        for v in f.params:
            types.check(v.type, v.line, f"function {spelled(f.name)}")
    functions = {f.name: f for f in domain.functions}
    checker = _Checker(domain, types, constants, file)
    actions, names = [], set()
    for a in domain.actions:
        if a.name in names:
            raise FormatError(f"action {spelled(a.name)!r} is defined twice", file=file, line=a.line)
        names.add(a.name)
        scope = checker.bind(a.parameters, {}, f"parameter of {spelled(a.name)}:")
        if len({p.name for p in a.parameters}) != len(a.parameters):
            raise FormatError(f"action {spelled(a.name)!r} names a parameter twice", file=file,
                              line=a.line)
        if isinstance(a, Action):
            a = dataclasses.replace(a, precondition=resolve(a.precondition, functions),
                                    effect=resolve(a.effect, functions))
            checker.formula(a.precondition, scope)
            checker.formula(a.effect, scope, effect=True)
        else:
            a = dataclasses.replace(a, duration=resolve(a.duration, functions),
                                    condition=resolve(a.condition, functions),
                                    effect=resolve(a.effect, functions))
            checker.formula(a.duration, {**scope, "?duration": ("number",)}, timed_ok=True)
            checker.formula(a.condition, {**scope, "?duration": ("number",)}, timed_ok=True)
            checker.formula(a.effect, {**scope, "?duration": ("number",)}, effect=True, timed_ok=True)
        actions.append(a)
    derived = []
    for d in domain.derived:
        d = dataclasses.replace(d, body=resolve(d.body, functions))
        checker.formula(d.body, checker.bind(d.predicate.params, {}, "parameter"))
        derived.append(d)
    return dataclasses.replace(domain, actions=tuple(actions), derived=tuple(derived))


def object_types(domain: Domain, problem: Problem | None = None) -> dict[str, tuple[str, ...]]:
    """Every constant and object with its type(s)."""
    out = {c.name: c.types for c in domain.constants}
    if problem is not None:
        out.update({o.name: o.types for o in problem.objects})
    return out


def check_problem(problem: Problem, domain: Domain) -> Problem:
    """Check a problem against its domain; return it with names resolved."""
    file = problem.file
    if problem.domain_name != domain.name:
        raise FormatError(f"the problem is for domain {spelled(problem.domain_name)!r}, but the "
                          f"domain is {spelled(domain.name)!r}", file=file, line=problem.line or None)
    _requirements(problem.requirements, file, problem.line)
    types = TypeHierarchy(domain)
    types.file = file
    objects = {c.name: c.types for c in domain.constants}
    mine: set[str] = set()
    for o in problem.objects:
        types.check(o.type, o.line, f"object {spelled(o.name)}")
        if o.name in mine:
            raise FormatError(f"object {spelled(o.name)!r} is declared twice", file=file, line=o.line)
        if o.name in objects:               # Fast Downward refuses this even with the same type
            raise FormatError(f"object {spelled(o.name)!r} is declared twice: it is a constant of the "
                              f"domain already (remove it from :objects)", file=file, line=o.line)
        objects[o.name] = o.types
        mine.add(o.name)
    functions = {f.name: f for f in domain.functions}
    checker = _Checker(domain, types, objects, file)
    init = []
    for el in problem.init:
        lit = el.literal if isinstance(el, TimedLiteral) else el
        if isinstance(lit, Not):
            lit = lit.arg
        if isinstance(lit, Atom):
            if any(a.startswith("?") for a in lit.args):
                raise FormatError(f"variable in the initial state: ({spelled(lit.predicate)} ...)",
                                  file=file, line=lit.line)
            checker.atom(lit, {}, strict=True)
        elif isinstance(lit, FluentInit):
            checker.expr(lit.fluent, {}, lit.line)
            if isinstance(lit.value, str) and lit.value not in objects:
                raise FormatError(f"{spelled(lit.value)!r} is neither a number nor an object",
                                  file=file, line=lit.line)
        else:
            raise FormatError("expected an atom, (not atom), (= (f ...) value) or (at t atom) "
                              "in :init", file=file, line=getattr(lit, "line", None))
        init.append(el)
    if problem.goal is None:
        raise FormatError("the problem has no (:goal ...)", file=file, line=problem.line or None)
    goal = resolve(problem.goal, functions)
    checker.formula(goal, {})
    metric = problem.metric
    if metric is not None:
        metric = dataclasses.replace(metric, expr=_resolve_expr(metric.expr, functions))
        if isinstance(metric.expr, str) and metric.expr == "total-time":
            metric = dataclasses.replace(metric, expr=FHead(metric.expr, (), metric.line))
        checker.expr(metric.expr, {}, metric.line)
    return dataclasses.replace(problem, init=tuple(init), goal=goal, metric=metric)

