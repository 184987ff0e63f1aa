"""Built-in APPROACHSECTION (approach_section): move an arm from its retracted posture to a section of the
current location, in the entry's <Cont> (an arm control set whose offsets fix the base there), from where
the arm is (or <InitControls>) to <GoalControls>; a Transfer when the robot holds an object.

    <Approach_section robot="MADAR" hand="LEFT-HAND" location="SHELF" section="SHELF_1">
        <Rob>0</Rob>
        <Cont>controls/madar_left_arm_shelf.cntr</Cont>
        <InitControls>0.45 0.58 0.13 0.5 0.5 0.7</InitControls>
        <GoalControls>0.24 0.395 0.274 0.620 0.774 0.632</GoalControls>
    </Approach_section>
"""

from kauthpy.builtin_actions._common import check_between, refine_between
from kauthpy.tamp.protocol import Action


def check(entry, config):
    """An approach_section entry needs <Cont> and <GoalControls>."""
    return check_between(entry, config, "APPROACHSECTION")


def refine(ctx):
    """One alternative: the planned arm motion."""
    yield from refine_between(ctx, "APPROACHSECTION")


ACTION = Action(refine, name="approach_section", check=check)
