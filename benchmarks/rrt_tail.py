"""How long OMPL's RRT takes on the UR5 demo with one tree given far more than the file's 1 s,
and how kauthpy's restarts do within the 1 s.

    python benchmarks/rrt_tail.py [--seeds N] [--limit S] [--workers W] [--no-docs] [--plot PNG]

`UR5/ur5_table.xml` names omplRRT (Range 0.02, Goal Bias 0.05) with `_Max Planning Time` 1 s;
Kautham solves 16 of 20 seeds (docs/kautham-baseline.md) and kauthpy's one tree as many.  This
script solves seeds 0..N-1 with the file's planner and parameters at Kautham's edge resolution,
first with one tree (restarts off, as Kautham) and a time limit of S seconds (default 20) instead
of 1, then with kauthpy's restarts (kauthpy/motion/restarts.py) within the file's 1 s, in W worker
processes (default 2), and records the planner's own solve time and the states its trees hold.  It
shows whether the seeds that miss the 1 s are a matter of speed (they would solve a little later)
or of the search (they stay unsolved for many times the states a solved seed needs), and what new
trees beside the first do about them.  Writes the section "## UR5 RRT: the seeds that miss" of
docs/benchmarks.md and the plot docs/img/ur5_rrt_tail.png (with --no-docs, neither; the plot then
only to --plot PNG).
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

PROBLEM = "UR5/ur5_table.xml"
HEADING = "## UR5 RRT: the seeds that miss"
PLOT = ROOT / "docs" / "img" / "ur5_rrt_tail.png"
FILE_LIMIT = 1.0          # the file's _Max Planning Time


def runs(job: tuple[list[int], float, bool]) -> list[dict]:
    """Solve the given seeds (one loaded problem and world for all of them)."""
    from kauthpy.collision.pybullet_world import PybulletWorld
    from kauthpy.model.problem import load_problem
    from kauthpy.motion.planner import solve
    from kauthpy.planning import motion_problem, planner_params

    seeds, limit, restarts = job
    warnings.simplefilter("ignore")
    problem = load_problem(DEMOS / PROBLEM)
    out = []
    with PybulletWorld(problem) as world:
        mp = motion_problem(problem, world)
        params = planner_params(problem)
        for seed in seeds:
            r = solve(mp, problem.planner.name, params, time_limit=limit, seed=seed, resolution="kautham",
                      restarts=restarts)
            out.append({"seed": seed, "solved": bool(r.solved), "time": float(r.solve_time),
                        "states": int(r.num_states), "checks": int(r.collision_checks),
                        "trees": int(r.stats.get("trees", 1))})
            print(f"seed {seed}{' (restarts)' if restarts else ''}: {'solved' if r.solved else 'not solved'} in "
                  f"{r.solve_time:.3f} s, {r.num_states} states, {r.stats.get('trees', 1)} tree(s)", flush=True)
    return out


def plot(rows: list[dict], limit: float, where: Path, restarted: list[dict]) -> None:
    """Share of seeds solved against the time allowed and against the states grown, one tree and restarts."""
    from matplotlib.figure import Figure
    from matplotlib.ticker import NullFormatter

    fig = Figure(figsize=(9, 3.6))
    n = len(rows)
    solved = sorted(rows, key=lambda r: r["time"])
    for ax, key, label in ((fig.add_subplot(1, 2, 1), "time", "solve time [s]"),
                           (fig.add_subplot(1, 2, 2), "states", "states in the trees")):
        for series, color, name in ((solved, "C0", "one tree"), (restarted, "C1", "restarts, 1 s")):
            xs = sorted(r[key] for r in series if r["solved"])
            ax.step([xs[0]] + xs if xs else [], [0.0] + [(i + 1) / n for i in range(len(xs))] if xs else [],
                    where="post", color=color, label=name)
        ax.set_xscale("log")
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.set_ylim(0, 1)
        ax.set_xlabel(label)
        ax.set_ylabel("share of seeds solved")
        ax.grid(alpha=0.3)
        if key == "time":
            ax.axvline(FILE_LIMIT, color="C3", ls="--", label="the file's 1 s")
            ax.axvline(limit, color="0.5", ls=":", label=f"limit here, {limit:g} s")
            ax.axhline(16 / 20, color="C2", ls="-.", label="Kautham, 16/20 in 1 s")
            ax.legend(loc="lower right", fontsize=8)
        else:
            miss = [r["states"] for r in rows if not r["solved"]]
            if miss:
                ax.axvspan(min(miss), max(miss), color="C3", alpha=0.15,
                           label=f"one tree unsolved after {limit:g} s")
            ax.legend(loc="lower right", fontsize=8)
    fig.suptitle(f"{PROBLEM}: omplRRT, {n} seeds, Kautham's edge resolution")
    fig.tight_layout()
    where.parent.mkdir(parents=True, exist_ok=True)
    tmp = where.with_name(where.name + ".tmp.png")
    fig.savefig(tmp, dpi=110)
    tmp.replace(where)


def main(argv: list[str] | None = None) -> int:
    from kauthpy.motion.restarts import GROWTH, UNIT

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seeds", type=int, default=60, help="seeds 0..N-1 (default 60)")
    ap.add_argument("--limit", type=float, default=20.0, help="time limit per seed in seconds (default 20)")
    ap.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    ap.add_argument("--no-docs", action="store_true",
                    help="print only; leave docs/benchmarks.md and docs/img alone")
    ap.add_argument("--plot", type=Path, default=None, metavar="PNG",
                    help=f"write the plot here (default: {PLOT.relative_to(ROOT)}, none with --no-docs)")
    args = ap.parse_args(argv)
    if corpus_missing(DEMOS / PROBLEM):
        return 2
    def jobs(limit, restarts):
        return [(list(range(k, args.seeds, args.workers)), limit, restarts) for k in range(args.workers)]

    with multiprocessing.get_context("spawn").Pool(args.workers) as pool:
        rows = sorted((r for part in pool.map(runs, jobs(args.limit, False)) for r in part), key=lambda r: r["seed"])
        restarted = sorted((r for part in pool.map(runs, jobs(FILE_LIMIT, True)) for r in part),
                           key=lambda r: r["seed"])
    n = len(rows)
    within = [r for r in rows if r["solved"] and r["time"] <= FILE_LIMIT]
    later = [r for r in rows if r["solved"] and r["time"] > FILE_LIMIT]
    missed = [r for r in rows if not r["solved"]]
    quick = [r["states"] for r in within]
    tenfold = sum(1 for r in later if r["time"] <= 10 * FILE_LIMIT)
    rs_solved = [r for r in restarted if r["solved"]]
    rs_missed = [r["seed"] for r in restarted if not r["solved"]]
    first_half = [r for r in rs_solved if r["seed"] < 20]
    rs_times = sorted(r["time"] for r in rs_solved)
    lines = [
        HEADING, "",
        f"Machine: {machine()}. Command: `{command_line('rrt_tail.py', argv)}` ({args.workers} worker "
        "processes side by side, so the times are a loaded machine's). The file's omplRRT, Range 0.02, "
        f"Goal Bias 0.05, Kautham's edge resolution, seeds 0..{args.seeds - 1}: first one tree (as Kautham "
        f"grows it, `--no-restarts`), each seed allowed {args.limit:g} s instead of the file's 1 s; then "
        "kauthpy's restarts (the default) within the file's 1 s.", "",
        "One tree:", "",
        f"* solved within the file's 1 s: **{len(within)} of {n}** ({len(within) / n:.0%}; Kautham 16 of 20, "
        f"80 %); their trees held {min(quick, default=0):,}-{max(quick, default=0):,} states "
        f"(median {statistics.median(quick) if quick else 0:,.0f})." if n else "* no runs",
        f"* solved after the 1 s, within {args.limit:g} s: {len(later)} "
        + ("(" + ", ".join(f"seed {r['seed']} after {r['time']:.1f} s, {r['states']:,} states" for r in later) + ")"
           if later else ""),
        f"* not solved in {args.limit:g} s: {len(missed)} "
        + ("(" + ", ".join(f"seed {r['seed']}: {r['states']:,} states" for r in missed) + ")" if missed else ""),
        "",
        "A seed's tree either finds the way down past the table's edge within a few thousand states or "
        f"wanders above the table for tens of thousands: allowed {args.limit / FILE_LIMIT:g} times the file's "
        f"second, {len(later)} more of {n} solve. The same RRT ten times faster would solve in 1 s what solves "
        f"here within 10 s: {tenfold} more of {n}. The misses are the search's, not the collision checker's, "
        "so one tree cannot make the UR5 20/20.", "",
        "Restarts (kauthpy/motion/restarts.py: round k starts tree k and runs every tree j <= k to "
        f"{UNIT} x {GROWTH:g}^(k-j) iterations; trees are resumed, the first to the goal wins):", "",
        f"* solved within the file's 1 s: **{len(rs_solved)} of {len(restarted)}** (seeds 0-19: "
        f"{len(first_half)} of {min(20, len(restarted))})"
        + (f"; solve time median {statistics.median(rs_times):.3f} s, max {rs_times[-1]:.3f} s" if rs_times else "")
        + f"; trees per run median {statistics.median(r['trees'] for r in restarted):g}, "
          f"max {max((r['trees'] for r in restarted), default=0)}."
        + (f" Not solved: seed{'s' if len(rs_missed) > 1 else ''} {', '.join(map(str, rs_missed))}."
           if rs_missed else ""),
        "", f"![UR5 RRT solve times and tree sizes](img/{PLOT.name})", ""]
    where = args.plot if args.plot is not None else None if args.no_docs else PLOT
    if where is not None:
        plot(rows, args.limit, where, restarted)
    return publish(HEADING, "\n".join(lines), args.no_docs)


if __name__ == "__main__":
    sys.exit(main())
