"""Brute-force nearest neighbours in the OMPL metric, vectorized with numpy over a growing row store."""

from __future__ import annotations

import math

import numpy as np

from kauthpy.motion.space import MAX_QUATERNION_NORM_ERROR, Layout


class RowStore:
    """Conf rows of a tree or roadmap, with neighbour queries in Kautham's SE3 x R^n metric.

    The metric is a sum of per-group Euclidean norms (each robot's position x rho_t, each robot's
    weighted joints) and quaternion arcs (x rho_r).  Each group is kept as its own contiguous,
    pre-weighted array, so a query costs a few numpy calls per group.  A quaternion group whose
    rows all share one orientation (the R2 "cube" problems) is skipped for queries with that
    orientation.  Removed rows keep their index and are never returned.
    """

    def __init__(self, layout: Layout, capacity: int = 1024):
        self.layout = layout
        self.n = 0
        self.n_alive = 0
        self._cap = capacity
        self.X = np.empty((capacity, layout.dim))
        self.alive = np.zeros(capacity, dtype=bool)
        # linear groups: (conf indices, weights as a Python list, outer scale)
        self._lin = []
        for idx, rt in zip(layout.pos_idx, layout.rho_t):
            if rt >= np.finfo(float).eps:
                self._lin.append((idx, np.ones(3), float(rt)))
        for leaf in layout.leaves:
            if leaf.kind == "Rn":
                self._lin.append((leaf.idx, leaf.weights, 1.0))
        self._quat = [(idx, float(rr)) for idx, rr in zip(layout.quat_idx, layout.rho_r)
                      if rr >= np.finfo(float).eps]
        self.L = [np.empty((capacity, len(idx))) for idx, _, _ in self._lin]
        self.N2 = [np.empty(capacity) for _ in self._lin]  # squared norms, for the fast nearest()
        # the fast nearest(): -2 x (exact: a power of two) of the single linear group, and how to
        # read that group and the quaternion groups off a query row without numpy fancy indexing
        self.M2 = np.empty((capacity, len(self._lin[0][0]))) if len(self._lin) == 1 else None
        self._fast = None
        if len(self._lin) == 1:
            idx, w, _ = self._lin[0]
            contiguous = len(idx) and np.array_equal(idx, np.arange(idx[0], idx[0] + len(idx)))
            self._fast = (slice(int(idx[0]), int(idx[0]) + len(idx)) if contiguous else idx,
                          None if np.all(w == 1.0) else w)
        self._quat_py = [idx.tolist() for idx, _ in self._quat]
        self.Q = [np.empty((capacity, 4)) for _ in self._quat]
        self._qconst: list[list[float] | None] = [None] * len(self._quat)  # shared orientation, if any
        self._qmixed = [False] * len(self._quat)

    def __len__(self) -> int:
        return self.n_alive

    def _grow(self) -> None:
        cap = self._cap * 2

        def bigger(a):
            new = np.zeros((cap,) + a.shape[1:], dtype=a.dtype)
            new[: self.n] = a[: self.n]
            return new

        self.X = bigger(self.X)
        self.alive = bigger(self.alive)
        if self.M2 is not None:
            self.M2 = bigger(self.M2)
        self.L = [bigger(a) for a in self.L]
        self.N2 = [bigger(a) for a in self.N2]
        self.Q = [bigger(a) for a in self.Q]
        self._cap = cap

    def add(self, q: np.ndarray) -> int:
        """Store a conf row; return its index."""
        if self.n == self._cap:
            self._grow()
        i = self.n
        self.X[i] = q
        for arr, n2, (idx, w, _) in zip(self.L, self.N2, self._lin):
            v = q[idx] * w
            arr[i] = v
            n2[i] = v @ v
        if self.M2 is not None:
            self.M2[i] = self.L[0][i] * -2.0
        for k, (arr, (idx, _)) in enumerate(zip(self.Q, self._quat)):
            v = q[idx]
            arr[i] = v
            if not self._qmixed[k]:
                vl = v.tolist()
                if self._qconst[k] is None:
                    self._qconst[k] = vl
                elif vl != self._qconst[k]:
                    self._qmixed[k] = True
        self.alive[i] = True
        self.n += 1
        self.n_alive += 1
        return i

    def remove(self, idx) -> None:
        """Forget rows (they keep their index but are never returned again)."""
        idx = np.atleast_1d(np.asarray(idx, dtype=np.intp))
        self.n_alive -= int(self.alive[idx].sum())
        self.alive[idx] = False
        for n2 in self.N2:
            n2[idx] = math.inf  # the fast nearest() then never picks them

    def distances(self, q: np.ndarray) -> np.ndarray:
        """OMPL distance from q to every stored row (inf for removed rows)."""
        n = self.n
        out = None
        for arr, (idx, w, scale) in zip(self.L, self._lin):
            D = arr[:n] - q[idx] * w
            d = np.sqrt(np.einsum("ij,ij->i", D, D))
            if scale != 1.0:
                d *= scale
            out = d if out is None else out + d
        for k, (arr, (idx, rr)) in enumerate(zip(self.Q, self._quat)):
            v = q[idx]
            if not self._qmixed[k] and v.tolist() == self._qconst[k]:
                continue  # every stored orientation equals the query's: arcs are all 0
            dots = np.abs(arr[:n] @ v)
            ang = np.arccos(np.minimum(dots, 1.0))
            ang[dots > 1.0 - MAX_QUATERNION_NORM_ERROR] = 0.0
            ang *= rr
            out = ang if out is None else out + ang
        if out is None:
            out = np.zeros(n)
        if self.n_alive != n:
            out[~self.alive[:n]] = math.inf
        return out

    def _single_group(self, q: np.ndarray) -> bool:
        """True when the metric reduces to one weighted Euclidean norm for this query."""
        if len(self._lin) != 1:
            return False
        if self._quat:
            ql = q.tolist()
            for k, idx in enumerate(self._quat_py):
                if self._qmixed[k] or [ql[i] for i in idx] != self._qconst[k]:
                    return False
        return True

    def nearest(self, q: np.ndarray) -> tuple[int, float]:
        """(index, distance) of the nearest stored row."""
        n = self.n
        if n > 64 and self._single_group(q):
            # argmin |x - v|^2 = argmin (|x|^2 - 2 x.v): one matrix-vector product (-2 x stored)
            sel, w = self._fast
            v = q[sel] if w is None else q[sel] * w
            t = self.M2[:n] @ v
            t += self.N2[0][:n]  # removed rows hold +inf here
            i = int(t.argmin())
            return i, self.layout.distance(self.X[i], q)
        d = self.distances(q)
        i = int(d.argmin())
        return i, float(d[i])

    def nearest_k(self, q: np.ndarray, k: int, d: np.ndarray | None = None) -> np.ndarray:
        """Indices of the k nearest rows, nearest first."""
        d = self.distances(q) if d is None else d
        k = min(k, self.n_alive)
        if k <= 0:
            return np.zeros(0, dtype=np.intp)
        part = np.argpartition(d, k - 1)[:k] if k < len(d) else np.arange(len(d))
        part = part[np.isfinite(d[part])]
        return part[np.argsort(d[part], kind="stable")]

    def within(self, q: np.ndarray, r: float, d: np.ndarray | None = None) -> np.ndarray:
        """Indices of rows closer than or at r, nearest first."""
        d = self.distances(q) if d is None else d
        idx = np.flatnonzero(d <= r)
        return idx[np.argsort(d[idx], kind="stable")]

    def row(self, i: int) -> np.ndarray:
        """The stored conf row i (a view)."""
        return self.X[i]
