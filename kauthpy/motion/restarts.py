"""Restarts for OMPL's RRT: fresh trees beside the first, so one unlucky tree cannot hold a query.

An RRT run's length is heavy-tailed (Wedge & Branicky, "On heavy-tailed runtimes and restarts in
rapidly-exploring random trees", 2008): on the UR5 demo three seeds in four reach the goal within a
few thousand iterations, the fourth wanders above the table, some for 70,000 states and 20 s.  A
new tree then has better odds than the old one.  The schedule counts iterations (one sample, one
edge tried), not seconds or collision checks, so a seed repeats exactly at any speed and any edge
resolution: round k starts tree k and lets every tree j <= k, oldest first, run until it has made
UNIT * GROWTH ** (k - j) iterations.  Trees are kept and resumed (OMPL's planners go on from their
data structure), so a tree that needs N iterations is not thrown away: the younger trees beside it
cost fewer than N / (GROWTH - 1) iterations (exactly so for OMPL's C++ trees, each with its own
random stream; kauthpy's Python trees share the query's stream, so a resumed tree grows on other
numbers than it would have alone).  The first tree to reach the goal wins; the time limit is the
whole run's; when none does, the best approximate path of any tree is kept.  Only omplRRT
restarts: no other planner of the corpus has runs this long-tailed (docs/benchmarks.md, "UR5 RRT:
the seeds that miss").
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field

from ompl import base as ob

UNIT = 2000          # iterations of the first tree's first round
GROWTH = 2           # each older tree's budget over the next younger one's
PLANNERS = frozenset({"omplRRT"})


def applies(planner: str, restarts: bool) -> bool:
    """Whether a solve of this Kautham planner restarts (restarts asked for, and a planner that does)."""
    return bool(restarts) and planner in PLANNERS


@dataclass
class Trees:
    """A restarting solve: its trees, what each ran, its status and time (filled by grow)."""

    planners: list                   # the first tree's planner, then the ones grow() made
    steps: list[int] = field(default_factory=list)    # iterations each tree ran
    status: object = None            # ob.PlannerStatus of the whole solve
    solve_time: float = 0.0
    winner: int | None = None        # the tree that reached the goal (0-based)

    def stats(self) -> dict:
        """The MotionResult stats entries of this solve."""
        return {"restarts": True, "trees": len(self.planners), "tree_steps": list(self.steps),
                "winning_tree": self.winner}


def grow(trees: Trees, make: Callable[[], object], pdef, limit: float) -> None:
    """Run trees.planners[0] and new planners from `make` on the round schedule, within limit seconds.

    Every planner made is in trees.planners as soon as it exists, so the caller can release them
    whatever happens."""
    t0 = time.perf_counter()
    deadline = t0 + limit
    trees.steps = [0] * len(trees.planners)
    rnd = 0
    try:
        while True:
            for j in range(rnd + 1):
                # the first tree always starts (it holds the start state, as one tree does on a short limit)
                if (rnd or j) and time.perf_counter() >= deadline:
                    return
                if j == len(trees.planners):          # this round's new tree, made only when it runs
                    planner = make()
                    trees.planners.append(planner)
                    trees.steps.append(0)
                    planner.setProblemDefinition(pdef)
                    planner.setup()
                remaining = max(deadline - time.perf_counter(), 1e-6)
                if not _slice(trees, j, UNIT * GROWTH ** (rnd - j), remaining) or trees.winner is not None:
                    return
            rnd += 1
    finally:
        trees.solve_time = time.perf_counter() - t0
        ended = trees.status.getStatus() if trees.status is not None else ob.PlannerStatus.TIMEOUT
        if trees.winner is None and ended in (ob.PlannerStatus.TIMEOUT, ob.PlannerStatus.APPROXIMATE_SOLUTION):
            # every slice's approximate path stays in pdef, which keeps the best first
            trees.status = ob.PlannerStatus(ob.PlannerStatus.APPROXIMATE_SOLUTION if pdef.hasSolution()
                                            else ob.PlannerStatus.TIMEOUT)


def _slice(trees: Trees, j: int, budget: int, remaining: float) -> bool:
    """Run tree j up to `budget` iterations in all, or the time left; False if it could not go on."""
    steps = [trees.steps[j]]

    def stop() -> bool:
        if steps[0] >= budget:
            return True
        steps[0] += 1           # OMPL's RRT asks once an iteration
        return False

    ptc = ob.plannerOrTerminationCondition(ob.timedPlannerTerminationCondition(remaining),
                                           ob.PlannerTerminationCondition(stop))
    trees.status = trees.planners[j].solve(ptc)
    moved = steps[0] > trees.steps[j]
    trees.steps[j] = steps[0]
    if trees.status.getStatus() == ob.PlannerStatus.EXACT_SOLUTION:
        trees.winner = j
    return moved


def tree_states(trees: Trees, si) -> int:
    """The states all the trees hold (OMPL's C++ planners)."""
    total = 0
    for planner in trees.planners:
        pd = ob.PlannerData(si)
        planner.getPlannerData(pd)
        total += int(pd.numVertices())
    return total


def result_stats(trees: Trees | None, planner: str) -> dict:
    """A result's restart entries: the trees' stats, {'restarts': False} for a one-tree omplRRT, else none."""
    if trees is not None:
        return trees.stats()
    return {"restarts": False} if applies(planner, True) else {}
