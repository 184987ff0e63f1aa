"""Holding Ctrl-C, SIGTERM and SIGHUP over a stretch of code, then delivering them.

Some stretches must not be cut: importing a library that catches BaseException around its own
optional imports (trimesh does: an interrupt there was swallowed and the command ran on), or
committing a benchmark run. `held()` records these signals while its body runs and sends the
first one again afterwards, to whatever handler was in place before (Python's, the CLI's, or the
default action).
"""

from __future__ import annotations

import contextlib
import os
import signal
import threading

SIGNALS = tuple(getattr(signal, name) for name in ("SIGINT", "SIGTERM", "SIGHUP") if hasattr(signal, name))


@contextlib.contextmanager
def held():
    """Record SIGINT, SIGTERM and SIGHUP during the body; deliver the first one after it (main thread)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    caught: list[int] = []
    before = {}
    for sig in SIGNALS:
        old = signal.getsignal(sig)
        if old in (signal.SIG_IGN, None):          # ignored (nohup) or set outside Python: left alone
            continue
        before[sig] = old
        signal.signal(sig, lambda signum, frame: caught.append(signum))
    try:
        yield
    finally:
        for sig, old in before.items():
            signal.signal(sig, old)
        if caught:
            os.kill(os.getpid(), caught[0])
