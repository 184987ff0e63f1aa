"""The KPIECE projection: up to three free coordinates of the first robot that moves.

Kautham projects on robot 0's "drawprojection" (its R3 position, or all its joints).  kauthpy
keeps the idea but uses at most three coordinates whose bounds are wider than a locked slot
(0.001), position axes before joints, so KPIECE's grid stays low-dimensional.  On a reduced space
(native.py) they are its first three coordinates, which are the same axes in the same units.
"""

from __future__ import annotations

import numpy as np
from ompl import base as ob

from kauthpy.motion.space import Layout, OmplSpace, _capsule

PROJECTION_DIMENSION_SPLITS = 20  # ompl magic: cells per projected axis by default
LOCKED_WIDTH = 0.001 + 1e-9


def free_coordinates(layout: Layout, limit: int = 3) -> np.ndarray:
    """Conf-row indices of the first `limit` unlocked position/joint coordinates, robot by robot."""
    out: list[int] = []
    for r in range(len(layout.robots)):
        cand = [leaf.idx for leaf in layout.leaves if leaf.robot == r and leaf.kind == "R3"]
        cand += [leaf.idx for leaf in layout.leaves if leaf.robot == r and leaf.kind == "Rn"]
        for idx in cand:
            for i in idx:
                if layout.hi[i] - layout.lo[i] > LOCKED_WIDTH:
                    out.append(int(i))
        if out:
            break
    if not out:  # nothing unlocked: fall back to the first linear coordinate
        out = [int(layout.lin_idx[0])] if len(layout.lin_idx) else [0]
    return np.array(out[:limit], dtype=np.intp)


class CoordinateProjection(ob.ProjectionEvaluator):
    """Orthogonal projection on a few numbers of a state's serialized row, cell size = width / 20 unless given."""

    def __init__(self, space: ob.StateSpace, row_length: int, coords: np.ndarray, widths,
                 cell_size: float | None = None):
        super().__init__(space)
        self.coords = np.asarray(coords, dtype=np.intp)
        self._buf = np.zeros(row_length)
        self._cap = _capsule(self._buf)
        self._ser = space.serialize
        self.default_cells = [float(w) / PROJECTION_DIMENSION_SPLITS for w in widths]
        self.inferCellSizes()  # sizes the cell vector (ompl has no vector setter in the bindings)
        cells = self.default_cells if cell_size is None or cell_size <= 0 else [float(cell_size)] * len(self.coords)
        for k, c in enumerate(cells):
            self.setCellSizes(k, c)

    def getDimension(self):
        return len(self.coords)

    def project(self, state, projection):
        self._ser(self._cap, state)
        projection[:] = self._buf[self.coords]


def full_projection(osp: OmplSpace, cell_size: float | None = None) -> CoordinateProjection:
    """The projection on the full SE3 x R^n space: its free_coordinates, cells of their bounds / 20."""
    lay = osp.layout
    coords = free_coordinates(lay)
    return CoordinateProjection(osp.space, lay.dim, coords, lay.hi[coords] - lay.lo[coords], cell_size)
