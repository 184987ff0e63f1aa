"""PDDL's abstract syntax: frozen dataclasses for domains, problems, formulas and effects.

Every name is a `Name` (lower case, remembering its original spelling); every node keeps its line so
that errors found later (semantic checks, grounding) name the file and line.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Union


class Name(str):
    """A PDDL name in lower case that remembers how the file spelled it (`.original`)."""

    original: str

    def __new__(cls, text: str) -> "Name":
        self = super().__new__(cls, text.lower())
        self.original = text
        return self

    def __reduce__(self):
        return (Name, (self.original,))


def spelled(name: str) -> str:
    """The original spelling of a name (plain strings are printed as they are)."""
    return getattr(name, "original", name)


# --------------------------------------------------------------------------- the AST

def _line() -> int:
    return field(default=0, compare=False, repr=False)


@dataclass(frozen=True)
class TypedName:
    """`name - type` in a typed list; `type` is empty when untyped, several names for `either`."""

    name: str
    type: tuple[str, ...] = ()
    line: int = _line()

    @property
    def types(self) -> tuple[str, ...]:
        return self.type or ("object",)


@dataclass(frozen=True)
class Atom:
    """`(predicate arg...)`; an argument starting with '?' is a variable, else a constant."""

    predicate: str
    args: tuple[str, ...] = ()
    line: int = _line()


@dataclass(frozen=True)
class Equals:
    """`(= t1 t2)` between terms (objects or variables), not numbers."""

    left: str
    right: str
    line: int = _line()


@dataclass(frozen=True)
class Not:
    arg: "Formula"
    line: int = _line()


@dataclass(frozen=True)
class And:
    args: tuple["Formula", ...] = ()
    line: int = _line()


@dataclass(frozen=True)
class Or:
    args: tuple["Formula", ...] = ()
    line: int = _line()


@dataclass(frozen=True)
class Imply:
    cond: "Formula"
    then: "Formula"
    line: int = _line()


@dataclass(frozen=True)
class Exists:
    params: tuple[TypedName, ...]
    body: "Formula"
    line: int = _line()


@dataclass(frozen=True)
class Forall:
    """A universal precondition, or a universal effect (then `body` is an effect)."""

    params: tuple[TypedName, ...]
    body: "Formula"
    line: int = _line()


@dataclass(frozen=True)
class Num:
    value: float
    line: int = _line()


@dataclass(frozen=True)
class FHead:
    """A numeric fluent `(function arg...)`; `(total-time)` in metrics."""

    function: str
    args: tuple[str, ...] = ()
    line: int = _line()


@dataclass(frozen=True)
class Arith:
    """`(op e...)` with op in + - * /; `(- e)` is negation."""

    op: str
    args: tuple["Expr", ...]
    line: int = _line()


Expr = Union[Num, FHead, Arith, str]          # str: a variable such as ?duration


@dataclass(frozen=True)
class Compare:
    """A numeric comparison `(op e1 e2)` with op in < <= = >= >."""

    op: str
    left: Expr
    right: Expr
    line: int = _line()


@dataclass(frozen=True)
class When:
    cond: "Formula"
    effect: "Formula"
    line: int = _line()


@dataclass(frozen=True)
class Assign:
    """A numeric effect `(op fluent value)`: assign, increase, decrease, scale-up, scale-down."""

    op: str
    fluent: FHead
    value: Expr
    line: int = _line()


@dataclass(frozen=True)
class Timed:
    """`(at start X)`, `(at end X)` or `(over all X)`: `when` is 'start', 'end' or 'all'."""

    when: str
    body: "Formula"
    line: int = _line()


Formula = Union[Atom, Equals, Not, And, Or, Imply, Exists, Forall, Compare, When, Assign, Timed]


@dataclass(frozen=True)
class Predicate:
    name: str
    params: tuple[TypedName, ...] = ()
    line: int = _line()


@dataclass(frozen=True)
class Function:
    name: str
    params: tuple[TypedName, ...] = ()
    type: str = "number"
    line: int = _line()


@dataclass(frozen=True)
class Action:
    name: str
    parameters: tuple[TypedName, ...] = ()
    precondition: Formula | None = None
    effect: Formula | None = None
    line: int = _line()


@dataclass(frozen=True)
class DurativeAction:
    name: str
    parameters: tuple[TypedName, ...] = ()
    duration: Formula | None = None
    condition: Formula | None = None
    effect: Formula | None = None
    line: int = _line()


@dataclass(frozen=True)
class Derived:
    predicate: Predicate
    body: Formula
    line: int = _line()


@dataclass(frozen=True)
class Domain:
    name: str
    requirements: tuple[str, ...] = ()
    types: tuple[TypedName, ...] = ()
    constants: tuple[TypedName, ...] = ()
    predicates: tuple[Predicate, ...] = ()
    functions: tuple[Function, ...] = ()
    actions: tuple[Action | DurativeAction, ...] = ()
    derived: tuple[Derived, ...] = ()
    file: str | None = field(default=None, compare=False, repr=False)
    line: int = _line()

    def action(self, name: str) -> Action | DurativeAction | None:
        """The action schema of that name (case-insensitive), or None."""
        return next((a for a in self.actions if a.name == name.lower()), None)

    def predicate(self, name: str) -> Predicate | None:
        """The predicate of that name (case-insensitive), or None."""
        return next((p for p in self.predicates if p.name == name.lower()), None)

    def function(self, name: str) -> Function | None:
        """The numeric function of that name (case-insensitive), or None."""
        return next((f for f in self.functions if f.name == name.lower()), None)


@dataclass(frozen=True)
class FluentInit:
    """`(= (f a) 3)` in :init (the value may be an object for object fluents)."""

    fluent: FHead
    value: Num | str
    line: int = _line()


@dataclass(frozen=True)
class TimedLiteral:
    """`(at 10 (p a))` in :init."""

    time: float
    literal: Formula
    line: int = _line()


@dataclass(frozen=True)
class Metric:
    direction: str                 # minimize | maximize
    expr: Expr
    line: int = _line()


InitElement = Union[Atom, Not, FluentInit, TimedLiteral]


@dataclass(frozen=True)
class Problem:
    name: str
    domain_name: str
    requirements: tuple[str, ...] = ()
    objects: tuple[TypedName, ...] = ()
    init: tuple[InitElement, ...] = ()
    goal: Formula | None = None
    metric: Metric | None = None
    file: str | None = field(default=None, compare=False, repr=False)
    line: int = _line()

