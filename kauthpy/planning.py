"""Plan a loaded Kautham problem: collision world + control set → motion problem → solve → re-validate."""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np

from .collision.pybullet_world import PybulletWorld
from .errors import PlannerError, QueryError
from .model.problem import Problem
from .motion.params import KauthpyWarning, resolve_params
from .motion.planner import prepare_tables, solve
from .motion.problem import MotionProblem, RobotLayout
from .motion.registry import get_planner
from .motion.result import MotionResult
from .motion.validate import validate_path


@dataclass
class PlanOutcome:
    """A motion result plus kauthpy's independent re-validation of its path."""

    result: MotionResult
    failures: list = field(default_factory=list)

    @property
    def solved(self) -> bool:
        """Exact solution whose every Conf and edge passed the independent check."""
        return bool(self.result.solved) and not self.failures

    def to_dict(self) -> dict:
        d = self.result.to_dict()
        found = self.result.path is not None and len(self.result.path) > 0
        d["validated"] = (not self.failures) if found else None      # nothing to re-validate without a path
        d["validation_failures"] = [{"index": f.index, "t": f.t, "reason": f.reason}
                                    for f in self.failures]
        d["solved"] = self.solved
        return d


def robot_layouts(problem: Problem) -> list[RobotLayout]:
    """OMPL layout of every robot: SE3 part (if its control set moves the base) and joints."""
    out = []
    for body, se3 in zip(problem.robots, problem.robot_controls.se3):
        out.append(RobotLayout(
            name=body.name, se3=se3, se3_bounds=body.ompl_bounds(), weight_se3=body.weight_se3,
            joint_bounds=body.joint_bounds(),
            joint_weights=np.array([l.weight for l in body.model.links[1:]], dtype=float)))
    return out


def describe_collision(world: PybulletWorld, conf: np.ndarray) -> str:
    """Human-readable list of what touches at a configuration."""
    report = world.check(conf)
    if report.collision_free:
        return "collision-free"
    parts = []
    for c in report.contacts[:6]:
        parts.append(f"{c.body}/{c.link} touches {c.other}/{c.other_link} ({c.kind})")
    more = len(report.contacts) - 6
    return "; ".join(parts) + (f"; and {more} more" if more > 0 else "")


def out_of_bounds(problem: Problem, conf) -> str:
    """Which conf number lies outside the planner's bounds (the robots' Limits and joint limits), or ""."""
    from .motion.space import DBL_EPS, Layout

    layout = Layout(robot_layouts(problem))
    names = [f"{body.name}/{dof}" for body, se3 in zip(problem.robots, problem.robot_controls.se3)
             for dof in ((["X", "Y", "Z", "qx", "qy", "qz", "qw"] if se3 else []) + body.dof_names[6:])]
    for i, lo, hi in zip(layout.lin_idx.tolist(), layout.lin_lo.tolist(), layout.lin_hi.tolist()):
        v = float(conf[i])
        if not lo - DBL_EPS <= v <= hi + DBL_EPS:
            name = names[i] if i < len(names) else f"conf number {i}"
            return f"{name} = {v:g} is outside [{lo:g}, {hi:g}] (check the control file's offsets and the Limits)"
    return ""


def motion_problem(problem: Problem, world: PybulletWorld, init_controls=None,
                   goal_controls=None) -> MotionProblem:
    """Build the motion problem of a query (default: the problem's first query), refusing colliding ends."""
    rc = problem.robot_controls
    init_c = problem.init if init_controls is None else rc.check(init_controls, "init controls")
    goal_c = problem.goal if goal_controls is None else rc.check(goal_controls, "goal controls")
    init, goal = rc.conf(init_c), rc.conf(goal_c)
    for what, c, conf in (("init", init_c, init), ("goal", goal_c, goal)):
        why = rc.undefined(c)
        if why is not None:
            raise QueryError(f"the query {what}: {why}", file=str(problem.file), line=problem.spec.query.line,
                             element="Query")
        outside = out_of_bounds(problem, conf)
        if outside:
            raise QueryError(f"the query {what} is outside the planning space: {outside}",
                             file=str(problem.file), line=problem.spec.query.line, element="Query")
        if not world.is_valid(conf):
            raise QueryError(f"the query {what} is in collision: {describe_collision(world, conf)}",
                             file=str(problem.file), line=problem.spec.query.line, element="Query")
    prepare = getattr(world, "prepare_batch", None)
    if prepare is not None:
        prepare()              # build the batch client now, not inside the first timed solve
    mp = MotionProblem(robots=robot_layouts(problem), num_controls=rc.size,
                         controls_to_conf=rc.conf, is_valid=world.is_valid, init=init, goal=goal,
                         is_valid_batch=world.is_valid_batch, controls_within_bounds=rc.within_bounds,
                         first_invalid=getattr(world, "first_invalid", None),
                         first_invalid_between=getattr(world, "first_invalid_between", None),
                         controls_to_conf_batch=rc.conf_batch, controls_within_bounds_batch=rc.within_bounds_batch,
                         slice_table=getattr(world, "slice_table", None))
    prepare_tables(mp)         # likewise the C-obstacle table of a robot that only translates
    return mp


def planner_params(problem: Problem) -> dict[str, str]:
    """The planner parameters written in the problem file (Kautham keys → value text)."""
    return {k: v for k, v, _ in problem.planner.params}


def inherited_params(problem: Problem, planner: str) -> tuple[dict[str, str], list[str]]:
    """The file's planner parameters that `planner` has too, and the keys it lacks (the file's own
    planner has them all, unknown keys included: resolve_params warns about those, as Kautham ignores them)."""
    from .motion.params import canonical_key, param_specs

    own = planner_params(problem)
    if planner == problem.planner.name:
        return dict(own), []
    specs = param_specs(planner)
    return ({k: v for k, v in own.items() if canonical_key(k, specs)},
            [k for k in own if not canonical_key(k, specs)])


def located(exc: PlannerError, problem: Problem, planner: str, overrides, inherit: bool = False) -> PlannerError:
    """A planner error about the problem file's own planner, placed at its <Name>, or about one of
    its own parameters (the file's planner's, or inherited by another), placed at its <Parameter>."""
    key = getattr(exc, "parameter", None)
    given = {str(k).lstrip("_") for k in (overrides or {})}
    own = planner == problem.planner.name
    if exc.file is None and own and getattr(exc, "planner_name", None) == planner:
        exc.file, exc.line, exc.element = str(problem.file), problem.planner.line, "Name"
    elif exc.file is None and (own or inherit) and key is not None and key.lstrip("_") not in given:
        line = next((ln for k, _, ln in problem.planner.params if k.lstrip("_") == key.lstrip("_")), None)
        if line is not None:
            exc.file, exc.line, exc.element = str(problem.file), line, "Parameter"
    return exc


def plan(problem: Problem, *, planner: str | None = None, params: dict | None = None,
         time_limit: float | None = None, seed: int | None = None, resolution: str = "default",
         world: PybulletWorld | None = None, init_controls=None, goal_controls=None,
         time_cap: float | None = None, inherit: bool = False, restarts: bool = True) -> PlanOutcome:
    """Solve the problem's query (or the given one) and re-validate the path independently.

    A planner other than the file's starts from its defaults, as Kautham's setPlannerByName does,
    or with inherit from the file's parameters it has too (`kauthpy plan --planner`; a warning
    names those it lacks).  time_cap: at most these seconds, whatever the time limit (a TAMP run's
    remaining budget).  restarts False: omplRRT grows one tree only, as Kautham's (motion/restarts.py)."""
    name = planner or problem.planner.name
    try:
        get_planner(name)                       # before any work, and placed at the file's <Name>
    except PlannerError as exc:
        raise located(exc, problem, name, params) from None
    own = world is None
    world = world or PybulletWorld(problem)
    try:
        mp = motion_problem(problem, world, init_controls, goal_controls)
        merged = {}
        if name == problem.planner.name or inherit:
            merged, lacks = inherited_params(problem, name)
            if lacks:
                warnings.warn(f"{name} has no {', '.join(lacks)}: the file's value{'s' if len(lacks) > 1 else ''} "
                              f"for {problem.planner.name} {'are' if len(lacks) > 1 else 'is'} not used",
                              KauthpyWarning, stacklevel=2)
        if params:
            resolve_params(name, params, strict=True)   # user overrides: unknown keys are errors
            merged.update(params)
        if time_cap is not None:
            if time_limit is None:
                with warnings.catch_warnings():        # solve() warns about the parameters, once
                    warnings.simplefilter("ignore")
                    time_limit = float(resolve_params(name, merged, strict=False)["_Max Planning Time"])
            time_limit = min(time_limit, time_cap)
        try:
            result = solve(mp, name, merged, time_limit=time_limit, seed=seed, resolution=resolution,
                           restarts=restarts)
        except PlannerError as exc:
            raise located(exc, problem, name, params, inherit) from None
        failures = []
        if result.path is not None and len(result.path):
            with world.pybullet_only():        # a second implementation of every check
                failures = validate_path(mp, result.path, result.edge_resolution)
        return PlanOutcome(result, failures)
    finally:
        if own:
            world.close()
