"""Compiled collision verdicts for the planners' hot path (the C extension `_fastcheck`).

The checker holds what a pybullet world checks, on exact geometry: every robot link and every held
(attached) obstacle as its exact convex pieces (`HullCache.pieces(exact=True)`), every other collision
obstacle as its triangles (a piece wholly inside a closed obstacle mesh touches no triangle, as in
Kautham's FCL mesh-mesh test), and the link pairs Kautham checks.  For a Conf row it runs the
robots' forward kinematics and GJK on every pair its bounding volumes cannot rule out, in one C
call, and answers 1 (every pair farther apart than touch + eps), 0 (a pair closer than touch - eps,
or overlapping deeper than eps) or -1 (undecided: a pair within eps of touching and none colliding
for sure; eps from `band`).  The world asks pybullet only about the undecided rows, so its verdicts
stay pybullet's wherever the two could differ.  Built when the package is installed with a C
compiler; without one `available()` is False and the world runs on pybullet alone.
"""

from __future__ import annotations

from typing import NamedTuple, Sequence

import numpy as np

from ..model.robot import RobotModel
from ..model.se3 import pose_to_matrix

try:
    from . import _fastcheck
except ImportError:              # installed without a C compiler
    _fastcheck = None

# How close to touching (metres, per metre of the scene's extent) a pair is left to pybullet: Bullet's
# GJK and EPA stop at relative tolerances, so near contact its verdict and an exact one can differ.
# Measured (benchmarks/fastcheck_agreement.py): 1e-5 left UR5 rows that truly overlap by 1.2e-5 to a
# pybullet that calls them free; the Table_Rooms scene (coordinates to 151) had overlaps of 0.007
# pybullet calls free.  At 1e-4 per metre every decided row of the corpus agrees with pybullet.
EPS = 1e-4


def band(triangles: np.ndarray, reach: float = 0.0) -> float:
    """The undecided band of a scene: EPS per metre of its extent (at least one metre)."""
    t = np.asarray(triangles, float)
    extent = float(np.abs(t).max()) if t.size else 0.0
    return EPS * max(1.0, extent, float(reach))


def available() -> bool:
    """True when the compiled checker was built at install time."""
    return _fastcheck is not None


def _twelve(m: np.ndarray) -> np.ndarray:
    """A 4x4 transform as 12 numbers: the rotation row by row, then the translation."""
    return np.concatenate([m[:3, :3].reshape(-1), m[:3, 3]]).astype(np.float64)


def _adjacency(nv: int, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The vertex graph of a hull's triangles in compressed rows: (start[nv + 1], neighbours)."""
    f = np.asarray(faces, dtype=np.int64).reshape(-1, 3)
    e = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
    e = np.unique(np.concatenate([e, e[:, ::-1]]), axis=0) if len(e) else np.zeros((0, 2), np.int64)
    start = np.zeros(nv + 1, dtype=np.int32)
    np.add.at(start, e[:, 0] + 1, 1)
    return np.cumsum(start).astype(np.int32), e[:, 1].astype(np.int32)


def self_pairs(model: RobotModel, rigid=()) -> list[tuple[int, int]]:
    """The link pairs (a < b) of one robot that are checked: not consecutive (Kautham), not parent
    and child (pybullet), not joined rigidly (`rigid`: pairs decided once when the world was built)."""
    links = model.links
    skip = set(rigid)
    return [(a, b) for b in range(1, len(links)) for a in range(b - 1)
            if links[b].parent != a and (a, b) not in skip]


class Held(NamedTuple):
    """An obstacle a robot link holds: the link, the link -> obstacle transform, its prepared pieces."""

    link: int
    relative: np.ndarray
    pieces: list


class RobotSpec(NamedTuple):
    """What the compiled checker needs of one robot: its model, home pose (7 numbers), the prepared
    pieces of each link (`prepare`), its checked self link pairs and the obstacles it holds."""

    model: RobotModel
    home: np.ndarray
    pieces: list
    pairs: list
    held: list = []


def prepare(pieces) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """Convex pieces [(V, F)] as the checker takes them: (vertices, adjacency start, neighbours)."""
    out = []
    for v, f in pieces:
        v = np.ascontiguousarray(v, dtype=np.float64).reshape(-1, 3)
        if len(v):
            out.append((v, *_adjacency(len(v), f)))
    return out


class CompiledChecker:
    """Verdicts of Conf rows by the compiled checker (see the module docstring).

    robots: a RobotSpec per robot; triangles: (t, 3, 3) triangles of the obstacles not held, in the
    world frame; touch as the world's; eps: the undecided band in metres (None: `band` of the scene).
    A held obstacle is tested against every robot link but the one holding it, against the other
    held obstacles and against the triangles (the world's rules for an attached obstacle).
    """

    def __init__(self, robots: Sequence[RobotSpec], triangles: np.ndarray, touch: float = 0.0,
                 eps: float | None = None):
        if _fastcheck is None:
            raise RuntimeError("kauthpy was installed without its compiled collision checker")
        reach = max((float(np.abs(np.asarray(r.home[:3], float)).max()) for r in robots), default=0.0)
        self.eps = band(triangles, reach) if eps is None else float(eps)
        c = self._c = _fastcheck.Checker(touch=float(touch), eps=self.eps)
        pieces_of: list[dict[int, list[int]]] = []       # per robot: link -> piece indices
        held_of: list[list[tuple[int, list[int]]]] = []   # per robot: (holding link, piece indices)
        for spec in robots:
            links = spec.model.links
            kinds = [-1] + [0 if l.joint_type == "fixed" else 1 if l.rotational else 2 for l in links[1:]]
            origins = [_twelve(l.origin) if k else np.zeros(12) for k, l in enumerate(links)]
            parents = [l.parent for l in links]
            for h in spec.held:
                kinds.append(3)
                origins.append(_twelve(np.asarray(h.relative, float)))
                parents.append(h.link)
            axes = np.zeros((len(kinds), 3))
            for k, l in enumerate(links[1:], 1):
                axes[k] = np.asarray(l.axis, float)
            r = c.add_robot(_twelve(pose_to_matrix(np.asarray(spec.home, float))), np.array(parents, np.int32),
                            np.array(kinds, np.int32), np.ascontiguousarray(np.stack(origins)), axes)
            mine = {k: [c.add_piece(r, k, *piece) for piece in got] for k, got in enumerate(spec.pieces) if got}
            held = [(h.link, [c.add_piece(r, len(links) + j, *piece) for piece in h.pieces])
                    for j, h in enumerate(spec.held)]
            pieces_of.append(mine)
            held_of.append(held)
        pairs: list[tuple[int, int]] = []
        for spec, mine, held in zip(robots, pieces_of, held_of):
            for a, b in spec.pairs:
                pairs += [(i, j) for i in mine.get(a, ()) for j in mine.get(b, ())]
            for n, (link, got) in enumerate(held):
                others = [j for k, js in mine.items() if k != link for j in js]
                others += [j for _, js in held[n + 1:] for j in js]
                pairs += [(i, j) for i in got for j in others]
        everything = [[i for got in mine.values() for i in got] + [i for _, got in held for i in got]
                      for mine, held in zip(pieces_of, held_of)]
        for r, ours in enumerate(everything):
            for theirs in everything[r + 1:]:
                pairs += [(i, j) for i in ours for j in theirs]
        c.set_pairs(np.array(pairs, np.int32).reshape(-1))
        self.set_triangles(triangles)
        # verdict(row): 1 free, 0 colliding, -1 undecided for a Conf row (a list of floats); the hot
        # path, so the C method itself, without a Python frame around it
        self.verdict = c.verdict

    def set_triangles(self, triangles: np.ndarray) -> None:
        """Replace the obstacles' triangles ((t, 3, 3), world frame)."""
        self._c.set_triangles(np.ascontiguousarray(np.asarray(triangles, float).reshape(-1, 9)))

    def set_layout(self, robot: int, se3: bool, start: int) -> None:
        """Where robot's numbers start in a Conf row, and whether its base pose is among them."""
        self._c.set_layout(int(robot), int(bool(se3)), int(start))

    def verdicts(self, rows: np.ndarray, first_only: bool = False) -> bytes:
        """Codes of an (m, d) float array of Conf rows: 0 colliding, 1 free, 2 undecided; with
        first_only they stop after the first colliding row."""
        rows = np.ascontiguousarray(rows, dtype=np.float64)
        return self._c.verdicts(rows, rows.shape[1], bool(first_only))

    def between(self, a: list, b: list, ts: np.ndarray, cols: np.ndarray, lo: np.ndarray, hi: np.ndarray,
                quats: np.ndarray, qeps: float) -> bytes:
        """Codes of the rows of the edge a -> b at the fractions ts, as the motion checker
        interpolates them (linear, quaternions of quats (int32, 4 a row) slerped): 3 out of bounds (a
        column of cols past [lo, hi] by more than DBL_EPSILON or not finite, a quaternion's norm
        off 1 by qeps), else as `verdicts`; they stop after the first 0 or 3."""
        return self._c.between(a, b, ts, cols, lo, hi, quats, float(qeps))

    def row_between(self, a: list, b: list, t: float, quats: np.ndarray, qeps: float) -> list:
        """The row of the edge a -> b at fraction t, as `between` computes it."""
        return self._c.row_between(a, b, float(t), quats, float(qeps))

    def link_frames(self, row: list, robot: int = 0) -> list[np.ndarray]:
        """The 4x4 world frame of every link of a robot at a Conf row, as the checker computes it."""
        out = []
        for m in self._c.link_frames(row, int(robot)):
            t = np.eye(4)
            t[:3, :3] = np.reshape(m[:9], (3, 3))
            t[:3, 3] = m[9:]
            out.append(t)
        return out

    def stats(self) -> dict:
        """Counters: calls, GJK runs, undecided rows, pieces, pairs, triangles."""
        return self._c.stats()


__all__ = ["EPS", "CompiledChecker", "Held", "RobotSpec", "available", "band", "prepare", "self_pairs"]
