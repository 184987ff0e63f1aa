"""The `kauthpy` command: finds its subcommands in kauthpy/cli/commands/ and turns errors into exit codes."""

from __future__ import annotations

import argparse
import importlib
import json
import os
import pkgutil
import sys
import threading
import traceback
import warnings

from .. import __version__
from ..errors import KauthpyError
from ..fileio import pin_cache_root
from . import commands
from .signals import catch_termination, interrupted, reset, stopped

VERBOSE = "on an error, print the traceback too (the exit code stays the same)"


class Parser(argparse.ArgumentParser):
    """argparse's parser whose usage errors, when the command line asks for --json, also print
    kauthpy's JSON error object on stdout (scripts read it as they read every other error)."""

    json_errors = False

    def error(self, message):
        if self.json_errors:
            try:
                print(json.dumps({"ok": False, "exit_code": 2, "error": f"{self.prog}: {message}", "file": None,
                                  "line": None, "element": None}, indent=2))
            except (OSError, ValueError):
                pass
        super().error(message)


def build_parser(json_errors: bool = False) -> argparse.ArgumentParser:
    """The argument parser with one subparser per module in kauthpy.cli.commands."""
    parser = Parser(prog="kauthpy", description="Task-and-motion planning on Kautham's file formats.",
                    allow_abbrev=False)
    parser.json_errors = json_errors
    parser.add_argument("--version", action="version", version=f"kauthpy {__version__}")
    parser.add_argument("-v", "--verbose", action="store_true", help=VERBOSE)
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for info in sorted(pkgutil.iter_modules(commands.__path__), key=lambda m: m.name):
        mod = importlib.import_module(f"{commands.__name__}.{info.name}")
        doc = (mod.__doc__ or "").strip()
        p = sub.add_parser(info.name, help=doc.splitlines()[0] if doc else None, description=doc,
                           allow_abbrev=False)
        mod.add_arguments(p)
        # also after the command; SUPPRESS keeps a -v given before it
        p.add_argument("-v", "--verbose", action="store_true", default=argparse.SUPPRESS, help=VERBOSE)
        p.set_defaults(handler=mod.run)
        p.json_errors = json_errors
    parser.commands = sub.choices          # name -> subparser, for errors in its own usage
    return parser


def parse(parser: argparse.ArgumentParser, argv: list[str] | None) -> argparse.Namespace:
    """parse_args, with an unknown option reported in its command's usage (not the top level's)."""
    args, extra = parser.parse_known_args(argv)
    if extra:
        owner = parser.commands.get(getattr(args, "command", None) or "", parser)
        owner.error(f"unrecognized arguments: {' '.join(extra)}")
    return args


def _say(line: str) -> None:
    """One line on stderr; nothing when stderr is closed (the exit code still tells)."""
    try:
        print(line, file=sys.stderr)
    except (OSError, ValueError):
        pass


class _NamedStdout:
    """sys.stdout whose write errors name it: `kauthpy plan ... > /dev/full` says 'standard output'."""

    def __init__(self, stream):
        self.stream = stream

    def _named(self, exc: OSError) -> OSError:
        return exc if exc.filename else type(exc)(exc.errno, exc.strerror, "standard output")

    def write(self, text):
        try:
            return self.stream.write(text)
        except OSError as exc:
            raise self._named(exc) from None

    def flush(self):
        try:
            return self.stream.flush()
        except OSError as exc:
            raise self._named(exc) from None

    def __getattr__(self, name):
        return getattr(self.stream, name)


def _traceback(args) -> None:
    """With -v, the traceback of the exception being handled, on stderr."""
    if getattr(args, "verbose", False):
        try:
            traceback.print_exc()
        except (OSError, ValueError):
            pass


def _show_warning(message, category, filename, lineno, file=None, line=None):
    print(f"warning: {message}", file=sys.stderr)


def _json_error(args, code: int, message: str, file, line, element) -> None:
    """With --json, a failed command still prints one JSON object on stdout (scripts read it)."""
    if not getattr(args, "json", False) or getattr(args, "json_printed", False):
        return
    try:
        print(json.dumps({"ok": False, "exit_code": code, "error": message, "file": file, "line": line,
                          "element": element}, indent=2))
    except (OSError, ValueError):      # stdout closed or gone: the stderr line is all there is
        pass


def main(argv: list[str] | None = None) -> int:
    """Run the CLI; returns the exit code (0 ok, 1 no solution / check failed, 2 bad input)."""
    reset()
    pin_cache_root()
    for name in ("stdout", "stderr"):
        if getattr(sys, name) is None:             # started with it closed (`>&-`): its text goes nowhere
            setattr(sys, name, open(os.devnull, "w"))
    stdout = sys.stdout
    sys.stdout = _NamedStdout(stdout)
    try:
        return _main(argv)
    finally:
        if isinstance(sys.stdout, _NamedStdout):
            sys.stdout = stdout


def _main(argv: list[str] | None) -> int:
    try:
        words = sys.argv[1:] if argv is None else argv
        parser = build_parser(json_errors="--json" in words[:words.index("--")] if "--" in words else "--json" in words)
        args = parse(parser, argv)
    except KeyboardInterrupt:
        word, code = stopped()
        _say(word)
        return code
    if not getattr(args, "handler", None):
        parser.print_help()
        return 2
    warnings.showwarning = _show_warning
    try:
        code = int(args.handler(args) or 0)
        sys.stdout.flush()                 # a refusal to take the text is reported here, named
        return code
    except KauthpyError as exc:
        _traceback(args)
        _say(f"error: {exc}")
        _json_error(args, exc.exit_code, str(exc), exc.file, exc.line, exc.element)
        return exc.exit_code
    except KeyboardInterrupt:
        word, code = stopped()
        _say(word)
        return code
    except BrokenPipeError:            # the reader went away (`kauthpy plan ... --json | head`)
        try:
            sys.stdout = open(os.devnull, "w")   # nothing more to flush at exit
        except OSError:
            pass
        return 141
    except OSError as exc:             # the system refused a file (a name too long, no space left): named
        _traceback(args)
        where = f"{exc.filename}: " if exc.filename else ""
        _say(f"error: {where}{exc.strerror or exc}")
        _json_error(args, 2, f"{where}{exc.strerror or exc}", exc.filename, None, None)
        return 2
    except Exception as exc:  # a bug in kauthpy: still one line, the traceback with -v
        if isinstance(exc, ImportError) and interrupted():
            word, code = stopped()     # Ctrl-C inside a library's import (numpy's makes it an ImportError)
            _say(word)
            return code
        _traceback(args)
        message = f"internal error: {type(exc).__name__}: {exc}"
        _say(f"{message} (run with -v for the traceback and please report it)")
        _json_error(args, 3, message, None, None, None)
        return 3


def run() -> None:
    """The `kauthpy` program: main(), then exit even when a plugin left a thread running."""
    catch_termination()
    code = main()
    lingering = [t.name for t in threading.enumerate() if t is not threading.main_thread() and not t.daemon]
    if lingering:
        print(f"warning: {len(lingering)} thread(s) still running at exit ({', '.join(lingering[:3])}; started by "
              "an action plugin?); kauthpy exits without waiting for them", file=sys.stderr)
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(code)
    sys.exit(code)


if __name__ == "__main__":
    run()
