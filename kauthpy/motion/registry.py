"""Kautham planner names -> implementations, and what this OMPL build really offers.

Two backends:
* "kauthpy": Python planners (ompl Planner subclasses) that sample with Kautham's control-space
  samplers, so they explore only the control-set image, as Kautham's planners do.
* "ompl": the wheel's C++ planners.  Those that draw states through a ValidStateSampler
  (BKPIECE1) get Kautham's sampler; the others (KPIECE1, LBKPIECE1, BIT*, FMT*) can only use
  OMPL's own uniform sampler, because ompl 2.0.1's Python bindings lack
  StateSpace.setStateSamplerAllocator.  kauthpy runs them on the exact reduced space of an
  axis-separable control map, where that sampler is Kautham's (native.py), or on the full
  SE3 x R^n box where the control image fills it (planner.py checks it), and says why otherwise.
When the control map is axis-separable affine, solve() also runs omplRRT / omplRRTConnect as OMPL's
C++ classes on that reduced space instead of the Python ports (backend "ompl-reduced").
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from ompl import geometric as og

from kauthpy.errors import PlannerError
from kauthpy.motion.lazyrrt import LazyRRT
from kauthpy.motion.params import PLANNER_KEYS, param_specs
from kauthpy.motion.prm import KauthamPRM
from kauthpy.motion.projection import full_projection
from kauthpy.motion.pyplanner import PlanningContext
from kauthpy.motion.rrt import RRT, RRTConnect, RRTstar

Builder = Callable[[PlanningContext, object, dict], object]


@dataclass(frozen=True)
class PlannerEntry:
    """One supported planner."""

    name: str
    backend: str  # "kauthpy" | "ompl"
    ompl_class: str  # the OMPL class used (ompl) or mirrored (kauthpy)
    build: Builder
    range_rule: bool = False  # Kautham sets the longest valid segment to Range/5 for it
    samples_control_set: bool = True  # explores only the control-set image with this wheel
    description: str = ""

    @property
    def has_range(self) -> bool:
        """Whether the planner has a Range parameter."""
        return "Range" in param_specs(self.name)


def _rrt(ctx, si, p):
    return RRT(ctx, si, range=p["Range"], goal_bias=p["Goal Bias"])


def _rrtconnect(ctx, si, p):
    return RRTConnect(ctx, si, range=p["Range"])


def _lazyrrt(ctx, si, p):
    return LazyRRT(ctx, si, range=p["Range"], goal_bias=p["Goal Bias"])


def _rrtstar(ctx, si, p):
    return RRTstar(ctx, si, range=p["Range"] or None, goal_bias=p["Goal Bias"],
                   k_nearest=bool(p["Use K-Nearest (0/1)"]), rewire_factor=p["Rewire Factor"],
                   delay_cc=bool(p["Delay CC (0/1)"]))


def _prm(star: bool):
    def build(ctx, si, p):
        return KauthamPRM(ctx, si, max_nearest_neighbors=int(p.get("MaxNearestNeighbors", 10)),
                          min_grow_time=p["MinGrowTime"], min_expand_time=p["MinExpandTime"],
                          distance_threshold=p.get("DistanceThreshold", float("inf")),
                          bounce_distance=p["BounceDistanceThreshold"], bounce_steps=int(p["BounceSteps"]),
                          star=star)
    return build


def apply_parameters(name: str, cls_name: str, planner, p: dict) -> None:
    """Give an OMPL C++ planner every parameter of p that has an OMPL setter (PlannerError on a refusal)."""
    for spec in param_specs(name).values():
        v = p.get(spec.key)
        if v is None or not spec.setter or not hasattr(planner, spec.setter):
            continue
        if spec.key == "Range" and v <= 0:
            continue  # 0: OMPL's automatic range
        value = bool(v) if spec.kind == "bool" else int(v) if spec.kind == "int" else float(v)
        try:
            getattr(planner, spec.setter)(value)
        except (RuntimeError, TypeError, ValueError, OverflowError) as exc:   # OMPL's refusal
            err = PlannerError(f"{name}: parameter '{spec.key}' = {value!r} refused by OMPL's "
                               f"{cls_name}.{spec.setter}: {(str(exc).splitlines() or [type(exc).__name__])[0][:200]}")
            err.parameter = spec.key
            raise err from None


def _ompl(name: str, cls_name: str, *, projection: bool = False):
    """Builder for a C++ planner on the full space: construct, apply every parameter that has an OMPL setter."""

    def build(ctx, si, p):
        planner = getattr(og, cls_name)(si)
        apply_parameters(name, cls_name, planner, p)
        if projection:
            pe = full_projection(ctx.osp, p.get("Cell Size"))
            planner.setProjectionEvaluator(pe)
            ctx.keep.append(pe)
        return planner

    return build


def _entries() -> dict[str, PlannerEntry]:
    table = [
        PlannerEntry("omplRRTConnect", "kauthpy", "RRTConnect", _rrtconnect, True, True,
                     "bidirectional RRT (OMPL RRTConnect) over the control set"),
        PlannerEntry("omplRRT", "kauthpy", "RRT", _rrt, True, True, "RRT with goal bias (OMPL RRT)"),
        PlannerEntry("omplLazyRRT", "kauthpy", "LazyRRT", _lazyrrt, True, True,
                     "lazy RRT: states checked on insertion, edges when a path is found"),
        PlannerEntry("omplRRTStar", "kauthpy", "RRTstar", _rrtstar, False, True,
                     "asymptotically optimal RRT* (path length), uses all its time"),
        PlannerEntry("omplPRM", "kauthpy", "PRM", _prm(False), False, True,
                     "Kautham's PRM: grow/expand phases, forest connection filter, 4 samplers"),
        PlannerEntry("omplPRMstar", "kauthpy", "PRMstar", _prm(True), False, True,
                     "PRM* (k* nearest, no filter), optimizes until the time limit"),
        PlannerEntry("omplKPIECE", "ompl", "KPIECE1", _ompl("omplKPIECE", "KPIECE1", projection=True), False, False,
                     "OMPL KPIECE1 on a 1-3D coordinate projection (OMPL's sampler)"),
        PlannerEntry("omplBKPIECE", "ompl", "BKPIECE1", _ompl("omplBKPIECE", "BKPIECE1", projection=True), False, True,
                     "OMPL BKPIECE1; samples through Kautham's valid-state sampler"),
        PlannerEntry("omplLBKPIECE", "ompl", "LBKPIECE1", _ompl("omplLBKPIECE", "LBKPIECE1", projection=True),
                     False, False, "OMPL lazy BKPIECE1 (OMPL's sampler)"),
        PlannerEntry("omplBITstar", "ompl", "BITstar", _ompl("omplBITstar", "BITstar"), False, False,
                     "OMPL BIT* (OMPL's sampler), optimizes until the time limit"),
        PlannerEntry("omplFMT", "ompl", "FMT", _ompl("omplFMT", "FMT"), False, False, "OMPL FMT* (OMPL's sampler)"),
    ]
    out = {}
    for e in table:
        assert e.name in PLANNER_KEYS, e.name
        out[e.name] = e
    return out


REGISTRY: dict[str, PlannerEntry] = _entries()


def cpp_twin(entry: PlannerEntry) -> PlannerEntry:
    """The OMPL C++ planner a kauthpy port mirrors, sampling the full space with OMPL's own sampler."""
    return PlannerEntry(entry.name, "ompl", entry.ompl_class, _ompl(entry.name, entry.ompl_class),
                        entry.range_rule, False, f"OMPL {entry.ompl_class} on the full space")

_NOT_IN_WHEEL = "the ompl 2.0.1 Python wheel does not bind it"
UNSUPPORTED: dict[str, str] = {
    "omplDefault": "Kautham's OMPL base class with no planner set",
    "omplpRRT": f"parallel RRT (OMPL pRRT): {_NOT_IN_WHEEL} and kauthpy has no parallel planner",
    "omplSBL": f"OMPL SBL: {_NOT_IN_WHEEL}",
    "omplProjEST": f"OMPL ProjEST: {_NOT_IN_WHEEL}",
    "omplEST": f"OMPL EST: {_NOT_IN_WHEEL}",
    "omplLazyPRM": f"OMPL LazyPRM: {_NOT_IN_WHEEL}",
    "omplTRRT": f"T-RRT needs Kautham's potential-cost objective; {_NOT_IN_WHEEL}",
    "omplLazyTRRT": f"lazy T-RRT needs Kautham's potential-cost objective; {_NOT_IN_WHEEL}",
    "omplTRRTConnect": f"T-RRTConnect needs Kautham's potential-cost objective; {_NOT_IN_WHEEL}",
    "omplRRTStarPMD": "Kautham's RRT* variant with PMD objectives (Kautham C++ code, not OMPL)",
    "omplTSRRT": "Kautham's task-space RRT (Kautham C++ code, not OMPL)",
    "omplRRTConnectEUROC": "Kautham's EUROC RRTConnect variant (Kautham C++ code, not OMPL)",
    "omplVFRRT": "vector-field RRT: needs Kautham's synergy/vector-field files",
    "omplconstr": "constrained planning (<Constraint> elements): not implemented by kauthpy",
    "MyGridPlanner": "IOC grid planner (KAUTHAM_USE_IOC): not implemented by kauthpy",
    "NF1Planner": "IOC navigation-function grid planner: not implemented by kauthpy",
    "HFPlanner": "IOC harmonic-function grid planner: not implemented by kauthpy",
}
for _n in ("omplFOSRRT", "omplFOSTRRT", "omplFOSTRRTConnect", "omplFOSVFRRT", "omplMyFOSVFRRT",
           "omplFOSBKPIECE1", "omplFOSLBKPIECE1", "omplFOSKPIECE1", "omplFOSRRTStar", "omplFOSRRTConnect"):
    UNSUPPORTED[_n] = "FOS planners need Kautham's synergy trees and C++ planner code"
for _n in ("omplcRRTf16", "omplcRRTdualdrive", "omplcRRTcar", "omplcSSTcar", "omplcSSTf16", "omplcSSTdualdrive"):
    UNSUPPORTED[_n] = "kinodynamic (ompl.control) planner: not implemented by kauthpy"
for _n in ("KPIECE2DPlanner", "KPIECECarPlanner", "KPIECEChainPlanner", "RRT2DPlanner", "Syclop2DPlanner",
           "KnowledgeOrientedKPIECE2DPlanner", "KnowledgeOrientedRRT2DPlanner", "KnowledgeOrientedSyclop2DPlanner"):
    UNSUPPORTED[_n] = "ODE physics planner (KAUTHAM_USE_ODE): not implemented by kauthpy"


def ompl_refusal(entry: PlannerEntry, exc: Exception) -> PlannerError:
    """OMPL's exception from a C++ planner's setup or solve, as a PlannerError in plain words."""
    text = str(exc).strip() or type(exc).__name__
    if "PathLengthDirectInfSampler" in text:
        text = ("its informed sampler takes a single RealVector or SE3 space, and this query's has several "
                f"parts (two robots, or a base and an arm); OMPL: {text}")
    return PlannerError(f"{entry.name} (ompl {entry.ompl_class}) refuses to plan: {text}; supported alternatives: "
                        f"{alternatives(entry.name)}")


def state_count(entry: PlannerEntry, ss, si) -> int:
    """The states an OMPL C++ planner holds after a solve (0 when it cannot tell)."""
    from ompl import base as ob

    if entry.ompl_class == "BITstar":   # its getPlannerData keeps the SpaceInformation alive forever (wheel 2.0.1)
        return 0
    if entry.ompl_class == "FMT":       # its PlannerData takes minutes at a million samples
        return int(ss.getPlanner().getNumSamples()) + 2   # drawn up front, and the query's two (extended FMT* adds)
    pd = ob.PlannerData(si)
    ss.getPlannerData(pd)
    return int(pd.numVertices())


def alternatives(but: str | None = None) -> str:
    """The planners this installation can run, but one, as a comma-separated list."""
    return ", ".join(n for n in available() if n != but)


def get_planner(name: str) -> PlannerEntry:
    """The entry of a supported planner, or PlannerError naming it, why, and the alternatives."""
    entry = REGISTRY.get(name)
    if entry is not None:
        if entry.backend == "ompl" and not hasattr(og, entry.ompl_class):
            why = f"needs ompl.geometric.{entry.ompl_class}, which this ompl build lacks"
        else:
            return entry
    elif name in UNSUPPORTED:
        why = f"is not supported by kauthpy: {UNSUPPORTED[name]}"
    else:
        why = f"is unknown (Kautham: 'Planner {name} is unknown or not loaded')"
    err = PlannerError(f"planner {name!r} {why}; supported planners: {alternatives()}")
    err.planner_name = name             # a problem file's <Name> can be placed (planning.located)
    raise err


def available() -> dict[str, PlannerEntry]:
    """The planners this installation can run (ompl-backed ones only if the wheel has the class)."""
    return {n: e for n, e in REGISTRY.items() if e.backend == "kauthpy" or hasattr(og, e.ompl_class)}


def ompl_geometric_planners() -> list[str]:
    """Every planner class the installed ompl.geometric module binds."""
    from ompl import base as ob

    return sorted(n for n in dir(og) if isinstance(getattr(og, n), type)
                  and issubclass(getattr(og, n), ob.Planner))
