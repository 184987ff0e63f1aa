"""PDDL domains and problems: the lark (LALR) grammar and the parse API; the public face of pddl_*.

Keywords and names are case-insensitive, as PDDL is: every name is stored in lower case as a
`Name`, a `str` that remembers its original spelling, which the writer prints back. The grammar
covers PDDL 2.1/3.1 without preferences, constraints and processes: requirements, types with
hierarchy and `either`, constants, predicates, functions, actions (and/or/not/imply/=/forall/
exists/when, numeric comparisons, assign/increase/decrease/scale-up/scale-down), durative
actions (:duration, at start/over all/at end), derived predicates; problems with objects, init
(atoms, `(= (f a) 3)`, timed literals), goal and metric. Every node keeps its line, so syntax
errors (with the column) and semantic errors (undeclared names, arity, types) name file and line.
The AST is in pddl_ast, the semantic checks in pddl_check, feature detection in pddl_features and
the writer in pddl_write; every public name of those is re-exported here.
"""

from __future__ import annotations

import dataclasses
from functools import lru_cache
from pathlib import Path

from lark import Lark, Token, Tree
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from ..errors import FormatError
from ..fileio import not_regular
from ..formats.grammar import lalr_parser
from .pddl_ast import (Action, And, Arith, Assign, Atom, Compare, Derived, Domain, DurativeAction, Equals, Exists,
                       Expr, FHead, FluentInit, Forall, Formula, Function, Imply, InitElement, Metric, Name, Not, Num,
                       Or, Predicate, Problem, spelled, Timed, TimedLiteral, TypedName, When)
from .pddl_check import TypeHierarchy, check_domain, check_problem, object_types, resolve
from .pddl_features import cost_functions, features, walk
from .pddl_write import format_number, write_domain, write_problem


__all__ = ["Action", "And", "Arith", "Assign", "Atom", "Compare", "Derived", "Domain", "DurativeAction",
           "Equals", "Exists", "Expr", "FHead", "FluentInit", "Forall", "Formula", "Function", "Imply",
           "InitElement", "Metric", "Name", "Not", "Num", "Or", "Predicate", "Problem", "spelled", "Timed",
           "TimedLiteral", "TypedName", "When", "TypeHierarchy", "check_domain", "check_problem",
           "object_types", "resolve", "cost_functions", "features", "walk", "format_number", "write_domain",
           "write_problem", "GRAMMAR", "read_source", "parse_domain", "parse_problem", "load_domain",
           "load_problem", "load"]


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
    return lalr_parser(GRAMMAR, lexer="contextual", start=["domain", "problem"],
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


MAX_NESTING = 100   # parentheses deeper than this are refused: no real domain needs them, and the
                    # recursive steps after parsing (building, checking, grounding) would overflow


def _nesting(text: str, file: str | None) -> None:
    """FormatError at the first parenthesis nested deeper than MAX_NESTING (comments skipped)."""
    depth, line = 0, 1
    for raw in text.splitlines():
        code = raw.split(";", 1)[0]
        for ch in code:
            if ch == "(":
                depth += 1
                if depth > MAX_NESTING:
                    raise FormatError(f"parentheses nested more than {MAX_NESTING} deep", file=file, line=line)
            elif ch == ")":
                depth -= 1
        line += 1


def _parse(text: str, start: str, file: str | None) -> Tree:
    _nesting(text, file)
    try:
        return _parser().parse(text, start=start)
    except UnexpectedInput as err:
        raise _syntax_error(err, text, file) from None


# --------------------------------------------------------------------------- public parse API

def read_source(path: str | Path) -> str:
    """The text of a PDDL file; MissingFileError / FormatError when it cannot be read."""
    p = Path(path)
    kind = not_regular(p)
    if kind is not None:
        raise FormatError(f"a PDDL file expected, found {kind}", file=str(p))
    try:
        return p.read_text(encoding="utf-8-sig")          # a leading BOM (some editors write one) is dropped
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

