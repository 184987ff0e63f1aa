"""What the built-in plugins share: where a motion starts, Transit or Transfer, one planned leg.

Not a plugin (discovery skips files that start with `_`); built-ins import it as
`kauthpy.builtin_actions._common`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from kauthpy.model.se3 import axis_angle_from_quat, axis_angle_quat, matrix_to_quat, pose_to_matrix
from kauthpy.tamp.protocol import ActionResult, Issue, Segment


def robot_of(entry) -> int:
    """The entry's <Rob>, 0 when absent."""
    return entry.rob if entry.rob is not None else 0


def where(entry) -> dict:
    """file/line/element keywords of an entry, for Issue.error."""
    return dict(file=entry.file, line=entry.line, element=entry.tag)


def require(entry, *names: str) -> list[Issue]:
    """An error Issue for each missing child: 'Cont', 'Obj', 'Link', 'GoalControls', or any raw child."""
    out = []
    attrs = {"cont": "cont", "obj": "obj", "link": "link", "rob": "rob", "goalcontrols": "goal_controls",
             "initcontrols": "init_controls", "regioncontrols": "region_controls"}
    for name in names:
        key = name.casefold()
        value = getattr(entry, attrs[key]) if key in attrs else entry.child(name)
        if value is None:
            out.append(Issue.error(f"{entry.label()} has no <{name}>", **where(entry)))
    return out


def start(ctx, control_file, init=None) -> tuple[tuple | None, str]:
    """(controls, note): where a motion in `control_file` starts, without a bridge (see begin).

    The current configuration expressed in that control set, when it can be (no jump); else `init` (the
    entry's InitControls, as ktmpb does: the note says the robot jumps there); else the world's current
    controls when `control_file` is the current one. (None, reason) when none of these exists.
    """
    at = getattr(ctx.motion, "controls_at", None)
    name = Path(str(control_file)).name
    if at is not None:
        c = at(control_file)
        if c is not None:
            return tuple(c), ""
    if init is not None:
        note = "" if at is None else (f"starts at InitControls: the current configuration is not reachable in "
                                      f"{name}, so the robot jumps")
        return tuple(init), note
    current = ctx.world.control_file
    if ctx.world.controls is not None and current is not None and Path(current) == Path(control_file):
        return tuple(ctx.world.controls), ""
    return None, f"the current configuration cannot be expressed in {name} and the entry has no <InitControls>"


def begin(ctx, control_file, init=None, robot: int = 0):
    """(controls, segments, note): where a motion in `control_file` starts, and how the robot gets there.

    1. the current configuration expressed in `control_file`: no motion needed;
    2. else `init` (InitControls), reached by a bridge: a motion planned in the control file the robot
       is in now, to the configuration `init` stands for, when that control set can express it (a
       Transfer when the robot holds an object). Kautham's configurations often need this: a base
       control file holds the arm in one posture, an arm control file starts from another;
    3. else `init` with a jump (ktmpb's behaviour; the note says so);
    4. else the current controls when `control_file` is the current one.
    controls is None (with the reason as the note) when there is no start at all.
    """
    c, segments, note, _ = _begin(ctx, control_file, init, robot)
    return c, segments, note


def _begin(ctx, control_file, init, robot):
    """begin's (controls, segments, note), and whether the start is a jump (rule 3)."""
    at = getattr(ctx.motion, "controls_at", None)
    c = at(control_file) if at is not None else None
    if c is not None:
        return tuple(c), [], "", False
    why = ""
    if init is not None and hasattr(ctx.motion, "at") and hasattr(ctx.motion, "state_of"):
        here_cf, here = ctx.motion.at
        if here_cf is not None and here is not None:
            target = ctx.motion.controls_at(here_cf, state=ctx.motion.state_of(init, control_file))
            if target is None:
                why = f"{Path(here_cf).name} cannot reach the start of {Path(str(control_file)).name}"
            else:
                motion = ctx.motion.plan(target, control_file=here_cf, init_controls=here,
                                         time_limit=ctx.time_limit)
                if motion.solved:
                    seg, err = held_segment(ctx, motion, robot)
                    if seg is not None:
                        return tuple(init), [seg], (f"bridge: moved in {Path(here_cf).name} to where "
                                                    f"{Path(str(control_file)).name} starts"), False
                    why = err
                else:
                    why = f"no bridge motion in {Path(here_cf).name}: {motion.message}"
    c, note = start(ctx, control_file, init)
    jumped = c is not None and init is not None and c == tuple(init) and bool(note)
    return c, [], "; ".join(n for n in (note, why) if n), jumped


def begin_carrying(ctx, control_file, init=None, robot: int = 0):
    """(control file, controls, segments, note): begin, for a motion that may carry what `robot` holds.

    When begin would jump while the robot holds an object (the control set fixes the arm or the hand in
    a posture the robot cannot reach with it: a base control set whose hand would close through the
    object), the motion runs instead in `control_file`'s controls with every joint that set does not
    control held where it is now (the service's posture_kept), so the object is carried without a jump.
    """
    c, segments, note, jumped = _begin(ctx, control_file, init, robot)
    held = [o for o, (r, _) in ctx.world.attachments.items() if r == robot]
    kept = getattr(ctx.motion, "posture_kept", None)
    if (c is None or jumped) and held and kept is not None:
        name = kept(control_file)
        here = ctx.motion.controls_at(name) if name is not None else None
        if here is not None:
            why = f" ({note})" if note else ""
            return name, tuple(here), [], (f"carrying {', '.join(sorted(held))}: the controls of "
                                           f"{Path(str(control_file)).name} with the arm and hand kept where "
                                           f"they are{why}")
    return control_file, c, segments, note


def held_segment(ctx, motion, robot: int):
    """(Segment, reason): a Transfer of the held object whose link moves along the motion, a Transit when
    no held object moves.

    A held object whose link stays still (the other hand, while this arm moves) needs no Transfer: it
    stays where it is, as a replay leaves it. When several held objects move (both hands hold a glass
    while the base drives), this is a Transfer of the first; the pipeline carries the others too (a
    MultiTransfer on a link that holds them all rigidly). Without the service's link_moves, every
    object `robot` holds counts as moving.
    """
    moves = getattr(ctx.motion, "link_moves", None)
    held = [(o, r, l) for o, (r, l) in ctx.world.attachments.items()
            if (r == robot if moves is None or motion is None else moves(motion.confs, r, l))]
    if held:
        obj, r, link = held[0]
        return Segment.transfer(motion, obj, r, link), ""
    return Segment.transit(motion), ""


def refine_between(ctx, what: str):
    """One alternative: plan the entry's <Cont> from where the robot is (or InitControls) to GoalControls,
    a Transfer when the robot holds an object. Serves MOVE, APPROACHSECTION and RETRACTARM."""
    entry = ctx.entry
    problems = require(entry, "Cont", "GoalControls")
    if problems:
        yield ActionResult.error(f"{problems[0]} ({what} needs <Cont> and <GoalControls>)")
        return
    robot = robot_of(entry)
    control_file, init, bridge, note = begin_carrying(ctx, ctx.control_file(), entry.init_controls, robot)
    if init is None:
        yield ActionResult.error(str(entry.error(note)))
        return
    motion = ctx.motion.plan(entry.goal_controls, control_file=control_file, init_controls=init,
                             time_limit=ctx.time_limit)
    if not motion.solved:
        yield ActionResult.no_motion(f"{ctx.action}: {motion.message or 'no path found'}")
        return
    segment, err = held_segment(ctx, motion, robot)
    if segment is None:
        yield ActionResult.no_motion(err)
        return
    notes = [n for n in (note, f"served by the reverse entry at line {entry.line}" if entry.reversed else "") if n]
    yield ActionResult.refined([*bridge, segment], message="; ".join(notes))


def check_between(entry, config, what: str) -> list[Issue]:
    """A MOVE-like entry needs <Cont> and <GoalControls>."""
    issues = require(entry, "Cont", "GoalControls")
    for i, issue in enumerate(issues):
        issues[i] = Issue.error(f"{issue.message} ({what} needs <Cont> and <GoalControls>)", **where(entry))
    return issues


def object_matrix(ctx, obj):
    """The object's world pose as a 4x4 matrix: the world's, else the entry's <Pose> (axis-angle)."""
    pose = ctx.world.object_poses.get(obj)
    if pose is None:
        pose = ctx.entry.pose
    if pose is None:
        return None
    return pose_to_matrix(np.concatenate([pose[:3], axis_angle_quat(*pose[3:7])]))


def pose7(m):
    """x y z ax ay az θ of a 4x4 matrix (the protocol's pose form)."""
    return tuple(float(v) for v in np.concatenate([m[:3, 3], axis_angle_from_quat(matrix_to_quat(m[:3, :3]))]))


def solve_ik(ctx, robot, link, target, start_controls, control_file, restarts=None):
    """IK in `control_file` through the motion service, from `start_controls` (and with that many random
    `restarts`) when the service takes them."""
    ctx.motion.set_control_file(control_file)          # the service's state does not survive a yield
    extra = {} if restarts is None else {"restarts": restarts}
    try:
        return ctx.motion.ik(robot, link, pose7(target), start=start_controls, **extra)
    except TypeError:
        return ctx.motion.ik(robot, link, pose7(target))


def ik_failure(ctx) -> str:
    """The motion service's reason the last inverse kinematics failed, as ": reason" ("" without one)."""
    why = getattr(ctx.motion, "ik_failure", "")
    return f": {why}" if why else ""


def keep_hand(ctx, robot, link, target, hand_from):
    """`target` controls with the controls that do not move `link` (a hand) taken from `hand_from`."""
    moves = getattr(ctx.motion, "link_controls", None)
    if moves is None:
        return tuple(target)
    mask = moves(robot, link, hand_from)
    return tuple(t if m else h for t, h, m in zip(target, hand_from, mask))


def axisymmetric(ctx, obj: str) -> bool:
    """True when the object's collision geometry is the same at any turn about its own z axis (cylinders
    and spheres centred on that axis, as a can's), so a placement may take any such turn."""
    problem = getattr(ctx.motion, "problem", None)
    body = problem.obstacle(obj) if problem is not None else None
    if body is None or len(body.model.links) != 1:
        return False
    shapes = body.model.links[0].collision or body.model.links[0].visual
    z = np.array([0.0, 0.0, 1.0])
    for g in shapes:
        if g.kind not in ("cylinder", "sphere"):
            return False
        o = np.asarray(g.origin, float)
        if np.linalg.norm(o[:2, 3]) > 1e-9 or (g.kind == "cylinder" and np.linalg.norm(o[:3, :3] @ z - z) > 1e-9):
            return False
    return bool(shapes)
