"""Independent re-validation of a path: every conf and every edge, with numpy only (no OMPL).

Each edge is re-sampled with kauthpy's numpy copy of OMPL's interpolation at the planner's own
longest valid segment, counted per leaf subspace as OMPL does (refine > 1 samples finer), and
every sample is checked for finiteness, bounds and is_valid.  Only the numbers are shared with the
planner (the metric and interpolation are a separate numpy implementation, tested against OMPL).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from kauthpy.errors import PlannerError
from kauthpy.motion.problem import MotionProblem
from kauthpy.motion.space import EdgeResolution, Layout, edge_resolution


@dataclass(frozen=True)
class PathFailure:
    """One invalid sample: edge/conf index, fraction t along edge index -> index+1, reason."""

    index: int
    t: float
    reason: str  # "shape" | "nonfinite" | "bounds" | "collision"


def _leaf_lengths(layout: Layout, resolution) -> tuple[np.ndarray, float]:
    """(per-leaf lengths, whole-space length) from an EdgeResolution, its dict, a float or None.

    A float is a step for every leaf subspace (world units / radians / OMPL SO3 arc).
    """
    if resolution is None:
        resolution = edge_resolution(layout, mode="default")
    if isinstance(resolution, (int, float)):
        step = float(resolution)
        if not step > 0:
            raise PlannerError(f"validation step must be positive, got {resolution!r}")
        return np.full(len(layout.leaves), step), step
    if isinstance(resolution, EdgeResolution):
        leaves = dict(resolution.leaf_lengths)
        total = resolution.length
    elif isinstance(resolution, Mapping):
        leaves = dict(resolution["leaf_lengths"])
        total = float(resolution["length"])
    else:
        raise PlannerError(f"cannot read a resolution from {type(resolution).__name__}")
    try:
        lengths = np.array([float(leaves[leaf.name]) for leaf in layout.leaves])
    except KeyError as e:
        raise PlannerError(f"resolution has no length for leaf subspace {e.args[0]!r}") from None
    return lengths, total


def edge_segments(layout: Layout, P: np.ndarray, lengths: np.ndarray, refine: int = 1) -> list[int]:
    """Per edge of the rows P, the segments its interior is checked in (0 when an end is not finite or
    out of bounds: that end fails already, and its distance may be 1e308)."""
    inside = np.isfinite(P).all(axis=1) & layout.in_bounds(P)
    steps = lengths.tolist()
    return [layout.segment_count(P[i], P[i + 1], steps) * refine if inside[i] and inside[i + 1] else 0
            for i in range(len(P) - 1)]


def validate_path(problem: MotionProblem, path, resolution=None, *, refine: int = 1) -> list[PathFailure]:
    """Failures of a path of conf rows (empty list = valid).

    resolution: the planner's EdgeResolution (or MotionResult.edge_resolution dict), a float step
    in the OMPL metric, or None for kauthpy's default.  refine > 1 checks that many times finer.
    """
    layout = Layout(problem.robots)
    P = np.asarray(path, dtype=float)
    if P.ndim != 2 or P.shape[1] != layout.dim:
        return [PathFailure(-1, 0.0, "shape")]
    lengths, total = _leaf_lengths(layout, resolution)
    refine = max(1, int(refine))
    failures: list[PathFailure] = []

    def check(rows: np.ndarray, where: list[tuple[int, float]]) -> None:
        finite = np.isfinite(rows).all(axis=1)
        inb = layout.in_bounds(rows) & finite
        if problem.is_valid_batch is not None and inb.any():
            ok = np.zeros(len(rows), dtype=bool)
            ok[inb] = np.asarray(problem.is_valid_batch(rows[inb]), dtype=bool)
        else:
            ok = np.array([bool(problem.is_valid(r)) if b else False for r, b in zip(rows, inb)], dtype=bool)
        for k in np.flatnonzero(~ok):
            reason = "nonfinite" if not finite[k] else "bounds" if not inb[k] else "collision"
            failures.append(PathFailure(where[k][0], where[k][1], reason))

    check(P, [(i, 0.0) for i in range(len(P))])
    for i, n in enumerate(edge_segments(layout, P, lengths, refine)):
        if n < 2:
            continue
        ts = np.arange(1, n) / n
        check(layout.interpolate(P[i], P[i + 1], ts), [(i, float(t)) for t in ts])
    failures.sort(key=lambda f: (f.index, f.t))
    return failures
