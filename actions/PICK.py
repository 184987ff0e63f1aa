"""Built-in PICK: close the hand on <Obj> and attach it to <Link>; from then on the robot's motions are
Transfers of it, until a PLACE.

Two entry layouts, one alternative per grasp:

* the bartender seed's: <Cont> is the hand control set (its offsets hold the arm at the section) and
  each <Graspcontrols> (or a lone <GoalControls>) is a closed hand. The pick is one Transit from where
  the hand is (or <InitControls>) to the grasp, then the attachment.

      <Pick robot="MADAR" hand="LEFT-HAND" object="GLASS1" section="SHELF_1">
          <Rob>0</Rob> <Obj>glass1</Obj> <Link>12</Link>
          <Cont>controls/madar_left_hand_shelf1.cntr</Cont>
          <Graspcontrols grasp="side">0.9</Graspcontrols>
      </Pick>

* Kautham's ktmpb (Tiago warehouse): <Cont> is an arm control set, <Regioncontrols> the arm's home at
  the region, and each <Grasptransf grasp="id"> the pose of <Link> in the object's frame (x y z qx qy qz
  qw). The grasp is found by inverse kinematics from the object's current pose (the world's, else
  <Pose> read as axis-angle like <Initial>); the pick is a Transit from the region home to the grasp,
  the attachment, and a Transfer back to the region home with the hand kept as it grasped (the controls
  that do not move <Link>, e.g. the fingers, keep the grasp's values).
  Why <Pose> is axis-angle although its comment says "quaternions qx qy qz qw": the warehouse <Pose>
  repeats <Initial>'s numbers `... 1 0 0 0`, identity as axis-angle. Read as a w-last quaternion they
  turn the can upside down (180° about x) and put every lateral grasp 0.109 m *below* the can's origin,
  at z 0.671, inside the table (top at 0.765): the gripper touches the table in every IK solution. Read
  as axis-angle, the tool frame is 0.109 m above the can's base at its side, pointing at it, and the
  open fingers clear it (lateralgrasp1 and 2 solve; lateralgrasp3 is out of the arm's reach).
  <Grasptransf> is w-last (its MATLAB comment builds it as [t, q.v, q.s]).

When the robot's configuration cannot be expressed in <Cont>, a bridge motion in the control file the
robot is in brings it to <InitControls> (or <Regioncontrols>) first; see _common.begin.
"""

import numpy as np

from kauthpy.builtin_actions._common import (begin, ik_failure, keep_hand, object_matrix, require, robot_of,
                                             solve_ik, where)
from kauthpy.model.se3 import pose_to_matrix
from kauthpy.tamp.protocol import Action, ActionResult, Issue, Segment, WorldChange


def check(entry, config):
    """A PICK entry needs <Cont>, <Obj>, <Link> and a grasp (<Graspcontrols>, <GoalControls> or <Grasptransf>)."""
    issues = require(entry, "Cont", "Obj", "Link")
    if not entry.grasp_controls and entry.goal_controls is None and not entry.grasp_transf:
        issues.append(Issue.error(f"{entry.label()} has no grasp: give <Graspcontrols> (a closed hand in "
                                  "<Cont>) or <Grasptransf> with <Regioncontrols>", **where(entry)))
    if entry.grasp_transf and not entry.grasp_controls and entry.region_controls is None:
        issues.append(Issue.error(f"{entry.label()} has <Grasptransf> but no <Regioncontrols> (the arm's home "
                                  "at the region, where the pick starts and ends)", **where(entry)))
    return issues


def refine(ctx):
    """One alternative per grasp."""
    entry = ctx.entry
    issues = check(entry, ctx.config)
    if issues:
        yield ActionResult.error(str(issues[0]))
        return
    robot, obj, link = robot_of(entry), entry.obj, entry.link
    if obj in ctx.world.attachments:
        yield ActionResult.no_alternative(f"{ctx.action}: {obj} is already held")
        return
    control_file = ctx.control_file()
    grasps = dict(entry.grasp_controls) or ({} if entry.goal_controls is None else {"": entry.goal_controls})
    if grasps:
        for gid, grasp in grasps.items():
            alt = f"grasp {gid}" if gid and len(grasps) > 1 else ""
            init, bridge, note = begin(ctx, control_file, entry.init_controls, robot)
            if init is None:
                yield ActionResult.error(str(entry.error(note)))
                return
            motion = ctx.motion.plan(grasp, control_file=control_file, init_controls=init,
                                     time_limit=ctx.time_limit, attached={})
            if not motion.solved:
                yield ActionResult.no_motion(f"{ctx.action}: {alt or 'grasp'}: {motion.message}", alternative=alt)
                continue
            yield ActionResult.refined([*bridge, Segment.transit(motion)], [WorldChange.attach(obj, robot, link)],
                                       alternative=alt, message=note)
        return
    target_obj = object_matrix(ctx, obj)
    if target_obj is None:
        yield ActionResult.error(str(entry.error(f"the pose of {obj} is unknown (not in <Initial> and no <Pose>)")))
        return
    region = entry.region_controls
    for gid, tf in entry.grasp_transf.items():
        alt = f"grasp {gid}"
        goal = solve_ik(ctx, robot, link, target_obj @ pose_to_matrix(np.asarray(tf, float)), region, control_file)
        if goal is None:
            yield ActionResult.no_motion(f"{ctx.action}: {alt}: no collision-free inverse kinematics"
                                         f"{ik_failure(ctx)}", alternative=alt)
            continue
        init, bridge, note = begin(ctx, control_file, region, robot)
        if init is None:
            yield ActionResult.error(str(entry.error(note)))
            return
        reach = ctx.motion.plan(goal, control_file=control_file, init_controls=init, time_limit=ctx.time_limit,
                                attached={})
        if not reach.solved:
            yield ActionResult.no_motion(f"{ctx.action}: {alt}: reaching: {reach.message}", alternative=alt)
            continue
        back_goal = keep_hand(ctx, robot, link, region, goal)
        back = ctx.motion.plan(back_goal, control_file=control_file, init_controls=goal, time_limit=ctx.time_limit,
                               attached={obj: (robot, link)})
        if not back.solved:
            yield ActionResult.no_motion(f"{ctx.action}: {alt}: lifting: {back.message}", alternative=alt)
            continue
        yield ActionResult.refined([*bridge, Segment.transit(reach), Segment.transfer(back, obj, robot, link)],
                                   [WorldChange.attach(obj, robot, link)], alternative=alt, message=note)


ACTION = Action(refine, name="pick", check=check)
