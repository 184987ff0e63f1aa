"""A loaded Kautham problem: bodies, control sets, query and planner, resolved as Kautham does."""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import ControlError, FormatError, KauthpyError, MissingFileError, ModelError
from ..formats.controls_xml import parse_controls
from ..formats.problem_xml import EntitySpec, PlannerSpec, ProblemSpec, parse_problem
from ..formats.resolve import SearchPath
from .body import Body
from .controls import ControlSet, default_controls, fixed_controls, from_spec
from .robot import RobotModel, load_robot
from .se3 import axis_angle_quat
from ..fileio import MISSING, path_kind, regular


@dataclass
class Attachment:
    """An obstacle rigidly attached to a robot link (relative transform frozen at attach time)."""

    robot: int
    link: int
    obstacle: str


@dataclass
class Problem:
    """Everything needed to plan one Kautham problem."""

    file: Path
    spec: ProblemSpec
    search: SearchPath
    robots: list[Body]
    obstacles: list[Body]
    robot_controls: ControlSet
    obstacle_controls: ControlSet
    init: np.ndarray
    goal: np.ndarray
    obstacle_init: np.ndarray
    attached: list[Attachment] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)

    @property
    def planner(self) -> PlannerSpec:
        return self.spec.planner

    def conf(self, controls, what: str = "control vector") -> np.ndarray:
        """Conf row (Kautham layout) of a robot control vector (ControlError when it has no number)."""
        rc = self.robot_controls
        c = rc.check(controls, what)
        why = rc.undefined(c)
        if why is not None:
            raise ControlError(f"{what}: {why}", file=rc.file)
        return rc.conf(c)

    def layout(self) -> list[tuple[bool, int]]:
        """Per robot: (base in the conf row, number of joint values)."""
        return [(se3, b.dof) for b, se3 in zip(self.robots, self.robot_controls.se3)]

    @property
    def conf_size(self) -> int:
        return sum(7 * se3 + n for se3, n in self.layout())

    def split_conf(self, row) -> list[tuple[np.ndarray, np.ndarray]]:
        """(base pose, joints) per robot of a Conf row; robots without SE3 stay at Home."""
        row = np.asarray(row, dtype=float)
        if row.size != self.conf_size:
            raise ControlError(f"a Conf row of this problem has {self.conf_size} numbers, found {row.size}",
                               file=str(self.file))
        out, i = [], 0
        for body, (se3, n) in zip(self.robots, self.layout()):
            if se3:
                pose, i = row[i:i + 7], i + 7
            else:
                pose = body.home
            out.append((pose, row[i:i + n]))
            i += n
        return out

    def obstacle_states(self, obs_controls=None) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """(base pose, joints) of every obstacle for an obstacle control vector (default: the query's)."""
        c = self.obstacle_init if obs_controls is None else self.obstacle_controls.check(
            obs_controls, "obstacle control vector")
        return {b.name: s for b, s in zip(self.obstacles, self.obstacle_controls.body_states(c))}

    def control_file(self, path: str | Path) -> Path:
        """A control file named at run time: on the problem's search path as Kautham finds it, else as
        the path is written (relative to the working directory); MissingFileError saying why not."""
        p = self.search.find(str(path)) or (Path(path) if regular(Path(path)) else None)
        if p is None:
            kind = path_kind(path)
            if kind not in (None, MISSING):
                raise MissingFileError(f"robot control file expected, found {kind}", file=str(path))
            tried = ", ".join([*map(str, self.search.dirs), "the current directory"])
            raise MissingFileError(f"robot control file not found (searched: {tried})", file=str(path))
        return p

    def set_robot_controls(self, path: str | Path) -> ControlSet:
        """Swap the robot control file at run time (found as control_file finds it)."""
        parsed = parse_controls(self.control_file(path))
        self.warnings.extend(w for w in parsed.warnings if w not in self.warnings)
        self.robot_controls = from_spec(parsed, self.robots, self.robot_controls.se3)
        return self.robot_controls

    def files(self) -> list[Path]:
        """Every file the problem was loaded from: itself, its models and meshes, its control files."""
        out = [self.file]
        for body in (*self.robots, *self.obstacles):
            out.append(body.model.file)
            out.extend(g.path for link in body.model.links for g in (*link.collision, *link.visual)
                       if g.path is not None)
        out.extend(Path(c.file) for c in (self.robot_controls, self.obstacle_controls) if c.file)
        return list(dict.fromkeys(out))

    def robot_index(self, name: str) -> int:
        """Index of the robot with Kautham name `name`, or -1."""
        return next((i for i, r in enumerate(self.robots) if r.name == name), -1)

    def obstacle(self, name: str) -> Body | None:
        """The obstacle with Kautham name `name`."""
        return next((b for b in self.obstacles if b.name == name), None)


def _home(values) -> np.ndarray:
    x, y, z, wx, wy, wz, th = values
    return np.concatenate([[x, y, z], axis_angle_quat(wx, wy, wz, th)])


def _body(entity: EntitySpec, search: SearchPath, file: str, cache: dict, notes: list[str]) -> Body:
    path = search.require(entity.file, file=file, line=entity.line,
                          element="Robot" if entity.kind == "robot" else "Obstacle",
                          what=f"{entity.kind} file")
    key = (path, entity.scale)
    if key not in cache:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            try:
                cache[key] = load_robot(path, entity.scale)
            except ModelError as e:
                if e.line is None and e.file == str(path):    # a whole-file refusal: point at the entry
                    raise ModelError(f"{path}: {e.message}", file=file, line=entity.line,
                                     element="Robot" if entity.kind == "robot" else "Obstacle") from None
                raise
        notes.extend(str(w.message) for w in caught)
    model: RobotModel = cache[key]
    limits = np.zeros((3, 2))
    for a, axis in enumerate("XYZ"):
        if axis in entity.limits:
            limits[a] = entity.limits[axis]
    name = entity.kautham_name or model.name
    return Body(name, entity.kind, model, _home(entity.home), limits, entity.weight_se3,
                entity.collision, entity.line)


def _controls_file(search: SearchPath, name: str, spec: ProblemSpec, what: str, notes: list[str]):
    p = search.require(name, file=spec.file, line=spec.controls_line, element="Controls", what=what)
    parsed = parse_controls(p)
    notes.extend(parsed.warnings)
    return parsed


def _query(spec: ProblemSpec, rc: ControlSet, oc: ControlSet, notes: list[str]):
    q = spec.query
    file = spec.file
    if not q.new_format:
        if q.samples[0][0] == "goal":
            notes.append(f"{file}:{q.line}: <Goal> is written before <Init>; Kautham takes the first "
                         "sample as the start, and so does kauthpy")
        vecs = []
        for kind, values, line in q.samples:
            try:
                vecs.append(rc.check(values, f"<{kind.capitalize()}>"))
            except ControlError as e:
                raise ControlError(e.message, file=file, line=line, element=kind.capitalize()) from None
        init, goal = vecs
        if q.init_obs is not None and oc.size:
            try:
                obs = oc.check(q.init_obs, "<InitObs>")
            except ControlError as e:
                raise ControlError(e.message, file=file, line=q.line, element="InitObs") from None
        else:
            obs = np.full(oc.size, 0.5)
        return init, goal, obs
    init, goal = np.full(rc.size, np.nan), np.full(rc.size, np.nan)
    for name, vi, vg, line in q.robot_controls:
        k = rc.index(name)
        if k < 0:
            raise ControlError(f"<RobotControl name='{name}'>: no such control (known: "
                               f"{', '.join(rc.names)})", file=file, line=line, element="RobotControl")
        init[k], goal[k] = vi, vg
    if len(q.robot_controls) != rc.size or np.isnan(init).any():
        missing = [n for n, v in zip(rc.names, init) if np.isnan(v)]
        raise ControlError(f"the query needs exactly one <RobotControl> per robot control "
                           f"({rc.size}); missing: {', '.join(missing) or 'none'}, given: "
                           f"{len(q.robot_controls)}", file=file, line=q.line, element="Query")
    obs = np.full(oc.size, 0.5)
    for name, v, line in q.obstacle_controls:
        k = oc.index(name)
        if k < 0:
            raise ControlError(f"<ObstacleControl name='{name}'>: no such obstacle control (known: "
                               f"{', '.join(oc.names) or 'none'})", file=file, line=line,
                               element="ObstacleControl")
        obs[k] = v
    try:
        return (rc.check(init, "query init"), rc.check(goal, "query goal"),
                oc.check(obs, "obstacle controls"))
    except ControlError as e:
        raise ControlError(e.message, file=file, line=q.line, element="Query") from None


def load_problem(path: str | Path, models: tuple[str | Path, ...] = ()) -> Problem:
    """Load a Kautham problem file with every file it references."""
    spec = parse_problem(path)
    search = SearchPath.for_problem(path, models)
    notes: list[str] = list(spec.notes)
    cache: dict = {}
    robots = [_body(e, search, spec.file, cache, notes) for e in spec.robots]
    by_name: dict[str, Body] = {}
    for e in spec.obstacles:
        b = _body(e, search, spec.file, cache, notes)
        if b.name in by_name:
            notes.append(f"{spec.file}:{e.line}: obstacle name '{b.name}' is already used (line "
                         f"{by_name[b.name].line}); Kautham silently drops this one, and so does kauthpy "
                         "(give it a <KauthamName>)")
            continue
        by_name[b.name] = b
    obstacles = [by_name[n] for n in sorted(by_name)]
    names = [r.name for r in robots]
    if len(set(names)) != len(names):
        dup = next(n for n in names if names.count(n) > 1)
        raise FormatError(f"two robots are called '{dup}'; give one a <KauthamName>", file=spec.file)
    if spec.robot_controls:
        rc = from_spec(_controls_file(search, spec.robot_controls, spec, "robot control file", notes), robots)
    else:
        rc = default_controls(robots)
    if spec.obstacle_controls:
        oc = from_spec(_controls_file(search, spec.obstacle_controls, spec, "obstacle control file", notes),
                       obstacles)
    else:
        oc = fixed_controls(obstacles)
    if rc.size == 0:
        raise ControlError("the robot control set has no <Control>", file=rc.file or spec.file)
    init, goal, obs = _query(spec, rc, oc, notes)
    attached = []
    for k, a in enumerate(spec.attached):
        ri = next((i for i, r in enumerate(robots) if r.name == a.robot), -1)
        link = robots[ri].model.link_index(a.link) if ri >= 0 else -1
        if ri < 0 or link < 0 or a.obstacle not in by_name:
            what = (f"robot '{a.robot}'" if ri < 0 else f"link '{a.link}'" if link < 0
                    else f"obstacle '{a.obstacle}'")
            raise FormatError(f"<InitialAttachedObstacle>: unknown {what}", file=spec.file,
                              line=a.line, element="InitialAttachedObstacle")
        if len(by_name[a.obstacle].model.links) != 1:
            raise FormatError(f"<InitialAttachedObstacle>: obstacle '{a.obstacle}' must have exactly "
                              "one link to be attached", file=spec.file, line=a.line,
                              element="InitialAttachedObstacle")
        twin = next((b for b in spec.attached[:k] if b.obstacle == a.obstacle), None)
        if twin is not None:
            raise FormatError(f"<InitialAttachedObstacle>: obstacle '{a.obstacle}' is already attached at line "
                              f"{twin.line}; an obstacle is held by one link", file=spec.file, line=a.line,
                              element="InitialAttachedObstacle")
        attached.append(Attachment(ri, link, a.obstacle))
    return Problem(Path(spec.file).resolve(), spec, search, robots, obstacles, rc, oc, init, goal, obs,
                   attached, notes)


__all__ = ["Attachment", "KauthpyError", "Problem", "load_problem"]
