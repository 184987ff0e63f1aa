"""The planning space SE3 x R^n per robot: OMPL space, numpy metric, conversions, validity, resolution.

Everything numeric here reproduces OMPL 2.0.1 exactly (distance, interpolation, bounds test,
validSegmentCount, DiscreteMotionValidator), so that kauthpy's Python planners, OMPL's C++
planners and the independent validator (validate.py) agree on what an edge is.
"""

from __future__ import annotations

import ctypes
import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from ompl import base as ob

from kauthpy.errors import PlannerError
from kauthpy.motion.problem import MotionProblem, RobotLayout

DBL_EPS = float(np.finfo(float).eps)
MAX_QUATERNION_NORM_ERROR = 1e-9  # ompl SO3StateSpace
SO3_EXTENT = 0.5 * math.pi  # ompl SO3StateSpace::getMaximumExtent
KAUTHAM_FRACTION = 0.01  # Kautham's (and OMPL's) default longest-valid-segment fraction
KAUTHAM_SEGMENT_COUNT = 5  # Kautham's _validSegmentCount: checks per Range step

# kauthpy "default" resolution: Kautham's rule, the Range/5 rule for every planner with a Range,
# then a cap on the longest valid segment of each leaf subspace (a min, so never coarser than
# Kautham).  Kautham's 1% of the extent grows with the workspace and the joint ranges (0.13 m for
# the Tiago base box, 0.31 rad for a UR5), enough to tunnel through shelves and table tops; the
# caps keep every point of a ~1 m robot moving at most a few cm between two checks.  Units: world
# units for R3 (2 cm), OMPL's SO3 arc, i.e. half the rotation angle (0.025 ~ 2.9 degrees of
# rotation), and Euclidean radians/metres for a robot's joint vector (0.05).
DEFAULT_CAPS = {"R3": 0.02, "SO3": 0.025, "Rn": 0.05}
# Scenes not drawn in metres (Ele_hole and Table_Rooms span a few hundred units): the R3 cap grows
# to this share of the R3 leaf's extent when that is larger, so it stays a few hundred steps across
# the workspace (still 10x finer than Kautham's 1 %) instead of tens of thousands.
R3_CAP_FRACTION = 0.001


def default_cap(leaf: "Leaf") -> float:
    """kauthpy's cap on a leaf's longest valid segment (the "default" resolution)."""
    cap = DEFAULT_CAPS[leaf.kind]
    return max(cap, R3_CAP_FRACTION * leaf.extent) if leaf.kind == "R3" else cap

RESOLUTION_MODES = ("default", "kautham")
ARRAY_EDGE = 6  # edges of more segments are interpolated and bounds-checked as one numpy array


# ----------------------------------------------------------------------------------------------
# numpy layout: metric, interpolation, bounds


@dataclass(frozen=True)
class Leaf:
    """One leaf subspace of the OMPL compound (R3, SO3 or a robot's joint space)."""

    name: str
    kind: str  # "R3" | "SO3" | "Rn"
    robot: int
    idx: np.ndarray  # conf-row indices
    extent: float  # OMPL getMaximumExtent of the leaf
    weights: np.ndarray | None = None  # Rn only: Kautham's rescaled joint weights


class Layout:
    """Index tables of a conf row and the OMPL metric on it, all in numpy."""

    def __init__(self, robots: list[RobotLayout]):
        self.robots = robots
        pos, quat, rho_t, rho_r = [], [], [], []
        jidx, jw, jrob = [], [], []
        lo, hi = [], []
        leaves: list[Leaf] = []
        robot_extents = []
        off = 0
        for r, rob in enumerate(robots):
            ext_r = 0.0
            if rob.se3:
                p = np.arange(off, off + 3)
                q = np.arange(off + 3, off + 7)
                b = rob.se3_bounds
                if np.any(b[:, 1] < b[:, 0]):
                    raise PlannerError(f"robot {rob.name!r}: SE3 bounds have high < low: {b.tolist()}")
                pos.append(p)
                quat.append(q)
                rho_t.append(rob.weight_se3[0])
                rho_r.append(rob.weight_se3[1])
                ext3 = float(np.sqrt(np.sum((b[:, 1] - b[:, 0]) ** 2)))
                leaves.append(Leaf(f"ssRobot{r}_SE3.R3", "R3", r, p, ext3))
                leaves.append(Leaf(f"ssRobot{r}_SE3.SO3", "SO3", r, q, SO3_EXTENT))
                ext_se3 = sum(w * e for w, e in ((rho_t[-1], ext3), (rho_r[-1], SO3_EXTENT)) if w >= DBL_EPS)
                ext_r += ext_se3
                lo.extend(b[:, 0])
                hi.extend(b[:, 1])
                lo.extend([np.nan] * 4)
                hi.extend([np.nan] * 4)
                off += 7
            n = rob.n_joints
            if n:
                jb = rob.joint_bounds
                if np.any(jb[:, 1] < jb[:, 0]):
                    raise PlannerError(f"robot {rob.name!r}: joint bounds have high < low")
                j = np.arange(off, off + n)
                diff = jb[:, 1] - jb[:, 0]
                extn = float(np.sqrt(np.sum(diff**2)))
                # Kautham's weigthedRealVectorStateSpace::setWeights keeps the maximum extent
                wd = float(np.sqrt(np.sum((diff * rob.joint_weights) ** 2)))
                w = rob.joint_weights * (extn / wd if wd > 0 else 1.0)
                jidx.append(j)
                jw.append(w)
                jrob.append(np.full(n, len(jrob)))
                leaves.append(Leaf(f"ssRobot{r}_Rn", "Rn", r, j, extn, w))
                ext_r += extn
                lo.extend(jb[:, 0])
                hi.extend(jb[:, 1])
                off += n
            robot_extents.append(ext_r)
        self.dim = off
        self.pos_idx = np.array(pos, dtype=np.intp).reshape(-1, 3)
        self.quat_idx = np.array(quat, dtype=np.intp).reshape(-1, 4)
        self.rho_t = np.array(rho_t, dtype=float)
        self.rho_r = np.array(rho_r, dtype=float)
        self.joint_idx = np.concatenate(jidx) if jidx else np.zeros(0, dtype=np.intp)
        self.joint_w = np.concatenate(jw) if jw else np.zeros(0)
        self.joint_robot = np.concatenate(jrob) if jrob else np.zeros(0, dtype=np.intp)
        self.n_joint_groups = len(jidx)
        self.lo = np.array(lo, dtype=float)
        self.hi = np.array(hi, dtype=float)
        self.lin_idx = np.flatnonzero(~np.isnan(self.lo))
        self.lin_lo = self.lo[self.lin_idx]
        self.lin_hi = self.hi[self.lin_idx]
        self.leaves = tuple(leaves)
        self.max_extent = float(sum(robot_extents))
        self.state_dimension = 6 * len(pos) + len(self.joint_idx)  # ompl getStateDimension
        self.weights_uniform = all(np.allclose(w, w[0]) for w in jw) if jw else True
        if self.dim == 0:
            raise PlannerError("no robot has anything to plan (no SE3 base and no joints)")
        self._python_tables()

    # -- metric -----------------------------------------------------------------------------

    def _python_tables(self) -> None:
        """Index tables as Python lists for the single-row fast paths (numpy is slow on tiny rows)."""
        self._se3_py = [(tuple(p.tolist()), tuple(q.tolist()), float(rt), float(rr))
                        for p, q, rt, rr in zip(self.pos_idx, self.quat_idx, self.rho_t, self.rho_r)]
        self._joint_py = [(leaf.idx.tolist(), leaf.weights.tolist()) for leaf in self.leaves if leaf.kind == "Rn"]
        self._lin_py = list(zip(self.lin_idx.tolist(), self.lin_lo.tolist(), self.lin_hi.tolist()))
        self._quat_py = [tuple(q.tolist()) for q in self.quat_idx]
        self._leaf_py = [(leaf.kind, leaf.idx.tolist(), None if leaf.weights is None else leaf.weights.tolist())
                         for leaf in self.leaves]

    def distance_many(self, A: np.ndarray, b: np.ndarray) -> np.ndarray:
        """OMPL distance from every row of A (N, d) to b (d,)."""
        D = A - b
        out = np.zeros(A.shape[0])
        if len(self.pos_idx):
            out += np.sqrt(np.square(D[:, self.pos_idx]).sum(-1)) @ self.rho_t
            dots = np.abs((A[:, self.quat_idx] * b[self.quat_idx]).sum(-1))
            ang = np.arccos(np.minimum(dots, 1.0))
            ang[dots > 1.0 - MAX_QUATERNION_NORM_ERROR] = 0.0
            out += ang @ self.rho_r
        if len(self.joint_idx):
            sq = np.square(D[:, self.joint_idx] * self.joint_w)
            if self.n_joint_groups == 1:
                out += np.sqrt(sq.sum(-1))
            else:
                g = np.zeros((A.shape[0], self.n_joint_groups))
                for k in range(self.n_joint_groups):
                    g[:, k] = sq[:, self.joint_robot == k].sum(-1)
                out += np.sqrt(g).sum(-1)
        return out

    def distance(self, a: np.ndarray, b: np.ndarray) -> float:
        """OMPL distance between two conf rows."""
        al = a.tolist() if isinstance(a, np.ndarray) else list(a)
        bl = b.tolist() if isinstance(b, np.ndarray) else list(b)
        s = 0.0
        for (i, j, k), (qa, qb, qc, qd), rt, rr in self._se3_py:
            dx, dy, dz = al[i] - bl[i], al[j] - bl[j], al[k] - bl[k]
            s += rt * math.sqrt(dx * dx + dy * dy + dz * dz)
            dot = abs(al[qa] * bl[qa] + al[qb] * bl[qb] + al[qc] * bl[qc] + al[qd] * bl[qd])
            if dot <= 1.0 - MAX_QUATERNION_NORM_ERROR:
                s += rr * math.acos(dot)
        for idx, w in self._joint_py:
            t = 0.0
            for i, wi in zip(idx, w):
                d = (al[i] - bl[i]) * wi
                t += d * d
            s += math.sqrt(t)
        return s

    def segment_count(self, a: np.ndarray, b: np.ndarray, lengths) -> int:
        """OMPL validSegmentCount(a, b): max over leaves of ceil(leaf distance / leaf length)."""
        al = a.tolist() if isinstance(a, np.ndarray) else list(a)
        bl = b.tolist() if isinstance(b, np.ndarray) else list(b)
        n = 0
        for (kind, idx, w), length in zip(self._leaf_py, lengths):
            if kind == "SO3":
                qa, qb, qc, qd = idx
                dot = abs(al[qa] * bl[qa] + al[qb] * bl[qb] + al[qc] * bl[qc] + al[qd] * bl[qd])
                d = 0.0 if dot > 1.0 - MAX_QUATERNION_NORM_ERROR else math.acos(dot)
            else:
                t = 0.0
                if w is None:
                    for i in idx:
                        e = al[i] - bl[i]
                        t += e * e
                else:
                    for i, wi in zip(idx, w):
                        e = (al[i] - bl[i]) * wi
                        t += e * e
                d = math.sqrt(t)
            c = math.ceil(d / length)
            if c > n:
                n = c
        return int(n)

    def leaf_distances(self, A: np.ndarray, B: np.ndarray) -> np.ndarray:
        """(N, leaves) unweighted leaf distances between paired rows (what validSegmentCount uses)."""
        A = np.atleast_2d(A)
        B = np.atleast_2d(B)
        out = np.empty((max(len(A), len(B)), len(self.leaves)))
        for k, leaf in enumerate(self.leaves):
            if leaf.kind == "R3":
                out[:, k] = np.sqrt(np.square(A[:, leaf.idx] - B[:, leaf.idx]).sum(-1))
            elif leaf.kind == "SO3":
                dots = np.abs((A[:, leaf.idx] * B[:, leaf.idx]).sum(-1))
                ang = np.arccos(np.minimum(dots, 1.0))
                ang[dots > 1.0 - MAX_QUATERNION_NORM_ERROR] = 0.0
                out[:, k] = ang
            else:
                out[:, k] = np.sqrt(np.square((A[:, leaf.idx] - B[:, leaf.idx]) * leaf.weights).sum(-1))
        return out

    # -- interpolation ------------------------------------------------------------------------

    def interp_lists(self, al: list, bl: list, ts) -> list[list[float]]:
        """interpolate on Python lists (fast for short rows): one row per t."""
        rows = [[x + (y - x) * t for x, y in zip(al, bl)] for t in ts]
        for qi in self._quat_py:
            q1 = [al[i] for i in qi]
            q2 = [bl[i] for i in qi]
            dq = q1[0] * q2[0] + q1[1] * q2[1] + q1[2] * q2[2] + q1[3] * q2[3]
            adq = abs(dq)
            theta = 0.0 if adq > 1.0 - MAX_QUATERNION_NORM_ERROR else math.acos(adq)
            if theta > DBL_EPS:
                d = 1.0 / math.sin(theta)
                for row, t in zip(rows, ts):
                    s0 = math.sin((1.0 - t) * theta)
                    s1 = math.sin(t * theta)
                    if dq < 0:
                        s1 = -s1
                    for k, i in enumerate(qi):
                        row[i] = (q1[k] * s0 + q2[k] * s1) * d
            else:
                for row in rows:
                    for k, i in enumerate(qi):
                        row[i] = q1[k]
        return rows

    def interp_array(self, a: np.ndarray, b: np.ndarray, ts: list[float]) -> np.ndarray:
        """interp_lists as an (m, d) array, bit for bit: the same operations element-wise in numpy,
        the slerp weights from math.sin as interp_lists takes them."""
        T = np.array(ts)[:, None]
        out = a + (b - a) * T
        for qi in self._quat_py:
            q1 = [float(a[i]) for i in qi]
            q2 = [float(b[i]) for i in qi]
            dq = q1[0] * q2[0] + q1[1] * q2[1] + q1[2] * q2[2] + q1[3] * q2[3]
            adq = abs(dq)
            theta = 0.0 if adq > 1.0 - MAX_QUATERNION_NORM_ERROR else math.acos(adq)
            cols = list(qi)
            if theta > DBL_EPS:
                d = 1.0 / math.sin(theta)
                s0 = np.array([math.sin((1.0 - t) * theta) for t in ts])[:, None]
                s1 = np.array([math.sin(t * theta) for t in ts])[:, None]
                if dq < 0:
                    s1 = -s1
                out[:, cols] = (np.array(q1) * s0 + np.array(q2) * s1) * d
            else:
                out[:, cols] = q1
        return out

    def in_bounds_rows(self, X: np.ndarray) -> np.ndarray:
        """in_bounds_list of every row of an (m, d) array, vectorised (the same tests)."""
        lin = X[:, self.lin_idx]
        ok = ~((lin - DBL_EPS > self.lin_hi) | (lin + DBL_EPS < self.lin_lo) | ~np.isfinite(lin)).any(-1)
        for qa, qb, qc, qd in self._quat_py:
            n2 = X[:, qa] * X[:, qa] + X[:, qb] * X[:, qb] + X[:, qc] * X[:, qc] + X[:, qd] * X[:, qd]
            norm = np.where(np.abs(n2 - 1.0) > DBL_EPS, np.sqrt(n2), 1.0)
            ok &= np.abs(norm - 1.0) < MAX_QUATERNION_NORM_ERROR
        return ok

    def interpolate(self, a: np.ndarray, b: np.ndarray, t) -> np.ndarray:
        """OMPL interpolate(a, b, t): linear positions/joints, slerp quaternions; t scalar or (m,)."""
        if type(t) is float and type(a) is np.ndarray and type(b) is np.ndarray and self.dim <= 512:  # steer
            return np.array(self.interp_lists(a.tolist(), b.tolist(), (t,))[0])
        tt = np.asarray(t, dtype=float)
        ts = tt.reshape(-1)
        if len(ts) * self.dim <= 512:
            al = a.tolist() if isinstance(a, np.ndarray) else list(a)
            bl = b.tolist() if isinstance(b, np.ndarray) else list(b)
            rows = self.interp_lists(al, bl, ts.tolist())
            return np.array(rows[0]) if tt.ndim == 0 else np.array(rows).reshape(len(ts), self.dim)
        a = np.asarray(a, dtype=float)
        b = np.asarray(b, dtype=float)
        T = ts.reshape(-1, 1)
        out = a + (b - a) * T
        for qi in self.quat_idx:
            q1 = a[qi]
            q2 = b[qi]
            dq = float(q1 @ q2)
            adq = abs(dq)
            theta = 0.0 if adq > 1.0 - MAX_QUATERNION_NORM_ERROR else math.acos(adq)
            if theta > DBL_EPS:
                d = 1.0 / math.sin(theta)
                s0 = np.sin((1.0 - T) * theta)
                s1 = np.sin(T * theta)
                if dq < 0:
                    s1 = -s1
                out[:, qi] = (q1 * s0 + q2 * s1) * d
            else:
                out[:, qi] = q1
        return out[0] if tt.ndim == 0 else out

    # -- bounds -------------------------------------------------------------------------------

    def in_bounds(self, X: np.ndarray) -> np.ndarray | bool:
        """OMPL satisfiesBounds on a row (d,) or rows (N, d); non-finite numbers fail too."""
        X = np.asarray(X, dtype=float)
        single = X.ndim == 1
        if single:
            return self.in_bounds_list(X.tolist())
        if len(X) <= 16:
            return np.array([self.in_bounds_list(x) for x in X.tolist()], dtype=bool)
        X2 = X
        lin = X2[:, self.lin_idx]
        ok = ~((lin - DBL_EPS > self.lin_hi) | (lin + DBL_EPS < self.lin_lo) | ~np.isfinite(lin)).any(-1)
        if len(self.quat_idx):
            n2 = np.square(X2[:, self.quat_idx]).sum(-1)
            norm = np.where(np.abs(n2 - 1.0) > DBL_EPS, np.sqrt(n2), 1.0)
            ok &= (np.abs(norm - 1.0) < MAX_QUATERNION_NORM_ERROR).all(-1)
        return ok

    def in_bounds_list(self, xl: list) -> bool:
        """in_bounds on one row given as a Python list."""
        for i, lo, hi in self._lin_py:
            v = xl[i]
            if not (v - DBL_EPS <= hi and v + DBL_EPS >= lo) or v - v != 0.0:
                return False
        for qa, qb, qc, qd in self._quat_py:
            n2 = xl[qa] * xl[qa] + xl[qb] * xl[qb] + xl[qc] * xl[qc] + xl[qd] * xl[qd]
            norm = math.sqrt(n2) if abs(n2 - 1.0) > DBL_EPS else 1.0
            if not abs(norm - 1.0) < MAX_QUATERNION_NORM_ERROR:
                return False
        return True


@lru_cache(maxsize=4096)
def bisection_order(nd: int) -> tuple[int, ...]:
    """Intermediate indices 1..nd-1 in the order OMPL's DiscreteMotionValidator checks them."""
    order = []
    if nd >= 2:
        queue = [(1, nd - 1)]
        head = 0
        while head < len(queue):
            lo, hi = queue[head]
            head += 1
            mid = (lo + hi) // 2
            order.append(mid)
            if lo < mid:
                queue.append((lo, mid - 1))
            if hi > mid:
                queue.append((mid + 1, hi))
    return tuple(order)


@lru_cache(maxsize=4096)
def _fractions(nd: int) -> list[float]:
    """bisection_order(nd) as fractions of the edge (shared by every checker; never mutated)."""
    return [k / nd for k in bisection_order(nd)]


@lru_cache(maxsize=4096)
def _fraction_array(nd: int) -> np.ndarray:
    """_fractions(nd) as a read-only float array (what first_invalid_between takes)."""
    arr = np.array(_fractions(nd))
    arr.flags.writeable = False
    return arr


# ----------------------------------------------------------------------------------------------
# resolution


@dataclass(frozen=True)
class EdgeResolution:
    """Longest valid segment: the compound fraction/length and the per-leaf lengths OMPL checks with."""

    mode: str
    fraction: float
    length: float
    leaf_lengths: tuple[tuple[str, float], ...]
    range_rule: bool = False

    def to_dict(self) -> dict:
        """JSON-ready form."""
        return {"mode": self.mode, "fraction": self.fraction, "length": self.length,
                "range_rule": self.range_rule, "leaf_lengths": dict(self.leaf_lengths)}


def edge_resolution(layout: Layout, *, mode: str = "default", range_value: float | None = None,
                    range_rule: bool = False) -> EdgeResolution:
    """Longest valid segment per Kautham's rule ("kautham") or kauthpy's finer one ("default").

    kautham: fraction 0.01 of the maximum extent, as Kautham's binary measurably validates (its
    documented Range/5 rule is undone by a stale re-application; see kautham-baseline.md).  As in
    OMPL the fraction is handed to every leaf subspace, each checking at fraction x its own extent.
    default: the same, with the Range/5 rule for every planner that has a Range, then each leaf's
    length capped by default_cap (DEFAULT_CAPS, the R3 one scaled up for workspaces not in metres).
    """
    if mode not in RESOLUTION_MODES:
        raise PlannerError(f"unknown resolution mode {mode!r}; valid: {', '.join(RESOLUTION_MODES)}")
    ext = layout.max_extent
    frac = KAUTHAM_FRACTION
    applied = False
    # "kautham" is what Kautham's binary validates with: 1 % of the extent (its Range/5 rule is
    # undone by a stale re-application, kautham-baseline.md: 0.030 for the R2 cube, 0.31 rad UR5)
    use_rule = range_value is not None and range_value > 0 and mode == "default"
    if use_rule and range_value <= (KAUTHAM_SEGMENT_COUNT - 1) * frac * ext:
        frac = range_value / KAUTHAM_SEGMENT_COUNT / ext
        applied = True
    leaves = []
    for leaf in layout.leaves:
        length = frac * leaf.extent
        if mode == "default":
            length = min(length, default_cap(leaf))
        leaves.append((leaf.name, length))
    return EdgeResolution(mode, frac, frac * ext, tuple(leaves), applied)


def segment_counts(layout: Layout, res_lengths: np.ndarray, A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """OMPL validSegmentCount for paired rows: max over leaves of ceil(leaf distance / leaf length)."""
    d = layout.leaf_distances(A, B)
    return np.ceil(d / res_lengths).max(-1).astype(np.int64)


# ----------------------------------------------------------------------------------------------
# OMPL side

_PyCapsule_New = ctypes.pythonapi.PyCapsule_New
_PyCapsule_New.restype = ctypes.py_object
_PyCapsule_New.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_void_p]


def _capsule(buf: np.ndarray):
    """A PyCapsule over buf's memory that nanobind accepts as void* (ompl serialize/deserialize)."""
    return _PyCapsule_New(buf.ctypes.data, b"nb_handle", None)


class StateCodec:
    """conf row <-> OMPL state via ompl's (de)serialization, whose layout is exactly a conf row."""

    def __init__(self, space: ob.StateSpace, dim: int):
        if space.getSerializationLength() != 8 * dim:
            raise PlannerError(f"OMPL space serializes {space.getSerializationLength() // 8} numbers, "
                               f"conf rows have {dim}")
        self.buf = np.zeros(dim)
        self._cap = _capsule(self.buf)
        self._ser = space.serialize
        self._deser = space.deserialize

    def write(self, conf: np.ndarray, state: ob.State) -> ob.State:
        """Copy a conf row into an OMPL state."""
        self.buf[:] = conf
        self._deser(state, self._cap)
        return state

    def read(self, state: ob.State) -> np.ndarray:
        """A fresh conf row holding the OMPL state."""
        self._ser(self._cap, state)
        return self.buf.copy()


class OmplSpace:
    """The OMPL compound Kautham builds: one compound per robot of SE3 (weighted) and R^n.

    A single robot with a single subspace is planned in that subspace directly (same numbers).
    """

    def __init__(self, layout: Layout):
        self.layout = layout
        robots = []
        self.ompl_leaves: list[ob.StateSpace] = []
        keep = []  # python references to every subspace
        for r, rob in enumerate(layout.robots):
            if rob.conf_size == 0:
                continue
            comp = ob.CompoundStateSpace()
            comp.setName(f"ssRobot{r}")
            if rob.se3:
                se3 = ob.SE3StateSpace()
                se3.setName(f"ssRobot{r}_SE3")
                b = ob.RealVectorBounds(3)
                for k in range(3):
                    b.setLow(k, float(rob.se3_bounds[k, 0]))
                    b.setHigh(k, float(rob.se3_bounds[k, 1]))
                se3.setBounds(b)
                se3.setSubspaceWeight(0, rob.weight_se3[0])
                se3.setSubspaceWeight(1, rob.weight_se3[1])
                comp.addSubspace(se3, 1.0)
                self.ompl_leaves += [se3.getSubspace(0), se3.getSubspace(1)]
                keep.append(se3)
            if rob.n_joints:
                rn = ob.RealVectorStateSpace(rob.n_joints)
                rn.setName(f"ssRobot{r}_Rn")
                b = ob.RealVectorBounds(rob.n_joints)
                for k in range(rob.n_joints):
                    b.setLow(k, float(rob.joint_bounds[k, 0]))
                    b.setHigh(k, float(rob.joint_bounds[k, 1]))
                rn.setBounds(b)
                comp.addSubspace(rn, 1.0)
                self.ompl_leaves.append(rn)
                keep.append(rn)
            robots.append(comp)
        if len(robots) == 1 and robots[0].getSubspaceCount() == 1:
            # one robot, one subspace: use it as the root.  A compound with a single weight-1
            # component has the same metric, extent, interpolation and segment count, and OMPL's
            # informed samplers (BIT*) accept only such flat spaces.
            self.space = keep[-1]
        else:
            self.space = ob.CompoundStateSpace()
            for comp in robots:
                self.space.addSubspace(comp, 1.0)
        self._keep = keep + robots
        self.si = ob.SpaceInformation(self.space)
        self.codec = StateCodec(self.space, layout.dim)

    def state(self, conf: np.ndarray) -> ob.State:
        """A new OMPL state holding conf."""
        return self.codec.write(conf, self.si.allocState())

    def conf(self, state: ob.State) -> np.ndarray:
        """The conf row of an OMPL state."""
        return self.codec.read(state)

    def apply_resolution(self, res: EdgeResolution) -> np.ndarray:
        """Set OMPL's longest-valid-segment fractions per leaf; return the leaf lengths OMPL ended with."""
        self.space.setLongestValidSegmentFraction(res.fraction)
        for (name, length), leaf_space, leaf in zip(res.leaf_lengths, self.ompl_leaves, self.layout.leaves):
            leaf_space.setLongestValidSegmentFraction(length / leaf.extent if leaf.extent > 0 else res.fraction)
        self.space.setup()
        return np.array([s.getLongestValidSegmentLength() for s in self.ompl_leaves])


# ----------------------------------------------------------------------------------------------
# validity


class CheckCounter:
    """Validity calls ("collision checks") made through the motion layer."""

    __slots__ = ("calls",)

    def __init__(self) -> None:
        self.calls = 0


def ompl_validity_fn(osp: OmplSpace, is_valid: Callable[[np.ndarray], bool],
                     counter: CheckCounter) -> Callable[[ob.State], bool]:
    """The callback handed to SpaceInformation: OMPL bounds, then is_valid on the conf row; counted.

    It must not reference the SpaceInformation: a callback that does forms a cycle through C++
    that Python's GC cannot see, and the whole space leaks.
    """
    satisfies = osp.space.satisfiesBounds
    ser = osp.space.serialize
    buf = np.zeros(osp.layout.dim)
    cap = _capsule(buf)
    copy = buf.copy

    def check(state: ob.State) -> bool:
        counter.calls += 1
        if not satisfies(state):
            return False
        ser(cap, state)
        return bool(is_valid(copy()))

    check._buf = buf  # keep the capsule's memory alive with the callback
    check._cap = cap
    return check


class MotionChecker:
    """Numpy DiscreteMotionValidator: states and edges checked exactly as OMPL would, counted.

    The counter counts the states OMPL's validator would test: an edge's states in OMPL's order up
    to and including the first invalid one, however many the collision world decided in one pass.
    """

    def __init__(self, layout: Layout, problem: MotionProblem, leaf_lengths: np.ndarray,
                 counter: CheckCounter):
        self.layout = layout
        self.is_valid = problem.is_valid
        self.is_valid_batch = problem.is_valid_batch
        self.first_invalid = getattr(problem, "first_invalid", None)
        # an edge handed over as its two ends: the world interpolates and bounds-checks it as we would
        self.between = getattr(problem, "first_invalid_between", None)
        self._bounds = (layout.lin_idx.astype(np.int32), np.ascontiguousarray(layout.lin_lo, dtype=float),
                        np.ascontiguousarray(layout.lin_hi, dtype=float),
                        np.ascontiguousarray(layout.quat_idx, dtype=np.int32).reshape(-1),
                        MAX_QUATERNION_NORM_ERROR)
        self.leaf_lengths = np.asarray(leaf_lengths, dtype=float)
        self._lengths_py = self.leaf_lengths.tolist()
        self.counter = counter
        self.table = None                          # a RowTable (native.row_table) deciding first

    def use_table(self, table) -> None:
        """Let a slice table decide first: table.free(z) on the row's numbers at table.cols, for rows
        whose other numbers are table.rest ((index, value) pairs); is_valid decides what it leaves open."""
        self.table = table

    def row_valid(self, q) -> bool:
        """is_valid of one conf row (array or list), the slice table first when there is one."""
        t = self.table
        if t is not None:
            ql = q.tolist() if isinstance(q, np.ndarray) else q
            if all(ql[i] == v for i, v in t.rest):
                v = t.free([ql[c] for c in t.cols])
                if v is not None:
                    return v
        return bool(self.is_valid(q))

    def valid(self, q: np.ndarray) -> bool:
        """Bounds + is_valid of one conf row."""
        self.counter.calls += 1
        return self.layout.in_bounds_list(q.tolist()) and self.row_valid(q)

    def valid_list(self, ql: list) -> bool:
        """valid() of a conf row given as a Python list of floats."""
        self.counter.calls += 1
        return self.layout.in_bounds_list(ql) and self.row_valid(ql)

    def segment_count(self, a: np.ndarray, b: np.ndarray) -> int:
        """OMPL validSegmentCount(a, b)."""
        return self.layout.segment_count(a, b, self._lengths_py)

    def _first_bad(self, rows) -> int:
        """Index of the first row failing bounds or is_valid (OMPL's order: each row bounds, then
        collision), or -1; the collision world is asked only about the rows before the first
        out-of-bounds one.  rows: a list of lists or an (m, d) array."""
        n = len(rows)
        limit = n
        if isinstance(rows, np.ndarray):
            ok = self.layout.in_bounds_rows(rows)
            if not ok.all():
                limit = int(np.argmin(ok))
        else:
            in_bounds = self.layout.in_bounds_list
            for i, r in enumerate(rows):
                if not in_bounds(r):
                    limit = i
                    break
        todo = rows if limit == n else rows[:limit]
        if len(todo):
            if self.table is not None:
                row_valid = self.row_valid
                for i, r in enumerate(todo.tolist() if isinstance(todo, np.ndarray) else todo):
                    if not row_valid(r):
                        return i
            elif self.first_invalid is not None:
                i = self.first_invalid(todo if isinstance(todo, np.ndarray) else np.array(todo))
                if i >= 0:
                    return int(i)
            elif self.is_valid_batch is not None:
                start, chunk = 0, 4
                while start < len(todo):
                    part = todo[start:start + chunk]
                    ok = np.asarray(self.is_valid_batch(np.asarray(part, dtype=float)), dtype=bool)
                    if not ok.all():
                        return start + int(np.argmin(ok))
                    start += chunk
                    chunk *= 2
            else:
                is_valid = self.is_valid
                for i, r in enumerate(todo):
                    if not is_valid(np.asarray(r, dtype=float)):
                        return i
        return -1 if limit == n else limit

    def _rows_valid(self, rows) -> bool:
        """All rows valid, in order with early exit; counts the rows OMPL would have tested."""
        bad = self._first_bad(rows)
        self.counter.calls += len(rows) if bad < 0 else bad + 1
        return bad < 0

    def check_motion(self, a: np.ndarray, b: np.ndarray, check_end: bool = True) -> bool:
        """OMPL checkMotion(a, b): b first (unless check_end=False), then the bisection order."""
        if check_end and not self.valid(b):
            return False
        al, bl = a.tolist(), b.tolist()
        return self.interior_valid(al, bl, self.layout.segment_count(al, bl, self._lengths_py))

    def fractions(self, nd: int) -> list[float]:
        """The fractions of an edge's interior states of nd segments, in OMPL's bisection order."""
        return _fractions(nd)

    def interior_valid(self, al: list, bl: list, nd: int) -> bool:
        """The interior states of an edge of nd segments (rows as lists), in OMPL's bisection order."""
        if nd < 2:
            return True
        ts = self.fractions(nd)
        if self.between is not None and self.table is None:
            bad = self.between(al, bl, _fraction_array(nd), *self._bounds)
            if bad is not None:
                self.counter.calls += len(ts) if bad < 0 else bad + 1
                return bad < 0
        if nd > ARRAY_EDGE:
            return self._rows_valid(self.layout.interp_array(np.array(al), np.array(bl), ts))
        return self._rows_valid(self.layout.interp_lists(al, bl, ts))

    def last_valid(self, a: np.ndarray, b: np.ndarray) -> tuple[bool, float]:
        """OMPL checkMotion(a, b, lastValid): (valid, fraction of the last valid state), walking from a."""
        al, bl = a.tolist(), b.tolist()
        nd = self.layout.segment_count(al, bl, self._lengths_py)
        if nd > 1:
            rows = self.layout.interp_lists(al, bl, [j / nd for j in range(1, nd)])
            bad = self._first_bad(rows)
            self.counter.calls += len(rows) if bad < 0 else bad + 1
            if bad >= 0:
                return False, bad / nd
        if not self.valid(b):
            return False, (nd - 1) / nd if nd > 0 else 0.0
        return True, 1.0


# ----------------------------------------------------------------------------------------------
# convenience API on problems


def layout_of(problem: MotionProblem) -> Layout:
    """The numpy layout of a problem."""
    return Layout(problem.robots)


def interpolate(problem: MotionProblem | Layout, a: np.ndarray, b: np.ndarray, t) -> np.ndarray:
    """OMPL's interpolation between conf rows a and b at t (scalar or array) in SE3 x R^n."""
    lay = problem if isinstance(problem, Layout) else layout_of(problem)
    return lay.interpolate(a, b, t)


def distance(problem: MotionProblem | Layout, a: np.ndarray, b: np.ndarray) -> float:
    """OMPL's distance between conf rows a and b (Kautham's weighted SE3 x R^n metric)."""
    lay = problem if isinstance(problem, Layout) else layout_of(problem)
    return lay.distance(a, b)


def path_length(problem: MotionProblem | Layout, path: np.ndarray) -> float:
    """Sum of OMPL distances along a path of conf rows."""
    lay = problem if isinstance(problem, Layout) else layout_of(problem)
    P = np.asarray(path, dtype=float)
    return float(sum(lay.distance(P[i], P[i + 1]) for i in range(len(P) - 1)))
