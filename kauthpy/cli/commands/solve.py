"""Plan a tampconfig's task and every action's motions, and write the Kautham task file.

Reads the tampconfig and every file it names, plans the PDDL task (the plan is validated against the
domain), refines each step with its action plugin (searched in the --actions folders, then actions/
beside the tampconfig, then the built-ins), backtracks and replans when a step cannot be refined, re-validates every block, and
only then writes the task file (atomically; nothing is written on failure). Exit 0 when solved, 1 when
no refinable plan exists within the budgets, 2 on bad input.
"""

from __future__ import annotations

import contextlib
import logging
import os
import sys
from pathlib import Path

from ...errors import KauthpyError
from ...fileio import regular
from ..options import (add_actions, add_json, add_models, add_restarts, add_seed, check_seconds, integer,
                       not_an_input, number, output_file, parse_params, print_json)


def add_arguments(p) -> None:
    p.add_argument("tampconfig", help="tampconfig file (<Config>)")
    p.add_argument("-o", "--output", help="task file to write (without it: solve and report, write nothing)")
    p.add_argument("--force", action="store_true", help="overwrite an existing output file")
    add_seed(p, "random seed, a non-negative integer (same seed, same task file, with motion planners that stop "
             "at their first solution)")
    p.add_argument("--planner", default=None, metavar="NAME",
                   help="task planner: fast-downward, fast-downward-opt, kauthpy-gbfs, kauthpy-astar, "
                        "kauthpy-bfs, kairos (default: the first installed one that fits the PDDL)")
    add_actions(p)
    p.add_argument("--param", action="append", default=[], metavar="KEY=VALUE",
                   help='motion-planner parameter override for every motion query, e.g. '
                        '--param "_Simplify Solution=1" (repeatable)')
    p.add_argument("--time", type=number, default=None, metavar="SECONDS",
                   help="time limit of each motion query (default: the problem file's _Max Planning Time)")
    p.add_argument("--budget", type=number, default=600.0, metavar="SECONDS",
                   help="time budget of the whole search (default 600)")
    p.add_argument("--replans", type=integer, default=20, metavar="N",
                   help="how many times the task planner may be called again (default 20)")
    p.add_argument("--resolution", choices=("default", "kautham"), default="default",
                   help="edge-validation resolution: kauthpy's default or Kautham's own rule")
    add_restarts(p)
    p.add_argument("--allow-jumps", action="store_true",
                   help="accept a motion that starts away from where the robot is while it holds an object "
                        "(ktmpb does; a replay leaves the object where it stands); by default it fails")
    p.add_argument("-q", "--quiet", action="store_true", help="print only the summary")
    add_models(p)
    add_json(p)


def _inputs(args) -> list[Path]:
    """The files a solve reads, as far as they can be named without loading them: the tampconfig,
    its PDDL files, the Kautham problem with its robot and obstacle files, every control file."""
    from ...formats.problem_xml import parse_problem
    from ...formats.resolve import SearchPath
    from ...formats.tampconfig_xml import parse_tampconfig

    cfg = parse_tampconfig(args.tampconfig)
    f = cfg.files
    files = [Path(args.tampconfig), *(r.path for r in (f.pddl_domain, f.pddl_problem, f.kautham) if r.path)]
    names = [e.cont for e in cfg.entries if e.cont] + [r.control_file for r in cfg.robots]
    files.extend(p for p in map(cfg.resolve_control, names) if p is not None)
    if f.kautham.path is not None and regular(f.kautham.path):
        spec = parse_problem(f.kautham.path)
        search = SearchPath.for_problem(f.kautham.path, tuple(args.models))
        written = [e.file for e in (*spec.robots, *spec.obstacles)] + [
            n for n in (spec.robot_controls, spec.obstacle_controls) if n]
        files.extend(p for p in map(search.find, written) if p is not None)
    return files


def _check_args(args) -> Path | None:
    out = output_file(args.output, args.force, (args.tampconfig,))
    if out is not None and out.exists():        # only then can --force replace an input
        not_an_input(out, _inputs(args), "the tampconfig")
    check_seconds(args.time, "--time")
    check_seconds(args.budget, "--budget")
    if args.replans < 0:
        raise KauthpyError(f"--replans must be 0 or more, found {args.replans}")
    return out


def print_summary(result, out=None) -> None:
    """The per-action table and the time split of a TampResult."""
    out = out if out is not None else sys.stdout
    print(f"plan ({len(result.actions)} steps, seed {result.seed}):", file=out)
    for k, a in enumerate(result.actions, 1):
        segs = ", ".join(f"{kind}{'(' + obj + ')' if obj else ''} {n}" for kind, n, obj in a.segments)
        alt = f" [{a.alternative}]" if a.alternative else ""
        print(f"  {k:2d}. {a.action:<48s} {a.motion_time:6.2f} s  {segs}{alt}  ({Path(a.plugin).name})", file=out)
    if result.infeasible:
        print("infeasible actions:", file=out)
        for i in result.infeasible:
            print(f"  {i}", file=out)
    t = result.timings
    print(f"time: {t.get('total', 0):.2f} s = task planning {t.get('task_planning', 0):.2f} s "
          f"({len(result.plans)} call(s)) + motion planning {t.get('motion_planning', 0):.2f} s + validation "
          f"{t.get('validation', 0):.2f} s + other {t.get('other', 0):.2f} s", file=out)
    if result.validation is not None:
        print(f"validation: {result.validation.summary()}", file=out)
        for w in result.validation.warnings[:5]:
            print(f"  warning: {w}", file=out)


class _StepLine(logging.Handler):
    """An action plugin's ctx.log message, printed under the step being refined."""

    def emit(self, record: logging.LogRecord) -> None:
        try:
            level = "" if record.levelno < logging.WARNING else f"{record.levelname.lower()}: "
            print(f"      {level}{record.getMessage()}", flush=True)
        except Exception as exc:    # a message that does not format, or stdout gone: not the solve's failure
            try:
                print(f"      warning: a plugin's log message could not be printed ({type(exc).__name__}: {exc}; "
                      f"message {record.msg!r}, arguments {record.args!r})", file=sys.stderr)
            except (OSError, ValueError):
                pass


@contextlib.contextmanager
def plugin_messages(show: bool):
    """While solving, print the plugins' ctx.log messages from INFO up (show), else leave logging alone."""
    if not show:
        yield
        return
    logger = logging.getLogger("kauthpy.actions")
    handler, level = _StepLine(logging.INFO), logger.level
    logger.addHandler(handler)
    logger.setLevel(logging.INFO)
    try:
        yield
    finally:
        logger.removeHandler(handler)
        logger.setLevel(level)


def run(args) -> int:
    from ...formats.taskfile_xml import write_taskfile
    from ...tamp.pipeline import solve_tamp

    out = _check_args(args)
    target = None if out is None else Path(os.path.abspath(out))    # fixed now, whatever a plugin does to cwd
    quiet = args.quiet or args.json
    with plugin_messages(not quiet):
        result = solve_tamp(args.tampconfig, planner=args.planner, seed=args.seed,
                            actions_dirs=tuple(args.actions), time_budget=args.budget, replan_budget=args.replans,
                            time_limit=args.time, models=tuple(args.models), resolution=args.resolution,
                            allow_jumps=args.allow_jumps, params=parse_params(args.param), restarts=args.restarts,
                            on_event=(lambda m: None) if quiet else (lambda m: print(m, flush=True)))
    written = None
    if result.solved and out is not None:
        write_taskfile(target, result.task, force=args.force)
        written = str(out)
    if args.json:
        d = result.to_dict()
        d["output"] = written
        print_json(args, d)
    else:
        if not quiet:
            print()
        print_summary(result)
        if written:
            print(f"wrote: {written}")
    sys.stdout.flush()
    result.raise_for_status()           # exit 1 with the infeasible actions when not solved
    return 0
