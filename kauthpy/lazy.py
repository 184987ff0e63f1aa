"""Heavy libraries imported when first used (trimesh, scipy.spatial): a command whose geometry is all
in the collision cache starts without them (about a second less on every `check`, `conf`, `plan`)."""

from __future__ import annotations

import importlib
import threading

from .interrupts import held


class LazyModule:
    """A module object that imports `name` on its first attribute access and then reads through to it."""

    def __init__(self, name: str, hold: bool = False):
        self._name = name
        self._hold = hold          # hold Ctrl-C over the import (trimesh swallows interrupts there)
        self._lock = threading.Lock()

    def _module(self):
        with self._lock:
            module = self.__dict__.get("_loaded")
            if module is None:
                if self._hold:
                    with held():
                        module = importlib.import_module(self._name)
                else:
                    module = importlib.import_module(self._name)
                self.__dict__["_loaded"] = module
            return module

    def __getattr__(self, attr: str):
        value = getattr(self._module(), attr)
        if not attr.startswith("__"):
            self.__dict__[attr] = value        # later reads are plain attribute reads
        return value

    def __repr__(self) -> str:
        state = "imported" if "_loaded" in self.__dict__ else "not imported yet"
        return f"<lazy module {self._name!r} ({state})>"


trimesh = LazyModule("trimesh", hold=True)
spatial = LazyModule("scipy.spatial", hold=True)

__all__ = ["LazyModule", "spatial", "trimesh"]
