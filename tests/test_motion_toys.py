"""Toy MotionProblems for the motion-layer tests (imported by the other test_motion_* files)."""

from __future__ import annotations

import math

import numpy as np

from kauthpy.motion.problem import MotionProblem, RobotLayout

# Kautham's default R2-cube orientation (X1 = X2 = X3 = 0.5): (0, -sqrt(1/2), sqrt(1/2), 0)
Q_CUBE = (0.0, -math.sqrt(0.5), math.sqrt(0.5), 0.0)
Z_CUBE = 0.056
WALL = [(0.45, 0.0, 0.55, 0.8)]  # one wall with a gap at the top


def s_passage(gap: float = 0.03) -> list[tuple[float, float, float, float]]:
    """Two walls leaving `gap`-wide openings at alternate ends: an S-shaped narrow passage."""
    return [(0.0, 0.30, 1.0 - gap, 0.36), (gap, 0.64, 1.0, 0.70)]


def _in_boxes(x: float, y: float, boxes) -> bool:
    for x0, y0, x1, y1 in boxes:
        if x0 <= x <= x1 and y0 <= y <= y1:
            return True
    return False


def point2d(boxes=WALL, init=(0.1, 0.1), goal=(0.9, 0.9), *, batch: bool = False,
            counter: list | None = None) -> MotionProblem:
    """A Kautham R2 cube: SE3 conf row, controls drive x and y only; boxes are obstacles."""
    rob = RobotLayout("cube", True, np.array([[0.0, 1.0], [0.0, 1.0], [Z_CUBE, Z_CUBE + 0.001]]), (1.0, 1.0))
    boxes = [tuple(map(float, b)) for b in boxes]
    B = np.array(boxes, dtype=float).reshape(-1, 4)

    def to_conf(c):
        return np.array([c[0], c[1], Z_CUBE, *Q_CUBE])

    def ok(q):
        if counter is not None:
            counter[0] += 1
        return not _in_boxes(q[0], q[1], boxes)

    def ok_batch(Q):
        x, y = Q[:, 0:1], Q[:, 1:2]
        return ~np.any((B[:, 0] <= x) & (x <= B[:, 2]) & (B[:, 1] <= y) & (y <= B[:, 3]), axis=1)

    return MotionProblem([rob], 2, to_conf, ok, to_conf(init), to_conf(goal),
                         is_valid_batch=ok_batch if batch else None)


def on_cube_image(q: np.ndarray) -> bool:
    """Whether a conf row is one the point2d controls can produce."""
    return (abs(q[2] - Z_CUBE) < 1e-12 and np.allclose(q[3:7], Q_CUBE, atol=1e-12)
            and -1e-12 <= q[0] <= 1 + 1e-12 and -1e-12 <= q[1] <= 1 + 1e-12)


ARM_LINK = 0.3
ARM_OBSTACLES = [(-0.25, 0.62, 0.25, 0.75)]  # a bar above the base: the arm must fold under it


def arm_points(q, n_moving: int = 3, samples: int = 6):
    """Points along the links of a planar arm (link length 0.3, base at the origin)."""
    x = y = th = 0.0
    pts = []
    for j in range(n_moving):
        th += q[j]
        nx, ny = x + ARM_LINK * math.cos(th), y + ARM_LINK * math.sin(th)
        for k in range(1, samples + 1):
            t = k / samples
            pts.append((x + (nx - x) * t, y + (ny - y) * t))
        x, y = nx, ny
    return pts


def planar_arm(*, coupled: bool = False, locked_link: bool = False, init=(0.6, 0.0, 0.0),
               goal=(2.5, 0.0, 0.0), boxes=ARM_OBSTACLES) -> MotionProblem:
    """A 3-joint planar arm in R^n (no SE3).  coupled: control 1 drives joints 1 and 2 together.

    locked_link adds a fixed fourth link (bounds [0, 0.001], value 0) like Kautham's fixed joints.
    """
    lim = math.pi
    jb = [[-lim, lim]] * 3 + ([[0.0, 0.001]] if locked_link else [])
    rob = RobotLayout("arm", False, None, (1.0, 1.0), np.array(jb))
    boxes = [tuple(map(float, b)) for b in boxes]
    p = 2 if coupled else 3

    def joint(c):
        return -lim + c * 2 * lim

    def to_conf(c):
        j = [joint(c[0]), joint(c[1]), joint(c[1] if coupled else c[2])]
        return np.array(j + ([0.0] if locked_link else []))

    def ok(q):
        return not any(_in_boxes(x, y, boxes) for x, y in arm_points(q))

    def to_controls(q):
        return [(v + lim) / (2 * lim) for v in q]

    c0, c1 = to_controls(init), to_controls(goal)
    if coupled:
        c0, c1 = [c0[0], c0[1]], [c1[0], c1[1]]
    return MotionProblem([rob], p, to_conf, ok, to_conf(np.array(c0)), to_conf(np.array(c1)))


def two_cubes(frozen: bool = True) -> MotionProblem:
    """Kautham's coupled minicubes: control 0 (a 'PMD' control) moves both cubes' x, 1 and 2 their y.

    With frozen=True control 0 stays at 0.5, so both cubes keep x = 0.5.
    """
    b = np.array([[0.0, 1.0], [0.0, 1.0], [Z_CUBE, Z_CUBE + 0.001]])
    robots = [RobotLayout("c1", True, b, (1.0, 1.0)), RobotLayout("c2", True, b, (1.0, 1.0))]

    def to_conf(c):
        return np.array([c[0], c[1], Z_CUBE, *Q_CUBE, c[0], c[2], Z_CUBE, *Q_CUBE])

    def ok(q):
        return abs(q[1] - q[8]) > 0.05 or abs(q[0] - q[7]) > 0.05  # the cubes must not overlap

    mask = np.array([True, False, False]) if frozen else None
    init = to_conf(np.array([0.5, 0.2, 0.8]))
    goal = to_conf(np.array([0.5, 0.6, 0.9]))
    return MotionProblem(robots, 3, to_conf, ok, init, goal, frozen_controls=mask)


def test_toys_are_consistent():
    """The toy problems' init and goal are valid and on their control images."""
    p = point2d()
    assert p.is_valid(p.init) and p.is_valid(p.goal) and on_cube_image(p.init)
    arm = planar_arm()
    assert arm.is_valid(arm.init) and arm.is_valid(arm.goal)
    straight = [arm.init + (arm.goal - arm.init) * t for t in np.linspace(0, 1, 50)]
    assert not all(arm.is_valid(q) for q in straight), "the arm toy should need a detour"
    c = two_cubes()
    assert c.is_valid(c.init) and c.is_valid(c.goal)
