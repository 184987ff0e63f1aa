"""PDDL text from the AST: domains and problems printed with their names' original spelling."""

from __future__ import annotations

import dataclasses

from .pddl_ast import (Action, And, Arith, Assign, Atom, Compare, Domain, Equals, Exists, FHead, FluentInit, Forall, Imply,
                       Name, Not, Num, Or, Problem, Timed, TimedLiteral, TypedName, When)
from .pddl_features import walk


def format_number(v: float) -> str:
    """3 for 3.0, 2.5 for 2.5."""
    if isinstance(v, int) or (isinstance(v, float) and v.is_integer() and abs(v) < 1e15):
        return str(int(v))
    return repr(float(v))


class _Writer:
    """Print AST nodes as PDDL, using each name's original spelling when it is known."""

    def __init__(self, *roots):
        self.spelling: dict[str, str] = {}
        for root in roots:
            for node in walk(root):
                for f in dataclasses.fields(node) if dataclasses.is_dataclass(node) else ():
                    value = getattr(node, f.name)
                    for v in (value if isinstance(value, tuple) else (value,)):
                        if isinstance(v, Name):
                            self.spelling.setdefault(str(v), v.original)

    def n(self, name: str) -> str:
        return getattr(name, "original", None) or self.spelling.get(str(name), str(name))

    def typed(self, items: tuple[TypedName, ...]) -> str:
        out, run = [], []
        for i, item in enumerate(items):
            run.append(self.n(item.name))
            nxt = items[i + 1].type if i + 1 < len(items) else None
            if nxt != item.type:
                if item.type:
                    t = (self.n(item.type[0]) if len(item.type) == 1
                         else f"(either {' '.join(self.n(x) for x in item.type)})")
                    run += ["-", t]
                out.append(" ".join(run))
                run = []
        return " ".join(out)

    def expr(self, e) -> str:
        if isinstance(e, Num):
            return format_number(e.value)
        if isinstance(e, FHead):
            return f"({' '.join(self.n(x) for x in (e.function,) + e.args)})"
        if isinstance(e, Arith):
            return f"({e.op} {' '.join(self.expr(a) for a in e.args)})"
        return self.n(e)

    def f(self, f, indent: int = 0) -> str:
        pad = "\n" + "  " * (indent + 1)
        if f is None:
            return "()"
        if isinstance(f, Atom):
            return f"({' '.join(self.n(x) for x in (f.predicate,) + f.args)})"
        if isinstance(f, Equals):
            return f"(= {self.n(f.left)} {self.n(f.right)})"
        if isinstance(f, Not):
            return f"(not {self.f(f.arg, indent)})"
        if isinstance(f, (And, Or)):
            word = "and" if isinstance(f, And) else "or"
            if not f.args:
                return "()" if isinstance(f, And) else "(or)"
            parts = [self.f(a, indent + 1) for a in f.args]
            if sum(len(p) for p in parts) < 70 and all("\n" not in p for p in parts):
                return f"({word} {' '.join(parts)})"
            return f"({word}{pad}{pad.join(parts)})"
        if isinstance(f, Imply):
            return f"(imply {self.f(f.cond, indent + 1)} {self.f(f.then, indent + 1)})"
        if isinstance(f, (Exists, Forall)):
            word = "exists" if isinstance(f, Exists) else "forall"
            return f"({word} ({self.typed(f.params)}) {self.f(f.body, indent + 1)})"
        if isinstance(f, Compare):
            return f"({f.op} {self.expr(f.left)} {self.expr(f.right)})"
        if isinstance(f, When):
            return f"(when {self.f(f.cond, indent + 1)} {self.f(f.effect, indent + 1)})"
        if isinstance(f, Assign):
            return f"({f.op} {self.expr(f.fluent)} {self.expr(f.value)})"
        if isinstance(f, Timed):
            word = "over all" if f.when == "all" else f"at {f.when}"
            return f"({word} {self.f(f.body, indent + 1)})"
        raise TypeError(f"not a PDDL formula: {f!r}")

    def skeleton(self, s) -> str:
        params = self.typed(s.params)
        return f"({self.n(s.name)}{' ' + params if params else ''})"

    def action(self, a) -> str:
        head = ":action" if isinstance(a, Action) else ":durative-action"
        lines = [f"  ({head} {self.n(a.name)}", f"    :parameters ({self.typed(a.parameters)})"]
        if isinstance(a, Action):
            if a.precondition is not None:
                lines.append(f"    :precondition {self.f(a.precondition, 2)}")
            if a.effect is not None:
                lines.append(f"    :effect {self.f(a.effect, 2)}")
        else:
            lines.append(f"    :duration {self.f(a.duration, 2)}")
            if a.condition is not None:
                lines.append(f"    :condition {self.f(a.condition, 2)}")
            if a.effect is not None:
                lines.append(f"    :effect {self.f(a.effect, 2)}")
        return "\n".join(lines) + ")"


def write_domain(domain: Domain) -> str:
    """PDDL text of a domain (parses back to an equal Domain)."""
    w = _Writer(domain)
    out = [f"(define (domain {w.n(domain.name)})"]
    if domain.requirements:
        out.append(f"  (:requirements {' '.join(domain.requirements)})")
    if domain.types:
        out.append(f"  (:types {w.typed(domain.types)})")
    if domain.constants:
        out.append(f"  (:constants {w.typed(domain.constants)})")
    if domain.predicates:
        out.append("  (:predicates\n    " + "\n    ".join(w.skeleton(p) for p in domain.predicates)
                   + ")")
    if domain.functions:
        fs = " ".join(w.skeleton(f) + (f" - {w.n(f.type)}" if f.type != "number" else "")
                      for f in domain.functions)
        out.append(f"  (:functions {fs})")
    for d in domain.derived:
        out.append(f"  (:derived {w.skeleton(d.predicate)} {w.f(d.body, 2)})")
    out.extend(w.action(a) for a in domain.actions)
    return "\n".join(out) + ")\n"


def _init_text(w: _Writer, el) -> str:
    if isinstance(el, FluentInit):
        value = w.expr(el.value) if isinstance(el.value, Num) else w.n(el.value)
        return f"(= {w.expr(el.fluent)} {value})"
    if isinstance(el, TimedLiteral):
        return f"(at {format_number(el.time)} {_init_text(w, el.literal)})"
    return w.f(el)


def write_problem(problem: Problem) -> str:
    """PDDL text of a problem (parses back to an equal Problem)."""
    w = _Writer(problem)
    out = [f"(define (problem {w.n(problem.name)}) (:domain {w.n(problem.domain_name)})"]
    if problem.requirements:
        out.append(f"  (:requirements {' '.join(problem.requirements)})")
    if problem.objects:
        out.append(f"  (:objects {w.typed(problem.objects)})")
    out.append("  (:init" + "".join("\n    " + _init_text(w, e) for e in problem.init) + ")")
    if problem.goal is not None:
        out.append(f"  (:goal {w.f(problem.goal, 1)})")
    if problem.metric is not None:
        out.append(f"  (:metric {problem.metric.direction} {w.expr(problem.metric.expr)})")
    return "\n".join(out) + ")\n"
