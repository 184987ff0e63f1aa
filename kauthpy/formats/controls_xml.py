"""Kautham control files (.cntr, <ControlSet>): offsets and control columns."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Iterable

from ..errors import FormatError
from .xmlio import attr_bounded, attr_str, children, parse_xml, tag


@dataclass(frozen=True)
class DofRef:
    """One `owner/dof` entry with its value (an offset or a coefficient)."""

    owner: str
    dof: str
    value: float
    line: int


@dataclass(frozen=True)
class ControlSpec:
    """One <Control name eigValue>: a column of the control matrix."""

    name: str
    eig: float
    dofs: tuple[DofRef, ...]
    line: int


@dataclass(frozen=True)
class ControlSetSpec:
    """A parsed control file."""

    file: str
    offsets: tuple[DofRef, ...]
    controls: tuple[ControlSpec, ...]
    warnings: tuple[str, ...] = ()      # names written twice (the mapping reads the last value)

    @property
    def names(self) -> list[str]:
        return [c.name for c in self.controls]


def _dof(el, file: str, what: str) -> DofRef:
    name = attr_str(el, "name", file=file)
    if "/" not in name:
        raise FormatError(f"DOF name must be 'owner/dof', found {name!r}", file=file,
                          line=el.sourceline, element=tag(el))
    owner, dof = name.rsplit("/", 1)
    return DofRef(owner, dof, attr_bounded(el, "value", None, file=file), el.sourceline)


def parse_controls(path: str | Path) -> ControlSetSpec:
    """Parse a .cntr control file (only the first <Offset> counts, as in Kautham)."""
    file = str(path)
    root = parse_xml(path, "control file")
    if tag(root) != "ControlSet":
        raise FormatError(f"expected root element <ControlSet>, found <{tag(root)}>", file=file,
                          line=root.sourceline)
    offsets: tuple[DofRef, ...] = ()
    off = children(root, "Offset")
    if off:
        offsets = tuple(_dof(e, file, "offset") for e in children(off[0]))
    notes = _repeated_dofs(offsets, "<Offset>", file)
    controls: list[ControlSpec] = []
    for c in children(root, "Control"):
        name = (c.get("name") or "").strip()
        eig = attr_bounded(c, "eigValue", 1.0, file=file)
        ctrl = ControlSpec(name, eig, tuple(_dof(e, file, "coefficient") for e in children(c)), c.sourceline)
        twin = next((o for o in controls if name and o.name == name), None)
        if twin is not None:
            notes.append(f"{file}:{c.sourceline}: <Control name={name!r}> repeats the name of the control at "
                         f"line {twin.line} (controls count by position; the name only labels them)")
        notes.extend(_repeated_dofs(ctrl.dofs, f"<Control name={name!r}>", file))
        controls.append(ctrl)
    return ControlSetSpec(file, offsets, tuple(controls), tuple(notes))


def _repeated_dofs(refs: Iterable[DofRef], where: str, file: str) -> list[str]:
    """A warning for each DOF a block names again (the last value is the one used)."""
    first: dict[tuple[str, str], DofRef] = {}
    out = []
    for r in refs:
        seen = first.setdefault((r.owner, r.dof), r)
        if seen is not r:
            out.append(f"{file}:{r.line}: {where} names {r.owner}/{r.dof} again (first at line {seen.line}); "
                       "this value replaces the first")
    return out
