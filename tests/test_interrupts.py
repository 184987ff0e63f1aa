"""Signals held over a stretch of code that must not be cut, then delivered."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

from kauthpy.interrupts import held

from corpus import ROOT


def test_ctrl_c_inside_held_reaches_the_code_after_it_even_past_a_catch_all():
    done = []
    with pytest.raises(KeyboardInterrupt):
        with held():
            try:                                  # what trimesh does around its optional imports
                os.kill(os.getpid(), signal.SIGINT)
                time.sleep(0.05)
            except BaseException:
                done.append("swallowed")
            done.append("body finished")
    assert done == ["body finished"]
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_sigterm_inside_held_under_the_cli_handler_ends_the_program_as_ctrl_c_does(tmp_path):
    code = textwrap.dedent("""
        import os, signal, sys, time
        from kauthpy.cli.signals import catch_termination, stopped
        from kauthpy.interrupts import held
        catch_termination()
        try:
            with held():
                try:
                    os.kill(os.getpid(), signal.SIGTERM)
                    time.sleep(0.05)
                except BaseException:
                    pass
                print("body finished", flush=True)
        except KeyboardInterrupt:
            word, code = stopped()
            print(word, flush=True)
            sys.exit(code)
    """)
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60, cwd=ROOT)
    assert r.returncode == 143 and r.stdout.split("\n")[:2] == ["body finished", "terminated by SIGTERM"]


HOOK = """
import builtins, os, signal, sys
target, fired, imp = sys.argv.pop(1), [], builtins.__import__
def hooked(name, *a, **k):
    if name == target and not fired:
        fired.append(1)
        os.kill(os.getpid(), signal.SIGINT)      # Ctrl-C just as `target` is first imported
    return imp(name, *a, **k)
builtins.__import__ = hooked
sys.argv[0] = "kauthpy"
from kauthpy.cli.main import run
run()
"""


@pytest.mark.parametrize("module", ["ompl.base", "datetime", "argparse.x"])
def test_ctrl_c_while_a_library_imports_stops_the_command_as_ctrl_c(module):
    """Inside nanobind's import (ompl.base) the interrupt was lost and the command ran on; inside
    numpy's (which imports datetime) it became numpy's ImportError and an internal error, exit 3."""
    problem = ROOT / "problems" / "bar_doorway.xml"
    out = subprocess.run([sys.executable, "-c", HOOK, module, "check", str(problem)], capture_output=True,
                         text=True, timeout=120)
    if module == "argparse.x":                     # never imported: the check runs to its end
        assert out.returncode == 0, out.stderr
    else:
        assert (out.returncode, out.stderr.strip().splitlines()[-1:]) == (130, ["interrupted"]), out.stderr


def test_ctrl_c_while_the_cli_itself_loads_is_one_line():
    """The console script's entry (kauthpy.cli.run) imports the CLI inside its own try: a Ctrl-C as
    kauthpy.cli.main imports argparse was a KeyboardInterrupt traceback."""
    hook = HOOK.replace("from kauthpy.cli.main import run", "from kauthpy.cli import run")
    out = subprocess.run([sys.executable, "-c", hook, "argparse", "--version"], capture_output=True, text=True,
                         timeout=120)
    assert (out.returncode, out.stderr) == (130, "interrupted\n"), out.stderr
