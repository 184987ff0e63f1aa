"""Exact configuration-space obstacles of a robot that only translates (Lozano-Pérez's C-obstacles).

When the only numbers of a Conf row that vary are one robot's base position, every link keeps its
orientation and moves by the same translation d.  A convex piece P of a link then touches an
obstacle triangle T exactly when d lies in the convex polytope T ⊕ (−P) (closed: touching counts,
as in the collision world's `distance <= 0`), and touches a convex piece Q of a robot that stays put
exactly when d lies in Q ⊕ (−P).  Over a box of reduced coordinates z, with d = M z affine, each
polytope becomes a set of half-spaces in z; a uniform grid over the box marks the cells no polytope
reaches (free), the cells wholly inside one (blocked) and, for the others, the few polytopes to
test.  A state within `band` of a polytope's boundary is left to the collision world (`free` gives
None), so every answer the table gives is the exact geometry's, the collision world's triangles and
exact hulls being the same geometry.
"""

from __future__ import annotations

import itertools
import math

import numpy as np

from ..lazy import spatial

EPS = 1e-5            # states this close to a C-obstacle's boundary go to the collision world: in
                      # model units for a scene within 1 of the origin, relative beyond (see band)
MAX_PAIRS = 5_000     # more piece-triangle pairs than this: no table (qhull alone would take ~0.3 s)
CELLS = {1: 4096, 2: 256, 3: 40}   # grid cells per reduced dimension
FLAT = 1e-12          # a half-space whose normal is this orthogonal to the motion is constant
GRID_WORK = 3e7       # cell-row tests a table may take to build (s-passage 1.2e6: 70 ms; Table_Rooms 1.7e7: 0.18 s)


def band(*point_sets: np.ndarray) -> float:
    """The boundary band of a scene: EPS, times the largest coordinate of its points when above 1
    (a scene drawn in centimetres gets the same relative band as one in metres)."""
    scale = max((float(np.abs(p).max()) for p in point_sets if np.size(p)), default=1.0)
    return EPS * max(1.0, scale)


def minkowski_halfspaces(fixed: np.ndarray, moving: np.ndarray) -> np.ndarray | None:
    """Half-spaces (rows n, c with n·d + c <= 0, |n| = 1) of fixed ⊕ (−moving): the translations d
    by which the point set `moving` touches the convex hull of `fixed`; None if it is flat."""
    pts = (fixed[:, None, :] - moving[None, :, :]).reshape(-1, 3)
    try:
        return spatial.ConvexHull(pts).equations
    except (spatial.QhullError, ValueError):
        return None


class SliceTable:
    """Collision verdicts of the Conf rows a + M z over a box of z: free(z) is True, False or None.

    polytopes: per C-obstacle its half-spaces in z, an (r, k + 1) array of rows (a, c) meaning
    a·z + c <= 0, and its z bounding box (lo, hi), conservative."""

    def __init__(self, polytopes: list[tuple[np.ndarray, np.ndarray, np.ndarray]], lo, hi, eps: float = EPS):
        self.eps = eps = float(eps)
        self.lo = np.asarray(lo, float)
        self.hi = np.asarray(hi, float)
        k = self.k = len(self.lo)
        if k not in CELLS:
            raise ValueError(f"a slice table covers 1 to 3 reduced dimensions, not {k}")
        n = self.n = CELLS[k]
        span = np.where(self.hi > self.lo, self.hi - self.lo, 1.0)
        self.size = span / n
        self.polytopes = len(polytopes)
        state = np.zeros(n ** k, np.int8)            # 0 free, 1 blocked, 2 some polytopes to test
        lists: dict[int, list[int]] = {}
        strides = n ** np.arange(k - 1, -1, -1)
        for p, (rows, plo, phi) in enumerate(polytopes):
            span = _cells_of(plo, phi, self.lo, self.hi, n)
            if span is None:
                continue
            axes = [np.arange(f, l + 1) for f, l in zip(*span)]
            idx = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, k)
            centre = self.lo + (idx + 0.5) * self.size
            a, c = rows[:, :k], rows[:, k]
            mid = centre @ a.T + c                               # (cells, rows)
            reach = np.abs(a) @ (0.5 * self.size)
            inside = (mid + reach < -eps).all(axis=1)
            outside = (mid - reach > eps).any(axis=1)
            flat = idx @ strides
            state[flat[inside]] = 1
            for cell in flat[~inside & ~outside].tolist():
                lists.setdefault(cell, []).append(p)
        self._rows = [tuple(tuple(r) for r in rows.tolist()) for rows, _, _ in polytopes]
        cells: list = [True] * (n ** k)
        for cell, ps in lists.items():
            if state[cell] == 0:
                cells[cell] = tuple(self._rows[p] for p in ps)
        for cell in np.flatnonzero(state == 1).tolist():
            cells[cell] = False
        self.cells = cells
        self.blocked = int((state == 1).sum())
        self.mixed = sum(1 for c in cells if c.__class__ is tuple)
        self._on: dict[tuple, object] = {}
        self.free = self.on(tuple((0.0, i, 1.0) for i in range(k)))

    def on(self, terms: tuple[tuple[float, int, float], ...]):
        """The verdict function on other coordinates w: the table's coordinate i is b + g * w[j]
        for terms[i] = (b, j, g) (free itself is on the table's own coordinates)."""
        f = self._on.get(terms)
        if f is None:
            f = self._on[terms] = self._query(terms)
        return f

    def _query(self, terms):
        """The verdict function for this table's dimension (plain Python: it is the hot path)."""
        cells, n, eps = self.cells, self.n, self.eps
        (b0, j0, g0), *more = terms
        lo0 = float(self.lo[0])
        s0 = 1.0 / float(self.size[0])

        def decide(c, value) -> bool | None:
            band = False
            for rows in c:
                m = -math.inf
                for r in rows:
                    v = value(r)
                    if v > m:
                        m = v
                        if m > eps:
                            break
                if m < -eps:
                    return False
                if m <= eps:
                    band = True
            return None if band else True

        if self.k == 1:
            def free(zl) -> bool | None:
                x = b0 + g0 * zl[j0]
                i = int((x - lo0) * s0)
                if i < 0 or i >= n or x < lo0:
                    return None
                c = cells[i]
                if c is True or c is False:
                    return c
                return decide(c, lambda r: r[0] * x + r[1])
        elif self.k == 2:
            lo1, s1 = float(self.lo[1]), 1.0 / float(self.size[1])
            (b1, j1, g1), = more

            def free(zl) -> bool | None:
                x, y = b0 + g0 * zl[j0], b1 + g1 * zl[j1]
                i, j = int((x - lo0) * s0), int((y - lo1) * s1)
                if i < 0 or i >= n or j < 0 or j >= n or x < lo0 or y < lo1:
                    return None
                c = cells[i * n + j]
                if c is True or c is False:
                    return c
                return decide(c, lambda r: r[0] * x + r[1] * y + r[2])
        else:
            lo1, s1 = float(self.lo[1]), 1.0 / float(self.size[1])
            lo2, s2 = float(self.lo[2]), 1.0 / float(self.size[2])
            (b1, j1, g1), (b2, j2, g2) = more

            def free(zl) -> bool | None:
                x, y, w = b0 + g0 * zl[j0], b1 + g1 * zl[j1], b2 + g2 * zl[j2]
                i, j, h = int((x - lo0) * s0), int((y - lo1) * s1), int((w - lo2) * s2)
                if (i < 0 or i >= n or j < 0 or j >= n or h < 0 or h >= n
                        or x < lo0 or y < lo1 or w < lo2):
                    return None
                c = cells[(i * n + j) * n + h]
                if c is True or c is False:
                    return c
                return decide(c, lambda r: r[0] * x + r[1] * y + r[2] * w + r[3])
        return free


def build_table(polytopes, lo, hi, eps: float = EPS) -> SliceTable | None:
    """SliceTable(polytopes, lo, hi, eps), or None when laying them on the grid would take more than
    GRID_WORK cell-row tests (many large C-obstacles: pybullet is then the better checker)."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    work = 0.0
    for rows, plo, phi in polytopes:
        span = _cells_of(plo, phi, lo, hi, CELLS[len(lo)])
        if span is not None:
            work += float(np.prod(span[1] - span[0] + 1)) * len(rows)
    return SliceTable(polytopes, lo, hi, eps) if work <= GRID_WORK else None


def _cells_of(plo, phi, lo, hi, n: int) -> tuple[np.ndarray, np.ndarray] | None:
    """(first, last) index per axis of the cells of an n-per-axis grid over [lo, hi] that a box meets."""
    if (phi < lo).any() or (plo > hi).any():
        return None
    size = np.where(hi > lo, hi - lo, 1.0) / n
    first = np.clip(np.floor((plo - lo) / size), 0, n - 1).astype(int)
    last = np.clip(np.floor((phi - lo) / size), 0, n - 1).astype(int)
    return first, last


def slice_polytopes(moving: list[np.ndarray], triangles: np.ndarray, convex: list[np.ndarray],
                    M: np.ndarray, lo: np.ndarray, hi: np.ndarray, eps: float = EPS):
    """The C-obstacles, in reduced coordinates z over [lo, hi], of convex point sets `moving`
    (world coordinates at z = 0) translated by d = M z (M: 3 x k) among static `triangles` (m, 3, 3)
    and static convex point sets `convex`; None when some pair is degenerate or there are too many.
    """
    k = M.shape[1]
    if np.linalg.matrix_rank(M) < k:
        return None
    corners = np.array(list(itertools.product(*zip(lo, hi))), float)      # the box's corners
    d = corners @ M.T
    dlo, dhi = d.min(axis=0), d.max(axis=0)
    pinv = np.linalg.pinv(M)
    span = np.maximum(np.abs(lo), np.abs(hi))
    fixed_sets = [t for t in triangles] + list(convex)
    flo = np.array([f.min(axis=0) for f in fixed_sets]) if fixed_sets else np.zeros((0, 3))
    fhi = np.array([f.max(axis=0) for f in fixed_sets]) if fixed_sets else np.zeros((0, 3))
    pairs = []
    for piece in moving:
        swept_lo, swept_hi = piece.min(axis=0) + dlo, piece.max(axis=0) + dhi
        near = np.flatnonzero(((flo <= swept_hi + eps) & (fhi >= swept_lo - eps)).all(axis=1))
        pairs.extend((piece, fixed_sets[i]) for i in near.tolist())
    if len(pairs) > MAX_PAIRS:
        return None
    out = []
    for piece, fixed in pairs:
        eq = minkowski_halfspaces(fixed, piece)
        if eq is None:
            return None
        a = eq[:, :3] @ M                                   # rows in z: a·z + c <= 0
        c = eq[:, 3]
        constant = np.abs(a) @ span <= FLAT
        if (constant & (c > eps)).any():
            continue                                        # the slice never reaches this polytope
        keep = ~(constant & (c < -eps))
        rows = np.column_stack([a[keep], c[keep]])
        verts = (fixed[:, None, :] - piece[None, :, :]).reshape(-1, 3) @ pinv.T
        out.append((rows, verts.min(axis=0) - eps, verts.max(axis=0) + eps))
    return out


__all__ = ["EPS", "SliceTable", "band", "build_table", "minkowski_halfspaces", "slice_polytopes"]
