"""Import pybullet without the build banner it prints at import (it would corrupt `--json` output)."""

from __future__ import annotations

import os
import sys


def quiet_pybullet():
    """Return the pybullet module, imported with the C-level stdout and stderr silenced."""
    if "pybullet" in sys.modules:
        return sys.modules["pybullet"]
    for stream in (sys.stdout, sys.stderr):
        if stream is not None:                 # None when the program was started with it closed
            stream.flush()
    saved = {}
    try:
        with open(os.devnull, "wb") as null:
            for fd in (1, 2):
                try:
                    saved[fd] = os.dup(fd)
                except OSError:                # closed (`>&-`): its banner goes to /dev/null, it stays closed
                    saved[fd] = None
                os.dup2(null.fileno(), fd)
            import pybullet
    finally:
        for fd, copy in saved.items():
            if copy is None:
                os.close(fd)
            else:
                os.dup2(copy, fd)
                os.close(copy)
    return pybullet
