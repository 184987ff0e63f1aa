"""The TAMP pipeline on a scene of our own (tests/data/tamp_block): backtracking, plugins, the motion service.

The scene: a planar picker must serve a block on a table. The shortest plan fetches BLOCK1 from section
S1 of SHELF_A, but a crate on SHELF_A stands where the arm has to go, so that plan fails at
approach_section; the pipeline forbids that grounded action, replans from where the robot is, and the
second plan fetches BLOCK2 from S2 of SHELF_B.
"""

from __future__ import annotations

import re
import shutil
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

from kauthpy.errors import KauthpyError
from kauthpy.model.problem import load_problem
from kauthpy.tamp.motion_service import KauthpyMotionService, link_frame
from kauthpy.tamp.pipeline import TampNoSolution, solve_tamp
from kauthpy.tamp.protocol import WorldState

from corpus import ROOT, WAREHOUSE

BLOCK = ROOT / "tests" / "data" / "tamp_block"
CFG = BLOCK / "tampconfig_block.xml"
DOC = ROOT / "docs" / "actions.md"
BLOCKED = "(approach_section picker shelf_a s1)"


@pytest.fixture(scope="module")
def solved():
    events = []
    result = solve_tamp(CFG, seed=7, planner="kauthpy-astar", on_event=events.append)
    return result, events


def test_backtracking_forbids_the_blocked_section_and_the_second_plan_succeeds(solved):
    result, events = solved
    assert result.solved, result.message
    first, second = result.plans[0], result.plans[1]
    assert BLOCKED in first.actions and "(pick picker block1 s1)" in first.actions
    assert first.forbidden == [] and second.forbidden == [BLOCKED]
    assert second.from_step == 1 and second.actions[0] == "(move picker shelf_a shelf_b)"
    (bad,) = result.infeasible
    assert bad.action == BLOCKED and bad.plan == 0
    assert "goal is in collision" in bad.reason and "crate" in bad.reason
    assert result.plan == ["(move picker home shelf_a)"] + second.actions
    assert any(f"infeasible: {BLOCKED}" in e for e in events)
    # the failed attempt is in the history, not in the accepted steps
    assert [a.status for a in result.history if a.action == BLOCKED] == ["infeasible"]
    assert BLOCKED not in result.plan


def test_records_segments_timings_and_the_validated_task_file(solved):
    result, _ = solved
    kinds = [(k, o) for a in result.actions for k, _, o in a.segments]
    assert kinds[:4] == [("Transit", ""), ("Transit", ""), ("Transit", ""), ("Transit", "")]
    assert kinds[4:] == [("Transfer", "block2")] * 4          # from the pick to the place
    pick = next(a for a in result.actions if a.action.startswith("(pick"))
    assert pick.plugin.endswith("PICK.py") and pick.calls == 1 and pick.motion_time > 0
    t = result.timings
    assert set(t) >= {"task_planning", "motion_planning", "validation", "total"}
    assert t["task_planning"] + t["motion_planning"] + t["validation"] <= t["total"] + 1e-9
    assert result.validation.ok and result.validation.samples >= sum(len(s.confs) for s in result.task.segments)
    assert result.text.startswith('<?xml version="1.0"?>\n<Task name= "block.xml" >')
    # the block ends on the table, where the hand put it
    final = result.validation.final_poses["block2"]
    assert np.allclose(final[:3], (0.5, 0.6, 0.633), atol=1e-6)
    assert result.to_dict()["infeasible"][0]["action"] == BLOCKED


def test_same_seed_same_task_file_byte_for_byte(solved):
    again = solve_tamp(CFG, seed=7, planner="kauthpy-astar")
    assert again.text == solved[0].text
    other = solve_tamp(CFG, seed=8, planner="kauthpy-astar")
    assert other.solved and other.text != solved[0].text


def test_budgets_exhausted_list_the_infeasible_actions():
    result = solve_tamp(CFG, seed=7, planner="kauthpy-astar", replan_budget=0)
    assert not result.solved and result.text is None
    assert "replanning budget (0 replans) is exhausted" in result.message
    assert BLOCKED in result.message and "crate" in result.message
    with pytest.raises(TampNoSolution) as ei:
        result.raise_for_status()
    assert ei.value.exit_code == 1


# --------------------------------------------------------------------------- WIPE_TABLE, no registration

def doc_block(lang: str, start: str) -> str:
    blocks = [textwrap.dedent(b) for b in re.findall(rf"^ *```{lang}\n(.*?)^ *```", DOC.read_text(), re.S | re.M)]
    return next(b for b in blocks if b.startswith(start))


def wipe_scene(tmp_path: Path) -> Path:
    """The block scene plus a wipe_table action: PDDL, tampconfig entry and the docs' WIPE_TABLE.py."""
    scene = tmp_path / "scene"
    shutil.copytree(BLOCK, scene)
    dom = scene / "block_domain.pddl"
    text = dom.read_text().replace("(served ?s - section))", "(served ?s - section) (clean ?t - location))")
    text = text.rstrip()[:-1] + textwrap.dedent("""
      (:action wipe_table
        :parameters (?r - robot ?t - location)
        :precondition (and (at ?r ?t) (retracted ?r) (hand-empty ?r))
        :effect (clean ?t)))
    """)
    dom.write_text(text)
    prob = scene / "block_problem.pddl"
    prob.write_text(prob.read_text().replace("(:goal (served T1))", "(:goal (and (served T1) (clean TABLE)))"))
    cfg = scene / "tampconfig_block.xml"
    cfg.write_text(cfg.read_text().replace("  </Actions>", textwrap.dedent("""\
        <Wipe_table robot="PICKER" table="TABLE">
          <Rob>0</Rob>
          <Cont>controls/arm_T.cntr</Cont>
          <Waypoints>
            0 0 1
            0.5 0 1
            0.5 0.8 1
            0.5 0 1
            0 0 1
          </Waypoints>
        </Wipe_table>
      </Actions>""")))
    return scene


def test_wipe_table_dropped_into_actions_runs_end_to_end(tmp_path):
    scene = wipe_scene(tmp_path)
    code = doc_block("python", '"""WIPE_TABLE')
    (scene / "actions").mkdir()
    (scene / "actions" / "WIPE_TABLE.py").write_text(code)
    result = solve_tamp(scene / "tampconfig_block.xml", seed=3, planner="kauthpy-astar")
    assert result.solved, result.message
    wipe = next(a for a in result.actions if a.action == "(wipe_table picker table)")
    assert wipe.plugin == str(scene / "actions" / "WIPE_TABLE.py")
    assert [k for k, _, _ in wipe.segments] == ["Transit"] * 6        # to the 5 waypoints and back
    assert result.validation.ok


def test_wipe_table_from_an_actions_folder(tmp_path):
    scene = wipe_scene(tmp_path)
    mine = tmp_path / "my_actions"
    mine.mkdir()
    (mine / "WIPE_TABLE.py").write_text(doc_block("python", '"""WIPE_TABLE'))
    result = solve_tamp(scene / "tampconfig_block.xml", seed=3, planner="kauthpy-astar", actions_dirs=[mine])
    assert result.solved
    assert next(a for a in result.actions if a.action.startswith("(wipe_table")).plugin == str(mine / "WIPE_TABLE.py")


STUCK_MOVE = '''
from kauthpy.tamp import Action

def refine(ctx):
    while True:            # a plugin bug: never yields, never returns
        try:
            pass
        except Exception:  # and swallows what it can
            pass
    yield

ACTION = Action(refine)
'''


def test_a_plugin_that_never_returns_is_interrupted_at_the_time_budget(tmp_path):
    from kauthpy.tamp.pipeline import STUCK_GRACE

    mine = tmp_path / "stuck"
    mine.mkdir()
    (mine / "MOVE.py").write_text(STUCK_MOVE)
    t0 = time.perf_counter()
    result = solve_tamp(CFG, seed=7, planner="kauthpy-astar", actions_dirs=[mine], time_budget=2.0)
    took = time.perf_counter() - t0
    assert not result.solved and took < 2.0 + STUCK_GRACE + 20.0
    assert "action plugin MOVE.py did not return from (move picker home shelf_a) within the time budget " \
           f"(2 s and {STUCK_GRACE:g} s more); it was interrupted" in result.message


def test_a_plugin_calling_sys_exit_is_an_error_not_the_end_of_kauthpy(tmp_path):
    mine = tmp_path / "exiting"
    mine.mkdir()
    (mine / "MOVE.py").write_text("import sys\nfrom kauthpy.tamp import Action\n\n"
                                  "def refine(ctx):\n    sys.exit(0)\n    yield\n\nACTION = Action(refine)\n")
    with pytest.raises(KauthpyError) as info:
        solve_tamp(CFG, seed=7, planner="kauthpy-astar", actions_dirs=[mine])
    assert f"action plugin MOVE.py ({mine / 'MOVE.py'}:5) raised SystemExit" in str(info.value)


# --------------------------------------------------------------------------- the motion service

@pytest.fixture()
def service():
    problem = load_problem(BLOCK / "block.xml")
    s = KauthpyMotionService(problem, seed=1)
    s.set_control_file(BLOCK / "controls" / "base.cntr")
    s.begin_step(WorldState({}, {}, (0.5, 0.15, 0.0), str(BLOCK / "controls" / "base.cntr")))
    yield s
    s.close()


def test_no_query_plans_past_the_runs_deadline(service):
    """A run's time budget caps every motion query: past the deadline a query fails at once."""
    arm = BLOCK / "controls" / "arm_A.cntr"
    service.deadline = time.perf_counter() - 1.0
    t0 = time.perf_counter()
    m = service.plan((0.5, 0.5, 1.0), control_file=arm, init_controls=(0, 0, 1))
    assert not m.solved and "budget" in m.message and time.perf_counter() - t0 < 1.0
    service.deadline = time.perf_counter() + 60.0
    assert service.plan((0.5, 0.5, 1.0), control_file=arm, init_controls=(0, 0, 1)).solved


def test_service_plans_swaps_control_files_and_reexpresses_the_current_state(service):
    arm = BLOCK / "controls" / "arm_A.cntr"
    # the robot stands at SHELF_A with its arm retracted: in arm_A.cntr that is lift 0, reach 0, latch 1
    assert np.allclose(service.controls_at(arm), (0, 0, 1), atol=1e-9)
    assert service.controls_at(BLOCK / "controls" / "arm_B.cntr") is None      # arm_B fixes the base elsewhere
    m = service.plan((0.5, 0.5, 1.0), control_file=arm, init_controls=(0, 0, 1))
    assert m.solved and m.confs.shape[1] == 10 and m.control_file == str(arm)
    assert service.control_file == str(arm) and service.goal_of(m.confs[-1])[0] == (0.5, 0.5, 1.0)
    assert [c.solved for c in service.calls] == [True]
    blocked = service.plan((0.466, 0.9, 1), control_file=arm)
    assert not blocked.solved and "crate" in blocked.message
    assert [c.solved for c in service.calls] == [True, False] and service.calls[0].seed != service.calls[1].seed
    assert service.is_valid((0.5, 0.5, 1)) and not service.is_valid((0.466, 0.9, 1))


def test_service_ik_is_verified_by_forward_kinematics(service):
    arm = BLOCK / "controls" / "arm_B.cntr"
    service.set_control_file(arm)
    problem = service.problem
    want = link_frame(problem, service.flags, problem.robot_controls.conf((0.6, 0.6, 1.0)), 0, 2)
    c = service.ik(0, 2, want, start=(0.0, 0.0, 1.0))
    assert c is not None
    got = link_frame(problem, service.flags, problem.robot_controls.conf(c), 0, 2)
    assert np.allclose(got[:3, 3], want[:3, 3], atol=1e-3)
    # a pose this arm cannot reach (2 m up)
    far = want.copy()
    far[2, 3] += 2.0
    assert service.ik(0, 2, far) is None


# --------------------------------------------------------------------------- several held objects in one block

BAR = ROOT / "problems" / "bar" / "bar.xml"


@pytest.mark.skipif(not BAR.is_file(), reason="problems/bar/bar.xml is not there")
def test_two_held_objects_ride_on_the_link_that_holds_both_rigidly():
    from kauthpy.tamp.pipeline import _moves, _rigid_holder

    problem = load_problem(BAR)
    flags = (True,)
    width = 7 + problem.robots[0].dof
    rows = np.zeros((3, width))
    rows[:, 6] = 1.0                                        # identity base orientation
    rows[:, 0] = [1.0, 1.5, 2.0]                            # the base drives, both arms still
    left, right = 12, 23                                    # the tool links of the two hands
    assert _moves(problem, flags, rows, 0, left) and _moves(problem, flags, rows, 0, right)
    holder = _rigid_holder(problem, flags, rows, 0, [left, right])
    assert holder == 1                                      # the torso, their nearest common ancestor
    rows[2, 7 + 3] = 0.3                                    # a left-arm joint moves: no rigid holder
    assert _rigid_holder(problem, flags, rows, 0, [left, right]) is None


# --------------------------------------------------------------------------- Kautham's Tiago warehouse: IK grasps


@pytest.mark.skipif(not (WAREHOUSE / "tampconfig_warehouse_can.xml").is_file(),
                    reason="Kautham's Tiago warehouse demo is not in /work/shared")
def test_warehouse_pick_grasps_by_inverse_kinematics():
    """<Pick> gives <Grasptransf> (gripper pose in the can's frame); the service finds the arm by IK."""
    from kauthpy.formats.tampconfig_xml import parse_tampconfig
    from kauthpy.model.se3 import pose_to_matrix
    from kauthpy.tamp.motion_service import quat_pose

    cfg = parse_tampconfig(WAREHOUSE / "tampconfig_warehouse_can.xml")
    pick = cfg.entries_for("pick")[0]
    problem = load_problem(cfg.files.kautham.path)
    s = KauthpyMotionService(problem, seed=1)
    try:
        cont = cfg.resolve_control(pick.cont)
        s.set_control_file(cont)
        s.begin_step(WorldState({"can": cfg.objects[0].pose}, {}, pick.region_controls, str(cont)))
        can = pose_to_matrix(quat_pose(cfg.objects[0].pose))
        found = {}
        for gid, tf in pick.grasp_transf.items():
            target = can @ pose_to_matrix(np.asarray(tf))
            c = s.ik(0, pick.link, target, start=pick.region_controls)
            found[gid] = c
            if c is not None:
                got = link_frame(problem, s.flags, problem.robot_controls.conf(c), 0, pick.link)
                assert np.linalg.norm(got[:3, 3] - target[:3, 3]) < 1e-3
                assert c[-1] == 1.0          # the fingers (they do not move the tool link) open to clear the can
        assert found["lateralgrasp1"] is not None and found["lateralgrasp2"] is not None
        assert found["lateralgrasp3"] is None and "out of reach" in s.ik_failure
    finally:
        s.close()


def test_is_valid_with_a_vector_of_the_wrong_length_is_an_error(service):
    from kauthpy.errors import ControlError

    with pytest.raises(ControlError, match="is_valid: expected 3 controls"):
        service.is_valid([0.1] * 99)
    assert service.is_valid([0.5, 0.15, 0.0]) in (True, False)
    assert service.is_valid([0.5, 1.5, 0.0]) is False                # outside [0, 1]: just not valid


@pytest.mark.parametrize("restarts", [True, False])
def test_service_queries_follow_the_restarts_flag(monkeypatch, restarts):
    """omplRRT's restarts reach every motion query of a TAMP run (kauthpy solve --no-restarts turns them off)."""
    from kauthpy.motion import restarts as schedule

    monkeypatch.setattr(schedule, "UNIT", 2)          # a second tree after two iterations of the first
    problem = load_problem(BLOCK / "block.xml")
    s = KauthpyMotionService(problem, seed=1, planner="omplRRT", params={"Range": "0.01"}, restarts=restarts)
    try:
        s.set_control_file(BLOCK / "controls" / "base.cntr")
        s.begin_step(WorldState({}, {}, (0.5, 0.15, 0.0), str(BLOCK / "controls" / "base.cntr")))
        m = s.plan((0.5, 0.5, 1.0), control_file=BLOCK / "controls" / "arm_A.cntr", init_controls=(0, 0, 1))
        assert m.solved
        assert (s.calls[-1].trees > 1) == restarts
    finally:
        s.close()
