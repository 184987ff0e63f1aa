"""Base of kauthpy's Python planners: an ompl Planner subclass that SimpleSetup.solve drives.

The 2.0.1 wheel lets Python subclass ob.Planner (solve(ptc) is dispatched through a nanobind
trampoline), but it binds no StateSpace.setStateSamplerAllocator, so OMPL's C++ RRT-family
planners cannot be made to sample the control set.  kauthpy's RRT, RRTConnect, RRT*, LazyRRT
and PRM therefore run in Python: they sample with Kautham's control-space samplers, measure and
interpolate with the numpy copy of OMPL's metric, and check states and edges exactly as OMPL's
DiscreteMotionValidator would.  Their solution paths go back into OMPL (ProblemDefinition), so
simplification and interpolation are OMPL's own.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from kauthpy.motion.problem import MotionProblem
from kauthpy.motion.samplers import StateSampler, ValidSampler
from kauthpy.motion.space import DBL_EPS, Layout, MotionChecker, OmplSpace

EXACT, APPROXIMATE, TIMEOUT = "exact", "approximate", "timeout"
_STATUS = {EXACT: ob.PlannerStatus.EXACT_SOLUTION, APPROXIMATE: ob.PlannerStatus.APPROXIMATE_SOLUTION,
           TIMEOUT: ob.PlannerStatus.TIMEOUT}


@dataclass
class PlanningContext:
    """Everything a kauthpy planner needs for one query."""

    problem: MotionProblem
    layout: Layout
    osp: OmplSpace
    checker: MotionChecker
    sampler: StateSampler
    valid_sampler: ValidSampler
    rng: np.random.Generator
    start: np.ndarray
    goal: np.ndarray
    keep: list = field(default_factory=list)  # Python objects OMPL holds only by raw pointer

    def is_goal(self, q: np.ndarray) -> bool:
        """OMPL GoalState::isSatisfied: distance to the goal below DBL_EPSILON."""
        return self.layout.distance(q, self.goal) < DBL_EPS


@dataclass
class PlanOutcome:
    """What a Python planner found: status, path rows (start .. goal), approximation gap."""

    status: str
    path: list[np.ndarray] | None = None
    difference: float = 0.0
    num_states: int = 0
    stats: dict = field(default_factory=dict)


class PyPlanner(ob.Planner):
    """ob.Planner whose solve(ptc) runs `plan` and hands the path to the ProblemDefinition."""

    planner_name = "kauthpy"

    def __init__(self, ctx: PlanningContext, si: ob.SpaceInformation):
        super().__init__(si, self.planner_name)
        self.ctx = ctx
        self.outcome: PlanOutcome | None = None

    def plan(self, ptc) -> PlanOutcome:
        """Run the planner until ptc() is true or it finishes."""
        raise NotImplementedError

    def solve(self, ptc):
        name = self.planner_name
        ou.OMPL_INFORM(f"{name}: Starting planning (kauthpy's port of OMPL's {name})")
        out = self.plan(ptc)
        self.outcome = out
        found = {EXACT: "an exact solution", APPROXIMATE: "an approximate solution"}.get(out.status, "no solution")
        ou.OMPL_INFORM(f"{name}: Created {out.num_states} states; {found}")
        if out.path is not None and out.status in (EXACT, APPROXIMATE):
            osp = self.ctx.osp
            path = og.PathGeometric(osp.si)
            for q in out.path:
                path.append(osp.state(q))
            self.getProblemDefinition().addSolutionPath(path, out.status == APPROXIMATE, out.difference,
                                                       self.planner_name)
        return ob.PlannerStatus(_STATUS[out.status])


def steer(layout: Layout, a: np.ndarray, b: np.ndarray, d: float, max_distance: float) -> tuple[np.ndarray, bool]:
    """(state toward b at most max_distance from a, whether b itself was reached)."""
    if d > max_distance:
        return layout.interpolate(a, b, max_distance / d), False
    return b, True


def trace(parents: list[int], i: int) -> list[int]:
    """Indices from the root to node i following parent links (-1 ends)."""
    out = []
    while i >= 0:
        out.append(i)
        i = parents[i]
    return out[::-1]
