"""End-to-end time of the TAMP bartender: `kauthpy solve`, one process per seed, split into its parts.

    python benchmarks/tamp_bartender.py [--config tampconfigs/bartender.xml] [--seeds 10] [--first 1]
                                        [--planner NAME] [--no-docs] [--validate]
                                        [--variant "_Simplify Solution=0" ...] [--success 20]
                                        [--extra tampconfigs/bartender_two_drinks.xml --extra-seeds 5]

Each seed runs `kauthpy solve CONFIG -o TMP --seed S --json -q` in a fresh process (so the time
includes starting Python and importing kauthpy, as a user sees it); the wall time is the end-to-end
time, and the JSON gives its split: task planning (every task-planner call), motion planning (every
motion query), validation (the final re-validation of every block) and the rest (reading the files,
building the collision worlds, inverse kinematics, plugin bookkeeping, process start). With
--validate each written task file is also checked by a separate `kauthpy validate`. Each --variant
runs the same seeds again with that motion-planner parameter override (`kauthpy solve --param`) and
adds its own table. --success N counts the seeds first..first+N-1 that deliver (solved, and accepted
by `kauthpy validate` with --validate), reusing the timed runs (a seed repeats exactly). --extra runs
another tampconfig over --extra-seeds seeds and adds its table. Prints Markdown with the machine and
the command, and writes the section "## TAMP: bartender" of docs/benchmarks.md (only that section).
"""

from __future__ import annotations

import argparse
import json
import os
import shlex
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from docsection import machine, write_section  # noqa: E402  (sibling module)

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs" / "benchmarks.md"
HEADING = "## TAMP: bartender"
TARGET_TOTAL, TARGET_TASK = 10.0, 1.0




def kauthpy(*args: str) -> list[str]:
    return [sys.executable, "-m", "kauthpy.cli.main", *args]


def run_seed(config: Path, seed: int, planner: str | None, validate: bool, workdir: Path,
             params: list[str] = ()) -> dict:
    """One `kauthpy solve` process: its wall time, exit code and the timings of its JSON."""
    out = workdir / f"taskfile_seed{seed}.xml"
    cmd = kauthpy("solve", str(config), "-o", str(out), "--seed", str(seed), "--json", "-q", "--force")
    if planner:
        cmd += ["--planner", planner]
    for kv in params:
        cmd += ["--param", kv]
    t0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
    wall = time.perf_counter() - t0
    row = {"seed": seed, "code": p.returncode, "wall": wall, "solved": False, "valid": None}
    try:
        d = json.loads(p.stdout)
    except json.JSONDecodeError:
        row["error"] = (p.stderr.strip().splitlines() or ["no output"])[-1]
        return row
    t = d.get("timings", {})
    row.update(solved=bool(d.get("solved")), task=t.get("task_planning", 0.0), motion=t.get("motion_planning", 0.0),
               validation=t.get("validation", 0.0), inside=t.get("total", 0.0), steps=len(d.get("plan", [])),
               plans=len(d.get("task_plans", [])), infeasible=len(d.get("infeasible", [])),
               error=(p.stderr.strip().splitlines() or [""])[-1] if p.returncode else "")
    if validate and row["solved"]:
        v = subprocess.run(kauthpy("validate", str(out), "--tampconfig", str(config)), capture_output=True,
                           text=True, cwd=ROOT)
        row["valid"] = v.returncode == 0
    return row


def median(rows: list[dict], key: str) -> float:
    vals = [r[key] for r in rows if key in r]
    return statistics.median(vals) if vals else float("nan")


def table(rows: list[dict]) -> list[str]:
    lines = ["| seed | solved | end-to-end [s] | task planning [s] | motion planning [s] | validation [s] | "
             "other [s] | steps | task plans |", "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if "task" not in r:
            lines.append(f"| {r['seed']} | no ({r.get('error', '')}) | {r['wall']:.2f} | | | | | | |")
            continue
        other = r["wall"] - r["task"] - r["motion"] - r["validation"]
        ok = "yes" if r["solved"] else "no"
        if r.get("valid") is False:
            ok += " (validate: REJECTED)"
        lines.append(f"| {r['seed']} | {ok} | {r['wall']:.2f} | {r['task']:.2f} | {r['motion']:.2f} | "
                     f"{r['validation']:.2f} | {other:.2f} | {r['steps']} | {r['plans']} |")
    return lines


def delivered(r: dict) -> bool:
    """Solved, and not rejected by `kauthpy validate`."""
    return bool(r["solved"]) and r.get("valid") is not False


def success(rows: list[dict], label: str) -> list[str]:
    """How many seeds delivered, the failures named."""
    ok = [r for r in rows if delivered(r)]
    bad = [r for r in rows if not delivered(r)]
    times = ", ".join(f"{r['seed']}: {r['wall']:.1f}" for r in rows)
    line = (f"{label}: {len(ok)} of {len(rows)} seeds (seeds {rows[0]['seed']}–{rows[-1]['seed']}) delivered a "
            f"task file" + (" that `kauthpy validate` accepted" if any(r.get("valid") is not None for r in rows)
                            else "") + " (target: 19 of 20).")
    if bad:
        line += " Not delivered: " + "; ".join(f"seed {r['seed']} ({r.get('error') or 'validate rejected'})"
                                              for r in bad) + "."
    return [line, "", f"End-to-end time per seed [s]: {times}.", ""]


def summary(rows: list[dict], label: str, targets: bool = True) -> list[str]:
    """The verdict and the medians of one series, then its table."""
    solved = [r for r in rows if r["solved"]]
    med = {k: median(solved, k) for k in ("wall", "task", "motion", "validation")}
    other = med["wall"] - med["task"] - med["motion"] - med["validation"]
    valid = [r for r in rows if r.get("valid") is not None]
    lines = [f"{label}: solved {len(solved)} of {len(rows)} seeds"
             + (f"; `kauthpy validate` accepted {sum(1 for r in valid if r['valid'])} of {len(valid)} written "
                "task files" if valid else "") + ".", "",
             f"Median over the solved seeds: **{med['wall']:.2f} s** end to end; task planning "
             f"{med['task']:.2f} s, motion planning {med['motion']:.2f} s, validation {med['validation']:.2f} s, "
             f"other {other:.2f} s (medians of each part, so they need not add up)."
             + (f" Targets: end to end under {TARGET_TOTAL:g} s ({'met' if med['wall'] < TARGET_TOTAL else 'NOT met'}), "
                f"task planning under {TARGET_TASK:g} s ({'met' if med['task'] < TARGET_TASK else 'NOT met'})."
                if targets else ""), ""]
    return lines + table(rows) + [""]


def rel(path: Path) -> Path:
    return path.relative_to(ROOT) if path.is_relative_to(ROOT) else path


def section(series: list[tuple[list[str], list[dict]]], command: str, config: Path, heading: str = HEADING,
            runs: list[dict] | None = None, extra: tuple[Path, list[dict]] | None = None) -> str:
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    name = rel(config)
    lines = [heading, "",
             f"Measured by `{command}` on {machine()} (load average before the run {load:.2f}; the machine "
             "is shared).", "",
             f"`kauthpy solve {name}` in a fresh process per seed: the end-to-end time is the process's wall "
             "time (Python start and imports included); the split comes from `--json` (task planning: every "
             "task-planner call; motion planning: every motion query, the planner's path simplification and "
             "its re-validation included; validation: the final re-validation of every block; other: the "
             "rest, i.e. the process start and imports, reading the files, building the collision worlds, "
             "inverse kinematics and bookkeeping).", ""]
    for params, rows in series:
        if params:
            label = "With " + " ".join(f'`--param "{kv}"`' for kv in params)
            lines += [f"### {label}", ""]
        else:
            label = "As configured (the problem file's planner parameters)"
        lines += summary(rows, label)
        if not params and runs:
            lines += success(runs, "Success")
    if extra is not None:
        lines += [f"### `{rel(extra[0])}`", ""] + summary(extra[1], "As configured", targets=False)
    return "\n".join(lines).rstrip("\n") + "\n"


def run_series(config: Path, seeds: range, args, tmp: Path, params: list[str], label: str) -> list[dict]:
    rows = []
    for seed in seeds:
        r = run_seed(config, seed, args.planner, args.validate, tmp, params)
        rows.append(r)
        print(f"{label}: seed {seed}: {'solved' if r['solved'] else 'NOT solved'} in {r['wall']:.2f} s"
              + (f" ({r.get('error')})" if r.get("error") else ""), flush=True)
    return rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default=str(ROOT / "tampconfigs" / "bartender.xml"))
    ap.add_argument("--seeds", type=int, default=10, help="how many seeds (default 10)")
    ap.add_argument("--first", type=int, default=1, help="the first seed (default 1)")
    ap.add_argument("--planner", default=None, help="task planner (default: kauthpy's choice)")
    ap.add_argument("--validate", action="store_true", help="also run kauthpy validate on every task file")
    ap.add_argument("--param", action="append", default=[], metavar="KEY=VALUE",
                    help="motion-planner parameter override passed to kauthpy solve (repeatable)")
    ap.add_argument("--variant", action="append", default=[], metavar="KEY=VALUE",
                    help="also run the seeds with this override and add a table (repeatable)")
    ap.add_argument("--success", type=int, default=0, metavar="N",
                    help="also count the seeds first..first+N-1 that deliver (the timed runs are reused)")
    ap.add_argument("--extra", default=None, metavar="CONFIG", help="also time another tampconfig")
    ap.add_argument("--extra-seeds", type=int, default=5, help="seeds of --extra (default 5)")
    ap.add_argument("--heading", default=HEADING, help=f"the docs section to write (default {HEADING!r})")
    ap.add_argument("--no-docs", action="store_true", help="do not write docs/benchmarks.md")
    args = ap.parse_args(argv)
    config = Path(args.config).resolve()
    if not config.is_file():
        print(f"error: {config} not found", file=sys.stderr)
        return 2
    command = "python benchmarks/tamp_bartender.py " + " ".join(shlex.quote(a) for a in (argv or sys.argv[1:]))
    extra_cfg = Path(args.extra).resolve() if args.extra else None
    if extra_cfg is not None and not extra_cfg.is_file():
        print(f"error: {extra_cfg} not found", file=sys.stderr)
        return 2
    series, runs, extra = [], None, None
    with tempfile.TemporaryDirectory() as tmp:
        for params in [list(args.param)] + [list(args.param) + [v] for v in args.variant]:
            rows = run_series(config, range(args.first, args.first + args.seeds), args, Path(tmp), params,
                              " ".join(params) or "as configured")
            series.append((params, rows))
            if not runs and args.success:
                more = range(args.first + args.seeds, args.first + args.success)
                runs = (rows + run_series(config, more, args, Path(tmp), params, "success"))[:args.success]
        if extra_cfg is not None:
            extra = (extra_cfg, run_series(extra_cfg, range(args.first, args.first + args.extra_seeds), args,
                                           Path(tmp), list(args.param), extra_cfg.name))
    text = section(series, command.strip(), config, args.heading, runs, extra)
    print()
    print(text)
    if not args.no_docs:
        write_section(args.heading, text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
