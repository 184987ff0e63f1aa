"""The robotic bartender (problems/bar/, controls/madar_*.cntr, tampconfigs/bartender*.xml): the problem
loads, the tampconfigs check clean and fit their control files, every control vector is collision-free in
the scene it meets, both PDDL problems solve and validate, every plan step finds its tampconfig entry."""

from __future__ import annotations

import importlib.util
import math
import sys

import numpy as np
import pytest

from kauthpy.formats.controls_xml import parse_controls
from kauthpy.formats.tampconfig_xml import check_tampconfig, parse_tampconfig
from kauthpy.formats.urdf import parse_urdf
from kauthpy.model.problem import load_problem

from corpus import ROOT

BAR = ROOT / "problems" / "bar"
PROBLEM = BAR / "bar.xml"
DOMAIN = BAR / "pddl" / "robot_bartender.pddl"
PDDL_PROBLEMS = {"deliver_drink": BAR / "pddl" / "deliver_drink.pddl",
                 "deliver_two_drinks": BAR / "pddl" / "deliver_two_drinks.pddl"}
TAMPCONFIGS = {"deliver_drink": ROOT / "tampconfigs" / "bartender.xml",
               "deliver_two_drinks": ROOT / "tampconfigs" / "bartender_two_drinks.xml"}
ENTRY_COUNTS = {"Move": 10, "Approach_section": 20, "Retractarm": 20, "Pick": 80, "Place": 80, "Prepare_drink": 8}
RAW_ARM_VECTORS = ("GlassPosition", "PourControls")
RAW_HAND_VECTORS = ("HandInitControls", "HandGoalControls")


def _tool():
    """problems/bar/tools/compute_controls.py, imported by path (it is a script, not a package)."""
    spec = importlib.util.spec_from_file_location("bar_compute_controls", BAR / "tools" / "compute_controls.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod                     # dataclasses look their module up while it loads
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def tool():
    return _tool()


@pytest.fixture(scope="module")
def domain():
    from kauthpy.task.pddl import load_domain
    return load_domain(DOMAIN)


def _params(domain) -> dict[str, tuple[str, ...]]:
    return {a.name: tuple(p.name for p in a.parameters) for a in domain.actions}


# --------------------------------------------------------------------------- the problem and the models


def test_bar_problem_loads_with_its_robot_and_obstacles():
    p = load_problem(PROBLEM)
    assert not p.warnings
    (robot,) = p.robots
    assert robot.name == "madar" and len(robot.model.links) == 24
    assert robot.model.link_index("left_tool_link") == 12 and robot.model.link_index("right_tool_link") == 23
    assert sorted(o.name for o in p.obstacles) == ["bottle", "bottle2", "glass1", "glass2", "glass3", "glass4",
                                                   "prep_table", "shelf", "table1", "table2", "walls"]
    assert p.robot_controls.names == ["x", "y", "yaw"] and p.conf_size == 7 + 23
    assert p.planner.name == "omplRRTConnect"
    assert dict((k, float(v)) for k, v, _ in p.planner.params)["Range"] == 1.0
    home = p.conf(p.init)
    assert np.allclose(home[:3], [2.6, 2.3, 0.0], atol=1e-5)
    shelf = p.conf(p.goal)
    assert np.allclose(shelf[:3], [1.5, 4.07, 0.0], atol=1e-5)
    assert np.allclose(shelf[3:7], [0, 0, math.sin(math.pi / 4), math.cos(math.pi / 4)], atol=1e-6)


def test_robot_urdf_follows_kauthams_rules():
    spec = parse_urdf(BAR / "models" / "robots" / "madar_like.urdf")
    names = [link.name for link in spec.links]
    parent = {j.child: j.parent for j in spec.joints}
    for k, name in enumerate(names[1:], 1):
        assert names.index(parent[name]) < k, f"{name} comes before its parent"
    assert all(link.visuals for link in spec.links)
    joints = {j.child: j for j in spec.joints}
    arm = [f"{h}_{n}" for h in ("left", "right") for n in ("shoulder_link", "upper_arm_link", "forearm_link",
                                                             "wrist_1_link", "wrist_2_link", "wrist_3_link")]
    for name in arm:
        j = joints[name]
        assert j.type == "revolute" and j.lower == pytest.approx(-math.pi, abs=1e-5)
        assert j.upper == pytest.approx(math.pi, abs=1e-5)
    fingers = [f"{h}_finger_{s}_link" for h in ("left", "right") for s in "ab"]
    assert all(joints[f].type == "prismatic" and (joints[f].lower, joints[f].upper) == (0.0, 0.05) for f in fingers)
    for path in (BAR / "models" / "obstacles").glob("*.urdf"):
        ob = parse_urdf(path)
        assert all(link.visuals and link.collisions for link in ob.links), path.name


def test_object_poses_agree_between_problem_tampconfig_and_layout(tool):
    p = load_problem(PROBLEM)
    home = {o.name: np.asarray(o.home[:3]) for o in p.obstacles}
    for path in TAMPCONFIGS.values():
        spec = parse_tampconfig(path)
        for o in spec.objects:
            assert np.allclose(home[o.kthname], o.pose[:3]), o.kthname
            assert o.pose[3:] == (0.0, 0.0, 1.0, 0.0)
    for glass, section in tool.GLASSES.items():
        assert np.allclose(home[glass], tool.SECTION[section].spot)
    assert np.allclose(home["bottle"], tool.BOTTLE_SPOT)


# --------------------------------------------------------------------------- the tampconfigs


@pytest.mark.parametrize("name", list(TAMPCONFIGS))
def test_tampconfig_checks_clean_and_names_the_right_files(name):
    spec = parse_tampconfig(TAMPCONFIGS[name])
    assert check_tampconfig(spec) == [] and spec.warnings == ()
    assert spec.files.directory == BAR
    assert spec.files.kautham.path == PROBLEM and spec.files.pddl_domain.path == DOMAIN
    assert spec.files.pddl_problem.path == PDDL_PROBLEMS[name]
    counts = {}
    for e in spec.entries:
        counts[e.tag] = counts.get(e.tag, 0) + 1
    assert counts == ENTRY_COUNTS
    (robot,) = spec.robots
    assert robot.controls == (0.42, 0.45, 0.0)
    for e in spec.entries:
        hand = (e.attr("hand") or "").upper()
        if e.link is not None and hand:
            assert e.link == {"LEFT-HAND": 12, "RIGHT-HAND": 23}[hand], e.label()


@pytest.mark.parametrize("name", list(TAMPCONFIGS))
def test_every_control_vector_fits_its_control_file(name):
    spec = parse_tampconfig(TAMPCONFIGS[name])
    sizes = {}

    def size(text):
        path = spec.require_control(text.strip())
        if path not in sizes:
            sizes[path] = len(parse_controls(path).names)
        return sizes[path]

    for e in spec.entries:
        vectors = [(e.cont, v) for v in (e.init_controls, e.goal_controls, *e.grasp_controls.values()) if v]
        if e.child("ArmCont") is not None:
            assert e.child("ArmCont").text.strip() == e.cont
            vectors += [(e.cont, row) for n in RAW_ARM_VECTORS for row in e.child(n).rows()]
            vectors += [(e.child("HandCont").text, e.child(n).floats()) for n in RAW_HAND_VECTORS]
        assert vectors, e.label()
        for cont, v in vectors:
            assert len(v) == size(cont), f"{e.label()}: {v} in {cont}"
            assert all(0.0 <= x <= 1.0 for x in v), f"{e.label()}: {v}"


def test_arm_sets_pin_the_base_where_the_moves_put_it(tool):
    """The SE3 offsets of every arm and hand set equal the Move controls of their location."""
    for loc, stem in tool.LOC_FILE.items():
        cx, cy, cyaw = tool.base_controls(loc)
        files = [f"madar_{h}_arm_{stem}.cntr" for h in ("left", "right")]
        files += [f"madar_{h}_hand_{s.file}.cntr" for h in ("left", "right") for s in tool.SECTIONS
                  if s.location == loc]
        for name in files:
            off = parse_controls(ROOT / "controls" / name).offsets
            got = {d.dof: d.value for d in off}
            assert (got["X"], got["Y"], got["X3"], got["X1"], got["X2"]) == (cx, cy, cyaw, 0.0, 0.0), name


@pytest.mark.parametrize("name", list(TAMPCONFIGS))
def test_every_entry_is_collision_free_in_its_scene(tool, name):
    lines = []
    assert tool.verify([TAMPCONFIGS[name]], log=lines.append), "\n".join(l for l in lines if "FAIL" in l)
    assert sum(l.lstrip().startswith("ok") for l in lines) == sum(ENTRY_COUNTS.values()) + 1


def test_the_problems_own_query_plans():
    from kauthpy.planning import plan
    out = plan(load_problem(PROBLEM), seed=1, time_limit=10)
    assert out.solved


# --------------------------------------------------------------------------- the task


def _planners():
    from kauthpy.task import registry
    found = registry.available()
    return [n for n in ("kauthpy-gbfs", "fast-downward") if not isinstance(found.get(n), str)]


@pytest.mark.parametrize("planner", ["kauthpy-gbfs", "fast-downward"])
@pytest.mark.parametrize("name", list(PDDL_PROBLEMS))
def test_pddl_problems_solve_validate_and_find_their_entries(domain, planner, name):
    if planner not in _planners():
        pytest.skip(f"task planner {planner} is not installed")
    from kauthpy.task import plan_task
    from kauthpy.task.ground import validate_plan
    from kauthpy.task.pddl import load_problem as load_pddl_problem

    result = plan_task(DOMAIN, PDDL_PROBLEMS[name], planner=planner, time_limit=60)
    plan = result.plan
    assert validate_plan(domain, load_pddl_problem(PDDL_PROBLEMS[name]), plan) == []
    steps = [(a.name, *a.args) for a in plan.actions]
    # the mend: every drink is poured while its glass stands on a preparation section, hands free
    for k, (act, *args) in enumerate(steps):
        if act == "prepare_drink":
            glass, section = args[1], args[2]
            assert section.startswith("prep-section")
            placed = [j for j, s in enumerate(steps[:k]) if s[0] == "place" and s[3] == glass and s[4] == section]
            assert placed, f"{glass} was not placed on {section} before prepare_drink"
    spec = parse_tampconfig(TAMPCONFIGS[name])
    params = _params(domain)
    for step in steps:
        by_name = spec.find_entry(step, param_names=params[step[0]])
        by_order = spec.find_entry(step)
        assert by_name == by_order
        assert by_name.tag.lower() == step[0]


def test_domain_keeps_the_seeds_actions_and_predicates(domain):
    assert sorted(a.name for a in domain.actions) == ["approach_section", "move", "pick", "place", "prepare_drink",
                                                      "retractarm"]
    preds = {p.name for p in domain.predicates}
    assert {"at", "holding", "obj-at", "hand-at", "section-of", "free-hand", "connected", "arm-retracted",
            "glass-empty", "glass-filled"} <= preds
    assert {c.name for c in domain.constants} == {"left-hand", "right-hand", "preparation-table"}


# --------------------------------------------------------------------------- refinement (slow)


@pytest.mark.slow
@pytest.mark.parametrize("name", list(TAMPCONFIGS))
def test_reference_refinement_of_the_plan(tool, name):
    """Every motion of every step of the Fast Downward plan, planned with the problem's planner (2 seeds)."""
    if "fast-downward" not in _planners():
        pytest.skip("fast-downward is not installed")
    assert tool.simulate([TAMPCONFIGS[name]], 2, "fast-downward", log=lambda *_: None)
