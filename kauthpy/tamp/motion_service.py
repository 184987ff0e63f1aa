"""The real MotionService: kauthpy.planning over a Problem, one PybulletWorld per Conf-row layout.

A control file decides which robots have their base in the Conf row (SE3 or not), so the row layout
can change when a plugin swaps control files (Kautham's setRobControlsNoQuery); the service keeps one
collision world per layout (`WorldPool`) and mirrors the scene into whichever one a call needs.

The scene follows the task-file replay rules (kautham-formats.md §6.3), so what the service plans is
what `kauthpy validate` later checks: an object held in the WorldState rides on its link with the
transform it had when it was attached; an object a plugin carries for part of a step (`attached=` of
an object the world does not hold) is attached at the first Conf of that motion where it stands then,
and a chain of motions within one step (each starting where the last ended) carries it along.

Seeds: call k of a service with seed s plans with SeedSequence([s, k]), so a run repeats exactly. A
query whose path fails the independent re-validation is planned again with the next seed (up to
`retries` times), and one with no exact solution in time once more (`timeout_retries`); a query whose
start or goal collides is not retried.
"""

from __future__ import annotations

import copy
import logging
import math
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from ..errors import ControlError, KauthpyError, QueryError
from ..formats.controls_xml import parse_controls
from ..model.controls import ControlSet, from_spec
from ..model.problem import Problem
from ..model.se3 import axis_angle_from_quat, axis_angle_quat, matrix_to_quat, pose_to_matrix
from .protocol import Controls, Motion, WorldState

log = logging.getLogger("kauthpy.tamp")
MIN_QUERY_TIME = 0.01   # seconds a query needs at least; with less of the run's budget left it fails at once

Flags = tuple[bool, ...]


# --------------------------------------------------------------------------- poses and layouts

def quat_pose(pose7) -> np.ndarray:
    """Kautham object pose (x y z ax ay az θ, axis-angle) → x y z qx qy qz qw."""
    p = [float(v) for v in pose7]
    return np.concatenate([p[:3], axis_angle_quat(*p[3:7])])


def axis_angle_pose(qpose) -> tuple[float, ...]:
    """x y z qx qy qz qw → Kautham object pose x y z ax ay az θ."""
    q = np.asarray(qpose, float)
    return tuple(float(v) for v in np.concatenate([q[:3], axis_angle_from_quat(q[3:7] / np.linalg.norm(q[3:7]))]))


def pose_matrix(pose) -> np.ndarray:
    """4x4 transform of a 4x4 matrix, or of 7 numbers x y z ax ay az θ (axis-angle, the protocol's poses)."""
    a = np.asarray(pose, dtype=float)
    if a.shape == (4, 4):
        return a.copy()
    if a.size != 7 or not np.all(np.isfinite(a)):
        raise QueryError(f"a pose is 7 finite numbers x y z ax ay az θ (or a 4x4 matrix), found {a.tolist()}")
    return pose_to_matrix(quat_pose(a))


def flags_of(controls: ControlSet) -> Flags:
    """Which robots have their base in the Conf row under a control set."""
    return tuple(bool(f) for f in controls.se3)


def conf_width(problem: Problem, flags: Flags) -> int:
    """Numbers in a Conf row of `problem` when the robots' bases follow `flags`."""
    return sum(7 * bool(f) + b.dof for b, f in zip(problem.robots, flags))


def layouts_for_width(problem: Problem, width: int, prefer: Sequence[Flags] = ()) -> list[Flags]:
    """Every SE3 layout whose Conf rows have `width` numbers, the `prefer`red ones first."""
    n = len(problem.robots)
    found = []
    for mask in range(1 << n):
        flags = tuple(bool(mask >> (n - 1 - i) & 1) for i in range(n))
        if conf_width(problem, flags) == width:
            found.append(flags)
    found.sort(key=lambda f: (0 if f in prefer else 1, prefer.index(f) if f in prefer else 0,
                              [not x for x in f]))
    return found


def robot_states(problem: Problem, flags: Flags, row) -> list[tuple[np.ndarray, np.ndarray]]:
    """(base pose x y z qx qy qz qw, joints) per robot of a Conf row laid out by `flags`."""
    row = np.asarray(row, dtype=float).ravel()
    if row.size != conf_width(problem, flags):
        raise ControlError(f"a Conf row of this layout has {conf_width(problem, flags)} numbers, found {row.size}")
    out, i = [], 0
    for body, se3 in zip(problem.robots, flags):
        if se3:
            base, i = row[i:i + 7], i + 7
        else:
            base = body.home
        out.append((np.asarray(base, float), row[i:i + body.dof]))
        i += body.dof
    return out


def physical_key(problem: Problem, flags: Flags, row) -> np.ndarray:
    """The physical state of a Conf row, comparable across layouts (base pose and joints of each robot;
    the quaternion's sign made canonical, w >= 0)."""
    parts = []
    for b, j in robot_states(problem, flags, row):
        b = np.array(b, dtype=float)
        if b[6] < 0 or (b[6] == 0 and b[3:6][np.flatnonzero(b[3:6])[:1]].sum() < 0):
            b[3:] = -b[3:]
        parts.append(np.concatenate([b, j]))
    return np.concatenate(parts)


def link_frame(problem: Problem, flags: Flags, row, robot: int, link: int) -> np.ndarray:
    """World 4x4 frame of Kautham link `link` of robot `robot` at a Conf row."""
    if not 0 <= robot < len(problem.robots):
        raise QueryError(f"robot index {robot} is out of range (the problem's robots are numbered 0 to "
                         f"{len(problem.robots) - 1})")
    model = problem.robots[robot].model
    if not 0 <= link < len(model.links):
        raise QueryError(f"robot {problem.robots[robot].name} has no link {link} (its links are numbered 0 to "
                         f"{len(model.links) - 1})")
    base, joints = robot_states(problem, flags, row)[robot]
    return model.link_transforms(pose_to_matrix(base), joints)[link]


def same_state(problem: Problem, a: tuple[Flags, np.ndarray], b: tuple[Flags, np.ndarray],
               tol: float = 1e-7) -> bool:
    """True when two (layout, row) pairs put every robot in the same place."""
    ka, kb = physical_key(problem, *a), physical_key(problem, *b)
    return ka.shape == kb.shape and bool(np.allclose(ka, kb, atol=tol, rtol=0.0))


# --------------------------------------------------------------------------- worlds

class WorldPool:
    """One PybulletWorld per SE3 layout of a problem, built on first use and closed together."""

    def __init__(self, problem: Problem, *, touch: float = 0.0):
        self.problem = problem
        self.touch = touch
        self._worlds: dict[Flags, object] = {}
        self.build_time = 0.0

    def get(self, flags: Flags):
        """The world whose Conf rows follow `flags`."""
        w = self._worlds.get(flags)
        if w is None:
            from ..collision.pybullet_world import PybulletWorld

            t0 = time.perf_counter()
            shadow = copy.copy(self.problem)
            shadow.robot_controls = copy.copy(self.problem.robot_controls)
            shadow.robot_controls.se3 = list(flags)
            shadow.attached = []                 # initial attachments are replayed by the scene
            w = PybulletWorld(shadow, touch=self.touch)
            self._worlds[flags] = w
            self.build_time += time.perf_counter() - t0
        return w

    def worlds(self):
        """The worlds built so far."""
        return list(self._worlds.values())

    def close(self) -> None:
        """Close every world."""
        for w in self._worlds.values():
            w.close()
        self._worlds.clear()


def stage(world, problem: Problem, flags: Flags, row, poses: Mapping[str, np.ndarray],
          carried: Mapping[str, tuple[int, int, np.ndarray]]) -> None:
    """Put a world in a scene: free objects at `poses` (quaternion poses), the robots at `row`, and each
    carried object attached to its link at the pose `carried[obj][2]` (link→object relative transform)."""
    for obj in list(world.attached):
        if obj in poses or obj in carried:
            world.detach(obj)
    for obj, pose in poses.items():
        if obj in carried:
            continue
        if not np.allclose(world.obstacle_pose(obj), pose, atol=1e-12, rtol=0):
            world.set_obstacle_pose(obj, pose)
    world.set_conf(row)
    for obj, (robot, link, rel) in carried.items():
        t = link_frame(problem, flags, row, robot, link) @ rel
        world.set_obstacle_pose(obj, np.concatenate([t[:3, 3], matrix_to_quat(t[:3, :3])]))
        world.attach(obj, robot, link)


# --------------------------------------------------------------------------- the service

@dataclass
class CallRecord:
    """One MotionService.plan call: what was asked and how it ended."""

    control_file: str
    solved: bool
    time: float
    seed: int
    message: str = ""
    states: int = 0
    solve_time: float = 0.0         # the planner's solve call
    simplify_time: float = 0.0      # path simplification
    checks: int = 0                 # collision checks of the planner
    trees: int = 1                  # trees the planner grew (omplRRT's restarts)


@dataclass
class _Placed:
    pose: np.ndarray            # quaternion pose where a plan call of this step left the object
    flags: Flags
    row: np.ndarray             # ... at the end of that call


class KauthpyMotionService:
    """MotionService over a loaded Problem (see the module docstring); plugins get it as ctx.motion."""

    def __init__(self, problem: Problem, *, seed: int | None = None, planner: str | None = None,
                 params: Mapping[str, str] | None = None, time_limit: float | None = None,
                 resolution: str = "default", pool: WorldPool | None = None, retries: int = 2,
                 timeout_retries: int = 1, restarts: bool = True):
        self.problem = problem
        self.seed = int(np.random.SeedSequence().generate_state(1)[0] & 0x7FFFFFFF) if seed is None else int(seed)
        if self.seed < 0:
            raise KauthpyError(f"seed must be a non-negative integer, got {self.seed}")
        self.planner = planner
        self.params = dict(params or {})
        self.time_limit = time_limit
        self.deadline: float | None = None      # perf_counter time no query may plan past (a run's budget)
        self.resolution = resolution
        self.restarts = restarts                # omplRRT's restarts (motion/restarts.py)
        self.retries = retries                  # a path that fails the independent re-validation: plan again
        self.timeout_retries = timeout_retries  # no exact solution in time: plan again (another seed)
        self.pool = pool or WorldPool(problem)
        self.calls: list[CallRecord] = []
        self._cache: dict[tuple, ControlSet] = {}
        self._derived: dict[str, ControlSet] = {}          # posture_kept() control sets, by name
        self._control_file: str | None = problem.robot_controls.file
        self._controls: np.ndarray | None = None
        self._poses: dict[str, np.ndarray] = {}          # free objects at the step start
        self._held: dict[str, tuple[int, int]] = {}       # held by the world: robot, link
        self._placed: dict[str, _Placed] = {}             # where calls of this step left objects
        self._goals: dict[tuple, tuple[Controls, str]] = {}
        self._state: tuple[Flags, np.ndarray] | None = None      # where the robots are (layout, row)
        self._at: tuple[str | None, Controls | None] = (None, None)  # ... as (control file, controls)
        self.edge_resolutions: dict[tuple, dict] = {}     # last Conf row → the planner's edge resolution
        self.ik_failure = ""                              # why the last ik() returned None
        self.ik_error = (math.nan, math.nan)              # (metres, radians) of the last ik() answer

    # ------------------------------------------------------------------ control files

    @property
    def flags(self) -> Flags:
        """The SE3 layout of the current control set."""
        return flags_of(self.problem.robot_controls)

    @property
    def control_file(self) -> str | None:
        """The current robot control file."""
        return self._control_file

    def controls_for(self, path: str | Path) -> ControlSet:
        """The control set of a file over this problem's robots (cached)."""
        derived = self._derived.get(str(path))
        if derived is not None:
            return derived
        p = self.problem.search.require(str(path), file=str(self.problem.file), line=None, element="Controls",
                                        what="robot control file")
        prev = tuple(self.problem.robot_controls.se3)
        key = (str(p), prev[1:])
        cs = self._cache.get(key)
        if cs is None:
            cs = from_spec(parse_controls(p), self.problem.robots, list(prev))
            self._cache[key] = cs
        return cs

    def set_control_file(self, path: str | Path) -> None:
        """Load a control file; later calls use it (Kautham's setRobControlsNoQuery)."""
        cs = self.controls_for(path)
        if cs is not self.problem.robot_controls:
            self.problem.robot_controls = cs
            self._controls = None
        self._control_file = str(cs.file) if cs.file else str(path)

    def posture_kept(self, control_file: str | Path) -> str | None:
        """Name of a control set serving `control_file`'s controls with every joint it does not control held
        where the robots are now (instead of at the file's offsets); None when nothing would change.

        This is how a robot that carries an object moves in a control set that otherwise fixes its arm and
        hand in another posture (a base control set whose hand would close through the held object). The
        name works as a control file for this service (plan, set_control_file, controls_at, ...); Kautham
        has no such file, and task files do not name control files, so nothing is written for it.
        """
        if self._state is None:
            return None
        cs = self.controls_for(control_file)
        states = robot_states(self.problem, *self._state)
        offsets = [o.copy() for o in cs.offsets]
        changed = False
        for bi, (body, K) in enumerate(zip(cs.bodies, cs.K)):
            joints = states[bi][1]
            span = body.upper - body.lower
            for j in range(body.dof):
                if not body.movable[j] or span[j] == 0.0 or np.any(K[6 + j] != 0.0):
                    continue
                p = float(np.clip((joints[j] - body.lower[j]) / span[j], 0.0, 1.0))
                if abs(p - offsets[bi][6 + j]) > 1e-12:
                    offsets[bi][6 + j] = p
                    changed = True
        if not changed:
            return None
        for name, d in self._derived.items():
            if d.K is cs.K and all(np.array_equal(a, b) for a, b in zip(d.offsets, offsets)):
                return name
        name = f"{cs.file or control_file} (posture kept {len(self._derived) + 1})"
        self._derived[name] = ControlSet(cs.names, cs.bodies, cs.K, offsets, list(cs.se3), name)
        return name

    # ------------------------------------------------------------------ scene

    def begin_step(self, world: WorldState) -> None:
        """Mirror a WorldState: its control file and controls, free objects, held objects."""
        if world.control_file is not None:
            self.set_control_file(world.control_file)
        self._controls = (None if world.controls is None else
                          self.problem.robot_controls.check(world.controls, "current controls"))
        flags = self.flags
        row = self.current_row(world)
        self._poses = {o: quat_pose(p) for o, p in world.object_poses.items()}
        self._held = {}
        for obj, (robot, link) in world.attachments.items():
            if obj not in world.object_poses:
                raise QueryError(f"held object {obj} has no pose in the world state")
            self._held[obj] = (int(robot), int(link))
        self._placed = {}
        self._state = (flags, row.copy())
        self._at = (self._control_file, None if self._controls is None else tuple(float(v) for v in self._controls))

    def current_row(self, world: WorldState | None = None) -> np.ndarray:
        """The Conf row of the current controls (or of the world's last Conf when it fits the layout)."""
        width = conf_width(self.problem, self.flags)
        if world is not None and world.conf is not None and len(world.conf) == width:
            return np.asarray(world.conf, float)
        if self._controls is None:
            raise QueryError("the current controls are unknown (no <Robot> in <Initial> and no motion yet)")
        return self.problem.robot_controls.conf(self._controls)

    def held_relative(self, obj: str, controls: Sequence[float] | None = None) -> np.ndarray | None:
        """link→object transform of an object the world holds, as a Transfer starting at `controls`
        (current control file; None: where the robots are) would attach it; None when it is not held."""
        h = self._held.get(obj)
        if h is None:
            return None
        if controls is None:
            if self._state is None:
                return None
            flags, row = self._state
        else:
            flags, row = self.flags, self.problem.robot_controls.conf(self.problem.robot_controls.check(controls))
        _, carried, _ = self._scene(flags, row, {obj: h})
        return carried[obj][2].copy()

    def _scene(self, flags: Flags, row: np.ndarray, attached: Mapping[str, tuple[int, int]]):
        """(free poses, carried, chained) at the start of a call from `row` carrying `attached`.

        An object stands where the step began, unless an earlier call of this step that ended at `row`
        moved or passed it (then it stands where that call left it: `chained`); a carried object is
        attached where it stands, as a task-file replay attaches at the first Conf of a Transfer.
        """
        poses, carried, chained = {}, {}, set()
        for obj in set(self._poses) | set(self._placed):
            placed = self._placed.get(obj)
            if placed is not None and same_state(self.problem, (placed.flags, placed.row), (flags, row)):
                pose = placed.pose
                chained.add(obj)
            elif obj in self._poses:
                pose = self._poses[obj]
            else:
                continue
            if obj in attached:
                robot, link = attached[obj]
                rel = np.linalg.inv(link_frame(self.problem, flags, row, robot, link)) @ pose_to_matrix(pose)
                carried[obj] = (robot, link, rel)
            else:
                poses[obj] = pose
        for obj, (robot, link) in attached.items():
            if obj not in carried:
                ob = self.problem.obstacle(obj)
                if ob is None:
                    raise QueryError(f"cannot carry '{obj}': the problem has no such obstacle")
                rel = np.linalg.inv(link_frame(self.problem, flags, row, robot, link)) @ pose_to_matrix(ob.home)
                carried[obj] = (robot, link, rel)
        return poses, carried, chained

    def world_poses(self) -> dict[str, tuple[float, ...]]:
        """Axis-angle poses of the objects as the step began."""
        return {o: axis_angle_pose(p) for o, p in self._poses.items()}

    # ------------------------------------------------------------------ MotionService

    def _next_seed(self) -> int:
        k = len(self.calls)
        return int(np.random.SeedSequence([self.seed, k]).generate_state(1)[0] & 0x7FFFFFFF)

    def plan(self, goal_controls: Sequence[float], *, control_file: str | Path | None = None,
             init_controls: Sequence[float] | None = None, time_limit: float | None = None,
             attached: Mapping[str, tuple[int, int]] | None = None) -> Motion:
        """Plan to `goal_controls` (see MotionService.plan); collision-free ends are required."""
        from ..planning import describe_collision, plan

        if control_file is not None:
            self.set_control_file(control_file)
        rc = self.problem.robot_controls
        goal = rc.check(goal_controls, "goal controls")
        if init_controls is not None:
            init = rc.check(init_controls, "init controls")
        elif self._controls is not None:
            init = self._controls
        else:
            raise QueryError("no init controls given and the current controls are unknown")
        if attached is None:
            attached = dict(self._held)
        attached = {str(o): (int(r), int(l)) for o, (r, l) in dict(attached).items()}
        flags = self.flags
        init_row, goal_row = rc.conf(init), rc.conf(goal)
        world = self.pool.get(flags)
        seed = self._next_seed()
        cf = self._control_file or ""
        t0 = time.perf_counter()
        poses, carried, chained = self._scene(flags, init_row, attached)
        try:
            stage(world, self.problem, flags, init_row, poses, carried)
        except QueryError as exc:
            return self._fail(cf, seed, t0, f"cannot start: {exc.message}")
        for what, row in (("init", init_row), ("goal", goal_row)):
            if not rc.within_bounds(np.asarray(init if what == "init" else goal)):
                return self._fail(cf, seed, t0, f"the {what} controls are outside the control set's bounds")
            if not world.is_valid(row):
                return self._fail(cf, seed, t0, f"the {what} is in collision: {describe_collision(world, row)}")
        failures = 0
        while True:
            cap = None if self.deadline is None else self.deadline - time.perf_counter()
            if cap is not None and cap < MIN_QUERY_TIME:
                return self._fail(cf, seed, t0, "the run's time budget is exhausted")
            try:
                outcome = plan(self.problem, planner=self.planner, params=self.params or None,
                               time_limit=time_limit if time_limit is not None else self.time_limit, seed=seed,
                               resolution=self.resolution, world=world, init_controls=init, goal_controls=goal,
                               time_cap=cap, restarts=self.restarts)
            except QueryError as exc:
                return self._fail(cf, seed, t0, exc.message)
            r = outcome.result
            elapsed = time.perf_counter() - t0
            if outcome.solved:
                break
            why = (f"the path failed re-validation at {len(outcome.failures)} place(s)" if outcome.failures
                   else f"no exact solution ({r.status.value}, {r.solve_time:.2f} s)")
            self.calls.append(CallRecord(cf, False, elapsed, seed, why, r.num_states, r.solve_time,
                                         r.simplify_time, r.collision_checks, r.stats.get("trees", 1)))
            failures += 1
            if failures > (self.retries if outcome.failures else self.timeout_retries):
                return Motion(np.zeros((0, 0)), False, why + (f" ({failures} tries)" if failures > 1 else ""),
                              control_file=cf, time=sum(c.time for c in self.calls[-failures:]))
            log.info("motion query failed (%s); trying again with another seed", why)
            seed, t0 = self._next_seed(), time.perf_counter()
            stage(world, self.problem, flags, init_row, poses, carried)
        path = np.asarray(r.path, dtype=float)
        self.calls.append(CallRecord(cf, True, elapsed, seed, "", r.num_states, r.solve_time, r.simplify_time,
                                     r.collision_checks, r.stats.get("trees", 1)))
        end = path[-1]
        self._goals[tuple(float(v) for v in end)] = (tuple(float(v) for v in goal), cf)
        self.edge_resolutions[tuple(float(v) for v in end)] = dict(r.edge_resolution)
        for obj, (robot, link, rel) in carried.items():
            t = link_frame(self.problem, flags, end, robot, link) @ rel
            self._placed[obj] = _Placed(pose_to_matrix_from(t), flags, end.copy())
        for obj in chained:
            if obj in poses:
                self._placed[obj] = _Placed(poses[obj], flags, end.copy())
        self._controls = goal
        self._state = (flags, end.copy())
        self._at = (cf, tuple(float(v) for v in goal))
        return Motion(path, True, "", control_file=cf, time=elapsed)

    def _fail(self, cf: str, seed: int, t0: float, message: str) -> Motion:
        elapsed = time.perf_counter() - t0
        self.calls.append(CallRecord(cf, False, elapsed, seed, message))
        return Motion(np.zeros((0, 0)), False, message, control_file=cf, time=elapsed)

    def goal_of(self, row) -> tuple[Controls, str] | None:
        """(goal controls, control file) of the solved call whose path ends at `row`, if any."""
        return self._goals.get(tuple(float(v) for v in row))

    def is_valid(self, controls: Sequence[float]) -> bool:
        """True when `controls` (current control file) are inside bounds and collision-free, with each held
        object on its link as it is held where the robots are now."""
        rc = self.problem.robot_controls
        if np.size(controls) != rc.size:            # a plugin's mistake, not an invalid configuration
            raise ControlError(f"is_valid: expected {rc.size} controls (control file {rc.file}), found "
                               f"{np.size(controls)}", file=rc.file)
        try:
            c = rc.check(controls)
        except ControlError:
            return False
        if not rc.within_bounds(c):
            return False
        flags, row = self.flags, rc.conf(c)
        world = self.pool.get(flags)
        held = dict(self._held)
        poses, carried, _ = self._scene(flags, row, held)
        if held and self._state is not None:         # held objects ride on their links, as held now
            _, now, _ = self._scene(*self._state, held)
            carried = now
        try:
            stage(world, self.problem, flags, row, poses, carried)
        except QueryError:
            return False
        return bool(world.is_valid(row))

    # ------------------------------------------------------------------ kinematics

    @property
    def at(self) -> tuple[str | None, Controls | None]:
        """(control file, controls) of where the robots are: the step start, then the last solved call's goal."""
        return self._at

    def state_of(self, controls: Sequence[float], control_file: str | Path | None = None) -> tuple[Flags, np.ndarray]:
        """(layout, Conf row) of controls of a control file (None: the current one)."""
        cs = self.controls_for(control_file) if control_file is not None else self.problem.robot_controls
        return flags_of(cs), cs.conf(cs.check(controls))

    @property
    def state(self) -> tuple[Flags, np.ndarray] | None:
        """(layout, Conf row) where the robots are: the step start, then the end of the last solved call."""
        return None if self._state is None else (self._state[0], self._state[1].copy())

    def controls_at(self, control_file: str | Path | None = None, *, tol: float = 1e-3,
                    state: tuple[Flags, np.ndarray] | None = None) -> Controls | None:
        """Controls of `control_file` (None: the current one) that put the robots where they are now
        (within `tol`, metres/radians), or None when that control set cannot reach the current state.

        This is how a plugin starts a motion in another control file without a jump; the current
        control file is left unchanged.
        """
        state = state if state is not None else self._state
        if state is None:
            return None
        target = physical_key(self.problem, *state)
        cs = self.controls_for(control_file) if control_file is not None else self.problem.robot_controls
        flags = flags_of(cs)

        def key(c):
            return physical_key(self.problem, flags, cs.conf(c))

        starts = [np.full(cs.size, 0.5)]
        if cs is self.problem.robot_controls and self._controls is not None:
            starts.insert(0, self._controls.copy())
        rng = np.random.default_rng(np.random.SeedSequence([self.seed, 104729]))
        starts += [rng.uniform(0, 1, cs.size) for _ in range(4)]
        best, best_err = None, math.inf
        for c in starts:
            c = np.asarray(c, float)
            for _ in range(30):
                r = key(c) - target
                err = float(np.max(np.abs(r))) if r.size else 0.0
                if err < best_err:
                    best, best_err = c.copy(), err
                if err < 1e-10:
                    break
                J = np.empty((r.size, cs.size))
                for k in range(cs.size):
                    d = c.copy()
                    h = 1e-6 if d[k] + 1e-6 <= 1 else -1e-6
                    d[k] += h
                    J[:, k] = (key(d) - target - r) / h
                dc, *_ = np.linalg.lstsq(J, -r, rcond=None)
                if not np.all(np.isfinite(dc)) or float(np.max(np.abs(dc), initial=0.0)) < 1e-13:
                    break
                c = np.clip(c + dc, 0.0, 1.0)
            if best_err < 1e-9:
                break
        if best is None or best_err > tol or not cs.within_bounds(best):
            return None
        return tuple(float(v) for v in best)

    def link_pose(self, robot: int, link: int, controls: Sequence[float] | None = None) -> np.ndarray:
        """World 4x4 frame of a link at `controls` (current control file; None: the current controls)."""
        rc = self.problem.robot_controls
        c = self._controls if controls is None else rc.check(controls)
        if c is None:
            raise QueryError("the current controls are unknown")
        return link_frame(self.problem, self.flags, rc.conf(c), robot, link)

    def link_moves(self, confs, robot: int, link: int, tol: float = 1e-9) -> bool:
        """True when `link` of `robot` moves along Conf rows (laid out like the current control set's)."""
        rows = np.asarray(confs, dtype=float)
        if len(rows) < 2:
            return False
        flags = self.flags
        if rows.shape[1] != conf_width(self.problem, flags):
            options = layouts_for_width(self.problem, rows.shape[1], [flags])
            if not options:
                return True
            flags = options[0]
        first = link_frame(self.problem, flags, rows[0], robot, link)
        return any(float(np.max(np.abs(link_frame(self.problem, flags, r, robot, link) - first))) > tol
                   for r in rows[1:])

    def object_pose(self, obj: str) -> np.ndarray | None:
        """World 4x4 pose of an object at the start of the step (None when the scene does not track it)."""
        p = self._poses.get(obj)
        if p is None:
            ob = self.problem.obstacle(obj)
            return None if ob is None else pose_to_matrix(ob.home)
        return pose_to_matrix(p)

    def ik(self, robot: int, link: int, pose, *, start: Sequence[float] | None = None, restarts: int = 12,
           tol_pos: float = 1e-4, tol_rot: float = 1e-3, collision_free: bool = True,
           rng: np.random.Generator | None = None) -> Controls | None:
        """Controls (current control file) that put `link` of `robot` at `pose`, or None.

        pose: 7 numbers x y z ax ay az θ (axis-angle, as the protocol's poses) or a 4x4 matrix. Solved in
        control space by kauthpy.model.ik (damped least squares on our forward kinematics, so any control
        mapping, coupled or with a fixed base, is handled and the joints stay within their soft limits),
        restarted from random values of the controls that move the link; each answer is verified by forward
        kinematics (within tol_pos metres and tol_rot radians) and, with collision_free, by is_valid. The
        controls that do not move the link (a hand) keep their start values, unless that collides: then
        fully open (1), closed (0) and a few random values are tried.
        """
        from ..model import ik as kin_ik

        target = pose_matrix(pose)
        rc = self.problem.robot_controls
        flags = self.flags
        rng = rng if rng is not None else np.random.default_rng(
            np.random.SeedSequence([self.seed, len(self.calls), 7919]))
        try:
            kin = kin_ik.LinkKinematics(rc, robot, link)
        except ValueError as exc:
            raise QueryError(str(exc)) from None
        if start is not None:
            base = rc.check(start)
        elif self._controls is not None:
            base = self._controls.copy()
        else:
            base = np.full(rc.size, 0.5)
        moves = kin.moving_controls(base)       # only these are searched; the others (a hand) keep their values
        starts = kin_ik.restarts(base, moves, rng, restarts)
        free = ~moves
        hands = [None]                      # the other controls: as given, then fully open/closed, then random
        if free.any():
            hands += [1.0, 0.0] + [rng.uniform(0.0, 1.0, int(free.sum())) for _ in range(4)]
        converged, collided = 0, ""
        for c in kin_ik.solutions(kin, target, starts, tol_pos=tol_pos, tol_rot=tol_rot, free=moves):
            converged += 1
            for h in hands:
                cand = c.copy()
                if h is not None:
                    cand[free] = h
                if not rc.within_bounds(cand):
                    continue
                if collision_free and not self.is_valid(cand):
                    if not collided:
                        from ..planning import describe_collision
                        collided = describe_collision(self.pool.get(flags), rc.conf(cand))
                    continue
                self.ik_failure = ""
                self.ik_error = kin_ik.pose_error(kin.frame(cand), target)
                return tuple(float(v) for v in cand)
        self.ik_failure = (f"every solution collides (first: {collided})" if converged else
                           f"the pose is out of reach ({len(starts)} starts did not converge)")
        return None

    def link_controls(self, robot: int, link: int, controls: Sequence[float] | None = None) -> tuple[bool, ...]:
        """Which controls of the current control set move `link` of `robot` (near `controls`)."""
        rc = self.problem.robot_controls
        base = rc.check(controls) if controls is not None else (
            self._controls if self._controls is not None else np.full(rc.size, 0.5))
        flags = self.flags
        f0 = link_frame(self.problem, flags, rc.conf(base), robot, link)
        out = []
        for k in range(rc.size):
            d = np.array(base, float)
            d[k] = d[k] + 1e-4 if d[k] <= 0.5 else d[k] - 1e-4
            out.append(float(np.max(np.abs(link_frame(self.problem, flags, rc.conf(d), robot, link) - f0))) > 1e-9)
        return tuple(out)

    def close(self) -> None:
        """Close the collision worlds."""
        self.pool.close()


def pose_to_matrix_from(t: np.ndarray) -> np.ndarray:
    """x y z qx qy qz qw of a 4x4 transform."""
    return np.concatenate([t[:3, 3], matrix_to_quat(t[:3, :3])])


__all__ = ["CallRecord", "KauthpyMotionService", "WorldPool", "axis_angle_pose", "conf_width", "flags_of",
           "layouts_for_width", "link_frame", "physical_key", "pose_matrix", "quat_pose", "robot_states",
           "same_state", "stage"]
