"""PDDL parsing: the corpus and probe domains round-trip; syntax and semantic errors name file/line."""

from __future__ import annotations

from pathlib import Path

import pytest

from kauthpy.errors import FormatError
from kauthpy.task import pddl
from kauthpy.task.pddl import (Atom, Compare, DurativeAction, Equals, FHead, FluentInit, Not,
                               Timed, load, load_domain, load_problem, parse_domain, parse_problem,
                               write_domain, write_problem)

from corpus import SHARED

PROBE = SHARED / "docs" / "planner_probe"
WAREHOUSE = SHARED / "kautham-demos" / "demos" / "OMPL_geo_demos" / "Tiago_warehouse" / "ff-domains"
PROBES = ["classical", "numeric", "numeric_noforall", "temporal", "temporal_noforall",
          "temporal_prop"]
WAREHOUSE_PROBLEMS = ["manipulation_problem_picklist", "manipulation_problem_warehouse_can"]

# A domain of our own: typing with a hierarchy, constants, negative preconditions, equality.
BAR_DOMAIN = """; the bartender's domain, cut down
(define (domain Bartender)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types location hand - object glass bottle - item)
  (:constants LEFT-HAND RIGHT-HAND - hand PREPARATION-TABLE - location)
  (:predicates (at ?l - location) (holding ?h - hand ?o - item) (free-hand ?h - hand)
               (obj-at ?o - item ?l - location) (glass-empty ?g - glass) (glass-filled ?g - glass)
               (connected ?a ?b - location))
  (:action move
    :parameters (?from ?to - location)
    :precondition (and (at ?from) (connected ?from ?to) (not (= ?from ?to)))
    :effect (and (not (at ?from)) (at ?to)))
  (:action pick
    :parameters (?h - hand ?o - item ?l - location)
    :precondition (and (at ?l) (obj-at ?o ?l) (free-hand ?h))
    :effect (and (holding ?h ?o) (not (free-hand ?h)) (not (obj-at ?o ?l))))
  (:action place
    :parameters (?h - hand ?o - item ?l - location)
    :precondition (and (at ?l) (holding ?h ?o))
    :effect (and (obj-at ?o ?l) (free-hand ?h) (not (holding ?h ?o))))
  (:action prepare_drink
    :parameters (?g - glass)
    :precondition (and (at PREPARATION-TABLE) (obj-at ?g PREPARATION-TABLE) (glass-empty ?g)
                       (free-hand LEFT-HAND) (free-hand RIGHT-HAND) (not (glass-filled ?g)))
    :effect (and (not (glass-empty ?g)) (glass-filled ?g))))
"""

BAR_PROBLEM = """(define (problem deliver-drink) (:domain BARTENDER)
  (:objects HOME SHELF TABLE1 - location glass1 - glass)
  (:init (at HOME) (free-hand LEFT-HAND) (free-hand RIGHT-HAND) (obj-at glass1 SHELF)
         (glass-empty glass1)
         (connected HOME SHELF) (connected SHELF HOME) (connected SHELF PREPARATION-TABLE)
         (connected PREPARATION-TABLE SHELF) (connected PREPARATION-TABLE TABLE1)
         (connected TABLE1 PREPARATION-TABLE))
  (:goal (and (obj-at glass1 TABLE1) (glass-filled glass1) (at home))))
"""


def corpus(path: Path) -> Path:
    if not path.is_file():
        pytest.skip(f"corpus file absent: {path}")
    return path


def roundtrip(domain: pddl.Domain, problem: pddl.Problem | None = None) -> None:
    text = write_domain(domain)
    again = parse_domain(text)
    assert again == domain, text
    assert write_domain(again) == text
    if problem is not None:
        ptext = write_problem(problem)
        assert parse_problem(ptext, again) == problem, ptext
        assert write_problem(parse_problem(ptext, again)) == ptext


@pytest.mark.parametrize("name", PROBES)
def test_probe_domains_parse_and_round_trip(name):
    domain, problem = load(corpus(PROBE / f"{name}_domain.pddl"), corpus(PROBE / f"{name}_problem.pddl"))
    roundtrip(domain, problem)


@pytest.mark.parametrize("name", WAREHOUSE_PROBLEMS)
def test_kautham_ff_domains_upper_case_requirements_and_problems_without_extension(name):
    domain = load_domain(corpus(WAREHOUSE / "manipulationdomain.pddl"))
    assert domain.requirements == (":typing",)              # written (:requirements :TYPING )
    assert domain.predicate("HANDEMPTY") is not None
    problem = load_problem(corpus(WAREHOUSE / name), domain)
    assert "tiago" in {o.name for o in problem.objects}
    roundtrip(domain, problem)


def test_names_are_lower_case_and_keep_their_spelling():
    domain = parse_domain(BAR_DOMAIN, "bar.pddl")
    problem = parse_problem(BAR_PROBLEM, domain, "bar_problem.pddl")
    assert domain.name == "bartender" and pddl.spelled(domain.name) == "Bartender"
    assert [c.name for c in domain.constants] == ["left-hand", "right-hand", "preparation-table"]
    assert "(define (domain Bartender)" in write_domain(domain)
    assert "LEFT-HAND RIGHT-HAND - hand" in write_domain(domain)
    assert "(at HOME)" in write_problem(problem)
    roundtrip(domain, problem)


def test_temporal_numeric_structures():
    domain, problem = load(corpus(PROBE / "temporal_domain.pddl"), corpus(PROBE / "temporal_problem.pddl"))
    action = domain.action("assemble")
    assert isinstance(action, DurativeAction)
    assert action.duration == Compare("=", "?duration", FHead("duration_of", ("?a", "?p")))
    assert {t.when for t in action.condition.args} == {"start"}
    assert any(isinstance(e, FluentInit) and e.fluent == FHead("cap_value", ("human", "strength"))
               and e.value.value == 2 for e in problem.init)
    assert problem.metric.direction == "minimize" and problem.metric.expr == FHead("total-time")
    assert pddl.features(domain, problem) >= {"durative-actions", "numeric", "universal-preconditions"}


def test_equality_versus_numeric_comparison():
    domain = parse_domain(BAR_DOMAIN)
    pre = domain.action("move").precondition
    assert Not(Equals("?from", "?to")) in pre.args
    numeric = parse_domain(
        "(define (domain n) (:predicates (p)) (:functions (f) (g ?x))"
        " (:action a :parameters (?x) :precondition (and (= f 3) (= (g ?x) f) (= ?x ?x))"
        " :effect (and (increase (f) 1) (assign (g ?x) (* 2 (- f))))))")
    parts = numeric.action("a").precondition.args
    assert parts[0] == Compare("=", FHead("f"), pddl.Num(3))
    assert parts[1] == Compare("=", FHead("g", ("?x",)), FHead("f"))
    assert parts[2] == Equals("?x", "?x")
    roundtrip(numeric)


def test_adl_constructs_round_trip():
    text = """(define (domain adl) (:requirements :adl :durative-actions :timed-initial-literals)
      (:types a b - object c - (either a b))
      (:predicates (p ?x - a) (q ?x) (r))
      (:functions (cost) - number)
      (:action act :parameters (?x - a ?y)
        :precondition (or (imply (p ?x) (r)) (exists (?z - b) (q ?z)) (forall (?z) (not (q ?z))))
        :effect (and (forall (?z - a) (when (p ?z) (and (not (p ?z)) (q ?z)))) (decrease (cost) 2.5)))
      (:durative-action dur :parameters (?x - a)
        :duration (and (>= ?duration 1) (<= ?duration 3))
        :condition (and (at start (p ?x)) (over all (r)) (at end (q ?x)))
        :effect (and (at start (not (p ?x))) (at end (p ?x)) (at end (increase (cost) ?duration))))
      (:derived (r) (exists (?x - a) (p ?x))))"""
    domain = parse_domain(text)
    problem = parse_problem("(define (problem x) (:domain adl) (:objects o1 - a o2 - b)"
                            " (:init (p o1) (= (cost) -1) (at 10.5 (q o2))) (:goal (r))"
                            " (:metric minimize (cost)))", domain)
    roundtrip(domain, problem)
    dur = domain.action("dur")
    assert Timed("all", Atom("r")) in dur.condition.args
    assert {"conditional-effects", "disjunctive-preconditions", "derived-predicates",
            "timed-initial-literals", "duration-inequalities"} <= pddl.features(domain, problem)


def syntax_error(tmp_path: Path, text: str, name: str = "domain.pddl") -> FormatError:
    path = tmp_path / name
    path.write_text(text)
    with pytest.raises(FormatError) as info:
        load_domain(path)
    return info.value


def test_syntax_error_names_file_line_and_column(tmp_path):
    text = ("(define (domain d)\n"
            "  (:predicates (p ?x))\n"
            "  (:action a :parameters (?x)\n"
            "     :precondition (and (p ?x)\n"
            "     :effect (p ?x)))\n")
    err = syntax_error(tmp_path, text)
    assert err.file == str(tmp_path / "domain.pddl") and err.line == 5
    assert "column 6" in err.message and "expected" in err.message and "found ':effect'" in err.message
    assert str(err).startswith(f"{tmp_path / 'domain.pddl'}:5: PDDL syntax error at column 6")


def test_unexpected_end_and_characters(tmp_path):
    err = syntax_error(tmp_path, "(define (domain d)\n  (:predicates (p ?x))\n")
    assert err.line == 2 and "the end of the file" in err.message
    err = syntax_error(tmp_path, "(define (domain d)\n  (:predicates (p ?x)) %)\n")
    assert err.line == 2 and "column 24" in err.message and "'%'" in err.message


@pytest.mark.parametrize("text, line, words", [
    ("(define (domain d)\n (:predicates (p ?x))\n (:action a :parameters (?x) :effect (q ?x)))",
     3, "undeclared predicate 'q'"),
    ("(define (domain d)\n (:predicates (p ?x))\n (:action a :parameters (?x)\n :effect (p ?x ?x)))",
     4, "takes 1 argument, found 2"),
    ("(define (domain d) (:types a b)\n (:predicates (p ?x - a))\n"
     " (:action a :parameters (?x - b) :effect (p ?x)))", 3, "parameter type mismatch"),
    ("(define (domain d) (:types a)\n (:predicates (p ?x - c)))", 2, "undeclared type 'c'"),
    ("(define (domain d) (:predicates (p ?x))\n (:action a :parameters (?x) :effect (p ?y)))",
     2, "variable ?y"),
    ("(define (domain d) (:predicates (p ?x))\n (:action a :parameters (?x) :effect (p obj)))",
     2, "undeclared object or constant 'obj'"),
    ("(define (domain d) (:predicates (p ?x) \n (p ?y)))", 2, "declared twice"),
    ("(define (domain d) (:requirements :strips :teleportation)\n (:predicates (p)))", 1,
     "unknown requirement :teleportation"),
])
def test_semantic_errors_name_file_and_line(tmp_path, text, line, words):
    err = syntax_error(tmp_path, text)
    assert err.file == str(tmp_path / "domain.pddl")
    assert err.line == line, err
    assert words in err.message, err


@pytest.mark.parametrize("text, words", [
    ("(define (problem p) (:domain bartender) (:objects x - location)\n (:init (at y)))",
     "undeclared object or constant 'y'"),
    ("(define (problem p) (:domain bartender) (:objects x - location)\n (:init (at x x)))",
     "takes 1 argument"),
    ("(define (problem p) (:domain bartender) (:objects x - location)\n (:init (free-hand x)))",
     "parameter type mismatch"),
    ("(define (problem p) (:domain bartender) (:objects x - wall)\n (:init))", "undeclared type 'wall'"),
    ("(define (problem p) (:domain other)\n (:init))", "is for domain 'other'"),
    ("(define (problem p) (:domain bartender)\n (:init) (:goal (at ?x)))", "variable ?x"),
    ("(define (problem p) (:domain bartender) (:objects x - location)\n (:init))", "no (:goal"),
    ("(define (problem p) (:domain bartender) (:objects x - location x - location)\n (:init) (:goal (at x)))",
     "'x' is declared twice"),
    ("(define (problem p) (:domain bartender) (:objects preparation-table - location)\n (:init) (:goal (and)))",
     "is declared twice: it is a constant of the domain already"),
    ("(define (problem p) (:domain bartender) (:requirements :quantum)\n (:init) (:goal (and)))",
     "unknown requirement :quantum"),
])
def test_problem_semantic_errors(tmp_path, text, words):
    domain = parse_domain(BAR_DOMAIN, "bar.pddl")
    path = tmp_path / "problem"
    path.write_text(text)
    with pytest.raises(FormatError) as info:
        load_problem(path, domain)
    assert info.value.file == str(path) and info.value.line in (1, 2)
    assert words in info.value.message, info.value


def test_missing_file_is_a_clear_error(tmp_path):
    from kauthpy.errors import MissingFileError
    with pytest.raises(MissingFileError):
        load_domain(tmp_path / "nope.pddl")


def test_a_leading_bom_is_read_and_a_device_is_refused(tmp_path):
    from kauthpy.task.pddl import read_source

    p = tmp_path / "d.pddl"
    p.write_bytes(b"\xef\xbb\xbf(define (domain d))")
    assert read_source(p) == "(define (domain d))"
    with pytest.raises(FormatError, match="a PDDL file expected, found a device"):
        read_source("/dev/zero")
