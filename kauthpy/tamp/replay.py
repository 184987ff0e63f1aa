"""Replay a task file (ours or Kautham's) against a problem and check every Conf and every edge.

The rules are those of Kautham's GUI replay (kautham-formats.md §6.3): obstacles start at their
problem poses, then the tampconfig's <Initial> poses (when one is given), then the task file's
<Initialstate>; a <Transfer> (or <MultiTransfer>) attaches its objects at its first Conf, where they
stand then, and detaches them at its last Conf, so each object is left where the link put it.

Each block is checked with kauthpy's independent path validator (kauthpy.motion.validate) at the
problem planner's edge resolution ("default": kauthpy's, "kautham": Kautham's coarser rule), with the
carried objects attached. Kautham's Confs carry no control-file marker, so a block's layout (which
robots have their base in the row) is read from its Conf width; when several layouts have that width,
the ones of the tampconfig's control files come first. Between two blocks the robot must not jump: a
jump is reported as a warning with its size, and when both blocks share a layout the joining edge is
checked like any other.
"""

from __future__ import annotations

import copy
import os
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from ..errors import KauthpyError, QueryError
from ..fileio import regular
from ..formats.controls_xml import parse_controls
from ..formats.taskfile_xml import TaskFile, read_taskfile
from ..model.controls import from_spec
from ..model.problem import Problem, load_problem
from .motion_service import (Flags, WorldPool, axis_angle_pose, conf_width, flags_of, layouts_for_width,
                             link_frame, physical_key, pose_to_matrix_from, quat_pose, stage)

JUMP_TOLERANCE = 1e-4        # physical change (m, rad, quaternion) below which two blocks join
BOUNDS_TOLERANCE = 1e-6      # a value this close outside its bound is float rounding, checked at the bound
QUATERNION_TOLERANCE = 1e-5  # a base quaternion whose norm is this close to 1 is renormalized (float32 rows)
MAX_ISSUES_PER_BLOCK = 5


@dataclass(frozen=True)
class ReplayIssue:
    """One finding: block index (0-based), Conf or edge index in the block, where along it, and why."""

    level: str                  # "error" | "warning"
    kind: str                   # collision, bounds, nonfinite, shape, attach, junction, jump, pose
    block: int | None
    index: int | None = None    # Conf index (t == 0) or edge index -> index + 1 (0 < t < 1)
    t: float = 0.0
    message: str = ""
    mismatch: bool = False      # the task file does not fit the problem (bad input, not a bad path)
    line: int | None = None     # the task file's line of the block or <Object> it is about

    def where(self) -> str:
        """'block 3 (Transfer), edge 4-5 at t=0.25' and the like."""
        if self.block is None:
            return "task file"
        s = f"block {self.block + 1}"
        if self.index is not None:
            s += f", Conf {self.index + 1}" if self.t == 0 else f", edge {self.index + 1}-{self.index + 2} at t={self.t:.3f}"
        return s

    def __str__(self) -> str:
        return f"{self.where()}: {self.message}"


@dataclass
class BlockReport:
    """What one block held and how it was checked."""

    index: int
    kind: str
    objects: tuple[str, ...]
    confs: int
    width: int
    flags: Flags | None
    samples: int = 0
    errors: int = 0
    line: int | None = None

    def to_dict(self) -> dict:
        return {"index": self.index + 1, "kind": self.kind, "objects": list(self.objects), "confs": self.confs,
                "width": self.width, "base_in_row": None if self.flags is None else list(self.flags),
                "samples": self.samples, "errors": self.errors, "line": self.line}


@dataclass
class ReplayReport:
    """The verdict on a whole task file: ok only when no block, edge, junction or attachment fails."""

    file: str
    blocks: list[BlockReport] = field(default_factory=list)
    issues: list[ReplayIssue] = field(default_factory=list)
    resolution: str = "default"
    time: float = 0.0
    final_poses: dict[str, tuple[float, ...]] = field(default_factory=dict)

    @property
    def errors(self) -> list[ReplayIssue]:
        return [i for i in self.issues if i.level == "error"]

    @property
    def warnings(self) -> list[ReplayIssue]:
        return [i for i in self.issues if i.level == "warning"]

    @property
    def ok(self) -> bool:
        return not self.errors

    @property
    def mismatched(self) -> list[ReplayIssue]:
        """The errors that say the task file does not fit the problem (unknown objects, links, widths)."""
        return [i for i in self.errors if i.mismatch]

    @property
    def samples(self) -> int:
        return sum(b.samples for b in self.blocks)

    def summary(self) -> str:
        """One line: verdict, blocks, Confs and samples checked."""
        confs = sum(b.confs for b in self.blocks)
        n, b = len(self.errors), len(self.blocks)
        verdict = "valid" if self.ok else f"INVALID ({n} error{'' if n == 1 else 's'})"
        return (f"{verdict}: {b} block{'' if b == 1 else 's'}, {confs} Confs, {self.samples} configurations "
                f"checked at the {self.resolution} resolution in {self.time:.2f} s")

    def to_dict(self) -> dict:
        return {"file": self.file, "ok": self.ok, "resolution": self.resolution, "time": round(self.time, 4),
                "samples": self.samples, "blocks": [b.to_dict() for b in self.blocks],
                "errors": [dict(block=None if i.block is None else i.block + 1, kind=i.kind, where=i.where(),
                                message=i.message, mismatch=i.mismatch) for i in self.errors],
                "warnings": [dict(block=None if i.block is None else i.block + 1, kind=i.kind, where=i.where(),
                                  message=i.message) for i in self.warnings]}


# --------------------------------------------------------------------------- helpers

def _shadow(problem: Problem, flags: Flags) -> Problem:
    s = copy.copy(problem)
    s.robot_controls = copy.copy(problem.robot_controls)
    s.robot_controls.se3 = list(flags)
    return s


def motion_problem_for(problem: Problem, flags: Flags, world, first, last):
    """A MotionProblem with the robots laid out by `flags`, checking with `world` (for validate_path)."""
    from ..motion.problem import MotionProblem
    from ..planning import robot_layouts

    robots = robot_layouts(_shadow(problem, flags))
    return MotionProblem(robots=robots, num_controls=1, controls_to_conf=lambda c: np.asarray(first),
                         is_valid=world.is_valid, init=np.asarray(first, float), goal=np.asarray(last, float),
                         is_valid_batch=world.is_valid_batch)


def block_resolution(problem: Problem, flags: Flags, mode: str = "default", planner: str | None = None):
    """The edge resolution the problem's planner would use in this layout (or `planner`'s, with the
    file's parameters it has too, as `kauthpy plan --planner` runs it)."""
    from ..motion.params import resolve_params
    from ..motion.registry import get_planner
    from ..motion.space import Layout, edge_resolution
    from ..planning import inherited_params, robot_layouts

    layout = Layout(robot_layouts(_shadow(problem, flags)))
    name = planner or problem.planner.name
    try:
        entry = get_planner(name)
        import warnings

        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            p = resolve_params(name, inherited_params(problem, name)[0], strict=False)
        rng, rule = p.get("Range"), entry.range_rule
    except KauthpyError:
        rng, rule = None, False
    return edge_resolution(layout, mode=mode, range_value=rng, range_rule=rule), layout


def flags_of_file(problem: Problem, path: str | Path, prev: Flags | None = None) -> Flags:
    """The SE3 layout a control file gives the problem's robots."""
    keep = list(prev) if prev is not None else list(problem.robot_controls.se3)
    return flags_of(from_spec(parse_controls(problem.control_file(path)), problem.robots, keep))


def _describe(world, row) -> str:
    from ..planning import describe_collision

    return describe_collision(world, row)


# --------------------------------------------------------------------------- replay

def replay_task(task: TaskFile, problem: Problem, *, initial_poses: Mapping[str, Sequence[float]] | None = None,
                control_files: Sequence[str | None] | None = None, prefer: Sequence[Flags] = (),
                resolution: str = "default", pool: WorldPool | None = None, file: str = "",
                planner: str | None = None) -> ReplayReport:
    """Replay `task` on `problem` (see the module docstring); `initial_poses` are axis-angle poses;
    edges at the resolution of `planner` (see block_resolution), else of the problem's."""
    t0 = time.perf_counter()
    report = ReplayReport(file, resolution=resolution)
    own = pool is None
    pool = pool or WorldPool(problem)
    try:
        _replay(task, problem, initial_poses or {}, control_files, list(prefer), resolution, pool, report, planner)
    finally:
        if own:
            pool.close()
    report.time = time.perf_counter() - t0
    return report


def _replay(task, problem, initial_poses, control_files, prefer, resolution, pool, report, planner=None) -> None:
    from ..motion.validate import validate_path

    names = {b.name for b in problem.obstacles}
    poses: dict[str, np.ndarray] = {}
    for src, items in (("tampconfig", ((name, pose, None) for name, pose in initial_poses.items())),
                       ("task file", ((o.name, o.pose, o.line) for o in task.initial_state))):
        for name, pose, line in items:
            if name not in names:
                report.issues.append(ReplayIssue("error", "pose", None, mismatch=True, line=line, message=(
                    f"the {src} places obstacle '{name}', which the problem does not have (known: "
                    f"{', '.join(sorted(names))})")))
                return                          # the file does not fit the problem: nothing to replay
            q = quat_pose(pose)
            if src == "task file" and name in poses and not np.allclose(poses[name], q, atol=1e-6):
                report.issues.append(ReplayIssue("warning", "pose", None, message=(
                    f"the task file's <Initialstate> puts {name} at {tuple(round(v, 4) for v in pose)}, "
                    "the tampconfig elsewhere; the task file wins")))
            poses[name] = q
    for seg in task.segments:
        for obj in seg.objects:
            if obj not in names:
                continue
            if obj not in poses:
                poses[obj] = np.concatenate([problem.obstacle(obj).home])
    if not any(seg.confs for seg in task.segments):
        report.issues.append(ReplayIssue("warning", "shape", None, message=(     # e.g. a goal true at the start
            "no block holds a Conf: nothing was replayed" if task.segments else
            "the task file has no <Transit>, <Transfer> or <MultiTransfer>: nothing was replayed")))
    prev: tuple[Flags, np.ndarray] | None = None
    prev_flags: Flags | None = None
    for b, seg in enumerate(task.segments):
        width = seg.width
        rep = BlockReport(b, seg.kind, seg.objects, len(seg.confs), width, None, line=seg.line)
        report.blocks.append(rep)
        if not seg.confs:
            report.issues.append(ReplayIssue("warning", "shape", b, message=f"<{seg.kind}> has no Conf"))
            continue
        flags = None
        cf = control_files[b] if control_files is not None and b < len(control_files) else None
        if cf:
            try:
                flags = flags_of_file(problem, cf, prev_flags)
            except KauthpyError:
                flags = None
        if flags is None or conf_width(problem, flags) != width:
            options = layouts_for_width(problem, width, prefer)
            if not options:
                widths = sorted({conf_width(problem, f) for f in layouts_for_width_all(problem)} - {0})
                report.issues.append(ReplayIssue("error", "shape", b, mismatch=True, line=seg.line, message=(
                    f"its Confs have {width} numbers; a Conf of this problem has "
                    f"{' or '.join(map(str, widths))} (with or without the robots' bases)")))
                rep.errors += 1
                return
            flags = options[0]
        rep.flags = flags
        prev_flags = flags
        rows = seg.array()
        world = pool.get(flags)
        res, layout = block_resolution(problem, flags, resolution, planner)
        rows, nudged = _snap_to_bounds(layout, rows)
        broken = _broken_quaternion(layout, rows)
        if broken is not None:
            k, norm = broken
            report.issues.append(ReplayIssue("error", "shape", b, k, mismatch=True, line=seg.line, message=(
                f"a base quaternion has norm {norm:.6g}, not 1 (Conf rows hold unit quaternions qx qy qz qw)")))
            rep.errors += 1
            return
        if nudged:
            report.issues.append(ReplayIssue("warning", "bounds", b, message=(
                f"{nudged} value(s) lie outside their bounds by at most {BOUNDS_TOLERANCE:g}, or are base "
                f"quaternions off unit length by at most {QUATERNION_TOLERANCE:g} (float32 rounding, as in "
                "Kautham's ROS-written task files); they were checked on the bound / renormalized")))
        # the junction with the previous block
        if prev is not None:
            jump = _jump(problem, prev, (flags, rows[0]))
            if jump > JUMP_TOLERANCE:
                report.issues.append(ReplayIssue("warning", "jump", b, 0, message=(
                    f"the robot jumps by {jump:.4g} (largest change of a base coordinate or joint) between "
                    f"the last Conf of block {b} and the first Conf of this block")))
                if prev[0] == flags:
                    stage(world, problem, flags, prev[1], poses, {})
                    mp = motion_problem_for(problem, flags, world, prev[1], rows[0])
                    with world.pybullet_only():
                        fails = validate_path(mp, np.vstack([prev[1], rows[0]]), res)
                    rep.samples += _samples(mp, np.vstack([prev[1], rows[0]]), res)
                    if fails:
                        f = fails[0]
                        row = _sample(mp, np.vstack([prev[1], rows[0]]), f)
                        report.issues.append(ReplayIssue("error", "junction", b, 0, message=(
                            f"the jump from block {b} into this block passes through a {f.reason} "
                            f"({_describe(world, row) if f.reason == 'collision' else 'out of bounds'})")))
                        rep.errors += 1
        # attach at the first Conf
        carried: dict[str, tuple[int, int, np.ndarray]] = {}
        if seg.kind != "Transit":
            for obj in seg.objects:
                if obj not in poses:
                    report.issues.append(ReplayIssue("error", "attach", b, 0, mismatch=True, line=seg.line, message=(
                        f"<{seg.kind}> carries '{obj}', which the problem has no obstacle for")))
                    rep.errors += 1
                    return
                try:
                    frame = link_frame(problem, flags, rows[0], seg.robot, seg.link)
                except QueryError as exc:
                    report.issues.append(ReplayIssue("error", "attach", b, 0, mismatch=True, line=seg.line,
                                                     message=exc.message))
                    rep.errors += 1
                    return
                carried[obj] = (seg.robot, seg.link, np.linalg.inv(frame) @ _matrix(poses[obj]))
        free = {o: p for o, p in poses.items() if o not in carried}
        try:
            stage(world, problem, flags, rows[0], free, carried)
        except QueryError as exc:
            report.issues.append(ReplayIssue("error", "attach", b, 0, message=(
                f"cannot attach at the first Conf: {exc.message}")))
            rep.errors += 1
            stage(world, problem, flags, rows[0], poses, {})
            carried = {}
        mp = motion_problem_for(problem, flags, world, rows[0], rows[-1])
        with world.pybullet_only():        # pybullet alone: a second implementation of every check
            fails = validate_path(mp, rows, res)
        rep.samples += _samples(mp, rows, res)
        for f in fails[:MAX_ISSUES_PER_BLOCK]:
            row = _sample(mp, rows, f)
            what = {"collision": "collision", "bounds": "out of bounds", "nonfinite": "not a finite number",
                    "shape": "wrong shape"}.get(f.reason, f.reason)
            detail = f": {_describe(world, row)}" if f.reason == "collision" else ""
            report.issues.append(ReplayIssue("error", f.reason, b, f.index, f.t, f"{what}{detail}"))
        if len(fails) > MAX_ISSUES_PER_BLOCK:
            report.issues.append(ReplayIssue("error", fails[0].reason, b, None, message=(
                f"and {len(fails) - MAX_ISSUES_PER_BLOCK} more invalid configurations in this block")))
        rep.errors += len(fails)
        # detach at the last Conf: the objects stay where the link left them
        for obj, (robot, link, rel) in carried.items():
            poses[obj] = pose_to_matrix_from(link_frame(problem, flags, rows[-1], robot, link) @ rel)
        prev = (flags, rows[-1])
    report.final_poses = {o: axis_angle_pose(p) for o, p in poses.items()}


def _snap_to_bounds(layout, rows: np.ndarray) -> tuple[np.ndarray, int]:
    """Rows with values at most BOUNDS_TOLERANCE outside their OMPL bounds moved onto the bound; the count."""
    lo, hi = np.asarray(layout.lo, float), np.asarray(layout.hi, float)
    idx = np.flatnonzero(np.isfinite(lo) & np.isfinite(hi))
    if not idx.size or rows.shape[1] != lo.size:
        return rows, 0
    sub = rows[:, idx]
    low = (sub < lo[idx]) & (sub >= lo[idx] - BOUNDS_TOLERANCE)
    high = (sub > hi[idx]) & (sub <= hi[idx] + BOUNDS_TOLERANCE)
    n = int(low.sum() + high.sum())
    if n:
        rows = rows.copy()
        sub = np.where(low, lo[idx], np.where(high, hi[idx], sub))
        rows[:, idx] = sub
    for q in np.asarray(layout.quat_idx, dtype=int).reshape(-1, 4):
        norm = np.linalg.norm(rows[:, q], axis=1)
        fix = (np.abs(norm - 1.0) > 1e-12) & (np.abs(norm - 1.0) <= QUATERNION_TOLERANCE)
        if fix.any():
            rows = rows.copy() if not n else rows
            rows[np.ix_(fix, q)] = rows[np.ix_(fix, q)] / norm[fix, None]
            n += int(fix.sum())
    return rows, n


def _broken_quaternion(layout, rows: np.ndarray) -> tuple[int, float] | None:
    """(row index, norm) of the first base quaternion off unit length beyond QUATERNION_TOLERANCE."""
    for q in np.asarray(layout.quat_idx, dtype=int).reshape(-1, 4):
        norm = np.linalg.norm(rows[:, q], axis=1)
        bad = np.flatnonzero(~(np.abs(norm - 1.0) <= QUATERNION_TOLERANCE))
        if bad.size:
            return int(bad[0]), float(norm[bad[0]])
    return None


def layouts_for_width_all(problem: Problem) -> list[Flags]:
    """Every SE3 layout of the problem's robots."""
    n = len(problem.robots)
    return [tuple(bool(m >> (n - 1 - i) & 1) for i in range(n)) for m in range(1 << n)]


def _matrix(qpose) -> np.ndarray:
    from ..model.se3 import pose_to_matrix

    return pose_to_matrix(np.asarray(qpose, float))


def _jump(problem: Problem, a: tuple[Flags, np.ndarray], b: tuple[Flags, np.ndarray]) -> float:
    ka, kb = physical_key(problem, *a), physical_key(problem, *b)
    return float(np.max(np.abs(ka - kb))) if ka.size else 0.0


def _samples(mp, rows: np.ndarray, res) -> int:
    from ..motion.space import Layout
    from ..motion.validate import _leaf_lengths, edge_segments

    layout = Layout(mp.robots)
    lengths, _ = _leaf_lengths(layout, res)
    return len(rows) + sum(max(n - 1, 0) for n in edge_segments(layout, np.asarray(rows, float), lengths))


def _sample(mp, rows: np.ndarray, f) -> np.ndarray:
    from ..motion.space import Layout

    if f.index < 0:
        return rows[0]
    if f.t == 0 or f.index + 1 >= len(rows):
        return rows[min(f.index, len(rows) - 1)]
    return Layout(mp.robots).interpolate(rows[f.index], rows[f.index + 1], np.array([f.t]))[0]


# --------------------------------------------------------------------------- files

def config_layouts(problem: Problem, config) -> list[Flags]:
    """The SE3 layouts of the control files a tampconfig names (initial robot file first)."""
    out: list[Flags] = []
    names = [r.control_file for r in config.robots] + [e.cont for e in config.entries if e.cont]
    for e in config.entries:
        for c in e.extra:
            if c.tag.casefold().endswith("cont") and c.text.strip():
                names.append(c.text.strip())
    for name in dict.fromkeys(names):
        path = config.resolve_control(name)
        if path is None:
            continue
        try:
            f = flags_of_file(problem, path)
        except KauthpyError:
            continue
        if f not in out:
            out.append(f)
    return out


def replay_file(taskfile: str | Path, *, problem: str | Path | None = None, tampconfig: str | Path | None = None,
                models: tuple = (), resolution: str = "default", planner: str | None = None) -> ReplayReport:
    """Read a task file and replay it against a problem file or a tampconfig (which names the problem)."""
    task = read_taskfile(taskfile)
    initial: dict[str, tuple[float, ...]] = {}
    prefer: list[Flags] = []
    if tampconfig is not None:
        from ..formats.tampconfig_xml import parse_tampconfig

        cfg = parse_tampconfig(tampconfig)
        kpath = cfg.files.kautham.path
        if problem is None:
            if kpath is None or not regular(kpath):
                raise KauthpyError(f"the tampconfig's Kautham problem {cfg.files.kautham.text!r} is not found "
                                   f"({kpath})", file=str(tampconfig), line=cfg.files.kautham.line,
                                   element="kautham")
            problem = kpath
        prob = load_problem(problem, models)
        initial = {o.kthname: o.pose for o in cfg.objects}
        prefer = config_layouts(prob, cfg)
    elif problem is not None:
        prob = load_problem(problem, models)
    else:
        raise KauthpyError("replaying a task file needs its problem (--problem) or its tampconfig (--tampconfig)")
    prefer.append(flags_of(prob.robot_controls))
    return replay_task(task, prob, initial_poses=initial, prefer=prefer, resolution=resolution,
                       file=os.fspath(taskfile), planner=planner)


__all__ = ["BlockReport", "ReplayIssue", "ReplayReport", "block_resolution", "config_layouts", "replay_file",
           "replay_task"]
