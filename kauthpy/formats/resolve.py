"""Kautham's file search: each attribute is tried against an ordered list of directories."""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from ..errors import MissingFileError
from ..fileio import MISSING, path_kind, regular


@dataclass(frozen=True)
class SearchPath:
    """An ordered list of directories; the first one holding the file wins (Kautham §1.3)."""

    dirs: tuple[Path, ...]

    @classmethod
    def for_problem(cls, problem_file: str | Path, models: tuple[str | Path, ...] = ()) -> "SearchPath":
        """Console order: the --models directories, the problem's directory, problemdir/../../models/."""
        pdir = _absolute(problem_file).parent
        dirs = [_absolute(m) for m in models] + [pdir, _absolute(pdir / ".." / ".." / "models")]
        seen: list[Path] = []
        for d in dirs:
            if d not in seen:
                seen.append(d)
        return cls(tuple(seen))

    def candidates(self, name: str) -> list[Path]:
        """The paths tried for `name`, in order (plain concatenation as in Kautham)."""
        name = name.strip()
        if not name:
            return []
        return [Path(name)] if os.path.isabs(name) else [d / name for d in self.dirs]

    def find(self, name: str) -> Path | None:
        """Return the first candidate that is a regular file, or None."""
        absolute = os.path.isabs(name.strip())
        for p in self.candidates(name):
            if regular(p):
                return p if absolute else p.resolve()
        return None

    def require(self, name: str, *, file: str, line: int | None, element: str,
                what: str = "file") -> Path:
        """Like find, but raise a MissingFileError naming the file and the directories tried (or
        what was found instead of a file: a directory, a device, a name too long, ...)."""
        p = self.find(name)
        if p is None:
            for c in self.candidates(name):
                kind = path_kind(c)
                if kind != MISSING:
                    raise MissingFileError(f"{what} '{name}' expected, found {kind} ({c})", file=file,
                                           line=line, element=element)
            tried = ", ".join(str(d) for d in self.dirs)
            raise MissingFileError(f"{what} '{name}' not found (searched: {tried})", file=file,
                                   line=line, element=element)
        return p


def _absolute(path: str | Path) -> Path:
    """The resolved path, or the absolute one when it cannot be resolved (a NUL, a loop, a name too long)."""
    try:
        return Path(path).resolve()
    except (OSError, ValueError, RuntimeError):
        return Path(os.path.abspath(path))
