"""What a motion check costs besides the collision check: the planners' floor on Kautham's demos.

    python benchmarks/planner_floor.py [--seeds N] [--no-docs]

For the UR5 and TX90 benchmark problems (docs/kautham-baseline.md), each seed is solved twice with
the file's planner at Kautham's edge resolution: first as usual, every verdict the collision world
gives recorded by conf row; then again with the same seed, every verdict answered from that record.
The same seed gives the same tree, so the replay runs the very same planner work (OMPL's C++, the
nanobind callbacks, kauthpy's Python) with the collision checks made free: its solve time over the
checks is the floor per check, and the difference is what the collision check (the compiled
checker, pybullet for the rows it leaves undecided) and the world's own Python cost.  Writes the
section "## Motion planning: the floor without collision checks" of docs/benchmarks.md.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import warnings
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from kauthpy.collision.pybullet_world import PybulletWorld  # noqa: E402
from kauthpy.model.problem import load_problem  # noqa: E402
from kauthpy.motion.planner import solve  # noqa: E402
from kauthpy.planning import motion_problem, planner_params  # noqa: E402

from docsection import DEMOS, command_line, corpus_missing, machine, publish  # noqa: E402  (sibling module)

HEADING = "## Motion planning: the floor without collision checks"
PROBLEMS = {"UR5/ur5_table.xml": ("UR5 table RRT", 0.0747),
            "TX90_R6_mobileBase/OMPL_RRTConnect_Staubli_R6_mobileBase_two_columns.xml":
            ("TX90 mobile base RRTConnect", 0.2690)}


def measure(name: str, seeds: int) -> dict:
    """Per solved seed: (solve time, replayed solve time, checks)."""
    warnings.simplefilter("ignore")
    problem = load_problem(DEMOS / name)
    world = PybulletWorld(problem)
    try:
        mp = motion_problem(problem, world)
        params = planner_params(problem)
        memo: dict[tuple, bool] = {}
        real = world.is_valid

        def recorded(row) -> bool:
            key = tuple(row.tolist() if hasattr(row, "tolist") else row)
            v = memo.get(key)
            if v is None:
                v = memo[key] = bool(real(row))
            return v

        # row by row, so that every verdict goes through the record (no batch pass)
        mp.is_valid, mp.first_invalid, mp.is_valid_batch = recorded, None, None
        runs = []
        for seed in range(seeds):
            memo.clear()
            first = solve(mp, problem.planner.name, params, seed=seed, resolution="kautham")
            known = len(memo)
            again = solve(mp, problem.planner.name, params, seed=seed, resolution="kautham")
            if first.solved and len(memo) == known and again.collision_checks == first.collision_checks:
                runs.append((first.solve_time, again.solve_time, first.collision_checks))
        return {"runs": runs, "seeds": seeds}
    finally:
        world.close()


def section(results: dict, command: str) -> str:
    lines = [HEADING, "", f"Measured by `{command}` on {machine()} (a shared machine). Each seed solved "
             "twice with the file's planner at Kautham's resolution: as usual, then with every verdict "
             "answered from the first run's record (same seed, same tree: the same planner work with free "
             "collision checks; the record's lookup, about 1 µs, stays in). Both runs check row by row "
             "(no batch pass), so the first is slower than the motion benchmark's. Solved seeds only; "
             "medians per check.", "",
             "| problem | seeds solved | solve, row by row [µs / check] | replay, checks free [µs / check] | "
             "the collision check and the world's Python [µs / check] | checks (median) | Kautham's median solve "
             "[s] | solve at the floor, median [s] | a check's budget to match Kautham [µs] |",
             "|---|---|---|---|---|---|---|---|---|"]
    for name, (label, kautham) in PROBLEMS.items():
        r = results[name]
        runs = r["runs"]
        if not runs:
            lines.append(f"| {label} | 0/{r['seeds']} | — | — | — | — | {kautham} | — | — |")
            continue
        per = [t / n * 1e6 for t, _, n in runs]
        floor = [t2 / n * 1e6 for _, t2, n in runs]
        checks = statistics.median(n for _, _, n in runs)
        budget = kautham / checks * 1e6 - statistics.median(floor)
        lines.append(f"| {label} | {len(runs)}/{r['seeds']} | {statistics.median(per):.0f} | "
                     f"{statistics.median(floor):.1f} | {statistics.median(per) - statistics.median(floor):.0f} | "
                     f"{checks:.0f} | {kautham} | {statistics.median(t2 for _, t2, _ in runs):.3f} | {budget:.0f} |")
    lines += ["", "The floor is OMPL's C++ planner, nanobind's calls into Python, the reduced state's conf "
              "row and kauthpy's motion checker. A check's budget is Kautham's median solve time over the "
              "median checks, less the floor: what the collision check and the world's Python may take for "
              "kauthpy to match Kautham's median. The collision check is the compiled checker, pybullet "
              "deciding the rows it leaves undecided; before it, pybullet and the world's Python took 42 "
              "µs a check on the UR5 and 96 µs on the TX90, over those budgets.", ""]
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=10, help="seeds per problem (default 10)")
    ap.add_argument("--no-docs", action="store_true", help="do not write docs/benchmarks.md")
    args = ap.parse_args(argv)
    if corpus_missing():
        return 2
    command = command_line("planner_floor.py", argv)
    results = {name: measure(name, args.seeds) for name in PROBLEMS}
    text = section(results, command)
    return publish(HEADING, text, args.no_docs)


if __name__ == "__main__":
    raise SystemExit(main())
