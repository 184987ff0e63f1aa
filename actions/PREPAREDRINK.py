"""Built-in PREPAREDRINK (prepare_drink): take the bottle <Obj>, pour over the glass, put the bottle back.

The bartender seed's entry: the arm control set <ArmCont> (its offsets hold the base at the preparation
table) and, optionally, the hand control set <HandCont> (its offsets hold the arm at the bottle):

    <Prepare_drink robot="MADAR" glass="GLASS1" section="PREP-SECTION1">
        <Rob>0</Rob> <Obj>bottle</Obj> <Link>12</Link>
        <ArmCont>controls/madar_left_arm_prep.cntr</ArmCont>
        <HandCont>controls/madar_left_hand_bottle.cntr</HandCont>
        <InitControls>0.45 0.58 0.13 0.5 0.5 0.7</InitControls>       <!-- ArmCont: arm retracted -->
        <GoalControls>0.293 0.451 0.447 0.534 0.65 0.628</GoalControls> <!-- ArmCont: hand at the bottle -->
        <GlassPosition>0.229 0.391 0.447 0.5 0.737 0.861</GlassPosition> <!-- ArmCont: bottle over the glass -->
        <PourControls>0.229 0.391 0.447 0.5 0.737 0.2</PourControls>    <!-- optional, ArmCont: tilted -->
        <HandGoalControls>0.9</HandGoalControls>       <!-- optional, HandCont: closed (or <Graspcontrols>) -->
        <HandInitControls>0.1</HandInitControls>       <!-- optional, HandCont: open (or <Releasecontrols>) -->
    </Prepare_drink>

Motions, in order: ArmCont from where the arm is (or InitControls) to GoalControls (Transit); with a
HandCont and HandGoalControls (or Graspcontrols), the hand closes (Transit); the bottle is carried to
GlassPosition, through each <PourControls> row and back, then back to GoalControls (Transfers of the
bottle, attached to <Link> at the first of them and released at the last); the hand opens to
HandInitControls (or Releasecontrols; default: as it was before closing); ArmCont back to InitControls
(Transit). The bottle ends where it started (the
world records where the hand left it). One alternative.
"""

from kauthpy.builtin_actions._common import begin, require, robot_of, where
from kauthpy.tamp.protocol import Action, ActionResult, Issue, Segment


def _vector(entry, *names):
    for name in names:
        c = entry.child(name)
        if c is not None:
            return c.floats()
    return None


def _hand(entry):
    """(closed, open) hand vectors: HandGoalControls / Graspcontrols, HandInitControls / Releasecontrols."""
    closed = _vector(entry, "HandGoalControls")
    if closed is None:
        closed = next(iter(entry.grasp_controls.values()), None)
    return closed, _vector(entry, "HandInitControls", "Releasecontrols")


def check(entry, config):
    """The entry needs <Obj>, <Link>, <ArmCont>, <InitControls>, <GoalControls> and <GlassPosition>; the
    arm vectors must fit ArmCont, the hand vectors HandCont."""
    from kauthpy.formats.controls_xml import parse_controls

    issues = require(entry, "Obj", "Link", "ArmCont", "InitControls", "GoalControls", "GlassPosition")
    if issues:
        return issues
    sizes = {}
    for cont in ("ArmCont", "HandCont"):
        child = entry.child(cont)
        if child is None:
            continue
        path = config.resolve_control(child.text.strip())
        if path is None:
            issues.append(Issue.error(f"{entry.label()}: control file {child.text.strip()!r} of <{cont}> not "
                                      "found", file=entry.file, line=child.line, element=cont))
            continue
        sizes[cont] = (path, len(parse_controls(path).names))
    arm = [("InitControls", entry.init_controls, entry.line_of("initcontrols")),
           ("GoalControls", entry.goal_controls, entry.line_of("goalcontrols"))]
    for name in ("GlassPosition",):
        arm.append((name, entry.child(name).floats(), entry.child(name).line))
    pour = entry.child("PourControls")
    if pour is not None:
        arm += [(f"PourControls row {k + 1}", row, pour.line) for k, row in enumerate(pour.rows())]
    hand = [(f"Graspcontrols grasp={g!r}", v, entry.line_of(f"graspcontrols:{g.casefold()}"))
            for g, v in entry.grasp_controls.items()]
    for name in ("Releasecontrols", "HandInitControls", "HandGoalControls"):
        if entry.child(name) is not None:
            hand.append((name, entry.child(name).floats(), entry.child(name).line))
    if hand and "HandCont" not in sizes and entry.child("HandCont") is None:
        issues.append(Issue.error(f"{entry.label()} has hand controls but no <HandCont>", **where(entry)))
    for cont, rows in (("ArmCont", arm), ("HandCont", hand)):
        if cont not in sizes:
            continue
        path, n = sizes[cont]
        for name, values, line in rows:
            if len(values) != n:
                issues.append(Issue.error(f"{entry.label()} <{name}> has {len(values)} values but {path.name} "
                                          f"(<{cont}>) has {n} controls", file=entry.file, line=line,
                                          element=name.split()[0]))
    return issues


def refine(ctx):
    """One alternative: reach, grasp, pour, return, release, retract."""
    entry = ctx.entry
    issues = check(entry, ctx.config)
    if issues:
        yield ActionResult.error(str(issues[0]))
        return
    robot, bottle, link = robot_of(entry), entry.obj, entry.link
    if ctx.world.held_by(robot):
        yield ActionResult.no_alternative(f"{ctx.action}: the robot's hands must be free "
                                          f"(it holds {', '.join(ctx.world.held_by(robot))})")
        return
    arm = ctx.control_file(entry.child("ArmCont").text.strip())
    hand = ctx.control_file(entry.child("HandCont").text.strip()) if entry.child("HandCont") is not None else None
    grasp, release = _hand(entry)
    glass = entry.child("GlassPosition").floats()
    pour = entry.child("PourControls").rows() if entry.child("PourControls") is not None else ()
    segments, notes = [], []

    def leg(goal, control_file, init, what, carry):
        motion = ctx.motion.plan(goal, control_file=control_file, init_controls=init, time_limit=ctx.time_limit,
                                 attached={bottle: (robot, link)} if carry else {})
        if not motion.solved:
            return None, f"{ctx.action}: {what}: {motion.message}"
        segments.append(Segment.transfer(motion, bottle, robot, link) if carry else Segment.transit(motion))
        return motion, ""

    def begin_in(control_file, fallback):
        c, bridge, note = begin(ctx, control_file, fallback, robot)
        segments.extend(bridge)
        if note:
            notes.append(note)
        return c

    a0 = begin_in(arm, entry.init_controls)
    _, err = leg(entry.goal_controls, arm, a0, "reaching the bottle", False)
    if err:
        yield ActionResult.no_motion(err)
        return
    h_open = None
    if hand is not None and grasp is not None:
        h_open = begin_in(hand, release)
        if h_open is None:
            yield ActionResult.error(str(entry.error(f"the hand cannot be expressed in {hand.name}; give "
                                                     "<Releasecontrols>")))
            return
        _, err = leg(grasp, hand, h_open, "closing the hand", False)
        if err:
            yield ActionResult.no_motion(err)
            return
    here = begin_in(arm, entry.goal_controls)
    path = [glass, *pour, *([glass] if pour else []), entry.goal_controls]
    names = ["to the glass", *[f"pouring {k + 1}" for k in range(len(pour))], *(["back up"] if pour else []),
             "back to the bottle's place"]
    for goal, what in zip(path, names):
        _, err = leg(goal, arm, here, what, True)
        if err:
            yield ActionResult.no_motion(err)
            return
        here = goal
    if hand is not None and grasp is not None:
        closed = begin_in(hand, grasp)
        _, err = leg(release if release is not None else h_open, hand, closed, "opening the hand", False)
        if err:
            yield ActionResult.no_motion(err)
            return
    a1 = begin_in(arm, entry.goal_controls)
    _, err = leg(entry.init_controls, arm, a1, "retracting", False)
    if err:
        yield ActionResult.no_motion(err)
        return
    yield ActionResult.refined(segments, message="; ".join(dict.fromkeys(notes)))


ACTION = Action(refine, name="prepare_drink", check=check)
