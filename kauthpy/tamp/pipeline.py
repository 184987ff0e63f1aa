"""The TAMP pipeline: plan the task, refine every step with its action plugin, backtrack, replan, validate.

    result = solve_tamp("tampconfigs/bartender.xml", seed=7)
    result.raise_for_status()                  # NoSolutionError listing the infeasible actions
    Path("taskfile.xml").write_text(result.text)

Order of work: read and check the tampconfig and every file it names (plugins included), load the
PDDL task and the Kautham problem, plan the task (the plan is validated against the domain), then
refine the steps in order. A step's plugin yields alternatives until one is REFINED; the pipeline then
applies its world changes (attach, detach, poses) and moves on. When a step has no alternative left,
that grounded action is forbidden and the task planner is called again from the current symbolic
state, keeping the current geometric state. When no plan exists from there, the pipeline backs up one
step: it asks that step's plugin for its next alternative (and replans from after it), and when there is
none, forbids that step too and replans from before it. This stops when the task is refined, when the replanning budget or the
time budget runs out (the result lists every infeasible action and why), or at the first plugin ERROR.

A refined task is re-validated block by block from its task file (kauthpy.tamp.replay) before it is
reported solved.
"""

from __future__ import annotations

import logging
import time
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterator, Sequence

import numpy as np

from ..errors import KauthpyError, NoSolutionError
from ..formats.tampconfig_xml import EntryMatchError, Issue, TampConfigSpec, check_tampconfig, parse_tampconfig
from ..formats.taskfile_xml import ObjectPose, TaskFile, taskfile_to_string
from ..model.se3 import pose_to_matrix
from .actions import (ActionRegistry, PluginStuck, cwd_kept, action_search_path, check_actions, load_actions, run_plugin,
                      watchdog)
from .motion_service import (KauthpyMotionService, axis_angle_pose, conf_width, flags_of, layouts_for_width,
                             link_frame, physical_key, pose_to_matrix_from, quat_pose, stage)
from .protocol import ActionContext, ActionResult, ActionStatus, GroundAction, Segment, WorldState
from .references import domain_errors, reference_errors
from .replay import JUMP_TOLERANCE, ReplayReport, replay_task

log = logging.getLogger("kauthpy.tamp")


class ActionError(KauthpyError):
    """A plugin reported bad input or crashed (ActionResult ERROR): the pipeline stops."""


class TampNoSolution(NoSolutionError):
    """No refinable plan within the budgets; `.result` holds what was tried."""

    def __init__(self, message: str, result: "TampResult"):
        super().__init__(message)
        self.result = result


# --------------------------------------------------------------------------- records

@dataclass
class Attempt:
    """One alternative a plugin produced for a step."""

    alternative: str
    status: str
    message: str


@dataclass
class ActionRecord:
    """One refinement of one plan step (accepted or not)."""

    action: str
    plan: int                       # index of the task plan it belongs to (0: the first plan)
    plugin: str = ""
    status: str = ""                # refined | infeasible | backtracked
    alternative: str = ""
    attempts: list[Attempt] = field(default_factory=list)
    motion_time: float = 0.0
    time: float = 0.0
    calls: int = 0
    segments: list[tuple[str, int, str]] = field(default_factory=list)   # (kind, Confs, object)
    message: str = ""
    notes: list[str] = field(default_factory=list)

    def to_dict(self) -> dict:
        return {"action": self.action, "plan": self.plan, "plugin": self.plugin, "status": self.status,
                "alternative": self.alternative, "motion_time": round(self.motion_time, 4),
                "time": round(self.time, 4), "motion_calls": self.calls,
                "segments": [{"kind": k, "confs": n, "object": o or None} for k, n, o in self.segments],
                "message": self.message, "notes": list(self.notes),
                "attempts": [{"alternative": a.alternative, "status": a.status, "message": a.message}
                             for a in self.attempts]}


@dataclass
class TaskPlanRecord:
    """One call of the task planner."""

    index: int
    planner: str
    time: float
    actions: list[str]
    from_step: int                  # number of refined steps before it
    forbidden: list[str]
    reason: str = ""
    solved: bool = True

    def to_dict(self) -> dict:
        return {"index": self.index, "planner": self.planner, "time": round(self.time, 4),
                "solved": self.solved, "from_step": self.from_step, "actions": self.actions,
                "forbidden": self.forbidden, "reason": self.reason}


@dataclass
class Infeasible:
    """A grounded action the pipeline gave up on, and why."""

    action: str
    reason: str
    plan: int

    def __str__(self) -> str:
        return f"{self.action}: {self.reason}"


@dataclass
class TampResult:
    """What solve_tamp did: the plans, every step's refinement, the timings and the task file."""

    config: str
    seed: int
    solved: bool = False
    message: str = ""
    plans: list[TaskPlanRecord] = field(default_factory=list)
    actions: list[ActionRecord] = field(default_factory=list)     # the accepted steps, in order
    history: list[ActionRecord] = field(default_factory=list)     # every refinement attempted
    infeasible: list[Infeasible] = field(default_factory=list)
    timings: dict[str, float] = field(default_factory=dict)
    task: TaskFile | None = None
    text: str | None = None
    validation: ReplayReport | None = None
    control_files: list[str | None] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)

    @property
    def plan(self) -> list[str]:
        """The executed plan: the accepted steps in order."""
        return [a.action for a in self.actions]

    def raise_for_status(self) -> "TampResult":
        """self when solved, else TampNoSolution with the message (which lists the infeasible actions)."""
        if not self.solved:
            raise TampNoSolution(self.message, self)
        return self

    def to_dict(self) -> dict:
        return {"config": self.config, "seed": self.seed, "solved": self.solved, "message": self.message,
                "plan": self.plan, "timings": {k: round(v, 4) for k, v in self.timings.items()},
                "task_plans": [p.to_dict() for p in self.plans],
                "actions": [a.to_dict() for a in self.actions],
                "history": [a.to_dict() for a in self.history],
                "infeasible": [{"action": i.action, "reason": i.reason, "plan": i.plan} for i in self.infeasible],
                "validation": None if self.validation is None else self.validation.to_dict(),
                "notes": list(self.notes)}


# --------------------------------------------------------------------------- setup

@dataclass
class _Setup:
    config: TampConfigSpec
    domain: object
    problem: object
    registry: ActionRegistry
    kproblem: object
    params: dict[str, tuple[str, ...]]


class TampConfigWarning(UserWarning):
    """Something in a tampconfig or its plugins that kauthpy check warns about, seen by solve too."""


def _raise_first(issues, what: str) -> None:
    issues = list(issues)
    for i in issues:
        if i.level == "warning":
            warnings.warn(TampConfigWarning(str(i)), stacklevel=3)
    errors = [i for i in issues if i.level == "error"]
    if errors:
        extra = f" (and {len(errors) - 1} more; run kauthpy check)" if len(errors) > 1 else ""
        err = errors[0].to_error()
        err.message += extra
        raise err


def load_setup(tampconfig: str | Path, actions_dirs: Sequence[str | Path] = (), models: tuple = ()) -> _Setup:
    """Parse and check a tampconfig, its PDDL, its plugins and its Kautham problem (bad input raises)."""
    from ..model.problem import load_problem
    from ..task import pddl

    cfg = parse_tampconfig(tampconfig)
    _raise_first(check_tampconfig(cfg), "tampconfig")
    domain, problem = pddl.load(cfg.files.pddl_domain.path, cfg.files.pddl_problem.path)
    _raise_first([Issue.from_error(e) for e in domain_errors(domain, cfg.files.pddl_domain.path)], "PDDL domain")
    arities = {a.name: len(a.parameters) for a in domain.actions}
    registry = load_actions(action_search_path(tampconfig, actions_dirs), arities=arities)
    where = {a.name: (domain.file, a.line) for a in domain.actions}
    _raise_first(check_actions(registry, cfg, arities, where), "plugins")
    kproblem = load_problem(cfg.files.kautham.path, models)
    _raise_first([Issue.from_error(e) for e in reference_errors(cfg, kproblem)], "problem references")
    params = {a.name: tuple(str(p.name).lstrip("?") for p in a.parameters) for a in domain.actions}
    return _Setup(cfg, domain, problem, registry, kproblem, params)


def initial_world(cfg: TampConfigSpec, kproblem) -> WorldState:
    """The tampconfig's <Initial>: object poses, the robot's control file and controls (else the problem's)."""
    poses = {o.kthname: o.pose for o in cfg.objects}
    if cfg.robots:
        r = cfg.robots[0]
        path = cfg.require_control(r.control_file, line=r.line, element="Robot")
        return WorldState(poses, {}, r.controls, str(path))
    return WorldState(poses, {}, tuple(float(v) for v in kproblem.init), kproblem.robot_controls.file)


# --------------------------------------------------------------------------- the search

@dataclass
class _Frame:
    action: GroundAction
    plan: int
    gen: Iterator[ActionResult]
    world_before: WorldState
    sym_before: object
    sym_after: object
    pending_after: list[GroundAction]
    record: ActionRecord
    segments: list                  # (task-file block, control file) pairs
    plugin: object = None
    world_after: WorldState | None = None


class _Budget(Exception):
    pass


STUCK_GRACE = 5.0        # seconds a plugin may run past the time budget before it is interrupted
SHOWN_INFEASIBLE = 3     # infeasible actions a failure message names (the result keeps them all)


class _Pipeline:
    def __init__(self, setup: _Setup, *, planner, seed, time_budget, replan_budget, time_limit, resolution,
                 on_event: Callable[[str], None] | None, allow_jumps: bool = False, params=None,
                 restarts: bool = True):
        self.s = setup
        self.planner = planner
        self.time_budget = time_budget
        self.replan_budget = replan_budget
        self.time_limit = time_limit
        self.resolution = resolution
        self.allow_jumps = allow_jumps
        self.on_event = on_event or (lambda msg: log.info("%s", msg))
        if params:
            from ..motion.params import resolve_params

            resolve_params(setup.kproblem.planner.name, params, strict=True)    # a wrong key is bad input
        self.service = KauthpyMotionService(setup.kproblem, seed=seed, time_limit=time_limit,
                                            resolution=resolution, params=params, restarts=restarts)
        self.result = TampResult(str(setup.config.file), self.service.seed)
        self.forbidden: list[GroundAction] = []
        self.t0 = time.perf_counter()
        self.task_time = 0.0
        self.invocations = 0

    # -------------------------------------------------------------- task planning

    def _plan(self, sym_state, from_step: int, reason: str) -> list[GroundAction] | None:
        from ..task import plan_task
        from ..task.errors import PlannerTimeoutError
        from ..task.ground import State
        from ..task.modify import FORBIDDEN_PREFIX, forbid, replan_task

        index = len(self.result.plans)
        if index > self.replan_budget:
            raise _Budget(f"the replanning budget ({self.replan_budget} replans) is exhausted")
        if index and self.time_budget is not None and self.elapsed() > self.time_budget:
            raise _Budget(f"the time budget ({self.time_budget:g} s) is exhausted")
        t0 = time.perf_counter()
        if sym_state is None:                      # the task as written
            domain, problem = self.s.domain, self.s.problem
            if self.forbidden:
                domain, problem = forbid(domain, problem, self.forbidden)
        else:                                      # from a state, with the infeasible actions forbidden
            facts = [f for f in sym_state.facts if not str(f[0]).startswith(FORBIDDEN_PREFIX)]
            domain, problem = replan_task(self.s.domain, self.s.problem, State(frozenset(facts), sym_state.values),
                                          self.forbidden)
        remaining = None if self.time_budget is None else max(0.1, self.time_budget - self.elapsed())
        limit = 60.0 if remaining is None else min(60.0, remaining)
        rec = TaskPlanRecord(index, str(self.planner or "auto"), 0.0, [], from_step,
                             [str(a) for a in self.forbidden], reason)
        try:
            res = plan_task(domain, problem, planner=self.planner, time_limit=limit)
        except (NoSolutionError, PlannerTimeoutError) as exc:
            rec.time, rec.solved = time.perf_counter() - t0, False
            rec.reason = (reason + "; " if reason else "") + f"no plan: {exc.message}"
            self.task_time += rec.time
            self.result.plans.append(rec)
            if index == 0 and not self.forbidden:
                raise
            if isinstance(exc, PlannerTimeoutError) and remaining is not None and remaining <= limit:
                raise _Budget(f"the time budget ({self.time_budget:g} s) is exhausted: task plan {index + 1} "
                              f"was not found in the {limit:.3g} s left") from None
            self.on_event(f"task plan {index + 1}: none ({exc.message})")
            return None
        rec.time = time.perf_counter() - t0
        rec.planner = res.planner
        self.task_time += rec.time
        actions = list(res.plan.actions)
        rec.actions = [str(a) for a in actions]
        self.result.plans.append(rec)
        self.on_event(f"task plan {index + 1} ({res.planner}, {rec.time:.2f} s, {len(actions)} steps"
                      + (f", after {from_step} refined steps" if index else "") + "):")
        for k, a in enumerate(actions, 1):
            self.on_event(f"  {k:2d}. {a}")
        return actions

    def _apply_sym(self, sym, action: GroundAction):
        from ..task.ground import plan_states
        from ..task.modify import with_initial_state

        return plan_states(self.s.domain, with_initial_state(self.s.problem, sym), [action])[1]

    def elapsed(self) -> float:
        return time.perf_counter() - self.t0

    # -------------------------------------------------------------- refinement

    def _context(self, action: GroundAction, world: WorldState):
        name = action.name
        plugin = self.s.registry.get(name)            # ActionPluginError: bad input, raised
        try:
            entry = self.s.config.find_entry((name, *action.args), param_names=self.s.params.get(name))
        except EntryMatchError as exc:
            return plugin, None, exc.message
        self.invocations += 1
        rng = np.random.default_rng(np.random.SeedSequence([self.service.seed, self.invocations, 1]))
        ctx = ActionContext(action, entry, world, self.service, self.s.config, rng=rng,
                            log=logging.getLogger("kauthpy.actions"), time_limit=self.time_limit)
        return plugin, ctx, ""

    def _pull(self, gen, frame_world: WorldState, rec: ActionRecord, plugin):
        """(result, world after it, task-file blocks) of the next REFINED alternative whose changes apply;
        None when the plugin has nothing left."""
        while True:
            if self.time_budget is not None and self.elapsed() > self.time_budget:
                raise _Budget(f"the time budget ({self.time_budget:g} s) is exhausted")
            self.service.begin_step(frame_world)
            calls0 = len(self.service.calls)
            t0 = time.perf_counter()
            # a plugin gets the budget's rest and STUCK_GRACE; one that still has not returned is stopped
            limit = None if self.time_budget is None else max(0.0, self.time_budget - self.elapsed()) + STUCK_GRACE
            try:
                with cwd_kept(), watchdog(limit):
                    result = next(gen)
            except StopIteration:
                return None
            except PluginStuck:
                name = plugin.file.name if plugin is not None else "the plugin"
                raise _Budget(f"action plugin {name} did not return from {rec.action} within the time budget "
                              f"({self.time_budget:g} s and {STUCK_GRACE:g} s more); it was interrupted") from None
            rec.time += time.perf_counter() - t0
            calls = self.service.calls[calls0:]
            rec.calls += len(calls)
            rec.motion_time += sum(c.time for c in calls)
            if result.status is ActionStatus.ERROR:
                name = plugin.file.name if plugin is not None else "the plugin"
                raise ActionError(result.message or f"{name} reported an error for {rec.action}")
            if result.status is ActionStatus.NO_ALTERNATIVE:
                if result.message:
                    rec.attempts.append(Attempt(result.alternative, "no alternative", result.message))
                return None
            if result.status is ActionStatus.NO_MOTION:
                rec.attempts.append(Attempt(result.alternative, "no motion", result.message))
                self.on_event(f"      {result.alternative or 'alternative'}: no motion: {result.message}")
                continue
            try:
                world, notes, blocks = self._accept(result, frame_world)
            except _Rejected as exc:
                rec.attempts.append(Attempt(result.alternative, "no motion", str(exc)))
                self.on_event(f"      {result.alternative or 'alternative'}: rejected: {exc}")
                continue
            rec.attempts.append(Attempt(result.alternative, "refined", result.message))
            rec.alternative, rec.message, rec.notes = result.alternative, result.message, notes
            rec.segments = [(b.kind, len(b.confs), "+".join(b.objects)) for b, _ in blocks]
            return result, world, blocks

    def _flags_for(self, seg: Segment, world: WorldState):
        p = self.s.kproblem
        cf = seg.control_file or world.control_file
        if cf:
            try:
                f = flags_of(self.service.controls_for(cf))
                if conf_width(p, f) == len(seg.confs[0]):
                    return f
            except KauthpyError:
                pass
        options = layouts_for_width(p, len(seg.confs[0]), [self.service.flags])
        if not options:
            raise _Rejected(f"a {seg.kind} has Confs of {len(seg.confs[0])} numbers, which fit no layout of "
                            f"{p.file.name}")
        return options[0]

    def _world_flags(self, world: WorldState):
        p = self.s.kproblem
        if world.conf is None:
            return None
        if world.control_file:
            try:
                f = flags_of(self.service.controls_for(world.control_file))
                if conf_width(p, f) == len(world.conf):
                    return f
            except KauthpyError:
                pass
        options = layouts_for_width(p, len(world.conf), [self.service.flags])
        return options[0] if options else None

    def _accept(self, result: ActionResult, world: WorldState):
        """(world after an accepted result, notes, task-file blocks with their control files), the result
        replayed like a task file; _Rejected when it cannot be.

        A block carries the held objects that move along it. One object: a Transfer on its link. Several
        (both hands hold a glass while the base moves): a MultiTransfer on the nearest link that holds
        them all rigidly along the block (no joint between it and their links moves), since a task file
        gives one robot and one link per block; none such: _Rejected.
        """
        p = self.s.kproblem
        notes: list[str] = []
        blocks: list = []
        poses = {o: quat_pose(v) for o, v in world.object_poses.items()}
        held = dict(world.attachments)
        wflags = self._world_flags(world)
        state = (wflags, np.asarray(world.conf, float)) if wflags is not None else None
        last_cf = world.control_file
        released = {ch.object for ch in result.changes if ch.kind == "detach"}
        for k, seg in enumerate(result.segments):
            flags = self._flags_for(seg, world)
            rows = np.asarray(seg.confs, float)
            if state is not None:
                jump = float(np.max(np.abs(physical_key(p, *state) - physical_key(p, flags, rows[0]))))
                if jump > JUMP_TOLERANCE:
                    holding = sorted(o for o, (r, l) in held.items() if np.max(np.abs(
                        link_frame(p, *state, r, l) - link_frame(p, flags, rows[0], r, l))) > 1e-6)
                    if holding and not self.allow_jumps:
                        raise _Rejected(f"segment {k + 1} ({seg.kind}) starts {jump:.3g} away from where the robot "
                                        f"is, moving the hand that holds {', '.join(holding)}, which a task file "
                                        "would leave behind (the replay attaches an object where it stands)"
                                        + (f"; {result.message}" if result.message else "")
                                        + " (allow_jumps / --allow-jumps accepts it, as ktmpb does)")
                    notes.append(f"segment {k + 1} ({seg.kind}) starts {jump:.3g} away from where the robot is "
                                 "(a jump)")
            carried = {}                                     # object -> (robot, link) along this segment
            if seg.kind == "Transfer":
                carried[seg.object] = (seg.robot, seg.link)
            for obj, (r, l) in held.items():          # an object this step releases rides only where told
                if obj not in carried and obj not in released and _moves(p, flags, rows, r, l):
                    carried[obj] = (r, l)
            for obj in carried:
                if obj not in poses:
                    ob = p.obstacle(obj)
                    if ob is None:
                        raise _Rejected(f"a Transfer carries '{obj}', which {p.file.name} has no obstacle for")
                    poses[obj] = ob.home.copy()
            block = self._block(seg, rows, flags, carried)
            robot, link = block.robot, block.link
            for obj in block.objects:
                rel = np.linalg.inv(link_frame(p, flags, rows[0], robot, link)) @ pose_to_matrix(poses[obj])
                poses[obj] = pose_to_matrix_from(link_frame(p, flags, rows[-1], robot, link) @ rel)
            if block.kind != seg.kind:
                notes.append(f"segment {k + 1}: {block.kind} of {', '.join(block.objects)} on link {link} "
                             "(every held object that moves is carried)")
            blocks.append((block, seg.control_file))
            state = (flags, rows[-1])
            last_cf = seg.control_file or last_cf
        if state is None:
            raise _Rejected("the robots' configuration is unknown")
        end = state[1]
        for ch in result.changes:
            if ch.kind == "attach":
                if ch.object in held:
                    raise ActionError(f"cannot attach {ch.object}: it is already held by robot {held[ch.object][0]}")
                if ch.object not in poses:
                    ob = p.obstacle(ch.object)
                    if ob is None:
                        raise ActionError(f"cannot attach '{ch.object}': {p.file.name} has no such obstacle")
                    poses[ch.object] = ob.home.copy()
                self._try_attach(ch.object, ch.robot, ch.link, state, poses, held)
                held[ch.object] = (ch.robot, ch.link)
            elif ch.kind == "detach":
                if held.pop(ch.object, None) is None:
                    raise ActionError(f"cannot detach {ch.object}: it is not held")
                if ch.pose is not None:
                    want = quat_pose(ch.pose)
                    if np.max(np.abs(want[:3] - poses[ch.object][:3])) > 1e-3:
                        notes.append(f"{ch.object} is left where the hand put it, "
                                     f"{tuple(round(v, 4) for v in axis_angle_pose(poses[ch.object])[:3])}, "
                                     f"not at the pose the plugin gave")
            elif ch.kind == "set_pose":
                if ch.object in held:
                    raise ActionError(f"cannot set the pose of {ch.object}: it is held")
                poses[ch.object] = quat_pose(ch.pose)
                notes.append(f"{ch.object} was moved by set_pose; a task file cannot record that")
        goal = self.service.goal_of(end)
        controls, cf = (goal if goal is not None else (None, last_cf))
        if goal is None and result.segments:
            notes.append("the last segment was not planned by the motion service; the current controls are unknown")
        if not result.segments:
            controls, cf = world.controls, world.control_file
        new = WorldState({o: axis_angle_pose(v) for o, v in poses.items()}, held, controls, cf,
                         tuple(float(v) for v in end))
        return new, notes, blocks

    def _block(self, seg: Segment, rows: np.ndarray, flags, carried: dict):
        """The task-file block of a segment carrying `carried` (object -> (robot, link))."""
        from ..formats.taskfile_xml import Segment as Block

        confs = seg.confs
        if not carried:
            return Block("Transit", confs)
        if len(carried) == 1:
            (obj, (r, l)), = carried.items()
            return Block("Transfer", confs, (obj,), r, l)
        robots = {r for r, _ in carried.values()}
        if len(robots) > 1:
            raise _Rejected(f"{', '.join(carried)} move together but are held by different robots; a task-file "
                            "block carries objects of one robot")
        robot = robots.pop()
        link = _rigid_holder(self.s.kproblem, flags, rows, robot, [l for _, l in carried.values()])
        if link is None:
            raise _Rejected(f"{', '.join(carried)} move together on links that move relative to each other; a "
                            "task-file block carries them on one link")
        return Block("MultiTransfer", confs, tuple(sorted(carried)), robot, link)

    def _try_attach(self, obj, robot, link, state, poses, held) -> None:
        from ..errors import QueryError

        p = self.s.kproblem
        flags, row = state
        world = self.service.pool.get(flags)
        free = {o: v for o, v in poses.items() if o not in held}
        try:
            stage(world, p, flags, row, free, {})
            world.attach(obj, robot, link)
        except QueryError as exc:
            raise _Rejected(f"cannot attach {obj} to robot {robot} link {link}: {exc.message}") from None
        finally:
            if obj in world.attached:
                world.detach(obj)

    # -------------------------------------------------------------- the loop

    def run(self) -> TampResult:
        res = self.result
        if self.time_budget is not None:          # no motion query plans past the budget either
            self.service.deadline = self.t0 + self.time_budget
        world0 = initial_world(self.s.config, self.s.kproblem)
        self.service.set_control_file(world0.control_file)
        conf0 = self.s.kproblem.robot_controls.conf(
            self.s.kproblem.robot_controls.check(world0.controls, "the <Robot> controls of <Initial>"))
        world0 = WorldState(world0.object_poses, {}, world0.controls, world0.control_file,
                            tuple(float(v) for v in conf0))
        from ..task.ground import initial_state

        sym0 = initial_state(self.s.domain, self.s.problem)
        frames: list[_Frame] = []
        try:
            pending = self._plan(None, 0, "")
            plan_id = 0
            while True:
                if pending is None:                  # no plan from here: back up one step
                    if not frames:
                        raise _Budget("no plan is left to try")
                    frame = frames.pop()
                    frame.record.status = "backtracked"
                    self.on_event(f"backing up to {frame.action}: asking its plugin for another alternative")
                    got = self._pull(frame.gen, frame.world_before, frame.record, frame.plugin)
                    if got is not None:
                        result, world, blocks = got
                        frame.record.status = "refined"
                        frame.segments = blocks
                        frame.world_after = world
                        frames.append(frame)
                        self.on_event(f"      refined another way ({frame.record.alternative or 'next alternative'})")
                        pending = self._plan(frame.sym_after, len(frames),
                                             f"after another alternative of {frame.action}")
                        plan_id = len(res.plans) - 1
                        continue
                    self._infeasible(frame.action, "no continuation of it could be refined", frame.plan)
                    pending = self._plan(frame.sym_before, len(frames), f"after {frame.action} led nowhere")
                    plan_id = len(res.plans) - 1
                    continue
                if not pending:
                    break
                action = pending[0]
                world = frames[-1].world_after if frames else world0
                sym = frames[-1].sym_after if frames else sym0
                rec = ActionRecord(str(action), plan_id)
                res.history.append(rec)
                self.on_event(f"step {len(frames) + 1}: {action}")
                plugin, ctx, missing = self._context(action, world)
                rec.plugin = str(plugin.file)
                if ctx is None:
                    rec.status = "infeasible"
                    rec.message = missing
                    self._infeasible(action, f"no tampconfig entry: {missing}", plan_id)
                    pending = self._plan(sym, len(frames), f"{action} has no tampconfig entry")
                    plan_id = len(res.plans) - 1
                    continue
                gen = run_plugin(plugin, ctx)
                got = self._pull(gen, world, rec, plugin)
                if got is None:
                    rec.status = "infeasible"
                    why = "; ".join(dict.fromkeys(_reason(a, action) for a in rec.attempts
                                                  if a.status != "refined")) or "the plugin had no alternative"
                    self._infeasible(action, why, plan_id)
                    pending = self._plan(sym, len(frames), f"{action} could not be refined")
                    plan_id = len(res.plans) - 1
                    continue
                result, new_world, blocks = got
                rec.status = "refined"
                self.on_event(f"      refined{(' (' + rec.alternative + ')') if rec.alternative else ''}: "
                              + ", ".join(f"{k}{'(' + o + ')' if o else ''} {n} Confs" for k, n, o in rec.segments)
                              + f"; motion planning {rec.motion_time:.2f} s")
                for n in rec.notes:
                    self.on_event(f"      note: {n}")
                frames.append(_Frame(action, plan_id, gen, world, sym, self._apply_sym(sym, action),
                                     list(pending[1:]), rec, blocks, plugin, new_world))
                pending = pending[1:]
        except _Budget as exc:
            res.solved = False
            res.message = self._failure_message(str(exc))
            self._finish(frames, validate=False)
            return res
        res.actions = [f.record for f in frames]
        self._finish(frames, validate=True)
        return res

    def _infeasible(self, action: GroundAction, reason: str, plan: int) -> None:
        self.result.infeasible.append(Infeasible(str(action), reason, plan))
        if action not in self.forbidden:
            self.forbidden.append(action)
        self.on_event(f"      infeasible: {action}: {reason}")

    def _failure_message(self, why: str) -> str:
        items = list(dict.fromkeys(str(i) for i in self.result.infeasible))
        shown = "; ".join(items[:SHOWN_INFEASIBLE]) or "none"
        more = f"; and {len(items) - SHOWN_INFEASIBLE} more (the result's 'infeasible' lists them all)" \
            if len(items) > SHOWN_INFEASIBLE else ""
        return f"no refinable plan ({why}); infeasible actions: {shown}{more}"

    def _finish(self, frames: list[_Frame], *, validate: bool) -> None:
        res = self.result
        cfg, p = self.s.config, self.s.kproblem
        segments = [b for f in frames for b in f.segments]
        motion = sum(c.time for c in self.service.calls)
        if validate:
            task = TaskFile(p.file.name, tuple(ObjectPose(o.kthname, o.pose) for o in cfg.objects),
                            tuple(b for b, _ in segments))
            res.task = task
            res.control_files = [cf for _, cf in segments]
            t0 = time.perf_counter()
            rep = replay_task(task, p, initial_poses={o.kthname: o.pose for o in cfg.objects},
                              control_files=res.control_files, resolution=self.resolution,
                              pool=self.service.pool, file="(refined task)")
            res.validation = rep
            res.timings["validation"] = time.perf_counter() - t0
            if rep.ok:
                res.solved = True
                res.text = taskfile_to_string(task)
                res.message = (f"refined {len(frames)} steps into {len(segments)} blocks"
                               + (f" after {len(res.plans) - 1} replan(s)" if len(res.plans) > 1 else ""))
            else:
                res.solved = False
                res.message = ("the refined task failed its re-validation: "
                               + "; ".join(str(i) for i in rep.errors[:3]))
        else:
            res.timings["validation"] = 0.0
        res.timings["task_planning"] = self.task_time
        res.timings["motion_planning"] = motion
        res.timings["total"] = self.elapsed()
        res.timings["other"] = max(0.0, res.timings["total"] - self.task_time - motion - res.timings["validation"])


def _moves(problem, flags, rows: np.ndarray, robot: int, link: int) -> bool:
    """True when a link's frame changes along Conf rows."""
    first = link_frame(problem, flags, rows[0], robot, link)
    return any(float(np.max(np.abs(link_frame(problem, flags, r, robot, link) - first))) > 1e-9 for r in rows[1:])


def _rigid_holder(problem, flags, rows: np.ndarray, robot: int, links: list[int]) -> int | None:
    """The deepest link from which no joint to any of `links` moves along the rows (None: there is none)."""
    model = problem.robots[robot].model

    def chain(k: int) -> list[int]:
        out = []
        while k >= 0:
            out.append(k)
            k = model.links[k].parent
        return out

    chains = [chain(l) for l in links]
    common = [k for k in chains[0] if all(k in c for c in chains[1:])]
    if not common:
        return None
    top = common[0]                                # the deepest common ancestor
    from .motion_service import robot_states

    joints = np.array([robot_states(problem, flags, r)[robot][1] for r in rows])
    for c in chains:
        for k in c[:c.index(top)]:                 # the links between `top` and a holding link
            if k > 0 and np.ptp(joints[:, k - 1]) > 1e-12:
                return None
    return top


def _reason(a: Attempt, action: GroundAction) -> str:
    msg = a.message
    prefix = f"{action}: "
    if msg.startswith(prefix):
        msg = msg[len(prefix):]
    if a.alternative and not msg.startswith(a.alternative):
        msg = f"{a.alternative}: {msg}"
    return msg


class _Rejected(Exception):
    """An alternative whose changes cannot be applied (e.g. the object touches the hand when attached)."""


# --------------------------------------------------------------------------- API

def solve_tamp(tampconfig_path: str | Path, *, planner: str | None = None, seed: int | None = None,
               actions_dirs: Sequence[str | Path] = (), time_budget: float | None = 600.0, replan_budget: int = 20,
               time_limit: float | None = None, models: tuple = (), resolution: str = "default",
               allow_jumps: bool = False, params: dict | None = None,
               on_event: Callable[[str], None] | None = None, restarts: bool = True) -> TampResult:
    """Plan a tampconfig's task and refine it into motions (see the module docstring).

    planner: the task planner (None: the first installed one that fits); seed: makes the run repeat
    exactly (None: drawn, and reported in the result); time_budget: seconds for the whole search;
    replan_budget: how many times the task planner may be called again; time_limit: seconds per motion
    query (None: the problem file's _Max Planning Time); allow_jumps: accept a segment that starts away
    from where the robot is while it holds an object (ktmpb does; the object is then left where it stands
    in a replay), else that alternative fails; params: motion-planner parameter overrides (Kautham
    keys, e.g. {"_Simplify Solution": "1"}) on top of the problem file's; restarts False: an omplRRT
    problem grows one tree per query, as Kautham's (motion/restarts.py). Bad input raises a
    KauthpyError; an unsolvable first task raises UnsolvableTaskError; a search that runs out of
    budgets returns solved=False.
    """
    t0 = time.perf_counter()
    setup = load_setup(tampconfig_path, actions_dirs, models)
    pipe = _Pipeline(setup, planner=planner, seed=seed, time_budget=time_budget, replan_budget=replan_budget,
                     time_limit=time_limit, resolution=resolution, on_event=on_event, allow_jumps=allow_jumps,
                     params=params, restarts=restarts)
    pipe.t0 = t0
    try:
        return pipe.run()
    finally:
        pipe.service.close()


__all__ = ["ActionError", "ActionRecord", "Attempt", "Infeasible", "TampNoSolution", "TampResult",
           "TaskPlanRecord", "initial_world", "load_setup", "solve_tamp"]
