"""Kautham's PRM (its myPRM subclass of OMPL's PRM) and a PRM* variant, in Python.

The wheel's og.PRM binds neither setConnectionFilter nor a bounce sampler, so Kautham's
behaviour is reproduced here: grow phases of MinGrowTime (>= 0.2 s) alternate with expand phases
of MinExpandTime; a new milestone tries its MaxNearestNeighbors nearest milestones but connects
only to those in another connected component and closer than DistanceThreshold (so the roadmap
stays a forest); expansion picks milestones by failure ratio and makes random bounce motions of
5 states (ompl's MAX_RANDOM_BOUNCE_STEPS: Kautham's constructRoadmap sizes its work states with
it, so BounceSteps never reaches its solve) whose targets lie within BounceDistanceThreshold of the
milestone in Kautham's configuration-space metric (setCenterSample with
distanceBetweenSamples(CONFIGSPACE); <= 0 means uniform).  The first start-goal connection ends
the search (A*).
"""

from __future__ import annotations

import heapq
import math
import time

import numpy as np

from kauthpy.motion.nearest import RowStore
from kauthpy.motion.pyplanner import EXACT, TIMEOUT, PlanOutcome, PyPlanner
from kauthpy.motion.samplers import KauthamConfigMetric

ROADMAP_BUILD_TIME = 0.2  # ompl / Kautham magic
MAX_RANDOM_BOUNCE_STEPS = 5  # ompl / Kautham magic: the states of every bounce motion of the solve


class _DisjointSets:
    """Union-find with path halving."""

    def __init__(self):
        self.parent: list[int] = []

    def make(self) -> None:
        self.parent.append(len(self.parent))

    def find(self, a: int) -> int:
        p = self.parent
        while p[a] != a:
            p[a] = p[p[a]]
            a = p[a]
        return a

    def union(self, a: int, b: int) -> None:
        ra, rb = self.find(a), self.find(b)
        if ra != rb:
            self.parent[max(ra, rb)] = min(ra, rb)

    def same(self, a: int, b: int) -> bool:
        return self.find(a) == self.find(b)


class KauthamPRM(PyPlanner):
    """Kautham's omplPRM: grow/expand phases, component-and-distance connection filter, bounce sampler."""

    planner_name = "PRM"

    def __init__(self, ctx, si, *, max_nearest_neighbors: int = 10, min_grow_time: float = 2 * ROADMAP_BUILD_TIME,
                 min_expand_time: float = ROADMAP_BUILD_TIME, distance_threshold: float = 10.0,
                 bounce_distance: float = 10.0, bounce_steps: int = 5, star: bool = False):
        super().__init__(ctx, si)
        self.k = int(max_nearest_neighbors)
        self.min_grow_time = max(min_grow_time, ROADMAP_BUILD_TIME)
        self.min_expand_time = min_expand_time
        self.distance_threshold = distance_threshold
        self.bounce_distance = bounce_distance
        self.bounce_steps_param = int(bounce_steps)  # Kautham's setBounceSteps: unused by its solve
        self.bounce_steps = MAX_RANDOM_BOUNCE_STEPS
        self.bounce_metric = KauthamConfigMetric(ctx.layout)
        self.star = star
        d = float(ctx.layout.state_dimension)
        self.k_prm = math.e + math.e / d  # ompl PRM* constant

    # -- roadmap --------------------------------------------------------------------------------

    def _reset(self) -> None:
        self.store = RowStore(self.ctx.layout)
        self.adj: list[list[tuple[int, float]]] = []
        self.sets = _DisjointSets()
        self.total: list[int] = []
        self.success: list[int] = []
        self.edges = 0

    def _vertex(self, q: np.ndarray) -> int:
        v = self.store.add(q)
        self.adj.append([])
        self.sets.make()
        self.total.append(1)
        self.success.append(0)
        return v

    def _edge(self, a: int, b: int, w: float) -> None:
        self.adj[a].append((b, w))
        self.adj[b].append((a, w))
        self.sets.union(a, b)
        self.edges += 1

    def _candidates(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        n = len(self.store)
        if n == 0:
            return np.zeros(0, dtype=np.intp), np.zeros(0)
        d = self.store.distances(q)
        k = int(math.ceil(self.k_prm * math.log(n + 1))) if self.star else self.k
        idx = self.store.nearest_k(q, k, d)
        return idx, d[idx]

    def add_milestone(self, q: np.ndarray) -> int:
        """OMPL addMilestone with Kautham's connection filter (PRM* connects to its k* nearest)."""
        idx, dist = self._candidates(q)
        m = self._vertex(q)
        chk = self.ctx.checker
        for n, d in zip(idx.tolist(), dist.tolist()):
            if not self.star and (self.sets.same(n, m) or not d < self.distance_threshold):
                continue
            self.total[m] += 1
            self.total[n] += 1
            if chk.check_motion(self.store.row(n), q, check_end=False):
                self.success[m] += 1
                self.success[n] += 1
                self._edge(n, m, d)
        return m

    def _grow(self, stop) -> None:
        vs = self.ctx.valid_sampler
        while not stop():
            q, ok = vs.sample()
            if not ok:
                q, ok = vs.sample()  # FIND_VALID_STATE_ATTEMPTS_WITHOUT_TERMINATION_CHECK = 2
            if ok:
                self.add_milestone(q)
                if self._solved():
                    return

    def _bounce(self, v: int) -> list[np.ndarray]:
        """ompl randomBounceMotion with Kautham's centre-sample sampler (its metric) around milestone v."""
        ctx = self.ctx
        center = self.store.row(v).copy()
        prev = center
        out = []
        for _ in range(self.bounce_steps):
            if self.bounce_distance > 0:
                s = ctx.sampler.sample_center(center, self.bounce_distance, self.bounce_metric)
            else:
                s = ctx.sampler.sample_uniform()
            ok, frac = ctx.checker.last_valid(prev, s)
            if not ok:
                s = ctx.layout.interpolate(prev, s, frac)
            if ok or frac > np.finfo(float).eps:
                out.append(s)
                prev = s
        return out

    def _expand(self, stop) -> None:
        if stop():
            return
        n = self.store.n
        total = np.array(self.total[:n], dtype=float)
        weights = (total - np.array(self.success[:n], dtype=float)) / total
        if weights.sum() <= 0:
            return
        cdf = np.cumsum(weights)
        rng = self.ctx.rng
        lay = self.ctx.layout
        while not stop():
            v = int(np.searchsorted(cdf, rng.random() * cdf[-1], side="right"))
            v = min(v, n - 1)
            states = self._bounce(v)
            if not states:
                continue
            last = self.add_milestone(states[-1])
            for s in states[:-1]:
                m = self._vertex(s)
                self._edge(v, m, lay.distance(self.store.row(v), s))
                v = m
            if len(states) > 1 or not self.sets.same(v, last):
                self._edge(v, last, lay.distance(self.store.row(v), states[-1]))
            if self._solved():
                return

    # -- solution -------------------------------------------------------------------------------

    def _solved(self) -> bool:
        if self.star:
            return False
        return self.sets.same(self.start_v, self.goal_v)

    def _astar(self, s: int, g: int) -> list[int] | None:
        lay = self.ctx.layout
        goal = self.store.row(g)
        h = lambda v: lay.distance(self.store.row(v), goal)  # noqa: E731
        best = {s: 0.0}
        prev = {s: -1}
        heap = [(h(s), 0.0, s)]
        closed = set()
        while heap:
            _, c, v = heapq.heappop(heap)
            if v == g:
                out = []
                while v >= 0:
                    out.append(v)
                    v = prev[v]
                return out[::-1]
            if v in closed:
                continue
            closed.add(v)
            for u, w in self.adj[v]:
                nc = c + w
                if nc < best.get(u, math.inf):
                    best[u] = nc
                    prev[u] = v
                    heapq.heappush(heap, (nc + h(u), nc, u))
        return None

    def plan(self, ptc) -> PlanOutcome:
        self._reset()
        ctx = self.ctx
        self.start_v = self.add_milestone(ctx.start)
        self.goal_v = self.add_milestone(ctx.goal)
        grow = True
        phases = {"grow": 0, "expand": 0}
        while not ptc() and not self._solved():
            t_end = time.perf_counter() + (self.min_grow_time if grow else self.min_expand_time)
            stop = lambda: ptc() or time.perf_counter() >= t_end  # noqa: E731
            if grow:
                self._grow(stop)
            else:
                self._expand(stop)
            phases["grow" if grow else "expand"] += 1
            grow = not grow
        n = len(self.store)
        stats = {"milestones": n, "edges": self.edges, **phases}
        if self.sets.same(self.start_v, self.goal_v):
            order = self._astar(self.start_v, self.goal_v)
            if order is not None:
                return PlanOutcome(EXACT, [self.store.row(v).copy() for v in order], 0.0, n, stats)
        return PlanOutcome(TIMEOUT, None, 0.0, n, stats)
