"""Built-in MOVE: plan the entry's <Cont> control set from InitControls (or the current controls) to
GoalControls and return one Transit, or a Transfer when the robot holds an object.

A tampconfig entry for it (Kautham's ktmpb layout; the reverse move is served by the same entry):

    <Move robot="TIAGO" region_from="COUNTERA" region_to="COUNTERB">
        <Rob>0</Rob>
        <Cont>controls/tiago_simple_only_mobile.cntr</Cont>
        <InitControls>0.722 0.555 0.75</InitControls>
        <GoalControls>0.467 0.449 0</GoalControls>
    </Move>
"""

from kauthpy.tamp.protocol import Action, ActionResult, Issue, Segment


def check(entry, config):
    """A MOVE entry needs <Cont> and <GoalControls>."""
    issues = []
    for child, value in (("Cont", entry.cont), ("GoalControls", entry.goal_controls)):
        if value is None:
            issues.append(Issue.error(f"{entry.label()} has no <{child}> (MOVE needs <Cont> and "
                                      "<GoalControls>)", file=entry.file, line=entry.line,
                                      element=entry.tag))
    return issues


def refine(ctx):
    """One alternative: the planned base motion."""
    entry = ctx.entry
    problems = check(entry, ctx.config)
    if problems:
        yield ActionResult.error(str(problems[0]))
        return
    control_file = ctx.control_file()
    init = entry.init_controls
    if init is None:
        if ctx.world.controls is None:
            yield ActionResult.error(str(entry.error("has no <InitControls> and the current controls "
                                                     "are unknown")))
            return
        init = ctx.world.controls
    robot = entry.rob if entry.rob is not None else 0
    held = ctx.world.held_by(robot)
    if len(held) > 1:
        yield ActionResult.error(f"{ctx.action}: robot {robot} holds {len(held)} objects "
                                 f"({', '.join(held)}); MOVE carries at most one")
        return
    motion = ctx.motion.plan(entry.goal_controls, control_file=control_file, init_controls=init,
                             time_limit=ctx.time_limit)
    if not motion.solved:
        yield ActionResult.no_motion(f"{ctx.action}: {motion.message or 'no path found'}")
        return
    if held:
        obj = held[0]
        _, link = ctx.world.attachments[obj]
        segment = Segment.transfer(motion, obj, robot, link)
    else:
        segment = Segment.transit(motion)
    note = f"served by the reverse entry at line {entry.line}" if entry.reversed else ""
    yield ActionResult.refined([segment], message=note)


ACTION = Action(refine, name="move", arity=None, check=check)
