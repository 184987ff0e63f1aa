"""The compiled part of kauthpy: the collision checker of the planners' hot path (see fastcheck.py).

Everything else is configured in pyproject.toml.  The extension is optional: without a C compiler
kauthpy installs and runs on pybullet alone (slower; `kauthpy.collision.fastcheck.available()`).
"""
from setuptools import Extension, setup

setup(ext_modules=[Extension("kauthpy.collision._fastcheck", ["kauthpy/collision/_fastcheck.c"], optional=True)])
