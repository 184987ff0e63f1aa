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
