"""omplRRT's restarts (motion/restarts.py): new trees beside one that has not reached the goal, on a
schedule of iterations, so a seed repeats exactly; the first tree to the goal wins."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from kauthpy.errors import PlannerError
from kauthpy.motion import restarts
from kauthpy.motion.planner import solve
from kauthpy.motion.restarts import GROWTH, UNIT
from kauthpy.motion.result import MotionStatus
from kauthpy.motion.validate import validate_path
from kauthpy.planning import planner_params

from corpus import DEMOS
from test_motion_toys import point2d

# the goal (0.9, 0.9) walled in on the two sides the box leaves open: no tree ever reaches it
SEALED = [(0.8, 0.8, 1.0, 0.82), (0.8, 0.8, 0.82, 1.0)]
UR5 = "UR5/ur5_table.xml"
ELE = "Ele_hole_SE3/OMPL_RRT_ele_hole_SE3.xml"      # free-flying body: OMPL's C++ RRT on the full space
corpus = pytest.mark.skipif(not DEMOS.is_dir(), reason="the shared Kautham corpus is not present")


def _on_schedule(steps: list[int], unit: int) -> None:
    """Tree j ran its round n - 1 before tree n - 1 began (n trees); round n may be cut short (by the
    time limit or a tree reaching the goal)."""
    n = len(steps)
    assert steps == sorted(steps, reverse=True)
    for j in range(n - 1):
        assert unit * GROWTH ** (n - 1 - j) <= steps[j] <= unit * GROWTH ** (n - j)
    assert steps[-1] <= unit * GROWTH


def test_python_trees_follow_the_schedule_and_keep_the_best_approximation(monkeypatch):
    """Round k starts tree k after every older tree j ran UNIT * GROWTH**(k - j) iterations."""
    monkeypatch.setattr(restarts, "UNIT", 20)       # many rounds within the limit on any machine
    r = solve(point2d(SEALED), "omplRRT", {"Range": 0.05, "_Max Planning Time": 0.5}, seed=3)
    assert r.backend == "kauthpy" and r.stats["restarts"] and r.stats["winning_tree"] is None
    steps = r.stats["tree_steps"]
    assert r.stats["trees"] == len(steps) >= 4
    _on_schedule(steps, 20)
    assert r.num_states > len(steps)
    # nothing reaches the goal: the best approximate path of all the trees, not the last slice's
    assert r.status is MotionStatus.APPROXIMATE and len(r.approx_path) >= 2
    end = r.approx_path[-1]
    assert r.approx_difference == pytest.approx(np.hypot(end[0] - 0.9, end[1] - 0.9), abs=1e-9)
    assert r.approx_difference < 0.15           # the closest a tree gets is just outside the walls


def test_a_limit_too_short_for_one_iteration_is_a_timeout():
    r = solve(point2d(SEALED), "omplRRT", {"Range": 0.05, "_Max Planning Time": 1e-7}, seed=3)
    assert r.status is MotionStatus.TIMEOUT and r.stats["tree_steps"] == [0] and r.stats["trees"] == 1


def test_restarts_must_be_a_bool():
    with pytest.raises(PlannerError, match="restarts must be True or False"):
        solve(point2d(SEALED), "omplRRT", {"_Max Planning Time": 0.1}, seed=3, restarts="no")


def test_one_tree_without_restarts():
    r = solve(point2d(SEALED), "omplRRT", {"Range": 0.05, "_Max Planning Time": 0.3}, seed=3, restarts=False)
    assert not r.solved and r.stats["restarts"] is False and "trees" not in r.stats


def test_other_planners_grow_one_tree():
    r = solve(point2d(SEALED), "omplRRTConnect", {"Range": 0.05, "_Max Planning Time": 0.3}, seed=3)
    assert not r.solved and "trees" not in r.stats and "restarts" not in r.stats


@corpus
@pytest.mark.parametrize("seed, steps", [(1, [8000, 2827]), (2, [4000, 1735]), (5, [4000, 1865])])
def test_a_later_tree_solves_the_ur5_seeds_one_tree_misses(loaded, seed, steps):
    """Seeds 1, 2 and 5 leave RRT's first tree above the table for 13 s or more (benchmarks/rrt_tail.py);
    OMPL's C++ RRT on the reduced space, the schedule counted in iterations at any machine speed."""
    pr, _, mp = loaded(UR5)
    params = planner_params(pr)
    runs = [solve(mp, "omplRRT", params, seed=seed, resolution="kautham", time_limit=5.0) for _ in range(2)]
    r = runs[0]
    assert r.backend == "ompl-reduced" and r.solved
    assert r.stats["tree_steps"] == steps and r.stats["winning_tree"] == 1
    assert validate_path(mp, r.raw_path, r.edge_resolution) == []
    assert runs[1].stats["tree_steps"] == steps and np.array_equal(runs[1].raw_path, r.raw_path)


@corpus
def test_full_space_cpp_trees_follow_the_schedule_and_repeat(loaded):
    pr, _, mp = loaded(ELE)
    params = planner_params(pr)
    seen = []
    for seed in range(6):
        a, b = (solve(mp, "omplRRT", params, seed=seed, resolution="kautham", time_limit=10.0) for _ in range(2))
        assert a.backend == "ompl" and a.solved
        assert a.stats["tree_steps"] == b.stats["tree_steps"] and np.array_equal(a.raw_path, b.raw_path)
        _on_schedule(a.stats["tree_steps"], UNIT)
        seen.append(a.stats["trees"])
    assert max(seen) >= 2                        # some seed needed a second tree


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
