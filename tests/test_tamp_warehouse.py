"""Kautham's own TAMP demo, Tiago warehouse: the red can is picked at counter B (inverse kinematics of its
<Grasptransf>), carried to counter C and placed there; the task file written replays clean."""


import numpy as np
import pytest

from kauthpy.formats.tampconfig_xml import parse_tampconfig
from kauthpy.model.problem import load_problem
from kauthpy.model.se3 import pose_to_matrix
from kauthpy.tamp.motion_service import layouts_for_width, link_frame, quat_pose, same_state
from kauthpy.tamp.pipeline import solve_tamp
from kauthpy.tamp.replay import replay_file

from corpus import WAREHOUSE

CFG = WAREHOUSE / "tampconfig_warehouse_can.xml"

pytestmark = pytest.mark.skipif(not CFG.is_file(), reason="Kautham's Tiago warehouse demo is not in ../shared")


def test_warehouse_can_is_delivered_and_validates(tmp_path):
    result = solve_tamp(CFG, seed=3)
    assert result.solved, result.message
    assert result.plan == ["(move tiago countera counterb)", "(pick tiago redcan counterb)",
                           "(move tiago counterb counterc)", "(place tiago redcan counterc)"]
    kinds = [(s.kind, s.objects) for s in result.task.segments]
    # the base drive, the reach, the lift, the carry to C, the put-down: all but the first and the reach
    # and the withdrawal carry the can; no jump anywhere (the pipeline refuses one while holding)
    assert [k for k, _ in kinds] == ["Transit", "Transit", "Transfer", "Transfer", "Transfer", "Transit"]
    assert all(objs == ("can",) for k, objs in kinds if k == "Transfer")

    out = tmp_path / "warehouse.xml"
    out.write_text(result.text)
    report = replay_file(out, tampconfig=CFG)
    assert report.ok, [str(i) for i in report.errors]
    x, y, z = report.final_poses["can"][:3]
    assert 4.2875 <= x <= 4.4875 and 4.8225 <= y <= 5.0225        # counter C's <Poseregion>
    assert abs(z - 0.78) < 0.01                                     # on the table, raised by the clearance
    can = pose_to_matrix(quat_pose(report.final_poses["can"]))
    assert can[2, 2] > 1 - 1e-6                                     # upright

    # the grasp: the last Conf of the reach puts the tool link at the can's pose times the <Grasptransf>
    cfg = parse_tampconfig(CFG)
    pick = cfg.entries_for("pick")[0]
    grasp = result.actions[1].alternative.removeprefix("grasp ")
    problem = load_problem(cfg.files.kautham.path)
    row = np.asarray(result.task.segments[1].confs[-1], float)
    flags = layouts_for_width(problem, row.size)[0]
    tool = link_frame(problem, flags, row, 0, pick.link)
    target = pose_to_matrix(quat_pose(cfg.objects[0].pose)) @ pose_to_matrix(np.asarray(pick.grasp_transf[grasp]))
    assert np.linalg.norm(tool[:3, 3] - target[:3, 3]) < 1e-4
    assert np.allclose(tool[:3, :3], target[:3, :3], atol=1e-3)


def test_posture_kept_carries_the_arm_as_it_is():
    """Tiago's base control set fixes the arm and closes the fingers to 0.5 (through a held can); the
    posture-kept set moves the base with the same controls and leaves every other joint where it is."""
    from kauthpy.tamp.motion_service import KauthpyMotionService
    from kauthpy.tamp.protocol import WorldState

    cfg = parse_tampconfig(CFG)
    pick = cfg.entries_for("pick")[0]
    problem = load_problem(cfg.files.kautham.path)
    s = KauthpyMotionService(problem, seed=1)
    try:
        arm = str(cfg.resolve_control(pick.cont))
        base = str(cfg.resolve_control(cfg.robots[0].control_file))
        here = list(pick.region_controls)
        here[-1] = 1.0                                              # the fingers open, as after a grasp
        s.set_control_file(arm)
        s.begin_step(WorldState({"can": cfg.objects[0].pose}, {}, tuple(here), arm))
        assert s.controls_at(base) is None                          # the base set cannot express this arm
        name = s.posture_kept(base)
        assert name is not None and name != base and s.posture_kept(base) == name
        c = s.controls_at(name)
        assert c is not None and len(c) == 3                        # X, Y, RZ as in the base set
        flags, row = s.state
        s.set_control_file(name)
        assert same_state(problem, (s.flags, problem.robot_controls.conf(np.asarray(c))), (flags, row), tol=1e-6)
        moved = np.asarray(c) + [0.05, 0.0, 0.0]
        other = problem.robot_controls.conf(moved)
        assert np.allclose(other[7:], row[7:]) and not np.allclose(other[:7], row[:7])
    finally:
        s.close()


def test_a_can_is_axisymmetric_a_table_is_not():
    from types import SimpleNamespace

    from kauthpy.builtin_actions._common import axisymmetric

    cfg = parse_tampconfig(CFG)
    ctx = SimpleNamespace(motion=SimpleNamespace(problem=load_problem(cfg.files.kautham.path)))
    assert axisymmetric(ctx, "can")
    others = [o.name for o in ctx.motion.problem.obstacles if o.name != "can"]
    assert others and not any(axisymmetric(ctx, o) for o in others)
    assert not axisymmetric(SimpleNamespace(motion=SimpleNamespace()), "can")


def test_the_holding_robot_is_checked_against_the_held_can():
    """Kautham's WorkSpace::collisionCheck tests every robot against every obstacle, attached ones included
    (only the attached-object loop skips the object itself): fingers closed through a held can collide."""
    from kauthpy.tamp.motion_service import KauthpyMotionService
    from kauthpy.tamp.protocol import WorldState

    cfg = parse_tampconfig(CFG)
    pick = cfg.entries_for("pick")[0]
    problem = load_problem(cfg.files.kautham.path)
    s = KauthpyMotionService(problem, seed=1)
    try:
        arm = str(cfg.resolve_control(pick.cont))
        s.set_control_file(arm)
        s.begin_step(WorldState({"can": cfg.objects[0].pose}, {}, pick.region_controls, arm))
        target = pose_to_matrix(quat_pose(cfg.objects[0].pose)) @ pose_to_matrix(
            np.asarray(pick.grasp_transf["lateralgrasp1"]))
        grasp = s.ik(0, pick.link, target, start=pick.region_controls)
        assert grasp is not None and grasp[-1] == 1.0              # the fingers open around the can
        assert s.ik_error[0] < 1e-6 and s.ik_error[1] < 1e-5
        s.begin_step(WorldState({"can": cfg.objects[0].pose}, {"can": (0, pick.link)}, grasp, arm))
        assert s.is_valid(grasp)
        squeezed = list(grasp)
        squeezed[-1] = 0.5
        assert not s.is_valid(squeezed)
    finally:
        s.close()
