"""The compiled part of kauthpy: the collision checker of the planners' hot path (see fastcheck.py).

Everything else is configured in pyproject.toml.  The extension is optional: without a C compiler
kauthpy installs and runs on pybullet alone (slower; `kauthpy.collision.fastcheck.available()`).
"""
from setuptools import Extension, setup

# -ffp-contract=off: an edge's rows a + (b - a) t must be numpy's bit for bit (no fused multiply-add)
setup(ext_modules=[Extension("kauthpy.collision._fastcheck", ["kauthpy/collision/_fastcheck.c"],
                             extra_compile_args=["-ffp-contract=off"], optional=True)])
