"""`kauthpy check`: load a file with everything it names and collect what is wrong."""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field
from pathlib import Path

from .errors import KauthpyError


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

    def to_dict(self) -> dict:
        return {"file": self.file, "ok": self.ok, "summary": self.summary, "warnings": self.warnings,
                "errors": [str(e) for e in self.errors]}


def _planner(problem, report: CheckReport) -> None:
    from .motion.params import resolve_params
    from .motion.registry import get_planner
    from .planning import planner_params

    name = problem.planner.name
    try:
        get_planner(name)
    except KauthpyError as e:
        e.file, e.line, e.element = str(problem.file), problem.planner.line, "Name"
        report.errors.append(e)
        return
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            resolve_params(name, planner_params(problem), strict=False)
        except KauthpyError as e:
            e.file = e.file or str(problem.file)
            report.errors.append(e)
    report.warnings.extend(f"{problem.file}: {w.message}" for w in caught)


def check_problem(path: str | Path, models: tuple = ()) -> CheckReport:
    """Load a problem, build its collision world, check planner, parameters and query ends."""
    from .collision.pybullet_world import PybulletWorld
    from .model.problem import load_problem
    from .planning import describe_collision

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
    _planner(problem, report)
    with PybulletWorld(problem) as world:
        for what, c in (("init", problem.init), ("goal", problem.goal)):
            conf = rc.conf(c)
            if world.is_valid(conf):
                report.summary.append(f"query {what}: collision-free")
            else:
                report.errors.append(KauthpyError(
                    f"the query {what} is in collision: {describe_collision(world, conf)}",
                    file=str(problem.file), line=problem.spec.query.line, element="Query"))
    return report
