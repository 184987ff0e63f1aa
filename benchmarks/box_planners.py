"""OMPL's KPIECE1, LBKPIECE1, FMT* and BIT* on the corpus problems, through the reduced control space.

    python benchmarks/box_planners.py [--seeds N] [--time S] [--bit-time S] [--workers W] [--no-docs]

These four C++ planners can only sample with OMPL's own uniform sampler in the ompl 2.0.1 wheel;
kauthpy runs them on the exact reduced space of an axis-separable control set, where that sampler
is Kautham's (kauthpy/motion/native.py).  For each problem and planner: seeds 0..N-1, Kautham's
default parameters for the planner (the files name RRT/RRTConnect/PRM), a time limit of S seconds
(default 5; BIT*, which improves until its limit, --bit-time, default 1), kauthpy's default edge
resolution.  Records solved runs (exact and re-validated), the planner's own solve time, the
simplified path length and the collision checks.  Writes the section "## OMPL's box-sampling
planners on the reduced space" of docs/benchmarks.md (with --no-docs, prints it only).
"""

from __future__ import annotations

import argparse
import multiprocessing
import statistics
import sys
import warnings
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from docsection import DEMOS, command_line, corpus_missing, machine, publish  # noqa: E402  (sibling module)

PROBLEMS = {
    "s-passage": "Cube-sPassage_R2/OMPL_RRTconnect_bigcube-s-passage_R2_0.05.xml",
    "Table_Rooms": "Table_Rooms_R2/OMPL_RRTconnect_table_rooms_R2_ab.xml",
    "UR5": "UR5/ur5_table.xml",
    "TX90 mobile base": "TX90_R6_mobileBase/OMPL_RRTConnect_Staubli_R6_mobileBase_two_columns.xml",
    "chess two UR3": "chess/OMPL_RRTconnect_chess_ur3_gripper_2_simple.xml",
    "Tiago": "Tiago_warehouse/tiago_warehouse_counterABC.xml",
}
PLANNERS = ("omplKPIECE", "omplLBKPIECE", "omplFMT", "omplBITstar")
FITTED_RANGE = {"Table_Rooms": 5.0, "TX90 mobile base": 3.0}   # KPIECE's Range fitted to these spaces
HEADING = "## OMPL's box-sampling planners on the reduced space"


def runs(job: tuple[str, str, list[int], float, dict]) -> dict:
    """Solve one problem with one planner and parameters for the given seeds (one loaded problem and world)."""
    from kauthpy.collision.pybullet_world import PybulletWorld
    from kauthpy.errors import PlannerError
    from kauthpy.model.problem import load_problem
    from kauthpy.motion.planner import solve
    from kauthpy.motion.validate import validate_path
    from kauthpy.planning import motion_problem

    label, planner, seeds, limit, params = job
    warnings.simplefilter("ignore")
    problem = load_problem(DEMOS / PROBLEMS[label])
    out = {"label": label, "planner": planner, "params": params, "runs": [], "refused": None, "backend": None}
    with PybulletWorld(problem) as world:
        mp = motion_problem(problem, world)
        for seed in seeds:
            try:
                r = solve(mp, planner, {"_Max Planning Time": limit, **params}, seed=seed)
            except PlannerError as exc:
                msg = str(exc)
                out["refused"] = ("its informed sampler takes one RealVector or SE3 space, this one has several parts"
                                  if "PathLengthDirectInfSampler" in msg else msg[:120])
                break
            valid = bool(r.solved) and not validate_path(mp, r.path, r.edge_resolution)
            out["backend"] = r.backend
            out["runs"].append({"seed": seed, "solved": valid, "time": float(r.solve_time),
                                "length": float(r.length) if valid else None, "checks": int(r.collision_checks)})
    print(f"{label} {planner}: " + (out["refused"] or f"{sum(x['solved'] for x in out['runs'])}/{len(seeds)}"),
          flush=True)
    return out


def _median(values) -> str:
    values = [v for v in values if v is not None]
    return f"{statistics.median(values):.3g}" if values else "—"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seeds", type=int, default=10, help="seeds 0..N-1 (default 10)")
    ap.add_argument("--time", type=float, default=5.0, help="time limit per run in seconds (default 5)")
    ap.add_argument("--bit-time", type=float, default=1.0, help="BIT*'s time limit per run (default 1)")
    ap.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    ap.add_argument("--no-docs", action="store_true", help="print only; leave docs/benchmarks.md alone")
    args = ap.parse_args(argv)
    if corpus_missing():
        return 2
    seeds = list(range(args.seeds))
    jobs = [(label, planner, seeds, args.bit_time if planner == "omplBITstar" else args.time, {})
            for label in PROBLEMS for planner in PLANNERS]
    jobs += [(label, "omplKPIECE", seeds, args.time, {"Range": r}) for label, r in FITTED_RANGE.items()]
    with multiprocessing.get_context("spawn").Pool(args.workers) as pool:
        results = pool.map(runs, jobs, chunksize=1)
    lines = [
        HEADING, "",
        f"Machine: {machine()}. Command: `{command_line('box_planners.py', argv)}` ({args.workers} worker processes "
        f"side by side, so the times are a loaded machine's). Seeds 0..{args.seeds - 1}; Kautham's default "
        f"parameters for each planner (the files name other planners); {args.time:g} s per run, BIT* "
        f"{args.bit_time:g} s (it improves its path until the limit, so its time is the limit); kauthpy's "
        "default edge resolution. Solved: exact and passed the independent re-validation. Before this "
        "backend the four were refused on every problem here but the UR5 (their control image is smaller "
        "than the SE3 x R^n box OMPL samples).", "",
        "| problem | planner | backend | solved | solve time median [s] | simplified length median | checks median |",
        "|---|---|---|---|---|---|---|",
    ]
    for res in results:
        if res["refused"]:
            lines.append(f"| {res['label']} | {res['planner']} | — | refused: {res['refused']} | | | |")
            continue
        rs = res["runs"]
        ok = [r for r in rs if r["solved"]]
        name = res["planner"] + "".join(f" {k} {v:g}" for k, v in res["params"].items())
        lines.append(f"| {res['label']} | {name} | {res['backend']} | {len(ok)}/{len(rs)} | "
                     f"{_median(r['time'] for r in ok)} | {_median(r['length'] for r in ok)} | "
                     f"{_median(r['checks'] for r in rs)} |")
    lines += ["", "KPIECE1 keeps Kautham's default Range 0.05 (it has no automatic range), short for the TX90's "
              "and Table_Rooms' spaces: the rows with a Range are the same runs with one fitted to the space "
              "(`--param Range=...`). BIT* is refused where the reduced space has several parts (two robots, a "
              "base and an arm): OMPL's informed sampler takes one RealVector or SE3 space. The UR5 rows are "
              "not the file's planner (omplRRT: one tree 15 of 20, with kauthpy's restarts 20 of 20, see above)."]
    return publish(HEADING, "\n".join(lines), args.no_docs)


if __name__ == "__main__":
    sys.exit(main())
