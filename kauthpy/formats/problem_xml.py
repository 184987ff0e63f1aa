"""Kautham problem files (<Problem>): robots, obstacles, controls, planner and queries."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from ..errors import FormatError
from .xmlio import (MIN_SCALE, attr_bool, attr_bounded, attr_float, attr_str, child, children, parse_xml, tag,
                    text_floats, to_float)


@dataclass(frozen=True)
class EntitySpec:
    """A <Robot> or <Obstacle> entry as written in the problem file."""

    kind: str                                   # "robot" | "obstacle"
    file: str                                   # the attribute as written
    scale: float
    home: tuple[float, ...]                     # X Y Z WX WY WZ TH
    limits: dict[str, tuple[float, float]]      # "X"/"Y"/"Z" -> (min, max), world frame
    weight_se3: tuple[float, float]
    kautham_name: str | None
    collision: bool
    line: int


@dataclass(frozen=True)
class QuerySpec:
    """The first <Query>: old form (Init/Goal/InitObs) or new form (RobotControl/ObstacleControl)."""

    line: int
    samples: tuple[tuple[str, tuple[float, ...], int], ...] = ()   # ("init"|"goal", values, line) in document order
    init_obs: tuple[float, ...] | None = None
    robot_controls: tuple[tuple[str, float, float, int], ...] = ()  # (name, init, goal, line)
    obstacle_controls: tuple[tuple[str, float, int], ...] = ()     # (name, default, line)

    @property
    def new_format(self) -> bool:
        return not self.samples and self.init_obs is None


@dataclass(frozen=True)
class PlannerSpec:
    """<Planner><Parameters>: the Kautham planner name and its parameters (as text)."""

    name: str
    params: tuple[tuple[str, str, int], ...]    # (key, value text, line)
    line: int                                   # of its <Name>


@dataclass(frozen=True)
class AttachSpec:
    """<InitialAttachedObstacle robot link obstacle>."""

    robot: str
    link: str
    obstacle: str
    line: int


@dataclass(frozen=True)
class ProblemSpec:
    """Everything a <Problem> file says, unresolved."""

    file: str
    robots: tuple[EntitySpec, ...]
    obstacles: tuple[EntitySpec, ...]
    robot_controls: str | None
    obstacle_controls: str | None
    controls_line: int | None
    planner: PlannerSpec
    query: QuerySpec
    num_queries: int
    attached: tuple[AttachSpec, ...] = field(default_factory=tuple)
    notes: tuple[str, ...] = ()      # what the file says that is read but worth a warning


_HOME_KEYS = ("X", "Y", "Z", "WX", "WY", "WZ", "TH")
MAX_WEIGHT = 1e3          # <WeightSE3> rho_t, rho_r: positive; larger ones turn a Range step into thousands of steps


def _entity(el, kind: str, file: str, notes: list[str]) -> EntitySpec:
    attr = "robot" if kind == "robot" else "obstacle"
    path = attr_str(el, attr, file=file)
    scale = attr_bounded(el, "scale", 1.0, file=file, positive=True)
    if scale < MIN_SCALE:
        raise FormatError(f"attribute 'scale': a model scaled by less than {MIN_SCALE:g} vanishes, found "
                          f"{el.get('scale')!r}", file=file, line=el.sourceline, element=tag(el))
    home = (0.0,) * 7
    limits: dict[str, tuple[float, float]] = {}
    weight = (1.0, 1.0)
    name = None
    collision = True
    for c in children(el):
        t = c.tag
        if t == "Home":
            home = tuple(attr_bounded(c, k, 0.0, file=file) for k in _HOME_KEYS)
        elif t == "Limits":
            axis = (c.get("name") or "").strip()
            if axis not in ("X", "Y", "Z"):
                notes.append(f"{file}:{c.sourceline}: <Limits name={axis!r}> is ignored, as Kautham ignores it "
                             "(X, Y and Z limit the base's position; joint limits come from the URDF)")
                continue
            lo = attr_bounded(c, "min", None, file=file)
            hi = attr_bounded(c, "max", None, file=file)
            if lo > hi:
                raise FormatError(f"limits of {axis}: min {lo:g} above max {hi:g}", file=file, line=c.sourceline,
                                  element="Limits")
            if axis in limits:
                notes.append(f"{file}:{c.sourceline}: <Limits name='{axis}'> is given again in this "
                             f"<{kind.capitalize()}>; the last one counts")
            limits[axis] = (lo, hi)
        elif t == "WeightSE3":
            weight = (attr_float(c, "rho_t", 1.0, file=file), attr_float(c, "rho_r", 1.0, file=file))
            for key, w in zip(("rho_t", "rho_r"), weight):
                if not 0.0 < w <= MAX_WEIGHT:
                    raise FormatError(f"attribute '{key}': a weight of the SE3 metric must be in (0, {MAX_WEIGHT:g}], "
                                      f"found {w:g}", file=file, line=c.sourceline, element="WeightSE3")
        elif t == "KauthamName":
            name = attr_str(c, "name", file=file)
        elif t == "Collision":
            collision = attr_bool(c, "enabled", True, file=file)
    return EntitySpec(kind, path, scale, home, limits, weight, name, collision, el.sourceline)


def _query(el, file: str) -> QuerySpec:
    old = [c for c in children(el) if c.tag in ("Init", "Goal", "InitObs")]
    if old:
        samples = []
        init_obs = None
        for c in old:
            values = tuple(text_floats(c, file=file))
            if c.tag == "InitObs":
                init_obs = values
            else:
                samples.append(("init" if c.tag == "Init" else "goal", values, c.sourceline))
        kinds = [s[0] for s in samples]
        if kinds.count("init") != 1 or kinds.count("goal") != 1:
            raise FormatError("a <Query> needs exactly one <Init> and one <Goal>", file=file,
                              line=el.sourceline, element="Query")
        return QuerySpec(el.sourceline, tuple(samples), init_obs)
    robot, obstacle = [], []
    for c in children(el):
        if c.tag == "RobotControl":
            robot.append((attr_str(c, "name", file=file), attr_float(c, "init", None, file=file),
                          attr_float(c, "goal", None, file=file), c.sourceline))
        elif c.tag == "ObstacleControl":
            obstacle.append((attr_str(c, "name", file=file), attr_float(c, "default", None, file=file),
                             c.sourceline))
    if not robot:
        raise FormatError("a <Query> needs <Init>/<Goal> or <RobotControl> children", file=file,
                          line=el.sourceline, element="Query")
    return QuerySpec(el.sourceline, robot_controls=tuple(robot), obstacle_controls=tuple(obstacle))


def parse_problem(path: str | Path) -> ProblemSpec:
    """Parse a Kautham <Problem> file into a ProblemSpec (no file is resolved yet)."""
    file = str(path)
    root = parse_xml(path, "problem file")
    if tag(root) != "Problem":
        raise FormatError(f"expected root element <Problem>, found <{tag(root)}>", file=file,
                          line=root.sourceline)
    notes: list[str] = []
    robots = tuple(_entity(e, "robot", file, notes) for e in children(root, "Robot"))
    if not robots:
        raise FormatError("a problem needs at least one <Robot robot=...>", file=file,
                          line=root.sourceline, element="Problem")
    obstacles = tuple(_entity(e, "obstacle", file, notes) for e in children(root, "Obstacle"))
    for t in ("Controls", "Planner"):
        found = children(root, t)
        if len(found) > 1:
            notes.append(f"{file}:{found[1].sourceline}: a second <{t}> is ignored, as Kautham ignores it "
                         f"(the first is at line {found[0].sourceline})")
    ctrl = child(root, "Controls")
    rc = oc = None
    cline = None
    if ctrl is not None:
        cline = ctrl.sourceline
        rc = (ctrl.get("robot") or "").strip() or None
        oc = (ctrl.get("obstacle") or "").strip() or None
        if oc is not None and not oc.endswith(".cntr"):
            raise FormatError(f"attribute 'obstacle': a control file must end in .cntr, found {oc!r}",
                              file=file, line=cline, element="Controls")
    planner_el = child(root, "Planner")
    if planner_el is None:
        raise FormatError("missing <Planner> element", file=file, line=root.sourceline,
                          element="Problem")
    params_el = child(planner_el, "Parameters")
    name_el = child(params_el, "Name") if params_el is not None else None
    names = children(params_el, "Name") if params_el is not None else []
    if len(names) > 1:
        notes.append(f"{file}:{names[1].sourceline}: a second planner <Name> is ignored (the first, line "
                     f"{names[0].sourceline}, names the planner)")
    pname = (name_el.text or "").strip() if name_el is not None else ""
    if not pname:
        raise FormatError("missing planner <Name> in <Planner><Parameters>", file=file,
                          line=planner_el.sourceline, element="Planner")
    params = []
    for p in children(params_el, "Parameter"):
        key, text = attr_str(p, "name", file=file), (p.text or "").strip()
        to_float(text, file=file, el=p, what=f"parameter '{key}'")   # Kautham reads every value as a double
        first = next((line for k, _, line in params if k == key), None)
        if first is not None:
            notes.append(f"{file}:{p.sourceline}: <Parameter name='{key}'> is given again (first at line "
                         f"{first}); the last one counts")
        params.append((key, text, p.sourceline))
    params = tuple(params)
    planner = PlannerSpec(pname, params, name_el.sourceline)
    queries_el = child(planner_el, "Queries")
    qs = children(queries_el, "Query") if queries_el is not None else []
    if not qs:
        raise FormatError("missing <Queries><Query> (Kautham: 'Error when creating CSpace')",
                          file=file, line=planner_el.sourceline, element="Planner")
    query = _query(qs[0], file)
    for c in children(qs[0]):
        text = c.text or ""
        if c.tag in ("Init", "Goal") and text.strip() and (text != text.strip(" ") or any(ch in text for ch in "\t\r\n")):
            notes.append(f"{file}:{c.sourceline}: <{c.tag}> has blanks around its numbers or tabs or line breaks "
                         "between them; Kautham splits this text on spaces and cannot read it (kauthpy does)")
    if len(qs) > 1:
        notes.append(f"{file}:{qs[1].sourceline}: only the first <Query> is planned, as in Kautham; "
                     f"{len(qs) - 1} more ignored")
    attached = tuple(AttachSpec(attr_str(a, "robot", file=file), attr_str(a, "link", file=file),
                                attr_str(a, "obstacle", file=file), a.sourceline)
                     for a in children(root, "InitialAttachedObstacle"))
    return ProblemSpec(file, robots, obstacles, rc, oc, cline, planner, query, len(qs), attached, tuple(notes))
