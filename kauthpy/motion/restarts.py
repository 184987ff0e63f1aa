"""Restarts for OMPL's RRT: fresh trees beside the first, so one unlucky tree cannot hold a query.

An RRT run's length is heavy-tailed (Wedge & Branicky, "On heavy-tailed runtimes and restarts in
rapidly-exploring random trees", 2008): on the UR5 demo three seeds in four reach the goal within a
few thousand collision checks, the fourth wanders above the table, some for 70,000 states and 20 s.
A new tree then has better odds than the old one.  The schedule counts collision checks, not
seconds, so a seed repeats exactly: round k starts tree k and lets every tree j <= k, oldest first,
grow until it has made UNIT * GROWTH ** (k - j) checks.  Trees are kept and resumed (OMPL's planners
go on from their data structure), so a tree that needs N checks is not thrown away: the younger
trees beside it cost less than N / (GROWTH - 1).  The first tree to reach the goal wins; the time
limit is the whole run's.  Only omplRRT restarts: no other planner of the corpus has runs this
long-tailed (docs/benchmarks.md, "UR5 RRT: the seeds that miss").
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field

from ompl import base as ob

UNIT = 2000          # collision checks of the first tree's first round
GROWTH = 2           # each older tree's budget over the next younger one's
PLANNERS = frozenset({"omplRRT"})


@dataclass
class Trees:
    """What a restarting solve did: its status, time, and the trees it grew."""

    status: object                   # the last ob.PlannerStatus
    solve_time: float
    planners: list = field(default_factory=list)
    checks: list[int] = field(default_factory=list)   # collision checks each tree made
    winner: int | None = None        # the tree that reached the goal

    def stats(self) -> dict:
        """The MotionResult stats entries of this solve."""
        return {"trees": len(self.planners), "tree_checks": list(self.checks), "winning_tree": self.winner}


def _exact(status) -> bool:
    return status.getStatus() == ob.PlannerStatus.EXACT_SOLUTION


def solve_restarting(first, make: Callable[[], object], pdef, limit: float, counter) -> Trees:
    """Solve with `first` and new planners from `make` on the round schedule, within limit seconds."""
    t0 = time.perf_counter()
    deadline = t0 + limit
    out = Trees(status=None, solve_time=0.0, planners=[first], checks=[0])
    rnd = 0
    while True:
        for j in range(rnd + 1):
            if j == len(out.planners):          # this round's new tree, started at its turn
                planner = make()
                planner.setProblemDefinition(pdef)
                planner.setup()
                out.planners.append(planner)
                out.checks.append(0)
            budget = UNIT * GROWTH ** (rnd - j)
            if out.checks[j] >= budget:
                continue
            remaining = deadline - time.perf_counter()
            start = counter.calls
            if remaining > 0:
                stop = start + budget - out.checks[j]
                ptc = ob.plannerOrTerminationCondition(
                    ob.timedPlannerTerminationCondition(remaining),
                    ob.PlannerTerminationCondition(lambda: counter.calls >= stop))
                out.status = out.planners[j].solve(ptc)
            out.checks[j] += counter.calls - start
            if out.status is not None and _exact(out.status):
                out.winner = j
            if out.winner is not None or time.perf_counter() >= deadline or counter.calls == start:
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
