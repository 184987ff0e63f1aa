"""A held (attached) obstacle: its collision stand-in rides on pybullet's link frame, its reported pose
is kauthpy's forward kinematics of the last Conf row, however many rows were checked in between."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from kauthpy.collision.pybullet_world import PybulletWorld
from kauthpy.model.problem import load_problem
from kauthpy.model.se3 import pose_to_matrix

DATA = Path(__file__).resolve().parent / "data" / "collision"


@pytest.fixture()
def arm(tmp_path):
    problem = load_problem(DATA / "arm.xml")
    with PybulletWorld(problem, cache_dir=tmp_path) as world:
        yield world


def _expected(world, q: float, rel: np.ndarray) -> np.ndarray:
    model = world.problem.robots[0].model
    beam = model.link_transforms(pose_to_matrix(world.problem.robots[0].home), [q])[1]
    return beam @ rel


def test_stand_in_and_reported_pose_follow_the_last_row(arm):
    arm.set_conf([0.0])
    rel = np.linalg.inv(arm.link_poses(0)[1]) @ pose_to_matrix(arm.obstacle_pose("block"))
    arm.attach("block", 0, 1)
    att = arm._attached["block"]
    p, cid = arm._p, arm._cid
    for q in (0.3, -1.2, 2.5):                       # several checks, no pose asked in between
        assert arm.is_valid([q])
    want = _expected(arm, 2.5, rel)
    np.testing.assert_allclose(pose_to_matrix(arm.obstacle_pose("block")), want, atol=1e-12)
    pos, orn = p.getBasePositionAndOrientation(att.body, physicsClientId=cid)
    np.testing.assert_allclose(pos, want[:3, 3], atol=1e-6)
    arm.set_conf([0.7])
    arm.detach("block")                              # released where the last row put it
    np.testing.assert_allclose(pose_to_matrix(arm.obstacle_pose("block")), _expected(arm, 0.7, rel), atol=1e-12)
    pos, _ = p.getBasePositionAndOrientation(arm._obstacles["block"].bodies[0][0], physicsClientId=cid)
    np.testing.assert_allclose(pos, _expected(arm, 0.7, rel)[:3, 3], atol=1e-9)
