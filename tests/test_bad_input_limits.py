"""Bad input found by fuzzing: sizes and numbers past what a run can hold, odd output paths, damaged
files. Each gives one clear error (exit 2) and leaves nothing behind; none is an internal error."""

from __future__ import annotations

import os
import shutil
import sqlite3
import subprocess
import sys

import pytest

from kauthpy.errors import FormatError, MeshError
from kauthpy.formats.inventor import parse_inventor
from kauthpy.task.pddl import MAX_NESTING, parse_domain

from corpus import ROOT

EXAMPLE = ROOT / "problems" / "bar_doorway.xml"


def run(*args, cwd=ROOT) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "kauthpy.cli.main", *map(str, args)], capture_output=True,
                          text=True, timeout=300, cwd=cwd)


def one_error(r: subprocess.CompletedProcess, *words: str) -> None:
    assert r.returncode == 2, (r.returncode, r.stderr[-500:])
    assert "internal error" not in r.stderr and "Traceback" not in r.stderr
    for w in words:
        assert w in r.stderr, (w, r.stderr)


def test_deeply_nested_pddl_is_refused_with_its_line():
    deep = "(and " * (MAX_NESTING + 5) + "(p)" + ")" * (MAX_NESTING + 5)
    text = f"(define (domain d)\n(:predicates (p))\n(:action a :parameters () :precondition {deep} :effect (p)))"
    with pytest.raises(FormatError) as info:
        parse_domain(text, "deep.pddl")
    assert "nested more than" in info.value.message and info.value.line == 3
    ok = "(and " * 20 + "(p)" + ")" * 20                    # real domains nest a few levels
    parse_domain(f"(define (domain d)\n(:predicates (p))\n(:action a :parameters () :precondition {ok} "
                 ":effect (p)))")


def test_an_inventor_use_bomb_is_refused_quickly():
    defs = ["DEF L0 Separator { Cube { width 0.01 height 0.01 depth 0.01 } }"]
    defs += [f"DEF L{k} Separator {{ USE L{k - 1} USE L{k - 1} }}" for k in range(1, 31)]
    with pytest.raises(MeshError) as info:
        parse_inventor("#Inventor V2.1 ascii\nSeparator {\n" + "\n".join(defs) + "\n}\n", "bomb.iv")
    assert "expands to more than" in info.value.message


def test_validate_a_conf_at_1e308(tmp_path):
    task = tmp_path / "t.xml"
    task.write_text('<?xml version="1.0"?>\n<Task name="x"><Transit>\n'
                    "<Conf> 1e308 1.0 0.25 0 0 0.7071067811865475 0.7071067811865476 </Conf>\n"
                    "<Conf> 0.8 1.0 0.25 0 0 0.7071067811865475 0.7071067811865476 </Conf>\n"
                    "</Transit></Task>\n")
    r = run("validate", task, "--problem", EXAMPLE)                 # a number no Conf can hold: bad input
    assert r.returncode == 2 and "internal error" not in r.stderr
    assert f"{task}:3 <Conf>: number '1e308' is out of range (at most 1e+06 in size)" in r.stderr


@pytest.mark.parametrize("args, words", [
    (["--time", "1e300"], ["--time", "to 1e+06"]),
    (["--param", "Range=1e-20"], ["Range 1e-20 is too small"]),
])
def test_plan_limits(args, words):
    one_error(run("plan", EXAMPLE, *args), *words)


def test_benchmark_run_counts_must_fit(tmp_path):
    bench = ROOT / "problems" / "bar" / "benchmark_move.xml"
    one_error(run("benchmark", bench, "-o", tmp_path / "out", "--runs", "99999999999999999999999"), "--runs")
    assert not (tmp_path / "out").exists()


def test_binary_controls_file(tmp_path):
    f = tmp_path / "c.txt"
    f.write_bytes(b"\xff\xfe\x00\x01")
    one_error(run("conf", EXAMPLE, "--controls-file", f), "not UTF-8")


def test_odd_output_paths(tmp_path):
    one_error(run("plan", EXAMPLE, "-o", tmp_path / ("c" * 300 + ".xml")), "File name too long")
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    one_error(run("plan", EXAMPLE, "--force", "-o", fifo), "not a regular file")
    assert fifo.is_fifo()
    own = tmp_path / "p.xml"
    shutil.copy(EXAMPLE, own)
    before = own.read_bytes()
    one_error(run("plan", own, "--force", "-o", own), "own input")
    assert own.read_bytes() == before
    target, link = tmp_path / "target.xml", tmp_path / "link.xml"
    link.symlink_to(target)
    r = run("plan", EXAMPLE, "--seed", 3, "--force", "-o", link)
    assert r.returncode == 0 and link.is_symlink() and target.read_text().startswith("<?xml")


def test_a_damaged_benchmark_database(tmp_path):
    bench = ROOT / "problems" / "bar" / "benchmark_move.xml"
    out = tmp_path / "out"
    r = run("benchmark", bench, "-o", out, "--runs", 1, "--max-time", 0.2, "--seed", 1, "--no-progress")
    assert r.returncode == 0, r.stderr[-800:]
    db = next(out.glob("*.db"))
    with sqlite3.connect(db) as c:
        c.execute("DROP TABLE plannerConfigs")
    one_error(run("benchmark", "report", out), "damaged", "plannerConfigs")


def test_a_query_outside_the_planning_space_is_named(tmp_path):
    """An offset past [0, 1] puts the init outside the Limits: check and plan say which number, where."""
    cntr = tmp_path / "shifted.cntr"
    cntr.write_text((ROOT / "controls" / "bar_planar.cntr").read_text().replace(
        '<DOF name="bar/X" value="0.5"/>', '<DOF name="bar/X" value="1.5"/>'))
    problem = tmp_path / "p.xml"
    problem.write_text(EXAMPLE.read_text().replace('robot="../controls/bar_planar.cntr"', f'robot="{cntr}"')
                       .replace('robot="models/', f'robot="{ROOT / "problems" / "models"}/')
                       .replace('obstacle="models/', f'obstacle="{ROOT / "problems" / "models"}/'))
    for command in ("check", "plan"):
        one_error(run(command, problem), "query init is outside the planning space", "bar/X", "<Query>")


def test_an_empty_output_name_and_a_missing_models_folder():
    one_error(run("plan", EXAMPLE, "-o", ""), "output file name is empty")
    r = run("plan", EXAMPLE, "--models", "/nonexistent/models")
    assert r.returncode == 2 and "--models: not a directory" in r.stderr
