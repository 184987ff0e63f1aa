"""OMPL's C++ planners on an exact reduced space, for axis-separable affine control maps.

The ompl 2.0.1 wheel cannot give a C++ planner Kautham's control-space state sampler (no
StateSpace.setStateSamplerAllocator).  When the control map is axis-separable affine, it does not
need to: every conf coordinate that varies is a + g * c_k of exactly one control c_k (up to a
coupling below COUPLING relative, the rounding of a base turned by 3.1415926536, which the conf map
keeps and the metric leaves out), every base rotation is fixed, and every parameter Kautham's
getwithinbounds tests depends on one control at most.  Kautham's sampler (uniform controls, redrawn
until within bounds) is then uniform on a box of controls, and that box, scaled per control, is a
RealVectorStateSpace whose uniform sampler draws the same distribution.  The scaling makes the metric exact: each reduced leaf mirrors one
leaf of the full space (a robot's R3 or R^n part, with its compound weight), and control k's
coordinate is z_k = s_k c_k with s_k the weighted norm of its conf coefficients, so the leaf's
Euclidean distance equals the full leaf's.  Distances, Range steps and linear interpolation agree
with the full space; edges are still decided by kauthpy's MotionChecker on full conf rows (a
Python MotionValidator, rows as Python lists, segments counted by OMPL's validSegmentCount on
leaves given the full leaves' lengths), so segment counts, check order and counts are the Python
planners' and the independent validator's.  Everything else (sampling, nearest neighbours, tree bookkeeping)
runs in C++.

The box-sampling planners (KPIECE1, LBKPIECE1, BIT*, FMT*: OMPL's own uniform sampler is all they
can use with this wheel) run here too: on the reduced space that sampler draws Kautham's
control-set sampler, so they explore the control-set image and nothing else.  KPIECE1 and LBKPIECE1
ask for the last valid state of a motion, which a Python MotionValidator cannot answer, so these
four keep OMPL's DiscreteMotionValidator, counting on the reduced leaves' lengths (the full
leaves', or finer where a leaf is shorter than its segment).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from ompl import base as ob
from ompl import geometric as og

from kauthpy.errors import PlannerError
from kauthpy.model.controls import ControlSet, base_pose
from kauthpy.motion.problem import MotionProblem
from kauthpy.motion.projection import CoordinateProjection
from kauthpy.motion.registry import PlannerEntry, apply_parameters, ompl_refusal, state_count
from kauthpy.motion.restarts import Trees, applies, grow, result_stats, tree_states
from kauthpy.motion.rrt import MAX_MOTION_LENGTH_AS_SPACE_EXTENT_FRACTION
from kauthpy.motion.space import DBL_EPS, CheckCounter, Layout, MotionChecker, _capsule

BACKEND = "ompl-reduced"
NATIVE_CLASSES = {"omplRRTConnect": "RRTConnect", "omplRRT": "RRT"}
FINEST_FRACTION = 1.0 - 1e-6   # OMPL takes a longest valid segment below the extent only
MIN_ACCEPTANCE = 0.1   # below it Kautham's 100 draws could run out (0.9^100 ~ 3e-5): keep Python
ZERO = 1e-12           # conf coefficients this small (relative) are rounding of a rotation, not a control
COUPLING = 1e-9        # a second control this weak on a conf number (relative) is a rotation's rounding


@dataclass(frozen=True)
class ReducedLeaf:
    """One leaf of the reduced space: the controls it holds, their scales, its compound weight."""

    name: str
    controls: tuple[int, ...]
    scales: tuple[float, ...]
    low: tuple[float, ...]      # box of the controls (in [0, 1])
    high: tuple[float, ...]
    weight: float


class Reduction:
    """Reduced coordinates z <-> full conf rows q = a + coef * z[src] (an exact affine map)."""

    def __init__(self, layout: Layout, base: np.ndarray, cols: np.ndarray, src: np.ndarray,
                 coef: np.ndarray, leaves: list[ReducedLeaf], acceptance: float,
                 minor: np.ndarray | None = None):
        self.layout = layout
        self.base = base
        self.cols, self.src, self.coef = cols, src, coef
        self.minor = minor          # (conf, reduced) matrix of the weak couplings, None without any
        self.leaves = leaves
        self.acceptance = acceptance
        self.dim = sum(len(leaf.controls) for leaf in leaves)
        self.scales = np.array([s for leaf in leaves for s in leaf.scales])
        self.controls = [k for leaf in leaves for k in leaf.controls]
        # the coordinate each reduced number is read back from (the one with the largest coefficient)
        pick = {}
        for i, (c, j, g) in enumerate(zip(cols.tolist(), src.tolist(), coef.tolist())):
            if j not in pick or abs(g) > abs(coef[pick[j]]):
                pick[j] = i
        self._inv = np.array([pick[j] for j in range(self.dim)], dtype=np.intp)
        self._base_py = base.tolist()
        self._terms_py = list(zip(cols.tolist(), src.tolist(), coef.tolist()))
        if minor is not None:
            self._terms_py += [(int(c), int(j), float(minor[c, j])) for c, j in zip(*np.nonzero(minor))]

    def conf(self, z: np.ndarray) -> np.ndarray:
        """Full conf row of reduced coordinates z."""
        q = self.base.copy()
        q[self.cols] += self.coef * z[self.src]
        if self.minor is not None:
            q += self.minor @ z
        return q

    def conf_list(self, zl: list) -> list:
        """conf() on Python lists (the hot path: the same operations, the same numbers)."""
        q = self._base_py.copy()
        for c, j, g in self._terms_py:
            q[c] += g * zl[j]
        return q

    def matrix(self) -> np.ndarray:
        """The (conf, reduced) matrix M of the map q = base + M z."""
        M = np.zeros((len(self.base), self.dim))
        M[self.cols, self.src] = self.coef
        return M if self.minor is None else M + self.minor

    def reduced(self, q: np.ndarray) -> np.ndarray:
        """Reduced coordinates of a conf row on the control image (PlannerError if it is not)."""
        i = self._inv
        z = (np.asarray(q, float)[self.cols[i]] - self.base[self.cols[i]]) / self.coef[i]
        back = self.conf(z)
        if not np.allclose(back, q, rtol=0.0, atol=1e-9):
            raise PlannerError("a query conf is not on the image of the control set")
        return z


def _control_set(problem: MotionProblem) -> ControlSet | None:
    cs = getattr(problem.controls_to_conf, "__self__", None)
    return cs if isinstance(cs, ControlSet) else None


def reduce_problem(problem: MotionProblem, layout: Layout) -> Reduction | str:
    """The exact reduced space of a problem, or why there is none (a sentence)."""
    cs = _control_set(problem)
    if cs is None:
        return "the control map is not a Kautham control matrix"
    p = cs.size
    frozen = (np.asarray(problem.frozen_controls, bool) if problem.frozen_controls is not None
              else np.zeros(p, bool))
    active = ~frozen
    if len(cs.bodies) != len(layout.robots) or [r.se3 for r in layout.robots] != list(map(bool, cs.se3)):
        return "the control set does not match the planning layout"
    lo_c, hi_c = np.zeros(p), np.ones(p)

    def limit(k: int, a: float, g: float, lo: float, hi: float) -> None:
        """Intersect control k's interval with {c : lo <= a + g c <= hi}."""
        x, y = (lo - a) / g, (hi - a) / g
        lo_c[k] = max(lo_c[k], min(x, y))
        hi_c[k] = min(hi_c[k], max(x, y))

    base = np.zeros(layout.dim)
    terms: list[tuple[int, int, float]] = []        # (conf column, control, coefficient per unit control)
    col = 0
    for body, K, o, se3 in zip(cs.bodies, cs.K, cs.offsets, cs.se3):
        Ka = np.where(active[None, :], K, 0.0)
        P0 = o - 0.5 * Ka.sum(axis=1)               # parameters at c = 0 (frozen controls at 0.5)
        used = range(len(o)) if se3 else range(6, len(o))
        for j in used:
            nz = np.flatnonzero(Ka[j])
            if len(nz) > 1:
                return f"parameter {j} of '{body.name}' depends on {len(nz)} controls"
            if len(nz) == 0:
                if not 0.0 <= P0[j] <= 1.0:
                    return f"parameter {j} of '{body.name}' is outside [0, 1] for every control"
            else:
                limit(int(nz[0]), P0[j], Ka[j, nz[0]], 0.0, 1.0)
        if se3:
            if np.any(Ka[3:6]):
                return f"the control set rotates the base of '{body.name}'"
            rng = body.home_limits()
            span3 = rng[:, 1] - rng[:, 0]
            R = body.home_rotation()
            pose0 = base_pose(body, P0[:6])
            G = R @ (span3[:, None] * Ka[:3])       # world position per unit control
            base[col:col + 7] = pose0
            for m in range(3):
                terms += [(col + m, int(k), float(G[m, k])) for k in np.flatnonzero(G[m])]
            col += 7
        n = body.dof
        span = body.upper - body.lower
        mov = body.movable.astype(float)
        base[col:col + n] = (body.lower + P0[6:] * span) * mov
        G = Ka[6:] * (span * mov)[:, None]
        for j in range(n):
            terms += [(col + j, int(k), float(G[j, k])) for k in np.flatnonzero(G[j])]
        col += n
    if col != layout.dim:
        return "the control set does not match the planning layout"
    if not terms:
        return "no control moves anything"
    top = max(abs(g) for _, _, g in terms)
    terms = [t for t in terms if abs(t[2]) > ZERO * top]
    by_col: dict[int, list] = {}
    for c, k, g in terms:
        by_col.setdefault(c, []).append((k, g))
    # a rotation by pi written as 3.1415926536 leaves sin = 1e-11: x then depends on Y 1e-11 as much
    # as on X.  Such a coupling stays in the exact conf map and out of the metric (which it would
    # change by less than COUPLING relative)
    weak: list[tuple[int, int, float]] = []
    for c, v in by_col.items():
        strong = max(abs(g) for _, g in v)
        weak += [(c, k, g) for k, g in v if abs(g) <= COUPLING * strong]
        v[:] = [(k, g) for k, g in v if abs(g) > COUPLING * strong]
    terms = [(c, k, g) for c, v in by_col.items() for k, g in v]
    if any(len(v) > 1 for v in by_col.values()):
        c = next(c for c, v in by_col.items() if len(v) > 1)
        return f"conf number {c} depends on {len(by_col[c])} controls"
    # OMPL's bounds (satisfiesBounds) on every linear coordinate
    for i, lo, hi in zip(layout.lin_idx.tolist(), layout.lin_lo.tolist(), layout.lin_hi.tolist()):
        if i in by_col:
            (k, g), = by_col[i]
            limit(k, base[i], g, lo, hi)
        elif not lo - DBL_EPS <= base[i] <= hi + DBL_EPS:
            return f"conf number {i} is outside its bounds for every control"
    free = np.flatnonzero(active)
    widths = hi_c[free] - lo_c[free]
    if np.any(widths <= 1e-9):
        return "a control has an empty range within bounds"
    acceptance = float(np.prod(widths))
    if acceptance < MIN_ACCEPTANCE:
        return f"Kautham's sampler accepts only {acceptance:.1%} of its draws"
    leaf_of = {}
    for li, leaf in enumerate(layout.leaves):
        for i in leaf.idx.tolist():
            leaf_of[i] = li
    controls: dict[int, dict[int, list]] = {}       # leaf -> control -> [(column, coefficient)]
    for c, k, g in terms:
        controls.setdefault(leaf_of[c], {}).setdefault(k, []).append((c, g))
    owners: dict[int, int] = {}
    for li, ks in controls.items():
        for k in ks:
            if owners.setdefault(k, li) != li:
                return f"control {k} moves two parts of the space ({layout.leaves[owners[k]].name}, " \
                       f"{layout.leaves[li].name})"
    leaves, cols, src, coef = [], [], [], []
    scale_of: dict[int, tuple[int, float]] = {}     # control -> (reduced coordinate, scale)
    j = 0                                           # index of the next reduced coordinate
    for li in sorted(controls):
        leaf = layout.leaves[li]
        pos = {i: n for n, i in enumerate(leaf.idx.tolist())}
        w = leaf.weights if leaf.weights is not None else np.ones(len(leaf.idx))
        weight = (layout.robots[leaf.robot].weight_se3[0] if leaf.kind == "R3" else 1.0)
        ks = sorted(controls[li])
        scales = []
        for k in ks:
            s = math.sqrt(sum((w[pos[c]] * g) ** 2 for c, g in controls[li][k]))
            for c, g in controls[li][k]:
                cols.append(c)
                src.append(j)
                coef.append(g / s)
            scales.append(s)
            scale_of[k] = (j, s)
            j += 1
        leaves.append(ReducedLeaf(leaf.name, tuple(ks), tuple(scales),
                                  tuple(float(lo_c[k]) for k in ks), tuple(float(hi_c[k]) for k in ks), weight))
    minor = None
    if any(k in scale_of for _, k, _ in weak):
        minor = np.zeros((layout.dim, j))
        for c, k, g in weak:
            if k in scale_of:
                jk, s = scale_of[k]
                minor[c, jk] += g / s
    return Reduction(layout, base, np.array(cols, np.intp), np.array(src, np.intp), np.array(coef),
                     leaves, acceptance, minor)


def uniform_box(problem: MotionProblem, layout: Layout) -> str | None:
    """None when Kautham's control-set sampler draws exactly OMPL's uniform sampler of the full
    space (every base position, rotation and joint parameter is one control c or 1 - c of its own,
    the position box is the OMPL bounds, the Home frame unrotated, nothing frozen), so OMPL's C++
    planners may sample it themselves; else why not (a sentence).

    Uniform parameters give a uniform box of positions and joint values, and uniform X1 X2 X3 give
    Kautham's (Kuffner's) uniformly distributed rotation, which the fixed Home rotation composed on
    the left keeps uniform, as OMPL's SO(3) sampler draws it.
    """
    cs = _control_set(problem)
    if cs is None:
        return "the control map is not a Kautham control matrix"
    if problem.frozen_controls is not None and np.any(problem.frozen_controls):
        return "some controls are frozen"
    if len(cs.bodies) != len(layout.robots):
        return "the control set and the robots differ"
    driven: dict[int, str] = {}
    for body, K, off, se3, rob in zip(cs.bodies, cs.K, cs.offsets, cs.se3, layout.robots):
        rows = list(range(6)) if se3 else []
        rows += [6 + i for i, m in enumerate(body.movable[1:]) if m]
        for i in rows:
            nz = np.flatnonzero(np.abs(K[i]) > 0)
            what = f"parameter {i} of '{body.name}'"
            if len(nz) != 1 or abs(abs(K[i, nz[0]]) - 1.0) > 1e-12 or abs(off[i] - 0.5) > 1e-12:
                return f"{what} is not one control c or 1 - c"
            if int(nz[0]) in driven:
                return f"control {int(nz[0])} drives {driven[int(nz[0])]} and {what}"
            driven[int(nz[0])] = what
        if se3:
            if not np.allclose(body.home_rotation(), np.eye(3), rtol=0.0, atol=1e-12):
                return f"the Home frame of '{body.name}' is rotated"
            lim = np.sort(body.home_limits(), axis=1) + body.home[:3, None]
            if np.any(lim[:, 1] - lim[:, 0] < 0.001) or not np.allclose(lim, rob.se3_bounds, rtol=1e-6, atol=0.0):
                return f"the base positions of '{body.name}' do not span its OMPL bounds"
    if len(driven) != cs.size:
        return "some controls drive nothing the planner moves"
    return None


@dataclass
class RowTable:
    """A slice table over the conf numbers `cols` of full rows whose other numbers are `rest`."""

    table: object                            # the world's SliceTable
    free: Callable[[list], bool | None]      # its verdict on the conf numbers at cols: True, False, None
    cols: list[int]
    rest: list[tuple[int, float]]            # (index, value) of every other conf number
    terms: list[list[tuple[int, float]]]     # per col, the (reduced coordinate, coefficient) terms
    base: list[float]                        # per col, the map's constant


def row_table(problem: MotionProblem, layout: Layout, red: "Reduction | str | None" = None) -> RowTable | None:
    """The collision world's slice table over the conf numbers the controls move, or None (no world
    table: not a robot that only translates, see collision/cspace.py, or a map that does not reduce)."""
    if problem.slice_table is None:
        return None
    red = reduce_problem(problem, layout) if red is None else red
    if isinstance(red, str):
        return None
    M = red.matrix()
    cols = np.flatnonzero(np.abs(M).max(axis=1) > 0).tolist()
    if not 1 <= len(cols) <= 3:
        return None
    E = np.zeros((layout.dim, len(cols)))
    E[cols, range(len(cols))] = 1.0
    base = red.base.copy()
    base[cols] = 0.0
    table = problem.slice_table(base, E, layout.lo[cols], layout.hi[cols])
    if table is None:
        return None
    terms: list[list[tuple[int, float]]] = [[] for _ in cols]
    for c, j, g in red._terms_py:
        terms[cols.index(c)].append((j, g))
    return RowTable(table, table.free, cols, [(i, v) for i, v in enumerate(base.tolist()) if i not in cols], terms,
                    [float(red.base[c]) for c in cols])


def reduced_free(table: RowTable) -> Callable[[list], bool | None]:
    """table.free on reduced coordinates z: the conf numbers at its cols computed as conf_list does."""
    if all(len(t) == 1 for t in table.terms):
        return table.table.on(tuple((b, t[0][0], t[0][1]) for b, t in zip(table.base, table.terms)))
    free = table.free
    spec = list(zip(table.base, table.terms))

    def on_reduced(zl: list) -> bool | None:
        out = []
        for v, ts in spec:
            for j, g in ts:
                v += g * zl[j]
            out.append(v)
        return free(out)

    return on_reduced


class ReducedSpace:
    """The OMPL space of a Reduction: RealVector leaves (weighted compound), box bounds, a codec."""

    def __init__(self, red: Reduction, lengths: dict[str, float] | None = None, *, counts: bool = False):
        self.red = red
        spaces = []
        for leaf in red.leaves:
            rv = ob.RealVectorStateSpace(len(leaf.controls))
            rv.setName(f"reduced_{leaf.name}")
            b = ob.RealVectorBounds(len(leaf.controls))
            for n, (s, lo, hi) in enumerate(zip(leaf.scales, leaf.low, leaf.high)):
                b.setLow(n, s * lo)
                b.setHigh(n, s * hi)
            rv.setBounds(b)
            spaces.append(rv)
        if len(spaces) == 1 and red.leaves[0].weight == 1.0:
            self.space = spaces[0]
        else:
            self.space = ob.CompoundStateSpace()
            for rv, leaf in zip(spaces, red.leaves):
                self.space.addSubspace(rv, float(leaf.weight))
        self._keep = spaces
        # each leaf's longest valid segment is its full leaf's: once the space is set up (by
        # SimpleSetup.setup; an earlier setup() would draw one more random projection and shift
        # OMPL's RNG stream), OMPL's validSegmentCount on reduced states is the full space's.  OMPL
        # takes fractions of a leaf's extent below 1 only: a leaf shorter than its segment length
        # (one joint moving over a small range) leaves the counting to the full rows (counts_native)
        extents = [rv.getMaximumExtent() for rv in spaces]
        fractions = [lengths[leaf.name] / e if e > 0 else math.inf
                     for e, leaf in zip(extents, red.leaves)] if lengths is not None else []
        self.counts_native = bool(fractions) and all(0.0 < f < 1.0 for f in fractions)
        self.finer = counts and bool(fractions) and not self.counts_native
        if self.finer:       # OMPL's own counting is asked for: a leaf too short for its length counts finer
            fractions = [min(f, FINEST_FRACTION) for f in fractions]
            self.counts_native = True
        if self.counts_native:
            for rv, f in zip(spaces, fractions):
                rv.setLongestValidSegmentFraction(f)
        self.si = ob.SpaceInformation(self.space)
        self.low = np.array([s * lo for leaf in red.leaves for s, lo in zip(leaf.scales, leaf.low)])
        self.high = np.array([s * hi for leaf in red.leaves for s, hi in zip(leaf.scales, leaf.high)])
        self.buf = np.zeros(red.dim)
        self._cap = _capsule(self.buf)
        self._ser = self.space.serialize
        self._deser = self.space.deserialize
        self.exact: dict[bytes, np.ndarray] = {}   # reduced states of given conf rows -> those rows

    def conf(self, state) -> np.ndarray:
        """Full conf row of a reduced OMPL state (a query's own row for its start and goal)."""
        self._ser(self._cap, state)
        q = self.exact.get(self.buf.tobytes()) if self.exact else None
        return self.red.conf(self.buf) if q is None else q.copy()

    def state(self, q: np.ndarray):
        """A new reduced OMPL state for a conf row on the control image; conf() gives q back."""
        self.buf[:] = np.clip(self.red.reduced(q), self.low, self.high)
        self.exact[self.buf.tobytes()] = np.array(q, dtype=float)
        s = self.si.allocState()
        self._deser(s, self._cap)
        return s


class ReducedMotionValidator(ob.MotionValidator):
    """checkMotion on reduced states = kauthpy's MotionChecker on the full conf rows.

    Rows travel as Python lists (conf_list), tree nodes' rows are kept, and the segment count is
    OMPL's own validSegmentCount on the reduced states (ReducedSpace with the full leaves' lengths).
    """

    def __init__(self, si: ob.SpaceInformation, rsp: ReducedSpace, checker: MotionChecker):
        super().__init__(si)
        self.rsp = rsp
        self.checker = checker
        self.known: dict[bytes, list] = {}         # states proved valid (tree nodes) -> their conf rows
        self._count = rsp.space.validSegmentCount if rsp.counts_native else None

    def _row(self, state) -> tuple[bytes, list, bool]:
        """(key, full conf row as a list, proved valid before) of a reduced state."""
        rsp = self.rsp
        rsp._ser(rsp._cap, state)
        key = rsp.buf.tobytes()
        row = self.known.get(key)
        if row is not None:
            return key, row, True
        row = rsp.exact.get(key)
        return key, (rsp.red.conf_list(rsp.buf.tolist()) if row is None else row.tolist()), False

    def checkMotion(self, s1, s2, *last):
        if last:
            raise PlannerError("the reduced space does not answer checkMotion with a last valid state")
        key1, a, _ = self._row(s1)
        key2, b, end_known = self._row(s2)
        chk = self.checker
        if not end_known and not chk.valid_list(b):
            return False
        count = self._count
        nd = count(s1, s2) if count is not None else chk.segment_count(a, b)
        if not chk.interior_valid(a, b, nd):
            return False
        self.known[key1] = a
        self.known[key2] = b
        return True


class TableMotionValidator(ob.MotionValidator):
    """checkMotion on reduced states decided by a slice table (exact verdicts on reduced
    coordinates, see collision/cspace.py), the collision world deciding what the table leaves open.

    OMPL's DiscreteMotionValidator step for step: the end state, then the interior states in
    bisection order, each counted; interpolation on the reduced coordinates, which the affine map
    carries to the full rows' own interpolation.
    """

    def __init__(self, si: ob.SpaceInformation, rsp: ReducedSpace, checker: MotionChecker, free):
        super().__init__(si)
        self.rsp = rsp
        self.checker = checker
        self.free = free
        self._count = rsp.space.validSegmentCount if rsp.counts_native else None

    def _z(self, state) -> list:
        rsp = self.rsp
        rsp._ser(rsp._cap, state)
        return rsp.buf.tolist()

    def _valid(self, zl: list) -> bool:
        v = self.free(zl)
        if v is None:
            return self.checker.valid_list(self.rsp.red.conf_list(zl))
        self.checker.counter.calls += 1
        return v

    def checkMotion(self, s1, s2, *last):
        if last:
            raise PlannerError("the reduced space does not answer checkMotion with a last valid state")
        z1, z2 = self._z(s1), self._z(s2)
        if not self._valid(z2):
            return False
        count = self._count
        conf_list = self.rsp.red.conf_list
        nd = count(s1, s2) if count is not None else self.checker.segment_count(conf_list(z1), conf_list(z2))
        if nd < 2:
            return True
        valid = self._valid
        for t in self.checker.fractions(nd):
            if not valid([a + (b - a) * t for a, b in zip(z1, z2)]):
                return False
        return True


def validity_fn(rsp: ReducedSpace, checker: MotionChecker, counter: CheckCounter, free=None):
    """State validity on reduced states: reduced bounds, then a slice table's verdict on the reduced
    coordinates when there is one (see TableMotionValidator), else bounds and is_valid of the full row.

    It holds what it needs, not `rsp`, whose SpaceInformation holds it: a cycle through C++ that
    Python's GC cannot see would leak the space (see space.ompl_validity_fn).
    """
    satisfies, ser, cap, buf, conf_list, exact = (rsp.space.satisfiesBounds, rsp._ser, rsp._cap, rsp.buf,
                                                  rsp.red.conf_list, rsp.exact)
    valid = checker.valid_list

    def check(state) -> bool:
        if not satisfies(state):
            counter.calls += 1
            return False
        ser(cap, state)
        if free is not None:
            v = free(buf.tolist())
            if v is not None:
                counter.calls += 1
                return v
        q = exact.get(buf.tobytes()) if exact else None
        return valid(conf_list(buf.tolist()) if q is None else q.tolist())

    check._buf = buf  # keep the capsule's memory alive with the callback
    return check


@dataclass
class NativeOutcome:
    """What the C++ planner returned, in full conf rows."""

    status_name: str
    solve_time: float
    path: np.ndarray | None
    exact: bool
    difference: float
    num_states: int
    table: bool = False          # did a slice table decide the states (TableMotionValidator)
    finer: bool = False          # edges counted finer than the planner's resolution (a short leaf)
    cell_size: float | None = None   # the projection's cell size (KPIECE family)
    restarts: dict = field(default_factory=dict)    # the result's restart entries (restarts.result_stats)


class ReducedProjection(CoordinateProjection):
    """KPIECE's projection on a reduced space: its first three coordinates (robot 0's position axes,
    then its joints, in the full space's units), cells of their box / 20 unless given."""

    def __init__(self, rsp: ReducedSpace, cell_size: float | None = None):
        k = min(3, rsp.red.dim)
        super().__init__(rsp.space, rsp.red.dim, np.arange(k), (rsp.high - rsp.low)[:k], cell_size)


def _build(entry: PlannerEntry, si, rsp: ReducedSpace, p: dict, layout: Layout, keep: list):
    """The C++ planner of entry on the reduced space, with the file's parameters."""
    cls = NATIVE_CLASSES.get(entry.name, entry.ompl_class)
    planner = getattr(og, cls)(si)
    rng = float(p.get("Range") or 0.0)
    # OMPL's automatic Range (Range 0 or absent) from the full space's extent, not the reduced one's
    auto = layout.max_extent * MAX_MOTION_LENGTH_AS_SPACE_EXTENT_FRACTION
    if entry.name in NATIVE_CLASSES:
        planner.setRange(rng if rng > 0 else auto)
        if cls == "RRT":
            planner.setGoalBias(float(p["Goal Bias"]))
        return planner
    apply_parameters(entry.name, cls, planner, p)     # a Range above 0 among them
    if hasattr(planner, "setRange") and not rng > 0:
        planner.setRange(auto)
    if "Cell Size" in p:
        pe = ReducedProjection(rsp, p.get("Cell Size"))
        planner.setProjectionEvaluator(pe)
        keep.append(pe)
    return planner


def run_native(entry: PlannerEntry, red: Reduction, p: dict, limit: float, problem: MotionProblem,
               layout: Layout, checker: MotionChecker, counter: CheckCounter, restarts: bool = True) -> NativeOutcome:
    """Plan with OMPL's C++ planner on the reduced space; the path comes back as full conf rows."""
    python_mv = entry.name in NATIVE_CLASSES
    rsp = ReducedSpace(red, {leaf.name: float(n) for leaf, n in zip(layout.leaves, checker.leaf_lengths)},
                       counts=not python_mv)
    si = rsp.si
    table = checker.table
    free = reduced_free(table) if table is not None else None
    mv = None
    if python_mv:
        mv = (TableMotionValidator(si, rsp, checker, free) if table is not None
              else ReducedMotionValidator(si, rsp, checker))
        si.setMotionValidator(mv)
    si.setStateValidityChecker(validity_fn(rsp, checker, counter, free))
    ss = og.SimpleSetup(si)
    start, goal = rsp.state(problem.init), rsp.state(problem.goal)
    ss.setStartAndGoalStates(start, goal)
    if isinstance(mv, ReducedMotionValidator):
        mv.known.update({k: v.tolist() for k, v in rsp.exact.items()})
    keep: list = []
    planner = _build(entry, si, rsp, p, layout, keep)
    ss.setPlanner(planner)
    trees = Trees([planner]) if applies(entry.name, restarts) else None
    try:
        try:
            ss.setup()
            counter.calls = 0
            if trees is not None:
                grow(trees, lambda: _build(entry, si, rsp, p, layout, keep), ss.getProblemDefinition(), limit)
                ps = trees.status
            else:
                ps = ss.solve(limit)
        except RuntimeError as e:  # an OMPL exception: the planner refuses a setting or this space
            raise ompl_refusal(entry, e) from None
        if trees is None:
            solve_time = float(ss.getLastPlanComputationTime())
            n = state_count(entry, ss, si)
        else:
            solve_time = trees.solve_time
            n = tree_states(trees, si)
        name = ps.getStatus().name
        path, exact, diff = None, False, math.nan
        if ss.haveSolutionPath():
            sp = ss.getSolutionPath()
            path = np.array([rsp.conf(sp.getState(i)) for i in range(sp.getStateCount())])   # ends exact
            exact = ss.haveExactSolutionPath()
            diff = float(ss.getProblemDefinition().getSolutionDifference())
        cell = float(planner.getProjectionEvaluator().getCellSizes()[0]) if keep else None
        return NativeOutcome(name, solve_time, path, exact, diff, n, table is not None, rsp.finer, cell,
                             result_stats(trees, entry.name))
    finally:
        ss.clear()
        for extra in (trees.planners[1:] if trees is not None else ()):
            extra.clear()
        if mv is not None:
            mv.rsp = mv.checker = None          # break the Python -> SpaceInformation -> validator cycle
            mv.known = mv.free = None


__all__ = ["BACKEND", "NATIVE_CLASSES", "ReducedProjection", "Reduction", "reduce_problem", "run_native", "uniform_box"]
