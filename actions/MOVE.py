"""Built-in MOVE: plan the entry's <Cont> control set from where the robot is to GoalControls and return
one Transit, or a Transfer when the robot holds an object.

Where the motion starts: the current configuration expressed in <Cont> when that control set can reach
it (so the path does not jump), else a bridge to <InitControls>, else <InitControls> (ktmpb's rule, a
jump), else the current controls. A robot that holds an object does not jump: when <Cont> fixes its arm
or hand in a posture it cannot reach with the object (Tiago's base set closes the fingers through the
can), the base moves with <Cont>'s controls and the arm and hand kept as they are (_common.begin_carrying).
A tampconfig entry for it (Kautham's ktmpb layout; the reverse move is served by the same entry):

    <Move robot="TIAGO" region_from="COUNTERA" region_to="COUNTERB">
        <Rob>0</Rob>
        <Cont>controls/tiago_simple_only_mobile.cntr</Cont>
        <InitControls>0.722 0.555 0.75</InitControls>
        <GoalControls>0.467 0.449 0</GoalControls>
    </Move>
"""

from kauthpy.builtin_actions._common import check_between, refine_between
from kauthpy.tamp.protocol import Action


def check(entry, config):
    """A MOVE entry needs <Cont> and <GoalControls>."""
    return check_between(entry, config, "MOVE")


def refine(ctx):
    """One alternative: the planned base motion."""
    yield from refine_between(ctx, "MOVE")


ACTION = Action(refine, name="move", arity=None, check=check)
