"""kauthpy.model.ik: inverse kinematics in control space, checked by forward kinematics (Tiago's arm)."""


import numpy as np
import pytest

from kauthpy.formats.controls_xml import parse_controls
from kauthpy.model import ik
from kauthpy.model.controls import from_spec
from kauthpy.model.problem import load_problem
from kauthpy.model.se3 import axis_rotation

from corpus import WAREHOUSE

TOOL = 14                                   # arm_tool_link of tiago_right_try.urdf (the tampconfig's <Link>)
REGION = [0.474, 0.05, 0.08, 0.657, 0.891, 0.131, 0.5, 0.5, 0.5]     # <Regioncontrols> of the pick

pytestmark = pytest.mark.skipif(not (WAREHOUSE / "tiago_warehouse_counterABC.xml").is_file(),
                                reason="Kautham's Tiago warehouse demo is not in ../shared")


@pytest.fixture(scope="module")
def arm():
    """The Tiago arm control set at counter B (torso, arm_1..7, fingers) and its tool-link kinematics."""
    problem = load_problem(WAREHOUSE / "tiago_warehouse_counterABC.xml")
    cs = from_spec(parse_controls(WAREHOUSE / "controls" / "tiago_warehouse_arm_torso_gripper_counterB.cntr"),
                   problem.robots)
    return cs, ik.LinkKinematics(cs, 0, TOOL)


def test_rotation_vector_and_pose_error():
    for angle in (0.0, 1e-6, 0.3, 2.0, np.pi - 1e-7, np.pi):
        axis = np.array([1.0, -2.0, 0.5]) / np.linalg.norm([1.0, -2.0, 0.5])
        v = ik.rotation_vector(axis_rotation(axis, angle))
        assert np.isclose(np.linalg.norm(v), angle, atol=1e-6)
        if angle > 1e-3:
            assert np.allclose(v / np.linalg.norm(v), axis, atol=1e-6) or np.isclose(angle, np.pi)
    a, b = np.eye(4), np.eye(4)
    b[:3, 3] = [0.3, 0.4, 0.0]
    b[:3, :3] = axis_rotation(np.array([0.0, 0.0, 1.0]), 0.25)
    dp, dr = ik.pose_error(a, b)
    assert np.isclose(dp, 0.5) and np.isclose(dr, 0.25)


@pytest.mark.parametrize("at_one", [None, 1, 4])
def test_jacobian_matches_finite_differences(arm, at_one):
    """Each column is the link's motion per unit control (a control at 1 differenced backwards)."""
    cs, kin = arm
    c = np.array(REGION)
    if at_one is not None:
        c[at_one] = 1.0
    frame, J = kin(c)
    for k in range(cs.size):
        d = c.copy()
        step = 1e-6 if d[k] + 1e-6 <= 1.0 else -1e-6
        d[k] += step
        f = kin.frame(d)
        col = np.concatenate([(f[:3, 3] - frame[:3, 3]) / step,
                              ik.rotation_vector(f[:3, :3] @ frame[:3, :3].T) / step])
        assert np.allclose(J[:, k], col, atol=1e-4), k
    assert J[:, -1].tolist() == [0.0] * 6                  # the fingers do not move the tool link
    assert kin.moving_controls(c).tolist() == [True] * 8 + [False]


def test_round_trip_on_random_reachable_poses(arm):
    """FK(IK(FK(c))) equals FK(c): 20 random arm configurations, each solved from the region home."""
    cs, kin = arm
    rng = np.random.default_rng(20261213)
    moving = kin.moving_controls(np.array(REGION))
    worst_p = worst_r = 0.0
    for _ in range(20):
        c_true = np.array(REGION)
        c_true[moving] = rng.uniform(0.05, 0.95, int(moving.sum()))
        target = kin.frame(c_true)
        found = next(ik.solutions(kin, target, ik.restarts(REGION, moving, rng, 12), free=moving), None)
        assert found is not None
        assert np.all((found >= 0.0) & (found <= 1.0)) and cs.within_bounds(found)
        assert found[-1] == REGION[-1]                      # a control that does not move the link is left
        dp, dr = ik.pose_error(kin.frame(found), target)
        worst_p, worst_r = max(worst_p, dp), max(worst_r, dr)
    assert worst_p < 1e-6 and worst_r < 1e-5, (worst_p, worst_r)


def test_unreachable_pose_gives_nothing(arm):
    cs, kin = arm
    far = kin.frame(np.array(REGION))
    far[:3, 3] += [3.0, 0.0, 0.0]                          # three metres beyond the arm
    rng = np.random.default_rng(1)
    assert list(ik.solutions(kin, far, ik.restarts(REGION, kin.moving_controls(np.array(REGION)), rng, 4))) == []


def test_joints_stay_within_the_soft_limits(arm):
    """Controls in [0, 1] map to joint values within <safety_controller> soft limits (Kautham's limits)."""
    cs, kin = arm
    body = cs.bodies[0]
    finger = body.model.link_index("gripper_left_finger_link") - 1
    assert np.isclose(body.lower[finger], 0.001) and np.isclose(body.upper[finger], 0.044)
    for c in (np.zeros(cs.size), np.ones(cs.size)):
        joints = cs.body_states(c)[0][1]
        assert np.all(joints >= np.minimum(body.lower, body.upper) - 1e-12)
        assert np.all(joints <= np.maximum(body.lower, body.upper) + 1e-12)
