"""Conformance of the control mapping with Kautham 5.1.1's own output (corpus `expected/`).

(a) every sample of every per-problem file, plus the problem metadata; (b) the TAMP control-file
swaps; (c) the two task files Kautham wrote; and the MADAR / missing-model load behaviour.
"""

from __future__ import annotations

import json
from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest
from lxml import etree

from kauthpy.errors import MissingFileError
from kauthpy.formats.taskfile_xml import read_taskfile
from kauthpy.model.problem import load_problem

from corpus import DEMOS, EXPECTED, MODELS


TOL = 1e-5


def _index() -> list[dict]:
    f = EXPECTED / "index.json"
    return json.loads(f.read_text())["problems"] if f.is_file() else []


def _ok_problems():
    ok = [p for p in _index() if p["status"] == "ok"]
    if not ok:
        return [pytest.param(None, marks=pytest.mark.skip(reason=f"corpus absent: {EXPECTED}"))]
    return [pytest.param(p, id=p["problem"]) for p in ok]


def need(path: Path) -> Path:
    if not path.exists():
        pytest.skip(f"corpus file absent: {path}")
    return path


@lru_cache(maxsize=None)
def _expected(name: str) -> dict:
    return json.loads((EXPECTED / name).read_text())


@lru_cache(maxsize=None)
def _problem(rel: str):
    return load_problem(DEMOS / rel, models=(MODELS,))


def conf_errors(got, exp, layout, *, f32_positions: bool = True) -> np.ndarray:
    """|got − exp| per number: base positions rounded to float32 first, quaternions up to sign."""
    got = np.asarray(got, dtype=float)
    exp = np.asarray(exp, dtype=float)
    assert got.shape == exp.shape, f"Conf has {got.size} numbers, Kautham's has {exp.size}"
    err = np.zeros(got.size)
    i = 0
    for se3, n in layout:
        if se3:
            pos = got[i:i + 3].astype(np.float32).astype(float) if f32_positions else got[i:i + 3]
            # tolerance relative to float32: allow one float32 ulp on top of the absolute 1e-5
            ulp = np.spacing(np.abs(exp[i:i + 3]).astype(np.float32)).astype(float)
            err[i:i + 3] = np.maximum(np.abs(pos - exp[i:i + 3]) - ulp, 0.0)
            q, qe = got[i + 3:i + 7], exp[i + 3:i + 7]
            sign = 1.0 if np.abs(q - qe).max() <= np.abs(q + qe).max() else -1.0
            err[i + 3:i + 7] = np.abs(sign * q - qe)
            i += 7
        err[i:i + n] = np.abs(got[i:i + n] - exp[i:i + n])
        i += n
    return err


def assert_conf(got, exp, layout, tol: float = TOL, what: str = "") -> None:
    err = conf_errors(got, exp, layout)
    k = int(np.argmax(err)) if err.size else 0
    assert not err.size or err[k] <= tol, (
        f"{what}: number {k} differs by {err[k]:.3g} (kauthpy {np.asarray(got)[k]!r}, "
        f"Kautham {np.asarray(exp)[k]!r})")


def assert_pose(got, exp, tol: float = TOL, what: str = "") -> None:
    got, exp = np.asarray(got, dtype=float), np.asarray(exp, dtype=float)
    assert np.abs(got[:3] - exp[:3]).max() <= tol, f"{what}: position {got[:3]} vs {exp[:3]}"
    dq = min(np.abs(got[3:] - exp[3:]).max(), np.abs(got[3:] + exp[3:]).max())
    assert dq <= tol, f"{what}: quaternion {got[3:]} vs {exp[3:]}"


# ----------------------------------------------------------------- (a) per-problem files

@pytest.mark.parametrize("entry", _ok_problems())
def test_samples(entry):
    exp = _expected(entry["file"])
    problem = _problem(entry["problem"])
    assert len(exp["samples"]) == entry["num_samples"]
    layout = problem.layout()
    for k, s in enumerate(exp["samples"]):
        c = np.array(s["controls"], dtype=float)
        assert_conf(problem.conf(c), s["conf"], layout, what=f"sample {k} ({s['source']})")
        assert problem.robot_controls.within_bounds(c) == s["within_bounds"], f"sample {k}"
    init, goal = exp["samples"][0], exp["samples"][1]
    assert (init["source"], goal["source"]) == ("init", "goal")
    np.testing.assert_array_equal(problem.init, init["controls"])
    np.testing.assert_array_equal(problem.goal, goal["controls"])


@pytest.mark.parametrize("entry", _ok_problems())
def test_metadata(entry):
    exp = _expected(entry["file"])
    problem = _problem(entry["problem"])
    rc = problem.robot_controls
    assert [r.name for r in problem.robots] == exp["robot_names"]
    assert list(rc.se3) == exp["se3_enabled"]
    assert [r.dof for r in problem.robots] == exp["dof_per_robot"]
    assert [[l.name for l in r.model.links[1:]] for r in problem.robots] == exp["link_names_per_robot"]
    assert rc.size == exp["num_controls"]
    assert rc.names == exp["control_names"]
    for r, home in zip(problem.robots, exp["home_per_robot"], strict=True):
        assert_pose(r.home, home, 1e-9, what=f"home of {r.name}")
    assert [o.name for o in problem.obstacles] == exp["obstacle_names"]
    states = problem.obstacle_states()
    assert sorted(states) == sorted(exp["obstacle_poses"])
    for name, pose in exp["obstacle_poses"].items():
        se3, joints = states[name]
        assert_pose(se3, pose["se3"], what=f"obstacle {name}")
        np.testing.assert_allclose(joints, pose["joints"], rtol=0, atol=TOL, err_msg=name)
    assert problem.conf_size == len(exp["samples"][0]["conf"])


def test_obstacle_controls_move_obstacles():
    """Table_Rooms_R2 moves its obstacles through an obstacle control file."""
    entry = next((p for p in _index() if p["problem"].startswith("Table_Rooms_R2/")), None)
    if entry is None:
        pytest.skip("corpus absent")
    problem = _problem(entry["problem"])
    assert problem.obstacle_controls.size > 0 and problem.spec.obstacle_controls
    exp = _expected(entry["file"])["obstacle_poses"]
    moved = [n for n, (pose, _) in problem.obstacle_states().items()
             if np.abs(pose - problem.obstacle(n).home).max() > 1e-9]
    assert moved, "no obstacle left its Home"
    for n in moved:
        assert_pose(problem.obstacle_states()[n][0], exp[n]["se3"], what=n)


# ----------------------------------------------------------------- (b) TAMP control-file swaps

def test_tamp_control_swaps():
    exp = json.loads(need(EXPECTED / "tiago_warehouse_tamp_controls.json").read_text())
    assert exp["problem"] == "Tiago_warehouse/tiago_warehouse_counterABC.xml"
    problem = load_problem(DEMOS / exp["problem"], models=(MODELS,))
    assert [o.name for o in problem.obstacles] == exp["obstacle_names"]
    for r, home in zip(problem.robots, exp["home_per_robot"], strict=True):
        assert_pose(r.home, home, 1e-9)
    assert len(exp["control_sets"]) == 2
    for cs in exp["control_sets"]:
        rc = problem.set_robot_controls(cs["control_file"])
        assert rc is problem.robot_controls
        assert rc.names == cs["control_names"] and rc.size == cs["num_controls"]
        assert list(rc.se3) == cs["se3_enabled"]
        layout = problem.layout()
        for k, s in enumerate(cs["samples"]):
            c = np.array(s["controls"], dtype=float)
            assert_conf(problem.conf(c), s["conf"], layout,
                        what=f"{cs['control_file']} sample {k} ({s['source']})")
            assert rc.within_bounds(c) == s["within_bounds"]
        states = problem.obstacle_states()
        for name, pose in exp["obstacle_poses"].items():
            assert_pose(states[name][0], pose["se3"], what=name)


# ----------------------------------------------------------------- (c) task files Kautham wrote

# The task files hold 6-significant-digit values (README: 4.6e-7 / 2.6e-6 / 5.0e-6 measured).
TASK_RTOL = 1e-6


def assert_task_conf(got, row, layout, what: str) -> None:
    err = conf_errors(got, row, layout)
    allowed = TOL + TASK_RTOL * np.abs(np.asarray(row, dtype=float))
    k = int(np.argmax(err - allowed))
    assert (err <= allowed).all(), f"{what}: number {k} differs by {err[k]:.3g}"


def test_chess_taskfile_ends_are_the_query():
    task = read_taskfile(need(DEMOS / "chess" / "taskfile_kthconfig.xml"))
    problem = _problem("chess/OMPL_RRTconnect_chess_ur3_gripper_2.xml")
    (seg,) = task.segments
    assert seg.width == problem.conf_size == 40
    assert_task_conf(problem.conf(problem.init), seg.confs[0], problem.layout(), "first Conf vs Init")
    assert_task_conf(problem.conf(problem.goal), seg.confs[-1], problem.layout(), "last Conf vs Goal")


def _tampconfig_actions():
    root = etree.parse(str(need(DEMOS / "Tiago_warehouse" / "tampconfig_warehouse_can.xml")),
                       etree.XMLParser(resolve_entities=False, no_network=True)).getroot()
    actions = root.find("Actions")

    def vec(el, name):
        return [float(v) for v in el.findtext(name).split()]

    move_ab = next(m for m in actions.iter("Move")
                   if (m.get("region_from"), m.get("region_to")) == ("COUNTERA", "COUNTERB"))
    move_bc = next(m for m in actions.iter("Move")
                   if (m.get("region_from"), m.get("region_to")) == ("COUNTERB", "COUNTERC"))
    pick = next(actions.iter("Pick"))
    return [(move_ab.findtext("Cont").strip(), vec(move_ab, "InitControls")),
            (pick.findtext("Cont").strip(), vec(pick, "Regioncontrols")),
            (move_bc.findtext("Cont").strip(), vec(move_bc, "InitControls"))]


def test_warehouse_taskfile_starts_are_the_tampconfig_controls():
    task = read_taskfile(need(DEMOS / "Tiago_warehouse" / "taskfile_tampconfig_warehouse_can.xml"))
    steps = _tampconfig_actions()
    assert steps[0] == ("controls/tiago_simple_only_mobile.cntr", [0.722, 0.555, 0.75])
    assert steps[1] == ("controls/tiago_warehouse_arm_torso_gripper_counterB.cntr",
                        [0.474, 0.05, 0.08, 0.657, 0.891, 0.131, 0.5, 0.5, 0.5])
    problem = load_problem(DEMOS / "Tiago_warehouse" / "tiago_warehouse_counterABC.xml", models=(MODELS,))
    can = next(o for o in task.initial_state if o.name == "can")
    home = problem.obstacle("can").home
    assert_pose(home, problem.obstacle_states()["can"][0])
    np.testing.assert_allclose(home[:3], can.pose[:3], atol=1e-12)
    assert len(task.segments) == 3
    for k, (seg, (cntr, controls)) in enumerate(zip(task.segments, steps)):
        problem.set_robot_controls(cntr)
        assert seg.width == problem.conf_size == 24
        assert_task_conf(problem.conf(controls), seg.confs[0], problem.layout(),
                         f"first Conf of Transit {k + 1} vs {cntr} {controls}")


# ----------------------------------------------------------------- MADAR and missing models

@pytest.mark.parametrize("rel", ["MADAR/madar_full.xml", "MADAR/madar_chess_full.xml"])
def test_madar_loads_with_a_missing_visual_warning(rel):
    problem = load_problem(need(DEMOS / rel), models=(MODELS,))
    notes = " ".join(problem.warnings)
    assert "estructura_asm.dae" in notes and "wheel.dae" in notes
    assert problem.robot_controls.size > 0
    c = problem.init
    assert problem.conf(c).shape == (problem.conf_size,)
    assert np.isfinite(problem.conf(c)).all()


@pytest.mark.parametrize("rel, missing, line, element", [
    ("chess/OMPL_RRTconnect_chess_ur3_gripper_1_bare.xml", "obstacles/chess/flat_support.urdf", 3,
     "Obstacle"),
    ("MADAR/madar_chess.xml", "robots/MADAR/madar_arm_right.urdf", 5, "Robot"),
])
def test_missing_model_files(rel, missing, line, element):
    path = need(DEMOS / rel)
    with pytest.raises(MissingFileError) as info:
        load_problem(path, models=(MODELS,))
    e = info.value
    assert missing in e.message and missing in str(e)
    assert (e.file, e.line, e.element) == (str(path), line, element)
