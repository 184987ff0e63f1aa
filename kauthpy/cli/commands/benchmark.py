"""Run a Kautham benchmark file: OMPL log, Planner Arena database, plots and an HTML report.

  kauthpy benchmark FILE -o DIR [--seed S] [--jobs N | --scheduler tcp://HOST:PORT]
  kauthpy benchmark report DIR      rebuild the logs, plots and report from DIR's database

Rerunning the same command with the same -o resumes: finished runs are kept.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ...errors import KauthpyError
from ...formats.benchmark_xml import MAX_RUNS
from ..options import add_models, add_restarts, add_seed, check_seconds, integer, number
from ..signals import stopped


def add_arguments(p) -> None:
    p.formatter_class = argparse.RawDescriptionHelpFormatter
    p.add_argument("file", metavar="FILE", help="benchmark file (.xml), or 'report' to rebuild a report")
    p.add_argument("folder", nargs="?", metavar="DIR", help="with 'report': the results folder")
    p.add_argument("-o", "--output", metavar="DIR", help="results folder (database, log, plots, report)")
    add_seed(p, "base seed, a non-negative integer; each run's seed derives from it (default: drawn, stored, "
                "reused on resume)")
    p.add_argument("--jobs", type=integer, default=1, metavar="N", help="runs in parallel processes (default 1)")
    p.add_argument("--scheduler", metavar="tcp://HOST:PORT",
                   help="run on a dask.distributed cluster instead of local processes")
    p.add_argument("--runs", type=integer, default=None, metavar="N",
                   help="override every experiment's runCount")
    p.add_argument("--max-time", type=number, default=None, metavar="SECONDS",
                   help="override every experiment's maxTime")
    p.add_argument("--resolution", choices=("default", "kautham"), default="default",
                   help="edge-validation resolution: kauthpy's default or Kautham's own rule")
    add_restarts(p, "; an omplRRT configuration records 'restarts = 1' or '0'")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    add_models(p)


def _report(args) -> int:
    from ...bench.report import build_report, summary_table

    if not args.folder:
        raise KauthpyError("usage: kauthpy benchmark report DIR")
    given = [name for name, used in (("-o", args.output), ("--seed", args.seed is not None),
                                     ("--jobs", args.jobs != 1), ("--scheduler", args.scheduler),
                                     ("--runs", args.runs is not None), ("--max-time", args.max_time is not None),
                                     ("--resolution", args.resolution != "default"), ("--models", args.models),
                                     ("--no-restarts", not args.restarts))
             if used]
    if given:
        raise KauthpyError(f"{', '.join(given)}: {'not an option' if len(given) == 1 else 'not options'} of "
                           "'benchmark report DIR', which rebuilds the report of DIR from its database, in DIR")
    rep = build_report(Path(args.folder))
    print(summary_table(rep.summaries), end="")
    print(f"report: {rep.html}")
    print(f"plots:  {', '.join(str(p) for p in rep.plots)}")
    print(f"logs:   {', '.join(str(p) for p in rep.logs)}")
    return 0


def _check(args) -> None:
    if args.folder:
        raise KauthpyError(f"unexpected argument {args.folder!r} (to rebuild a report: kauthpy "
                           "benchmark report DIR)")
    if not args.output:
        raise KauthpyError("kauthpy benchmark FILE needs -o DIR (the results folder)")
    if args.jobs < 1:
        raise KauthpyError(f"--jobs must be at least 1, found {args.jobs}")
    if args.scheduler and args.jobs != 1:
        raise KauthpyError("--jobs and --scheduler exclude each other (the cluster decides)")
    if args.runs is not None and not 1 <= args.runs <= MAX_RUNS:
        raise KauthpyError(f"--runs must be from 1 to {MAX_RUNS}, found {args.runs}")
    check_seconds(args.max_time, "--max-time")


def run(args) -> int:
    # 'report DIR' is the subcommand; a benchmark file called 'report' takes no second argument
    if args.file == "report" and (args.folder or not Path("report").is_file()):
        return _report(args)
    _check(args)
    from tqdm import tqdm

    from ...bench.report import build_report, summary_table
    from ...bench.runner import plan_benchmark, run_benchmark

    plan = plan_benchmark(args.file, models=tuple(args.models), resolution=args.resolution,
                          max_time=args.max_time, run_count=args.runs, restarts=args.restarts)
    out = Path(args.output)
    bar = None

    def start(o) -> None:
        nonlocal bar
        where = f"dask {args.scheduler}" if args.scheduler else f"{args.jobs} process" + (
            "es" if args.jobs > 1 else "")
        print(f"{plan.file.name}: {len(plan.experiments)} experiment(s), {o.total} runs, seed {o.seed}, "
              f"{where}; database {o.database}", file=sys.stderr)
        if o.kept:
            print(f"resuming: kept {o.kept} finished run(s), {o.total - o.kept} to run", file=sys.stderr)
        for n in o.notes:
            print(f"warning: {n}", file=sys.stderr)
        if not args.no_progress and sys.stderr.isatty():     # frames in a log file are noise
            bar = tqdm(total=o.total, initial=o.kept, unit="run", file=sys.stderr, dynamic_ncols=True,
                       smoothing=0.1)

    def event(ev) -> None:
        if ev.note:
            (bar.write if bar else lambda m: print(m, file=sys.stderr))(f"warning: {ev.planner}: {ev.note}")
        if bar is not None:
            bar.set_postfix_str(ev.planner[len("geometric_"):], refresh=False)
            bar.update(1)

    try:
        outcome = run_benchmark(plan, out, seed=args.seed, jobs=args.jobs, scheduler=args.scheduler,
                                on_event=event, on_start=start)
    finally:
        if bar is not None:
            bar.close()
    if outcome.interrupted:
        word, code = stopped()
        print(f"{word}: {outcome.kept + outcome.ran} finished run(s) kept in {outcome.database} "
              f"({outcome.ran} new); run the same command again to resume", file=sys.stderr)
        return code
    rep = build_report(out, outcome.database)
    print(summary_table(rep.summaries), end="")
    held = sum(ps.runs for e in rep.summaries for ps in e.planners)
    beyond = held - outcome.kept - outcome.ran
    print(f"stored {outcome.kept + outcome.ran} of {outcome.total} runs "
          f"({outcome.kept} kept, {outcome.ran} new) in {outcome.database}"
          + (f"; it holds {held} in all (the {beyond} beyond the runs asked for now are kept)" if beyond > 0 else ""))
    print(f"log(s): {', '.join(str(p) for p in outcome.logs)}")
    print(f"report: {rep.html}")
    return 0
