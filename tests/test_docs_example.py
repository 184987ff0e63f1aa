"""docs/actions.md's complete example, followed step by step on a copy of the shipped bartender:
the plugin, the PDDL and the tampconfig entry are taken from the page itself, so the page cannot
drift from what works."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from corpus import ROOT

DOC = ROOT / "docs" / "actions.md"


def blocks(section: str) -> list[tuple[str, str]]:
    """(language, text) of each fenced code block of one '## ' section of docs/actions.md."""
    text = DOC.read_text()
    start = text.index(f"## {section}")
    end = text.find("\n## ", start + 3)
    body = text[start:end if end >= 0 else None]
    return [(m.group(1), re.sub(r"(?m)^ {3}", "", m.group(2)))
            for m in re.finditer(r"```(\w+)\n(.*?)```", body, re.S)]


def close_of(text: str, start: int) -> int:
    """Index of the parenthesis closing the one opened at `start`."""
    depth = 0
    for i in range(start, len(text)):
        depth += {"(": 1, ")": -1}.get(text[i], 0)
        if depth == 0:
            return i
    raise AssertionError("unbalanced PDDL")


def kauthpy(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "kauthpy.cli.main", *args], cwd=cwd, capture_output=True,
                          text=True, timeout=600)


@pytest.fixture(scope="module")
def example(tmp_path_factory) -> Path:
    """The steps of the page, done: a tree with the plugin, the PDDL additions and the entry."""
    tree = tmp_path_factory.mktemp("wipe")
    for folder in ("tampconfigs", "problems", "controls"):                      # step 1
        shutil.copytree(ROOT / folder, tree / folder, ignore=shutil.ignore_patterns("__pycache__"))
    found = blocks("A complete example: `WIPE_TABLE.py`")[:4]     # then a sketch of alternatives
    assert [lang for lang, _ in found] == ["lisp", "lisp", "xml", "python"]
    predicate, action, entry, plugin = (t for _, t in found)
    (tree / "tampconfigs" / "actions").mkdir()
    (tree / "tampconfigs" / "actions" / "WIPE_TABLE.py").write_text(plugin)   # step 2
    domain = tree / "problems" / "bar" / "pddl" / "robot_bartender.pddl"               # step 3
    text = domain.read_text()
    end = close_of(text, text.index("(:predicates"))
    text = text[:end] + "\n    " + predicate.strip() + text[end:]
    last = text.rindex(")")
    domain.write_text(text[:last] + "\n" + action + text[last:])
    goal = tree / "problems" / "bar" / "pddl" / "deliver_drink.pddl"                    # step 4
    assert goal.read_text().count("(:goal (and") == 1
    goal.write_text(goal.read_text().replace("(:goal (and", "(:goal (and\n    (clean TABLE1)"))
    cfg = tree / "tampconfigs" / "bartender.xml"                                        # step 5
    assert cfg.read_text().count("<Actions>") == 1
    cfg.write_text(cfg.read_text().replace("<Actions>", "<Actions>\n" + entry, 1))
    return tree


def test_the_example_checks(example):
    out = kauthpy("check", "tampconfigs/bartender.xml", cwd=example)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "wipe_table (WIPE_TABLE.py, beside the tampconfig)" in out.stdout


def test_the_example_solves_and_validates_with_the_arm_back_where_it_was(example):
    out = kauthpy("solve", "tampconfigs/bartender.xml", "--seed", "7", "-o", "task.xml", cwd=example)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "(wipe_table madar table1)" in out.stdout
    assert "(wipe_table madar table1): leg 4 of 4 planned" in out.stdout    # ctx.log, under its step
    assert "jump" not in out.stdout
    check = kauthpy("validate", "task.xml", "--tampconfig", "tampconfigs/bartender.xml", cwd=example)
    assert check.returncode == 0 and "warning" not in check.stdout, check.stdout + check.stderr


def test_the_example_check_finds_a_waypoint_outside_the_control_range(example, tmp_path):
    cfg = tmp_path / "bartender.xml"
    text = (example / "tampconfigs" / "bartender.xml").read_text()
    cfg.write_text(text.replace("0.40 0.50 0.20 0.5 0.6 0.7", "0.40 0.50 1.70 0.5 0.6 0.7", 1)
                   .replace('name="/problems/bar/"', f'name="{example / "problems" / "bar"}/"'))
    shutil.copytree(example / "tampconfigs" / "actions", tmp_path / "actions")
    out = kauthpy("check", str(cfg), cwd=tmp_path)
    assert out.returncode == 2
    assert "waypoint 2 has a value outside [0, 1]" in out.stdout + out.stderr


def test_the_pages_python_check_snippet_runs_on_the_example(example, monkeypatch):
    snippet = [t for lang, t in blocks("Checking") if lang == "python"]
    assert len(snippet) == 1
    monkeypatch.chdir(example)
    names: dict = {}
    exec(compile(snippet[0], "docs/actions.md", "exec"), names)
    assert not [i for i in names["issues"] if i.level == "error"], names["issues"]
    assert names["plugin"].file.name == "WIPE_TABLE.py"
