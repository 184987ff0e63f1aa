"""Task planners by name: a (module, class) table, imported lazily; choosing one for a task."""

from __future__ import annotations

import importlib
from types import MappingProxyType
from typing import Mapping

from .engine import TaskPlanner, feature_table
from .errors import PlannerNotFoundError, UnknownTaskPlannerError, UnsupportedFeaturesError

PLANNERS: Mapping[str, tuple[str, str]] = MappingProxyType({
    "fast-downward": ("kauthpy.task.fast_downward", "FastDownward"),
    "fast-downward-opt": ("kauthpy.task.fast_downward", "FastDownwardOptimal"),
    "kauthpy-gbfs": ("kauthpy.task.search", "KauthpySearch"),
    "kauthpy-astar": ("kauthpy.task.search", "KauthpyAStar"),
    "kauthpy-bfs": ("kauthpy.task.search", "KauthpyBFS"),
    "kairos": ("kauthpy.task.kairos", "Kairos"),
})

# When no planner is named: Fast Downward for classical tasks, kauthpy's own search when FD is
# not installed, Kairos for numeric and temporal ones.
PREFERENCE: tuple[str, ...] = ("fast-downward", "kauthpy-gbfs", "kairos")
DEFAULT = "fast-downward"


def planner_class(name: str) -> type[TaskPlanner]:
    """The class registered under `name` (imported now)."""
    key = name.lower()
    if key not in PLANNERS:
        raise UnknownTaskPlannerError(f"unknown task planner {name!r}; choose one of "
                                      f"{', '.join(PLANNERS)}")
    module, cls = PLANNERS[key]
    try:
        return getattr(importlib.import_module(module), cls)
    except ImportError as e:
        raise PlannerNotFoundError(f"task planner {name}: cannot import {module}: {e}",
                                   planner=name) from None


def get(name: str = DEFAULT, **options) -> TaskPlanner:
    """An instance of the named planner; PlannerNotFoundError when it cannot run here."""
    planner = planner_class(name)(**options)
    reason = planner.unavailable()
    if reason:
        raise PlannerNotFoundError(f"task planner {name}: {reason}", planner=name)
    return planner


def available() -> dict[str, TaskPlanner | str]:
    """Every registered planner: an instance when it can run here, else the reason why not."""
    out: dict[str, TaskPlanner | str] = {}
    for name in PLANNERS:
        try:
            planner = planner_class(name)()
        except Exception as e:                         # noqa: BLE001 - report, don't stop
            out[name] = f"cannot load: {e}"
            continue
        out[name] = planner.unavailable() or planner
    return out


def planner_features() -> dict[str, frozenset[str]]:
    """The features of every planner that can run here (for the feature table)."""
    return {name: p.features for name, p in available().items() if isinstance(p, TaskPlanner)}


def choose(features: frozenset[str], preference: tuple[str, ...] = PREFERENCE) -> TaskPlanner:
    """The first installed planner (in preference order, then any) supporting all `features`."""
    found = available()
    order = list(preference) + [n for n in PLANNERS if n not in preference]
    for name in order:
        planner = found.get(name)
        if isinstance(planner, TaskPlanner) and planner.supports(features):
            return planner
    table = feature_table(frozenset(features), planner_features())
    missing = {n: r for n, r in found.items() if isinstance(r, str)}
    notes = "".join(f"\n  {n}: {r}" for n, r in missing.items())
    raise UnsupportedFeaturesError(
        f"no installed task planner supports all of {', '.join(sorted(features))}:\n{table}"
        + (f"\nnot available:{notes}" if notes else ""))
