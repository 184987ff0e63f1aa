"""Kautham's file search: each attribute is tried against an ordered list of directories."""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from ..errors import MissingFileError


@dataclass(frozen=True)
class SearchPath:
    """An ordered list of directories; the first one holding the file wins (Kautham §1.3)."""

    dirs: tuple[Path, ...]

    @classmethod
    def for_problem(cls, problem_file: str | Path, models: tuple[str | Path, ...] = ()) -> "SearchPath":
        """Console order: the --models directories, the problem's directory, problemdir/../../models/."""
        pdir = Path(problem_file).resolve().parent
        dirs = [Path(m).resolve() for m in models] + [pdir, (pdir / ".." / ".." / "models").resolve()]
        seen: list[Path] = []
        for d in dirs:
            if d not in seen:
                seen.append(d)
        return cls(tuple(seen))

    def find(self, name: str) -> Path | None:
        """Return the first existing `dir/name` (plain concatenation as in Kautham), or None."""
        name = name.strip()
        if not name:
            return None
        if os.path.isabs(name):
            p = Path(name)
            return p if p.is_file() else None
        for d in self.dirs:
            p = d / name
            if p.is_file():
                return p.resolve()
        return None

    def require(self, name: str, *, file: str, line: int | None, element: str,
                what: str = "file") -> Path:
        """Like find, but raise a MissingFileError naming the file and the directories tried."""
        p = self.find(name)
        if p is None:
            tried = ", ".join(str(d) for d in self.dirs)
            raise MissingFileError(f"{what} '{name}' not found (searched: {tried})", file=file,
                                   line=line, element=element)
        return p
