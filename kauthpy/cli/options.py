"""Options shared by several subcommands."""

from __future__ import annotations

import argparse
import json
import os
import re
import warnings
from pathlib import Path

from ..errors import KauthpyError
from ..formats.xmlio import decimal, nonfinite_word


def existing_dir(text: str) -> str:
    """A --models or --actions value: an existing directory (argparse type)."""
    if not Path(text).is_dir():
        raise argparse.ArgumentTypeError(f"not a directory: {text!r}")
    return text


def add_actions(p: argparse.ArgumentParser) -> None:
    """--actions DIR (repeatable): action plugin folders searched before actions/ beside the tampconfig."""
    p.add_argument("--actions", action="append", default=[], metavar="DIR", type=existing_dir,
                   help="a folder of action plugins, searched before actions/ beside the tampconfig (repeatable)")


def add_models(p: argparse.ArgumentParser) -> None:
    """--models DIR (repeatable): extra directories searched first for robots, obstacles and controls."""
    p.add_argument("--models", action="append", default=[], metavar="DIR", type=existing_dir,
                   help="a models directory searched before the problem's own (repeatable)")


def print_json(args, data) -> None:
    """Print a command's --json result (and note it: a later error adds no second JSON object)."""
    print(json.dumps(data, indent=2))
    args.json_printed = True


def add_restarts(p: argparse.ArgumentParser, more: str = "") -> None:
    """Add --no-restarts (args.restarts False): omplRRT grows one tree, as Kautham's."""
    p.add_argument("--no-restarts", dest="restarts", action="store_false",
                   help="omplRRT grows one tree only, as Kautham's (default: new trees beside one that has not "
                        "reached the goal, on a schedule of iterations" + more + ")")


def add_json(p: argparse.ArgumentParser) -> None:
    """--json: print the result as JSON."""
    p.add_argument("--json", action="store_true", help="print the result as JSON")


_INTEGER = re.compile(r"[+-]?\d+", re.ASCII)


def integer(text: str) -> int:
    """An integer option written in ASCII digits (argparse type; int() also takes '1_0' and '７')."""
    if not _INTEGER.fullmatch(text.strip()):
        raise argparse.ArgumentTypeError(f"expected an integer, found {text!r}")
    return int(text)


def number(text: str) -> float:
    """A number option written as a decimal (argparse type; float() also takes '1_0' and '１')."""
    if nonfinite_word(text):
        return float(text.strip())              # 'nan', 'inf': the option's own check names them
    value = decimal(text)
    if value is None:
        raise argparse.ArgumentTypeError(f"expected a number, found {text!r}")
    return value


def seed_value(text: str) -> int:
    """A --seed value: a non-negative integer (argparse type)."""
    if not _INTEGER.fullmatch(text.strip()):
        raise argparse.ArgumentTypeError(f"expected a non-negative integer, found {text!r}")
    value = int(text)
    if value < 0:
        raise argparse.ArgumentTypeError(f"expected a non-negative integer, found {value}")
    return value


def add_seed(p: argparse.ArgumentParser, help: str) -> None:
    """--seed S: a non-negative integer (default None: drawn and reported)."""
    p.add_argument("--seed", type=seed_value, default=None, help=help)


def not_an_input(out: Path | None, inputs, what: str = "the problem") -> None:
    """Refuse an output that is one of the files a command read (even with --force)."""
    if out is None or not out.exists():
        return
    for given in inputs:
        try:
            if Path(given).exists() and out.samefile(given):
                raise KauthpyError(f"{out} is a file {what} reads ({given}); write the output elsewhere")
        except OSError:
            continue


def picture_file(path: str | None, force: bool, inputs=()) -> Path | None:
    """The --picture file: an output_file whose name ends in .png (the pictures are PNG)."""
    out = output_file(path, force, inputs)
    if out is not None and out.suffix.lower() != ".png":
        raise KauthpyError(f"--picture {path}: pictures are written as PNG; give a name ending in .png")
    return out


def output_file(path: str | None, force: bool, inputs=()) -> Path | None:
    """The -o file, checked before any work: not a directory, its directory there, not there yet unless
    force, and none of the command's `inputs` (even with force)."""
    if path is None:
        return None
    if not path.strip():
        raise KauthpyError("an output file name is empty")
    out = Path(path)
    try:
        for given in inputs:
            if out.exists() and Path(given).exists() and out.samefile(given):
                raise KauthpyError(f"{out} is the command's own input {given}; write the output elsewhere")
        if out.is_dir():
            raise KauthpyError(f"{out}: an output file expected, found a directory")
        if path.endswith(("/", os.sep)):
            raise KauthpyError(f"{path}: an output file expected, found a folder name (ending in '/')")
        if out.is_symlink() and not out.exists():      # dangling: writing it means creating its target
            target = Path(os.path.realpath(out))
            if not force:
                raise KauthpyError(f"{out} exists as a symbolic link to {os.readlink(out)}, which does not "
                                   "exist; pass --force to write the file it names")
            out_dir = target.parent
            if not out_dir.is_dir():
                raise KauthpyError(f"cannot write {out}: it is a symbolic link to {target}, whose directory "
                                   f"'{out_dir}' does not exist")
        if out.exists() and not out.is_file():
            raise KauthpyError(f"{out} is not a regular file (a device, a pipe or a socket); it is never replaced, "
                               "with --force or without")
        if out.exists() and not force:
            raise KauthpyError(f"{out} exists; pass --force to overwrite it")
        folder = out.parent if str(out.parent) else Path(".")
        if not folder.is_dir():
            raise KauthpyError(f"cannot write {out}: directory '{out.parent}' does not exist")
        if not os.access(folder, os.W_OK | os.X_OK):    # refused now, not after the planning
            raise KauthpyError(f"cannot write {out}: directory '{folder}' is not writable")
    except OSError as exc:                      # e.g. a name longer than the file system allows
        raise KauthpyError(f"cannot write {out}: {exc.strerror or exc}") from None
    return out


def check_seconds(value: float | None, option: str) -> None:
    """A time option (--time, --budget, --max-time): None, or positive seconds up to MAX_TIME."""
    from ..formats.xmlio import MIN_TIME
    from ..motion.params import MAX_TIME

    if value is not None and not MIN_TIME <= value <= MAX_TIME:
        raise KauthpyError(f"{option} must be a number of seconds from {MIN_TIME:g} to {MAX_TIME:g}, found {value}")


def parse_params(items: list[str]) -> dict[str, str]:
    """Parse repeated --param "Key=value" options (keys may contain spaces)."""
    out = {}
    for item in items:
        if "=" not in item:
            raise KauthpyError(f"--param expects KEY=VALUE (e.g. \"Range=0.1\"), found {item!r}")
        key, value = item.rsplit("=", 1)
        key = key.strip()
        same = next((k for k in out if k.lstrip("_") == key.lstrip("_")), None)
        if same is not None:
            warnings.warn(f"--param {key} is given twice ({same}={out.pop(same)}, then {value.strip()}); the last counts",
                          stacklevel=2)
        out[key] = value.strip()
    return out


def parse_vector(text: str, what: str) -> list[float]:
    """Parse a whitespace- or comma-separated vector of numbers."""
    parts = text.replace(",", " ").split()
    values = [float(t) if nonfinite_word(t) else decimal(t) for t in parts]
    bad = next((t for t, v in zip(parts, values) if v is None), None)
    if bad is not None:
        raise KauthpyError(f"{what}: expected numbers, found {bad!r}")
    return values
