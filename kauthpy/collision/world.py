"""The collision-world contract: what a checker answers (a verdict, and which bodies touch)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, Sequence

import numpy as np

CONTACT_KINDS = ("robot-obstacle", "robot-robot", "self", "attached")


@dataclass(frozen=True)
class Contact:
    """Two touching link geometries, named as in the problem (robot/obstacle name, URDF link name).

    kind: 'robot-obstacle' (body is a robot, other an obstacle), 'robot-robot', 'self' (other is
    body), or 'attached' (body is an attached obstacle, other a further obstacle).
    distance: signed distance in metres (≤ 0: touching or penetrating), as far as the engine knows it.
    """

    kind: str
    body: str
    link: str
    other: str
    other_link: str
    distance: float = 0.0

    def __str__(self) -> str:
        return f"{self.kind}: {self.body}/{self.link} – {self.other}/{self.other_link}"


@dataclass(frozen=True)
class CollisionReport:
    """The verdict on one configuration and every contact that makes it."""

    collision_free: bool
    contacts: tuple[Contact, ...] = ()

    def __bool__(self) -> bool:
        return self.collision_free


class CollisionWorld(Protocol):
    """What the planners and the CLI need from a collision checker."""

    checks: int

    def is_valid(self, row: Sequence[float]) -> bool:
        """True when the Conf row (Kautham layout) is collision-free."""
        ...

    def is_valid_batch(self, rows: np.ndarray) -> np.ndarray:
        """(m,) bool verdicts for an (m, d) array of Conf rows."""
        ...

    def check(self, row: Sequence[float]) -> CollisionReport:
        """Verdict and every contact of a Conf row."""
        ...

    def set_conf(self, row: Sequence[float]) -> None:
        """Move the robots (and what they hold) to a Conf row without checking it."""
        ...

    def set_obstacle_pose(self, name: str, pose, joints=None) -> None:
        """Place a free obstacle at a 7-number pose (x y z qx qy qz qw)."""
        ...

    def attach(self, obstacle: str, robot: int, link: int) -> None:
        """Fix an obstacle to a robot link at the current configuration."""
        ...

    def detach(self, obstacle: str) -> None:
        """Release an attached obstacle where it is."""
        ...

    def close(self) -> None:
        """Release the engine's resources."""
        ...
