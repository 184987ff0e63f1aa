"""A robot or obstacle placed in a problem: its model, Kautham name, Home pose and base limits."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .robot import RobotModel
from .se3 import quat_to_matrix

SE3_DOFS = ("X", "Y", "Z", "X1", "X2", "X3")


@dataclass
class Body:
    """One <Robot> or <Obstacle> of a problem."""

    name: str
    kind: str                              # "robot" | "obstacle"
    model: RobotModel
    home: np.ndarray                       # 7: x y z qx qy qz qw
    limits: np.ndarray                     # (3,2) world min/max of X, Y, Z ([0,0] when absent)
    weight_se3: tuple[float, float] = (1.0, 1.0)
    collision: bool = True
    line: int | None = None
    lower: np.ndarray = field(init=False)
    upper: np.ndarray = field(init=False)
    movable: np.ndarray = field(init=False)

    def __post_init__(self):
        links = self.model.links[1:]
        self.lower = np.array([l.lower for l in links], dtype=float)
        self.upper = np.array([l.upper for l in links], dtype=float)
        self.movable = np.array([l.movable for l in links], dtype=bool)

    @property
    def dof(self) -> int:
        return self.model.dof

    @property
    def dof_names(self) -> list[str]:
        """Kautham DOF names: X Y Z X1 X2 X3, then the link names after the base."""
        return list(SE3_DOFS) + [l.name for l in self.model.links[1:]]

    def home_limits(self) -> np.ndarray:
        """Base translation ranges in the Home frame: unsorted corners, [0,0] where they coincide."""
        key = (self.home.tobytes(), self.limits.tobytes())
        cached = self.__dict__.get("_home_limits")
        if cached is not None and cached[0] == key:
            return cached[1]
        value = self._home_limits()
        self.__dict__["_home_limits"] = (key, value)
        return value

    def home_rotation(self) -> np.ndarray:
        """3x3 rotation of the Home pose (cached until the Home changes)."""
        key = self.home.tobytes()
        cached = self.__dict__.get("_home_rot")
        if cached is not None and cached[0] == key:
            return cached[1]
        value = quat_to_matrix(self.home[3:])
        self.__dict__["_home_rot"] = (key, value)
        return value

    def _home_limits(self) -> np.ndarray:
        r = quat_to_matrix(self.home[3:]).astype(np.float32)
        pos = self.home[:3].astype(np.float32)
        lo_w = self.limits[:, 0].astype(np.float32)
        hi_w = self.limits[:, 1].astype(np.float32)
        lo = r.T @ (lo_w - pos)
        hi = r.T @ (hi_w - pos)
        out = np.zeros((3, 2))
        for a in range(3):
            if lo[a] != hi[a]:
                out[a] = (float(lo[a]), float(hi[a]))
        return out

    def ompl_bounds(self) -> np.ndarray:
        """World base bounds as OMPL gets them: Limits widened to at least 0.001 (filterBounds)."""
        b = self.limits.copy()
        for a in range(3):
            if b[a, 1] - b[a, 0] < 0.001:
                b[a, 1] = b[a, 0] + 0.001
        return b

    def joint_values(self, params: np.ndarray) -> np.ndarray:
        """Joint values of normalized link parameters (clamped; non-movable links give 0)."""
        p = np.clip(params, 0.0, 1.0)
        v = self.lower + p * (self.upper - self.lower)
        v = np.clip(v, np.minimum(self.lower, self.upper), np.maximum(self.lower, self.upper))
        return np.where(self.movable, v, 0.0)

    def joint_bounds(self) -> np.ndarray:
        """OMPL Rⁿ bounds: joint limits, locked joints [lower, lower+0.001]."""
        lo = np.minimum(self.lower, self.upper)
        hi = np.maximum(self.lower, self.upper)
        locked = ~self.movable              # their value is always 0 (kauthpy keeps 0 inside)
        lo = np.where(locked, 0.0, lo)
        hi = np.where(locked, 0.001, hi)
        return np.stack([lo, hi], axis=1)
