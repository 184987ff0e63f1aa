"""Kairos (kairos-planner on PyPI), the numeric and temporal planner, run as its `kairos` CLI.

`kairos solve DOMAIN PROBLEM --timeout S --no-anytime --output FILE` plans and writes an IPC plan
(temporal lines `0.000: (a x) [d]` for durative domains). A first plan is the default: Kairos'
anytime mode keeps improving until the timeout (peers.md §3 note 5), so ask for it explicitly
(`Kairos(anytime=True)`). Exit codes: 0 solved, 10 unsolvable (proved), 11 timeout, 12 memory,
13 unsupported, 14 no plan found (incomplete), 2 invalid input, 1 internal error.
"""

from __future__ import annotations

import shutil
import sys
import sysconfig
from pathlib import Path
from typing import ClassVar

from .engine import ExternalPlanner, TaskStatus
from .errors import PlannerNotFoundError

S = TaskStatus
KAIROS_FEATURES = frozenset({"strips", "typing", "negative-preconditions",
                             "disjunctive-preconditions", "equality", "existential-preconditions",
                             "universal-preconditions", "conditional-effects", "action-costs",
                             "numeric", "durative-actions", "duration-inequalities",
                             "timed-initial-literals", "derived-predicates"})
KAIROS_EXIT_CODES = {0: S.SOLVED_SATISFICING, 10: S.UNSOLVABLE_PROVEN, 11: S.TIMEOUT,
                     12: S.MEMOUT, 13: S.UNSUPPORTED, 14: S.UNSOLVABLE_INCOMPLETELY,
                     2: S.INTERNAL_ERROR, 1: S.INTERNAL_ERROR}
KAIROS_EXIT_MEANINGS = {0: "plan found", 10: "proved unsolvable", 11: "timeout",
                        12: "out of memory", 13: "unsupported PDDL feature",
                        14: "no plan found, and no engine could prove there is none",
                        2: "Kairos rejected the input", 1: "Kairos internal error"}


def find_kairos() -> Path | None:
    """The `kairos` executable next to this Python (its scripts folder), else on PATH."""
    for folder in (sysconfig.get_path("scripts"), str(Path(sys.executable).parent)):
        exe = Path(folder) / "kairos"
        if exe.is_file():
            return exe
    found = shutil.which("kairos")
    return Path(found) if found else None


class Kairos(ExternalPlanner):
    """Kairos for numeric and temporal PDDL; the first plan unless `anytime=True`."""

    name: ClassVar[str] = "kairos"
    features: ClassVar[frozenset[str]] = KAIROS_FEATURES
    install_hint: ClassVar[str] = "install it with: pip install kairos-planner"
    exit_codes = KAIROS_EXIT_CODES
    exit_meanings = KAIROS_EXIT_MEANINGS
    plan_files = ("plan", "plan.*")

    def __init__(self, *, anytime: bool = False, engine: str | None = None,
                 search: str | None = None, threads: int | None = None, seed: int | None = None,
                 executable: str | Path | None = None):
        self.anytime, self.engine, self.search = anytime, engine, search
        self.threads, self.seed = threads, seed
        self._exe = Path(executable) if executable is not None else None

    @property
    def executable(self) -> Path:
        exe = self._exe or find_kairos()
        if exe is None:
            raise PlannerNotFoundError(f"task planner {self.name}: the kairos executable is not "
                                       f"installed; {self.install_hint}", planner=self.name)
        return exe

    def unavailable(self) -> str | None:
        if self._exe is None and find_kairos() is None:
            return f"kairos-planner is not installed ({self.install_hint})"
        return None

    def command(self, domain: Path, problem: Path, plan_file: Path, time_limit: float) -> list[str]:
        argv = [str(self.executable), "solve", str(domain), str(problem),
                "--timeout", f"{max(time_limit, 0.1):g}", "--output", str(plan_file),
                "--anytime" if self.anytime else "--no-anytime"]
        for flag, value in (("--engine", self.engine), ("--search", self.search),
                            ("--threads", self.threads), ("--seed", self.seed)):
            if value is not None:
                argv += [flag, str(value)]
        return argv
