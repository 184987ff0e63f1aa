"""Measure the benchmark harness: its overhead over the planners' own time, and the --jobs 2 speed-up.

    python benchmarks/bench_harness.py [--runs N] [--no-docs]

Runs real planners (no fake) on our doorway example (short runs: the worst case for overhead)
and, when ../shared is present, on Kautham's s-passage RRTConnect benchmark file. For each:
  * serial (--jobs 1): overhead = wall time of the runs / sum of the planning calls' own wall
    time - 1 (the planning call: kauthpy.planning.plan in the run process, i.e. setup, solve,
    simplification and re-validation); also against the solve + simplification time alone;
  * the same runs with --jobs 2: runs per minute, and its ratio to --jobs 1.
One-time costs (loading the problem in the zygote, creating the database, writing logs) are
reported separately. Writes the section "## Benchmark harness" of docs/benchmarks.md.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from kauthpy.bench.runner import plan_benchmark, run_benchmark  # noqa: E402

from docsection import DOCS, machine, write_section  # noqa: E402  (sibling module)

SHARED = ROOT.parent / "shared"
SPASSAGE = SHARED / "kautham-demos" / "demos" / "OMPL_geo_demos" / "Cube-sPassage_R2"
HEADING = "## Benchmark harness"
DISTURBED = " (†)"


def doorway_file(folder: Path, runs: int) -> Path:
    p = folder / "harness_doorway.xml"
    p.write_text(f"""<Benchmark Name="harness doorway">
  <Problem File="{ROOT / 'problems' / 'bar_doorway.xml'}" PlannerAlias="RRTC">
    <Sweep Parameter="Range" Values="0.1 0.2 0.4"/>
  </Problem>
  <Parameter Name="maxTime" Value="30"/>
  <Parameter Name="runCount" Value="{runs}"/>
</Benchmark>
""")
    return p


def _machine_busy() -> float:
    """CPU seconds the whole machine has been busy (all cores), from /proc/stat."""
    with open("/proc/stat", encoding="ascii") as f:
        v = [int(x) for x in f.readline().split()[1:9]]
    return (sum(v) - v[3] - v[4]) / os.sysconf("SC_CLK_TCK")


def _own_cpu() -> float:
    t = os.times()                  # children: the zygote and, through it, every run process
    return t.user + t.system + t.children_user + t.children_system


def _mark() -> tuple[float, float, float]:
    return _machine_busy(), _own_cpu(), time.monotonic()


def _others_since(mark: tuple[float, float, float]) -> float:
    """Share of the machine's CPU that other processes used since `mark`."""
    b0, o0, t0 = mark
    seconds = max(time.monotonic() - t0, 1e-9)
    return max(0.0, (_machine_busy() - b0 - (_own_cpu() - o0)) / (seconds * (os.cpu_count() or 1)))


def foreign_share(seconds: float = 1.0) -> float:
    """Share of the machine's CPU that other processes use, sampled over `seconds`."""
    mark = _mark()
    time.sleep(seconds)
    return _others_since(mark)


def wait_quiet(limit: float, threshold: float = 0.15) -> float:
    """Wait (up to `limit` s) until other processes use less than `threshold` of the machine."""
    deadline = time.monotonic() + limit
    share = foreign_share()
    while share > threshold and time.monotonic() < deadline:
        time.sleep(4.0)
        share = foreign_share()
    return share


def measure(name: str, plan, folder: Path, repeat: int = 1, quiet: float = 0.0) -> dict:
    """Serial and --jobs 2 runs of a plan; of `repeat` tries each, the one others disturbed least."""
    row = {"name": name, "runs": plan.total_runs()}
    for jobs in (1, 2):
        best = None
        for k in range(repeat):
            if quiet:
                wait_quiet(quiet)
            mark = _mark()
            out = run_benchmark(plan, folder / f"{name}-j{jobs}-{k}", seed=1, jobs=jobs)
            total, others = time.monotonic() - mark[2], _others_since(mark)
            m = {"wall": out.wall_time, "total": total, "call": out.call_time, "others": others,
                 "planner": out.planner_time, "ran": out.ran, "per_min": 60.0 * out.ran / out.wall_time}
            if best is None or (m["others"], m["wall"]) < (best["others"], best["wall"]):
                best = m
        row[jobs] = best
    s = row[1]
    row["overhead_call"] = s["wall"] / s["call"] - 1.0
    row["overhead_planner"] = s["wall"] / s["planner"] - 1.0
    row["one_time"] = s["total"] - s["wall"]
    row["speedup"] = row[2]["per_min"] / row[1]["per_min"]
    return row


def section(rows: list[dict], command: str, load: tuple[float, float, float]) -> str:
    lines = [HEADING, "",
             f"Measured by `{command}` on {machine()}. The machine is shared with other sessions; "
             "the last column is the share of its CPU that other processes took during the "
             "measurement (of several tries, the least disturbed one is kept; load average at the "
             f"start {load[0]:.2f}).", "",
             "Overhead is the runs' wall time over the sum of the planning calls' own wall time "
             "(`kauthpy.planning.plan` in the run process: setup, solve, simplification, "
             "re-validation), serial. The harness's share is the fork of a run process from the "
             "loaded zygote, the result's trip back and one SQLite commit per run. One-time costs "
             "(zygote start and problem load, database creation, logs) are listed apart.", "",
             "| benchmark | runs | serial wall [s] | Σ planning calls [s] | overhead vs calls | "
             "overhead vs solve+simplify | one-time [s] | runs/min --jobs 1 | runs/min --jobs 2 | "
             "speed-up | others' CPU (j1 / j2) |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['name']} | {r['runs']} | {r[1]['wall']:.2f} | {r[1]['call']:.2f} | "
                     f"{100 * r['overhead_call']:+.1f}% | {100 * r['overhead_planner']:+.1f}% | "
                     f"{r['one_time']:.2f} | {r[1]['per_min']:.1f} | {r[2]['per_min']:.1f} | "
                     f"{r['speedup']:.2f}x{DISTURBED if max(r[1]['others'], r[2]['others']) > 0.15 else ''} | "
                     f"{100 * r[1]['others']:.0f}% / {100 * r[2]['others']:.0f}% |")
    if any(max(r[1]["others"], r[2]["others"]) > 0.15 for r in rows):
        lines += ["", f"{DISTURBED.strip()} other processes took more than 15% of the machine during one of "
                  "the two measurements, so this speed-up is not the harness's own: too high when the "
                  "`--jobs 1` run was the disturbed one, too low otherwise. Rerun with `--quiet-wait 600` "
                  "on a quieter machine."]
    lines.append("")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=8, help="runs per configuration (default 8)")
    ap.add_argument("--repeat", type=int, default=1, help="tries of each measurement; the best is kept")
    ap.add_argument("--quiet-wait", type=float, default=0.0, metavar="S",
                    help="before each try, wait up to S seconds for other processes to go quiet")
    ap.add_argument("--no-docs", action="store_true", help="print only; leave docs/benchmarks.md alone")
    args = ap.parse_args(argv)
    rows = []
    load = os.getloadavg()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        rows.append(measure("doorway RRTConnect x 3 Range", plan_benchmark(doorway_file(folder, args.runs)),
                            folder, args.repeat, args.quiet_wait))
        if SPASSAGE.is_dir():
            plan = plan_benchmark(SPASSAGE / "benchmarking_RRTconnect.xml", max_time=60,
                                  run_count=max(2, args.runs // 2))
            rows.append(measure("s-passage benchmarking_RRTconnect.xml", plan, folder, args.repeat, args.quiet_wait))
    command = "python benchmarks/bench_harness.py" + (f" --runs {args.runs}" if args.runs != 8 else "") + (
        f" --repeat {args.repeat}" if args.repeat != 1 else "") + (
        f" --quiet-wait {args.quiet_wait:g}" if args.quiet_wait else "")
    text = section(rows, command, load)
    print(text)
    if not args.no_docs:
        write_section(HEADING, text)
        print(f"wrote the '{HEADING}' section of {DOCS}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
