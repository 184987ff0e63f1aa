"""Kautham's `_Simplify Solution` step on OMPL's PathSimplifier, guarded so the path stays valid.

OMPL's simplify() ends with PathGeometric::checkAndRepair, which replaces states on motions that
no longer pass the motion validator (shortcuts and B-spline subdivision create sub-segments whose
check points differ from the ones the planner checked) by states from a UniformValidStateSampler,
i.e. from the whole SE3 x R^n box: off the control set.  So kauthpy runs simplify()'s loop itself,
calling the same OMPL primitives in the same order (partialShortcutPath, findBetterGoal,
smoothBSpline, reduceVertices, collapseCloseVertices), and after each primitive re-checks the
changed motions with the planner's own resolution; a primitive whose result fails is undone.
The result passes validate.py and stays on the control set.

While it runs, OMPL's checkMotion is answered by the planner's MotionChecker (same states, same
order, same verdicts as OMPL's DiscreteMotionValidator), and each motion it accepts is remembered,
so the guard does not check a second time the shortcut OMPL has just checked.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np
from ompl import base as ob
from ompl import geometric as og

from kauthpy.errors import PlannerError
from kauthpy.motion.space import MotionChecker, OmplSpace

BSPLINE_STEPS = 5  # Kautham: smoothBSpline(path, 5)
MAX_METRIC_ROUNDS = 5  # ompl simplify(): shortcut/better-goal rounds
MAX_REDUCE_ROUNDS = 5  # ompl simplify(): extra reduceVertices rounds


@dataclass
class SimplifyStats:
    """What the guarded simplifier did."""

    primitives: int = 0
    reverted: int = 0
    timed_out: bool = False      # simplify_max stopped at its time limit


class _RecordingValidator(ob.MotionValidator):
    """OMPL checkMotion answered by a MotionChecker; the motions it accepts go into `ok`."""

    def __init__(self, si: ob.SpaceInformation, conf, checker: MotionChecker, ok: set):
        super().__init__(si)
        self.conf, self.checker, self.ok = conf, checker, ok

    def checkMotion(self, s1, s2, *last):
        if last:
            raise PlannerError("the guarded simplifier does not answer checkMotion with a last valid state")
        a, b = self.conf(s1), self.conf(s2)
        key = (a.tobytes(), b.tobytes())
        if key in self.ok:
            return True
        if not self.checker.check_motion(a, b):
            return False
        self.ok.add(key)
        return True


class GuardedSimplifier:
    """OMPL PathSimplifier primitives, each undone if the path stops passing the motion checks."""

    def __init__(self, ps: og.PathSimplifier, osp: OmplSpace, checker: MotionChecker):
        self.ps = ps
        self.osp = osp
        self.checker = checker
        self._ok: set[tuple[bytes, bytes]] = set()
        self.stats = SimplifyStats()

    def rows(self, path: og.PathGeometric) -> list[np.ndarray]:
        """The conf rows of a path."""
        return [self.osp.conf(path.getState(i)) for i in range(path.getStateCount())]

    def trust(self, path: og.PathGeometric) -> None:
        """Take every motion of a path as checked (the planner's own path, checked as it was built)."""
        rows = self.rows(path)
        self._ok.update((a.tobytes(), b.tobytes()) for a, b in zip(rows, rows[1:]))

    def valid(self, path: og.PathGeometric) -> bool:
        """Every motion of the path passes the planner's checks (known-good motions are cached)."""
        rows = self.rows(path)
        for a, b in zip(rows, rows[1:]):
            key = (a.tobytes(), b.tobytes())
            if key in self._ok:
                continue
            if not self.checker.check_motion(a, b):
                return False
            self._ok.add(key)
        return True

    def guarded(self, step, path: og.PathGeometric) -> bool:
        """Run step(path); undo it if the path became invalid.  Returns step's result (False if undone)."""
        before = og.PathGeometric(path)
        result = step(path)
        self.stats.primitives += 1
        if self.valid(path):
            return bool(result)
        path.assign(before)
        self.stats.reverted += 1
        return False

    def bspline(self, path: og.PathGeometric, steps: int = BSPLINE_STEPS) -> None:
        """Kautham mode 1: smoothBSpline(path, 5)."""
        self.guarded(lambda p: self.ps.smoothBSpline(p, steps), path)

    def simplify_max(self, path: og.PathGeometric, time_limit: float | None = None) -> None:
        """Kautham mode 2: SimpleSetup::simplifySolution() = PathSimplifier::simplifyMax, guarded; with a
        time limit it stops between two steps once that much time has passed (OMPL's has none)."""
        if path.getStateCount() < 3:
            return
        ps = self.ps
        forever = ob.plannerNonTerminatingCondition()
        deadline = math.inf if time_limit is None else time.perf_counter() + time_limit

        def more() -> bool:
            if time.perf_counter() < deadline:
                return True
            self.stats.timed_out = True
            return False

        try_more = True
        while try_more and more():
            for _ in range(MAX_METRIC_ROUNDS + 1):
                shortcut = self.guarded(ps.partialShortcutPath, path)
                better_goal = more() and self.guarded(lambda p: ps.findBetterGoal(p, forever), path)
                if not (shortcut or better_goal) or not more():
                    break
            if not more():
                break
            self.guarded(lambda p: ps.smoothBSpline(p, 3, p.length() / 100.0), path)
            try_more = more() and self.guarded(ps.reduceVertices, path)
            if more():
                self.guarded(ps.collapseCloseVertices, path)
            rounds = 0
            while try_more and rounds < MAX_REDUCE_ROUNDS and more():
                rounds += 1
                try_more = self.guarded(ps.reduceVertices, path)


def simplify_path(mode: str, ps: og.PathSimplifier, path: og.PathGeometric, osp: OmplSpace,
                  checker: MotionChecker, *, checked: bool = True, time_limit: float | None = None) -> SimplifyStats:
    """Apply Kautham's simplification mode ('none' | 'bspline' | 'simplify') to path in place.

    checked: the planner already checked every motion of `path` with `checker`, so the guard does not
    check them again (were one invalid, the guard could only refuse every primitive, never repair it;
    kauthpy.planning.plan re-validates the final path independently).
    """
    g = GuardedSimplifier(ps, osp, checker)
    if checked:
        g.trust(path)
    step = {"bspline": g.bspline, "simplify": lambda p: g.simplify_max(p, time_limit)}.get(mode)
    if step is None:
        return g.stats
    si = osp.si
    old = si.getMotionValidator()
    si.setMotionValidator(_RecordingValidator(si, osp.conf, checker, g._ok))
    try:
        step(path)
    finally:
        si.setMotionValidator(old)        # also breaks the validator -> space cycle the GC cannot see
    return g.stats
