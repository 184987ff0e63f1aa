"""Built-in PLACE: open the hand and leave the held <Obj> where the hand puts it (detach).

Two entry layouts:

* the bartender seed's: <Cont> is the hand control set (its offsets hold the arm at the section) and
  <GoalControls> is the open hand (without one, each <Graspcontrols> is tried in turn as the open
  hand). The place is one Transfer from where the hand is (or <InitControls>) to the open hand, then
  the detachment.

      <Place robot="MADAR" hand="LEFT-HAND" object="GLASS1" section="TABLE1_LEFT">
          <Rob>0</Rob> <Obj>glass1</Obj>
          <Cont>controls/madar_left_hand_table1.cntr</Cont>
          <InitControls>0.66</InitControls> <GoalControls>1</GoalControls>
      </Place>

* Kautham's ktmpb (Tiago warehouse): <Cont> is an arm control set, <Regioncontrols> the arm's home at
  the region, and the placement is <Pose> (tried first) or a sample of <Poseregion> (x and y uniform in
  xmin xmax ymin ymax, at z, orientation as axis-angle; <Samples> of them, 8 by default, the
  alternatives), raised by <Clearance> metres (default 0.003: an object resting exactly on a surface
  touches it, which is a collision for a held object). The hand pose follows from the grasp the object was
  picked with; inverse kinematics gives the arm; the place is a Transfer from the region home to the
  placement, the detachment, and a Transit back to the region home. An object whose collision geometry
  is the same at any turn about its own z axis (a can: cylinders and spheres on that axis) may be put
  down at any such turn: each placement tries the orientation given, the turn the object has in the hand
  now, then the other 11 turns of 30° (a quick look at every turn first), so the arm need not twist the hand to match
  an orientation the object cannot show.
"""

import numpy as np

from kauthpy.builtin_actions._common import (axisymmetric, begin, ik_failure, keep_hand, pose7, require, solve_ik,
                                             where)
from kauthpy.model.se3 import axis_angle_quat, axis_rotation, pose_to_matrix
from kauthpy.tamp.protocol import Action, ActionResult, Issue, Segment, WorldChange


def check(entry, config):
    """A PLACE entry needs <Cont>, <Obj> and either an open hand (<Graspcontrols>/<GoalControls>) or a
    placement (<Pose>/<Poseregion>) with <Regioncontrols>."""
    issues = require(entry, "Cont", "Obj")
    releases = bool(entry.grasp_controls) or entry.goal_controls is not None
    placements = entry.pose is not None or entry.pose_region is not None
    if not releases and not placements:
        issues.append(Issue.error(f"{entry.label()} has no <Graspcontrols> (the open hand in <Cont>) and no "
                                  "<Pose>/<Poseregion>", **where(entry)))
    if not releases and placements and entry.region_controls is None:
        issues.append(Issue.error(f"{entry.label()} has a <Pose>/<Poseregion> but no <Regioncontrols>",
                                  **where(entry)))
    if entry.pose_region is not None and not entry.pose_region.is_box and not releases and entry.pose is None:
        issues.append(Issue.error(f"{entry.label()}: this <Poseregion> has {len(entry.pose_region.values)} "
                                  "numbers; only the 9-number layout can be sampled", **where(entry)))
    return issues


CLEARANCE = 0.003      # metres above <Pose>/<Poseregion> z: an object resting exactly on a surface touches it


def placements(ctx):
    """(label, 4x4 object pose): <Pose> first, then <Samples> draws from a 9-number <Poseregion>; each
    raised by <Clearance> (default 3 mm) so the object does not touch the surface it is put on."""
    entry = ctx.entry
    c = entry.child("Clearance")
    lift = float(c.floats()[0]) if c is not None else CLEARANCE
    if entry.pose is not None:
        p = entry.pose
        yield "pose", pose_to_matrix(np.concatenate([[p[0], p[1], p[2] + lift], axis_angle_quat(*p[3:7])]))
    region = entry.pose_region
    if region is None or not region.is_box:
        return
    samples = entry.child("Samples")
    n = int(samples.floats()[0]) if samples is not None else 8
    (x0, x1), (y0, y1), z, o = region.x_range, region.y_range, region.z, region.orientation
    for k in range(n):
        x, y = ctx.rng.uniform(min(x0, x1), max(x0, x1)), ctx.rng.uniform(min(y0, y1), max(y0, y1))
        yield (f"placement {k + 1} ({x:.3f}, {y:.3f})",
               pose_to_matrix(np.concatenate([[x, y, z + lift], axis_angle_quat(*o)])))


def refine(ctx):
    """One alternative per open-hand vector, or per placement."""
    entry = ctx.entry
    issues = check(entry, ctx.config)
    if issues:
        yield ActionResult.error(str(issues[0]))
        return
    obj = entry.obj
    held = ctx.world.attachments.get(obj)
    if held is None:
        yield ActionResult.no_alternative(f"{ctx.action}: {obj} is not held")
        return
    robot, link = held
    control_file = ctx.control_file()
    releases = {"": entry.goal_controls} if entry.goal_controls is not None else dict(entry.grasp_controls)
    if releases:
        for gid, release in releases.items():
            alt = f"release {gid}" if gid and len(releases) > 1 else ""
            init, bridge, note = begin(ctx, control_file, entry.init_controls, robot)
            if init is None:
                yield ActionResult.error(str(entry.error(note)))
                return
            motion = ctx.motion.plan(release, control_file=control_file, init_controls=init,
                                     time_limit=ctx.time_limit)
            if not motion.solved:
                yield ActionResult.no_motion(f"{ctx.action}: {alt or 'opening the hand'}: {motion.message}",
                                             alternative=alt)
                continue
            yield ActionResult.refined([*bridge, Segment.transfer(motion, obj, robot, link)],
                                       [WorldChange.detach(obj)], alternative=alt, message=note)
        return
    region = entry.region_controls
    symmetric = axisymmetric(ctx, obj)
    for label, given in placements(ctx):
        init, bridge, note = begin(ctx, control_file, region, robot)
        if init is None:
            yield ActionResult.error(str(entry.error(note)))
            return
        ctx.motion.set_control_file(control_file)
        rel = getattr(ctx.motion, "held_relative", lambda o, c=None: None)(obj, init)
        if rel is None:
            yield ActionResult.error(f"{ctx.action}: the motion service does not know how {obj} is held, so a "
                                     "placement cannot be turned into a hand pose")
            return
        goal, place = None, given
        turns = _turns(ctx, given, robot, link, init, rel) if symmetric else [given]
        for restarts in ((2, None) if len(turns) > 1 else (None,)):    # a quick look at every turn first
            for place in turns:
                goal = solve_ik(ctx, robot, link, place @ np.linalg.inv(rel), init, control_file, restarts)
                if goal is not None:
                    break
            if goal is not None:
                break
        if goal is None:
            yield ActionResult.no_motion(f"{ctx.action}: {label}: no collision-free inverse kinematics"
                                         f"{ik_failure(ctx)}", alternative=label)
            continue
        down = ctx.motion.plan(goal, control_file=control_file, init_controls=init, time_limit=ctx.time_limit)
        if not down.solved:
            yield ActionResult.no_motion(f"{ctx.action}: {label}: {down.message}", alternative=label)
            continue
        back = ctx.motion.plan(keep_hand(ctx, robot, link, region, goal), control_file=control_file,
                               init_controls=goal, time_limit=ctx.time_limit, attached={})
        if not back.solved:
            yield ActionResult.no_motion(f"{ctx.action}: {label}: withdrawing: {back.message}", alternative=label)
            continue
        yield ActionResult.refined([*bridge, Segment.transfer(down, obj, robot, link), Segment.transit(back)],
                                   [WorldChange.detach(obj, pose7(place))], alternative=label, message=note)


TURNS = 12             # turns about its z axis tried for an object that looks the same at any of them


def _turns(ctx, place, robot, link, init, rel):
    """`place` as given, then turned about the object's own z axis as the object is turned in the hand now,
    then the other TURNS - 1 even turns, nearest first: for an object that looks the same at any turn (a
    can), the placement may take the turn the arm reaches."""
    now = ctx.motion.link_pose(robot, link, init) @ rel
    m = place[:3, :3].T @ now[:3, :3]
    held = float(np.arctan2(m[1, 0] - m[0, 1], m[0, 0] + m[1, 1]))
    even = sorted((2 * np.pi * k / TURNS for k in range(1, TURNS)), key=lambda a: abs(np.angle(np.exp(1j * a))))
    out = [place]
    for theta in [held, *even]:
        turned = place.copy()
        turned[:3, :3] = place[:3, :3] @ axis_rotation(np.array([0.0, 0.0, 1.0]), theta)
        out.append(turned)
    return out


ACTION = Action(refine, name="place", check=check)
