"""RRT, RRTConnect and RRT* in Python, step for step as OMPL 2.0.1 implements them.

They differ from OMPL's C++ classes only where the wheel forces it: states come from Kautham's
control-space sampler, and nearest neighbours are brute force in numpy.
"""

from __future__ import annotations

import math

import numpy as np

from kauthpy.motion.nearest import RowStore
from kauthpy.motion.pyplanner import APPROXIMATE, EXACT, TIMEOUT, PlanOutcome, PyPlanner, steer, trace
from kauthpy.motion.space import DBL_EPS

TRAPPED, ADVANCED, REACHED = 0, 1, 2
MAX_MOTION_LENGTH_AS_SPACE_EXTENT_FRACTION = 0.2  # ompl magic, automatic Range


class RRT(PyPlanner):
    """OMPL's RRT (Range, Goal Bias) over the control-set image."""

    planner_name = "RRT"

    def __init__(self, ctx, si, *, range: float = 0.05, goal_bias: float = 0.05):
        super().__init__(ctx, si)
        self.max_distance = range
        self.goal_bias = goal_bias
        self.grown = None       # (tree, parents, [closest node, its distance to the goal]) once planning began

    def clear(self) -> None:
        """Forget the tree, as OMPL's clear() does."""
        self.grown = None
        super().clear()

    def plan(self, ptc) -> PlanOutcome:
        """Grow the tree until ptc() or the goal; a later call goes on with the same tree, as OMPL's."""
        ctx = self.ctx
        lay, rng, chk, smp = ctx.layout, ctx.rng, ctx.checker, ctx.sampler
        goal = ctx.goal
        if self.grown is None:
            tree = RowStore(lay)
            tree.add(ctx.start)
            self.grown = (tree, [-1], [0, lay.distance(ctx.start, goal)])
        tree, parents, best = self.grown
        approx, approx_d = best
        solution = -1
        while not ptc():
            r = goal if rng.random() < self.goal_bias else smp.sample_uniform()
            i, d = tree.nearest(r)
            qn = tree.row(i)
            x, _ = steer(lay, qn, r, d, self.max_distance)
            if chk.check_motion(qn, x):
                j = tree.add(x)
                parents.append(i)
                dg = lay.distance(x, goal)
                if dg < DBL_EPS:
                    solution = j
                    break
                if dg < approx_d:
                    approx, approx_d = j, dg
        best[:] = approx, approx_d
        n = len(tree)
        if solution >= 0:
            return PlanOutcome(EXACT, [tree.row(k).copy() for k in trace(parents, solution)], 0.0, n)
        if approx > 0:
            return PlanOutcome(APPROXIMATE, [tree.row(k).copy() for k in trace(parents, approx)], approx_d, n)
        return PlanOutcome(TIMEOUT, None, approx_d, n)


class _Tree:
    """One RRTConnect tree: rows and parent links."""

    def __init__(self, lay, root):
        self.rows = RowStore(lay)
        self.parents = [-1]
        self.rows.add(root)

    def add(self, q, parent):
        self.parents.append(parent)
        return self.rows.add(q)


class RRTConnect(PyPlanner):
    """OMPL's RRTConnect (Range) over the control-set image."""

    planner_name = "RRTConnect"

    def __init__(self, ctx, si, *, range: float = 0.05):
        super().__init__(ctx, si)
        self.max_distance = range

    def _grow(self, tree: _Tree, from_start: bool, r: np.ndarray) -> tuple[int, int]:
        """OMPL growTree: (TRAPPED | ADVANCED | REACHED, index of the added motion)."""
        lay, chk = self.ctx.layout, self.ctx.checker
        i, d = tree.rows.nearest(r)
        qn = tree.rows.row(i)
        x, reach = steer(lay, qn, r, d, self.max_distance)
        if not reach and lay.distance(qn, x) < DBL_EPS:
            return TRAPPED, -1
        if from_start:
            ok = chk.check_motion(qn, x)
        else:
            ok = chk.valid(x) and chk.check_motion(x, qn, check_end=False)
        if not ok:
            return TRAPPED, -1
        return (REACHED if reach else ADVANCED), tree.add(x, i)

    def plan(self, ptc) -> PlanOutcome:
        ctx = self.ctx
        lay, smp = ctx.layout, ctx.sampler
        trees = {True: _Tree(lay, ctx.start), False: _Tree(lay, ctx.goal)}
        start_tree = True
        approx, approx_d = -1, math.inf
        path = None
        while not ptc():
            grow_start = start_tree
            start_tree = not start_tree
            tree, other = trees[grow_start], trees[not grow_start]
            r = smp.sample_uniform()
            gs, added = self._grow(tree, grow_start, r)
            if gs == TRAPPED:
                continue
            if gs != REACHED:
                r = tree.rows.row(added).copy()
            tgi_start = start_tree  # the other tree's side
            xmotion, xtree = added, grow_start
            gsc, m = self._grow(other, tgi_start, r)
            if gsc == TRAPPED:
                tgi_start = not tgi_start
            else:
                xmotion, xtree = m, not grow_start
            while gsc == ADVANCED and not ptc():     # OMPL does not look at ptc here: a long connect
                gsc, m = self._grow(other, tgi_start, r)    # (big space, small Range) ran past the limit
                if gsc != TRAPPED:
                    xmotion, xtree = m, not grow_start
            if gsc == REACHED:
                # the start-side and goal-side motions share r; step one back on one side
                s_idx = xmotion if tgi_start else added
                g_idx = added if tgi_start else xmotion
                ts, tg = trees[True], trees[False]
                if ts.parents[s_idx] >= 0:
                    s_idx = ts.parents[s_idx]
                else:
                    g_idx = tg.parents[g_idx]
                left = [ts.rows.row(k).copy() for k in trace(ts.parents, s_idx)]
                right = [tg.rows.row(k).copy() for k in trace(tg.parents, g_idx)][::-1]
                path = left + right
                break
            if tgi_start and xtree:
                dg = lay.distance(trees[True].rows.row(xmotion), ctx.goal)
                if dg < approx_d:
                    approx, approx_d = xmotion, dg
        n = len(trees[True].rows) + len(trees[False].rows)
        stats = {"start_tree": len(trees[True].rows), "goal_tree": len(trees[False].rows)}
        if path is not None:
            return PlanOutcome(EXACT, path, 0.0, n, stats)
        if approx >= 0:
            t = trees[True]
            return PlanOutcome(APPROXIMATE, [t.rows.row(k).copy() for k in trace(t.parents, approx)],
                               approx_d, n, stats)
        return PlanOutcome(TIMEOUT, None, approx_d, n, stats)


def unit_ball_measure(d: int) -> float:
    """Volume of the unit d-ball (ompl unitNBallMeasure)."""
    return math.pi ** (d / 2.0) / math.gamma(d / 2.0 + 1.0)


class RRTstar(PyPlanner):
    """OMPL's RRT* (path length, k-nearest or radius rewiring, delayed collision checking)."""

    planner_name = "RRTstar"

    def __init__(self, ctx, si, *, range: float | None = None, goal_bias: float = 0.05,
                 k_nearest: bool = True, rewire_factor: float = 1.1, delay_cc: bool = True):
        super().__init__(ctx, si)
        lay = ctx.layout
        auto = lay.max_extent * MAX_MOTION_LENGTH_AS_SPACE_EXTENT_FRACTION
        self.max_distance = range if range and range > 0 else auto
        self.goal_bias = goal_bias
        self.k_nearest = bool(k_nearest)
        self.delay_cc = bool(delay_cc)
        d = float(lay.state_dimension)
        self.k_rrt = rewire_factor * (2.0 ** (d + 1) * math.e * (1.0 + 1.0 / d))
        measure = self._space_measure()
        self.r_rrt = rewire_factor * (2 * (1.0 + 1.0 / d) * (measure / unit_ball_measure(int(d)))) ** (1.0 / d)

    def _space_measure(self) -> float:
        return float(self.ctx.osp.si.getSpaceMeasure())

    def _neighbours(self, store: RowStore, q: np.ndarray, d: np.ndarray) -> np.ndarray:
        card = len(store) + 1.0
        if self.k_nearest:
            return store.nearest_k(q, int(math.ceil(self.k_rrt * math.log(card))), d)
        dim = float(self.ctx.layout.state_dimension)
        r = min(self.max_distance, self.r_rrt * (math.log(card) / card) ** (1.0 / dim))
        return store.within(q, r, d)

    def plan(self, ptc) -> PlanOutcome:
        ctx = self.ctx
        lay, rng, chk, smp, goal = ctx.layout, ctx.rng, ctx.checker, ctx.sampler, ctx.goal
        store = RowStore(lay)
        store.add(ctx.start)
        parent = [-1]
        cost = np.zeros(1024)  # cost-to-come, indexed like the store
        inc = [0.0]
        children: list[list[int]] = [[]]
        goal_motions: list[int] = []
        best, best_cost = -1, math.inf
        approx, approx_d = -1, math.inf
        maxd = self.max_distance
        iterations = 0
        while not ptc():
            iterations += 1
            if not goal_motions and rng.random() < self.goal_bias:
                r = goal
            else:
                r = smp.sample_uniform()
            dist_r = store.distances(r)
            nm = int(np.argmin(dist_r))
            qn = store.row(nm)
            x, _ = steer(lay, qn, r, float(dist_r[nm]), maxd)
            if not chk.check_motion(qn, x):
                continue
            dx = store.distances(x)
            nbh = self._neighbours(store, x, dx)
            if self.k_nearest:
                # OMPL never checks (so never uses) a k-neighbour at >= Range except the nearest one
                nbh = nbh[(dx[nbh] < maxd) | (nbh == nm)]
            inc_c = dx[nbh]
            costs = cost[nbh] + inc_c
            valid = np.zeros(len(nbh), dtype=np.int8)
            m_parent, m_inc, m_cost = nm, float(dx[nm]), float(cost[nm]) + float(dx[nm])
            if self.delay_cc:
                for i in np.argsort(costs, kind="stable"):
                    nb = int(nbh[i])
                    if nb == nm or ((not self.k_nearest or inc_c[i] < maxd)
                                    and chk.check_motion(store.row(nb), x)):
                        m_parent, m_inc, m_cost = nb, float(inc_c[i]), float(costs[i])
                        valid[i] = 1
                        break
                    valid[i] = -1
            else:
                for i, nb in enumerate(nbh):
                    nb = int(nb)
                    if nb == nm:
                        valid[i] = 1
                        continue
                    if costs[i] < m_cost:
                        if (not self.k_nearest or inc_c[i] < maxd) and chk.check_motion(store.row(nb), x):
                            m_parent, m_inc, m_cost = nb, float(inc_c[i]), float(costs[i])
                            valid[i] = 1
                        else:
                            valid[i] = -1
            j = store.add(x)
            if j >= len(cost):
                cost = np.concatenate([cost, np.zeros(len(cost))])
            parent.append(m_parent)
            inc.append(m_inc)
            cost[j] = m_cost
            children.append([])
            children[m_parent].append(j)
            check_solution = False
            for i, nb in enumerate(nbh):
                nb = int(nb)
                if nb == m_parent:
                    continue
                new_cost = m_cost + float(inc_c[i])
                if new_cost < float(cost[nb]):
                    if valid[i] == 0:
                        ok = (not self.k_nearest or inc_c[i] < maxd) and chk.check_motion(x, store.row(nb))
                    else:
                        ok = valid[i] == 1
                    if ok:
                        children[parent[nb]].remove(nb)
                        parent[nb] = j
                        inc[nb] = float(inc_c[i])
                        cost[nb] = new_cost
                        children[j].append(nb)
                        stack = [nb]
                        while stack:
                            u = stack.pop()
                            for c in children[u]:
                                cost[c] = cost[u] + inc[c]
                                stack.append(c)
                        check_solution = True
            dg = lay.distance(x, goal)
            if dg < DBL_EPS:
                goal_motions.append(j)
                check_solution = True
            if check_solution:
                for g in goal_motions:
                    if cost[g] < best_cost:
                        best, best_cost = g, float(cost[g])
            if not goal_motions and dg < approx_d:
                approx, approx_d = j, dg
        n = len(store)
        stats = {"iterations": iterations, "best_cost": best_cost}
        if best >= 0:
            return PlanOutcome(EXACT, [store.row(k).copy() for k in trace(parent, best)], 0.0, n, stats)
        if approx >= 0:
            return PlanOutcome(APPROXIMATE, [store.row(k).copy() for k in trace(parent, approx)], approx_d, n, stats)
        return PlanOutcome(TIMEOUT, None, approx_d, n, stats)
