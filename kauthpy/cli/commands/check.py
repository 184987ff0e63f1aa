"""Load a Kautham problem with everything it references and report what is wrong (exit 0 when fine)."""

from __future__ import annotations

import json
import sys

from ..options import add_json, add_models


def add_arguments(p) -> None:
    p.add_argument("file", help="Kautham problem file (.xml)")
    add_models(p)
    add_json(p)


def run(args) -> int:
    from ...checks import check_problem

    report = check_problem(args.file, tuple(args.models))
    if args.json:
        print(json.dumps(report.to_dict(), indent=2))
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
