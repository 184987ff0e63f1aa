"""Import pybullet without the build banner it prints at import (it would corrupt `--json` output)."""

from __future__ import annotations

import os
import sys


def quiet_pybullet():
    """Return the pybullet module, imported with the C-level stdout and stderr silenced."""
    if "pybullet" in sys.modules:
        return sys.modules["pybullet"]
    sys.stdout.flush()
    sys.stderr.flush()
    saved = [os.dup(1), os.dup(2)]
    try:
        with open(os.devnull, "wb") as null:
            os.dup2(null.fileno(), 1)
            os.dup2(null.fileno(), 2)
            import pybullet
    finally:
        for fd, copy in zip((1, 2), saved):
            os.dup2(copy, fd)
            os.close(copy)
    return pybullet
