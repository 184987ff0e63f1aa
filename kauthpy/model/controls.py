"""Kautham's control-set abstraction: controls c ∈ [0,1]^p → normalized DOF parameters → poses and joints.

p_i = o_i + Σ_k K_ik (c_k − 0.5) per body (6 base parameters X Y Z X1 X2 X3, then one per link);
the base block becomes an SE3 pose in the Home frame (Kuffner's quaternion map), the link block
joint values within the (soft) limits.  See kautham-formats.md §2.
"""

from __future__ import annotations

import math
import numbers
import reprlib
from dataclasses import dataclass

import numpy as np

from ..errors import ControlError
from ..formats.controls_xml import ControlSetSpec
from .body import SE3_DOFS, Body
from .se3 import quat_mul


_REPR = reprlib.Repr()
_REPR.maxlist = _REPR.maxtuple = 12
_REPR.maxstring = _REPR.maxother = 60


def _as_floats(arr: np.ndarray) -> np.ndarray | None:
    """An object array of real numbers as floats, or None when one does not fit a float."""
    try:
        return arr.astype(float)
    except (OverflowError, TypeError, ValueError):
        return None


def _brief(value) -> str:
    """A value for a message: its repr, cut short."""
    return _REPR.repr(value)


@dataclass
class ControlSet:
    """A control matrix and offsets over a list of bodies (all robots, or all obstacles)."""

    names: list[str]
    bodies: list[Body]
    K: list[np.ndarray]            # per body (6+n, p)
    offsets: list[np.ndarray]      # per body (6+n,)
    se3: list[bool]                # does this control set move the body's base
    file: str | None = None

    @property
    def size(self) -> int:
        return len(self.names)

    def check(self, controls, what: str = "control vector") -> np.ndarray:
        """Validate a control vector: right length, finite, within [0,1]."""
        wanted = f"{what}: expected a vector of {self.size} real numbers"
        try:
            arr = None if isinstance(controls, (str, bytes)) else np.asarray(controls)
        except (TypeError, ValueError, OverflowError):
            arr = None
        if arr is not None and arr.dtype.kind == "O" and all(
                isinstance(v, numbers.Real) and not isinstance(v, bool) for v in arr.reshape(-1)):
            arr = _as_floats(arr)                    # Fraction, Decimal, huge ints: real numbers too
        if arr is None or arr.dtype.kind not in "iuf":
            raise ControlError(f"{wanted}, found {_brief(controls)}", file=self.file)
        if arr.ndim != 1:
            raise ControlError(f"{wanted}, found an array of shape {arr.shape}", file=self.file)
        try:
            c = arr.astype(float)
        except OverflowError:
            raise ControlError(f"{wanted}, found {_brief(controls)}", file=self.file) from None
        if c.size != self.size:
            raise ControlError(f"{what}: expected {self.size} values (controls: "
                               f"{', '.join(self.names)}), found {c.size}", file=self.file)
        if not np.all(np.isfinite(c)):
            raise ControlError(f"{what}: values must be finite numbers, found {_brief(c.tolist())}",
                               file=self.file)
        bad = np.nonzero((c < 0.0) | (c > 1.0))[0]
        if bad.size:
            i = int(bad[0])
            raise ControlError(f"{what}: control '{self.names[i]}' = {c[i]} is outside [0, 1]",
                               file=self.file)
        return c

    def params(self, c: np.ndarray) -> list[np.ndarray]:
        """Normalized DOF parameters of every body."""
        d = np.asarray(c, dtype=float) - 0.5
        return [o + k @ d for k, o in zip(self.K, self.offsets)]

    def undefined(self, c: np.ndarray) -> str | None:
        """Why the Conf of controls `c` is not a number, or None: a base's X1 parameter outside [0, 1]
        makes Kuffner's quaternion the square root of a negative number (in Kautham too)."""
        for body, p, se3 in zip(self.bodies, self.params(c), self.se3):
            if se3 and not 0.0 <= p[3] <= 1.0:
                return (f"these controls put robot {body.name}'s X1 parameter at {p[3]:g}, outside [0, 1], so its "
                        "base quaternion is not a number (as in Kautham); the control file's X1 coefficients "
                        "reach beyond the rotation's range")
        return None

    def within_bounds(self, c: np.ndarray) -> bool:
        """True when every used parameter is in [0,1] (Kautham's `getwithinbounds`)."""
        for p, se3 in zip(self.params(c), self.se3):
            used = p if se3 else p[6:]
            if used.size and (used.min() < 0.0 or used.max() > 1.0):
                return False
        return True

    def body_states(self, c: np.ndarray) -> list[tuple[np.ndarray, np.ndarray]]:
        """(base pose 7, joint values n) of every body for controls `c`."""
        out = []
        for body, p, se3 in zip(self.bodies, self.params(c), self.se3):
            pose = base_pose(body, p[:6]) if se3 else body.home.copy()
            out.append((pose, body.joint_values(p[6:])))
        return out

    def conf(self, c: np.ndarray) -> np.ndarray:
        """Kautham Conf row: per body 7 base numbers (if SE3-enabled) then all n joint values."""
        f = self._fast()
        d = np.asarray(c, dtype=float) - 0.5
        row = np.empty(f.size)
        if f.joint_cols.size:
            p = f.joint_offsets + f.joint_K @ d
            np.minimum(np.maximum(p, 0.0, out=p), 1.0, out=p)
            v = f.lower + p * f.span
            np.minimum(np.maximum(v, f.lo, out=v), f.hi, out=v)
            v *= f.movable_f
            row[f.joint_cols] = v
        for base in f.bases:
            row[base.col:base.col + 7] = base.pose((base.offsets + base.K @ d).tolist())
        return row

    def conf_batch(self, C: np.ndarray) -> np.ndarray:
        """`conf` of every row of an (m, p) array of control vectors: an (m, d) array, row i equal
        (bit for bit) to conf(C[i]); the joint block is one matrix product, base poses are `pose`."""
        f = self._fast()
        D = np.asarray(C, dtype=float).reshape(-1, len(self.names)) - 0.5
        out = np.empty((len(D), f.size))
        if f.joint_cols.size:
            P = D @ f.joint_K.T
            P += f.joint_offsets
            np.minimum(np.maximum(P, 0.0, out=P), 1.0, out=P)
            V = P * f.span
            V += f.lower
            np.minimum(np.maximum(V, f.lo, out=V), f.hi, out=V)
            V *= f.movable_f
            out[:, f.joint_cols] = V
        for base in f.bases:
            B = D @ base.K.T
            B += base.offsets
            pose = base.pose
            out[:, base.col:base.col + 7] = [pose(p6) for p6 in B.tolist()]
        return out

    def within_bounds_batch(self, C: np.ndarray) -> np.ndarray:
        """`within_bounds` of every row of an (m, p) array of control vectors, as an (m,) bool array."""
        D = np.asarray(C, dtype=float).reshape(-1, len(self.names)) - 0.5
        ok = np.ones(len(D), dtype=bool)
        for k, o, se3 in zip(self.K, self.offsets, self.se3):
            if not se3:
                k, o = k[6:], o[6:]
            if not len(o):
                continue
            P = D @ k.T
            P += o
            ok &= (P.min(axis=1) >= 0.0) & (P.max(axis=1) <= 1.0)
        return ok

    def _fast(self) -> "_ConfMap":
        """The stacked affine maps used by `conf` (built once per control set)."""
        f = self.__dict__.get("_fastmap")
        if f is None:
            f = self.__dict__["_fastmap"] = _ConfMap(self)
        return f

    def index(self, name: str) -> int:
        """Column of the control called `name`, or -1."""
        return self.names.index(name) if name in self.names else -1


class _ConfMap:
    """All bodies' joint rows stacked into one matrix, and the SE3 bodies' base rows."""

    def __init__(self, cs: ControlSet):
        cols, Ks, offs, lower, upper, movable, bases = [], [], [], [], [], [], []
        col = 0
        for body, k, o, se3 in zip(cs.bodies, cs.K, cs.offsets, cs.se3):
            if se3:
                bases.append(_BaseMap(body, k[:6], o[:6], col))
                col += 7
            n = body.dof
            cols.extend(range(col, col + n))
            col += n
            Ks.append(k[6:])
            offs.append(o[6:])
            lower.append(body.lower)
            upper.append(body.upper)
            movable.append(body.movable)
        self.size = col
        self.bases = bases
        self.joint_cols = np.array(cols, dtype=np.intp)
        p = len(cs.names)
        self.joint_K = np.vstack(Ks) if Ks else np.zeros((0, p))
        self.joint_offsets = np.concatenate(offs) if offs else np.zeros(0)
        self.lower = np.concatenate(lower) if lower else np.zeros(0)
        upper = np.concatenate(upper) if upper else np.zeros(0)
        self.span = upper - self.lower
        self.lo, self.hi = np.minimum(self.lower, upper), np.maximum(self.lower, upper)
        self.movable = np.concatenate(movable) if movable else np.zeros(0, dtype=bool)
        self.movable_f = self.movable.astype(float)


class _BaseMap:
    """One SE3-enabled body: its base rows of the control matrix and its Home frame, as floats."""

    def __init__(self, body: Body, K: np.ndarray, offsets: np.ndarray, col: int):
        self.K, self.offsets, self.col = K, offsets, col
        rng = body.home_limits()
        self.lo = rng[:, 0].tolist()
        self.span = (rng[:, 1] - rng[:, 0]).tolist()
        self.R = body.home_rotation().tolist()
        self.pos = body.home[:3].tolist()
        self.q = body.home[3:].tolist()

    def pose(self, p6: list) -> list:
        """World base pose (x y z qx qy qz qw) of normalized base parameters (as `base_pose`)."""
        lx = p6[0] * self.span[0] + self.lo[0]
        ly = p6[1] * self.span[1] + self.lo[1]
        lz = p6[2] * self.span[2] + self.lo[2]
        R, P = self.R, self.pos
        x = P[0] + R[0][0] * lx + R[0][1] * ly + R[0][2] * lz
        y = P[1] + R[1][0] * lx + R[1][1] * ly + R[1][2] * lz
        z = P[2] + R[2][0] * lx + R[2][1] * ly + R[2][2] * lz
        u1, u2, u3 = p6[3], p6[4], p6[5]
        if u1 < 0.0 or u1 > 1.0:
            return [x, y, z, math.nan, math.nan, math.nan, math.nan]
        a, b = math.sqrt(u1), math.sqrt(1.0 - u1)
        bx, by = math.sin(2 * math.pi * u2) * a, math.cos(2 * math.pi * u2) * a
        bz, bw = math.sin(math.pi * u3) * b, math.cos(math.pi * u3) * b
        ax, ay, az, aw = self.q
        qx = aw * bx + ax * bw + ay * bz - az * by
        qy = aw * by - ax * bz + ay * bw + az * bx
        qz = aw * bz + ax * by - ay * bx + az * bw
        qw = aw * bw - ax * bx - ay * by - az * bz
        n = math.sqrt(qx * qx + qy * qy + qz * qz + qw * qw)
        if n > 0:
            qx, qy, qz, qw = qx / n, qy / n, qz / n, qw / n
        return [x, y, z, qx, qy, qz, qw]


def base_pose(body: Body, p6: np.ndarray) -> np.ndarray:
    """World base pose of normalized base parameters X Y Z X1 X2 X3 (Robot::deNormalizeSE3)."""
    rng = body.home_limits()
    local = p6[:3] * (rng[:, 1] - rng[:, 0]) + rng[:, 0]
    u1, u2, u3 = float(p6[3]), float(p6[4]), float(p6[5])
    if u1 < 0.0 or u1 > 1.0:
        q_local = np.full(4, math.nan)
    else:
        a, b = math.sqrt(u1), math.sqrt(1.0 - u1)
        q_local = np.array([math.sin(2 * math.pi * u2) * a, math.cos(2 * math.pi * u2) * a,
                            math.sin(math.pi * u3) * b, math.cos(math.pi * u3) * b])
    pos = body.home[:3] + body.home_rotation() @ local
    q = quat_mul(body.home[3:], q_local)
    n = math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])
    return np.concatenate([pos, q / n if n > 0 else q])


def _resolve(bodies: list[Body], owner: str, dof: str, spec_file: str, line: int) -> tuple[int, int]:
    names = [b.name for b in bodies]
    if owner not in names:
        raise ControlError(f"unknown owner '{owner}' in DOF '{owner}/{dof}' (known: "
                           f"{', '.join(names)})", file=spec_file, line=line, element="DOF")
    bi = names.index(owner)
    dofs = bodies[bi].dof_names
    if dof not in dofs:
        raise ControlError(f"'{owner}' has no DOF '{dof}' (expected one of X Y Z X1 X2 X3 or a link "
                           f"name: {', '.join(dofs[6:]) or 'none'})", file=spec_file, line=line,
                           element="DOF")
    return bi, dofs.index(dof)


def from_spec(spec: ControlSetSpec, bodies: list[Body], keep_se3: list[bool] | None = None) -> ControlSet:
    """Build a ControlSet from a parsed .cntr file over `bodies`.

    `keep_se3` carries the previous SE3 flags when control files are swapped at run time: Kautham
    clears the flag of the first body only, so the others keep theirs.
    """
    p = len(spec.controls)
    K = [np.zeros((6 + b.dof, p)) for b in bodies]
    offsets = [np.full(6 + b.dof, 0.5) for b in bodies]
    se3 = [False] * len(bodies)
    if keep_se3:
        se3 = [False] + list(keep_se3[1:len(bodies)])
    for ref in spec.offsets:
        bi, di = _resolve(bodies, ref.owner, ref.dof, spec.file, ref.line)
        offsets[bi][di] = ref.value
        se3[bi] |= di < 6
    for k, ctrl in enumerate(spec.controls):
        for ref in ctrl.dofs:
            bi, di = _resolve(bodies, ref.owner, ref.dof, spec.file, ref.line)
            K[bi][di, k] = ctrl.eig * ref.value
            se3[bi] |= di < 6
    return ControlSet(spec.names, bodies, K, offsets, se3, spec.file)


def default_controls(bodies: list[Body]) -> ControlSet:
    """Kautham's default controls when no robot control file is given (§2.6)."""
    cols: list[tuple[int, int, str]] = []
    for bi, b in enumerate(bodies):
        for a, axis in enumerate("XYZ"):
            if b.limits[a, 0] != b.limits[a, 1]:
                cols.append((bi, a, f"{b.name}/{axis}"))
        for a in (3, 4, 5):
            cols.append((bi, a, f"{b.name}/{SE3_DOFS[a]}"))
        for j, link in enumerate(b.model.links[1:]):
            if link.movable:
                cols.append((bi, 6 + j, f"{b.name}/{link.name}"))
    K = [np.zeros((6 + b.dof, len(cols))) for b in bodies]
    for k, (bi, di, _) in enumerate(cols):
        K[bi][di, k] = 1.0
    return ControlSet([c[2] for c in cols], bodies, K, [np.full(6 + b.dof, 0.5) for b in bodies],
                      [True] * len(bodies), None)


def fixed_controls(bodies: list[Body]) -> ControlSet:
    """No control at all: every body at its Home, joints at mid-range (offsets 0.5)."""
    return ControlSet([], bodies, [np.zeros((6 + b.dof, 0)) for b in bodies],
                      [np.full(6 + b.dof, 0.5) for b in bodies], [False] * len(bodies), None)
