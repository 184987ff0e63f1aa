"""SIGTERM and SIGHUP end a command as Ctrl-C does: cleanups run, finished work is kept."""

from __future__ import annotations

import signal

_TERMINATING: list[int] = []      # the SIGTERM / SIGHUP that is ending this run, if one is
_INTERRUPTED: list[int] = []      # a Ctrl-C arrived (numpy turns one during its import into an ImportError)


def _interrupt(signum, frame):
    _INTERRUPTED.append(signum)
    signal.default_int_handler(signum, frame)


def _terminate(signum, frame):
    _TERMINATING.append(signum)
    handler = signal.getsignal(signal.SIGINT)
    if callable(handler):              # Python's own, or one that holds Ctrl-C during a commit
        handler(signal.SIGINT, frame)
    else:
        raise KeyboardInterrupt


def catch_termination() -> None:
    """Turn SIGTERM and SIGHUP into KeyboardInterrupt (left alone where they are ignored: nohup)."""
    for sig in (signal.SIGTERM, signal.SIGHUP):
        if signal.getsignal(sig) == signal.SIG_DFL:
            signal.signal(sig, _terminate)
    if signal.getsignal(signal.SIGINT) is signal.default_int_handler:
        signal.signal(signal.SIGINT, _interrupt)


def reset() -> None:
    """Forget earlier interrupts (a new command starts; main() may run several times in one process)."""
    _INTERRUPTED.clear()
    _TERMINATING.clear()


def interrupted() -> bool:
    """Did a Ctrl-C, SIGTERM or SIGHUP arrive during this command (whatever became of it)?"""
    return bool(_INTERRUPTED or _TERMINATING)


def stopped() -> tuple[str, int]:
    """What stopped the command and its exit code: ('interrupted', 130) or ('terminated by SIGTERM', 143)."""
    if _TERMINATING:
        return f"terminated by {signal.Signals(_TERMINATING[0]).name}", 128 + _TERMINATING[0]
    return "interrupted", 130
