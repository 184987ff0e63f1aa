"""The task-planner interface: features as data, a solve template, results with an enum status.

A backend declares `name` and `features` and implements `_solve`; `solve` parses the task (PDDL
errors surface here, with file and line, before any planner runs), checks the features the task
really uses against the backend's, and only then calls `_solve`. An external planner is a command
plus an exit-code map (`ExternalPlanner`); the shared runner does the process work.
"""

from __future__ import annotations

import time
from abc import ABC, abstractmethod
from dataclasses import dataclass, field
from enum import Enum
from pathlib import Path
from typing import ClassVar, Mapping, Sequence

from ..errors import FormatError, KauthpyError
from . import pddl, pddl_ast, runner
from .errors import (PlannerCrashError, PlannerMemoryError, PlannerTimeoutError,
                     UnsolvableTaskError, UnsupportedFeaturesError)
from .plan import Plan, parse_plan


class TaskStatus(Enum):
    """How a planner call ended (Unified Planning's statuses, less INTERMEDIATE)."""

    SOLVED_SATISFICING = "solved-satisficing"
    SOLVED_OPTIMALLY = "solved-optimally"
    UNSOLVABLE_PROVEN = "unsolvable-proven"
    UNSOLVABLE_INCOMPLETELY = "unsolvable-incompletely"
    TIMEOUT = "timeout"
    MEMOUT = "memout"
    INTERNAL_ERROR = "internal-error"
    UNSUPPORTED = "unsupported"


SOLVED = frozenset({TaskStatus.SOLVED_SATISFICING, TaskStatus.SOLVED_OPTIMALLY})
UNSOLVABLE = frozenset({TaskStatus.UNSOLVABLE_PROVEN, TaskStatus.UNSOLVABLE_INCOMPLETELY})

ALL_FEATURES = ("strips", "typing", "negative-preconditions", "disjunctive-preconditions",
                "equality", "existential-preconditions", "universal-preconditions",
                "conditional-effects", "action-costs", "numeric", "durative-actions",
                "duration-inequalities", "timed-initial-literals", "derived-predicates")


@dataclass(frozen=True)
class TaskResult:
    """One planner call: status, plan (exactly when solved), planner, seconds, log, error."""

    status: TaskStatus
    plan: Plan | None
    planner: str
    time: float
    log: str = ""
    message: str = ""
    error: KauthpyError | None = field(default=None, compare=False)
    metrics: Mapping[str, float] = field(default_factory=dict, compare=False)

    def __post_init__(self):
        if (self.status in SOLVED) != (self.plan is not None):
            raise ValueError(f"a {self.status.value} result must "
                             f"{'' if self.status in SOLVED else 'not '}carry a plan")

    @property
    def solved(self) -> bool:
        return self.status in SOLVED

    def raise_for_status(self) -> Plan:
        """The plan, or the error that says why there is none."""
        if self.plan is not None:
            return self.plan
        if self.error is not None:
            raise self.error
        raise _error(self.status, self.planner, self.message or self.status.value, self.log)

    def to_dict(self) -> dict:
        return {"status": self.status.value, "planner": self.planner, "time": round(self.time, 4),
                "message": self.message, "metrics": dict(self.metrics),
                "plan": None if self.plan is None else [str(a) for a in self.plan.actions]}


def _error(status: TaskStatus, planner: str, message: str, log: str = "") -> KauthpyError:
    cls = {TaskStatus.UNSOLVABLE_PROVEN: UnsolvableTaskError,
           TaskStatus.UNSOLVABLE_INCOMPLETELY: UnsolvableTaskError,
           TaskStatus.TIMEOUT: PlannerTimeoutError, TaskStatus.MEMOUT: PlannerMemoryError,
           TaskStatus.UNSUPPORTED: UnsupportedFeaturesError}.get(status, PlannerCrashError)
    if cls is UnsolvableTaskError:
        return cls(message)
    return cls(message, planner=planner, log=log)


def failed(status: TaskStatus, planner: str, message: str, start: float, log: str = "",
           error: KauthpyError | None = None) -> TaskResult:
    """A result without a plan, with the error it stands for."""
    return TaskResult(status, None, planner, time.monotonic() - start, log, message,
                      error or _error(status, planner, message, log))


def feature_table(features: frozenset[str], planners: Mapping[str, frozenset[str]]) -> str:
    """One row per planner, one yes/no column per feature of the task."""
    cols = sorted(features, key=lambda f: (ALL_FEATURES.index(f) if f in ALL_FEATURES else 99, f))
    width = max([len(n) for n in planners] + [7])
    head = "planner".ljust(width) + " | " + " | ".join(cols)
    rows = [head, "-" * len(head)]
    for name, supported in planners.items():
        cells = [("yes" if f in supported else "NO").center(len(f)) for f in cols]
        rows.append(name.ljust(width) + " | " + " | ".join(cells))
    return "\n".join(rows)


def load_task(domain, problem) -> tuple[pddl.Domain, pddl.Problem, str | None, str | None]:
    """Parse paths (or pass parsed objects); (domain, problem, domain text, problem text)."""
    dtext = ptext = None
    if not isinstance(domain, pddl.Domain):
        dtext = pddl.read_source(domain)
        domain = pddl.parse_domain(dtext, str(domain))
    if not isinstance(problem, pddl.Problem):
        ptext = pddl.read_source(problem)
        problem = pddl.parse_problem(ptext, domain, str(problem))
    return domain, problem, dtext, ptext


class TaskPlanner(ABC):
    """A task planner: a name, the PDDL features it supports, and `solve`."""

    name: ClassVar[str]
    features: ClassVar[frozenset[str]]
    install_hint: ClassVar[str] = ""

    def unavailable(self) -> str | None:
        """Why this planner cannot run here (not installed...), or None when it can."""
        return None

    def supports(self, features: frozenset[str]) -> bool:
        """Whether every feature is one this planner declares."""
        return frozenset(features) <= self.features

    def solve(self, domain: str | Path | pddl.Domain, problem: str | Path | pddl.Problem,
              time_limit: float = 60.0) -> TaskResult:
        """Plan: parse and check the task, check the features, then run the backend."""
        start = time.monotonic()
        d, p, dtext, ptext = load_task(domain, problem)
        if isinstance(p.goal, pddl_ast.And) and not p.goal.args:      # (:goal (and)): nothing to do
            return TaskResult(TaskStatus.SOLVED_OPTIMALLY, Plan(), self.name, time.monotonic() - start,
                              message="the goal is empty: the empty plan")
        used = pddl.features(d, p)
        if not self.supports(used):
            from .registry import planner_features
            missing = ", ".join(sorted(used - self.features))
            table = feature_table(used, planner_features())
            msg = (f"task planner {self.name} does not support {missing}, which the task uses:\n"
                   f"{table}")
            return failed(TaskStatus.UNSUPPORTED, self.name, msg, start,
                          error=UnsupportedFeaturesError(msg, planner=self.name, file=p.file))
        refused = self.refuses(d, p)              # declared, not used, and still fatal to its parser
        if refused is not None:
            return failed(TaskStatus.UNSUPPORTED, self.name, refused.message, start, error=refused)
        return self._solve(d, p, dtext or pddl.write_domain(d), ptext or pddl.write_problem(p),
                           time_limit, start)

    def refuses(self, domain: pddl.Domain, problem: pddl.Problem) -> UnsupportedFeaturesError | None:
        """What in the task's text (not its features) this planner's parser rejects, or None."""
        return None

    @abstractmethod
    def _solve(self, domain: pddl.Domain, problem: pddl.Problem, domain_text: str,
               problem_text: str, time_limit: float, start: float) -> TaskResult:
        """Run the backend on a checked task it supports."""

    def __repr__(self) -> str:
        return f"<task planner {self.name}>"


class ExternalPlanner(TaskPlanner):
    """A planner run as a process: a command, an exit-code map and where its plan file goes."""

    exit_codes: ClassVar[Mapping[int, TaskStatus]] = {0: TaskStatus.SOLVED_SATISFICING}
    exit_meanings: ClassVar[Mapping[int, str]] = {}
    plan_files: ClassVar[tuple[str, ...]] = ("plan", "plan.*")
    grace: ClassVar[float] = 3.0        # seconds beyond the planner's own limit before killing it

    @abstractmethod
    def command(self, domain: Path, problem: Path, plan_file: Path, time_limit: float) -> list[str]:
        """The argv that plans `domain`/`problem` and writes the plan to `plan_file`."""

    def status(self, retval: int, plan: Plan | None, log: str) -> TaskStatus:
        """The status an exit code stands for (a solved code without a plan is an error)."""
        status = self.exit_codes.get(retval, TaskStatus.INTERNAL_ERROR)
        if status in SOLVED and plan is None:
            return TaskStatus.INTERNAL_ERROR
        return status

    def read_plan(self, files: Mapping[str, str]) -> Plan | None:
        """The last (best) plan among the files the planner wrote."""
        if not files:
            return None
        name = plan_file_names(files)[-1]
        return parse_plan(files[name], name)

    def _solve(self, domain, problem, domain_text, problem_text, time_limit, start):
        try:
            res = runner.run(
                self.name,
                lambda d: self.command(d / "domain.pddl", d / "problem.pddl", d / "plan", time_limit),
                time_limit=time_limit + self.grace, ok_codes=frozenset(self.exit_codes),
                inputs={"domain.pddl": domain_text, "problem.pddl": problem_text},
                outputs=self.plan_files, hint=self.install_hint)
        except PlannerTimeoutError as e:
            return failed(TaskStatus.TIMEOUT, self.name, e.message, start, e.log, e)
        except PlannerCrashError as e:
            return failed(TaskStatus.INTERNAL_ERROR, self.name, e.message, start, e.log, e)
        try:
            plan = self.read_plan(res.files)
        except FormatError as e:
            msg = f"task planner {self.name} wrote a plan kauthpy cannot read: {e}"
            return failed(TaskStatus.INTERNAL_ERROR, self.name, msg, start, res.log)
        status = self.status(res.returncode, plan, res.log)
        meaning = self.exit_meanings.get(res.returncode, "")
        if status in SOLVED:
            return TaskResult(status, plan, self.name, time.monotonic() - start, res.log,
                              meaning, metrics={"planner_time": res.elapsed})
        what = {TaskStatus.UNSOLVABLE_PROVEN: "the goal cannot be reached (proved)",
                TaskStatus.UNSOLVABLE_INCOMPLETELY: "found no plan and gave up (incomplete search)",
                TaskStatus.TIMEOUT: f"reached its time limit of {time_limit:.3g} s",
                TaskStatus.MEMOUT: "ran out of memory",
                TaskStatus.UNSUPPORTED: "does not support this task",
                TaskStatus.INTERNAL_ERROR: "failed"}[status]
        detail = f"{runner.describe_exit(res.returncode)}" + (f": {meaning}" if meaning else "")
        msg = f"task planner {self.name} {what} ({detail})"
        if status is TaskStatus.INTERNAL_ERROR or status is TaskStatus.UNSUPPORTED:
            tail = runner.tail(res.log)
            msg += f"; its last output:\n{tail}" if tail else ""
        if status in UNSOLVABLE:
            return failed(status, self.name, msg, start, res.log,
                          UnsolvableTaskError(msg, file=problem.file))
        return failed(status, self.name, msg, start, res.log)


def plan_file_names(names: Sequence[str]) -> list[str]:
    """Plan files ordered as anytime planners number them (plan, plan.1, ..., plan.10)."""
    return sorted(names, key=lambda n: (len(n), n))
