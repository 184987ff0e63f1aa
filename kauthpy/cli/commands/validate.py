"""Replay a task file (kauthpy's or Kautham's) and check every Conf and every edge collision-free.

The problem comes from --problem, or from --tampconfig (which also gives the initial object poses and
the control files whose layouts the Conf widths are matched against). A <Transfer> attaches its object
at its first Conf and detaches it at its last, as Kautham's GUI does, so the held object is checked
too. Exit 0 only when every block, every edge, every junction between blocks and every attachment is
valid; 1 when something collides or leaves its bounds; 2 on bad input, including a task file that
does not fit its problem (an object, robot or link the problem lacks, Conf rows of no layout of its
robots). A task file without a Conf is valid with a warning (a plan of no steps writes one). Edges
are checked at the resolution the problem's own planner would use; for a path `plan --planner NAME`
made, give the same --planner NAME (its resolution may be coarser than the problem's planner's).
"""

from __future__ import annotations

import sys

from ...errors import KauthpyError, NoSolutionError
from ..options import add_json, add_models, print_json


class InvalidTaskError(NoSolutionError):
    """The task file replays into a collision, out of bounds, or cannot attach an object (exit 1)."""


def add_arguments(p) -> None:
    p.add_argument("taskfile", help="task file (<Task>) to replay")
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--problem", metavar="PROBLEM.xml", help="the Kautham problem the task file belongs to")
    g.add_argument("--tampconfig", metavar="CFG.xml", help="the tampconfig that produced it (names the problem)")
    p.add_argument("--resolution", choices=("default", "kautham"), default="default",
                   help="edge resolution: kauthpy's default (finer) or Kautham's own rule")
    p.add_argument("--planner", metavar="NAME",
                   help="check edges at this planner's resolution, as `kauthpy plan --planner NAME` planned them "
                        "(default: the problem's planner)")
    add_models(p)
    add_json(p)


def run(args) -> int:
    from ...tamp.replay import replay_file

    if args.planner is not None:
        from ...motion.registry import get_planner

        get_planner(args.planner)           # an unknown name is refused before any work
    report = replay_file(args.taskfile, problem=args.problem, tampconfig=args.tampconfig,
                         models=tuple(args.models), resolution=args.resolution, planner=args.planner)
    misfit = None
    if report.mismatched:                       # bad input: one line, the file and the block's line
        first = report.mismatched[0]
        misfit = KauthpyError(first.message if first.block is None else str(first), file=str(args.taskfile),
                              line=first.line)
    if args.json:
        print_json(args, report.to_dict())
    elif misfit is None:
        for b in report.blocks:
            held = f" {', '.join(b.objects)}" if b.objects else ""
            status = "ok" if b.errors == 0 else f"{b.errors} failed"
            print(f"block {b.index + 1:3d}  {b.kind + held:<28s} {b.confs:5d} Confs  {b.samples:6d} checked  {status}")
        for w in report.warnings:
            print(f"warning: {w}")
        for e in report.errors:
            print(f"  {e}")
        print(report.summary())
    sys.stdout.flush()
    if misfit is not None:
        raise misfit
    if not report.ok:
        n = len(report.errors)
        raise InvalidTaskError(f"{args.taskfile}: the path is not valid ({n} error(s)"
                               + (", listed above)" if not args.json else ")"))
    return 0
