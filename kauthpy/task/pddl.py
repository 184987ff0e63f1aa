"""PDDL domains and problems: a lark (LALR) grammar, frozen dataclasses, semantic checks, a writer.

Keywords and names are case-insensitive, as PDDL is: every name is stored in lower case as a
`Name`, a `str` that remembers its original spelling, which the writer prints back. The grammar
covers PDDL 2.1/3.1 without preferences, constraints and processes: requirements, types with
hierarchy and `either`, constants, predicates, functions, actions (and/or/not/imply/=/forall/
exists/when, numeric comparisons, assign/increase/decrease/scale-up/scale-down), durative
actions (:duration, at start/over all/at end), derived predicates; problems with objects, init
(atoms, `(= (f a) 3)`, timed literals), goal and metric. Every node keeps its line, so syntax
errors (with the column) and semantic errors (undeclared names, arity, types) name file and line.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Iterator, Union

from lark import Lark, Token, Tree
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from ..errors import FormatError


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


# --------------------------------------------------------------------------- the grammar

GRAMMAR = r"""
domain: "(" "define"i "(" "domain"i NAME ")" _domain_item* ")"
_domain_item: requirements | types | constants | predicates | functions
            | action | durative_action | derived
requirements: "(" ":requirements"i REQUIREMENT* ")"
types: "(" ":types"i _typed_names ")"
constants: "(" ":constants"i _typed_names ")"
predicates: "(" ":predicates"i skeleton* ")"
functions: "(" ":functions"i (skeleton | dash)* ")"
skeleton: "(" NAME _typed_vars ")"
typed_names: (NAME | dash)*
typed_vars: (VARIABLE | dash)*
_typed_names: typed_names
_typed_vars: typed_vars
dash: "-" NAME                          -> dash
    | "-" "(" "either"i NAME+ ")"       -> dash

action: "(" ":action"i NAME parameters? precondition? effect? ")"
parameters: ":parameters"i "(" _typed_vars ")"
precondition: ":precondition"i gd
effect: ":effect"i eff

durative_action: "(" ":durative-action"i NAME parameters? duration condition? da_effect? ")"
duration: ":duration"i dur
condition: ":condition"i da_gd
da_effect: ":effect"i da_eff

derived: "(" ":derived"i skeleton gd ")"

?gd: "(" ")"                                      -> empty
   | "(" "and"i gd* ")"                           -> and_
   | "(" "or"i gd* ")"                            -> or_
   | "(" "not"i gd ")"                            -> not_
   | "(" "imply"i gd gd ")"                       -> imply
   | "(" "exists"i "(" _typed_vars ")" gd ")"     -> exists
   | "(" "forall"i "(" _typed_vars ")" gd ")"     -> forall
   | "(" comp_op fexp fexp ")"                    -> compare
   | atom

atom: "(" NAME _term* ")"
_term: NAME | VARIABLE

comp_op: LE | GE | LT | GT | EQ
LE: "<="
GE: ">="
LT: "<"
GT: ">"
EQ: "="

?fexp: NUMBER                                     -> number
     | "(" arith_op fexp+ ")"                     -> arith
     | "(" NAME _term* ")"                        -> fhead
     | NAME
     | VARIABLE
arith_op: PLUS | MINUS | STAR | SLASH
PLUS: "+"
MINUS: "-"
STAR: "*"
SLASH: "/"

?eff: "(" ")"                                     -> empty
    | "(" "and"i eff* ")"                         -> and_
    | "(" "not"i atom ")"                         -> not_
    | "(" "forall"i "(" _typed_vars ")" eff ")"   -> forall
    | "(" "when"i gd eff ")"                      -> when
    | "(" assign_op fexp fexp ")"                 -> assign
    | atom
assign_op: ASSIGN | INCREASE | DECREASE | SCALE_UP | SCALE_DOWN
ASSIGN: "assign"i
INCREASE: "increase"i
DECREASE: "decrease"i
SCALE_UP: "scale-up"i
SCALE_DOWN: "scale-down"i

?dur: "(" ")"                                     -> empty
    | "(" "and"i dur* ")"                         -> and_
    | "(" comp_op fexp fexp ")"                   -> compare
    | "(" "at"i time_point dur ")"                -> timed

?da_gd: "(" ")"                                   -> empty
      | "(" "and"i da_gd* ")"                     -> and_
      | "(" "forall"i "(" _typed_vars ")" da_gd ")" -> forall
      | "(" "at"i time_point gd ")"               -> timed
      | "(" "over"i "all"i gd ")"                 -> over_all

?da_eff: "(" ")"                                  -> empty
       | "(" "and"i da_eff* ")"                   -> and_
       | "(" "forall"i "(" _typed_vars ")" da_eff ")" -> forall
       | "(" "when"i da_gd da_eff ")"             -> when
       | "(" "at"i time_point eff ")"             -> timed
time_point: START | END
START: "start"i
END: "end"i

problem: "(" "define"i "(" "problem"i NAME ")" "(" ":domain"i NAME ")" _problem_item* ")"
_problem_item: requirements | objects | init | goal | metric
objects: "(" ":objects"i _typed_names ")"
init: "(" ":init"i init_el* ")"
?init_el: atom
        | "(" "not"i atom ")"                     -> not_
        | "(" EQ fexp fexp ")"                    -> fluent_init
        | "(" NAME NUMBER init_el ")"            -> timed_literal
goal: "(" ":goal"i gd ")"
metric: "(" ":metric"i OPTIMIZATION fexp ")"
OPTIMIZATION: "minimize"i | "maximize"i

NAME: /[a-z][a-z0-9_\-]*/i
VARIABLE: /\?[a-z][a-z0-9_\-]*/i
REQUIREMENT: /:[a-z][a-z0-9_\-]*/i
NUMBER: /-?(\d+(\.\d*)?|\.\d+)([eE][-+]?\d+)?/
COMMENT: /;[^\n]*/
%ignore COMMENT
%ignore /\s+/
"""

_READABLE = {"NAME": "a name", "VARIABLE": "a variable (?x)", "REQUIREMENT": "a requirement (:strips)",
             "NUMBER": "a number", "LPAR": "'('", "RPAR": "')'", "$END": "the end of the file",
             "<END-OF-FILE>": "the end of the file"}


@lru_cache(maxsize=1)
def _parser() -> Lark:
    return Lark(GRAMMAR, parser="lalr", lexer="contextual", start=["domain", "problem"],
                propagate_positions=True, maybe_placeholders=False)


def _describe_terminal(name: str) -> str:
    if name in _READABLE:
        return _READABLE[name]
    try:
        pattern = _parser().get_terminal(name).pattern
    except KeyError:
        return name
    if pattern.type == "str":
        return repr(pattern.value)
    return name.lower()


def _expected(names) -> str:
    words = sorted({_describe_terminal(n) for n in names})
    if len(words) > 8:
        words = words[:8] + ["..."]
    return " or ".join(words) if len(words) < 3 else ", ".join(words[:-1]) + " or " + words[-1]


def _syntax_error(err: UnexpectedInput, text: str, file: str | None) -> FormatError:
    line, column = getattr(err, "line", None), getattr(err, "column", None)
    if isinstance(err, UnexpectedToken):
        token = err.token
        found = "the end of the file" if token.type == "$END" else repr(str(token))
        msg = f"expected {_expected(err.expected)}, found {found}"
    elif isinstance(err, UnexpectedCharacters):
        msg = f"unexpected character {text[err.pos_in_stream]!r}"
        if err.allowed:
            msg = f"expected {_expected(err.allowed)}, found {text[err.pos_in_stream]!r}"
    elif isinstance(err, UnexpectedEOF):
        msg = f"expected {_expected(err.expected)}, found the end of the file"
        lines = text.splitlines() or [""]
        line, column = len(lines), len(lines[-1]) + 1
    else:                                                   # pragma: no cover
        msg = str(err)
    if line is None or line < 0:
        lines = text.splitlines() or [""]
        line, column = len(lines), len(lines[-1]) + 1
    return FormatError(f"PDDL syntax error at column {column}: {msg}", file=file, line=line)


# --------------------------------------------------------------------------- tree -> AST

def _tok(t: Token) -> str:
    if t.type in ("NAME", "VARIABLE"):
        return Name(str(t))
    return str(t)


def _number(text: str) -> float:
    value = float(text)
    return int(value) if value.is_integer() and "e" not in text.lower() and "." not in text else value


def _typed(items: list, kind: str, file: str | None) -> tuple[TypedName, ...]:
    """Turn `a b - t c` (names and dash nodes) into TypedNames."""
    out: list[TypedName] = []
    pending: list[Token] = []
    for item in items:
        if isinstance(item, Token):
            pending.append(item)
            continue
        types = tuple(_tok(t) for t in item.children)
        if not pending:
            raise FormatError(f"'- {' '.join(spelled(t) for t in types)}' with no {kind} before it",
                              file=file, line=item.meta.line)
        out.extend(TypedName(_tok(p), types, p.line) for p in pending)
        pending = []
    out.extend(TypedName(_tok(p), (), p.line) for p in pending)
    return tuple(out)


class _Builder:
    """Turns the lark tree into the frozen dataclasses (syntax only; checks come after)."""

    def __init__(self, file: str | None):
        self.file = file

    def formula(self, node) -> Formula | Expr:
        if isinstance(node, Token):
            return _tok(node)
        kind, kids, line = node.data, node.children, node.meta.line
        if kind == "empty":
            return And((), line)
        if kind == "and_":
            return And(tuple(self.formula(k) for k in kids), line)
        if kind == "or_":
            return Or(tuple(self.formula(k) for k in kids), line)
        if kind == "not_":
            return Not(self.formula(kids[0]), line)
        if kind == "imply":
            return Imply(self.formula(kids[0]), self.formula(kids[1]), line)
        if kind in ("exists", "forall"):
            params = _typed(kids[0].children, "variable", self.file)
            cls = Exists if kind == "exists" else Forall
            return cls(params, self.formula(kids[1]), line)
        if kind == "atom":
            return Atom(_tok(kids[0]), tuple(_tok(k) for k in kids[1:]), line)
        if kind == "compare":
            op = str(kids[0].children[0])
            left, right = self.formula(kids[1]), self.formula(kids[2])
            if op == "=" and isinstance(left, str) and isinstance(right, str):
                return Equals(left, right, line)
            return Compare(op, left, right, line)
        if kind == "number":
            return Num(_number(str(kids[0])), line)
        if kind == "fhead":
            return FHead(_tok(kids[0]), tuple(_tok(k) for k in kids[1:]), line)
        if kind == "arith":
            op = str(kids[0].children[0])
            args = tuple(self.formula(k) for k in kids[1:])
            if op in "-/" and len(args) > 2 or op == "/" and len(args) < 2:
                raise FormatError(f"'{op}' takes {'two' if op == '/' else 'one or two'} operands, "
                                  f"found {len(args)}", file=self.file, line=line)
            return Arith(op, args, line)
        if kind == "when":
            return When(self.formula(kids[0]), self.formula(kids[1]), line)
        if kind == "assign":
            op = str(kids[0].children[0]).lower()
            fluent = self.formula(kids[1])
            if isinstance(fluent, str) and not fluent.startswith("?"):
                fluent = FHead(fluent, (), line)
            if not isinstance(fluent, FHead):
                raise FormatError(f"'{op}' needs a fluent such as (total-cost) first",
                                  file=self.file, line=line)
            return Assign(op, fluent, self.formula(kids[2]), line)
        if kind == "timed":
            return Timed(str(kids[0].children[0]).lower(), self.formula(kids[1]), line)
        if kind == "over_all":
            return Timed("all", self.formula(kids[0]), line)
        raise AssertionError(kind)                          # pragma: no cover

    def skeleton(self, node: Tree, cls):
        return cls(_tok(node.children[0]), _typed(node.children[1].children, "variable", self.file),
                   line=node.meta.line)

    def params(self, node: Tree | None) -> tuple[TypedName, ...]:
        return () if node is None else _typed(node.children[0].children, "variable", self.file)

    def _parts(self, node: Tree) -> dict[str, Tree]:
        return {k.data: k for k in node.children if isinstance(k, Tree)}

    def action(self, node: Tree) -> Action:
        parts = self._parts(node)
        pre, eff = parts.get("precondition"), parts.get("effect")
        return Action(_tok(node.children[0]), self.params(parts.get("parameters")),
                      self.formula(pre.children[0]) if pre else None,
                      self.formula(eff.children[0]) if eff else None, node.meta.line)

    def durative(self, node: Tree) -> DurativeAction:
        parts = self._parts(node)
        get = (lambda k: self.formula(parts[k].children[0]) if k in parts else None)
        return DurativeAction(_tok(node.children[0]), self.params(parts.get("parameters")),
                              get("duration"), get("condition"), get("da_effect"), node.meta.line)

    def functions(self, node: Tree) -> tuple[Function, ...]:
        out: list[Function] = []
        pending: list[Function] = []
        for kid in node.children:
            if kid.data == "skeleton":
                pending.append(self.skeleton(kid, Function))
                continue
            ftype = ",".join(_tok(t) for t in kid.children)
            if not pending:
                raise FormatError(f"'- {ftype}' with no function before it", file=self.file,
                                  line=kid.meta.line)
            out.extend(dataclasses.replace(f, type=Name(ftype)) for f in pending)
            pending = []
        return tuple(out + pending)

    def domain(self, tree: Tree) -> Domain:
        name = _tok(tree.children[0])
        sections: dict[str, list] = {}
        for kid in tree.children[1:]:
            if kid.data in ("requirements", "types", "constants", "predicates", "functions") \
                    and kid.data in sections:
                raise FormatError(f"a second (:{kid.data} ...) section", file=self.file,
                                  line=kid.meta.line)
            sections.setdefault(kid.data, []).append(kid)
        one = (lambda k: sections[k][0] if k in sections else None)
        req = one("requirements")
        return Domain(
            name=name,
            requirements=tuple(str(t).lower() for t in req.children) if req else (),
            types=_typed(one("types").children[0].children, "type", self.file) if one("types") else (),
            constants=(_typed(one("constants").children[0].children, "constant", self.file)
                       if one("constants") else ()),
            predicates=tuple(self.skeleton(k, Predicate) for k in one("predicates").children)
            if one("predicates") else (),
            functions=self.functions(one("functions")) if one("functions") else (),
            actions=tuple(self.action(k) if k.data == "action" else self.durative(k)
                          for k in tree.children[1:] if k.data in ("action", "durative_action")),
            derived=tuple(Derived(self.skeleton(k.children[0], Predicate),
                                  self.formula(k.children[1]), k.meta.line)
                          for k in sections.get("derived", ())),
            file=self.file, line=tree.meta.line)

    def init_element(self, node) -> InitElement:
        kind, kids, line = node.data, node.children, node.meta.line
        if kind == "fluent_init":
            fluent, value = self.formula(kids[1]), self.formula(kids[2])
            if isinstance(fluent, str) and not fluent.startswith("?"):
                fluent = FHead(fluent, (), line)
            if not isinstance(fluent, FHead) or not isinstance(value, (Num, str)):
                raise FormatError("expected (= (function object...) value) in :init",
                                  file=self.file, line=line)
            return FluentInit(fluent, value, line)
        if kind == "timed_literal":
            if str(kids[0]).lower() != "at":
                raise FormatError(f"expected 'at' before a time in :init, found {str(kids[0])!r}",
                                  file=self.file, line=line)
            return TimedLiteral(_number(str(kids[1])), self.init_element(kids[2]), line)
        return self.formula(node)

    def problem(self, tree: Tree) -> Problem:
        name, domain_name = _tok(tree.children[0]), _tok(tree.children[1])
        sections: dict[str, Tree] = {}
        for kid in tree.children[2:]:
            if kid.data in sections:
                raise FormatError(f"a second (:{kid.data} ...) section", file=self.file,
                                  line=kid.meta.line)
            sections[kid.data] = kid
        get = sections.get
        metric = get("metric")
        return Problem(
            name=name, domain_name=domain_name,
            requirements=tuple(str(t).lower() for t in get("requirements").children)
            if get("requirements") else (),
            objects=_typed(get("objects").children[0].children, "object", self.file)
            if get("objects") else (),
            init=tuple(self.init_element(k) for k in get("init").children) if get("init") else (),
            goal=self.formula(get("goal").children[0]) if get("goal") else None,
            metric=Metric(str(metric.children[0]).lower(), self.formula(metric.children[1]),
                          metric.meta.line) if metric else None,
            file=self.file, line=tree.meta.line)


def _parse(text: str, start: str, file: str | None) -> Tree:
    try:
        return _parser().parse(text, start=start)
    except UnexpectedInput as err:
        raise _syntax_error(err, text, file) from None


# --------------------------------------------------------------------------- semantic checks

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


def check_domain(domain: Domain) -> Domain:
    """Check a parsed domain (types, names, arity, parameter types); return it with names resolved."""
    file = domain.file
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
    types = TypeHierarchy(domain)
    types.file = file
    objects = {c.name: c.types for c in domain.constants}
    for o in problem.objects:
        types.check(o.type, o.line, f"object {spelled(o.name)}")
        if o.name in objects and objects[o.name] != o.types:
            raise FormatError(f"object {spelled(o.name)!r} is declared twice", file=file, line=o.line)
        objects[o.name] = o.types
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
    goal = resolve(problem.goal, functions)
    checker.formula(goal, {})
    metric = problem.metric
    if metric is not None:
        metric = dataclasses.replace(metric, expr=_resolve_expr(metric.expr, functions))
        if isinstance(metric.expr, str) and metric.expr == "total-time":
            metric = dataclasses.replace(metric, expr=FHead(metric.expr, (), metric.line))
        checker.expr(metric.expr, {}, metric.line)
    return dataclasses.replace(problem, init=tuple(init), goal=goal, metric=metric)


# --------------------------------------------------------------------------- public parse API

def read_source(path: str | Path) -> str:
    """The text of a PDDL file; MissingFileError / FormatError when it cannot be read."""
    p = Path(path)
    try:
        return p.read_text(encoding="utf-8")
    except FileNotFoundError:
        from ..errors import MissingFileError
        raise MissingFileError(f"no such PDDL file: {p}", file=str(p)) from None
    except UnicodeDecodeError as e:
        raise FormatError(f"not a UTF-8 text file ({e.reason})", file=str(p)) from None


def parse_domain(text: str, file: str | None = None, *, check: bool = True) -> Domain:
    """Parse (and by default check) PDDL domain text."""
    domain = _Builder(file).domain(_parse(text, "domain", file))
    return check_domain(domain) if check else domain


def parse_problem(text: str, domain: Domain | None = None, file: str | None = None) -> Problem:
    """Parse PDDL problem text; checked against `domain` when given."""
    problem = _Builder(file).problem(_parse(text, "problem", file))
    return check_problem(problem, domain) if domain is not None else problem


def load_domain(path: str | Path) -> Domain:
    """Read, parse and check a domain file."""
    return parse_domain(read_source(path), str(path))


def load_problem(path: str | Path, domain: Domain | None = None) -> Problem:
    """Read and parse a problem file (any extension), checked against `domain` when given."""
    return parse_problem(read_source(path), domain, str(path))


def load(domain_path: str | Path, problem_path: str | Path) -> tuple[Domain, Problem]:
    """Read, parse and check a domain and a problem."""
    domain = load_domain(domain_path)
    return domain, load_problem(problem_path, domain)


# --------------------------------------------------------------------------- features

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


# --------------------------------------------------------------------------- writer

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
