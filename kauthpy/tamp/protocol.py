"""The action-plugin API: what a plugin's `refine(ctx)` receives and what it yields (docs/actions.md).

Imports neither pybullet nor ompl: a plugin talks to motion planning only through `MotionService`.
Poses are Kautham object poses, 7 numbers x y z ax ay az θ (axis-angle, as `<Initial><Object>` and a
task file's `<Initialstate>`). Controls are normalized control vectors of one control file.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field
from enum import Enum
from pathlib import Path
from types import MappingProxyType
from typing import Callable, Iterable, Iterator, Mapping, Protocol, Sequence, runtime_checkable

import numpy as np

from ..errors import KauthpyError
from ..formats.tampconfig_xml import ActionEntry, Issue, TampConfigSpec
from ..task.plan import GroundAction        # one plan step: name and args, lower case

Pose7 = tuple[float, ...]
Controls = tuple[float, ...]

__all__ = ["Action", "ActionContext", "ActionEntry", "ActionPluginSpec", "ActionResult", "ActionStatus",
           "Controls", "GroundAction", "Issue", "Motion", "MotionService", "Pose7", "Segment",
           "TampConfigSpec", "WorldChange", "WorldState"]


def _floats(values, what: str, n: int | None = None) -> tuple[float, ...]:
    if isinstance(values, (str, bytes)):
        raise KauthpyError(f"{what}: expected numbers, found the text {values!r}")
    try:
        out = tuple(float(v) for v in np.asarray(values, dtype=float).ravel())
    except (TypeError, ValueError):
        raise KauthpyError(f"{what}: expected numbers, found {values!r}") from None
    if not all(math.isfinite(v) for v in out):
        raise KauthpyError(f"{what}: expected finite numbers, found {out!r}")
    if n is not None and len(out) != n:
        raise KauthpyError(f"{what}: expected {n} numbers, found {len(out)}")
    return out


def _rows(values, what: str) -> tuple[tuple[float, ...], ...]:
    arr = np.asarray(values, dtype=float)
    if arr.ndim != 2 or arr.shape[0] == 0 or arr.shape[1] == 0:
        raise KauthpyError(f"{what}: expected an (m, d) array with m, d >= 1, found shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise KauthpyError(f"{what}: expected finite numbers")
    return tuple(tuple(float(v) for v in row) for row in arr)


def _index(value, what: str) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 0:
        raise KauthpyError(f"{what}: expected an integer >= 0, found {value!r}")
    return int(value)


# --------------------------------------------------------------------------- world

@dataclass(frozen=True)
class WorldChange:
    """A change a refined action makes to the world: 'attach', 'detach' or 'set_pose' of one object."""

    kind: str
    object: str
    robot: int | None = None
    link: int | None = None
    pose: Pose7 | None = None

    def __post_init__(self):
        if self.kind not in ("attach", "detach", "set_pose"):
            raise KauthpyError(f"WorldChange kind must be attach, detach or set_pose, found {self.kind!r}")
        if not isinstance(self.object, str) or not self.object:
            raise KauthpyError(f"WorldChange object: expected a Kautham obstacle name, found {self.object!r}")
        if self.kind == "attach":
            object.__setattr__(self, "robot", _index(self.robot, "attach robot"))
            object.__setattr__(self, "link", _index(self.link, "attach link"))
        if self.kind == "set_pose" and self.pose is None:
            raise KauthpyError("set_pose needs a pose")
        if self.pose is not None:
            object.__setattr__(self, "pose", _floats(self.pose, f"pose of {self.object}", 7))

    @classmethod
    def attach(cls, obj: str, robot: int, link: int) -> "WorldChange":
        """Attach object `obj` to link `link` of robot `robot` (indices as in the Kautham problem)."""
        return cls("attach", obj, robot, link)

    @classmethod
    def detach(cls, obj: str, pose: Sequence[float] | None = None) -> "WorldChange":
        """Release `obj`, optionally leaving it at `pose` (x y z ax ay az θ)."""
        return cls("detach", obj, pose=None if pose is None else tuple(pose))

    @classmethod
    def set_pose(cls, obj: str, pose: Sequence[float]) -> "WorldChange":
        """Move a free object to `pose` (x y z ax ay az θ)."""
        return cls("set_pose", obj, pose=tuple(pose))


def _frozen(d: Mapping | None = None) -> Mapping:
    return MappingProxyType(dict(d or {}))


@dataclass(frozen=True)
class WorldState:
    """The world at the start of a step: object poses, attachments and the current robot controls."""

    object_poses: Mapping[str, Pose7] = field(default_factory=_frozen, hash=False)
    attachments: Mapping[str, tuple[int, int]] = field(default_factory=_frozen, hash=False)
    controls: Controls | None = None
    control_file: str | None = None
    conf: tuple[float, ...] | None = None

    def __post_init__(self):
        object.__setattr__(self, "object_poses", _frozen(
            {k: _floats(v, f"pose of {k}", 7) for k, v in dict(self.object_poses).items()}))
        object.__setattr__(self, "attachments", _frozen(
            {k: (_index(v[0], f"robot of {k}"), _index(v[1], f"link of {k}"))
             for k, v in dict(self.attachments).items()}))
        if self.controls is not None:
            object.__setattr__(self, "controls", _floats(self.controls, "controls"))
        if self.conf is not None:
            object.__setattr__(self, "conf", _floats(self.conf, "conf"))
        if self.control_file is not None:
            object.__setattr__(self, "control_file", str(self.control_file))

    @classmethod
    def from_config(cls, config: TampConfigSpec, robot: int = 0) -> "WorldState":
        """The initial state of a tampconfig: <Initial> object poses (by kthname) and robot controls."""
        poses = {o.kthname: o.pose for o in config.objects}
        if not config.robots:
            return cls(poses)
        r = config.robots[robot]
        path = config.resolve_control(r.control_file)
        return cls(poses, {}, r.controls, str(path) if path else r.control_file)

    def held_by(self, robot: int) -> tuple[str, ...]:
        """The objects attached to robot `robot`, in attachment order."""
        return tuple(o for o, (r, _) in self.attachments.items() if r == robot)

    def apply(self, result: "ActionResult") -> "WorldState":
        """The state after an accepted result: the last segment's end controls/conf, then its changes."""
        controls, control_file, conf = self.controls, self.control_file, self.conf
        for seg in result.segments:
            conf = seg.confs[-1]
            if seg.controls is not None:
                controls = seg.controls[-1]
            if seg.control_file is not None:
                control_file = seg.control_file
        poses, att = dict(self.object_poses), dict(self.attachments)
        for ch in result.changes:
            if ch.kind == "attach":
                if ch.object in att:
                    raise KauthpyError(f"cannot attach {ch.object}: it is already attached to robot "
                                       f"{att[ch.object][0]} link {att[ch.object][1]}")
                att[ch.object] = (ch.robot, ch.link)
            elif ch.kind == "detach":
                if att.pop(ch.object, None) is None:
                    raise KauthpyError(f"cannot detach {ch.object}: it is not attached")
            if ch.pose is not None:
                poses[ch.object] = ch.pose
        return WorldState(poses, att, controls, control_file, conf)


# --------------------------------------------------------------------------- motion

@dataclass(frozen=True, eq=False)
class Motion:
    """What MotionService.plan returns: the path as configuration rows (a task file's <Conf> rows)."""

    confs: np.ndarray
    solved: bool
    message: str = ""
    controls: np.ndarray | None = None
    control_file: str | None = None
    time: float | None = None

    def __post_init__(self):
        confs = np.asarray(self.confs, dtype=float)
        object.__setattr__(self, "confs", confs.reshape(len(confs), -1) if confs.size else
                           np.zeros((0, 0)))
        if self.controls is not None:
            c = np.asarray(self.controls, dtype=float)
            object.__setattr__(self, "controls", c.reshape(len(c), -1) if c.size else np.zeros((0, 0)))


@runtime_checkable
class MotionService(Protocol):
    """Motion planning as a plugin sees it; the pipeline keeps it in step with the WorldState."""

    def plan(self, goal_controls: Sequence[float], *, control_file: str | Path | None = None,
             init_controls: Sequence[float] | None = None, time_limit: float | None = None,
             attached: Mapping[str, tuple[int, int]] | None = None) -> Motion:
        """Plan to `goal_controls` in `control_file` (None: the current one), from `init_controls`
        (None: the current controls), carrying `attached` (None: the world's attachments)."""
        ...

    def ik(self, robot: int, link: int, pose: Sequence[float]) -> Controls | None:
        """Controls (current control file) that put `link` of `robot` at `pose`, or None."""
        ...

    def set_control_file(self, path: str | Path) -> None:
        """Load a control file; later calls use it (Kautham's setRobControlsNoQuery)."""
        ...

    def is_valid(self, controls: Sequence[float]) -> bool:
        """True when `controls` (current control file) are inside bounds and collision-free."""
        ...


# --------------------------------------------------------------------------- results

SEGMENT_KINDS = ("Transit", "Transfer")


@dataclass(frozen=True)
class Segment:
    """A piece of the output path: a Transit, or a Transfer of `object` held by `robot` at `link`."""

    kind: str
    confs: tuple[tuple[float, ...], ...]
    object: str | None = None
    robot: int | None = None
    link: int | None = None
    controls: tuple[tuple[float, ...], ...] | None = None
    control_file: str | None = None

    def __post_init__(self):
        if self.kind not in SEGMENT_KINDS:
            raise KauthpyError(f"Segment kind must be Transit or Transfer, found {self.kind!r}")
        object.__setattr__(self, "confs", _rows(self.confs, f"{self.kind} confs"))
        if self.controls is not None:
            rows = _rows(self.controls, f"{self.kind} controls")
            if len(rows) != len(self.confs):
                raise KauthpyError(f"{self.kind}: {len(rows)} control rows for {len(self.confs)} confs")
            object.__setattr__(self, "controls", rows)
        if self.control_file is not None:
            object.__setattr__(self, "control_file", str(self.control_file))
        if self.kind == "Transit":
            if self.object is not None or self.robot is not None or self.link is not None:
                raise KauthpyError("a Transit carries no object, robot or link")
            return
        if not isinstance(self.object, str) or not self.object:
            raise KauthpyError(f"a Transfer needs the Kautham name of the object, found {self.object!r}")
        object.__setattr__(self, "robot", _index(self.robot, "Transfer robot"))
        object.__setattr__(self, "link", _index(self.link, "Transfer link"))

    @classmethod
    def transit(cls, motion: Motion) -> "Segment":
        """A Transit from a solved Motion."""
        return cls("Transit", motion.confs, controls=motion.controls, control_file=motion.control_file)

    @classmethod
    def transfer(cls, motion: Motion, obj: str, robot: int, link: int) -> "Segment":
        """A Transfer of `obj` (held by `robot` at `link`) from a solved Motion."""
        return cls("Transfer", motion.confs, obj, robot, link, motion.controls, motion.control_file)

    def to_taskfile(self):
        """This segment as a task-file block (kauthpy.formats.taskfile_xml.Segment)."""
        from ..formats.taskfile_xml import Segment as Block

        objects = () if self.object is None else (self.object,)
        return Block(self.kind, self.confs, objects, self.robot, self.link)


class ActionStatus(Enum):
    """How one alternative of a step ended."""

    REFINED = "refined"               # motion found: segments and changes are valid
    NO_MOTION = "no motion"           # this alternative failed (planner, IK, collision); try the next
    NO_ALTERNATIVE = "no alternative"  # nothing more to try for this step
    ERROR = "error"                   # bad input or a bug: the pipeline stops and reports the message


@dataclass(frozen=True)
class ActionResult:
    """One alternative produced by `refine`: a status, path segments, world changes and a message."""

    status: ActionStatus
    segments: tuple[Segment, ...] = ()
    changes: tuple[WorldChange, ...] = ()
    message: str = ""
    alternative: str = ""

    def __post_init__(self):
        status = self.status
        if isinstance(status, str):
            try:
                status = ActionStatus[status.strip().upper().replace(" ", "_")]
            except KeyError:
                raise KauthpyError(f"unknown ActionStatus {self.status!r}") from None
        if not isinstance(status, ActionStatus):
            raise KauthpyError(f"ActionResult status: expected an ActionStatus, found {status!r}")
        object.__setattr__(self, "status", status)
        segs, chs = tuple(self.segments), tuple(self.changes)
        for s in segs:
            if not isinstance(s, Segment):
                raise KauthpyError(f"ActionResult segments: expected Segment, found {type(s).__name__}")
        for c in chs:
            if not isinstance(c, WorldChange):
                raise KauthpyError(f"ActionResult changes: expected WorldChange, found {type(c).__name__}")
        object.__setattr__(self, "segments", segs)
        object.__setattr__(self, "changes", chs)

    @property
    def ok(self) -> bool:
        """True when the status is REFINED."""
        return self.status is ActionStatus.REFINED

    @classmethod
    def refined(cls, segments: Iterable[Segment], changes: Iterable[WorldChange] = (), *,
                alternative: str = "", message: str = "") -> "ActionResult":
        """A refined alternative."""
        return cls(ActionStatus.REFINED, tuple(segments), tuple(changes), message, alternative)

    @classmethod
    def no_motion(cls, message: str, *, alternative: str = "") -> "ActionResult":
        """This alternative has no motion; the pipeline asks for the next one."""
        return cls(ActionStatus.NO_MOTION, message=message, alternative=alternative)

    @classmethod
    def no_alternative(cls, message: str = "") -> "ActionResult":
        """Nothing more to try for this step."""
        return cls(ActionStatus.NO_ALTERNATIVE, message=message)

    @classmethod
    def error(cls, message: str) -> "ActionResult":
        """The step cannot be refined because of bad input; the message says what to fix."""
        return cls(ActionStatus.ERROR, message=message)


# --------------------------------------------------------------------------- context and plugin

@dataclass(frozen=True)
class ActionContext:
    """All a plugin may touch for one step; the world is read-only, changes go into the result."""

    action: GroundAction
    entry: ActionEntry
    world: WorldState
    motion: MotionService
    config: TampConfigSpec
    rng: np.random.Generator = field(default_factory=lambda: np.random.default_rng(0))
    log: logging.Logger = field(default_factory=lambda: logging.getLogger("kauthpy.actions"))
    time_limit: float | None = None

    def control_file(self, name: str | None = None) -> Path:
        """The entry's <Cont> (or `name`) resolved like Kautham; MissingFileError names the entry."""
        name = name if name is not None else self.entry.cont
        if name is None:
            raise self.entry.error("has no <Cont> control file")
        return self.config.require_control(name, line=self.entry.line_of("cont"), element="Cont")


class ActionPluginSpec(Protocol):
    """What a plugin module's ACTION (or each item of ACTIONS) provides."""

    name: str | None                  # the PDDL action it refines; None = the file's stem
    arity: int | None                 # number of PDDL parameters, checked against the domain
    # optional: check(entry, config) -> list[Issue], called by `kauthpy check` for each entry

    def refine(self, ctx: ActionContext) -> Iterator[ActionResult]:
        """Yield one alternative at a time until the pipeline accepts one."""
        ...


@dataclass(frozen=True)
class Action:
    """The simplest ACTION: `ACTION = Action(refine, check=check)`; name defaults to the file stem."""

    refine: Callable[[ActionContext], Iterator[ActionResult]]
    name: str | None = None
    arity: int | None = None
    check: Callable[[ActionEntry, TampConfigSpec], list[Issue]] | None = None
