"""Built-in RETRACTARM: bring an arm back from a section to its retracted posture, in the entry's <Cont>,
from where the arm is (or <InitControls>) to <GoalControls>; a Transfer when the robot holds an object.

    <Retractarm robot="MADAR" hand="LEFT-HAND" location="SHELF" section="SHELF_1">
        <Rob>0</Rob>
        <Cont>controls/madar_left_arm_shelf.cntr</Cont>
        <InitControls>0.24 0.395 0.274 0.620 0.774 0.632</InitControls>
        <GoalControls>0.45 0.58 0.13 0.5 0.5 0.7</GoalControls>
    </Retractarm>
"""

from kauthpy.builtin_actions._common import check_between, refine_between
from kauthpy.tamp.protocol import Action


def check(entry, config):
    """A retractarm entry needs <Cont> and <GoalControls>."""
    return check_between(entry, config, "RETRACTARM")


def refine(ctx):
    """One alternative: the planned arm motion."""
    yield from refine_between(ctx, "RETRACTARM")


ACTION = Action(refine, name="retractarm", check=check)
