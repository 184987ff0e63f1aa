"""Task planning: PDDL in and out, planners behind one interface, plans validated before use.

    from kauthpy.task import plan_task
    result = plan_task("domain.pddl", "problem", planner="fast-downward", time_limit=30)
    for action in result.plan.actions: ...

`plan_task` parses and checks the PDDL (syntax errors name file, line and column), picks the
named planner or the first installed one that supports the task's features, runs it, raises a
clear error when there is no plan (missing planner, crash, timeout, unsolvable), and validates
the plan against the domain with kauthpy's own validator before returning it.
"""

from __future__ import annotations

from pathlib import Path

from .engine import SOLVED, UNSOLVABLE, TaskPlanner, TaskResult, TaskStatus
from .plan import GroundAction, Plan, TimedAction, load_plan, parse_plan, write_plan


def plan_task(domain: str | Path, problem: str | Path, *, planner: str | TaskPlanner | None = None,
              time_limit: float = 60.0, validate: bool = True) -> TaskResult:
    """Plan a PDDL task and return the solved, validated result (or raise a KauthpyError)."""
    from . import pddl, registry
    from .engine import load_task
    from .modify import check_plan

    d, p, _, _ = load_task(domain, problem)
    if planner is None:
        chosen = registry.choose(pddl.features(d, p))
    elif isinstance(planner, str):
        chosen = registry.get(planner)
    else:
        chosen = planner
    result = chosen.solve(domain, problem, time_limit)
    plan = result.raise_for_status()
    if validate:
        check_plan(d, p, plan, planner=chosen.name)
    return result


__all__ = ["plan_task", "TaskPlanner", "TaskResult", "TaskStatus", "SOLVED", "UNSOLVABLE",
           "GroundAction", "Plan", "TimedAction", "load_plan", "parse_plan", "write_plan"]
