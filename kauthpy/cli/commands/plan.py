"""Solve a Kautham problem's query and write the path as a Kautham task file."""

from __future__ import annotations

import sys

from ...errors import KauthpyError, NoSolutionError
from ..options import (add_json, add_models, add_restarts, add_seed, check_seconds, not_an_input, number,
                       output_file, parse_params, picture_file, print_json)


def add_arguments(p) -> None:
    p.add_argument("problem", help="Kautham problem file (.xml)")
    p.add_argument("-o", "--output", help="task file to write (one <Transit> of <Conf> rows)")
    p.add_argument("--force", action="store_true", help="overwrite an existing output file")
    add_seed(p, "random seed, a non-negative integer (same seed, same path, with a planner that stops at its "
             "first solution; RRT*, PRM*, BIT* and a PRM still searching after its first grow phase follow the clock)")
    p.add_argument("--planner", help="planner name as Kautham names it (e.g. omplRRTConnect); it keeps the file's "
                   "parameters it has too (a warning names those it lacks)")
    p.add_argument("--param", action="append", default=[], metavar="KEY=VALUE",
                   help='planner parameter override, e.g. --param "Range=0.1" (repeatable)')
    p.add_argument("--time", type=number, default=None, metavar="SECONDS",
                   help="planning time limit (default: the file's _Max Planning Time)")
    p.add_argument("--resolution", choices=("default", "kautham"), default="default",
                   help="edge-validation resolution: kauthpy's default or Kautham's own rule")
    add_restarts(p)
    p.add_argument("--picture", metavar="PNG",
                   help="also draw the scene and the path (the init and the goal when no path is found) as a PNG")
    add_models(p)
    add_json(p)


def _draw(problem, rows, path, force: bool) -> None:
    from ...collision.pybullet_world import PybulletWorld
    from ...fileio import atomic_write_bytes
    from ...picture import path_picture

    with PybulletWorld(problem) as world:
        atomic_write_bytes(path, path_picture(world, rows, title=problem.file.name), force=force)


def run(args) -> int:
    from ...formats.taskfile_xml import Segment, TaskFile, write_taskfile
    from ...model.problem import load_problem
    from ...planning import plan

    out = output_file(args.output, args.force, (args.problem,))
    picture = picture_file(args.picture, args.force, (args.problem,))
    if out is not None and picture is not None and out.absolute() == picture.absolute():
        raise KauthpyError(f"-o and --picture name the same file {out}")
    check_seconds(args.time, "--time")
    if args.planner is not None and not args.planner.strip():
        raise KauthpyError("--planner is empty; give a planner name (e.g. omplRRTConnect) or leave the option "
                           "out to use the problem's")
    problem = load_problem(args.problem, tuple(args.models))
    for target in (out, picture):
        not_an_input(target, problem.files())
    for w in problem.warnings:
        print(f"warning: {w}", file=sys.stderr)
    outcome = plan(problem, planner=args.planner, params=parse_params(args.param),
                   time_limit=args.time, seed=args.seed, resolution=args.resolution, inherit=True,
                   restarts=args.restarts)
    r = outcome.result
    if picture is not None:
        found = r.path is not None and len(r.path) > 0
        _draw(problem, r.path if found else [problem.conf(problem.init), problem.conf(problem.goal)], picture,
              args.force)
    if args.json:
        d = outcome.to_dict()
        d["output"] = str(out) if (out and outcome.solved) else None
        d["picture"] = str(picture) if picture is not None else None
        print_json(args, d)
    else:
        print(f"planner:          {r.planner}")
        print(f"solved:           {'yes' if outcome.solved else 'no'} ({r.status.name.lower()})")
        print(f"planning time:    {r.solve_time:.4f} s (simplification {r.simplify_time:.4f} s)")
        if r.path is not None and len(r.path):
            print(f"path length:      {r.length:.4f} (before simplification {r.raw_length:.4f})")
            print(f"path states:      {len(r.path)}")
        print(f"planner states:   {r.num_states}")
        if r.stats.get("trees", 1) > 1:
            won = r.stats.get("winning_tree")
            print(f"planner trees:    {r.stats['trees']} (restarts; "
                  + (f"tree {won + 1} reached the goal)" if won is not None else "none reached the goal)"))
        print(f"collision checks: {r.collision_checks}")
        if outcome.failures:
            print(f"re-validation:    FAILED at {len(outcome.failures)} place(s): {outcome.failures[:3]}")
        if picture is not None:
            print(f"picture:          {picture}")
    if not outcome.solved:
        why = "the path failed kauthpy's independent re-validation" if outcome.failures else \
            f"no exact solution within the time limit ({r.status.name.lower()})"
        raise NoSolutionError(f"{problem.file.name}: {why}; no task file written")
    if out is not None:
        task = TaskFile(name=problem.file.name, initial_state=(),
                        segments=(Segment("Transit", tuple(tuple(map(float, c)) for c in r.path)),))
        write_taskfile(out, task, force=args.force)
        if not args.json:
            print(f"wrote:            {out}")
    return 0
