"""Motion planning solve time against Kautham's own C++ on its demo problems.

    python benchmarks/motion_solve.py [--runs N] [--per-run-process] [--extra [--extra-runs M]]
                                      [--baseline TREE] [--only TEXT] [--resolution R] [--no-docs]

For each benchmark problem (the four of docs/kautham-baseline.md, plus LazyRRT on the s-passage,
which Kautham fails 20/20) and each edge resolution ("kautham": Kautham's own 1 % rule; "default":
kauthpy's finer one), N seeded runs (seeds 0..N-1) of kauthpy.motion.planner.solve with the file's
planner, parameters and `_Max Planning Time`.  By default every (problem, resolution) pair runs in a
fresh worker process of its own, seeding every run afresh as solve() does; --per-run-process starts
one process per run instead (as Kautham was measured).  The time is MotionResult.solve_time, the
planner's own solve call (no loading, no simplification), as Kautham's figures are OMPL's
SimpleSetup::solve time.  --extra adds the corpus problems that used to miss their own time limit.
--baseline TREE (an older source tree, e.g. `git archive cfec917 | tar -x -C TREE`) runs that code
on the same seeds, right after this one's runs of each problem, and adds a before/now table with the share
of bit-identical paths.

Prints a Markdown table (solved count, median / min / max solve time, Kautham's median and the
ratio, collision checks and µs per check) with the machine and the command, and writes the section
"## Motion planning: solve time vs Kautham" of docs/benchmarks.md (only that section).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TREE_ENV = "MOTION_SOLVE_TREE"    # a --baseline worker imports kauthpy from this tree instead
sys.path.insert(0, os.environ.get(TREE_ENV) or str(ROOT))
sys.path.insert(1, str(Path(__file__).resolve().parent))

from docsection import DEMOS, corpus_missing, machine, write_section  # noqa: E402

HEADING = "## Motion planning: solve time vs Kautham"
RESOLUTIONS = ("kautham", "default")

# problem file -> (label, Kautham's median solve time [s] or None, Kautham's solved count text)
BENCHMARKS = {
    "Cube-sPassage_R2/OMPL_RRTconnect_bigcube-s-passage_R2_0.05.xml": ("s-passage RRTConnect 0.05", 0.0313, "20/20"),
    "UR5/ur5_table.xml": ("UR5 table RRT", 0.0747, "16/20"),
    "TX90_R6_mobileBase/OMPL_RRTConnect_Staubli_R6_mobileBase_two_columns.xml": ("TX90 mobile base RRTConnect", 0.2690, "20/20"),
    "chess/OMPL_RRTconnect_chess_ur3_gripper_2_simple.xml": ("chess two UR3 RRTConnect", 0.0162, "20/20"),
    "Cube-sPassage_R2/OMPL_LazyRRT_bigcube-s-passage_R2.xml": ("s-passage LazyRRT", None, "0/20"),
}
# corpus problems that missed their own _Max Planning Time before (Kautham's one-solve figure)
EXTRA = {
    "Cube-sPassage_R2/OMPL_RRTconnect_bigcube-s-passage_R2_0.10.xml": ("s-passage RRTConnect 0.10", 0.0667, "20/20"),
    "Cube-sPassage_R2/OMPL_RRTStar_bigcube-s-passage_R2.xml": ("s-passage RRT* (anytime, 1 s)", 1.0055, "20/20"),
    "Ele_hole_SE3/OMPL_RRTConnect_ele_hole_SE3.xml": ("Ele_hole SE3 RRTConnect", 0.129, "1 run"),
    "Ele_hole_SE3/OMPL_RRT_ele_hole_SE3.xml": ("Ele_hole SE3 RRT", 0.380, "1 run"),
    "TX90_R6_mobileBase/OMPL_PRM_Staubli_R6_mobileBase_two_columns.xml": ("TX90 mobile base PRM", 0.9640, "19/20"),
}


NOTES = [
    "The UR5's omplRRT runs with kauthpy's restarts (kauthpy/motion/restarts.py: new trees beside "
    "one that has not reached the goal, on a schedule of iterations; the time is the whole run's, "
    "all its trees). One tree, as Kautham grows it (`kauthpy plan --no-restarts`), solves 15 of "
    "these 20 seeds, Kautham's 16 (docs/benchmarks.md, \"UR5 RRT: the seeds that miss\").",
    "Backends (the `backend` column, MotionResult.backend): `ompl-reduced` is OMPL's C++ RRT / "
    "RRTConnect on the exact reduced space of an axis-separable affine control map "
    "(kauthpy/motion/native.py: one RealVector leaf per R3 / R^n part of the full space, each control "
    "scaled so that distances, Range steps and interpolation equal the full space's; uniform sampling "
    "of its box is Kautham's control-set sampler), with states and edges still decided by kauthpy's "
    "MotionChecker on full conf rows through a Python MotionValidator; `kauthpy` is the Python port "
    "(problems whose map is not separable, e.g. Ele_hole's rotating base, and planners without a C++ "
    "counterpart in the wheel, e.g. LazyRRT). Validated: solved runs whose final path passed "
    "kauthpy.motion.validate at the planner's resolution.",
    "Where the time goes: a collision check is one call into the compiled checker (forward "
    "kinematics, bounding volumes and GJK on the exact pieces, kauthpy/collision/csrc/: about "
    "1-2 µs a row along the UR5's edges, 4 µs on random UR5 rows, 13 µs on the TX90's; pybullet "
    "decides the few rows within 1e-4 m of touching), plus the motion checker's Python per edge "
    "(interpolating the edge's rows, bounds) and OMPL's C++ with nanobind's calls into Python "
    "(10-20 µs an iteration): at kauthpy's finer default resolution most of a solve is the edges' "
    "interior rows. Before the compiled checker, a check was pybullet's detection pass, its contact "
    "list and fresh `getClosestPoints` queries: 30-70 µs for the UR5, 80-110 µs for the TX90.",
]


# ----------------------------------------------------------------------------------------------
# worker: solve one problem for some seeds, print one JSON line per run


def worker(problem_file: str, resolution: str) -> None:
    """Load the problem once, then solve it for every seed read from standard input."""
    import warnings

    from kauthpy.collision.pybullet_world import PybulletWorld
    from kauthpy.model.problem import load_problem
    from kauthpy.motion.planner import solve
    from kauthpy.planning import motion_problem, planner_params
    try:
        from kauthpy.motion.validate import validate_path
    except ImportError:                       # a baseline tree without it
        validate_path = None

    import kauthpy

    warnings.simplefilter("ignore")
    prob = load_problem(DEMOS / problem_file)
    world = PybulletWorld(prob)
    mp = motion_problem(prob, world)
    name = prob.planner.name
    params = planner_params(prob)
    print("ready " + str(Path(kauthpy.__file__).resolve().parents[1]), flush=True)
    for line in sys.stdin:
        seed = int(line)
        r = solve(mp, name, params, seed=seed, resolution=resolution)
        raw = r.raw_path if r.solved and r.raw_path is not None else None
        # the independent re-validation planning.plan runs (outside the timed solve)
        valid = (not validate_path(mp, r.path, r.edge_resolution)) if r.solved and validate_path else None
        print(json.dumps({"seed": seed, "status": r.status.name, "solved": bool(r.solved),
                          "backend": getattr(r, "backend", ""), "validated": valid,
                          "solve_time": r.solve_time, "checks": r.collision_checks, "states": r.num_states,
                          "limit": float(r.params["_Max Planning Time"]),
                          "digest": hashlib.sha1(raw.tobytes()).hexdigest()[:12] if raw is not None else None}),
              flush=True)
    world.close()


class Worker:
    """A worker process (this file with --worker) for one problem and resolution; code from `tree`."""

    def __init__(self, problem_file: str, resolution: str, tree: Path | None = None):
        env = dict(os.environ)
        env.pop(TREE_ENV, None)
        if tree is not None:      # an older kauthpy tree, imported before the installed one
            env[TREE_ENV] = str(Path(tree).resolve())
            env["PYTHONPATH"] = str(Path(tree).resolve()) + os.pathsep + env.get("PYTHONPATH", "")
        self.proc = subprocess.Popen([sys.executable, str(Path(__file__).resolve()), "--worker", problem_file,
                                      resolution], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     stderr=subprocess.DEVNULL, text=True, env=env,
                                     cwd=str(tree) if tree is not None else str(ROOT))
        hello = self.proc.stdout.readline().split()
        want = Path(tree).resolve() if tree is not None else ROOT
        if len(hello) != 2 or hello[0] != "ready" or Path(hello[1]) != want:
            raise RuntimeError(f"worker failed to load {problem_file} from {want}: {hello}")

    def solve(self, seed: int) -> dict:
        self.proc.stdin.write(f"{seed}\n")
        self.proc.stdin.flush()
        line = self.proc.stdout.readline()
        if not line:
            raise RuntimeError("worker died")
        return json.loads(line)

    def close(self) -> None:
        self.proc.stdin.close()
        self.proc.wait(timeout=60)


def run_problem(problem_file: str, resolution: str, seeds: list[int], per_run_process: bool,
                baseline: Path | None) -> tuple[list[dict], list[dict]]:
    """(kauthpy runs, baseline runs); with a baseline, its runs follow this tree's, back to back.

    Measured: alternating the two trees run by run slowed both (each run found the caches full of
    the other's data: the UR5's default-resolution median 0.079 s alternating, 0.063 s alone), so each
    tree runs its seeds in a block, in a worker of its own, as a user runs one tree."""
    trees = [None] + ([baseline] if baseline else [])
    out: dict = {None: [], baseline: []}
    for t in trees:
        worker = None if per_run_process else Worker(problem_file, resolution, t)
        try:
            for seed in seeds:
                if per_run_process:
                    w = Worker(problem_file, resolution, t)
                    out[t].append(w.solve(seed))
                    w.close()
                else:
                    out[t].append(worker.solve(seed))
        finally:
            if worker is not None:
                worker.close()
    return out[None], out[baseline] if baseline else []


# ----------------------------------------------------------------------------------------------
# driver


def summarize(rows: list[dict], kautham: float | None) -> dict:
    times = [r["solve_time"] for r in rows]
    solved = [r for r in rows if r["solved"]]
    checks = sum(r["checks"] for r in rows)
    med = statistics.median(times) if times else float("nan")
    backends = sorted({r.get("backend") or "?" for r in rows})
    return {"runs": len(rows), "solved": len(solved), "median": med, "min": min(times), "max": max(times),
            "backend": ", ".join(backends),
            "validated": sum(1 for r in solved if r.get("validated")),
            "within": sum(1 for r in solved if r["solve_time"] <= r["limit"]),
            "limit": rows[0]["limit"] if rows else float("nan"),
            "ratio": med / kautham if kautham else None,
            "checks_median": statistics.median(r["checks"] for r in rows),
            "us_per_check": 1e6 * sum(times) / checks if checks else float("nan"),
            "states_median": statistics.median(r["states"] for r in rows)}


def identical(rows: list[dict], base: list[dict]) -> str:
    both = [(a, b) for a, b in zip(rows, base) if a["solved"] and b["solved"]]
    return f"{sum(a['digest'] == b['digest'] for a, b in both)}/{len(both)}"


def table(results: dict, problems: dict) -> list[str]:
    lines = ["| problem | resolution | backend | solved (validated) | solve time median / min / max [s] | "
             "Kautham median [s] | ratio | checks (median) | µs / check |",
             "|---|---|---|---|---|---|---|---|---|"]
    for f, (label, kt, ksolved) in problems.items():
        for res in RESOLUTIONS:
            s = results.get((f, res))
            if s is None:
                continue
            kcell = f"{kt:.4f} ({ksolved})" if kt is not None else f"— ({ksolved})"
            ratio = f"{s['ratio']:.1f}×" if s["ratio"] is not None else "—"
            lines.append(f"| {label} (`{f.split('/')[-1]}`) | {res} | {s['backend']} | {s['solved']}/{s['runs']} "
                         f"({s['validated']}) | "
                         f"{s['median']:.3f} / {s['min']:.3f} / {s['max']:.3f} | {kcell} | {ratio} | "
                         f"{s['checks_median']:.0f} | {s['us_per_check']:.0f} |")
    return lines


def baseline_table(results: dict, base: dict, same: dict, problems: dict) -> list[str]:
    lines = ["| problem | resolution | solved before → now | median before → now [s] | speed-up of the median | "
             "µs / check before → now | identical paths |",
             "|---|---|---|---|---|---|---|"]
    for f, (label, _, _) in problems.items():
        for res in RESOLUTIONS:
            s, b = results.get((f, res)), base.get((f, res))
            if s is None or b is None:
                continue
            lines.append(f"| {label} | {res} | {b['solved']}/{b['runs']} → {s['solved']}/{s['runs']} | "
                         f"{b['median']:.3f} → {s['median']:.3f} | {b['median'] / s['median']:.2f}× | "
                         f"{b['us_per_check']:.0f} → {s['us_per_check']:.0f} | {same[(f, res)]} |")
    return lines


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=20, help="seeded runs per problem and resolution (default 20)")
    ap.add_argument("--per-run-process", action="store_true", help="one process per run (slower to set up)")
    ap.add_argument("--extra", action="store_true", help="also the corpus problems that missed their time limit")
    ap.add_argument("--extra-runs", type=int, default=None, help="runs for the --extra problems (default --runs)")
    ap.add_argument("--baseline", type=Path, default=None, metavar="TREE",
                    help="an older kauthpy source tree (e.g. `git archive REV | tar -x -C TREE`): run it on the "
                         "same seeds, right after this one, and add a before/now table")
    ap.add_argument("--only", default=None, help="run only problems whose file name contains this text")
    ap.add_argument("--resolution", choices=RESOLUTIONS, default=None, help="only this resolution")
    ap.add_argument("--no-docs", action="store_true", help="do not write docs/benchmarks.md")
    ap.add_argument("--worker", nargs="+", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.worker:
        worker(args.worker[0], args.worker[1])
        return 0
    if corpus_missing():
        return 2
    problems = dict(BENCHMARKS)
    if args.extra:
        problems.update(EXTRA)
    if args.only:
        problems = {f: v for f, v in problems.items() if args.only in f}
    resolutions = (args.resolution,) if args.resolution else RESOLUTIONS
    load = os.getloadavg()
    t0 = time.time()
    results: dict = {}
    base: dict = {}
    same: dict = {}
    for f in problems:
        n = args.extra_runs if (args.extra_runs and f in EXTRA) else args.runs
        seeds = list(range(n))
        for res in resolutions:
            rows, brows = run_problem(f, res, seeds, args.per_run_process, args.baseline)
            results[(f, res)] = summarize(rows, problems[f][1])
            s = results[(f, res)]
            note = ""
            if brows:
                base[(f, res)] = summarize(brows, problems[f][1])
                same[(f, res)] = identical(rows, brows)
                note = f"; before: median {base[(f, res)]['median']:.3f} s, identical paths {same[(f, res)]}"
            print(f"{f} [{res}]: solved {s['solved']}/{s['runs']}, median {s['median']:.3f} s "
                  f"(min {s['min']:.3f}, max {s['max']:.3f}), {s['us_per_check']:.0f} µs/check{note}", flush=True)
    cmd = "python benchmarks/motion_solve.py" + "".join(f" {a}" for a in (argv if argv is not None else sys.argv[1:]))
    mode = ("one process per run" if args.per_run_process else
            "one worker process per problem and resolution, every run seeded afresh")
    extra = f" ({args.extra_runs} for the extra problems)" if args.extra and args.extra_runs else ""
    lines = [HEADING, "",
             f"Measured by `{cmd}` on {machine()} (load average before the run "
             f"{load[0]:.2f} / {load[1]:.2f} / {load[2]:.2f}; the machine is shared and other work was running: "
             f"compare medians and ratios, not single runs); {args.runs} seeded runs (seeds 0..{args.runs - 1}) per "
             f"problem and resolution{extra}, {mode}; wall time of the whole benchmark {time.time() - t0:.0f} s.",
             "",
             "Solve time is `MotionResult.solve_time`, the planner's own solve call within the file's "
             "`_Max Planning Time` (Kautham's figures are OMPL's `SimpleSetup::solve` time, "
             "docs/kautham-baseline.md in shared/docs). Resolution `kautham` validates edges at Kautham's "
             "1 % of the space's extent, `default` at kauthpy's finer rule. Ratio = kauthpy median / Kautham median. "
             "Checks are the states OMPL's validator would test (an edge's states up to its first invalid one); "
             "µs / check is total solve time over total checks (planner overhead included).",
             ""] + table(results, problems) + ["", *NOTES]
    if base:
        lines += ["", "Before and now on the same seeds, each problem's runs of the two back to back, each "
                      f"tree in a worker of its own (before: the tree `{args.baseline}`). Identical paths: solved runs of both whose raw "
                      f"solution path is bit for bit the same (RRT* and PRM stop on the clock, so their "
                      f"paths depend on the machine's speed).", ""]
        lines += baseline_table(results, base, same, problems)
    section = "\n".join(lines)
    print()
    print(section)
    if not args.no_docs:
        write_section(HEADING, section.rstrip() + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
