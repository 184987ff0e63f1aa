"""The planning problem the motion layer solves: robot layouts, the control map and the validity test."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from kauthpy.errors import PlannerError

SE3_SIZE = 7  # x y z qx qy qz qw


@dataclass
class RobotLayout:
    """How one robot's numbers sit in a conf row and how OMPL bounds and weighs them.

    se3_bounds are WORLD position bounds, already widened to >= 0.001 like Kautham's
    filterBounds; locked joints carry [lower, lower + 0.001].
    """

    name: str
    se3: bool
    se3_bounds: np.ndarray | None = None
    weight_se3: tuple[float, float] = (1.0, 1.0)
    joint_bounds: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    joint_weights: np.ndarray | None = None

    def __post_init__(self) -> None:
        self.joint_bounds = np.asarray(self.joint_bounds, dtype=float).reshape(-1, 2)
        n = len(self.joint_bounds)
        w = np.ones(n) if self.joint_weights is None else np.asarray(self.joint_weights, dtype=float)
        if w.shape != (n,):
            raise PlannerError(f"robot {self.name!r}: {w.size} joint weights for {n} joints")
        self.joint_weights = w
        if self.se3:
            if self.se3_bounds is None:
                raise PlannerError(f"robot {self.name!r}: se3=True needs se3_bounds")
            self.se3_bounds = np.asarray(self.se3_bounds, dtype=float).reshape(3, 2)
        self.weight_se3 = (float(self.weight_se3[0]), float(self.weight_se3[1]))

    @property
    def n_joints(self) -> int:
        """Number of joint values (one per URDF link but the first)."""
        return len(self.joint_bounds)

    @property
    def conf_size(self) -> int:
        """Numbers this robot takes in a conf row."""
        return (SE3_SIZE if self.se3 else 0) + self.n_joints


@dataclass
class MotionProblem:
    """One query: robots, the control map, the collision test, init and goal conf rows.

    controls_within_bounds, if given, is Kautham's Sample::getwithinbounds (every normalized DOF
    parameter in [0, 1]); samplers retry up to 100 draws until it holds. Without it only the
    conf row's OMPL bounds are checked.

    Optional fast paths (same answers as the row-by-row callables): first_invalid(rows) is the index
    of the first row is_valid rejects, in order, or -1 (the motion checker's edge test);
    first_invalid_between(a, b, ts, cols, lo, hi) does the same for the rows a + (b - a) t of an edge
    whose columns are all linear, bounds included (or answers None: then first_invalid is asked);
    controls_to_conf_batch (m, p) -> (m, d) and controls_within_bounds_batch (m, p) -> (m,) map and
    test many control vectors at once (the samplers draw them in blocks); slice_table(a, M, lo, hi)
    gives exact verdicts for the rows a + M z over a box of z, an object whose free(z as a list) is
    True, False or None (undecided: ask is_valid), or None when the world has none for that slice.
    """

    robots: list[RobotLayout]
    num_controls: int
    controls_to_conf: Callable[[np.ndarray], np.ndarray]
    is_valid: Callable[[np.ndarray], bool]
    init: np.ndarray
    goal: np.ndarray
    frozen_controls: np.ndarray | None = None
    is_valid_batch: Callable[[np.ndarray], np.ndarray] | None = None
    controls_within_bounds: Callable[[np.ndarray], bool] | None = None
    first_invalid: Callable[[np.ndarray], int] | None = None
    first_invalid_between: Callable[..., int | None] | None = None
    controls_to_conf_batch: Callable[[np.ndarray], np.ndarray] | None = None
    controls_within_bounds_batch: Callable[[np.ndarray], np.ndarray] | None = None
    slice_table: Callable[[np.ndarray, np.ndarray, np.ndarray, np.ndarray], object | None] | None = None

    def __post_init__(self) -> None:
        self.init = np.asarray(self.init, dtype=float).ravel()
        self.goal = np.asarray(self.goal, dtype=float).ravel()
        d = self.conf_dim
        for label, row in (("init", self.init), ("goal", self.goal)):
            if row.shape != (d,):
                raise PlannerError(f"{label} conf has {row.size} numbers, the robots need {d}")
        if self.frozen_controls is not None:
            mask = np.asarray(self.frozen_controls, dtype=bool).ravel()
            if mask.shape != (self.num_controls,):
                raise PlannerError(f"frozen_controls has {mask.size} entries for {self.num_controls} controls")
            self.frozen_controls = mask
        if self.num_controls < 1:
            raise PlannerError("a motion problem needs at least one control")

    @property
    def conf_dim(self) -> int:
        """Length of a conf row."""
        return sum(r.conf_size for r in self.robots)
