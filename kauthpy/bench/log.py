"""OMPL's benchmark log format: the run properties kauthpy records and the writer.

The layout is the one `ompl::tools::Benchmark::saveResultsToStream` writes and
`ompl.tools.readBenchmarkLog` (the reader behind `python -m ompl.ompl_benchmark_statistics`)
parses: a header, the setup and CPU blocks, seed and limits, the status enum, then per planner
its common properties (the settings), the property names with their types and one line per run.
Values are written so that the reader stores exactly what kauthpy's database holds: floats in
their shortest round-trip form, booleans as 0/1, missing, NaN and infinite values as empty.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, field
from pathlib import Path

from ..fileio import atomic_write_text

# (OMPL property name, type), sorted by name as OMPL's std::map sorts them.
RUN_PROPERTIES: tuple[tuple[str, str], ...] = (
    ("approximate solution", "BOOLEAN"),   # the planner returned an approximate solution
    ("call time", "REAL"),                 # wall time of the whole planning call in the run process
    ("collision checks", "INTEGER"),       # state validity checks during the solve (Kautham adds it)
    ("correct solution", "BOOLEAN"),       # the path passed kauthpy's independent re-validation
    ("graph states", "INTEGER"),           # states in the planner's tree or roadmap
    ("memory", "REAL"),                    # peak growth of the run process's resident memory, MB
    ("run index", "INTEGER"),              # 0-based run number of this planner configuration
    ("seed", "INTEGER"),                   # the run's seed (kauthpy plan --seed reproduces it)
    ("simplification time", "REAL"),       # seconds spent simplifying the path
    ("simplified solution length", "REAL"),  # path length after simplification
    ("solution difference", "REAL"),       # distance to the goal of an approximate solution
    ("solution length", "REAL"),           # path length before simplification
    ("solved", "BOOLEAN"),                 # an exact solution that passed re-validation
    ("status", "ENUM"),                    # the planner status (the enum below)
    ("time", "REAL"),                      # the planner's own solve time, seconds
)

STATUS_ENUM: tuple[str, ...] = (
    "Unknown status", "Invalid start", "Invalid goal", "Unrecognized goal type", "Timeout",
    "Approximate solution", "Exact solution", "Crash", "Abort", "Infeasible")
STATUS_CODES = {"UNKNOWN": 0, "INVALID_START": 1, "INVALID_GOAL": 2, "UNRECOGNIZED_GOAL_TYPE": 3,
                "TIMEOUT": 4, "APPROXIMATE": 5, "EXACT": 6, "CRASH": 7, "ABORT": 8, "INFEASIBLE": 9}


def column(prop: str) -> str:
    """The database column of a property name, as OMPL's reader makes it ('solution length' -> 'solution_length')."""
    return "_".join(prop.split())


RUN_COLUMNS: tuple[str, ...] = tuple(column(p) for p, _ in RUN_PROPERTIES)


@dataclass(frozen=True)
class LogPlanner:
    """One planner configuration of an experiment: name, settings lines and its runs."""

    name: str
    settings: tuple[str, ...]                  # "key = value" lines (common properties)
    runs: tuple[dict, ...] = ()                # column name -> value


@dataclass(frozen=True)
class LogExperiment:
    """Everything one OMPL benchmark log holds."""

    name: str
    version: str                               # e.g. "OMPL 2.0.1"
    hostname: str
    date: str
    setup: str
    cpuinfo: str | None
    seed: str
    time_limit: float
    memory_limit: float
    run_count: int
    total_time: float
    properties: tuple[tuple[str, str, object], ...] = ()  # (name, TYPE, value) experiment properties
    planners: tuple[LogPlanner, ...] = field(default_factory=tuple)


def value_text(value) -> str:
    """A value as the log writes it: '' for None/NaN/inf, 0/1 for booleans, repr for floats."""
    if value is None:
        return ""
    if isinstance(value, (bool, numbers.Integral)):
        return str(int(value))
    if isinstance(value, numbers.Real):
        v = float(value)
        return repr(v) if math.isfinite(v) else ""
    return str(value)


def _block(text: str) -> str:
    lines = text.splitlines()
    for ln in lines:
        if ln.startswith(("<<<|", "|>>>")):
            raise ValueError(f"a log block line may not start with <<<| or |>>>: {ln!r}")
    return "<<<|\n" + "".join(ln + "\n" for ln in lines) + "|>>>\n"


def format_log(exp: LogExperiment) -> str:
    """The text of an OMPL benchmark log for one experiment."""
    lib, _, ver = exp.version.partition(" ")
    out = [f"{lib} version {ver or '0.0.0'}\n", f"Experiment {exp.name}\n"]
    out.append(f"{len(exp.properties)} experiment properties\n")
    for name, typ, value in exp.properties:
        out.append(f"{name} {typ} = {value_text(value)}\n")
    out.append(f"Running on {exp.hostname}\n")
    out.append(f"Starting at {exp.date}\n")
    out.append(_block(exp.setup))
    if exp.cpuinfo is not None:
        out.append(_block(exp.cpuinfo))
    out.append(f"{exp.seed} is the random seed\n")
    out.append(f"{value_text(float(exp.time_limit))} seconds per run\n")
    out.append(f"{value_text(float(exp.memory_limit))} MB per run\n")
    out.append(f"{int(exp.run_count)} runs per planner\n")
    out.append(f"{value_text(float(exp.total_time))} seconds spent to collect the data\n")
    out.append("1 enum type\n")
    out.append("status|" + "|".join(STATUS_ENUM) + "\n")
    out.append(f"{len(exp.planners)} planners\n")
    for p in exp.planners:
        out.append(p.name + "\n")
        out.append(f"{len(p.settings)} common properties\n")
        out.extend(s + "\n" for s in p.settings)
        out.append(f"{len(RUN_PROPERTIES)} properties for each run\n")
        out.extend(f"{name} {typ}\n" for name, typ in RUN_PROPERTIES)
        out.append(f"{len(p.runs)} runs\n")
        for run in p.runs:
            out.append("".join(value_text(run.get(c)) + "; " for c in RUN_COLUMNS) + "\n")
        out.append(".\n")
    return "".join(out)


def write_log(path: str | Path, exp: LogExperiment) -> Path:
    """Write (atomically, replacing any older version) the log of one experiment."""
    return atomic_write_text(path, format_log(exp), force=True)


__all__ = ["LogExperiment", "LogPlanner", "RUN_COLUMNS", "RUN_PROPERTIES", "STATUS_CODES",
           "STATUS_ENUM", "column", "format_log", "value_text", "write_log"]
