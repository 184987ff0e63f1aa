"""A Python API close to Kautham's kauthamshell: open a problem, set queries and controls, check, solve."""

from __future__ import annotations

import math
import numbers
from pathlib import Path

import numpy as np

from .errors import ControlError, KauthpyError, MissingFileError, QueryError
from .fileio import MISSING, path_kind
from .model.se3 import axis_angle_from_quat, axis_angle_quat
from .motion.params import MAX_TIME


class Kautham:
    """One open problem with its collision world, query, planner settings and last solution."""

    def __init__(self):
        self.problem = None
        self.world = None
        self.planner: str | None = None
        self.params: dict[str, str] = {}       # set_planner_parameter's values, over the planner's own
        self.outcome = None

    # -- problem lifecycle -------------------------------------------------------------------
    def open_problem(self, path: str | Path, models: tuple = ()):
        """Load a problem file and build its collision world (kauthamshell::openProblem)."""
        from .collision.pybullet_world import PybulletWorld
        from .model.problem import load_problem

        if not isinstance(path, (str, Path)):
            raise KauthpyError(f"open_problem: a problem file path expected, found {path!r}")
        models = (models,) if isinstance(models, (str, Path)) else models
        if not isinstance(models, (tuple, list)) or not all(isinstance(m, (str, Path)) for m in models):
            raise KauthpyError(f"open_problem: models must be folder paths, found {models!r}")
        for m in models:
            kind = path_kind(m)
            if kind != "a directory":
                what = "not found" if kind == MISSING else f"not a folder ({kind or 'a file'})"
                raise MissingFileError(f"open_problem: models folder {what}", file=str(m))
        problem = load_problem(path, tuple(models))         # a failed open keeps the open problem
        world = PybulletWorld(problem)
        self.close_problem()
        self.problem, self.world = problem, world
        self.planner = problem.planner.name
        self.params = {}
        world.set_conf(problem.conf(problem.init))          # the robots stand at the query's init
        return problem

    @property
    def problem_opened(self) -> bool:
        return self.problem is not None

    def close_problem(self) -> None:
        """Release the collision world and forget the problem."""
        if self.world is not None:
            self.world.close()
        self.problem = self.world = self.outcome = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close_problem()

    def _need(self):
        if self.problem is None:
            raise KauthpyError("no problem is open; call open_problem() first")
        if self.world is None or self.world.closed:
            raise KauthpyError("the problem's collision world was closed; call open_problem() again")
        return self.problem

    def _changed(self) -> None:
        """The query, scene or planner changed: the last solution no longer answers it."""
        self.outcome = None

    # -- queries and controls ----------------------------------------------------------------
    def _valid_controls(self, c, what: str) -> np.ndarray | None:
        """The checked control vector c, or None when its configuration collides or is undefined."""
        rc = self.problem.robot_controls
        c = rc.check(c, what)
        why = rc.undefined(c)
        if why is not None:
            raise ControlError(f"{what}: {why}", file=rc.file)
        return c if self.world.is_valid(rc.conf(c)) else None

    def _set_ends(self, **ends) -> bool:
        """Set the query ends given (init, goal) when each is collision-free; else False, nothing changed."""
        p = self._need()
        try:
            checked = {what: self._valid_controls(c, what) for what, c in ends.items()}
        finally:
            self._at_init()                 # checking moved the robots: back where they stand
        if any(c is None for c in checked.values()):
            return False
        for what, c in checked.items():
            setattr(p, what, c)
        self._changed()
        self._at_init()
        return True

    def _at_init(self) -> None:
        """Put the robots at the query's init (where they stand between calls, see the README)."""
        p = self.problem
        if len(p.init) == p.robot_controls.size:     # (not while set_robot_controls swaps the control set)
            self.world.set_conf(p.conf(p.init))

    def set_query(self, init, goal) -> bool:
        """Set init and goal control vectors; False (nothing changed) if either is in collision."""
        return self._set_ends(init=init, goal=goal)

    def set_init(self, init) -> bool:
        """Replace the init control vector; False (nothing changed) if it is in collision."""
        return self._set_ends(init=init)

    def set_goal(self, goal) -> bool:
        """Replace the goal control vector; False (nothing changed) if it is in collision."""
        return self._set_ends(goal=goal)

    def set_robot_controls(self, file: str | Path, init=None, goal=None) -> bool:
        """Load another robot control file (searched like the problem's) with a query in it: both init and
        goal (collision-checked; False and nothing changed if either collides), or neither (the query is
        then 0.5 in every control until set_query). A file that does not fit changes nothing either."""
        p = self._need()
        if not isinstance(file, (str, Path)):
            raise KauthpyError(f"set_robot_controls: a control file path expected, found {file!r}")
        if (init is None) != (goal is None):
            raise KauthpyError("set_robot_controls: give both init and goal, or neither")
        before = p.robot_controls, p.init, p.goal, list(p.warnings)

        def restore() -> None:
            p.robot_controls, p.init, p.goal, p.warnings[:] = before
            self._at_init()

        try:
            p.set_robot_controls(file)
            if init is None:
                p.init = p.goal = np.full(p.robot_controls.size, 0.5)
                self._changed()
                ok = True
            else:
                ok = self.set_query(init, goal)
        except BaseException:
            restore()
            raise
        if not ok:
            restore()
        return ok

    def control_names(self) -> list[str]:
        """Names of the current robot controls."""
        return list(self._need().robot_controls.names)

    def set_robots_config(self, controls) -> np.ndarray:
        """Move the robots to a control vector; returns the Conf row."""
        p = self._need()
        conf = p.conf(controls)
        self.world.set_conf(conf)
        return conf

    def check_collision(self, controls):
        """(collision_free, report naming the touching bodies and links) of a control vector."""
        p = self._need()
        report = self.world.check(p.conf(controls))
        return report.collision_free, report

    def connect(self, c1, c2) -> bool:
        """True if the straight segment between two control vectors is collision-free (ends included)."""
        from .motion.validate import validate_path
        from .planning import motion_problem

        p = self._need()
        try:
            a, b = self._valid_controls(c1, "c1"), self._valid_controls(c2, "c2")
            if a is None or b is None:
                return False
            mp = motion_problem(p, self.world, a, b)
            return not validate_path(mp, np.stack([mp.init, mp.goal]), None)
        finally:
            self._at_init()

    # -- planner ----------------------------------------------------------------------------
    def set_planner(self, name: str) -> None:
        """Choose a planner by its Kautham name: its parameters are the file's for the file's planner, else defaults."""
        from .motion.registry import get_planner

        if not isinstance(name, str):
            raise KauthpyError(f"set_planner: a planner name expected (e.g. 'omplRRTConnect'), found {name!r}")
        get_planner(name)
        self.planner, self.params = name, {}
        self._changed()

    def set_planner_parameter(self, key: str, value) -> None:
        """Set one planner parameter by its Kautham key (validated now)."""
        from .motion.params import resolve_params

        if not isinstance(key, str) or not key.strip():
            raise KauthpyError(f"set_planner_parameter: a parameter name expected (e.g. 'Range'), found {key!r}")
        if self.planner is None:
            raise KauthpyError("set_planner_parameter: no planner yet; open a problem or call set_planner() first")

        from .motion.params import canonical_key, param_specs

        specs = param_specs(self.planner)
        canon = canonical_key(key, specs) or key    # an unknown key is refused by resolve_params below
        # one value per parameter: "Range", "_Range" and " Range" are the same key; the last set wins
        trial = {k: v for k, v in self.params.items() if (canonical_key(k, specs) or k) != canon}
        trial[key] = str(value)
        resolve_params(self.planner, trial, strict=True)
        self.params = trial
        self._changed()

    def solve(self, time_limit: float | None = None, seed: int | None = None, *, restarts: bool = True) -> bool:
        """Plan the current query; True if an exact, re-validated path was found (restarts: omplRRT's)."""
        from .planning import plan

        p = self._need()
        if time_limit is not None and (isinstance(time_limit, bool) or not isinstance(time_limit, numbers.Real)
                                       or not 0 < time_limit <= MAX_TIME):
            raise KauthpyError(f"solve: time_limit must be seconds in (0, {MAX_TIME:g}], found {time_limit!r}")
        if not isinstance(restarts, (bool, np.bool_)):
            raise KauthpyError(f"solve: restarts must be True or False, found {restarts!r}")
        self._changed()                                   # a solve that raises leaves no old answer
        # plan() starts from the file's parameters for the file's planner, from defaults for another
        try:
            self.outcome = plan(p, planner=self.planner, params=dict(self.params) or None,
                                time_limit=None if time_limit is None else float(time_limit), seed=seed,
                                world=self.world, init_controls=p.init, goal_controls=p.goal, restarts=restarts)
        finally:
            self.world.set_conf(p.conf(p.init))           # the robots back at the query's init
        return self.outcome.solved

    def get_path(self) -> np.ndarray:
        """The last solution as an (m, d) array of Conf rows."""
        if self.outcome is None or not self.outcome.solved:
            raise QueryError("no solved path for the current query and scene; call solve() first")
        return np.array(self.outcome.result.path, dtype=float)       # a copy: the caller's to change

    def get_last_plan_computation_time(self) -> float:
        """Seconds spent in the planner's solve call."""
        if self.outcome is None:
            raise QueryError("nothing was planned yet")
        return self.outcome.result.solve_time

    # -- scene editing ----------------------------------------------------------------------
    def set_obstacle_pos(self, name: str, pose) -> None:
        """Place an obstacle at x y z ax ay az θ (axis-angle, as kauthamshell)."""
        self._need()
        name = _obstacle(name)
        try:
            if isinstance(pose, (str, bytes)):
                raise TypeError
            values = [float(v) for v in pose]
        except (TypeError, ValueError, OverflowError):
            raise KauthpyError(f"an obstacle pose is 7 numbers x y z ax ay az angle, found {pose!r}") from None
        if len(values) != 7 or not all(math.isfinite(v) for v in values):
            raise KauthpyError(f"an obstacle pose is 7 finite numbers x y z ax ay az angle, found {pose!r}")
        x, y, z, ax, ay, az, th = values
        with np.errstate(over="ignore", invalid="ignore"):     # an axis too long to square: refused below
            q = axis_angle_quat(ax, ay, az, th)
        if not (np.isfinite(q).all() and abs(float(np.linalg.norm(q)) - 1.0) < 1e-9):
            raise KauthpyError(f"an obstacle pose's rotation axis ({ax:g}, {ay:g}, {az:g}) and angle {th:g} give no "
                               "rotation (the axis is too long to normalize)")
        self.world.set_obstacle_pose(name, np.concatenate([[x, y, z], q]))
        self._changed()

    def get_obstacle_pos(self, name: str) -> np.ndarray:
        """An obstacle's pose as x y z ax ay az θ."""
        self._need()
        pose = self.world.obstacle_pose(_obstacle(name))
        return np.concatenate([pose[:3], axis_angle_from_quat(pose[3:])])

    def attach_obstacle(self, robot, link, obstacle: str) -> None:
        """Attach an obstacle to a robot link (indices or names), at the current configuration."""
        p = self._need()
        obstacle = _obstacle(obstacle)
        ri = _index(robot, "robot", p.robot_index)
        if ri < 0 or ri >= len(p.robots):
            names = ", ".join(f"{i} {r.name}" for i, r in enumerate(p.robots))
            raise KauthpyError(f"unknown robot {robot!r} (robots: {names})")
        li = _index(link, "link", p.robots[ri].model.link_index)
        links = p.robots[ri].model.links
        if li < 0 or li >= len(links):
            shown = ", ".join(f"{i} {lk.name}" for i, lk in enumerate(links[:12])) + (", ..." if len(links) > 12 else "")
            raise KauthpyError(f"robot '{p.robots[ri].name}' has no link {link!r} (links: {shown})")
        self.world.attach(obstacle, ri, li)
        self._changed()

    def detach_obstacle(self, obstacle: str) -> None:
        """Detach a held obstacle; it stays where it is."""
        self._need()
        self.world.detach(_obstacle(obstacle))
        self._changed()


def _obstacle(name) -> str:
    if not isinstance(name, str):
        raise KauthpyError(f"an obstacle is named by a string, found {name!r}")
    return name


def _index(value, what: str, by_name) -> int:
    """A robot or link given by index (any integer but a bool) or by name."""
    if isinstance(value, str):
        return by_name(value)
    if isinstance(value, numbers.Integral) and not isinstance(value, bool):
        return int(value)
    raise KauthpyError(f"a {what} is given by its index or its name, found {value!r}")
