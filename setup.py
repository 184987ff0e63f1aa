"""The compiled part of kauthpy: the collision checker of the planners' hot path (see fastcheck.py).

Everything else is configured in pyproject.toml.  The extension is optional: without a C compiler
kauthpy installs and runs on pybullet alone (slower; `kauthpy.collision.fastcheck.available()`).
Its sources are kauthpy/collision/csrc (fastcheck.h says which file holds what).
"""
from pathlib import Path

from setuptools import Extension, setup

CSRC = Path("kauthpy") / "collision" / "csrc"

# -ffp-contract=off: an edge's rows a + (b - a) t must be numpy's bit for bit (no fused multiply-add)
setup(ext_modules=[Extension("kauthpy.collision._fastcheck", sorted(str(p) for p in CSRC.glob("*.c")),
                             depends=sorted(str(p) for p in CSRC.glob("*.h")),
                             extra_compile_args=["-ffp-contract=off"], optional=True)])
