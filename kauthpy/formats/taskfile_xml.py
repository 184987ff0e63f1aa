"""Kautham task files (<Task>): an initial object state, then Transit/Transfer blocks of Conf rows.

The reader follows Kautham's GUI (`PlannerWidget::taskmotionPathLoad`, kautham-formats.md §6.3),
but is strict where the GUI silently reads garbage: every number must parse, an `<Object>` holds
exactly 7 numbers, the Confs of one block have the same length, robot/link are integers >= 0, and
unknown elements are errors. The writer reproduces the layout ktmpb writes (tabs, `<Task name= "..." >`,
numbers as Python's shortest round-trip repr), so a written file reads back bit-identical.
"""

from __future__ import annotations

import numbers
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import FormatError
from ..fileio import atomic_write_text
from .xmlio import MAX_NUMBER, NUMBER, children, parse_xml, tag

KINDS = ("Transit", "Transfer", "MultiTransfer")

_INT = re.compile(r"\s*\+?\d+\s*", re.ASCII)
_TOKEN = re.compile(r"\S+")
_XML_ILLEGAL = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\ud800-\udfff\ufffe\uffff]")


# --------------------------------------------------------------------------- model

def _floats(values, what: str) -> tuple[float, ...]:
    if isinstance(values, (str, bytes)):
        raise FormatError(f"{what}: expected a sequence of numbers, found the text {values!r}")
    try:
        out = tuple(float(v) for v in values)
    except (TypeError, ValueError):
        raise FormatError(f"{what}: expected numbers, found {values!r}") from None
    bad = [v for v in out if not abs(v) <= MAX_NUMBER]
    if bad:
        raise FormatError(f"{what}: expected finite numbers of at most {MAX_NUMBER:g} in size, found {bad[0]!r}")
    return out


def _index(value, what: str) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) or value < 0:
        raise FormatError(f"{what}: expected an integer >= 0, found {value!r}")
    return int(value)


def _name(value, what: str) -> str:
    if not isinstance(value, str) or not value.strip():
        raise FormatError(f"{what}: expected a non-empty name, found {value!r}")
    if _XML_ILLEGAL.search(value):
        raise FormatError(f"{what}: {value!r} holds a character XML cannot represent")
    return value


@dataclass(frozen=True)
class ObjectPose:
    """An `<Initialstate><Object>`: obstacle name and pose x y z ax ay az θ (axis-angle)."""

    name: str
    pose: tuple[float, ...]
    line: int | None = field(default=None, compare=False)

    def __post_init__(self):
        _name(self.name, "<Object object>")
        pose = _floats(self.pose, f"<Object object={self.name!r}> pose")
        if len(pose) != 7:
            raise FormatError(f"<Object object={self.name!r}>: expected 7 numbers "
                              f"(x y z ax ay az angle), found {len(pose)}")
        object.__setattr__(self, "pose", pose)


@dataclass(frozen=True)
class Segment:
    """A `<Transit>`, `<Transfer>` or `<MultiTransfer>` block: m Conf rows of d numbers each."""

    kind: str
    confs: tuple[tuple[float, ...], ...]
    objects: tuple[str, ...] = ()
    robot: int | None = None
    link: int | None = None
    line: int | None = field(default=None, compare=False)

    def __post_init__(self):
        if self.kind not in KINDS:
            raise FormatError(f"segment kind must be one of {', '.join(KINDS)}, found {self.kind!r}")
        rows = tuple(_floats(r, f"<{self.kind}> Conf {i + 1}") for i, r in enumerate(self.confs))
        for i, r in enumerate(rows):
            if not r:
                raise FormatError(f"<{self.kind}> Conf {i + 1} is empty")
            if len(r) != len(rows[0]):
                raise FormatError(f"<{self.kind}> Conf {i + 1} has {len(r)} numbers, the first Conf "
                                  f"of the block has {len(rows[0])}")
        object.__setattr__(self, "confs", rows)
        objects = (self.objects,) if isinstance(self.objects, str) else tuple(self.objects)
        object.__setattr__(self, "objects", tuple(_name(o, f"<{self.kind}> object") for o in objects))
        if self.kind == "Transit":
            if self.objects or self.robot is not None or self.link is not None:
                raise FormatError("a <Transit> carries no object, robot or link")
            return
        if self.kind == "Transfer" and len(self.objects) != 1:
            raise FormatError(f"a <Transfer> carries exactly one object, found {len(self.objects)}")
        if self.kind == "MultiTransfer" and not self.objects:
            raise FormatError("a <MultiTransfer> carries at least one object")
        object.__setattr__(self, "robot", _index(self.robot, f"<{self.kind}> robot"))
        object.__setattr__(self, "link", _index(self.link, f"<{self.kind}> link"))

    def array(self) -> np.ndarray:
        """The Conf rows as an (m, d) float array ((0, 0) for an empty block)."""
        return np.array(self.confs, dtype=float).reshape(len(self.confs), self.width)

    @property
    def width(self) -> int:
        """Numbers per Conf row (0 for an empty block)."""
        return len(self.confs[0]) if self.confs else 0


@dataclass(frozen=True)
class TaskFile:
    """A whole task file: its name, the initial object poses and the path blocks in order."""

    name: str
    initial_state: tuple[ObjectPose, ...] = ()
    segments: tuple[Segment, ...] = ()

    def __post_init__(self):
        if not isinstance(self.name, str) or _XML_ILLEGAL.search(self.name):
            raise FormatError(f"<Task name>: expected text XML can represent, found {self.name!r}")
        object.__setattr__(self, "initial_state", tuple(self.initial_state))
        object.__setattr__(self, "segments", tuple(self.segments))

    def confs(self) -> np.ndarray:
        """All Conf rows of all blocks, concatenated (blocks must agree on the row length)."""
        rows = [r for s in self.segments for r in s.confs]
        widths = sorted({len(r) for r in rows})
        if len(widths) > 1:
            raise FormatError(f"the blocks have Conf rows of different lengths: {widths}")
        return np.array(rows, dtype=float).reshape(len(rows), widths[0] if rows else 0)


# --------------------------------------------------------------------------- reading

def _err(msg: str, file: str, el, line: int | None = None) -> FormatError:
    return FormatError(msg, file=file, line=line or el.sourceline, element=tag(el))


def _numbers(el, file: str) -> tuple[float, ...]:
    """Whitespace-separated numbers of an element's text (Kautham reads them with `>>`)."""
    if children(el):
        raise _err(f"unexpected element <{tag(children(el)[0])}> inside <{tag(el)}>", file,
                   children(el)[0])
    text = el.text or ""
    out = []
    for m in _TOKEN.finditer(text):
        tok = m.group()
        line = (el.sourceline or 0) + text.count("\n", 0, m.start()) or None
        if not NUMBER.fullmatch(tok):
            raise _err(f"expected a number, found {tok!r}", file, el, line)
        value = float(tok)
        if not abs(value) <= MAX_NUMBER:
            raise _err(f"number {tok!r} is out of range (at most {MAX_NUMBER:g} in size)", file, el, line)
        out.append(value)
    return tuple(out)


def _int_attr(el, name: str, file: str, minimum: int = 0) -> int:
    text = el.get(name)
    if text is None or not text.strip():
        raise _err(f"missing attribute '{name}'", file, el)
    if not _INT.fullmatch(text) or int(text) < minimum:
        raise _err(f"attribute '{name}': expected an integer >= {minimum}, found {text!r}", file, el)
    return int(text)


def _name_attr(el, name: str, file: str) -> str:
    text = el.get(name)
    if text is None or not text.strip():
        raise _err(f"missing attribute '{name}'", file, el)
    return text


def _parse_object(el, file: str) -> ObjectPose:
    name = _name_attr(el, "object", file)
    pose = _numbers(el, file)
    if len(pose) != 7:
        raise _err(f"<Object object={name!r}>: expected 7 numbers (x y z ax ay az angle), found "
                   f"{len(pose)}", file, el)
    return ObjectPose(name, pose, el.sourceline)


def _parse_initialstate(el, file: str, seen: dict[str, int] | None = None) -> list[ObjectPose]:
    out = []
    seen = {} if seen is None else seen
    for c in children(el):
        if c.tag != "Object":
            raise _err(f"unexpected element <{tag(c)}> in <Initialstate> (expected <Object>)", file, c)
        obj = _parse_object(c, file)
        if obj.name in seen:
            raise _err(f"<Object object={obj.name!r}> is placed twice (first at line {seen[obj.name]})", file, c)
        seen[obj.name] = c.sourceline
        out.append(obj)
    return out


def _parse_conf(el, file: str) -> tuple[float, ...]:
    row = _numbers(el, file)
    if not row:
        raise _err("empty <Conf>", file, el)
    return row


def _parse_segment(el, file: str) -> Segment:
    kind = tag(el)
    objects: tuple[str, ...] = ()
    robot = link = None
    if kind == "Transfer":
        objects = (_name_attr(el, "object", file),)
    elif kind == "MultiTransfer":
        k = _int_attr(el, "numobjects", file, minimum=1)
        objects = tuple(_name_attr(el, f"object{i}", file) for i in range(1, k + 1))
        extra = sorted(a for a in el.attrib if re.fullmatch(r"object\d+", a) and not 1 <= int(a[6:]) <= k)
        if extra:
            raise _err(f"attribute '{extra[0]}' beyond numobjects=\"{k}\" (object1 to object{k})", file, el)
        twice = next((o for o in objects if objects.count(o) > 1), None)
        if twice is not None:
            raise _err(f"object '{twice}' is carried twice", file, el)
    if kind != "Transit":
        robot, link = _int_attr(el, "robot", file), _int_attr(el, "link", file)
    rows, confs = [], []
    for c in children(el):
        if c.tag != "Conf":
            raise _err(f"unexpected element <{tag(c)}> in <{kind}> (expected <Conf>)", file, c)
        rows.append(_parse_conf(c, file))
        confs.append(c)
    widths = [len(r) for r in rows]
    if len(set(widths)) > 1:                 # blame the rows of a width the block's others lack
        usual = max(set(widths), key=lambda w: (widths.count(w), -widths.index(w)))
        k = next(i for i, w in enumerate(widths) if w != usual)
        n = widths.count(usual)
        others = f"the other <Conf> of this <{kind}> has" if n == 1 else f"{n} other <Conf> rows of this <{kind}> have"
        raise _err(f"<Conf> has {widths[k]} numbers, {others} {usual}", file, confs[k])
    return Segment(kind, tuple(rows), objects, robot, link, el.sourceline)


def _parse_task(root, file: str) -> TaskFile:
    if tag(root) != "Task":
        raise _err(f"expected root element <Task>, found <{tag(root)}>", file, root)
    initial: list[ObjectPose] = []
    placed: dict[str, int] = {}
    segments: list[Segment] = []
    for c in children(root):
        if c.tag == "Initialstate":
            initial.extend(_parse_initialstate(c, file, placed))
        elif c.tag in KINDS:
            segments.append(_parse_segment(c, file))
        else:
            raise _err(f"unexpected element <{tag(c)}> in <Task> (expected Initialstate, "
                       f"{', '.join(KINDS)}; Kautham's GUI would silently skip it)", file, c)
    return TaskFile(root.get("name") or "", tuple(initial), tuple(segments))


def read_taskfile(path: str | Path) -> TaskFile:
    """Read a Kautham task file; malformed files raise FormatError naming file and line."""
    return _parse_task(parse_xml(path, "task file"), str(path))


# --------------------------------------------------------------------------- writing

def _attr(value: str) -> str:
    return ('"' + value.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
            .replace('"', "&quot;").replace("\t", "&#9;").replace("\n", "&#10;")
            .replace("\r", "&#13;") + '"')


def _nums(values) -> str:
    return " " + " ".join(repr(float(v)) for v in values) + "  "


def _write_object(obj: ObjectPose) -> str:
    return f"\t\t<Object object={_attr(obj.name)}>{_nums(obj.pose)}</Object>\n"


def _write_initialstate(objects) -> str:
    if not objects:
        return ""
    return "\t<Initialstate>\n" + "".join(_write_object(o) for o in objects) + "\t</Initialstate>\n"


def _write_conf(row) -> str:
    return f"\t\t<Conf>{_nums(row)}</Conf>\n"


def _write_segment(seg: Segment) -> str:
    if seg.kind == "Transit":
        head = "<Transit>"
    elif seg.kind == "Transfer":
        head = f"<Transfer object={_attr(seg.objects[0])} robot=\"{seg.robot}\" link=\"{seg.link}\">"
    else:
        objs = " ".join(f"object{i}={_attr(o)}" for i, o in enumerate(seg.objects, 1))
        head = (f"<MultiTransfer numobjects=\"{len(seg.objects)}\" {objs} robot=\"{seg.robot}\" "
                f"link=\"{seg.link}\">")
    return f"\t{head}\n" + "".join(_write_conf(r) for r in seg.confs) + f"\t</{seg.kind}>\n"


def _write_task(task: TaskFile) -> str:
    return ('<?xml version="1.0"?>\n' + f"<Task name= {_attr(task.name)} >\n"
            + _write_initialstate(task.initial_state)
            + "".join(_write_segment(s) for s in task.segments) + "</Task>")


def taskfile_to_string(task: TaskFile) -> str:
    """The task file text, in the layout Kautham/ktmpb write (no newline after </Task>)."""
    return _write_task(task)


def write_taskfile(path: str | Path, task: TaskFile, *, force: bool = False) -> Path:
    """Write a task file atomically; an existing file is replaced only with `force`."""
    return atomic_write_text(path, taskfile_to_string(task), force=force)


__all__ = ["KINDS", "ObjectPose", "Segment", "TaskFile", "read_taskfile", "taskfile_to_string",
           "write_taskfile"]
