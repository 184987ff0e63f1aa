"""solve(): one motion query with Kautham's semantics, returning a MotionResult.

Order of work, as Kautham's omplPlanner::trySolve: build the SE3 x R^n space, set the longest
valid segment, check init/goal, run SimpleSetup.solve (timed alone), then `_Simplify Solution`
(0 none, 1 smoothBSpline(path, 5), else simplifySolution(); see simplify.py), then
PathGeometric.interpolate().
"""

from __future__ import annotations

import contextlib
import time
import warnings
from collections.abc import Mapping

import numpy as np
from ompl import geometric as og
from ompl import util as ou

from kauthpy.errors import PlannerError
from kauthpy.motion.params import MAX_TIME, SAMPLER, KauthpyWarning, check_range, resolve_params, simplify_mode
from kauthpy.motion.native import (BACKEND as NATIVE_BACKEND, NATIVE_CLASSES, reduce_problem, row_table, run_native,
                                   uniform_box)
from kauthpy.motion.problem import MotionProblem
from kauthpy.motion.projection import LOCKED_WIDTH
from kauthpy.motion.pyplanner import PlanningContext, PyPlanner
from kauthpy.motion.registry import PlannerEntry, available, cpp_twin, get_planner, ompl_refusal, state_count
from kauthpy.motion.rrt import MAX_MOTION_LENGTH_AS_SPACE_EXTENT_FRACTION
from kauthpy.motion.restarts import Trees, applies, grow, result_stats, tree_states
from kauthpy.motion.result import MotionResult, MotionStatus
from kauthpy.motion.simplify import simplify_path
from kauthpy.motion.samplers import (SAMPLER_NAMES, ControlMap, StateSampler, UniformStream, ValidSampler,
                                     install_samplers)
from kauthpy.motion.space import (CheckCounter, EdgeResolution, Layout, MotionChecker, OmplSpace,
                                  edge_resolution, ompl_validity_fn, path_length)

BACKENDS = ("auto", "python", "native")
_STATUS = {
    "EXACT_SOLUTION": MotionStatus.EXACT,
    "APPROXIMATE_SOLUTION": MotionStatus.APPROXIMATE,
    "TIMEOUT": MotionStatus.TIMEOUT,
    "INVALID_START": MotionStatus.INVALID_START,
    "INVALID_GOAL": MotionStatus.INVALID_GOAL,
    "UNRECOGNIZED_GOAL_TYPE": MotionStatus.UNRECOGNIZED_GOAL_TYPE,
    "INFEASIBLE": MotionStatus.INFEASIBLE,
    "CRASH": MotionStatus.CRASH,
    "ABORT": MotionStatus.ABORT,
}


_messages = {"level": ou.LOG_WARN}     # OMPL's log level while a planner runs


def show_ompl_messages(on: bool) -> None:
    """Let OMPL's own messages (LOG_INFO: planner start, states created, solution found) through while
    planners run in this process (a benchmark run saving its console output), or only its warnings."""
    _messages["level"] = ou.LOG_INFO if on else ou.LOG_WARN


@contextlib.contextmanager
def ompl_log_level(level):
    """Temporarily change OMPL's global log level."""
    old = ou.getLogLevel()
    ou.setLogLevel(level)
    try:
        yield
    finally:
        ou.setLogLevel(old)


def seed_ompl(seed: int) -> int:
    """Reseed OMPL's global seed generator with a value derived from seed; return that value.

    ompl.util.RNG.setSeed after the first RNG was created does not change RNGs that already
    exist (OMPL then logs "Random number generation already started", silenced here) but it does
    reseed the generator every new RNG draws its seed from.  solve() creates all its OMPL objects
    (planner, samplers, PathSimplifier) after this call, so its runs repeat within a process too.
    """
    ompl_seed = seed % 2_000_000_000 + 1  # OMPL ignores 0 and keeps 32 bits
    with ompl_log_level(ou.LOG_NONE):
        ou.RNG.setSeed(ompl_seed)
    return ompl_seed


def control_image_rank(cmap: ControlMap, layout: Layout, rng: np.random.Generator, points: int = 4,
                       h: float = 1e-6) -> tuple[int, int]:
    """(rank of d conf / d controls over a few random points, dimension of the OMPL box).

    Locked coordinates (bounds no wider than 0.001) do not count; an SE3 rotation counts 3.
    """
    free_lin = [i for i in layout.lin_idx if layout.hi[i] - layout.lo[i] > LOCKED_WIDTH]
    box_dim = len(free_lin) + 3 * len(layout.quat_idx)
    free_c = np.setdiff1d(np.arange(cmap.p), cmap.frozen)
    best = 0
    for _ in range(points):
        c = cmap.freeze(rng.uniform(0.05, 0.95, cmap.p))
        q0 = cmap.conf(c)
        cols = []
        for k in free_c:
            c2 = c.copy()
            c2[k] += h
            dq = (cmap.conf(c2) - q0) / h
            parts = [dq[free_lin]]
            for qi in layout.quat_idx:
                v = dq[qi]
                parts.append(v - (v @ q0[qi]) * q0[qi])
            cols.append(np.concatenate(parts))
        if cols:
            J = np.array(cols).T
            best = max(best, int(np.linalg.matrix_rank(J, tol=1e-6 * max(1.0, np.abs(J).max()))))
    return best, box_dim


def _status_of(ps) -> MotionStatus:
    return _STATUS.get(ps.getStatus().name, MotionStatus.UNKNOWN)


def _rows(osp: OmplSpace, path) -> np.ndarray:
    return np.array([osp.conf(path.getState(i)) for i in range(path.getStateCount())])


def _empty(dim: int) -> np.ndarray:
    return np.zeros((0, dim))


def solve(problem: MotionProblem, planner: str, params: Mapping[str, float | str] | None = None, *,
          time_limit: float | None = None, seed: int | None = None, resolution: str = "default",
          strict_params: bool = False, box_sampling: str = "refuse", backend: str = "auto",
          restarts: bool = True) -> MotionResult:
    """Plan init -> goal with a Kautham-named planner and Kautham parameter keys.

    time_limit None means `_Max Planning Time`.  seed None draws one (reported in the result).
    resolution "default" (kauthpy's, finer) or "kautham" (Kautham's exact rule).  box_sampling
    "refuse" raises PlannerError when a planner that can only sample OMPL's SE3 x R^n box is
    asked to plan a problem whose control set reaches less than that box; "allow" runs it anyway
    (its path may then leave the control set; the result notes it).  backend "auto" runs OMPL's C++
    RRT / RRTConnect on the exact reduced space of an axis-separable control map (native.py), on the
    full space when OMPL's own sampler draws it as Kautham's does (native.uniform_box: every
    parameter one control of its own, e.g. a free-flying body with a free rotation), and kauthpy's
    Python planner otherwise; "python" always runs the Python planner; "native" refuses
    (PlannerError) a problem or planner with neither.  MotionResult.backend says which ran.
    restarts: omplRRT grows new trees beside one that has not reached the goal (motion/restarts.py);
    False grows one tree, as Kautham's.
    """
    entry = get_planner(planner)
    p = resolve_params(planner, params, strict=strict_params, stacklevel=3)
    if time_limit is not None and (isinstance(time_limit, bool) or not isinstance(time_limit, (int, float, np.number))):
        raise PlannerError(f"time limit must be a positive number of seconds up to {MAX_TIME:g}, got {time_limit!r}")
    limit = float(p["_Max Planning Time"] if time_limit is None else time_limit)
    if not 0 < limit <= MAX_TIME:
        raise PlannerError(f"time limit must be a positive number of seconds up to {MAX_TIME:g}, got "
                           f"{limit if time_limit is None else time_limit!r}")
    p = {**p, "_Max Planning Time": limit}          # the result reports the limit this run had
    if box_sampling not in ("refuse", "allow"):
        raise PlannerError(f"box_sampling must be 'refuse' or 'allow', got {box_sampling!r}")
    if backend not in BACKENDS:
        raise PlannerError(f"backend must be one of {', '.join(BACKENDS)}, got {backend!r}")
    if not isinstance(restarts, (bool, np.bool_)):
        raise PlannerError(f"restarts must be True or False, got {restarts!r}")
    notes: list[str] = []
    if p["_Incremental (0/1)"] == 1:
        notes.append("_Incremental (0/1) = 1 ignored: kauthpy solves every query from scratch")
    if seed is None:
        seed = int(np.random.SeedSequence().generate_state(1)[0] & 0x7FFFFFFF)
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise PlannerError(f"seed must be a non-negative integer, got {seed!r}")
    seed = int(seed)
    # one stream of the seed's doubles for every sampler and planner (UniformStream: the same
    # numbers as the Generator, drawn a block at a time)
    rng = UniformStream(np.random.default_rng(seed))
    ompl_seed = seed_ompl(seed)

    layout = Layout(problem.robots)
    if not layout.weights_uniform:
        notes.append("non-uniform joint weights: kauthpy's metric uses them, OMPL's C++ side "
                     "(simplifier, C++ planners) cannot")
    check_range(planner, p.get("Range"), layout.max_extent)
    osp = OmplSpace(layout)
    res = edge_resolution(layout, mode=resolution, range_value=p.get("Range"), range_rule=entry.range_rule)
    leaf_lengths = osp.apply_resolution(res)
    counter = CheckCounter()
    checker = MotionChecker(layout, problem, leaf_lengths, counter)
    cmap = ControlMap(problem, layout)
    kind = int(p.get(SAMPLER.key, 0) or 0)
    sampler = StateSampler(cmap, rng)
    vsampler = ValidSampler(cmap, checker, rng, kind)
    installed = install_samplers(osp.space, osp.si, sampler, vsampler, layout.dim)

    reduction = None
    box_planner = not entry.samples_control_set and not installed["state_sampler"]
    reducible = entry.name in NATIVE_CLASSES or box_planner
    why = (reduce_problem(problem, layout) if reducible else
           f"{planner} has no C++ counterpart on the reduced space")
    if backend != "python" and not isinstance(why, str):
        reduction = why             # OMPL's C++ planner on the exact reduced space (native.py)
    elif box_planner:
        rank, box_dim = control_image_rank(cmap, layout, rng)
        if rank < box_dim:
            msg = (f"{planner} (ompl {entry.ompl_class}) samples the whole SE3 x R^n box: this ompl wheel binds no "
                   f"StateSpace.setStateSamplerAllocator to give it Kautham's control-set sampler, this "
                   f"problem's controls reach a {rank}-dimensional part of the {box_dim}-dimensional box")
            msg += (", and kauthpy's reduced space of the controls is not used with backend 'python'"
                    if not isinstance(why, str) else f", and its control map has no exact reduced box ({why})")
            if box_sampling == "refuse":
                alts = ", ".join(n for n, e in available().items() if e.samples_control_set)
                raise PlannerError(msg + f"; planners that sample the control set: {alts}")
            notes.append(msg + "; run anyway (box_sampling='allow'), the path may leave the control set")
    if reduction is None and backend != "python":
        box = uniform_box(problem, layout) if entry.name in NATIVE_CLASSES else why
        if box is None:
            entry = cpp_twin(entry)     # OMPL's own sampler is Kautham's here: its C++ planner, full space
        elif backend == "native":
            raise PlannerError(f"no reduced-space OMPL planner for this query: {why}"
                               + (f"; nor does OMPL's sampler draw the full space as Kautham's does: {box}"
                                  if entry.name in NATIVE_CLASSES else ""))
    table = row_table(problem, layout, reduction)
    if table is not None:
        checker.use_table(table)
    common = dict(planner=planner, seed=seed, params=p,
                  backend=NATIVE_BACKEND if reduction is not None else entry.backend,
                  edge_resolution=_resolution_dict(res, leaf_lengths, layout),
                  sampler=SAMPLER_NAMES.get(kind, "random") if SAMPLER.key in p else "uniform",
                  ompl_seed=ompl_seed)
    for label, row, status in (("init", problem.init, MotionStatus.INVALID_START),
                               ("goal", problem.goal, MotionStatus.INVALID_GOAL)):
        if not checker.valid(row):
            reason = "out of bounds" if not layout.in_bounds(row) else "in collision"
            return MotionResult(status=status, solve_time=0.0, notes=tuple(notes + [f"{label} conf {reason}"]),
                                collision_checks=0, **common)

    with ompl_log_level(_messages["level"]):
        return _run(problem, entry, p, limit, layout, osp, counter, checker, sampler, vsampler, rng,
                    notes, common, reduction, restarts=restarts)


def prepare_tables(problem: MotionProblem) -> None:
    """Build the collision world's slice table of a motion problem now (before a timed solve or a fork)."""
    row_table(problem, Layout(problem.robots))


def _resolution_dict(res: EdgeResolution, leaf_lengths: np.ndarray, layout: Layout) -> dict:
    d = res.to_dict()
    d["leaf_lengths"] = {leaf.name: float(v) for leaf, v in zip(layout.leaves, leaf_lengths)}
    return d


def _run(problem, entry: PlannerEntry, p, limit, layout, osp, counter, checker, sampler, vsampler, rng,
         notes, common, reduction=None, *, restarts: bool = True) -> MotionResult:
    ctx = PlanningContext(problem, layout, osp, checker, sampler, vsampler, rng, problem.init, problem.goal)
    # set on the SpaceInformation itself: its binding then lets the GC see the callback cycle
    osp.si.setStateValidityChecker(ompl_validity_fn(osp, checker.row_valid, counter))
    ss = og.SimpleSetup(osp.si)
    ss.setStartAndGoalStates(osp.state(problem.init), osp.state(problem.goal))
    # the reduced-space run needs this full-space setup only for simplification (its PathSimplifier)
    planner_obj = entry.build(ctx, osp.si, p) if reduction is None else og.RRTConnect(osp.si)
    ss.setPlanner(planner_obj)
    trees = Trees([planner_obj]) if reduction is None and applies(entry.name, restarts) else None
    try:
        try:
            ss.setup()
        except RuntimeError as e:  # an OMPL exception from the planner's setup
            raise ompl_refusal(entry, e) from None
        if reduction is not None:
            return _native(problem, entry, p, limit, layout, osp, counter, checker, ss, reduction, notes, common,
                           restarts)
        counter.calls = 0
        try:
            if trees is not None:
                grow(trees, lambda: entry.build(ctx, osp.si, p), ss.getProblemDefinition(), limit)
                ps = trees.status
            else:
                ps = ss.solve(limit)
        except RuntimeError as e:  # an OMPL exception from the C++ planner's solve
            raise ompl_refusal(entry, e) from None
        solve_time = float(ss.getLastPlanComputationTime()) if trees is None else trees.solve_time
        checks = counter.calls
        status = _status_of(ps)
        notes.extend(_planner_notes(entry, p, status, solve_time, limit))
        eff = _effective_params(entry, p, planner_obj)
        stats: dict = {}
        if isinstance(planner_obj, PyPlanner):
            outs = [t.outcome for t in (trees.planners if trees else [planner_obj])]
            num_states = sum(o.num_states for o in outs if o)
            last = outs[trees.winner if trees and trees.winner is not None else -1]
            stats.update(last.stats if last else {})
        else:
            num_states = state_count(entry, ss, osp.si) if trees is None else tree_states(trees, osp.si)
        stats.update(result_stats(trees, entry.name))
        dim = layout.dim
        result = dict(status=status, solve_time=solve_time, num_states=num_states, collision_checks=checks,
                      notes=tuple(notes), stats=stats, **{**common, "params": eff})
        if status is MotionStatus.APPROXIMATE and ss.haveSolutionPath():
            approx = _rows(osp, ss.getSolutionPath())
            diff = float(ss.getProblemDefinition().getSolutionDifference())
            return MotionResult(approx_path=approx, approx_difference=diff,
                                raw_length=path_length(layout, approx), path=_empty(dim), **result)
        if status is not MotionStatus.EXACT or not ss.haveExactSolutionPath():
            if status is MotionStatus.EXACT:
                result["status"] = MotionStatus.UNKNOWN
            return MotionResult(path=_empty(dim), **result)
        return _finish(og.PathGeometric(ss.getSolutionPath()), ss, p, layout, osp, counter, checker, stats, result,
                       limit)
    finally:
        osp.si.clearValidStateSamplerAllocator()
        for tree in (trees.planners if trees is not None else [planner_obj]):
            if isinstance(tree, PyPlanner):
                tree.ctx = None
            if tree is not planner_obj:
                tree.clear()
        ss.clear()


def _planner_notes(entry: PlannerEntry, p: dict, status: MotionStatus, solve_time: float, limit: float) -> list[str]:
    """What a C++ planner's run leaves to say: an overrun of its limit, what it cannot report or do."""
    notes = []
    if entry.ompl_class == "FMT" and status is not MotionStatus.EXACT and solve_time < 0.5 * limit:
        notes.append(f"FMT* searched all its {int(p.get('Num Samples') or 1000)} samples without connecting the "
                     "query, long before its time limit; more 'Num Samples' may")
    if solve_time > 1.2 * limit + 0.1:
        notes.append(f"{entry.name} ran {solve_time:.2f} s for a {limit:g} s limit: OMPL's planners look at "
                     "their time limit only between their steps (a batch, a sampling pass)")
    if entry.ompl_class == "BITstar":
        notes.append("num_states unavailable for BIT* (its PlannerData leaks the space in this wheel)")
    if entry.name == "omplKPIECE":
        notes.append("ompl's KPIECE1, not Kautham's multi-step myKPIECE1: maxNumSteps has no effect")
    return notes


def _finish(path, ss, p, layout, osp, counter, checker, stats, result, limit: float) -> MotionResult:
    """Simplify (Kautham's `_Simplify Solution`) and interpolate an exact solution path."""
    raw = _rows(osp, path)
    mode = simplify_mode(p["_Simplify Solution"])
    calls0 = counter.calls
    t0 = time.perf_counter()
    sst = simplify_path(mode, ss.getPathSimplifier(), path, osp, checker, time_limit=limit)
    simplify_time = time.perf_counter() - t0 if mode != "none" else 0.0
    stats.update(simplify_checks=counter.calls - calls0, simplify_steps=sst.primitives,
                 simplify_undone=sst.reverted)
    if sst.timed_out:
        result["notes"] = (*result.get("notes", ()), f"path simplification stopped at the time limit ({limit:g} s)")
    path.interpolate()
    final = _rows(osp, path)
    return MotionResult(raw_path=raw, raw_length=path_length(layout, raw), path=final,
                        length=path_length(layout, final), simplify_time=simplify_time, simplify=mode,
                        **result)


def _native(problem, entry, p, limit, layout, osp, counter, checker, ss, reduction, notes, common,
            restarts: bool) -> MotionResult:
    """Solve with OMPL's C++ planner on the reduced space; simplify on the full space's setup."""
    out = run_native(entry, reduction, p, limit, problem, layout, checker, counter, restarts)
    checks = counter.calls
    status = _STATUS.get(out.status_name, MotionStatus.UNKNOWN)
    notes = notes + _planner_notes(entry, p, status, out.solve_time, limit)
    if out.finer:
        notes.append("edges checked finer than the planner's resolution on a part of the space shorter than "
                     "its segment (OMPL's own edge check on the reduced space)")
    eff = dict(p)
    if "Range" in eff and not (eff["Range"] or 0) > 0:
        eff["Range"] = layout.max_extent * MAX_MOTION_LENGTH_AS_SPACE_EXTENT_FRACTION
    if "Cell Size" in eff and out.cell_size is not None:
        eff["Cell Size"] = out.cell_size
    stats = {"reduced_dimension": reduction.dim, "slice_table": out.table,
             **out.restarts}
    result = dict(status=status, solve_time=out.solve_time, num_states=out.num_states, collision_checks=checks,
                  notes=tuple(notes), stats=stats, **{**common, "params": eff})
    dim = layout.dim
    if status is MotionStatus.APPROXIMATE and out.path is not None:
        return MotionResult(approx_path=out.path, approx_difference=out.difference,
                            raw_length=path_length(layout, out.path), path=_empty(dim), **result)
    if status is not MotionStatus.EXACT or out.path is None or not out.exact:
        if status is MotionStatus.EXACT:
            result["status"] = MotionStatus.UNKNOWN
        return MotionResult(path=_empty(dim), **result)
    path = og.PathGeometric(osp.si)
    for q in out.path:
        path.append(osp.state(q))
    return _finish(path, ss, p, layout, osp, counter, checker, stats, result, limit)


def _effective_params(entry: PlannerEntry, p: dict, planner_obj) -> dict:
    """The parameter values the planner really used (automatic ones filled in)."""
    eff = dict(p)
    if "Range" in eff:
        if isinstance(planner_obj, PyPlanner) and hasattr(planner_obj, "max_distance"):
            eff["Range"] = float(planner_obj.max_distance)
        elif hasattr(planner_obj, "getRange"):
            eff["Range"] = float(planner_obj.getRange())
    if "Cell Size" in eff and hasattr(planner_obj, "getProjectionEvaluator"):
        eff["Cell Size"] = float(planner_obj.getProjectionEvaluator().getCellSizes()[0])
    if "MinGrowTime" in eff and hasattr(planner_obj, "min_grow_time"):
        eff["MinGrowTime"] = float(planner_obj.min_grow_time)
    return eff


def warn_notes(result: MotionResult) -> None:
    """Emit a KauthpyWarning for each note of a result."""
    for n in result.notes:
        warnings.warn(n, KauthpyWarning, stacklevel=2)
