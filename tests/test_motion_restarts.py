"""omplRRT's restarts (motion/restarts.py): new trees beside one that has not reached the goal, on a
schedule of iterations, so a seed repeats exactly; the first tree to the goal wins."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from kauthpy.motion.planner import solve
from kauthpy.motion.restarts import GROWTH, UNIT
from kauthpy.motion.validate import validate_path
from kauthpy.planning import planner_params

from corpus import DEMOS
from test_motion_toys import point2d

# the goal (0.9, 0.9) walled in on the two sides the box leaves open: no tree ever reaches it
SEALED = [(0.8, 0.8, 1.0, 0.82), (0.8, 0.8, 0.82, 1.0)]
UR5 = "UR5/ur5_table.xml"
corpus = pytest.mark.skipif(not DEMOS.is_dir(), reason="the shared Kautham corpus is not present")


@pytest.mark.parametrize("backend", ["auto", "python"])
def test_trees_follow_the_schedule_of_iterations(backend):
    """Round k starts tree k after every older tree j ran UNIT * GROWTH**(k - j) iterations."""
    r = solve(point2d(SEALED), "omplRRT", {"Range": 0.05, "_Max Planning Time": 0.6}, seed=3, backend=backend)
    assert not r.solved and r.stats["winning_tree"] is None
    steps = r.stats["tree_steps"]
    n = r.stats["trees"]
    assert n == len(steps) >= 3
    assert steps == sorted(steps, reverse=True)
    for j in range(n - 1):      # every older tree ran its round n - 1 before tree n - 1 began; round n is cut short
        assert UNIT * GROWTH ** (n - 1 - j) <= steps[j] <= UNIT * GROWTH ** (n - j)
    assert steps[-1] <= UNIT * GROWTH
    assert r.num_states > n


def test_one_tree_without_restarts():
    r = solve(point2d(SEALED), "omplRRT", {"Range": 0.05, "_Max Planning Time": 0.3}, seed=3, restarts=False)
    assert not r.solved and "trees" not in r.stats


def test_other_planners_grow_one_tree():
    r = solve(point2d(SEALED), "omplRRTConnect", {"Range": 0.05, "_Max Planning Time": 0.3}, seed=3)
    assert not r.solved and "trees" not in r.stats


@corpus
@pytest.mark.parametrize("seed", [1, 2, 5])
def test_a_later_tree_solves_the_ur5_seeds_one_tree_misses(loaded, seed):
    """Seeds 1, 2 and 5 leave RRT's first tree above the table for 13 s or more (benchmarks/rrt_tail.py)."""
    pr, _, mp = loaded(UR5)
    params = planner_params(pr)
    runs = [solve(mp, "omplRRT", params, seed=seed, resolution="kautham", time_limit=5.0) for _ in range(2)]
    r = runs[0]
    assert r.solved and r.stats["winning_tree"] >= 1
    assert validate_path(mp, r.raw_path, r.edge_resolution) == []
    # the schedule counts checks, not seconds: the same seed grows the same trees to the same path
    assert runs[1].stats["tree_steps"] == r.stats["tree_steps"]
    assert np.array_equal(runs[1].raw_path, r.raw_path)


@corpus
def test_plan_prints_the_trees_and_no_restarts_turns_them_off(tmp_path):
    base = [sys.executable, "-m", "kauthpy.cli.main", "plan", str(DEMOS / UR5), "--seed", "1", "--resolution", "kautham"]
    on = subprocess.run(base + ["-o", str(tmp_path / "p.xml")], capture_output=True, text=True, timeout=120)
    assert on.returncode == 0, on.stderr
    assert "planner trees:    2 (restarts; tree 2 reached the goal)" in on.stdout
    off = subprocess.run(base + ["--no-restarts", "--time", "0.3"], capture_output=True, text=True, timeout=120)
    assert off.returncode != 0 and "planner trees" not in off.stdout
    assert "no exact solution within the time limit" in off.stderr


@corpus
def test_benchmark_configurations_record_the_restarts():
    from kauthpy.bench.plan import plan_benchmark
    from kauthpy.bench.zygote import PlannerRuns

    file = DEMOS / "Cube-sPassage_R2" / "benchmarking_RRT-RRTstar.xml"
    on, off = plan_benchmark(file), plan_benchmark(file, restarts=False)
    rows = {c.planner: c.settings for e in on.experiments for c in e.configs}
    rows_off = {c.planner: c.settings for e in off.experiments for c in e.configs}
    assert rows["omplRRT"][-1] == "restarts = 1" and rows_off["omplRRT"][-1] == "restarts = 0"
    assert rows["omplRRTStar"] == rows_off["omplRRTStar"] and not any("restarts" in s for s in rows["omplRRTStar"])
    assert on.digest != off.digest                   # a folder of one is not resumed as the other
    assert PlannerRuns.for_plan(on).restarts and not PlannerRuns.for_plan(off).restarts
