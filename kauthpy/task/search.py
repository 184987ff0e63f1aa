"""kauthpy's own planner, in pure Python over `ground.py`: greedy best-first with h^FF, A*, BFS.

Greedy best-first search with the FF heuristic (relaxed plans from h^add best supporters, unit
costs) finds plans fast; A* with h^max (admissible, real action costs) and breadth-first search
(unit costs) find optimal ones. States whose relaxed task is unsolvable are dead ends and are
pruned, which is safe because the relaxation ignores deletes, negative and numeric conditions:
when the search space is exhausted the task is proved unsolvable. Runs in-process; the time limit
is checked while searching.
"""

from __future__ import annotations

import heapq
import itertools
import time
from collections import deque
from typing import Callable, ClassVar

from . import ground as g
from .engine import TaskPlanner, TaskResult, TaskStatus, failed
from .errors import PlannerTimeoutError
from .plan import Plan

INF = float("inf")
S = TaskStatus
SEARCH_FEATURES = frozenset({"strips", "typing", "negative-preconditions",
                             "disjunctive-preconditions", "equality", "existential-preconditions",
                             "universal-preconditions", "conditional-effects", "action-costs",
                             "numeric"})


class _Relaxed:
    """The delete relaxation of a task with integer facts, for h^add/h^FF and h^max."""

    def __init__(self, task: g.Task):
        facts = set(task.facts) | set(task.init.facts)
        for op in task.operators:
            facts |= op.pre.pos | op.add
            for ce in op.conditional:
                facts |= ce.cond.pos | ce.add
        for goal in task.goal:
            facts |= goal.pos
        self.index = {f: i for i, f in enumerate(sorted(facts))}
        self.n = len(self.index)
        pre, add, cost, owner = [], [], [], []
        for k, op in enumerate(task.operators):
            rel = [(op.pre.pos, op.add)] + [(op.pre.pos | ce.cond.pos, ce.add) for ce in op.conditional]
            for p, a in rel:
                if not a:
                    continue
                pre.append(tuple(self.index[f] for f in p))
                add.append(tuple(self.index[f] for f in a))
                cost.append(op.cost)
                owner.append(k)
        self.pre, self.add, self.cost, self.owner = pre, add, cost, owner
        self.pre_of: list[list[int]] = [[] for _ in range(self.n)]
        for r, p in enumerate(pre):
            for f in p:
                self.pre_of[f].append(r)
        self.no_pre = [r for r, p in enumerate(pre) if not p]
        self.goals = [tuple(self.index[f] for f in goal.pos) for goal in task.goal]

    def _explore(self, state: g.State, unit: bool, combine: Callable) -> tuple[list, list]:
        dist = [INF] * self.n
        supporter = [-1] * self.n
        heap: list = []
        for f in state.facts:
            i = self.index.get(f)
            if i is not None:
                dist[i] = 0.0
                heap.append((0.0, i))
        heapq.heapify(heap)
        remaining = [len(p) for p in self.pre]
        acc = [0.0] * len(self.pre)

        def fire(r: int) -> None:
            c = acc[r] + (1.0 if unit else self.cost[r])
            for f in self.add[r]:
                if c < dist[f]:
                    dist[f] = c
                    supporter[f] = r
                    heapq.heappush(heap, (c, f))

        for r in self.no_pre:
            fire(r)
        while heap:
            d, f = heapq.heappop(heap)
            if d > dist[f]:
                continue
            for r in self.pre_of[f]:
                acc[r] = combine(acc[r], d)
                remaining[r] -= 1
                if remaining[r] == 0:
                    fire(r)
        return dist, supporter

    def h_ff(self, state: g.State) -> float:
        """Size of a relaxed plan (unit costs); INF when the relaxed goal is unreachable."""
        dist, supporter = self._explore(state, True, lambda a, b: a + b)
        best, best_goal = INF, None
        for goal in self.goals:
            v = sum(dist[f] for f in goal)
            if v < best:
                best, best_goal = v, goal
        if best_goal is None:
            return INF
        marked: set[int] = set()
        stack = [f for f in best_goal if dist[f] > 0]
        seen: set[int] = set()
        while stack:
            f = stack.pop()
            if f in seen:
                continue
            seen.add(f)
            r = supporter[f]
            if r < 0:
                continue
            marked.add(self.owner[r])
            stack.extend(p for p in self.pre[r] if dist[p] > 0)
        return float(len(marked))

    def h_max(self, state: g.State) -> float:
        """h^max with action costs (admissible)."""
        dist, _ = self._explore(state, False, max)
        return min((max((dist[f] for f in goal), default=0.0) for goal in self.goals), default=INF)


class _Timer:
    def __init__(self, limit: float):
        self.deadline = time.monotonic() + limit
        self.limit = limit
        self.count = 0

    def tick(self) -> None:
        self.count += 1
        if self.count % 64 == 0 and time.monotonic() > self.deadline:
            raise PlannerTimeoutError(f"no plan within {self.limit:g} s")


def _path(parents: dict, state: g.State) -> list:
    steps = []
    while parents[state] is not None:
        prev, op = parents[state]
        steps.append(op)
        state = prev
    return steps[::-1]


def gbfs(task: g.Task, timer: _Timer, relaxed: _Relaxed) -> tuple[list | None, int]:
    """Greedy best-first search on h^FF; (operators or None when exhausted, expansions)."""
    init = task.init
    if task.goal_reached(init):
        return [], 0
    h0 = relaxed.h_ff(init)
    if h0 == INF:
        return None, 0
    parents: dict = {init: None}
    tie = itertools.count()
    heap = [(h0, 0, next(tie), init)]
    expanded = 0
    while heap:
        _, gval, _, state = heapq.heappop(heap)
        expanded += 1
        for op, succ in g.successors(task, state):
            timer.tick()
            if succ in parents:
                continue
            parents[succ] = (state, op)
            if task.goal_reached(succ):
                return _path(parents, succ), expanded
            h = relaxed.h_ff(succ)
            if h < INF:
                heapq.heappush(heap, (h, gval + 1, next(tie), succ))
    return None, expanded


def astar(task: g.Task, timer: _Timer, relaxed: _Relaxed) -> tuple[list | None, int]:
    """A* with h^max and action costs (optimal)."""
    init = task.init
    h0 = relaxed.h_max(init)
    if h0 == INF:
        return None, 0
    best = {init: 0.0}
    parents: dict = {init: None}
    tie = itertools.count()
    heap = [(h0, 0.0, next(tie), init)]
    expanded = 0
    while heap:
        f, gval, _, state = heapq.heappop(heap)
        if gval > best.get(state, INF):
            continue
        if task.goal_reached(state):
            return _path(parents, state), expanded
        expanded += 1
        for op, succ in g.successors(task, state):
            timer.tick()
            ng = gval + op.cost
            if ng < best.get(succ, INF):
                h = relaxed.h_max(succ)
                if h == INF:
                    continue
                best[succ] = ng
                parents[succ] = (state, op)
                heapq.heappush(heap, (ng + h, ng, next(tie), succ))
    return None, expanded


def bfs(task: g.Task, timer: _Timer, relaxed: _Relaxed | None = None) -> tuple[list | None, int]:
    """Breadth-first search (fewest steps)."""
    init = task.init
    if task.goal_reached(init):
        return [], 0
    parents: dict = {init: None}
    queue = deque([init])
    expanded = 0
    while queue:
        state = queue.popleft()
        expanded += 1
        for op, succ in g.successors(task, state):
            timer.tick()
            if succ in parents:
                continue
            parents[succ] = (state, op)
            if task.goal_reached(succ):
                return _path(parents, succ), expanded
            queue.append(succ)
    return None, expanded


ALGORITHMS = {"gbfs": gbfs, "astar": astar, "bfs": bfs}


class KauthpySearch(TaskPlanner):
    """kauthpy's pure-Python planner: `algorithm` is gbfs (default), astar or bfs."""

    name: ClassVar[str] = "kauthpy-gbfs"
    features: ClassVar[frozenset[str]] = SEARCH_FEATURES
    algorithm: ClassVar[str] = "gbfs"

    def __init__(self, *, algorithm: str | None = None):
        if algorithm is not None:
            if algorithm not in ALGORITHMS:
                from .errors import UnknownTaskPlannerError
                raise UnknownTaskPlannerError(f"unknown search {algorithm!r}; choose one of "
                                              f"{', '.join(ALGORITHMS)}")
            self.algorithm = algorithm

    def _solve(self, domain, problem, domain_text, problem_text, time_limit, start):
        timer = _Timer(time_limit)
        try:
            task = g.ground(domain, problem, tick=timer.tick)
            grounded = time.monotonic() - start
            relaxed = _Relaxed(task)
            if not task.goal:                            # the goal is false in every state
                ops, expanded = None, 0
            else:
                ops, expanded = ALGORITHMS[self.algorithm](task, timer, relaxed)
        except PlannerTimeoutError:
            msg = f"task planner {self.name} found no plan within {time_limit:.3g} s"
            return failed(S.TIMEOUT, self.name, msg, start,
                          error=PlannerTimeoutError(msg, planner=self.name))
        except MemoryError:
            return failed(S.MEMOUT, self.name, f"task planner {self.name} ran out of memory", start)
        metrics = {"operators": len(task.operators), "facts": len(task.facts),
                   "expanded": expanded, "ground_time": grounded}
        elapsed = time.monotonic() - start
        if ops is None:
            msg = (f"task planner {self.name}: the goal cannot be reached (every reachable state "
                   f"was searched: {expanded} expanded)")
            return TaskResult(S.UNSOLVABLE_PROVEN, None, self.name, elapsed, msg, msg,
                              _unsolvable(msg, problem.file), metrics)
        optimal = self.algorithm == "astar" or (self.algorithm == "bfs" and
                                                all(op.cost == 1.0 for op in task.operators))
        plan = Plan.sequential((op.action for op in ops), cost=sum(op.cost for op in ops))
        log = f"{self.name}: {len(ops)} steps, {expanded} states expanded, " \
              f"{len(task.operators)} operators, {elapsed:.3f} s"
        return TaskResult(S.SOLVED_OPTIMALLY if optimal else S.SOLVED_SATISFICING, plan, self.name,
                          elapsed, log, metrics=metrics)


def _unsolvable(msg: str, file):
    from .errors import UnsolvableTaskError
    return UnsolvableTaskError(msg, file=file)


class KauthpyAStar(KauthpySearch):
    """kauthpy's A* with h^max: optimal plans (action costs respected)."""

    name: ClassVar[str] = "kauthpy-astar"
    algorithm: ClassVar[str] = "astar"


class KauthpyBFS(KauthpySearch):
    """kauthpy's breadth-first search: plans with the fewest steps."""

    name: ClassVar[str] = "kauthpy-bfs"
    algorithm: ClassVar[str] = "bfs"
