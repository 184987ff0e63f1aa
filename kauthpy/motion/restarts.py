"""Restarts for OMPL's RRT: fresh trees beside the first, so one unlucky tree cannot hold a query.

An RRT run's length is heavy-tailed (Wedge & Branicky, "On heavy-tailed runtimes and restarts in
rapidly-exploring random trees", 2008): on the UR5 demo three seeds in four reach the goal within a
few thousand iterations, the fourth wanders above the table, some for 70,000 states and 20 s.  A
new tree then has better odds than the old one.  The schedule counts iterations (one sample, one
edge tried), not seconds or collision checks, so a seed repeats exactly at any speed and any edge
resolution: round k starts tree k and lets every tree j <= k, oldest first, run until it has made
UNIT * GROWTH ** (k - j) iterations.  Trees are kept and resumed (OMPL's planners go on from their
data structure), so a tree that needs N iterations is not thrown away: the younger trees beside it
cost fewer than N / (GROWTH - 1).  The first tree to reach the goal wins; the time limit is the
whole run's.  Only omplRRT restarts: no other planner of the corpus has runs this long-tailed
(docs/benchmarks.md, "UR5 RRT: the seeds that miss").
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field

from ompl import base as ob

UNIT = 2000          # steps (iterations) of the first tree's first round
GROWTH = 2           # each older tree's budget over the next younger one's
PLANNERS = frozenset({"omplRRT"})


@dataclass
class Trees:
    """What a restarting solve did: its status, time, and the trees it grew."""

    status: object                   # the last ob.PlannerStatus
    solve_time: float
    planners: list = field(default_factory=list)
    steps: list[int] = field(default_factory=list)    # iterations each tree ran
    winner: int | None = None        # the tree that reached the goal

    def stats(self) -> dict:
        """The MotionResult stats entries of this solve."""
        return {"trees": len(self.planners), "tree_steps": list(self.steps), "winning_tree": self.winner}


def _exact(status) -> bool:
    return status.getStatus() == ob.PlannerStatus.EXACT_SOLUTION


def solve_restarting(first, make: Callable[[], object], pdef, limit: float) -> Trees:
    """Solve with `first` and new planners from `make` on the round schedule, within limit seconds."""
    t0 = time.perf_counter()
    deadline = t0 + limit
    out = Trees(status=None, solve_time=0.0, planners=[first], steps=[0])
    rnd = 0
    while True:
        for j in range(rnd + 1):
            if j == len(out.planners):          # this round's new tree, started at its turn
                planner = make()
                planner.setProblemDefinition(pdef)
                planner.setup()
                out.planners.append(planner)
                out.steps.append(0)
            budget = UNIT * GROWTH ** (rnd - j)
            if out.steps[j] >= budget:
                continue
            remaining = deadline - time.perf_counter()
            steps = [out.steps[j]]
            if remaining > 0:
                def stop(steps=steps, budget=budget):
                    if steps[0] >= budget:
                        return True
                    steps[0] += 1           # OMPL's RRT asks once an iteration
                    return False
                ptc = ob.plannerOrTerminationCondition(
                    ob.timedPlannerTerminationCondition(remaining), ob.PlannerTerminationCondition(stop))
                out.status = out.planners[j].solve(ptc)
            moved = steps[0] > out.steps[j]
            out.steps[j] = steps[0]
            if out.status is not None and _exact(out.status):
                out.winner = j
            if out.winner is not None or time.perf_counter() >= deadline or not moved:
                out.solve_time = time.perf_counter() - t0
                return out
            pdef.clearSolutionPaths()       # the slice's approximate path; the last slice's stays
        rnd += 1


def tree_states(trees: Trees, si) -> int:
    """The states all the trees hold."""
    total = 0
    for planner in trees.planners:
        pd = ob.PlannerData(si)
        planner.getPlannerData(pd)
        total += int(pd.numVertices())
    return total
