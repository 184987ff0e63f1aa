"""Fast Downward, from the up-fast-downward wheel's bundled driver and binary, as a subprocess.

The wheel is found without importing it (its package imports unified-planning, which kauthpy does
not need): `<site-packages>/up_fast_downward/downward/fast-downward.py` is run with this Python.
The default is `--alias lama-first` (greedy search with FF and landmarks, first plan: fast);
`fast-downward-opt` runs A* with LM-cut (A* with h^max when the task has conditional effects,
which LM-cut does not support) and reports optimal plans.
"""

from __future__ import annotations

import importlib.util
import math
import signal
import sys
from pathlib import Path
from typing import ClassVar

from . import pddl
from .engine import ExternalPlanner, TaskStatus
from .errors import PlannerNotFoundError, UnsupportedFeaturesError
from .pddl_ast import FHead

S = TaskStatus
FD_FEATURES = frozenset({"strips", "typing", "negative-preconditions", "disjunctive-preconditions",
                         "equality", "existential-preconditions", "universal-preconditions",
                         "conditional-effects", "action-costs", "derived-predicates"})

# the :requirements its translator accepts (translate/pddl_parser); it stops on any other, used or not
FD_REQUIREMENTS = frozenset((":strips", ":adl", ":typing", ":negation", ":equality", ":negative-preconditions",
                             ":disjunctive-preconditions", ":existential-preconditions",
                             ":universal-preconditions", ":quantified-preconditions", ":conditional-effects",
                             ":derived-predicates", ":action-costs"))
XCPU_EXIT = 256 - signal.SIGXCPU     # the driver's code when a component hit its CPU-time limit

# https://www.fast-downward.org/latest/documentation/exit-codes/ (driver/returncodes.py)
FD_EXIT_CODES = {0: S.SOLVED_SATISFICING, 1: S.SOLVED_SATISFICING, 2: S.SOLVED_SATISFICING,
                 3: S.SOLVED_SATISFICING, 10: S.UNSOLVABLE_PROVEN, 11: S.UNSOLVABLE_PROVEN,
                 12: S.UNSOLVABLE_INCOMPLETELY, 13: S.UNSOLVABLE_INCOMPLETELY,
                 20: S.MEMOUT, 21: S.TIMEOUT, 22: S.MEMOUT, 23: S.TIMEOUT, 24: S.MEMOUT,
                 30: S.INTERNAL_ERROR, 31: S.INTERNAL_ERROR, 32: S.INTERNAL_ERROR,
                 33: S.INTERNAL_ERROR, 34: S.UNSUPPORTED, 35: S.INTERNAL_ERROR,
                 36: S.INTERNAL_ERROR, 37: S.UNSUPPORTED, XCPU_EXIT: S.TIMEOUT}
FD_EXIT_MEANINGS = {
    0: "plan found", 1: "plan found, then out of memory", 2: "plan found, then out of time",
    3: "plan found, then out of memory and time", 10: "the translator proved it unsolvable",
    11: "the search proved it unsolvable", 12: "the search gave up without a plan (incomplete)",
    13: "unsolvable within the cost bound", 20: "translator out of memory",
    21: "translator out of time", 22: "search out of memory", 23: "search out of time",
    24: "search out of memory and time", 30: "translator critical error",
    31: "translator input error (a PDDL feature it does not support?)",
    32: "search critical error", 33: "search input error",
    34: "the search configuration does not support the task", 35: "driver critical error",
    36: "driver input error", 37: "driver: unsupported",
    XCPU_EXIT: "a component reached its CPU-time limit (SIGXCPU)"}


def find_driver() -> Path | None:
    """The bundled `fast-downward.py` of the installed up-fast-downward wheel, or None."""
    spec = importlib.util.find_spec("up_fast_downward")
    if spec is None or not spec.submodule_search_locations:
        return None
    for folder in spec.submodule_search_locations:
        driver = Path(folder) / "downward" / "fast-downward.py"
        if driver.is_file():
            return driver
    return None


class FastDownward(ExternalPlanner):
    """Fast Downward, satisficing (`--alias lama-first`) unless a search is given."""

    name: ClassVar[str] = "fast-downward"
    features: ClassVar[frozenset[str]] = FD_FEATURES
    install_hint: ClassVar[str] = "install it with: pip install up-fast-downward"
    exit_codes = FD_EXIT_CODES
    exit_meanings = FD_EXIT_MEANINGS
    plan_files = ("plan", "plan.*")
    optimal: ClassVar[bool] = False

    def __init__(self, *, alias: str | None = "lama-first", search: str | None = None,
                 driver: str | Path | None = None, python: str | None = None):
        if search is not None:
            alias = None
        self.alias, self.search, self.python = alias, search, python or sys.executable
        self._driver = Path(driver) if driver is not None else None

    @property
    def driver(self) -> Path:
        """The driver script; PlannerNotFoundError when the wheel is not installed."""
        driver = self._driver or find_driver()
        if driver is None:
            raise PlannerNotFoundError(f"task planner {self.name}: the up-fast-downward wheel is "
                                       f"not installed; {self.install_hint}", planner=self.name)
        return driver

    def unavailable(self) -> str | None:
        if self._driver is None and find_driver() is None:
            return f"up-fast-downward is not installed ({self.install_hint})"
        return None

    def command(self, domain: Path, problem: Path, plan_file: Path, time_limit: float) -> list[str]:
        driver = self.driver
        argv = [self.python, str(driver)] if driver.suffix == ".py" else [str(driver)]
        argv += ["--plan-file", str(plan_file),
                 "--overall-time-limit", f"{max(1, math.ceil(time_limit))}s"]
        if self.alias:
            argv += ["--alias", self.alias]
        argv += [str(domain), str(problem)]
        if self.search:
            argv += ["--search", self.search]
        return argv

    def refuses(self, domain, problem):
        for task in (domain, problem):
            extra = [r for r in task.requirements if r not in FD_REQUIREMENTS]
            if extra:
                used = ", ".join(sorted(pddl.features(domain, problem))) or "strips"
                return UnsupportedFeaturesError(
                    f"task planner {self.name} does not accept the requirement {extra[0]} declared in "
                    f"(:requirements ...) (the task uses: {used}); remove it, or choose another planner "
                    f"(--planner kauthpy-gbfs, kairos)", planner=self.name, file=task.file)
        metric = problem.metric
        if metric is not None and not (metric.direction == "minimize" and _total_cost(metric.expr)):
            return UnsupportedFeaturesError(
                f"task planner {self.name} accepts only (:metric minimize (total-cost)); remove this "
                f"metric or choose another planner (--planner kauthpy-gbfs, kairos)",
                planner=self.name, file=problem.file, line=metric.line or None)
        return None

    def status(self, retval: int, plan, log: str) -> TaskStatus:
        status = super().status(retval, plan, log)
        if status is S.SOLVED_SATISFICING and self.optimal and retval == 0:
            return S.SOLVED_OPTIMALLY
        return status


class FastDownwardOptimal(FastDownward):
    """Fast Downward's A* with LM-cut (h^max with conditional effects): optimal plans."""

    name: ClassVar[str] = "fast-downward-opt"
    optimal: ClassVar[bool] = True

    def __init__(self, *, search: str | None = None, driver: str | Path | None = None,
                 python: str | None = None):
        super().__init__(alias=None, search=search, driver=driver, python=python)
        self._fixed = search is not None

    def _solve(self, domain, problem, domain_text, problem_text, time_limit, start):
        if not self._fixed:
            cond = "conditional-effects" in pddl.features(domain, problem)
            self.search = "astar(hmax())" if cond else "astar(lmcut())"
        return super()._solve(domain, problem, domain_text, problem_text, time_limit, start)


def _total_cost(expr) -> bool:
    return isinstance(expr, FHead) and expr.function == "total-cost" and not expr.args
