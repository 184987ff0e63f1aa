"""`kauthpy solve` and `kauthpy check` on a tampconfig: output, bad input, packaging of the built-ins.

Every bad input of issue 3 gives one clear message and a non-zero exit, and leaves no task file (and
no temporary file) behind.
"""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

from kauthpy.cli.main import main

from corpus import ROOT

BLOCK = ROOT / "tests" / "data" / "tamp_block"
CFG_NAME = "tampconfig_block.xml"
BUILTINS = ["APPROACHSECTION.py", "MOVE.py", "PICK.py", "PLACE.py", "PREPAREDRINK.py", "RETRACTARM.py"]


@pytest.fixture()
def scene(tmp_path) -> Path:
    dst = tmp_path / "scene"
    shutil.copytree(BLOCK, dst)
    return dst


def solve(scene: Path, *extra: str) -> tuple[int, Path]:
    out = scene.parent / "out" / "taskfile.xml"
    out.parent.mkdir(exist_ok=True)
    code = main(["solve", str(scene / CFG_NAME), "-o", str(out), "--seed", "7", "--planner", "kauthpy-astar",
                 *extra])
    return code, out


def edit(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    assert old in text, old
    path.write_text(text.replace(old, new, 1))


def nothing_written(out: Path) -> bool:
    return not out.exists() and list(out.parent.iterdir()) == []


def test_solve_prints_the_plan_and_each_action_and_writes_the_task_file(scene, capsys):
    code, out = solve(scene)
    assert code == 0 and out.is_file()
    text = capsys.readouterr().out
    assert "task plan 1 (kauthpy-astar" in text and "task plan 2" in text
    assert re.search(r"infeasible: \(approach_section picker shelf_a s1\): the goal is in collision: "
                     r"picker/reach touches crate/crate", text)
    # the summary: one line per accepted step with its motion time, its blocks and its plugin
    assert re.search(r" 4\. \(pick picker block2 s2\) +\d+\.\d\d s  Transit 4  \(PICK\.py\)", text)
    assert re.search(r"time: [\d.]+ s = task planning [\d.]+ s \(2 call\(s\)\) \+ motion planning [\d.]+ s \+ "
                     r"validation [\d.]+ s", text)
    assert f"wrote: {out}" in text
    assert out.read_text().startswith('<?xml version="1.0"?>\n<Task name= "block.xml" >\n\t<Initialstate>')
    # an existing file is not replaced without --force
    before = out.read_bytes()
    code, _ = solve(scene)
    assert code == 2 and "exists; pass --force" in capsys.readouterr().err and out.read_bytes() == before


def test_solve_json(scene, capsys):
    code, out = solve(scene, "--json")
    assert code == 0
    d = json.loads(capsys.readouterr().out)
    assert d["solved"] and d["output"] == str(out) and d["seed"] == 7
    assert d["infeasible"][0]["action"] == "(approach_section picker shelf_a s1)"
    assert [p["solved"] for p in d["task_plans"]] == [True, True]
    assert set(d["timings"]) >= {"task_planning", "motion_planning", "validation", "total"}
    assert d["validation"]["ok"] and d["actions"][3]["plugin"].endswith("PICK.py")


def test_same_seed_same_file_through_the_cli(scene, tmp_path):
    a, b = tmp_path / "a.xml", tmp_path / "b.xml"
    for out in (a, b):
        assert main(["solve", str(scene / CFG_NAME), "-o", str(out), "--seed", "11", "-q"]) == 0
    assert a.read_bytes() == b.read_bytes()


# --------------------------------------------------------------------------- bad input: one message, no file

@pytest.mark.parametrize("case", ["missing", "malformed", "pddl", "unsolvable", "vector", "plugin", "budget"])
def test_bad_input_gives_one_message_and_no_task_file(scene, capsys, case):
    cfg = scene / CFG_NAME
    expect_code, pattern = 2, ""
    if case == "missing":
        edit(cfg, '    <kautham name="block.xml"/>\n', "")
        pattern = r"tampconfig_block\.xml:\d+ <Problemfiles>: <Problemfiles> has no <kautham>"
    elif case == "malformed":
        edit(cfg, "<GoalControls>0.5 0.15 0</GoalControls>", "<GoalControls>0.5 0.l5 0</GoalControls>")
        pattern = r"tampconfig_block\.xml:\d+ <GoalControls>: .*'0\.l5'"
    elif case == "pddl":
        edit(scene / "block_domain.pddl", "(retracted ?r))\n    :effect (and (at ?r ?to)",
             "(retracted ?r)\n    :effect (and (at ?r ?to)")
        pattern = r"block_domain\.pddl:12: PDDL syntax error at column 5: expected '\(' or '\)', found ':effect'"
    elif case == "unsolvable":
        edit(scene / "block_problem.pddl", "(:goal (served T1))", "(:goal (section-of T1 SHELF_A))")
        expect_code, pattern = 1, r"(unsolvable|cannot be reached)"
    elif case == "vector":
        edit(cfg, "<GoalControls>0.466 0.9 1</GoalControls>", "<GoalControls>0.466 0.9</GoalControls>")
        pattern = r"<GoalControls> has 2 values but its control file arm_A\.cntr has 3 controls"
    elif case == "plugin":
        (scene / "actions").mkdir()
        (scene / "actions" / "PICK.py").write_text(
            "from kauthpy.tamp.protocol import Action\n\n"
            "def refine(ctx):\n"
            "    ratio = 1 / 0\n"
            "    yield ratio\n\n"
            "ACTION = Action(refine)\n")
        pattern = r"action plugin PICK\.py \(.*actions/PICK\.py:4\) raised ZeroDivisionError in refine \(pick picker"
    elif case == "budget":
        expect_code = 1
        pattern = (r"no refinable plan \(the replanning budget \(0 replans\) is exhausted\); infeasible actions: "
                   r"\(approach_section picker shelf_a s1\): the goal is in collision")
    args = ("--replans", "0") if case == "budget" else ()
    code, out = solve(scene, "-q", *args)
    err = capsys.readouterr().err
    assert code == expect_code, err
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: "), err
    assert re.search(pattern, lines[0]), lines[0]
    assert "Traceback" not in err
    assert nothing_written(out)


# --------------------------------------------------------------------------- kauthpy check on a tampconfig

def test_check_a_tampconfig_and_everything_it_names(scene, capsys):
    assert main(["check", str(scene / CFG_NAME)]) == 0
    out = capsys.readouterr().out
    assert "PDDL domain block_domain.pddl: 5 actions" in out and "pick (PICK.py, built-in)" in out
    assert "block.xml: query init: collision-free" in out and out.rstrip().endswith("ok")


def test_check_finds_a_missing_plugin_a_bad_vector_and_an_unknown_object(scene, capsys):
    edit(scene / "block_domain.pddl", "  (:action move", "  (:action hop\n    :parameters (?r - robot)\n"
         "    :precondition (at ?r HOME)\n    :effect (retracted ?r))\n  (:action move")
    edit(scene / "block_domain.pddl", "(:types robot location section block)",
         "(:types robot location section block)\n  (:constants HOME - location)")
    edit(scene / "block_problem.pddl", "(:objects PICKER - robot HOME SHELF_A", "(:objects PICKER - robot SHELF_A")
    edit(scene / CFG_NAME, "<GoalControls>0.466 0.9 1</GoalControls>", "<GoalControls>0.466 1.9 1</GoalControls>")
    edit(scene / CFG_NAME, 'kthname="block2"', 'kthname="block9"')
    assert main(["check", str(scene / CFG_NAME)]) == 2
    err = capsys.readouterr().err
    assert "no action plugin for 'hop'" in err
    assert "control 2 is 1.9, outside [0, 1]" in err
    assert "kthname='block9'>: block.xml has no obstacle called 'block9'" in err


def test_check_names_entries_whose_robot_link_or_object_does_not_exist(scene, capsys):
    text = (scene / CFG_NAME).read_text()
    edit(scene / CFG_NAME, "<Obj>block1</Obj>\n      <Link>2</Link>", "<Obj>block7</Obj>\n      <Link>99</Link>")
    first_rob = text.index("<Rob>0</Rob>")
    (scene / CFG_NAME).write_text((scene / CFG_NAME).read_text()[:first_rob] + "<Rob>3</Rob>"
                                  + (scene / CFG_NAME).read_text()[first_rob + len("<Rob>0</Rob>"):])
    assert main(["check", str(scene / CFG_NAME)]) == 2
    err = capsys.readouterr().err
    assert "<Rob>3</Rob>: block.xml has 1 robot(s)" in err
    assert "<Link>99</Link>: robot" in err and "<Obj>block7</Obj>: block.xml has no obstacle called 'block7'" in err
    assert f"{CFG_NAME}:80 <Link>" in err


def test_check_with_an_actions_folder(scene, tmp_path, capsys):
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "PICK.py").write_text("raise ImportError('broken on purpose')\n")
    assert main(["check", str(scene / CFG_NAME), "--actions", str(mine)]) == 2
    assert "PICK.py" in capsys.readouterr().err


# --------------------------------------------------------------------------- packaging

def test_the_package_list_names_every_subpackage():
    from setuptools import find_packages

    cfg = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    found = set(find_packages(str(ROOT), include=["kauthpy*"]))
    listed = set(cfg["packages"])
    assert found <= listed, f"add {sorted(found - listed)} to [tool.setuptools] packages in pyproject.toml"
    assert cfg["package-dir"] == {"kauthpy.builtin_actions": "actions"}


def test_builtins_load_from_a_real_non_editable_install(tmp_path):
    """pip install --no-deps --target DIR from a copy of the repository; load all six built-ins from DIR
    (and, where a C compiler is, the compiled collision checker was built into it)."""
    src = tmp_path / "src"
    src.mkdir()
    for name in ("pyproject.toml", "README.md", "setup.py"):
        shutil.copy(ROOT / name, src / name)
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc", "*.so")   # the extension must be built by pip
    shutil.copytree(ROOT / "kauthpy", src / "kauthpy", ignore=ignore)
    shutil.copytree(ROOT / "actions", src / "actions", ignore=ignore)
    target = tmp_path / "site"
    r = subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "--no-input", "--quiet",
                        "--target", str(target), str(src)], capture_output=True, text=True, cwd=tmp_path)
    if r.returncode != 0 and "setuptools" in (r.stdout + r.stderr) and "No matching distribution" in r.stderr:
        pytest.skip("pip cannot get setuptools>=68 for the isolated build here")
    assert r.returncode == 0, r.stderr[-2000:]
    assert (target / "kauthpy" / "builtin_actions" / "MOVE.py").is_file()
    if shutil.which("cc") or shutil.which("gcc"):
        assert list((target / "kauthpy" / "collision").glob("_fastcheck*")), "the C extension was not built"
    code = ("import sys; sys.path.insert(0, sys.argv[1]); import kauthpy.tamp.actions as a; r = a.load_actions([]); "
            "print(a.builtin_dir()); print(' '.join(sorted(p.file.name for p in r.plugins))); print(len(r.errors))")
    out = subprocess.run([sys.executable, "-I", "-c", code, str(target)], capture_output=True, text=True,
                         cwd=tmp_path, check=True).stdout.split("\n")
    assert out[0] == str(target / "kauthpy" / "builtin_actions")
    assert out[1].split() == BUILTINS and out[2] == "0"


# --------------------------------------------------------------------------- the bartender (one seed fast)

BARTENDER = ROOT / "tampconfigs" / "bartender.xml"
TWO_DRINKS = ROOT / "tampconfigs" / "bartender_two_drinks.xml"


def _served(poses: dict, glass: str, table_xy: tuple[float, float]) -> bool:
    x, y, z = poses[glass][:3]
    return abs(x - table_xy[0]) < 0.45 and abs(y - table_xy[1]) < 0.45 and 0.74 < z < 0.80


@pytest.mark.skipif(not BARTENDER.is_file(), reason="tampconfigs/bartender.xml is not there yet")
@pytest.mark.parametrize("seed", [1, pytest.param(2, marks=pytest.mark.slow), pytest.param(3, marks=pytest.mark.slow)])
def test_bartender_serves_a_filled_glass_and_validate_accepts_it(tmp_path, capsys, seed):
    """The main job end to end (seed 1 in the default run: about 8 s; every motion backend and the
    collision world's fast paths meet here, as no unit test brings them together)."""
    from kauthpy.tamp.replay import replay_file

    out = tmp_path / "taskfile_bartender.xml"
    assert main(["solve", str(BARTENDER), "-o", str(out), "--seed", str(seed), "--json", "-q"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["solved"] and any(a.startswith("(prepare_drink madar glass1") for a in d["plan"])
    assert main(["validate", str(out), "--tampconfig", str(BARTENDER)]) == 0
    assert _served(replay_file(out, tampconfig=BARTENDER).final_poses, "glass1", (4.5, 3.7))   # on table2


@pytest.mark.slow
@pytest.mark.skipif(not TWO_DRINKS.is_file(), reason="tampconfigs/bartender_two_drinks.xml is not there yet")
def test_bartender_serves_two_drinks_to_two_tables(tmp_path, capsys):
    from kauthpy.tamp.replay import replay_file

    out = tmp_path / "taskfile_two.xml"
    assert main(["solve", str(TWO_DRINKS), "-o", str(out), "--seed", "1", "-q"]) == 0
    capsys.readouterr()
    report = replay_file(out, tampconfig=TWO_DRINKS)
    assert report.ok
    assert _served(report.final_poses, "glass1", (4.2, 1.2)) and _served(report.final_poses, "glass2", (4.5, 3.7))


@pytest.mark.parametrize("target", ["block_domain.pddl", "block.xml", "models/picker.urdf", "controls/base.cntr"])
def test_solve_never_overwrites_a_file_it_reads_even_with_force(scene, capsys, target):
    before = (scene / target).read_bytes()
    code = main(["solve", str(scene / CFG_NAME), "-o", str(scene / target), "--force", "--seed", "7",
                 "--planner", "kauthpy-astar", "-q"])
    assert code == 2 and "is a file the tampconfig reads" in capsys.readouterr().err
    assert (scene / target).read_bytes() == before


def test_solve_refuses_what_check_refuses_in_the_problem_references(scene, capsys):
    """An entry's <Rob> or an <Initial> kthname the Kautham problem lacks: exit 2 naming the line, as
    kauthpy check does, before any planning."""
    cfg = scene / CFG_NAME
    text = cfg.read_text()
    cfg.write_text(text.replace("<Rob>0</Rob>", "<Rob>7</Rob>", 1))
    code, _ = solve(scene)
    err = capsys.readouterr().err
    assert code == 2 and "<Rob>7</Rob>: block.xml has 1 robot(s), numbered from 0" in err
    assert main(["check", str(cfg)]) == 2
    assert "<Rob>7</Rob>" in capsys.readouterr().err


def test_a_durative_action_is_refused_by_check_and_by_solve_before_planning(scene, capsys):
    """A temporal domain (Kairos would plan it) cannot be refined step by step: both commands name the
    domain file and the action's line, and nothing is written."""
    domain = scene / "block_domain.pddl"
    edit(domain, "(:requirements :strips :typing)", "(:requirements :strips :typing :durative-actions)")
    edit(domain, """  (:action move
    :parameters (?r - robot ?from - location ?to - location)
    :precondition (and (at ?r ?from) (connected ?from ?to) (retracted ?r))
    :effect (and (at ?r ?to) (not (at ?r ?from))))""", """  (:durative-action move
    :parameters (?r - robot ?from - location ?to - location)
    :duration (= ?duration 5)
    :condition (and (at start (at ?r ?from)) (over all (connected ?from ?to)) (at start (retracted ?r)))
    :effect (and (at end (at ?r ?to)) (at start (not (at ?r ?from)))))""")
    line = domain.read_text().splitlines().index("  (:durative-action move") + 1
    want = f"block_domain.pddl:{line}: durative action 'move': the TAMP pipeline refines plans step by step"
    code, out = solve(scene, "--planner", "kairos")
    err = capsys.readouterr().err
    assert code == 2 and want in err and len(err.strip().splitlines()) == 1, err
    assert nothing_written(out)
    assert main(["check", str(scene / CFG_NAME)]) == 2
    assert want in capsys.readouterr().err


def test_a_pddl_action_without_a_plugin_is_named_at_its_domain_line(scene, capsys):
    domain = scene / "block_domain.pddl"
    edit(domain, "(:action move", "(:action drive")
    line = domain.read_text().splitlines().index("  (:action drive") + 1
    code, out = solve(scene)
    err = capsys.readouterr().err
    assert code == 2 and f"block_domain.pddl:{line}: (:action drive): no action plugin for 'drive'" in err, err
    assert "<Move" in err and "names no action of the PDDL domain" in err     # the tampconfig's warnings too
    assert nothing_written(out)


def test_check_warns_of_a_plugin_whose_file_names_another_action(scene, tmp_path, capsys):
    folder = tmp_path / "mine"
    folder.mkdir()
    (folder / "PICK.py").write_text("from kauthpy.tamp.protocol import Action\n\n"
                                    "def refine(ctx):\n    yield from ()\n\n"
                                    "ACTION = Action(refine, name='move')\n")
    main(["check", str(scene / CFG_NAME), "--actions", str(folder)])
    out = capsys.readouterr().out
    assert "warning: " in out and "PICK.py serves the action 'move' (its ACTION's name), not 'pick'" in out


def test_solve_and_check_work_in_a_working_directory_that_was_deleted(scene, tmp_path):
    gone = tmp_path / "gone"
    gone.mkdir()
    out = tmp_path / "task.xml"
    code = (f"import os, sys; os.chdir({str(gone)!r}); os.rmdir({str(gone)!r}); "
            f"sys.argv = ['kauthpy', 'solve', {str(scene / CFG_NAME)!r}, '-o', {str(out)!r}, '--seed', '7', "
            "'--planner', 'kauthpy-astar', '-q']; from kauthpy.cli.main import run; run()")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert r.returncode == 0 and out.exists(), r.stderr
