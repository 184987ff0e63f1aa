"""`kauthpy check`: load a file with everything it names and collect what is wrong.

A Kautham problem (<Problem>) is loaded with its models, control files, planner and query; a
tampconfig (<Config>) is checked with every file it names: the PDDL domain and problem, the Kautham
problem (as above), the control files and the length and range of every control vector, and the
action plugins (one per PDDL action, each entry checked by its plugin). A benchmark file (<Benchmark>)
is planned as `kauthpy benchmark` plans it and each problem it names is checked; a task file (<Task>)
is read (replaying it needs its problem: `kauthpy validate`). `check_file` picks by root tag.
"""

from __future__ import annotations

import hashlib
import re
import warnings
from dataclasses import dataclass, field
from pathlib import Path

from .errors import KauthpyError, PlannerError
from .fileio import regular


@dataclass
class CheckReport:
    """What a check found: summary lines, warnings and errors (ok when there is no error)."""

    file: str
    summary: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    errors: list[KauthpyError] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not self.errors

    def include(self, sub: "CheckReport", name: str) -> None:
        """Take in the report of a file this one names (its summary lines prefixed with `name`)."""
        self.summary.extend(f"{name}: {line}" for line in sub.summary)
        self.warnings.extend(sub.warnings)
        self.errors.extend(sub.errors)

    def to_dict(self) -> dict:
        return {"file": self.file, "ok": self.ok, "summary": self.summary, "warnings": self.warnings,
                "errors": [str(e) for e in self.errors]}


def _planner(problem, report: CheckReport) -> None:
    from .motion.params import check_range, resolve_params
    from .motion.registry import get_planner
    from .motion.space import Layout
    from .planning import located, planner_params, robot_layouts

    name = problem.planner.name
    try:
        get_planner(name)
    except PlannerError as e:
        report.errors.append(located(e, problem, name, {}))
        return
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            p = resolve_params(name, planner_params(problem), strict=False)
            check_range(name, p.get("Range"), Layout(robot_layouts(problem)).max_extent)   # as plan does
        except KauthpyError as e:
            e = located(e, problem, name, {}) if isinstance(e, PlannerError) else e
            e.file = e.file or str(problem.file)
            report.errors.append(e)
    report.warnings.extend(f"{problem.file}: {w.message}" for w in caught)


def check_problem(path: str | Path, models: tuple = ()) -> CheckReport:
    """Load a problem, build its collision world, check planner, parameters and query ends."""
    from .collision.pybullet_world import PybulletWorld
    from .model.problem import load_problem
    from .planning import describe_collision, out_of_bounds

    report = CheckReport(str(path))
    problem = load_problem(path, models)          # a load error is final: it propagates
    report.warnings.extend(problem.warnings)
    rc = problem.robot_controls
    for body, se3 in zip(problem.robots, rc.se3):
        report.summary.append(f"robot {body.name}: {body.model.file.name}, {body.dof} joint values, "
                              f"base {'planned (SE3)' if se3 else 'fixed at Home'}")
    report.summary.append(f"obstacles: {len(problem.obstacles)} ("
                          f"{', '.join(b.name for b in problem.obstacles[:8])}"
                          f"{', ...' if len(problem.obstacles) > 8 else ''})")
    report.summary.append(f"robot controls: {rc.size} ({Path(rc.file).name if rc.file else 'default'})")
    report.summary.append(f"planner: {problem.planner.name}")
    _visual_meshes(problem, report)
    _planner(problem, report)
    with PybulletWorld(problem) as world:
        for what, c in (("init", problem.init), ("goal", problem.goal)):
            why = rc.undefined(c)
            if why is not None:
                report.errors.append(KauthpyError(f"the query {what}: {why}", file=str(problem.file),
                                                  line=problem.spec.query.line, element="Query"))
                continue
            conf = rc.conf(c)
            outside = out_of_bounds(problem, conf)
            if outside:
                report.errors.append(KauthpyError(f"the query {what} is outside the planning space: {outside}",
                                                  file=str(problem.file), line=problem.spec.query.line,
                                                  element="Query"))
            elif world.is_valid(conf):
                report.summary.append(f"query {what}: collision-free")
            else:
                report.errors.append(KauthpyError(
                    f"the query {what} is in collision: {describe_collision(world, conf)}",
                    file=str(problem.file), line=problem.spec.query.line, element="Query"))
    return report


def _visual_meshes(problem, report: CheckReport) -> None:
    """Warn about each visual-only mesh that does not parse: Kautham would refuse the problem, kauthpy
    plans without it and draws the collision geometry.  A mesh that parsed once is remembered in the
    cache by its content, so a warm check parses none."""
    from . import __version__
    from .fileio import cache_root, content_digest
    from .geometry.meshes import load_mesh_parts, parsers

    bodies = problem.robots + problem.obstacles
    collision = {g.path for b in bodies for link in b.model.links for g in link.collision if g.path is not None}
    folder = cache_root() / "visual-ok"
    stamp = hashlib.sha1(parsers().encode()).hexdigest()[:8]
    seen = set()
    for body in bodies:
        for link in body.model.links:
            for g in link.visual:
                if g.path is None or g.path in collision or g.path in seen:
                    continue
                seen.add(g.path)
                try:
                    mark = folder / f"{__version__}-{stamp}-{content_digest(g.path)}{g.path.suffix.lower()}"
                except OSError:
                    continue                    # unreadable: the model loader's own warning names it
                if mark.is_file():
                    continue
                try:
                    with warnings.catch_warnings():
                        warnings.simplefilter("ignore")
                        load_mesh_parts(g.path)
                except Exception as exc:  # a warning only: whatever a reader raises on a mesh only drawn
                    why = exc if isinstance(exc, KauthpyError) else f"{g.path}: {type(exc).__name__}: {exc}"
                    report.warnings.append(f"{body.model.file}: link '{link.name}': its visual mesh does not parse "
                                           f"(Kautham would not load the problem; kauthpy plans without it): {why}")
                    continue
                try:
                    folder.mkdir(mode=0o700, parents=True, exist_ok=True)
                    mark.touch()
                except OSError:
                    pass


_FIRST_TAG = re.compile(rb"\A(?:\s+|<\?.*?\?>|<!--.*?-->|<!DOCTYPE[^[>]*(?:\[.*?\])?\s*>)*<([A-Za-z_][\w.:-]*)", re.S)


def root_tag(path: str | Path) -> str:
    """The root element's tag of an XML file (FormatError/MissingFileError when it does not parse);
    a benchmark file of several top-level <Benchmark> elements (Kautham reads those) is 'Benchmark'."""
    from .errors import FormatError
    from .formats.xmlio import parse_xml, tag

    try:
        return tag(parse_xml(path, "file to check"))
    except FormatError:
        found = _FIRST_TAG.match(Path(path).read_bytes().lstrip(b"\xef\xbb\xbf"))
        if found and found.group(1) == b"Benchmark":
            return "Benchmark"
        raise


def _served(registry, arities) -> list[str]:
    """'action (FILE, origin)' per PDDL action a plugin serves (every plugin without a domain); an
    action whose overriding file is broken names that file, as solve would fail on it."""
    from .formats.tampconfig_xml import action_key
    from .tamp.actions import ActionPluginError

    names = {action_key(k): k for k in arities} if arities is not None else {p.key: p.name for p in registry.plugins}
    out = []
    for name in names.values():
        try:
            p = registry.get(name)
        except ActionPluginError as e:      # a file that failed to load names itself; "no plugin" names none
            if e.file is not None:
                out.append(f"{name} ({Path(e.file).name} failed to load)")
            continue
        out.append(f"{name} ({p.file.name}, {p.origin})")
    return out


def check_file(path: str | Path, models: tuple = (), actions_dirs: tuple = ()) -> CheckReport:
    """check_problem, check_tampconfig_file, check_benchmark_file or check_task_file, by the root tag."""
    kind = root_tag(path)
    if kind == "Config":
        return check_tampconfig_file(path, models, actions_dirs)
    if kind == "Benchmark":
        return check_benchmark_file(path, models)
    if kind == "Task":
        return check_task_file(path)
    return check_problem(path, models)


def check_benchmark_file(path: str | Path, models: tuple = ()) -> CheckReport:
    """Plan a benchmark file as `kauthpy benchmark` would (planners, sweeps, log names) and check
    every problem file it names; nothing is run and nothing is written."""
    from .bench.plan import plan_benchmark

    report = CheckReport(str(path))
    plan = plan_benchmark(path, models=tuple(models))    # a file that cannot be planned is final
    for e in plan.experiments:
        runs = e.spec.run_count
        report.summary.append(f"experiment {e.spec.name!r}: {len(e.configs)} planner configuration(s) x {runs} "
                              f"run(s), maxTime {e.spec.max_time:g} s, log {e.log_name}")
        report.warnings.extend(e.notes)
    seen: list[Path] = []
    for e in plan.experiments:
        for entry in e.spec.problems:
            if entry.file in seen:
                continue
            seen.append(entry.file)
            try:
                sub = check_problem(entry.file, models)
            except KauthpyError as exc:
                report.errors.append(exc)
                continue
            report.include(sub, entry.written)
    return report


def check_task_file(path: str | Path) -> CheckReport:
    """Read a Kautham task file (its blocks and Conf rows); replaying it needs its problem: validate."""
    from .formats.taskfile_xml import read_taskfile

    task = read_taskfile(path)                            # a malformed task file is final
    report = CheckReport(str(path))
    kinds = [s.kind for s in task.segments]
    counts = ", ".join(f"{kinds.count(k)} {k}" for k in dict.fromkeys(kinds)) or "no blocks"
    widths = sorted({s.width for s in task.segments if s.confs})
    report.summary.append(f"task file: {counts}; {sum(len(s.confs) for s in task.segments)} Confs of "
                          f"{' or '.join(map(str, widths)) or 'no'} numbers; {len(task.initial_state)} object(s) "
                          "in <Initialstate>")
    report.summary.append(f"its paths are replayed against their problem by: kauthpy validate {path} "
                          "--problem PROBLEM.xml (or --tampconfig CFG.xml)")
    return report


def _issue_error(issue) -> KauthpyError:
    return KauthpyError(issue.message, file=issue.file, line=issue.line, element=issue.element)


def check_tampconfig_file(path: str | Path, models: tuple = (), actions_dirs: tuple = ()) -> CheckReport:
    """Check a tampconfig and every file it names (see the module docstring)."""
    from .formats.tampconfig_xml import check_tampconfig, parse_tampconfig
    from .tamp.actions import action_search_path, check_actions, load_actions
    from .tamp.references import domain_errors
    from .task import pddl

    report = CheckReport(str(path))
    cfg = parse_tampconfig(path)               # a malformed tampconfig is final: it propagates
    for issue in check_tampconfig(cfg):
        (report.errors.append(_issue_error(issue)) if issue.level == "error"
         else report.warnings.append(str(issue)))
    f = cfg.files
    report.summary.append(f"tampconfig: {len(cfg.entries)} action entries, {len(cfg.objects)} objects, "
                          f"{len(cfg.robots)} robot(s) in <Initial>")
    domain = problem = None
    if f.pddl_domain.path is not None and regular(f.pddl_domain.path):
        try:
            domain = pddl.load_domain(f.pddl_domain.path)
            report.errors.extend(domain_errors(domain, f.pddl_domain.path))
            report.summary.append(f"PDDL domain {f.pddl_domain.path.name}: {len(domain.actions)} actions "
                                  f"({', '.join(a.name for a in domain.actions)})")
        except KauthpyError as e:
            report.errors.append(e)
    if domain is not None and f.pddl_problem.path is not None and regular(f.pddl_problem.path):
        try:
            problem = pddl.load_problem(f.pddl_problem.path, domain)
            report.summary.append(f"PDDL problem {f.pddl_problem.path.name}: {len(problem.objects)} objects")
        except KauthpyError as e:
            report.errors.append(e)
        else:
            report.warnings.extend(_default_planner_refuses(domain, problem))
    arities = None if domain is None else {a.name: len(a.parameters) for a in domain.actions}
    try:
        registry = load_actions(action_search_path(path, actions_dirs), arities=arities)
    except KauthpyError as e:
        report.errors.append(e)
        registry = None
    if registry is not None:
        report.summary.append("plugins: " + (", ".join(_served(registry, arities)) or "none"))
        where = None if domain is None else {a.name: (domain.file, a.line) for a in domain.actions}
        for issue in check_actions(registry, cfg, arities, where):
            (report.errors.append(_issue_error(issue)) if issue.level == "error"
             else report.warnings.append(str(issue)))
    if f.kautham.path is not None and regular(f.kautham.path):
        try:
            sub = check_problem(f.kautham.path, models)
        except KauthpyError as e:
            report.errors.append(e)
        else:
            report.include(sub, f.kautham.path.name)
            _references(cfg, f.kautham.path, models, report)
    return report


def _default_planner_refuses(domain, problem) -> list[str]:
    """What the default task planner (Fast Downward) would refuse in the task, as a warning."""
    from .task import registry

    try:
        planner = registry.get(registry.DEFAULT)
    except KauthpyError:                 # not installed here: solve says so when it is asked for
        return []
    refused = planner.refuses(domain, problem)
    return [] if refused is None else [f"{refused} (solve's default planner)"]


def _references(cfg, kautham: Path, models: tuple, report: CheckReport) -> None:
    """Every entry's <Rob>, <Link> and <Obj>, and every <Initial><Object kthname>, must be in the problem."""
    from .model.problem import load_problem
    from .tamp.references import reference_errors

    report.errors.extend(reference_errors(cfg, load_problem(kautham, models)))
