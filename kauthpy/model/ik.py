"""Inverse kinematics in control space: controls of a control set that put one robot link at a pose.

The unknowns are the controls, not the joints: a control vector in [0, 1] maps through the control
matrix, the offsets and the joints' soft limits (`<safety_controller>`, which Kautham reads as the
limits) to joint values, so every answer is a valid control vector of the set and its joints lie
within the soft limits, whatever the mapping (coupled fingers, a base fixed by offsets, a torso).

The solver is damped least squares on kauthpy's own forward kinematics (`RobotModel.link_transforms`,
Kautham's URDF rules), restarted from several control vectors; it does not look at collisions (the
caller checks its answers).
"""

from __future__ import annotations

import math
from typing import Iterable, Iterator

import numpy as np

from .controls import ControlSet
from .se3 import pose_to_matrix


def rotation_vector(r: np.ndarray) -> np.ndarray:
    """Rotation vector (unit axis × angle) of a 3x3 rotation matrix."""
    c = max(-1.0, min(1.0, (float(np.trace(r)) - 1.0) / 2.0))
    angle = math.acos(c)
    if angle < 1e-9:
        return np.zeros(3)
    w = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])
    s = math.sin(angle)
    if s < 1e-6:                                  # close to pi: the axis from the diagonal
        axis = np.sqrt(np.maximum((np.diag(r) + 1.0) / 2.0, 0.0))
        k = int(np.argmax(axis))
        axis[(k + 1) % 3] = math.copysign(axis[(k + 1) % 3], r[k, (k + 1) % 3] + r[(k + 1) % 3, k])
        axis[(k + 2) % 3] = math.copysign(axis[(k + 2) % 3], r[k, (k + 2) % 3] + r[(k + 2) % 3, k])
        return axis / np.linalg.norm(axis) * angle
    return w / (2.0 * s) * angle


def pose_error(current: np.ndarray, target: np.ndarray) -> tuple[float, float]:
    """(position error in metres, rotation error in radians) between two 4x4 frames."""
    return (float(np.linalg.norm(target[:3, 3] - current[:3, 3])),
            float(np.linalg.norm(rotation_vector(target[:3, :3] @ current[:3, :3].T))))


class LinkKinematics:
    """The world frame of one link of one robot as a function of a control vector, with its Jacobian.

    The Jacobian is J_joints · d(joints)/d(controls): the first geometrically from one forward
    kinematics pass (the movable joints on the link's chain), the second by finite differences of the
    cheap control-to-joint map (it holds the control matrix, the offsets and the clamping at the soft
    limits). Controls that move the robot's base are differentiated numerically through the whole map.
    """

    def __init__(self, controls: ControlSet, robot: int, link: int, h: float = 1e-6):
        if not 0 <= robot < len(controls.bodies):
            raise ValueError(f"robot index {robot} is out of range ({len(controls.bodies)} robots)")
        self.controls, self.robot, self.link, self.h = controls, robot, link, h
        self.body = controls.bodies[robot]
        self.model = self.body.model
        if not 0 <= link < len(self.model.links):
            raise ValueError(f"robot {self.body.name} has no link {link} (it has {len(self.model.links)})")
        chain, k = [], link
        while k > 0:
            chain.append(k)
            k = self.model.links[k].parent
        self.chain = [k for k in chain if self.model.links[k].movable]
        se3 = controls.se3[robot]
        base_rows = controls.K[robot][:6] if se3 else np.zeros((6, controls.size))
        self.base_controls = np.flatnonzero(np.any(base_rows != 0.0, axis=0))
        self._joint_controls = np.setdiff1d(np.arange(controls.size), self.base_controls)
        # the robot's control-to-joint map, for all finite-difference steps at once (Body.joint_values)
        b = self.body
        self._K, self._o = controls.K[robot][6:], controls.offsets[robot][6:]
        self._lower, self._span = b.lower, b.upper - b.lower
        self._lo, self._hi = np.minimum(b.lower, b.upper), np.maximum(b.lower, b.upper)
        self._movable = b.movable[:, None]

    def _joints_of(self, C: np.ndarray) -> np.ndarray:
        """Joint values (n, m) of the m control vectors that are the columns of C (p, m)."""
        P = np.clip(self._o[:, None] + self._K @ (C - 0.5), 0.0, 1.0)
        V = np.clip(self._lower[:, None] + P * self._span[:, None], self._lo[:, None], self._hi[:, None])
        return np.where(self._movable, V, 0.0)

    def _state(self, c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return self.controls.body_states(c)[self.robot]

    def _frames(self, base7: np.ndarray, joints: np.ndarray) -> list[np.ndarray]:
        return self.model.link_transforms(pose_to_matrix(base7), joints)

    def frame(self, c) -> np.ndarray:
        """World 4x4 frame of the link at controls `c`."""
        base, joints = self._state(np.asarray(c, float))
        return self._frames(base, joints)[self.link]

    def moving_controls(self, c, tol: float = 1e-9) -> np.ndarray:
        """Boolean mask of the controls that move the link near `c` (the others are e.g. a hand)."""
        c = np.asarray(c, float)
        f0 = self.frame(c)
        out = np.zeros(c.size, dtype=bool)
        for k in range(c.size):
            d = c.copy()
            d[k] = d[k] + 1e-4 if d[k] <= 0.5 else d[k] - 1e-4
            out[k] = float(np.max(np.abs(self.frame(d) - f0))) > tol
        return out

    def __call__(self, c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(4x4 frame of the link, 6 x p Jacobian of [position; rotation vector] in the world frame)."""
        c = np.asarray(c, float)
        h = self.h
        base, joints = self._state(c)
        frames = self._frames(base, joints)
        cur = frames[self.link]
        p = cur[:3, 3]
        n = joints.size
        Jq = np.zeros((6, n))
        for k in self.chain:
            lk = self.model.links[k]
            axis = frames[k][:3, :3] @ lk.axis
            if lk.rotational:
                (a0, a1, a2), (r0, r1, r2) = axis.tolist(), (p - frames[k][:3, 3]).tolist()
                Jq[:3, k - 1] = (a1 * r2 - a2 * r1, a2 * r0 - a0 * r2, a0 * r1 - a1 * r0)    # axis x r
                Jq[3:, k - 1] = axis
            else:
                Jq[:3, k - 1] = axis
        J = np.empty((6, c.size))
        steps = np.where(c + h <= 1.0, h, -h)
        ks = self._joint_controls
        if ks.size:                      # every joint control's step in one pass of the joint map
            C = np.repeat(c[:, None], ks.size + 1, axis=1)
            C[ks, np.arange(1, ks.size + 1)] += steps[ks]
            V = self._joints_of(C)
            J[:, ks] = Jq @ ((V[:, 1:] - V[:, :1]) / steps[ks])
        for k in self.base_controls:
            d = c.copy()
            d[k] += steps[k]
            f = self.frame(d)
            J[:3, k] = (f[:3, 3] - p) / steps[k]
            J[3:, k] = rotation_vector(f[:3, :3] @ cur[:3, :3].T) / steps[k]
        return cur, J


def dls(kin: LinkKinematics, target: np.ndarray, c0, *, iters: int = 200, damping: float = 0.05,
        rot_weight: float = 0.3, tol: float = 1e-7, free: np.ndarray | None = None) -> np.ndarray | None:
    """Controls near `c0` that put the link at `target` (damped least squares), or None when it stalls.

    Only the controls in the boolean mask `free` move (default: all); controls stay in [0, 1].
    """
    c = np.clip(np.asarray(c0, float), 0.0, 1.0)
    free = np.ones(c.size, dtype=bool) if free is None else np.asarray(free, dtype=bool)
    W = np.array([1.0, 1.0, 1.0, rot_weight, rot_weight, rot_weight])
    best, best_err, since = c.copy(), math.inf, 0
    for _ in range(iters):
        cur, J = kin(c)
        e = np.concatenate([target[:3, 3] - cur[:3, 3], rotation_vector(target[:3, :3] @ cur[:3, :3].T)]) * W
        norm = float(np.linalg.norm(e))
        if norm < best_err * (1 - 1e-3):
            best, best_err, since = c.copy(), norm, 0
        else:
            since += 1
            if since >= 15:                   # stalled: a joint limit, an unreachable pose
                break
        if norm < tol:
            return c
        Jf = (W[:, None] * J)[:, free]
        lam = damping * min(1.0, norm)
        dc = Jf.T @ np.linalg.solve(Jf @ Jf.T + lam * lam * np.eye(6), e)
        m = float(np.max(np.abs(dc))) if dc.size else 0.0
        if m > 0.2:
            dc *= 0.2 / m
        c = c.copy()
        c[free] = np.clip(c[free] + dc, 0.0, 1.0)
    return best if best_err < 1e-4 else None


def solutions(kin: LinkKinematics, target, starts: Iterable, *, tol_pos: float = 1e-4, tol_rot: float = 1e-3,
              free: np.ndarray | None = None) -> Iterator[np.ndarray]:
    """Every start's converged answer, in order: controls whose link frame is within tol_pos metres and
    tol_rot radians of `target` (4x4 matrix or x y z qx qy qz qw)."""
    t = np.asarray(target, float)
    t = t if t.shape == (4, 4) else pose_to_matrix(t)
    for c0 in starts:
        c = dls(kin, t, c0, free=free)
        if c is None:
            continue
        dp, dr = pose_error(kin.frame(c), t)
        if dp <= tol_pos and dr <= tol_rot:
            yield c


def restarts(base, moving: np.ndarray, rng: np.random.Generator, n: int) -> list[np.ndarray]:
    """Start vectors: `base`, `base` with the moving controls at 0.5, then n random draws of them."""
    base = np.asarray(base, float)
    out = [base.copy()]
    mid = base.copy()
    mid[moving] = 0.5
    out.append(mid)
    for _ in range(n):
        c = base.copy()
        c[moving] = rng.uniform(0.0, 1.0, int(moving.sum()))
        out.append(c)
    return out


__all__ = ["LinkKinematics", "dls", "pose_error", "restarts", "rotation_vector", "solutions"]
