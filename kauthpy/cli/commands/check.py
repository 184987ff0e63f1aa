"""Check a Kautham problem, tampconfig, benchmark or task file with everything it names and report what is wrong.

A problem (<Problem>): its models, control files, planner, parameters and query. A tampconfig
(<Config>): the PDDL domain and problem, the Kautham problem, the control files and every control
vector against its control file, and the action plugins (--actions folders, actions/ beside the
tampconfig, the built-ins): one per PDDL action, each entry checked by its plugin. A benchmark file
(<Benchmark>): planned as `kauthpy benchmark` plans it, each problem it names checked, nothing run.
A task file (<Task>): read; `kauthpy validate` replays it against its problem. Exit 0 when fine.
"""

from __future__ import annotations

import sys

from ..options import add_actions, add_json, add_models, print_json


def add_arguments(p) -> None:
    p.add_argument("file", help="Kautham problem file, tampconfig, benchmark file or task file (.xml)")
    add_actions(p)
    add_models(p)
    add_json(p)


def run(args) -> int:
    from ...checks import check_file

    report = check_file(args.file, tuple(args.models), tuple(args.actions))
    if args.json:
        print_json(args, report.to_dict())
    else:
        for line in report.summary:
            print(line)
        for w in report.warnings:
            print(f"warning: {w}")
        for e in report.errors[1:]:
            print(f"error: {e}", file=sys.stderr)
        if report.ok:
            print("ok")
    if not report.ok:
        raise report.errors[0]          # printed by the CLI as one line, exit code 2
    return 0
