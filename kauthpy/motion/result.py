"""The outcome of one motion query: status enum and the frozen MotionResult."""

from __future__ import annotations

import enum
from dataclasses import dataclass, field

import numpy as np


class MotionStatus(enum.Enum):
    """Planner outcome, never a bool (OMPL's PlannerStatus is truthy for approximate solutions)."""

    EXACT = "exact"
    APPROXIMATE = "approximate"
    TIMEOUT = "timeout"
    INVALID_START = "invalid_start"
    INVALID_GOAL = "invalid_goal"
    UNRECOGNIZED_GOAL_TYPE = "unrecognized_goal_type"
    INFEASIBLE = "infeasible"
    CRASH = "crash"
    ABORT = "abort"
    UNKNOWN = "unknown"

    @property
    def solved(self) -> bool:
        """Only an exact solution counts as solved."""
        return self is MotionStatus.EXACT


NO_SOLUTION = MotionStatus.TIMEOUT  # Kautham prints "TIMEOUT - No solution found"


@dataclass(frozen=True, eq=False)
class MotionResult:
    """One solve: status, timings, lengths, the (simplified, interpolated) path and bookkeeping.

    path holds conf rows only for an EXACT solution; an approximate one is in approx_path.
    solve_time is the planner's solve call alone (what Kautham reports); simplification is timed
    separately.  Lengths are in OMPL's metric of the planning space.  seed reproduces the run:
    it seeds the numpy generators and (as ompl_seed) OMPL's seed generator, which solve() reseeds
    before creating any OMPL object, so repeats agree even within one process.  Runs that depend
    on the clock (anytime planners, PRM phase switches) can still differ.  backend says what ran:
    "kauthpy" (a Python planner), "ompl" (a C++ planner on the full space) or "ompl-reduced" (OMPL's
    C++ RRT / RRTConnect on the exact reduced space of a separable control map, native.py).
    """

    planner: str
    status: MotionStatus
    solve_time: float
    simplify_time: float = 0.0
    raw_length: float = float("nan")
    length: float = float("nan")
    path: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    raw_path: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    num_states: int = 0
    collision_checks: int = 0
    edge_resolution: dict = field(default_factory=dict)
    seed: int | None = None
    params: dict = field(default_factory=dict)
    backend: str = ""
    sampler: str = ""
    simplify: str = ""
    approx_path: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    approx_difference: float = float("nan")
    ompl_seed: int | None = None
    notes: tuple[str, ...] = ()
    stats: dict = field(default_factory=dict)

    @property
    def solved(self) -> bool:
        """True only for an exact solution."""
        return self.status.solved

    def to_dict(self, *, with_path: bool = True) -> dict:
        """JSON-ready dict (numpy arrays become nested lists, NaN becomes None)."""

        def num(x):
            x = float(x)
            return None if x != x else x

        out = {
            "planner": self.planner, "status": self.status.value, "solved": self.solved,
            "solve_time": self.solve_time, "simplify_time": self.simplify_time,
            "raw_length": num(self.raw_length), "length": num(self.length),
            "num_states": self.num_states, "collision_checks": self.collision_checks,
            "edge_resolution": self.edge_resolution, "seed": self.seed, "params": dict(self.params),
            "backend": self.backend, "sampler": self.sampler, "simplify": self.simplify,
            "approx_difference": num(self.approx_difference), "ompl_seed": self.ompl_seed,
            "notes": list(self.notes), "stats": {k: (num(v) if isinstance(v, float) else v)
                                                  for k, v in self.stats.items()},
            "path_states": int(len(self.path)),
        }
        if with_path:
            out["path"] = np.asarray(self.path).tolist()
            if len(self.approx_path):
                out["approx_path"] = np.asarray(self.approx_path).tolist()
        return out
