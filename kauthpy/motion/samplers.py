"""Kautham's control-space samplers: draw controls in [0,1]^p, map them to conf rows.

Kautham (src/planner/omplg/omplplanner.cpp) installs two samplers: KauthamStateSampler (uniform
controls, frozen "PMD" controls reset to 0.5, up to 100 draws until the sample is within bounds)
and KauthamValidStateSampler (random / Halton / SDK / Gaussian sequences, one draw, then the
validity test).  Planners therefore only explore the image of the control map.  The sequences
below follow Kautham's src/sampling/ code; every random number comes from a numpy Generator.
"""

from __future__ import annotations

import math

import numpy as np
from ompl import base as ob

from kauthpy.motion.problem import MotionProblem
from kauthpy.motion.space import Layout, MotionChecker, StateCodec

MAX_TRIALS = 100  # Kautham: draws to get a within-bounds sample / a near sample
BLOCK_MIN, BLOCK_MAX = 8, 64  # control vectors StateSampler maps per numpy call (adaptive)
GAUSSIAN_SIGMA = 0.1  # Kautham KauthamValidStateSampler
SDK_LEVEL = 3  # Kautham KauthamValidStateSampler
SAMPLER_NAMES = {0: "random", 1: "halton", 2: "sdk", 3: "gaussian"}


# ----------------------------------------------------------------------------------------------
# the random numbers


class UniformStream:
    """The doubles a numpy Generator's random() returns, drawn from it a block at a time.

    random() / random(n) / random((m, p)) hand out exactly the numbers the Generator itself would
    (its doubles form one sequence however they are grouped), so planners and samplers sharing a
    stream draw what they drew from the Generator.  `pos` counts the doubles handed out; `peek`
    reads ahead without consuming, which lets StateSampler map many control vectors in one call.
    Other methods (integers, normal, uniform) go to the Generator itself, past what the stream has
    already drawn.
    """

    BLOCK = 2048

    def __init__(self, rng: np.random.Generator):
        self.rng = rng
        self._buf = np.empty(0)
        self._head = 0
        self._base = 0

    @property
    def pos(self) -> int:
        """Doubles handed out so far."""
        return self._base + self._head

    def _ensure(self, n: int) -> None:
        avail = len(self._buf) - self._head
        if avail < n:
            more = self.rng.random(max(self.BLOCK, n - avail))
            self._buf = np.concatenate([self._buf[self._head:], more])
            self._base += self._head
            self._head = 0

    def random(self, size=None):
        """Like Generator.random: a float, or an array of the given size/shape."""
        if size is None:
            if self._head >= len(self._buf):
                self._ensure(1)
            v = self._buf[self._head]
            self._head += 1
            return float(v)
        if isinstance(size, (int, np.integer)) or np.isscalar(size):
            n = int(size)
            shape = (n,)
        else:
            shape = tuple(int(x) for x in size)
            n = math.prod(shape)
        self._ensure(n)
        out = self._buf[self._head:self._head + n].reshape(shape).copy()
        self._head += n
        return out

    def skip(self, n: int) -> None:
        """Consume n doubles."""
        self._ensure(n)
        self._head += n

    def peek(self, n: int) -> np.ndarray:
        """The next n doubles, not consumed (a view: do not write)."""
        self._ensure(n)
        return self._buf[self._head:self._head + n]

    def __getattr__(self, name):
        if name.startswith("_") or name == "rng":     # not set yet (copy, unpickling): no recursion
            raise AttributeError(name)
        return getattr(self.rng, name)


def as_stream(rng) -> UniformStream:
    """rng itself if it is a UniformStream, else a stream over the Generator."""
    return rng if isinstance(rng, UniformStream) else UniformStream(rng)


# ----------------------------------------------------------------------------------------------
# the control map


class ControlMap:
    """Controls -> conf row with frozen controls at 0.5 and Kautham's within-bounds test."""

    def __init__(self, problem: MotionProblem, layout: Layout):
        self.p = problem.num_controls
        self.frozen = (np.flatnonzero(problem.frozen_controls) if problem.frozen_controls is not None
                       else np.zeros(0, dtype=np.intp))
        self._to_conf = problem.controls_to_conf
        self._within = problem.controls_within_bounds
        self._to_conf_batch = getattr(problem, "controls_to_conf_batch", None)
        self._within_batch = getattr(problem, "controls_within_bounds_batch", None)
        self.layout = layout

    def freeze(self, c: np.ndarray) -> np.ndarray:
        """Reset the frozen controls of c to 0.5 (in place) and return c."""
        if len(self.frozen):
            c[self.frozen] = 0.5
        return c

    def conf(self, c: np.ndarray) -> np.ndarray:
        """The conf row of control vector c."""
        return np.asarray(self._to_conf(c), dtype=float)

    def within(self, c: np.ndarray) -> bool:
        """Kautham's getwithinbounds of a control vector (True when the problem does not say)."""
        return self._within is None or bool(self._within(c))

    def within_bounds(self, c: np.ndarray, q: np.ndarray) -> bool:
        """Kautham's getwithinbounds (when the problem gives it) and the OMPL bounds of q."""
        return self.within(c) and self.layout.in_bounds(q)

    @property
    def batched(self) -> bool:
        """Whether the problem maps many control vectors in one call."""
        return self._to_conf_batch is not None

    def conf_batch(self, C: np.ndarray) -> np.ndarray:
        """conf of every row of C (m, p): one call when the problem has a batch map."""
        if self._to_conf_batch is not None:
            return np.asarray(self._to_conf_batch(C), dtype=float)
        return np.array([self.conf(c) for c in C]).reshape(len(C), self.layout.dim)

    def within_bounds_batch(self, C: np.ndarray, Q: np.ndarray) -> np.ndarray:
        """within_bounds of every (row of C, row of Q) pair, as an (m,) bool array."""
        if self._within is None:
            ok = np.ones(len(C), dtype=bool)
        elif self._within_batch is not None:
            ok = np.asarray(self._within_batch(C), dtype=bool).copy()
        else:
            ok = np.array([bool(self._within(c)) for c in C], dtype=bool)
        if ok.any():
            ok &= np.asarray(self.layout.in_bounds(Q), dtype=bool) if len(Q) > 16 else \
                np.array([self.layout.in_bounds_list(q) for q in Q.tolist()], dtype=bool)
        return ok


# ----------------------------------------------------------------------------------------------
# low-dispersion sequences


def _primes(n: int) -> list[int]:
    """The first n primes (Burkardt's prime(1..n))."""
    out: list[int] = []
    k = 2
    while len(out) < n:
        if all(k % p for p in out if p * p <= k):
            out.append(k)
        k += 1
    return out


class HaltonSequence:
    """Burkardt's Halton sequence as Kautham uses it: bases 2, 3, 5, ..., seed 0, leap 1.

    Kautham starts at step 0 (the all-zero point) and keeps a process-global step; here each
    sequence owns its step, starting at `start` (the planner draws it from the seed).
    """

    def __init__(self, dim: int, start: int = 0):
        self.bases = _primes(dim)
        self.step = int(start)

    def point(self, step: int) -> np.ndarray:
        """Element `step` of the sequence."""
        r = np.zeros(len(self.bases))
        for i, base in enumerate(self.bases):
            s = step
            inv = 1.0 / base
            v = 0.0
            while s:
                v += (s % base) * inv
                inv /= base
                s //= base
            r[i] = v
        return r

    def next(self, rng: np.random.Generator | None = None) -> np.ndarray:
        """The next point in [0,1)^dim."""
        r = self.point(self.step)
        self.step += 1
        return r


def _prime_factors(x: int) -> list[int]:
    """Prime factors in ascending order (Kautham TMat::prime_factorization)."""
    out = []
    c = x
    while c % 2 == 0 and c > 1:
        out.append(2)
        c //= 2
    i = 3
    while i <= np.sqrt(c) + 1:
        if c % i == 0:
            out.append(i)
            c //= i
        else:
            i += 2
    if c > 1:
        out.append(c)
    return out


def _t_prime(p: int) -> np.ndarray:
    """Kautham's binary matrix for one prime factor."""
    if p == 2:
        return np.array([[1, 0], [1, 1]], dtype=np.int64)
    if p == 3:
        return np.array([[1, 0, 0], [0, 1, 0], [1, 1, 1]], dtype=np.int64)
    return _compose(_prime_factors(p + 1))[:p, :p]


def _compose(factors: list[int]) -> np.ndarray:
    """Kautham TMat::compose: Kronecker product of the factor matrices (nonzero pattern of the left)."""
    m = _t_prime(factors[0])
    for f in factors[1:]:
        m = np.kron((m != 0).astype(np.int64), _t_prime(f))
    return m


def sdk_t_matrix(dim: int) -> np.ndarray:
    """Kautham's T_d (TMat::createTd): for a prime d > 3 the top-left block of T_{d+1}."""
    if dim == 1:
        return np.ones((1, 1), dtype=np.int64)  # Kautham reads uninitialised memory for d = 1
    factors = _prime_factors(dim)
    if len(factors) == 1 and dim not in (2, 3):
        return _compose(_prime_factors(dim + 1))[:dim, :dim]
    return _compose(factors)


class SDKSequence:
    """Kautham's SDK ("Sukharev grid") deterministic sequence, level M (Kautham uses 3).

    My reading of src/sampling/{sequence,tmat,wmat,sdksample}.cpp: the unit cube is split into
    2^M cells per axis.  Sample number k (k mod 2^(d*M)) is written in base 2^d, digits D_0 (least
    significant) .. D_{M-1}; each digit, as a d-bit column, is multiplied by the binary matrix T_d
    (mod 2), and digit D_j becomes bit M-1-j of every cell coordinate (the least significant digit
    decides the coarsest split, a base-2^d van der Corput order, so consecutive samples spread over
    the whole cube).  The sample is a uniform random point inside that cell (Kautham's d_rand).
    After 2^(d*M) samples the cell order repeats.
    """

    def __init__(self, dim: int, level: int = SDK_LEVEL, start: int = 0):
        self.dim = dim
        self.level = level
        self.T = sdk_t_matrix(dim)
        self.cells = 1 << (dim * level)
        self.index = int(start)
        self.size = 1.0 / (1 << level)

    def cell(self, k: int) -> np.ndarray:
        """Integer cell coordinates (each in [0, 2^M)) of sample number k."""
        k %= self.cells
        mask = (1 << self.dim) - 1
        out = np.zeros(self.dim, dtype=np.int64)
        for j in range(self.level):
            digit = (k >> (j * self.dim)) & mask
            bits = np.array([(digit >> i) & 1 for i in range(self.dim)], dtype=np.int64)
            out += ((self.T @ bits) % 2) << (self.level - 1 - j)
        return out

    def next(self, rng: np.random.Generator) -> np.ndarray:
        """The next sample: a random point in the next cell."""
        c = self.cell(self.index)
        self.index += 1
        return (c + rng.random(self.dim)) * self.size


# ----------------------------------------------------------------------------------------------
# samplers on conf rows


class StateSampler:
    """Kautham's KauthamStateSampler in numpy: conf rows from uniform controls.

    sample_uniform maps control vectors a block at a time: it reads the next doubles of its stream
    ahead (UniformStream.peek), at the stride its recent calls came at (the planner may draw other
    numbers between samples, e.g. RRT's goal-bias test), maps the block in one call and hands rows
    out while the stream is where the block expected; any other position maps a new block.  Every
    sample is the one the row-by-row draw would give at that point of the stream.
    """

    def __init__(self, cmap: ControlMap, rng):
        self.cmap = cmap
        self.rng = as_stream(rng)
        self.layout = cmap.layout
        self._start = -1        # stream position of the block's first control vector
        self._stride = cmap.p   # doubles between the block's control vectors
        self._Q: list = []      # the block's conf rows (arrays)
        self._ok: list = []     # ... and their within-bounds verdicts
        self._last = None       # stream position of the last control vector handed out
        self._size = BLOCK_MIN

    def draw(self) -> tuple[np.ndarray, np.ndarray]:
        """One uniform control vector (frozen reset) and its conf row."""
        c = self.cmap.freeze(self.rng.random(self.cmap.p))
        return c, self.cmap.conf(c)

    def _block(self, pos: int) -> None:
        p = self.cmap.p
        gap = pos - self._last if self._last is not None else p
        stride = gap if p <= gap <= 8 * p + 8 else p
        # without a batch map a block would map rows one by one anyway: one row, no waste
        m = self._size if self.cmap.batched else 1
        idx = (np.arange(m) * stride)[:, None] + np.arange(p)
        C = self.rng.peek(int(idx[-1, -1]) + 1)[idx]
        self.cmap.freeze(C.T)                      # frozen controls reset, column-wise
        Q = self.cmap.conf_batch(C)
        self._ok = self.cmap.within_bounds_batch(C, Q).tolist()
        self._Q = list(Q)
        self._start, self._stride = pos, stride

    def _next(self) -> tuple[np.ndarray, bool]:
        """The conf row of the control vector at the stream's position, its verdict; consumes it."""
        st = self.rng
        pos = st.pos
        k, r = divmod(pos - self._start, self._stride) if self._start >= 0 else (0, 1)
        if r or not 0 <= k < len(self._Q):
            if self._start >= 0:   # used up: map more next time; else the stride changed: fewer
                used_up = r == 0 and k == len(self._Q)
                self._size = min(BLOCK_MAX, self._size * 2) if used_up else max(BLOCK_MIN, self._size // 2)
            self._block(pos)
            k = 0
        q, ok = self._Q[k], self._ok[k]
        st.skip(self.cmap.p)
        self._last = pos
        return q, ok

    def sample_uniform(self) -> np.ndarray:
        """A conf row; up to 100 draws until within bounds (else the last draw, as Kautham)."""
        for _ in range(MAX_TRIALS):
            q, ok = self._next()
            if ok:
                break
        return q

    def sample_uniform_near(self, near: np.ndarray, distance: float) -> np.ndarray:
        """A conf row within `distance` of near: a uniform draw steered toward near.

        Kautham rejection-samples uniform controls until one falls within distance (up to 100
        tries, else near itself); beyond two controls that almost never succeeds, so kauthpy uses
        Kautham's own centre-sample steering instead (on the control set for affine control maps).
        """
        return self.sample_center(near, distance)

    def sample_gaussian(self, mean: np.ndarray, std_dev: float) -> np.ndarray:
        """Near-sample within |N(0, std_dev)| of mean (Kautham leaves this unimplemented)."""
        return self.sample_uniform_near(mean, abs(self.rng.normal(0.0, std_dev)) + 1e-12)

    def sample_center(self, center: np.ndarray, threshold: float, metric=None) -> np.ndarray:
        """Kautham's setCenterSample branch: a state at most U*threshold from center, toward a random draw.

        metric(a, b) measures the draw's distance to center (default: OMPL's; Kautham's PRM bounce
        measures it with KauthamConfigMetric).
        """
        dist_fn = self.layout.distance if metric is None else metric
        fraction = 1.0
        for trial in range(MAX_TRIALS):
            c, q = self.draw()
            dist = dist_fn(q, center)
            if trial == 0:
                fraction = min(1.0, self.rng.random() * threshold / dist) if dist > 0 else 1.0
            s = self.layout.interpolate(center, q, fraction)
            if self.layout.in_bounds(s):
                return s
            fraction -= fraction / MAX_TRIALS
        return np.array(center, dtype=float)


class KauthamConfigMetric:
    """Kautham's WorkSpace::distanceBetweenSamples(CONFIGSPACE) between two conf rows.

    The square root of the sum, over robots, of (rho_t x |position difference|)^2 and of
    (link weight x joint difference)^2 with the raw link weights (not OMPL's rescaled ones).
    Kautham's SE3Conf::getDistance2 sets the quaternion dot product to +-1 before its acos, so its
    rotation term is always 0: kept, since it sets the step length of the PRM's bounce motions.
    """

    def __init__(self, layout: Layout):
        self.pos = [(tuple(p.tolist()), float(rt)) for p, rt in zip(layout.pos_idx, layout.rho_t)]
        self.joints = []
        leaves = [leaf for leaf in layout.leaves if leaf.kind == "Rn"]
        for leaf in leaves:
            raw = np.asarray(layout.robots[leaf.robot].joint_weights, dtype=float).tolist()
            self.joints.append((leaf.idx.tolist(), raw))

    def __call__(self, a: np.ndarray, b: np.ndarray) -> float:
        al = a.tolist() if isinstance(a, np.ndarray) else list(a)
        bl = b.tolist() if isinstance(b, np.ndarray) else list(b)
        s = 0.0
        for (i, j, k), rt in self.pos:
            dx, dy, dz = al[i] - bl[i], al[j] - bl[j], al[k] - bl[k]
            s += rt * rt * (dx * dx + dy * dy + dz * dz)
        for idx, w in self.joints:
            for i, wi in zip(idx, w):
                d = (al[i] - bl[i]) * wi
                s += d * d
        return math.sqrt(s)


class ValidSampler:
    """Kautham's KauthamValidStateSampler: 0 random, 1 Halton, 2 SDK (level 3), 3 Gaussian, else random."""

    def __init__(self, cmap: ControlMap, checker: MotionChecker, rng: np.random.Generator, kind: int = 0,
                 *, sigma: float = GAUSSIAN_SIGMA, gaussian_kernel: str = "kautham", attempts: int = MAX_TRIALS):
        self.cmap = cmap
        self.checker = checker
        self.kind = int(kind) if int(kind) in SAMPLER_NAMES else 0
        self.sigma = sigma
        self.kernel = gaussian_kernel
        self.attempts = attempts
        p = cmap.p
        start = int(rng.integers(0, 1 << 16))
        self.rng = as_stream(rng)
        self.near_sampler = StateSampler(cmap, self.rng)
        self.sequence = {1: HaltonSequence(p, start), 2: SDKSequence(p, SDK_LEVEL, start)}.get(self.kind)

    @property
    def name(self) -> str:
        """random | halton | sdk | gaussian."""
        return SAMPLER_NAMES[self.kind]

    def _controls(self) -> np.ndarray:
        if self.sequence is not None:
            return self.sequence.next(self.rng)
        return self.rng.random(self.cmap.p)

    def _gaussian_pair(self, c1: np.ndarray) -> np.ndarray:
        """Second draw around c1: Kautham's 'Gaussian' is uniform in +-sigma, redrawn until in [0,1]."""
        if self.kernel == "normal":
            c2 = c1 + self.rng.normal(0.0, self.sigma, c1.shape)
            return np.clip(c2, 0.0, 1.0)
        c2 = c1 + 2 * self.sigma * (self.rng.random(c1.shape) - 0.5)
        bad = (c2 < 0.0) | (c2 > 1.0)
        while bad.any():
            c2[bad] = c1[bad] + 2 * self.sigma * (self.rng.random(int(bad.sum())) - 0.5)
            bad = (c2 < 0.0) | (c2 > 1.0)
        return c2

    def sample(self) -> tuple[np.ndarray, bool]:
        """(conf row, valid): one draw of the chosen sequence (Gaussian: up to `attempts` pairs)."""
        cmap = self.cmap
        if self.kind != 3:
            c = cmap.freeze(self._controls())
            q = cmap.conf(c)
            if not cmap.within(c):
                return q, False
            return q, self.checker.valid(q)
        q1 = q2 = None
        for _ in range(self.attempts):
            c1 = cmap.freeze(self.rng.random(cmap.p))
            c2 = cmap.freeze(self._gaussian_pair(c1))
            q1, q2 = cmap.conf(c1), cmap.conf(c2)
            v1, v2 = self.checker.valid(q1), self.checker.valid(q2)
            if v1 != v2:
                return (q2 if v2 else q1), True
        return q1, False

    def sample_near(self, near: np.ndarray, distance: float) -> tuple[np.ndarray, bool]:
        """A valid conf row within distance of near, up to `attempts` tries (see sample_uniform_near)."""
        q = np.array(near, dtype=float)
        for _ in range(self.attempts):
            q = self.near_sampler.sample_center(near, distance)
            if self.checker.valid(q):
                return q, True
        return q, False


# ----------------------------------------------------------------------------------------------
# OMPL adapters


class OmplStateSampler(ob.StateSampler):
    """StateSampler subclass OMPL can call; writes kauthpy's samples into OMPL states."""

    def __init__(self, space: ob.StateSpace, sampler: StateSampler, codec: StateCodec):
        super().__init__(space)
        self.sampler = sampler
        self.codec = codec

    def sampleUniform(self, state):
        self.codec.write(self.sampler.sample_uniform(), state)

    def sampleUniformNear(self, state, near, distance):
        self.codec.write(self.sampler.sample_uniform_near(self.codec.read(near), distance), state)

    def sampleGaussian(self, state, mean, std_dev):
        self.codec.write(self.sampler.sample_gaussian(self.codec.read(mean), std_dev), state)


class OmplValidStateSampler(ob.ValidStateSampler):
    """ValidStateSampler subclass OMPL can call; installed with setValidStateSamplerAllocator."""

    def __init__(self, si: ob.SpaceInformation, sampler: ValidSampler, codec: StateCodec):
        super().__init__(si)
        self.setName(f"kauthpy {sampler.name} sampler")
        self.sampler = sampler
        self.codec = codec

    def sample(self, state):
        q, ok = self.sampler.sample()
        self.codec.write(q, state)
        return ok

    def sampleNear(self, state, near, distance):
        q, ok = self.sampler.sample_near(self.codec.read(near), distance)
        self.codec.write(q, state)
        return ok


def state_sampler_hook_available(space: ob.StateSpace) -> bool:
    """Whether this OMPL build binds StateSpace.setStateSamplerAllocator (2.0.1 does not)."""
    return hasattr(space, "setStateSamplerAllocator")


def install_samplers(space: ob.StateSpace, si: ob.SpaceInformation, state_sampler: StateSampler,
                     valid_sampler: ValidSampler, dim: int) -> dict[str, bool]:
    """Install the control-space samplers into OMPL where the bindings allow; report what took."""
    keep: list = []  # the adapters OMPL got; the allocator closures keep them alive

    def alloc_valid(si_):
        s = OmplValidStateSampler(si_, valid_sampler, StateCodec(space, dim))
        keep.append(s)
        return s

    si.setValidStateSamplerAllocator(alloc_valid)
    installed = {"valid_state_sampler": True, "state_sampler": False}
    if state_sampler_hook_available(space):
        def alloc_state(space_):
            s = OmplStateSampler(space_, state_sampler, StateCodec(space, dim))
            keep.append(s)
            return s
        space.setStateSamplerAllocator(alloc_state)
        installed["state_sampler"] = True
    return installed

