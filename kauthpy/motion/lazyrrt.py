"""LazyRRT (Bohlin & Kavraki's lazy collision checking on an RRT, as OMPL's LazyRRT runs it).

The tree grows toward control-space samples (goal-biased) with Range steps; each new state is
checked but no edge is.  When a state reaches the goal, the path back to the root is checked
edge by edge from the root; the first invalid edge removes that vertex and its whole subtree and
growth continues.  OMPL's LazyRRT does not even check the states (it leaves that to the edge
check), which lets its tree pour through obstacles; checking states keeps the tree in free space
and is what makes the s-passage solvable (Kautham's LazyRRT times out on it every run).
"""

from __future__ import annotations

import math

from kauthpy.motion.nearest import RowStore
from kauthpy.motion.pyplanner import EXACT, TIMEOUT, PlanOutcome, PyPlanner, steer, trace
from kauthpy.motion.space import DBL_EPS


class LazyRRT(PyPlanner):
    """Lazy RRT over the control-set image (Range, Goal Bias)."""

    planner_name = "LazyRRT"

    def __init__(self, ctx, si, *, range: float = 0.05, goal_bias: float = 0.05, check_states: bool = True):
        super().__init__(ctx, si)
        self.max_distance = range
        self.goal_bias = goal_bias
        self.check_states = check_states

    def plan(self, ptc) -> PlanOutcome:
        ctx = self.ctx
        lay, rng, chk, smp, goal = ctx.layout, ctx.rng, ctx.checker, ctx.sampler, ctx.goal
        tree = RowStore(lay)
        tree.add(ctx.start)
        parents = [-1]
        children: list[list[int]] = [[]]
        edge_ok = [True]
        removed = 0
        lazy_checks = 0
        path = None
        while not ptc():
            r = goal if rng.random() < self.goal_bias else smp.sample_uniform()
            i, d = tree.nearest(r)
            x, _ = steer(lay, tree.row(i), r, d, self.max_distance)
            if self.check_states and not chk.valid(x):
                continue
            j = tree.add(x)
            parents.append(i)
            children.append([])
            children[i].append(j)
            edge_ok.append(False)
            if lay.distance(x, goal) >= DBL_EPS:
                continue
            chain = trace(parents, j)
            good = True
            for v in chain[1:]:
                if edge_ok[v]:
                    continue
                lazy_checks += 1
                if chk.check_motion(tree.row(parents[v]), tree.row(v), check_end=not self.check_states):
                    edge_ok[v] = True
                    continue
                removed += self._remove(tree, v, parents, children)
                good = False
                break
            if good:
                path = [tree.row(v).copy() for v in chain]
                break
        stats = {"removed": removed, "lazy_edge_checks": lazy_checks, "created": tree.n}
        n = len(tree)
        if path is not None:
            return PlanOutcome(EXACT, path, 0.0, n, stats)
        return PlanOutcome(TIMEOUT, None, math.inf, n, stats)

    @staticmethod
    def _remove(tree: RowStore, v: int, parents: list[int], children: list[list[int]]) -> int:
        """Remove v and its subtree from the tree; return how many vertices went."""
        p = parents[v]
        if p >= 0:
            children[p].remove(v)
        stack = [v]
        gone = []
        while stack:
            u = stack.pop()
            gone.append(u)
            stack.extend(children[u])
            children[u] = []
            parents[u] = -1
        tree.remove(gone)
        return len(gone)
