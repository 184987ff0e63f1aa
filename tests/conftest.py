"""Fixtures shared by the test modules (corpus problems from ../shared, skipped without it; the cache)."""

from __future__ import annotations

import pytest

from corpus import DEMOS, MODELS


@pytest.fixture(autouse=True)
def _cache_from_xdg(monkeypatch):
    """Tests choose kauthpy's cache with XDG_CACHE_HOME: a KAUTHPY_CACHE of the caller's would win."""
    monkeypatch.delenv("KAUTHPY_CACHE", raising=False)


@pytest.fixture(scope="module")
def loaded():
    """name -> (Problem, world, MotionProblem) of a corpus problem, built once per module; worlds closed at the end."""
    from kauthpy.collision.pybullet_world import PybulletWorld
    from kauthpy.model.problem import load_problem
    from kauthpy.planning import motion_problem

    cache = {}

    def get(name):
        if name not in cache:
            pr = load_problem(DEMOS / name, models=(MODELS,))
            world = PybulletWorld(pr)
            cache[name] = (pr, world, motion_problem(pr, world))
        return cache[name]

    yield get
    for _, world, _ in cache.values():
        world.close()
