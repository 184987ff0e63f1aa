"""kauthpy's ParamSet: every Kautham planner parameter with its type, default, valid range and setter.

Keys are Kautham's exact strings.  A key may be written with or without its leading underscore
(the demos write `Simplify Solution` for `_Simplify Solution`).  Defaults are Kautham's; where
Kautham takes OMPL's value the number here is OMPL 2.0.1's (tests/test_motion_params.py checks
them against the OMPL getters).  A default of None means "computed at setup" (RRT*'s automatic
Range, KPIECE's projection cell size).
"""

from __future__ import annotations

import math
import sys
import warnings
from collections.abc import Mapping
from dataclasses import dataclass

from kauthpy.errors import PlannerError
from kauthpy.formats.xmlio import decimal

INF = math.inf
MAX_TIME = 1e6      # seconds (11 days): OMPL's deadline overflows for huge limits and stops at once


class KauthpyWarning(UserWarning):
    """Something kauthpy accepted but ignored or changed (Kautham prints these and carries on)."""


@dataclass(frozen=True)
class ParamSpec:
    """One planner parameter: type, Kautham's default, valid range and the setter it drives."""

    key: str
    default: float | None
    lo: float = -INF
    hi: float = INF
    kind: str = "float"  # float | int | bool
    setter: str | None = None  # OMPL method (C++ planners) or kauthpy planner attribute
    doc: str = ""
    lo_open: bool = False
    soft_hi: float = INF  # above it: refused when set by a user (strict), a warning when a file says so

    def range_text(self) -> str:
        """The valid range as text, e.g. '(0, inf)' or '{0, 1}'."""
        if self.kind == "bool":
            return "{0, 1}" if self.lo < self.hi else f"{{{self.lo:g}}}"
        if self.lo == self.hi:
            return f"{{{self.lo:g}}}"
        left = "(" if self.lo_open or self.lo == -INF else "["
        right = ")" if self.hi == INF else "]"
        kind = " integer" if self.kind == "int" else ""

        def text(v: float) -> str:
            return f"{int(v):d}" if self.kind == "int" and math.isfinite(v) else f"{v:g}"
        return f"{left}{text(self.lo)}, {text(self.hi)}{right}{kind}"

    def coerce(self, raw: object, planner: str) -> float:
        """The value as a float, or PlannerError naming the key, the value and the valid range."""
        if isinstance(raw, str):                # as a file reads it: ASCII decimals only ('1_0' is no number)
            v = decimal(raw)
            v = math.nan if v is None else v
        else:
            try:
                v = float(raw)  # type: ignore[arg-type]
            except (TypeError, ValueError):
                v = math.nan
        ok = math.isfinite(v)
        if ok and self.kind in ("int", "bool") and v != int(v):
            ok = False
        if ok:
            ok = (v > self.lo if self.lo_open else v >= self.lo) and v <= self.hi
        if not ok:
            raise PlannerError(f"{planner}: parameter {self.key!r} = {raw!r} is not valid; "
                               f"valid range {self.range_text()}" + (f" ({self.doc})" if self.doc else ""))
        return v


MAX_BATCH = 10_000         # BIT*'s batches run whole: larger ones ignore the time limit for long
MAX_SAMPLES = 1_000_000    # FMT*'s samples, drawn up front
DBL_EPSILON = sys.float_info.epsilon


UINT_MAX = 2 ** 32 - 1      # OMPL's unsigned int setters take no more


def _p(key, default, lo=-INF, hi=INF, kind="float", setter=None, doc="", lo_open=False,
       soft_hi=INF) -> ParamSpec:
    if kind == "int":
        hi = min(hi, UINT_MAX)
    return ParamSpec(key, default, lo, hi, kind, setter, doc, lo_open, soft_hi)


def _bool(key, default, setter=None, doc="", only=None) -> ParamSpec:
    lo, hi = (0.0, 1.0) if only is None else (only, only)
    return ParamSpec(key, default, lo, hi, "bool", setter, doc)


COMMON = (
    _p("_Max Planning Time", 10.0, 0.0, MAX_TIME, setter="time_limit", lo_open=True,
       doc="seconds given to the planner's solve"),
    _p("_Speed Factor", 1.0, 0.0, INF, doc="GUI animation speed; no planning effect"),
    _p("_Simplify Solution", 2.0, doc="0 none, 1 B-spline smoothing, any other value shortcut + smooth"),
    _bool("_Incremental (0/1)", 0.0, doc="1 keeps the planner data between solves (not kept by kauthpy)"),
    _p("_Cspace Drawn", 0.0, 0.0, INF, "int", doc="GUI: robot whose C-space is drawn"),
    _bool("_Path Drawn (0/1)", 1.0, doc="GUI: draw the path"),
)

RANGE = _p("Range", 0.05, 0.0, INF, setter="setRange", lo_open=True, doc="maximum motion length per step")
GOAL_BIAS = _p("Goal Bias", 0.05, 0.0, 1.0, setter="setGoalBias", doc="probability of sampling the goal")
SAMPLER = _p("Sampler 0(r) 1(h) 2(sdk) 3(g)", 0.0, 0.0, INF, "int", setter="sampler",
             doc="0 random, 1 Halton, 2 SDK, 3 Gaussian, >= 4 random")
CELL_SIZE = _p("Cell Size", None, -INF, INF, setter="cell_size",
               doc="projection cell size of every dimension; <= 0 keeps the projection's own")

PRM_KEYS = (
    _p("MinGrowTime", 0.4, 0.0, INF, setter="min_grow_time", doc="seconds per grow phase; below 0.2 raised to 0.2"),
    _p("MinExpandTime", 0.2, 0.0, INF, setter="min_expand_time", doc="seconds per expand phase"),
    SAMPLER,
    _p("DistanceThreshold", 10.0, 0.0, INF, setter="distance_threshold", lo_open=True,
       doc="connect milestones of different components closer than this"),
    _p("BounceDistanceThreshold", 10.0, setter="bounce_distance",
       doc="bounce targets within this distance of the milestone, in Kautham's configuration-space metric "
           "(rho_t x position and weighted joints, root of the sum of squares); <= 0 uniform over the space"),
    _p("BounceSteps", 5.0, 1.0, INF, "int", setter="bounce_steps",
       doc="accepted, no effect: Kautham's solve bounces 5 states (ompl's MAX_RANDOM_BOUNCE_STEPS) whatever it is"),
    _p("MaxNearestNeighbors", 10.0, 1.0, INF, "int", setter="setMaxNearestNeighbors",
       doc="k for neighbour connection"),
)

PRMSTAR_KEYS = tuple(s for s in PRM_KEYS if s.key not in ("DistanceThreshold", "MaxNearestNeighbors"))

KPIECE_KEYS = (
    RANGE, GOAL_BIAS,
    _p("maxNumSteps", 4.0, 1.0, INF, "int", setter="max_num_steps",
       doc="Kautham's multi-step expansion; OMPL's KPIECE1 has none, so it has no effect"),
    _p("failedExpansionScoreFactor", 0.5, DBL_EPSILON, 1.0, setter="setFailedExpansionCellScoreFactor",
       doc="OMPL refuses values below machine epsilon"),
    CELL_SIZE,
)

AUTO_RANGE = _p("Range", None, 0.0, INF, setter="setRange",
                doc="maximum motion length; 0 = OMPL's automatic 0.2 x extent")

BKPIECE_KEYS = (
    AUTO_RANGE,
    _p("BorderFraction", 0.9, DBL_EPSILON, 1.0, setter="setBorderFraction",
       doc="share of time spent on the border; OMPL refuses values below machine epsilon"),
    _p("FailedExpansionScoreFactor", 0.5, DBL_EPSILON, 1.0, setter="setFailedExpansionCellScoreFactor",
       doc="OMPL refuses values below machine epsilon"),
    _p("MinValidPathFraction", 0.5, DBL_EPSILON, 1.0, setter="setMinValidPathFraction",
       doc="OMPL refuses values below machine epsilon"),
    CELL_SIZE,
)

LBKPIECE_KEYS = tuple(s for s in BKPIECE_KEYS if s.key != "FailedExpansionScoreFactor")

_NOT_IN_KAUTHPY = "not implemented by kauthpy's RRT* (OMPL's cannot sample the control set on this wheel)"
RRTSTAR_KEYS = (
    _p("Range", None, 0.0, INF, setter="range", doc="maximum motion length; 0 = OMPL's automatic 0.2 x extent"),
    GOAL_BIAS,
    _bool("Use K-Nearest (0/1)", 1.0, "k_nearest"),
    _p("Rewire Factor", 1.1, 0.0, INF, setter="rewire_factor", lo_open=True),
    _bool("Delay CC (0/1)", 1.0, "delay_cc"),
    _bool("Pruning (0/1)", 0.0, only=0.0, doc=_NOT_IN_KAUTHPY),
    _p("Prune Threshold", 0.05, 0.0, 1.0, doc="only used with pruning"),
    _bool("Pruned Measure (0/1)", 0.0, only=0.0, doc=_NOT_IN_KAUTHPY),
    _bool("Informed Sampling (0/1)", 0.0, only=0.0, doc=_NOT_IN_KAUTHPY),
    _bool("Sample Rejection (0/1)", 0.0, only=0.0, doc=_NOT_IN_KAUTHPY),
    _bool("New State Rejection (0/1)", 0.0, only=0.0, doc=_NOT_IN_KAUTHPY),
    _bool("Admissible Cost2Come (0/1)", 1.0, doc="only used with pruning or informed sampling"),
    _bool("Focus Search (0/1)", 0.0, only=0.0, doc=_NOT_IN_KAUTHPY),
    _p("Num Sampling Attempts", 100.0, 0.0, INF, "int", doc="only used with informed or rejection sampling"),
    _p("Optimize dist(0)/clear(1)", 0.0, 0.0, 0.0, "int",
       doc="only path length: a MotionProblem has no clearance function"),
)

BITSTAR_KEYS = (
    _p("Rewire Factor", 1.1, 0.0, INF, setter="setRewireFactor", lo_open=True),
    _p("Samples Per Batch", 100.0, 1.0, INF, "int", setter="setSamplesPerBatch", soft_hi=MAX_BATCH,
       doc="samples added per batch; BIT* looks at its time limit only between batches (10,000 on the UR5 "
           "already run 1.3 s past a 1 s limit, 100,000 for minutes)"),
    _bool("Use K-Nearest (0/1)", 1.0, "setUseKNearest"),
    _bool("Pruning (0/1)", 1.0, "setPruning"),
    _p("Prune Threshold Fraction", 0.05, 0.0, 1.0, setter="setPruneThresholdFraction"),
    _bool("Just In Time Sampling (0/1)", 0.0, "setJustInTimeSampling"),
    _bool("Drop Samples On Prune (0/1)", 0.0, "setDropSamplesOnPrune"),
    _bool("Stop On Solution Improvement (0/1)", 0.0, "setStopOnSolnImprovement"),
)

FMT_KEYS = (
    _p("Num Samples", 1000.0, 1.0, INF, "int", setter="setNumSamples", soft_hi=MAX_SAMPLES,
       doc="samples FMT* draws before it searches (a million already take GBs of memory)"),
    _bool("Nearest K (0/1)", 1.0, "setNearestK"),
    _p("Radius Multiplier", 1.1, 1.0, INF, setter="setRadiusMultiplier",
       doc="at least 1: below it FMT* gives up its completeness, and OMPL 2.0.1's FMT crashes the process "
           "(measured from 0.3 down on the UR5, 0.15 on the s-passage)"),
    _bool("Cache CC (0/1)", 1.0, "setCacheCC"),
    _bool("Heuristics (0/1)", 0.0, "setHeuristics"),
    _bool("Extended FMT (0/1)", 1.0, "setExtendedFMT"),
)

PLANNER_KEYS: dict[str, tuple[ParamSpec, ...]] = {
    "omplRRT": (RANGE, GOAL_BIAS),
    "omplRRTConnect": (RANGE,),
    "omplLazyRRT": (RANGE, GOAL_BIAS),
    "omplRRTStar": RRTSTAR_KEYS,
    "omplPRM": PRM_KEYS,
    "omplPRMstar": PRMSTAR_KEYS,
    "omplKPIECE": KPIECE_KEYS,
    "omplBKPIECE": BKPIECE_KEYS,
    "omplLBKPIECE": LBKPIECE_KEYS,
    "omplBITstar": BITSTAR_KEYS,
    "omplFMT": FMT_KEYS,
}


def param_specs(planner: str) -> dict[str, ParamSpec]:
    """All parameters of a planner (common ones first), keyed by Kautham's exact string."""
    try:
        own = PLANNER_KEYS[planner]
    except KeyError:
        raise PlannerError(f"no parameter table for planner {planner!r}") from None
    return {s.key: s for s in COMMON + own}


def defaults(planner: str) -> dict[str, float | None]:
    """Kautham's default value of every parameter of a planner."""
    return {k: s.default for k, s in param_specs(planner).items()}


def canonical_key(key: str, specs: Mapping[str, ParamSpec]) -> str | None:
    """The table's own spelling of a parameter key ('Range' for ' _Range'), or None when it has none."""
    k = key.strip()
    if k in specs:
        return k
    alt = k[1:] if k.startswith("_") else "_" + k
    return alt if alt in specs else None


def resolve_params(planner: str, given: Mapping[str, object] | None, *, strict: bool = False,
                   stacklevel: int = 2) -> dict[str, float | None]:
    """Effective parameters: defaults overridden by `given` (Kautham keys, with or without '_').

    Out-of-range or non-numeric values raise PlannerError.  Unknown keys raise PlannerError when
    strict (programmatic / CLI use) and otherwise warn (KauthpyWarning) and are ignored, as
    Kautham ignores them when it reads a problem file.
    """
    specs = param_specs(planner)
    out = {k: s.default for k, s in specs.items()}
    unknown = []
    for key, raw in (given or {}).items():
        canon = canonical_key(str(key), specs)
        if canon is None:
            unknown.append(str(key))
            continue
        spec = specs[canon]
        try:
            out[canon] = spec.coerce(raw, planner)
        except PlannerError as exc:
            exc.parameter = str(key)            # the key as given: where it came from can be told
            raise
        if out[canon] > spec.soft_hi:
            msg = (f"{planner}: parameter {spec.key!r} = {raw!r} is above {spec.soft_hi:g}: {spec.doc}")
            if strict:
                exc = PlannerError(msg)
                exc.parameter = str(key)
                raise exc
            warnings.warn(msg, KauthpyWarning, stacklevel=stacklevel)
    if unknown:
        valid = ", ".join(repr(k) for k in specs)
        msg = f"{planner}: unknown parameter(s) {', '.join(repr(k) for k in unknown)}; valid keys: {valid}"
        if strict:
            raise PlannerError(msg)
        warnings.warn(msg + " (ignored)", KauthpyWarning, stacklevel=stacklevel)
    return out


MIN_RANGE = 1e-9    # of the space's extent: OMPL refuses edge resolutions below its double epsilon


def check_range(planner: str, value: float | None, extent: float) -> None:
    """PlannerError (naming the parameter 'Range') when a Range is too small for a space of this extent."""
    if value is not None and 0 < value < MIN_RANGE * extent:
        exc = PlannerError(f"{planner}: Range {value:g} is too small for this space (its extent is {extent:g}; "
                           f"at least {MIN_RANGE:g} of it, {MIN_RANGE * extent:g})")
        exc.parameter = "Range"
        raise exc


def simplify_mode(value: float) -> str:
    """Kautham's `_Simplify Solution`: 0 'none', 1 'bspline', anything else 'simplify'."""
    return {0.0: "none", 1.0: "bspline"}.get(float(value), "simplify")
