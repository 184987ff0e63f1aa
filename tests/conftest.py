"""Fixtures shared by the test modules that plan on Kautham's demos (../shared, skipped without it)."""

from __future__ import annotations

import pytest

from corpus import DEMOS, MODELS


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
