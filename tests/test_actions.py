"""Action plugins: discovery by path, naming rules, load-time validation, run_plugin, the built-in MOVE.

Here the built-in MOVE and the docs' WIPE_TABLE example are driven by a small fake motion service
(FakeMotion) to pin down the plugin protocol (which goals a plugin asks for, what it yields when a
motion fails). The same plugins run against the real motion service, on real problems, in
test_tamp_pipeline.py, test_cli_solve.py and test_tamp_warehouse.py.
"""

from __future__ import annotations

import re
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from kauthpy.errors import KauthpyError, MissingFileError
from kauthpy.formats.tampconfig_xml import parse_tampconfig
from kauthpy.tamp import (ActionContext, ActionPluginError, ActionResult, ActionStatus,
                          GroundAction, Motion, MotionService, Segment, WorldChange, WorldState,
                          action_search_path, builtin_dir, check_actions, check_plugin, load_actions,
                          run_plugin)

from corpus import ROOT

DATA = Path(__file__).resolve().parent / "data"
BAR = DATA / "tamp_bar" / "tampconfig_bar.xml"
DOC = ROOT / "docs" / "actions.md"

PLUGIN = '''
from kauthpy.tamp.protocol import Action, ActionResult

def refine(ctx):
    yield ActionResult.no_alternative({tag!r})

ACTION = Action(refine{extra})
'''


class FakeMotion:
    """A stand-in MotionService: straight lines in control space; goals listed in `blocked` fail."""

    def __init__(self, blocked=()):
        self.blocked = {tuple(b) for b in blocked}
        self.calls = []
        self.control_file = None

    def plan(self, goal_controls, *, control_file=None, init_controls=None, time_limit=None,
             attached=None):
        self.calls.append(dict(goal=tuple(goal_controls), control_file=control_file,
                               init=None if init_controls is None else tuple(init_controls),
                               time_limit=time_limit))
        if tuple(goal_controls) in self.blocked:
            return Motion(np.zeros((0, 0)), False, "fake planner: goal in collision")
        a, b = np.asarray(init_controls, float), np.asarray(goal_controls, float)
        rows = np.linspace(a, b, 4)
        return Motion(rows, True, "", controls=rows, control_file=str(control_file))

    def ik(self, robot, link, pose):
        return None

    def set_control_file(self, path):
        self.control_file = path

    def is_valid(self, controls):
        return True


def plugin(folder: Path, name: str, tag: str | None = None, extra: str = "", text: str | None = None) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    p = folder / name
    p.write_text(text if text is not None else PLUGIN.format(tag=tag or f"{folder.name}/{name}",
                                                             extra=extra))
    return p


def first(plugin_, ctx) -> ActionResult:
    return next(iter(run_plugin(plugin_, ctx)))


def tag_of(registry, action, ctx=None) -> str:
    return next(iter(registry.get(action).refine(ctx))).message


def context(step, *, world=None, motion=None, config=None, param_names=None):
    config = config or parse_tampconfig(BAR)
    entry = config.find_entry(step, param_names=param_names)
    return ActionContext(GroundAction(step[0], step[1:]), entry, world or WorldState.from_config(config),
                         motion or FakeMotion(), config, time_limit=2.5)


# --------------------------------------------------------------------------- discovery

def test_builtins_ship_inside_the_package():
    assert builtin_dir() == ROOT / "actions"          # installed as the package kauthpy.builtin_actions
    reg = load_actions([])
    move = reg.get("MOVE")
    assert move.origin == "built-in" and move.file.name == "MOVE.py"
    assert move.module.startswith("kauthpy_actions.")
    assert reg.errors == ()
    assert '"kauthpy.builtin_actions" = "actions"' in (ROOT / "pyproject.toml").read_text()


def test_plugin_beside_the_tampconfig_needs_no_registration(tmp_path):
    cfg = tmp_path / "bar" / "tampconfig.xml"
    plugin(tmp_path / "bar" / "actions", "WIPE_TABLE.py", "beside")
    dirs = action_search_path(cfg)
    assert [d.origin for d in dirs] == ["beside the tampconfig"]
    reg = load_actions(dirs)
    assert reg.get("wipe_table").origin == "beside the tampconfig"
    assert tag_of(reg, "wipe_table") == "beside"
    assert reg.names()[0] == "WIPE_TABLE" and "move" in reg.names()
    assert action_search_path(tmp_path / "elsewhere" / "t.xml") == []


def test_actions_dir_overrides_beside_which_overrides_builtin(tmp_path):
    cfg = tmp_path / "bar" / "tampconfig.xml"
    plugin(tmp_path / "bar" / "actions", "WIPE_TABLE.py", "beside")
    plugin(tmp_path / "bar" / "actions", "MOVE.py", "beside move")
    plugin(tmp_path / "mine", "wipe_table.py", "mine")
    reg = load_actions(action_search_path(cfg, [tmp_path / "mine"]))
    assert tag_of(reg, "WIPE_TABLE") == "mine"
    assert reg.get("wipe_table").origin == "--actions"
    assert tag_of(reg, "move") == "beside move"
    assert {(p.file.name, p.origin) for p in reg.shadowed} == {("WIPE_TABLE.py", "beside the tampconfig"),
                                                               ("MOVE.py", "built-in")}


def test_names_ignore_case_and_underscores(tmp_path):
    plugin(tmp_path, "APPROACHSECTION.py", "a")
    plugin(tmp_path, "retract_arm.py", "r")
    plugin(tmp_path, "whatever.py", "p", extra=', name="Prepare-Drink"')
    reg = load_actions([tmp_path], builtins=False)
    for name in ("approach_section", "Approach_Section", "APPROACHSECTION", "approach-section"):
        assert reg.get(name).file.name == "APPROACHSECTION.py"
    assert reg.get("RETRACTARM").file.name == "retract_arm.py"
    assert reg.get("prepare_drink").name == "Prepare-Drink"
    assert "preparedrink" in reg and "pick" not in reg


def test_import_by_path_leaves_sys_path_alone_and_names_are_unique(tmp_path):
    before = list(sys.path)
    plugin(tmp_path / "a", "PICK.py", "a")
    plugin(tmp_path / "b", "PICK.py", "b")
    ra, rb = load_actions([tmp_path / "a"], builtins=False), load_actions([tmp_path / "b"], builtins=False)
    assert sys.path == before
    assert ra.get("pick").module != rb.get("pick").module
    assert (tag_of(ra, "pick"), tag_of(rb, "pick")) == ("a", "b")
    assert sys.modules[ra.get("pick").module].__file__ == str(tmp_path / "a" / "PICK.py")


def test_broken_plugin_is_reported_with_its_file_while_others_load(tmp_path):
    plugin(tmp_path, "GOOD.py", "good")
    plugin(tmp_path, "SYNTAX.py", text="def refine(ctx)\n    yield 1\n")
    plugin(tmp_path, "RAISES.py", text="import math\n\nx = 1 / 0\n")
    plugin(tmp_path, "MISSING.py", text="import kauthpy_no_such_module\n")
    plugin(tmp_path, "_helper.py", text="raise RuntimeError('never imported')\n")
    reg = load_actions([tmp_path])
    assert reg.get("good").file.name == "GOOD.py"
    errs = {Path(e.file).name: e for e in reg.errors}
    assert set(errs) == {"SYNTAX.py", "RAISES.py", "MISSING.py"}
    assert errs["SYNTAX.py"].line == 1 and "SyntaxError" in str(errs["SYNTAX.py"])
    assert errs["RAISES.py"].line == 3 and "ZeroDivisionError: division by zero" in str(errs["RAISES.py"])
    assert "ModuleNotFoundError" in str(errs["MISSING.py"])
    with pytest.raises(ActionPluginError, match=r"RAISES\.py:3.*cannot be imported"):
        reg.get("raises")


def test_broken_override_is_not_silently_replaced_by_the_builtin(tmp_path):
    plugin(tmp_path, "MOVE.py", text="raise ValueError('half-written')\n")
    reg = load_actions([tmp_path])
    with pytest.raises(ActionPluginError, match="half-written") as ei:
        reg.get("move")
    assert ei.value.file == str(tmp_path / "MOVE.py")


@pytest.mark.parametrize("text, message", [
    ("x = 1\n", "defines neither ACTION nor ACTIONS"),
    ("ACTION = object()\n", "ACTION has no refine"),
    ("class A:\n    def refine(self, ctx):\n        yield\nACTION = A\n", r"ACTION is a class.*ACTION = A\(\)"),
    ("def refine():\n    yield\nclass A: pass\nACTION = A()\nACTION.refine = refine\n",
     r"refine must take one argument \(ctx\)"),
    ("from kauthpy.tamp import Action\nACTION = Action(refine=42)\n", "refine is a int, not a function"),
    ("from kauthpy.tamp import Action\nACTION = Action(lambda ctx: iter(()), arity='3')\n",
     "arity must be an integer"),
    ("from kauthpy.tamp import Action\nACTION = Action(lambda ctx: iter(()), name='')\n",
     "name must be the PDDL action name"),
    ("from kauthpy.tamp import Action\nACTION = Action(lambda ctx: iter(()), check=lambda e: [])\n",
     r"check must take two arguments \(entry, config\)"),
    ("from kauthpy.tamp import Action\nA = Action(lambda ctx: iter(()))\nACTION = A\nACTIONS = (A,)\n",
     "defines both ACTION and ACTIONS"),
    ("from kauthpy.tamp import Action\nACTIONS = (Action(lambda c: iter(())), Action(lambda c: iter(())))\n",
     r"ACTIONS\[0\] has no name"),
    ("ACTIONS = []\n", "ACTIONS must be a non-empty tuple"),
])
def test_validation_at_load_time_names_the_file(tmp_path, text, message):
    p = plugin(tmp_path, "BAD.py", text=text)
    reg = load_actions([tmp_path], builtins=False)
    assert reg.plugins == ()
    err = reg.errors[0]
    assert err.file == str(p) and re.search(message, err.message), err.message


def test_several_actions_in_one_file_and_duplicates_in_one_folder(tmp_path):
    plugin(tmp_path, "bartender.py", text=textwrap.dedent('''
        from kauthpy.tamp import Action, ActionResult
        def refine(ctx):
            yield ActionResult.no_alternative("bartender")
        ACTIONS = (Action(refine, name="pick", arity=4), Action(refine, name="place", arity=4))
    '''))
    reg = load_actions([tmp_path], builtins=False)
    assert reg.names() == ["pick", "place"] and reg.get("place").arity == 4
    plugin(tmp_path, "Pick.py", "second pick")
    reg = load_actions([tmp_path], builtins=False)
    (err,) = reg.errors
    assert "serve the same action" in err.message and "Pick.py" in err.message and "bartender.py" in err.message
    with pytest.raises(ActionPluginError, match="same action"):
        reg.get("pick")
    assert reg.get("place").file.name == "bartender.py"


def test_arity_mismatch_with_the_domain(tmp_path):
    plugin(tmp_path, "PICK.py", "p", extra=", arity=3")
    plugin(tmp_path, "PLACE.py", "p", extra=", arity=4")
    reg = load_actions([tmp_path], arities={"pick": 4, "place": 4}, builtins=False)
    assert reg.names() == ["PLACE"]
    (err,) = reg.errors
    assert err.file.endswith("PICK.py") and "arity 3 but the PDDL action takes 4" in err.message
    with pytest.raises(ActionPluginError, match="arity 3"):
        reg.get("pick")


def test_unknown_action_lists_plugins_and_folders(tmp_path):
    plugin(tmp_path, "PICK.py", "p")
    reg = load_actions([tmp_path])
    with pytest.raises(ActionPluginError) as ei:
        reg.get("wipe_table")
    msg = str(ei.value)
    assert "no action plugin for 'wipe_table'" in msg and "WIPE_TABLE.py" in msg
    assert str(tmp_path) in msg and str(builtin_dir()) in msg and "PICK (PICK.py)" in msg
    with pytest.raises(MissingFileError, match="actions folder not found"):
        load_actions([tmp_path / "typo"])


# --------------------------------------------------------------------------- run_plugin and check_plugin

def test_run_plugin_turns_an_exception_into_one_error_result(tmp_path):
    plugin(tmp_path, "WIPE_TABLE.py", text=textwrap.dedent('''
        from kauthpy.tamp import Action, ActionResult

        def refine(ctx):
            yield ActionResult.no_motion("first try failed")
            ratio = 1 / 0
            yield ActionResult.refined([])

        ACTION = Action(refine)
    '''))
    reg = load_actions([tmp_path], builtins=False)
    ctx = context(("move", "MADAR", "HOME", "SHELF"))
    results = list(run_plugin(reg.get("wipe_table"), ctx))
    assert [r.status for r in results] == [ActionStatus.NO_MOTION, ActionStatus.ERROR]
    msg = results[1].message
    assert f"WIPE_TABLE.py ({tmp_path / 'WIPE_TABLE.py'}:6)" in msg
    assert "ZeroDivisionError" in msg and "division by zero" in msg and "(move madar home shelf)" in msg
    assert "Traceback" not in msg and "\n" not in msg


def test_run_plugin_pulls_alternatives_lazily_and_checks_yields(tmp_path):
    plugin(tmp_path, "PICK.py", text=textwrap.dedent('''
        from kauthpy.tamp import Action, ActionResult
        PULLED = []
        def refine(ctx):
            for g in ("g1", "g2", "g3"):
                PULLED.append(g)
                yield ActionResult.refined([], alternative=g)
            yield "not a result"
        ACTION = Action(refine)
    '''))
    p = load_actions([tmp_path], builtins=False).get("pick")
    pulled = sys.modules[p.module].PULLED
    it = run_plugin(p, context(("move", "MADAR", "HOME", "SHELF")))
    assert next(it).alternative == "g1" and pulled == ["g1"]
    assert [r.alternative for r in it][:2] == ["g2", "g3"]
    last = list(run_plugin(p, context(("move", "MADAR", "HOME", "SHELF"))))[-1]
    assert last.status is ActionStatus.ERROR and "yielded a str, not an ActionResult" in last.message


def test_run_plugin_when_refine_is_not_a_generator(tmp_path):
    plugin(tmp_path, "PICK.py", text="from kauthpy.tamp import Action\n"
                                     "def refine(ctx):\n    raise KeyError('grasp')\n"
                                     "ACTION = Action(refine)\n")
    r = first(load_actions([tmp_path], builtins=False).get("pick"), context(("move", "MADAR", "HOME", "SHELF")))
    assert r.status is ActionStatus.ERROR and "PICK.py" in r.message and "KeyError" in r.message


def test_check_plugin_wraps_exceptions(tmp_path):
    plugin(tmp_path, "MOVE.py", text="from kauthpy.tamp import Action\n"
                                     "def check(entry, config):\n    return [entry.nope]\n"
                                     "ACTION = Action(lambda ctx: iter(()), check=check)\n")
    p = load_actions([tmp_path], builtins=False).get("move")
    cfg = parse_tampconfig(BAR)
    (issue,) = check_plugin(p, cfg.entries[0], cfg)
    assert issue.level == "error" and "MOVE.py" in issue.message and "AttributeError" in issue.message
    assert issue.line == cfg.entries[0].line


def test_check_plugin_survives_sys_exit_and_a_check_that_never_returns(tmp_path, monkeypatch):
    import kauthpy.tamp.actions as actions

    plugin(tmp_path, "MOVE.py", text="import sys\nfrom kauthpy.tamp import Action\n"
                                     "def check(entry, config):\n    sys.exit(3)\n"
                                     "ACTION = Action(lambda ctx: iter(()), check=check)\n")
    plugin(tmp_path, "PICK.py", text="from kauthpy.tamp import Action\n"
                                     "def check(entry, config):\n    while True:\n        pass\n"
                                     "ACTION = Action(lambda ctx: iter(()), check=check)\n")
    reg = load_actions([tmp_path], builtins=False)
    cfg = parse_tampconfig(BAR)
    (issue,) = check_plugin(reg.get("move"), cfg.entries[0], cfg)
    assert issue.level == "error" and "raised SystemExit in check of" in issue.message
    monkeypatch.setattr(actions, "CHECK_SECONDS", 0.5)
    (issue,) = check_plugin(reg.get("pick"), cfg.entries[0], cfg)
    assert issue.level == "error" and "did not return within 0.5 s; it was interrupted" in issue.message


def test_check_actions_reports_missing_plugins_and_arity(tmp_path):
    cfg = parse_tampconfig(BAR)
    reg = load_actions([])
    issues = check_actions(reg, cfg, domain={"move": 3, "pick": 3, "place": 4, "prepare_drink": 3})
    msgs = [str(i) for i in issues if i.level == "error"]
    bare = [str(i) for i in check_actions(load_actions([], builtins=False), cfg, domain={"pick": 3, "place": 4})]
    assert any("no action plugin for 'pick'" in m for m in bare)
    assert any("no action plugin for 'place'" in m for m in bare)
    assert any('<Pick robot="MADAR" hand="LEFT-HAND" object="GLASS1" section="SHELF_1"> has 4 attributes '
               "but the PDDL action pick takes 3" in m for m in msgs)
    assert not any("no action plugin for 'move'" in m for m in msgs)


# --------------------------------------------------------------------------- the protocol types

def test_protocol_imports_neither_pybullet_nor_ompl():
    code = ("import sys, kauthpy.tamp, kauthpy.tamp.actions; "
            "print('pybullet' in sys.modules, 'ompl' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, check=True)
    assert out.stdout.split() == ["False", "False"]


def test_world_state_apply_and_result_validation():
    cfg = parse_tampconfig(BAR)
    w = WorldState.from_config(cfg)
    assert w.object_poses["glass1"] == (0.60, 1.10, 0.735, 0, 0, 1, 0)
    assert w.controls == (0.5, 0.5, 0.5) and w.control_file.endswith("bar_base.cntr")
    seg = Segment("Transit", [[1, 2, 3], [4, 5, 6]], controls=[[0.1, 0.2, 0.3], [0.4, 0.5, 0.6]])
    w2 = w.apply(ActionResult.refined([seg], [WorldChange.attach("glass1", 0, 7)]))
    assert w2.attachments == {"glass1": (0, 7)} and w2.held_by(0) == ("glass1",)
    assert w2.controls == (0.4, 0.5, 0.6) and w2.conf == (4.0, 5.0, 6.0)
    w3 = w2.apply(ActionResult.refined([], [WorldChange.detach("glass1", (1, 1, 1, 0, 0, 1, 0))]))
    assert w3.attachments == {} and w3.object_poses["glass1"] == (1, 1, 1, 0, 0, 1, 0)
    with pytest.raises(KauthpyError, match="not attached"):
        w3.apply(ActionResult.refined([], [WorldChange.detach("glass1")]))
    with pytest.raises(KauthpyError, match="Transfer needs"):
        Segment("Transfer", [[0.0]])
    with pytest.raises(KauthpyError, match="expected Segment"):
        ActionResult.refined(["row"])
    with pytest.raises(KauthpyError, match="7 numbers"):
        WorldChange.set_pose("glass1", (1, 2, 3))
    assert ActionResult("no_motion").status is ActionStatus.NO_MOTION
    block = Segment("Transfer", [[1.0, 2.0]], "glass1", 0, 7).to_taskfile()
    assert (block.kind, block.objects, block.robot, block.link) == ("Transfer", ("glass1",), 0, 7)
    assert isinstance(FakeMotion(), MotionService)


# --------------------------------------------------------------------------- built-in MOVE (fake motion)

def test_builtin_move_plans_one_transit():
    motion = FakeMotion()
    ctx = context(("move", "MADAR", "HOME", "SHELF"), motion=motion)
    (r,) = list(run_plugin(load_actions([]).get("move"), ctx))
    assert r.status is ActionStatus.REFINED and len(r.segments) == 1
    seg = r.segments[0]
    assert seg.kind == "Transit" and seg.confs[0] == (0.5, 0.5, 0.5) and seg.confs[-1] == (0.75, 0.75, 0.25)
    (call,) = motion.calls
    assert call["control_file"] == BAR.parent / "controls" / "bar_base.cntr" and call["time_limit"] == 2.5
    assert ctx.world.apply(r).controls == (0.75, 0.75, 0.25)


def test_builtin_move_reverse_entry_and_transfer_when_holding():
    motion = FakeMotion()
    world = WorldState.from_config(parse_tampconfig(BAR)).apply(
        ActionResult.refined([], [WorldChange.attach("glass1", 0, 7)]))
    ctx = context(("move", "MADAR", "TABLE1", "SHELF"), world=world, motion=motion)
    assert ctx.entry.reversed
    (r,) = list(run_plugin(load_actions([]).get("move"), ctx))
    seg = r.segments[0]
    assert (seg.kind, seg.object, seg.robot, seg.link) == ("Transfer", "glass1", 0, 7)
    assert motion.calls[0]["init"] == (0.30, 0.20, 0.50) and motion.calls[0]["goal"] == (0.75, 0.75, 0.25)
    assert "reverse entry" in r.message


def test_builtin_move_failure_is_no_motion_with_the_planner_message():
    ctx = context(("move", "MADAR", "HOME", "SHELF"), motion=FakeMotion(blocked=[(0.75, 0.75, 0.25)]))
    (r,) = list(run_plugin(load_actions([]).get("move"), ctx))
    assert r.status is ActionStatus.NO_MOTION
    assert r.message == "(move madar home shelf): fake planner: goal in collision"


def test_builtin_move_check_and_missing_goal(tmp_path):
    (tmp_path / "controls").mkdir()
    (tmp_path / "controls" / "b.cntr").write_text((BAR.parent / "controls" / "bar_base.cntr").read_text())
    cfg_path = tmp_path / "t.xml"
    cfg_path.write_text('<Config><Problemfiles><pddldomain name="d"/><pddlproblem name="p"/>'
                        '<kautham name="k"/><directory name=""/></Problemfiles><Actions>\n'
                        '<Move robot="R" from="A" to="B"><Cont>controls/b.cntr</Cont></Move>\n'
                        "</Actions></Config>")
    cfg = parse_tampconfig(cfg_path)
    move = load_actions([]).get("move")
    (issue,) = check_plugin(move, cfg.entries[0], cfg)
    assert "has no <GoalControls>" in issue.message and issue.line == 2
    r = first(move, context(("move", "R", "A", "B"), config=cfg))
    assert r.status is ActionStatus.ERROR and "<GoalControls>" in r.message


# --------------------------------------------------------------------------- the documentation's example

def doc_blocks(lang: str) -> list[str]:
    return [textwrap.dedent(b) for b in re.findall(rf"^ *```{lang}\n(.*?)^ *```", DOC.read_text(),
                                                    re.S | re.M)]


class HereMotion(FakeMotion):
    """FakeMotion that also says where the robot is (the service's controls_at): 0.5 in 6 controls."""

    def controls_at(self, control_file):
        return (0.5,) * 6


def test_docs_wipe_table_example_works_as_written(tmp_path):
    code = next(b for b in doc_blocks("python") if b.startswith('"""WIPE_TABLE'))
    entry = next(b for b in doc_blocks("xml") if b.startswith("<Wipe_table")).replace(
        "../../controls/madar_left_arm_table1.cntr", "controls/bar_arm.cntr")     # this scene's arm set
    pddl = next(b for b in doc_blocks("lisp") if "wipe_table" in b)
    assert ":parameters (?r - robot ?t - location)" in pddl
    cfg_text = BAR.read_text().replace("<Actions>", "<Actions>\n" + entry)
    cfg_path = BAR.parent / "tampconfig_bar.xml"
    tmp_cfg = tmp_path / "tampconfig_bar.xml"
    tmp_cfg.write_text(cfg_text.replace('<directory name="/tests/data/tamp_bar/"/>',
                                        f'<directory name="{cfg_path.parent}"/>'))
    plugin(tmp_path / "actions", "WIPE_TABLE.py", text=code)
    cfg = parse_tampconfig(tmp_cfg)
    reg = load_actions(action_search_path(tmp_cfg))
    assert reg.errors == ()
    domain = {"move": 3, "pick": 4, "place": 4, "prepare_drink": 3, "wipe_table": 2}
    issues = check_actions(reg, cfg, domain)
    missing = sorted(re.search(r"no action plugin for '(\w+)'", i.message).group(1)
                     for i in issues if i.level == "error")
    assert missing == [], [str(i) for i in issues]     # wipe_table from actions/, the rest built in
    motion = HereMotion()
    ctx = context(("wipe_table", "MADAR", "TABLE1"), motion=motion, config=cfg, param_names=("r", "t"))
    (r,) = list(run_plugin(reg.get("wipe_table"), ctx))
    assert r.status is ActionStatus.REFINED and [s.kind for s in r.segments] == ["Transit"] * 4
    assert [c["goal"] for c in motion.calls] == [(0.45, 0.58, 0.13, 0.5, 0.5, 0.7),   # from where it is,
                                                 (0.40, 0.50, 0.20, 0.5, 0.6, 0.7),   # along the waypoints
                                                 (0.35, 0.42, 0.27, 0.5, 0.7, 0.7),
                                                 (0.5,) * 6]                          # and back
    ctx = context(("wipe_table", "MADAR", "TABLE1"), config=cfg,
                  motion=HereMotion(blocked=[(0.35, 0.42, 0.27, 0.5, 0.7, 0.7)]))
    r = first(reg.get("wipe_table"), ctx)
    assert r.status is ActionStatus.NO_MOTION and "leg 3 of 4" in r.message
    # a waypoint row that does not fit the control file is found by the plugin's check
    bad = cfg_text.replace("0.40 0.50 0.20 0.5 0.6 0.7", "0.40 0.50 0.20 0.5 0.6")
    tmp_cfg.write_text(bad.replace('<directory name="/tests/data/tamp_bar/"/>',
                                   f'<directory name="{cfg_path.parent}"/>'))
    cfg = parse_tampconfig(tmp_cfg)
    issues = check_actions(reg, cfg, domain)
    assert any("waypoint 2 has 5 values, bar_arm.cntr has 6 controls" in str(i) for i in issues)


def test_builtins_work_when_installed_outside_the_repository(tmp_path):
    """Copy what a wheel holds (the *.py of the packages setuptools finds) and load the built-ins from it."""
    from setuptools import find_packages

    site = tmp_path / "site"
    for pkg in find_packages(str(ROOT), include=["kauthpy*"]):
        src = ROOT.joinpath(*pkg.split("."))
        dst = site.joinpath(*pkg.split("."))
        dst.mkdir(parents=True)
        for f in src.glob("*.py"):
            (dst / f.name).write_bytes(f.read_bytes())
    (site / "kauthpy" / "builtin_actions").mkdir()          # pyproject maps actions/ to kauthpy.builtin_actions
    for f in (ROOT / "actions").glob("*.py"):
        (site / "kauthpy" / "builtin_actions" / f.name).write_bytes(f.read_bytes())
    code = ("import kauthpy.tamp.actions as a; r = a.load_actions([]); p = r.get('move'); "
            "print(p.file, p.origin)")
    out = subprocess.run([sys.executable, "-I", "-c", f"import sys; sys.path.insert(0, {str(site)!r}); {code}"],
                         capture_output=True, text=True, cwd=tmp_path, check=True)
    assert out.stdout.split() == [str(site / "kauthpy" / "builtin_actions" / "MOVE.py"), "built-in"]


def test_plugins_that_misbehave_in_odd_ways_are_named_errors(tmp_path, monkeypatch):
    """A refine raising GeneratorExit, an ACTION whose attribute raises, a plugin that is a folder or a
    dangling link, an import that hangs, an import that changes directory."""
    import os

    import kauthpy.tamp.actions as actions

    plugin(tmp_path / "a", "MOVE.py", text="from kauthpy.tamp import Action\n"
                                           "def refine(ctx):\n    raise GeneratorExit\n    yield\n"
                                           "ACTION = Action(refine)\n")
    (r,) = list(run_plugin(load_actions([tmp_path / "a"], builtins=False).get("move"),
                           context(("move", "MADAR", "HOME", "SHELF"))))
    assert r.status is ActionStatus.ERROR and "raised GeneratorExit in refine" in r.message
    plugin(tmp_path / "b", "MOVE.py", text="class A:\n    name = 'move'\n    @property\n    def refine(self):\n"
                                           "        raise RuntimeError('prop boom')\nACTION = A()\n")
    (err,) = load_actions([tmp_path / "b"], builtins=False).errors
    assert "ACTION cannot be read: RuntimeError: prop boom" in err.message
    (tmp_path / "c" / "MOVE.py").mkdir(parents=True)
    (tmp_path / "c" / "PICK.py").symlink_to(tmp_path / "nowhere.py")
    errs = sorted(e.message for e in load_actions([tmp_path / "c"]).errors)
    assert errs == ["action plugin is a dangling symbolic link, not a file", "action plugin is a directory, not a file"]
    monkeypatch.setattr(actions, "IMPORT_SECONDS", 0.5)
    plugin(tmp_path / "d", "MOVE.py", text="import os, time\nos.chdir('/')\ntime.sleep(30)\n")
    here = os.getcwd()
    (err,) = load_actions([tmp_path / "d"], builtins=False).errors
    assert "did not finish importing within 0.5 s" in err.message and os.getcwd() == here
