"""Print the configuration (one Kautham Conf row) that a control vector gives, and whether it collides."""

from __future__ import annotations

import sys
from pathlib import Path

from ...errors import KauthpyError
from ...fileio import not_regular, regular
from ..options import add_json, add_models, not_an_input, parse_vector, picture_file, print_json


def add_arguments(p) -> None:
    p.add_argument("problem", help="Kautham problem file (.xml)")
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--controls", help='control vector, e.g. "0.5 0.5 0.2"')
    g.add_argument("--controls-file", metavar="FILE", help="one control vector per line")
    p.add_argument("--control-file", metavar="F.cntr",
                   help="robot control file to use instead of the problem's (as the TAMP layer swaps them)")
    p.add_argument("--picture", metavar="PNG", help="also draw the scene with the robots at the configuration(s)")
    p.add_argument("--force", action="store_true", help="overwrite an existing picture")
    add_models(p)
    add_json(p)


def _vectors(args) -> list[tuple[str, list[float]]]:
    if args.controls is not None:
        return [("--controls", parse_vector(args.controls, "--controls"))]
    path = Path(args.controls_file)
    kind = not_regular(path)
    if kind is not None:
        raise KauthpyError(f"{path}: a controls file (one vector a line) expected, found {kind}")
    if not regular(path):
        raise KauthpyError(f"{path}: controls file not found")
    try:
        text = path.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError as exc:
        raise KauthpyError(f"{path}: a text file of control vectors expected, found bytes that are not UTF-8 "
                           f"({exc.reason} at byte {exc.start})") from None
    out = []
    for n, line in enumerate(text.splitlines(), 1):
        if line.strip() and not line.lstrip().startswith("#"):
            out.append((f"{path}:{n}", parse_vector(line, f"{path}:{n}")))
    if not out:
        raise KauthpyError(f"{path}: no control vector in the file")
    return out


def run(args) -> int:
    from ...collision.pybullet_world import PybulletWorld
    from ...model.problem import load_problem

    inputs = tuple(f for f in (args.problem, args.controls_file, args.control_file) if f)
    picture = picture_file(args.picture, args.force, inputs)
    problem = load_problem(args.problem, tuple(args.models))
    if args.control_file:
        problem.set_robot_controls(args.control_file)
    not_an_input(picture, problem.files())
    for w in problem.warnings:
        print(f"warning: {w}", file=sys.stderr)
    rc = problem.robot_controls
    vectors = [(where, rc.check(v, where)) for where, v in _vectors(args)]
    results = []
    with PybulletWorld(problem) as world:
        for where, c in vectors:
            conf = problem.conf(c, where)
            report = world.check(conf)
            results.append({
                "controls": c.tolist(), "conf": conf.tolist(), "within_bounds": rc.within_bounds(c),
                "collision_free": report.collision_free,
                "contacts": [{"kind": k.kind, "body": k.body, "link": k.link, "other": k.other,
                              "other_link": k.other_link} for k in report.contacts]})
        if picture is not None:
            from ...fileio import atomic_write_bytes
            from ...picture import path_picture

            atomic_write_bytes(picture, path_picture(world, [r["conf"] for r in results], title=problem.file.name),
                               force=args.force)
    if args.json:
        print_json(args, results[0] if args.controls is not None else results)
        return 0
    single = args.controls is not None
    for r in results:
        row = " ".join(repr(float(x)) for x in r["conf"])
        if r["collision_free"]:
            verdict = "collision-free"
        else:
            verdict = "in collision: " + "; ".join(
                f"{k['body']}/{k['link']} - {k['other']}/{k['other_link']} ({k['kind']})"
                for k in r["contacts"][:8])
        if not r["within_bounds"]:
            verdict += " (some DOF parameters fall outside [0,1]: Kautham flags it out of bounds)"
        print(f"{row}\n{verdict}" if single else f"{row}\t{verdict}")
    return 0
