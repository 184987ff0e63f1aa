"""Compute and verify the bartender's control vectors (problems/bar, controls/madar_*, tampconfigs/bartender*).

    python problems/bar/tools/compute_controls.py              # verify both tampconfigs: one line per entry
    python problems/bar/tools/compute_controls.py --write      # recompute the IK, rewrite the 31 control
                                                               # files and both tampconfigs, then verify
    python problems/bar/tools/compute_controls.py --plan 5     # also refine the task plan 5 times (seeds
                                                               # 0..4), every motion planned
    python problems/bar/tools/compute_controls.py --tampconfig tampconfigs/bartender.xml --plan 20

How the numbers are obtained. The layout (locations, sections, object spots) is the table below; it
is the one source of truth for the control files and the tampconfigs. Every arm configuration is an
inverse-kinematics solution on our own forward kinematics (`RobotModel.link_transforms`, i.e. the
URDF read with Kautham's rules): the tool point of the hand (link 12 or 23) is put at the grasp
point of the object standing on the section (0.06 m above a glass's base, 0.11 m above the bottle's),
with the gripper horizontal: its approach axis (tool z) horizontal, its fingers closing horizontally,
tool x along the glass axis (up for the left hand, down for the right one). scipy's bounded least
squares runs from seeded random starts over a few approach yaws; among the solutions the script
keeps the collision-free ones with 2 cm of clearance from everything but the object being grasped,
and picks the one nearest (in joint space) to the retracted pose, so that the planner's job is short.
The bottle may be held either way up: the script takes the grasp whose pour (110 degrees about the
approach axis, the mouth 4 cm above the glass's rim) is a pure turn of wrist 3.
Joint values become controls by the URDF limits: c = (q - lower) / (upper - lower); the base
controls are c_x = (x - 0.5) / 5, c_y = (y - 0.5) / 4, c_yaw = yaw / 2 pi (problem Limits X 0.5..5.5,
Y 0.5..4.5; X1 = 0 makes the base rotation a pure yaw of 2 pi X3). A hand set's one control spans
"closed on the object" (0) .. open (1), so no planner can drive the fingers into the object.

The retracted ("carrying") pose of the left arm is a grid-search result kept as a constant
(RETRACT_LEFT): the most compact collision-free pose that holds a glass upright in front of the
chest with clearance; the right arm uses the mirror image (-q, the right mount is turned by pi).

Verification. Every control vector of every entry of both tampconfigs is mapped through its control
file (kauthpy's Kautham-conformant mapping) and checked in the pybullet collision world with the
scene it meets in a plan: every section of the location occupied by a glass, the held glass (if
any) attached at the tool; grasp configurations are also checked for at least 2 mm between the
grasped object and everything else (it stands 3 mm above its board or table, the closed fingers are
3 mm from it), and the attach must succeed (Kautham refuses to attach a touching object).
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
BAR = HERE.parent                                   # problems/bar
REPO = BAR.parent.parent                            # the repository root
sys.path.insert(0, str(REPO))

from kauthpy.collision.world import CollisionReport  # noqa: E402
from kauthpy.model.problem import load_problem      # noqa: E402
from kauthpy.model.se3 import axis_rotation, transform  # noqa: E402

PROBLEM = BAR / "bar.xml"
CONTROLS = REPO / "controls"
TAMPCONFIGS = REPO / "tampconfigs"
CONT_PREFIX = "../../controls/"                      # how the tampconfigs name control files

# ----------------------------------------------------------------------------------------- layout

# base pose of each location: world x, y, yaw (the robot's x axis is its front)
LOCATIONS = {
    "HOME": (2.6, 2.3, 0.0),
    "SHELF": (1.5, 4.07, math.pi / 2),
    "PREPARATION-TABLE": (1.19, 2.5, math.pi),
    "TABLE1": (3.36, 1.2, 0.0),
    "TABLE2": (4.5, 2.86, math.pi / 2),
}
LOC_FILE = {"SHELF": "shelf", "PREPARATION-TABLE": "prep", "TABLE1": "table1", "TABLE2": "table2"}


@dataclass(frozen=True)
class Section:
    name: str
    location: str
    spot: tuple[float, float, float]      # world point an object stands on (3 mm above the surface)
    file: str                             # control-file stem part


SECTIONS = [
    Section("SHELF_1", "SHELF", (1.34, 4.67, 1.053), "shelf_1"),
    Section("SHELF_2", "SHELF", (1.66, 4.67, 1.053), "shelf_2"),
    Section("SHELF_3", "SHELF", (1.34, 4.67, 1.403), "shelf_3"),
    Section("SHELF_4", "SHELF", (1.66, 4.67, 1.403), "shelf_4"),
    Section("PREP-SECTION1", "PREPARATION-TABLE", (0.59, 2.28, 0.903), "prep_1"),
    Section("PREP-SECTION2", "PREPARATION-TABLE", (0.59, 2.72, 0.903), "prep_2"),
    Section("TABLE1-LEFT", "TABLE1", (3.96, 1.40, 0.753), "table1_left"),
    Section("TABLE1-RIGHT", "TABLE1", (3.96, 1.00, 0.753), "table1_right"),
    Section("TABLE2-LEFT", "TABLE2", (4.30, 3.46, 0.753), "table2_left"),
    Section("TABLE2-RIGHT", "TABLE2", (4.70, 3.46, 0.753), "table2_right"),
]
SECTION = {s.name: s for s in SECTIONS}
GLASSES = {"glass1": "SHELF_1", "glass2": "SHELF_2", "glass3": "SHELF_3", "glass4": "SHELF_4"}
BOTTLE = "bottle"                                   # the one prepare_drink pours
BOTTLE_SPOT = (0.59, 2.5, 0.903)
STOCK_BOTTLE = ("bottle2", (1.5, 4.67, 0.703))
GLASS_GRASP_Z, BOTTLE_GRASP_Z = 0.06, 0.11          # grasp point above the object's base
GLASS_RIM = 0.12
# which hand pours for which preparation section (the arm on the section's side)
POUR_HAND = {"PREP-SECTION1": "left", "PREP-SECTION2": "right"}
POUR_TILT = math.radians(110)                       # bottle axis from vertical when pouring
MOUTH = 0.30 - BOTTLE_GRASP_Z                       # grasp point to the bottle's mouth
MOUTH_ABOVE_RIM = 0.04

# ----------------------------------------------------------------------------------------- robot

ROBOT = "madar"
HANDS = {"left": "LEFT-HAND", "right": "RIGHT-HAND"}
ARM_LINKS = {h: [f"{h}_{n}" for n in ("shoulder_link", "upper_arm_link", "forearm_link", "wrist_1_link",
                                      "wrist_2_link", "wrist_3_link")] for h in HANDS}
FINGERS = {h: [f"{h}_finger_a_link", f"{h}_finger_b_link"] for h in HANDS}
TOOL_LINK = {h: f"{h}_tool_link" for h in HANDS}
# tool x along the glass axis: up for the left hand, down for the right one (the mirror image, so
# both hold a glass upright in their retracted poses); the same in every grasp of a hand, so a glass
# picked anywhere is put down upright anywhere
HAND_UP = {"left": 1.0, "right": -1.0}
FINGER_TRAVEL = 0.05                                # URDF limit of each finger (m)
# finger parameter p (0 closed .. 1 open, finger travel 0.05 m): open, and closed on each object
GRIP_OPEN = 1.0                                     # inner faces 0.055 m from the centre line
GRIP_GLASS = 0.66                                   # 0.038 m: 3 mm from a 0.07 m glass
GRIP_BOTTLE = 0.76                                  # 0.043 m: 3 mm from a 0.08 m bottle
# The hand sets' one control spans "closed on the object" (c = 0) .. open (c = 1): p = o + k (c - 0.5)
# with k = 1 - p_closed, o = (1 + p_closed) / 2, so the fingers can never be driven into the object.
HAND_OPEN_C, HAND_CLOSED_C = 1.0, 0.0
# left arm, carrying pose (tool at 0.30 0.22 1.20 in the robot frame, approach yawed 0.5 rad inwards)
RETRACT_LEFT = (-0.045, -0.744, 2.592, 1.294, 2.026, 1.571)


def retract(hand: str) -> np.ndarray:
    q = np.array(RETRACT_LEFT, float)
    return q if hand == "left" else -q


# ----------------------------------------------------------------------------------------- model


class Kin:
    """Forward and inverse kinematics of one robot model (robot frame: base at the origin)."""

    def __init__(self, model):
        self.m = model
        self.idx = {l.name: l.index for l in model.links}
        self.arm = {h: [self.idx[n] for n in ARM_LINKS[h]] for h in HANDS}
        self.fingers = {h: [self.idx[n] for n in FINGERS[h]] for h in HANDS}
        self.tool = {h: self.idx[TOOL_LINK[h]] for h in HANDS}
        self.chain = {h: self._chain(h) for h in HANDS}

    def _path(self, start: int, stop: int) -> list[int]:
        out, k = [], start
        while k != stop:
            out.append(k)
            k = self.m.links[k].parent
        return out[::-1]

    def _chain(self, h):
        links = self.m.links
        first, last = self.arm[h][0], self.arm[h][-1]
        pre = np.eye(4)
        for k in self._path(links[first].parent, 0):
            pre = pre @ links[k].origin
        post = np.eye(4)
        for k in self._path(self.tool[h], last):
            post = post @ links[k].origin
        return pre, [(links[i].origin, links[i].axis) for i in self.arm[h]], post

    def tool_pose(self, h: str, q6) -> np.ndarray:
        pre, joints, post = self.chain[h]
        t = pre
        for (origin, axis), q in zip(joints, q6):
            t = t @ origin @ transform(rot=axis_rotation(axis, q))
        return t @ post

    def limits(self, h: str) -> tuple[np.ndarray, np.ndarray]:
        lo = np.array([self.m.links[i].lower for i in self.arm[h]])
        hi = np.array([self.m.links[i].upper for i in self.arm[h]])
        return lo, hi

    def ik(self, h: str, target: np.ndarray, rng, starts=(), n: int = 16) -> list[np.ndarray]:
        from scipy.optimize import least_squares
        lo, hi = self.limits(h)
        lo, hi = lo + 1e-3, hi - 1e-3

        def res(x):
            a = self.tool_pose(h, x)
            r = target[:3, :3].T @ a[:3, :3]
            return np.concatenate([a[:3, 3] - target[:3, 3], 0.3 * _rotvec(r)])

        sols: list[np.ndarray] = []
        for x0 in list(starts) + [rng.uniform(lo, hi) for _ in range(n)]:
            s = least_squares(res, np.clip(x0, lo, hi), bounds=(lo, hi), xtol=1e-12, ftol=1e-12,
                              gtol=1e-12)
            if np.linalg.norm(res(s.x)) < 1e-7 and not any(np.allclose(s.x, t, atol=1e-3) for t in sols):
                sols.append(s.x)
        return sols


def _rotvec(r: np.ndarray) -> np.ndarray:
    c = min(1.0, max(-1.0, (np.trace(r) - 1) / 2))
    th = math.acos(c)
    if th < 1e-9:
        return np.zeros(3)
    if th > math.pi - 1e-6:
        return np.sqrt(np.maximum((np.diag(r) + 1) / 2, 0)) * th
    return th / (2 * math.sin(th)) * np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])


def base_matrix(loc: str) -> np.ndarray:
    x, y, yaw = LOCATIONS[loc]
    return transform((x, y, 0.0), axis_rotation(np.array([0.0, 0.0, 1.0]), yaw))


def to_robot(loc: str, world_point) -> np.ndarray:
    b = base_matrix(loc)
    return (np.linalg.inv(b) @ np.array([*world_point, 1.0]))[:3]


def grasp_target(hand: str, point_robot, yaw: float, up: float | None = None) -> np.ndarray:
    """Tool pose in the robot frame: approach (z) horizontal at `yaw`, tool x up (left) or down (right)."""
    z = np.array([math.cos(yaw), math.sin(yaw), 0.0])
    x = np.array([0.0, 0.0, HAND_UP[hand] if up is None else up])
    t = np.eye(4)
    t[:3, 0], t[:3, 1], t[:3, 2], t[:3, 3] = x, np.cross(z, x), z, point_robot
    return t


def base_controls(loc: str) -> tuple[float, float, float]:
    x, y, yaw = LOCATIONS[loc]
    return (round((x - 0.5) / 5.0, 6), round((y - 0.5) / 4.0, 6), round((yaw / (2 * math.pi)) % 1.0, 6))


def to_controls(kin: Kin, h: str, q6) -> list[float]:
    lo, hi = kin.limits(h)
    return [round(float(v), 6) for v in (np.asarray(q6) - lo) / (hi - lo)]


def from_controls(kin: Kin, h: str, c6) -> np.ndarray:
    lo, hi = kin.limits(h)
    return lo + np.asarray(c6, float) * (hi - lo)


# ----------------------------------------------------------------------------------------- scene


class Scene:
    """The bar problem in three pybullet worlds kept in lockstep: the verdict (touch 0), 2 mm and 2 cm."""

    def __init__(self):
        from kauthpy.collision.pybullet_world import PybulletWorld
        self.problem = load_problem(PROBLEM)
        self.kin = Kin(self.problem.robots[0].model)
        self.worlds = [PybulletWorld(self.problem), PybulletWorld(self.problem, touch=0.002),
                       PybulletWorld(self.problem, touch=0.02)]
        self.home = {b.name: np.array(b.home, float) for b in self.problem.obstacles}
        self._cntr = None

    def close(self):
        for w in self.worlds:
            w.close()

    # obstacles
    def reset(self):
        for w in self.worlds:
            for name in list(w.attached):
                w.detach(name)
            for name, pose in self.home.items():
                w.set_obstacle_pose(name, pose)

    def put(self, name: str, point):
        pose = np.array([*point, 0.0, 0.0, 0.0, 1.0])
        for w in self.worlds:
            w.set_obstacle_pose(name, pose)

    def away(self, name: str):
        self.put(name, (10.0 + len(name), 10.0, 0.0))

    def occupy(self, loc: str, keep=(), fixed: dict[str, str] | None = None) -> dict[str, str]:
        """Put a glass on every section of `loc` and return section -> glass: `fixed` first, then on
        the shelf its own glass, else a spare; glasses in `keep` are not used (they are held), the
        glasses left over are put far away."""
        placed = dict(fixed or {})
        for s in SECTIONS:
            if s.location != loc or s.name in placed:
                continue
            own = next((g for g, s0 in GLASSES.items() if s0 == s.name), None)
            free = [g for g in GLASSES if g not in keep and g not in placed.values()]
            if free:                               # (four glasses: with two held, two sections stay empty)
                placed[s.name] = own if own in free else free[-1]
        for sec, g in placed.items():
            self.put(g, SECTION[sec].spot)
        for g in GLASSES:
            if g not in placed.values() and g not in keep:
                self.away(g)
        return placed

    # robot
    def conf(self, cntr, controls) -> np.ndarray:
        """Conf row of a control vector under a control file (a path, or a name in controls/)."""
        path = Path(cntr) if Path(cntr).is_absolute() else CONTROLS / cntr
        if self._cntr != path:
            self.problem.set_robot_controls(path)
            self._cntr = path
        return self.problem.conf(controls)

    def size(self, cntr) -> int:
        path = Path(cntr) if Path(cntr).is_absolute() else CONTROLS / cntr
        if self._cntr != path:
            self.problem.set_robot_controls(path)
            self._cntr = path
        return self.problem.robot_controls.size

    def hold(self, glass: str, hand: str, loc: str):
        """Attach `glass` to `hand` in its retracted pose at `loc` (closed on it)."""
        kin = self.kin
        row = self.raw_row(loc, joints_vector(kin, {}, {hand: GRIP_GLASS}))
        t = base_matrix(loc) @ kin.tool_pose(hand, retract(hand))
        self.put(glass, t[:3, 3] - np.array([0.0, 0.0, GLASS_GRASP_Z]))
        self.attach(glass, row, hand)

    def attach(self, name: str, conf, hand: str):
        """Attach in the verdict and 2 mm worlds; the 2 cm world (robot clearance) drops the object."""
        for w in self.worlds[:2]:
            w.set_conf(conf)
            w.attach(name, 0, self.kin.tool[hand])
        self.worlds[2].set_obstacle_pose(name, np.array([20.0, 20.0, 0.0, 0.0, 0.0, 0.0, 1.0]))

    def check(self, conf, level: int = 0):
        """The verdict at a level: 0 touching; 1 and 2 the clearance (2 mm, 2 cm) from the scene and
        what the hands hold, which the robot's own links need not keep from each other (a mount and
        its upper arm sit closer than 2 mm by design)."""
        report = self.worlds[level].check(conf)
        if level == 0:
            return report
        kept = tuple(c for c in report.contacts if c.kind not in ("self", "robot-robot"))
        return CollisionReport(not kept, kept)

    def raw_row(self, loc: str, joints: np.ndarray) -> np.ndarray:
        x, y, yaw = LOCATIONS[loc]
        return np.concatenate([[x, y, 0.0, 0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2)], joints])


def joints_vector(kin: Kin, arms: dict[str, np.ndarray], grips: dict[str, float]) -> np.ndarray:
    q = np.zeros(kin.m.dof)
    for h in HANDS:
        for i, v in zip(kin.arm[h], arms.get(h, retract(h))):
            q[i - 1] = v
        for i in kin.fingers[h]:
            q[i - 1] = FINGER_TRAVEL * grips.get(h, GRIP_OPEN)
    return q


# ----------------------------------------------------------------------------------------- IK search

YAWS = (0.0, -0.2, 0.2, -0.4, 0.4, -0.6, 0.6)


def solve_arm(scene: Scene, hand: str, loc: str, target_of_yaw, grasped: str, rng,
              yaws=YAWS) -> tuple[np.ndarray, float]:
    """The collision-free IK solution nearest to the retracted pose (see the module docstring).

    `grasped` is a section name (a glass stands there, every other section of the location is
    occupied too) or "bottle" (the bottle on the preparation table)."""
    kin = scene.kin
    best, best_cost = None, math.inf
    lo, hi = kin.limits(hand)
    ret = retract(hand)
    for yaw in yaws:
        for q6 in kin.ik(hand, target_of_yaw(yaw), rng, starts=[ret]):
            if np.any(q6 - lo < 0.15) or np.any(hi - q6 < 0.15):
                continue
            cost = float(np.sum(np.abs(q6 - ret) * np.array([1.0, 1.0, 1.0, 0.6, 0.6, 0.3])))
            if cost >= best_cost:
                continue
            row = scene.raw_row(loc, joints_vector(kin, {hand: q6}, {}))
            scene.reset()
            placed = scene.occupy(loc)
            obj = BOTTLE if grasped == "bottle" else placed[grasped]
            if not scene.check(row, 0).collision_free:             # open fingers around the object
                continue
            scene.away(obj)
            if not scene.check(row, 2).collision_free:             # 2 cm from everything else
                continue
            best, best_cost = q6, cost
    scene.reset()
    if best is None:
        raise RuntimeError(f"no collision-free IK solution for the {hand} arm at {loc} ({grasped})")
    return best, best_cost


def compute_all(scene: Scene, log=print) -> dict:
    """Every arm configuration the control files and tampconfigs need."""
    rng = np.random.default_rng(7)
    out = {"section": {}, "bottle": {}, "pour": {}}
    for s in SECTIONS:
        p = to_robot(s.location, s.spot) + np.array([0, 0, GLASS_GRASP_Z])
        for h in HANDS:
            t0 = time.time()
            q, cost = solve_arm(scene, h, s.location, lambda yaw: grasp_target(h, p, yaw), s.name, rng)
            out["section"][(h, s.name)] = q
            log(f"  {h:5s} {s.name:14s} cost {cost:5.2f}  ({time.time() - t0:.1f} s)")
    loc = "PREPARATION-TABLE"
    pb = to_robot(loc, BOTTLE_SPOT) + np.array([0, 0, BOTTLE_GRASP_Z])
    for sec, h in POUR_HAND.items():
        # the bottle may be held either way up; take the grasp whose pour is a pure turn of wrist 3
        found = []
        for up in (HAND_UP[h], -HAND_UP[h]):
            try:
                q, cost = solve_arm(scene, h, loc, lambda yaw: grasp_target(h, pb, yaw, up), "bottle", rng,
                                    yaws=(0.0, -0.2, 0.2))
                over, pour = pour_pose(scene, h, sec, q, rng)
            except RuntimeError:
                continue
            turn = float(np.max(np.abs((pour - over)[:5])))
            found.append((turn > 1e-4, cost, q, over, pour))
        if not found:
            raise RuntimeError(f"no bottle grasp and pour for the {h} arm")
        _, cost, q, over, pour = min(found, key=lambda f: (f[0], f[1]))
        out["bottle"][h], out["pour"][sec] = q, (over, pour)
        log(f"  {h:5s} bottle grasp   cost {cost:5.2f}; pours over {sec}")
    return out


def pour_pose(scene: Scene, h: str, sec: str, grasp_q: np.ndarray, rng) -> tuple[np.ndarray, np.ndarray]:
    """(over, pour): arm poses holding the bottle upright beside the glass, and the same grasp point with
    the bottle tilted by POUR_TILT towards the glass, its mouth MOUTH_ABOVE_RIM above the glass's rim
    (a turn of the wrist about the approach axis)."""
    kin = scene.kin
    loc = "PREPARATION-TABLE"
    t_grasp = kin.tool_pose(h, grasp_q)
    b_home = transform(to_robot(loc, BOTTLE_SPOT))                       # bottle frame, robot frame
    rel = np.linalg.inv(t_grasp) @ b_home                                # bottle in the tool frame
    glass = to_robot(loc, SECTION[sec].spot)
    approach = t_grasp[:3, 2]                                            # tilt about the approach axis,
    tilt = axis_rotation(approach, POUR_TILT)                            # towards the glass
    if (tilt @ np.array([0.0, 0.0, 1.0]))[:2] @ (glass - to_robot(loc, BOTTLE_SPOT))[:2] < 0:
        tilt = axis_rotation(approach, -POUR_TILT)
    axis = tilt @ np.array([0.0, 0.0, 1.0])
    mouth = glass + np.array([0.0, 0.0, GLASS_RIM + MOUTH_ABOVE_RIM])
    grasp_pt = mouth - MOUTH * axis
    b_pour = transform(grasp_pt - BOTTLE_GRASP_Z * axis, tilt)
    b_over = transform(grasp_pt - np.array([0.0, 0.0, BOTTLE_GRASP_Z]))
    grasp_row = scene.raw_row(loc, joints_vector(kin, {h: grasp_q}, {h: GRIP_BOTTLE}))

    def free(q6, level):
        row = scene.raw_row(loc, joints_vector(kin, {h: q6}, {h: GRIP_BOTTLE}))
        scene.reset()
        scene.occupy(loc)
        scene.attach(BOTTLE, grasp_row, h)
        return scene.check(row, 1).collision_free and scene.check(row, level).collision_free

    def best(target, near, level):
        cands = sorted(kin.ik(h, target, rng, starts=[near, grasp_q, retract(h)], n=24),
                       key=lambda q6: float(np.sum(np.abs(q6 - near))))
        return next((q6 for q6 in cands if free(q6, level)), None)

    lo, hi = kin.limits(h)
    for level in (2, 1):
        over = best(b_over @ np.linalg.inv(rel), grasp_q, level)
        if over is None:
            continue
        pour = None
        for turn in (POUR_TILT, -POUR_TILT):                  # first: the same pose, wrist 3 turned
            q6 = over.copy()
            q6[5] += turn
            t = kin.tool_pose(h, q6) @ rel
            if lo[5] < q6[5] < hi[5] and np.allclose(t, b_pour, atol=1e-6) and free(q6, level):
                pour = q6
                break
        pour = pour if pour is not None else best(b_pour @ np.linalg.inv(rel), over, level)
        if pour is not None:
            break
    scene.reset()
    if over is None or pour is None:
        raise RuntimeError(f"no collision-free IK solution for pouring over {sec} with the {h} arm")
    return over, pour


# ----------------------------------------------------------------------------------------- writers


def _f(v: float) -> str:
    t = f"{v:.6f}".rstrip("0").rstrip(".")
    return "0" if t in ("", "-0") else t


def _vec(values) -> str:
    return " ".join(_f(v) for v in values)


def arm_file(h: str, loc: str) -> str:
    return f"madar_{h}_arm_{LOC_FILE[loc]}.cntr"


def hand_file(h: str, section: str) -> str:
    part = "prep_bottle" if section == "bottle" else SECTION[section].file
    return f"madar_{h}_hand_{part}.cntr"


def _offsets(kin: Kin, base, arms_c: dict[str, list[float]], grips: dict[str, float], free=()) -> list[str]:
    """<Offset> lines: base (or 0.5 for controlled axes), both arms, both grippers."""
    lines = []
    if base is None:
        vals = {"X": 0.5, "Y": 0.5, "Z": 0.5, "X1": 0.0, "X2": 0.0, "X3": 0.5}
    else:
        cx, cy, cyaw = base
        vals = {"X": cx, "Y": cy, "Z": 0.5, "X1": 0.0, "X2": 0.0, "X3": cyaw}
    for k, v in vals.items():
        lines.append(f'    <DOF name="{ROBOT}/{k}" value="{_f(v)}"/>')
    for h in HANDS:
        tag = "controlled" if h in free else ("at the section" if h in arms_c else "retracted")
        lines.append(f"    <!-- {h} arm: {tag} -->")
        c = [0.5] * 6 if h in free else arms_c.get(h, to_controls(kin, h, retract(h)))
        for name, v in zip(ARM_LINKS[h], c):
            lines.append(f'    <DOF name="{ROBOT}/{name}" value="{_f(v)}"/>')
    for h in HANDS:
        g = grips.get(h, GRIP_OPEN)
        for closed in (GRIP_GLASS, GRIP_BOTTLE):
            if ("grip", h, closed) in free:
                g = (1 + closed) / 2
        for name in FINGERS[h]:
            lines.append(f'    <DOF name="{ROBOT}/{name}" value="{_f(g)}"/>')
    return lines


def _cntr(comment: str, offsets: list[str], controls: list[tuple[str, list[str]]], coef: float = 1.0) -> str:
    out = ['<?xml version="1.0"?>', f"<!-- {comment}",
           "     Written by problems/bar/tools/compute_controls.py in its write mode "
           "(see problems/bar/README.md). -->",
           "<ControlSet>", "  <Offset>", *offsets, "  </Offset>"]
    for name, dofs in controls:
        inner = "".join(f'<DOF name="{ROBOT}/{d}" value="{_f(coef)}"/>' for d in dofs)
        out.append(f'  <Control name="{name}" eigValue="1">{inner}</Control>')
    out.append("</ControlSet>")
    return "\n".join(out) + "\n"


def write_controls(kin: Kin, res: dict, log=print) -> None:
    CONTROLS.mkdir(exist_ok=True)
    files = {}
    files["madar_base.cntr"] = _cntr(
        "MADAR-like base: x, y, yaw (x = 0.5 + 5 c, y = 0.5 + 4 c, yaw = 2 pi c; X1 = 0 makes the rotation a "
        "pure yaw).\n     Both arms are held in their retracted (carrying) pose and both grippers open by "
        "offsets.",
        _offsets(kin, None, {}, {}), [("x", ["X"]), ("y", ["Y"]), ("yaw", ["X3"])])
    for loc, stem in LOC_FILE.items():
        b = base_controls(loc)
        x, y, yaw = LOCATIONS[loc]
        for h in HANDS:
            files[arm_file(h, loc)] = _cntr(
                f"MADAR-like {h} arm at {loc}: the six {h} arm joints (c = (q + pi) / 2 pi).\n"
                f"     The base is pinned by SE3 offsets at {loc} (x {x}, y {y}, yaw {math.degrees(yaw):g} deg);"
                f"\n     the other arm is retracted, both grippers open.",
                _offsets(kin, b, {}, {}, free=(h,)), [(n, [n]) for n in ARM_LINKS[h]])
    for s in SECTIONS:
        b = base_controls(s.location)
        for h in HANDS:
            c = to_controls(kin, h, res["section"][(h, s.name)])
            files[hand_file(h, s.name)] = _cntr(
                f"MADAR-like {h} gripper at {s.name}: one control moves both fingers, 0 = closed on a glass "
                f"(3 mm from it), 1 = open\n     (finger parameter p = {_f((1 + GRIP_GLASS) / 2)} + "
                f"{_f(1 - GRIP_GLASS)} (c - 0.5): the fingers cannot be driven into the glass).\n"
                f"     Base pinned at {s.location}, the {h} arm at {s.name}, the other arm retracted with its "
                "gripper open.",
                _offsets(kin, b, {h: c}, {}, free=(("grip", h, GRIP_GLASS),)), [(f"{h}_gripper", FINGERS[h])],
                coef=1 - GRIP_GLASS)
    b = base_controls("PREPARATION-TABLE")
    for h in HANDS:
        c = to_controls(kin, h, res["bottle"][h])
        files[hand_file(h, "bottle")] = _cntr(
            f"MADAR-like {h} gripper at the bottle on the preparation table (prepare_drink): one control "
            f"moves both fingers,\n     0 = closed on the bottle (3 mm from it), 1 = open (p = "
            f"{_f((1 + GRIP_BOTTLE) / 2)} + {_f(1 - GRIP_BOTTLE)} (c - 0.5)).\n     Base pinned at "
            f"PREPARATION-TABLE, the {h} arm at the bottle, the other arm retracted with its gripper open.",
            _offsets(kin, b, {h: c}, {}, free=(("grip", h, GRIP_BOTTLE),)), [(f"{h}_gripper", FINGERS[h])],
            coef=1 - GRIP_BOTTLE)
    for name, text in files.items():
        (CONTROLS / name).write_text(text)
    log(f"wrote {len(files)} control files in {CONTROLS}")


TAMPCONFIG_VARIANTS = {
    "bartender.xml": ("pddl/deliver_drink.pddl",
                      "one filled glass to a customer table (glass1 from SHELF_1 to TABLE2-LEFT)"),
    "bartender_two_drinks.xml": ("pddl/deliver_two_drinks.pddl",
                                 "two filled glasses to two tables (glass1 to TABLE1-LEFT, glass2 to "
                                 "TABLE2-LEFT)"),
}


def _pairs():
    locs = list(LOCATIONS)
    return [(a, b) for i, a in enumerate(locs) for b in locs[i + 1:]]


def tampconfig_text(kin: Kin, res: dict, pddl_problem: str, what: str) -> str:
    base_c = {loc: base_controls(loc) for loc in LOCATIONS}
    ret = {h: to_controls(kin, h, retract(h)) for h in HANDS}
    cont = lambda name: CONT_PREFIX + name                          # noqa: E731
    o = ['<?xml version="1.0"?>',
         f"<!-- kauthpy's robotic bartender (problems/bar/): {what}.",
         "     The seed's dialect: one entry per grounded PDDL action a plan can use, the attributes in the",
         "     action's parameter order. Written by problems/bar/tools/compute_controls.py (write mode), which",
         "     also checks every control vector below (problems/bar/README.md has the layout and the numbers).",
         "     Control files are found beside the Kautham problem (problems/bar/), so they are written",
         f"     {CONT_PREFIX}... like the problem's own <Controls>. -->",
         "<Config>",
         "  <Problemfiles>",
         '    <pddldomain name="pddl/robot_bartender.pddl"/>',
         f'    <pddlproblem name="{pddl_problem}"/>',
         '    <kautham name="bar.xml"/>',
         '    <directory name="/problems/bar/"/>   <!-- leading "/": that folder of the repository tree -->',
         '    <graspit name=""/>',
         "  </Problemfiles>",
         "  <States>",
         "    <Initial>",
         "      <!-- x y z of the object's base point, then axis-angle (ax ay az angle), as in <Home> -->"]
    for g, sec in GLASSES.items():
        o.append(f'      <Object name="{g.upper()}" kthname="{g}">{_vec(SECTION[sec].spot)} 0 0 1 0</Object>'
                 f"   <!-- {sec} -->")
    o.append(f'      <Object name="BOTTLE" kthname="{BOTTLE}">{_vec(BOTTLE_SPOT)} 0 0 1 0</Object>'
             "   <!-- on the preparation table -->")
    o.append(f'      <Object name="BOTTLE2" kthname="{STOCK_BOTTLE[0]}">{_vec(STOCK_BOTTLE[1])} 0 0 1 0</Object>'
             "   <!-- stock, shelf board 1 -->")
    o.append(f'      <Robot name="MADAR" controlfile="{cont("madar_base.cntr")}">{_vec(base_c["HOME"])}</Robot>'
             "   <!-- at HOME, arms retracted -->")
    o += ["    </Initial>", "  </States>", "  <Actions>",
          "    <!-- Move: base controls x y yaw of madar_base.cntr (arms retracted); one entry per pair of",
          "         locations, the reverse move is the same entry with Init and Goal swapped -->"]
    for a, b in _pairs():
        o += [f'    <Move robot="MADAR" region_from="{a}" region_to="{b}">',
              "      <Rob>0</Rob>", f"      <Cont>{cont('madar_base.cntr')}</Cont>",
              f"      <InitControls>{_vec(base_c[a])}</InitControls>",
              f"      <GoalControls>{_vec(base_c[b])}</GoalControls>", "    </Move>"]
    link = {h: kin.tool[h] for h in HANDS}
    for loc in LOC_FILE:
        secs = [s for s in SECTIONS if s.location == loc]
        o.append(f"    <!-- ===================== {loc}: sections {', '.join(s.name for s in secs)} -->")
        o.append("    <!-- Approach_section / Retractarm: the six arm joints of "
                 f"madar_<hand>_arm_{LOC_FILE[loc]}.cntr "
                 "(base pinned there); retracted pose <-> the gripper (open) around the section's object -->")
        for s in secs:
            for h in HANDS:
                c = to_controls(kin, h, res["section"][(h, s.name)])
                for tag, ini, goal in (("Approach_section", ret[h], c), ("Retractarm", c, ret[h])):
                    o += [f'    <{tag} robot="MADAR" hand="{HANDS[h]}" location="{loc}" section="{s.name}">',
                          "      <Rob>0</Rob>", f"      <Cont>{cont(arm_file(h, loc))}</Cont>",
                          f"      <InitControls>{_vec(ini)}</InitControls>",
                          f"      <GoalControls>{_vec(goal)}</GoalControls>", f"    </{tag}>"]
        o.append("    <!-- Pick / Place: the gripper control of madar_<hand>_hand_<section>.cntr (base and arm "
                 "pinned at the section): 1 open <-> 0 closed on the glass; <Graspcontrols> is the closed (grasp) "
                 "vector; attach "
                 "<Obj> to <Link> (12 left_tool_link, 23 right_tool_link) -->")
        for s in secs:
            for h in HANDS:
                for g in GLASSES:
                    for tag, ini, goal in (("Pick", HAND_OPEN_C, HAND_CLOSED_C),
                                           ("Place", HAND_CLOSED_C, HAND_OPEN_C)):
                        o += [f'    <{tag} robot="MADAR" hand="{HANDS[h]}" object="{g.upper()}" '
                              f'section="{s.name}">',
                              "      <Rob>0</Rob>", f"      <Obj>{g}</Obj>", f"      <Link>{link[h]}</Link>",
                              f"      <Cont>{cont(hand_file(h, s.name))}</Cont>",
                              f"      <InitControls>{_f(ini)}</InitControls>",
                              f"      <GoalControls>{_f(goal)}</GoalControls>",
                              f"      <Graspcontrols>{_f(HAND_CLOSED_C)}</Graspcontrols>", f"    </{tag}>"]
        if loc == "PREPARATION-TABLE":
            o += ["    <!-- Prepare_drink: the arm on the glass's side (left for PREP-SECTION1, right for",
                  "         PREP-SECTION2) goes retracted -> bottle (InitControls -> GoalControls, arm set",
                  "         <ArmCont> = <Cont>), closes its gripper on the bottle (<HandCont>: HandInitControls 1",
                  "         open -> HandGoalControls 0 closed), attaches <Obj> to <Link>, carries it upright "
                  "beside",
                  f"         the glass (GlassPosition), tilts it {round(math.degrees(POUR_TILT))} deg over the "
                  "glass (PourControls: wrist 3 turns)",
                  "         and back (GlassPosition), puts it back on its spot (GoalControls), opens the gripper,",
                  "         detaches the bottle and retracts (InitControls); arm vectors are in <ArmCont>, hand",
                  "         vectors in <HandCont> -->"]
            for sec, h in POUR_HAND.items():
                over, pour = res["pour"][sec]
                for g in GLASSES:
                    o += [f'    <Prepare_drink robot="MADAR" glass="{g.upper()}" section="{sec}">',
                          "      <Rob>0</Rob>", f"      <Obj>{BOTTLE}</Obj>", f"      <Link>{link[h]}</Link>",
                          f"      <Cont>{cont(arm_file(h, loc))}</Cont>",
                          f"      <ArmCont>{cont(arm_file(h, loc))}</ArmCont>",
                          f"      <HandCont>{cont(hand_file(h, 'bottle'))}</HandCont>",
                          f"      <InitControls>{_vec(ret[h])}</InitControls>",
                          f"      <GoalControls>{_vec(to_controls(kin, h, res['bottle'][h]))}</GoalControls>",
                          f"      <GlassPosition>{_vec(to_controls(kin, h, over))}</GlassPosition>",
                          f"      <PourControls>{_vec(to_controls(kin, h, pour))}</PourControls>",
                          f"      <HandInitControls>{_f(HAND_OPEN_C)}</HandInitControls>",
                          f"      <HandGoalControls>{_f(HAND_CLOSED_C)}</HandGoalControls>",
                          "    </Prepare_drink>"]
    o += ["  </Actions>", "</Config>"]
    return "\n".join(o) + "\n"


def write_tampconfigs(kin: Kin, res: dict, log=print) -> None:
    TAMPCONFIGS.mkdir(exist_ok=True)
    for name, (pddl, what) in TAMPCONFIG_VARIANTS.items():
        (TAMPCONFIGS / name).write_text(tampconfig_text(kin, res, pddl, what))
        log(f"wrote {TAMPCONFIGS / name}")


# ----------------------------------------------------------------------------------------- verification


def _contacts(report) -> str:
    return "; ".join(f"{c.body}/{c.link} x {c.other}/{c.other_link}" for c in report.contacts[:3])


@dataclass
class Verdict:
    entry: str                                       # "Tag arg1 arg2 ..." 
    checks: int
    problems: list[str]

    @property
    def ok(self) -> bool:
        return not self.problems


def _hand_of(entry) -> str:
    v = (entry.attr("hand") or "").upper()
    return next(h for h, n in HANDS.items() if n == v)


def verify_entry(scene: Scene, spec, e) -> Verdict:
    """Check every control vector of one entry in the scene it meets in a plan (module docstring)."""
    tag = e.tag.casefold()
    problems: list[str] = []
    n = 0

    def check(cntr, vec, what, level=0):
        nonlocal n
        n += 1
        if len(vec) != scene.size(cntr):
            problems.append(f"{what}: {len(vec)} values, {Path(cntr).name} has {scene.size(cntr)} controls")
            return False
        try:
            rep = scene.check(scene.conf(cntr, vec), level)
        except Exception as exc:                     # noqa: BLE001 - e.g. a control outside [0, 1]
            problems.append(f"{what}: {exc}")
            return False
        if not rep.collision_free:
            problems.append(f"{what}: {'touch' if level == 0 else 'closer than 2 mm'}: {_contacts(rep)}")
        return rep.collision_free

    def cont(name):
        p = spec.resolve_control(name)
        if p is None:
            problems.append(f"control file {name} not found")
        return p

    if tag == "move":
        c = cont(e.cont)
        if c is None:
            return Verdict(f"{e.tag} {' '.join(e.args)}", n, problems)
        for loc, vec, what in ((e.attr("region_from"), e.init_controls, "InitControls"),
                               (e.attr("region_to"), e.goal_controls, "GoalControls")):
            if tuple(vec) != base_controls(loc):
                problems.append(f"{what} {vec} is not the base pose of {loc} {base_controls(loc)}")
            scene.reset()
            scene.occupy(loc)
            check(c, vec, f"{what} ({loc}, hands empty)")
            scene.reset()
            scene.occupy(loc, keep=("glass1", "glass2"))
            scene.hold("glass1", "left", loc)
            scene.hold("glass2", "right", loc)
            check(c, vec, f"{what} ({loc}, a glass in each hand)")
    elif tag in ("approach_section", "retractarm"):
        h, loc, sec = _hand_of(e), e.attr("location"), e.attr("section")
        c = cont(e.cont)
        if c is None:
            return Verdict(f"{e.tag} {' '.join(e.args)}", n, problems)
        other = "right" if h == "left" else "left"
        for vec, what in ((e.init_controls, "InitControls"), (e.goal_controls, "GoalControls")):
            scene.reset()
            placed = scene.occupy(loc)
            check(c, vec, f"{what} (every section occupied)")
            scene.reset()
            held = "glass1" if loc != "SHELF" else None
            placed = scene.occupy(loc, keep=(held,) if held else ())
            if held is None:                       # on the shelf: the other hand holds SHELF_x's glass
                spare = next(s0 for s0 in placed if s0 != sec)
                held = placed.pop(spare)
                scene.reset()
                scene.occupy(loc, keep=(held,), fixed=placed)
            scene.hold(held, other, loc)
            check(c, vec, f"{what} (the {other} hand holds {held})")
            at_section = (what == "GoalControls") == (tag == "approach_section")
            if at_section:
                scene.reset()
                placed = scene.occupy(loc)
                scene.away(placed[sec])
                check(c, vec, f"{what} (2 cm from all but the object at {sec})", level=2)
    elif tag in ("pick", "place"):
        h, sec, obj = _hand_of(e), e.attr("section"), e.obj
        c = cont(e.cont)
        if c is None:
            return Verdict(f"{e.tag} {' '.join(e.args)}", n, problems)
        loc = SECTION[sec].location
        closed = e.goal_controls if tag == "pick" else e.init_controls
        for vec, what in ((e.init_controls, "InitControls"), (e.goal_controls, "GoalControls")):
            scene.reset()
            scene.occupy(loc, fixed={sec: obj})
            check(c, vec, what)
        if tuple(closed) != tuple(e.grasp_controls.get("1", ())):
            problems.append(f"the closed gripper {closed} differs from <Graspcontrols>")
        scene.reset()
        scene.occupy(loc, fixed={sec: obj})
        try:
            n += 1
            scene.attach(obj, scene.conf(c, closed), h)
            check(c, closed, f"{obj} held at {sec} (2 mm from everything, its support included)", level=1)
        except Exception as exc:                     # noqa: BLE001 - a verdict, not a crash
            problems.append(f"attaching {obj}: {exc}")
    elif tag == "prepare_drink":
        sec, obj = e.attr("section"), e.obj
        h = next(k for k, v in scene.kin.tool.items() if v == e.link)
        arm, hand = cont(e.child("ArmCont").text.strip()), cont(e.child("HandCont").text.strip())
        if arm is None or hand is None:
            return Verdict(f"{e.tag} {' '.join(e.args)}", n, problems)
        glass = (e.attr("glass") or "").lower()
        over = e.child("GlassPosition").floats()
        pours = e.child("PourControls").rows() if e.child("PourControls") is not None else ()
        h_open, h_closed = e.child("HandInitControls").floats(), e.child("HandGoalControls").floats()

        def setup():
            scene.reset()
            scene.occupy("PREPARATION-TABLE", fixed={sec: glass})

        setup()
        check(arm, e.init_controls, "InitControls (retracted)")
        check(arm, e.goal_controls, "GoalControls (at the bottle, open)")
        check(hand, h_open, "HandInitControls")
        check(hand, h_closed, "HandGoalControls")
        if scene.conf(hand, h_open)[7:].tolist() != scene.conf(arm, e.goal_controls)[7:].tolist():
            a = scene.conf(hand, h_open)
            b = scene.conf(arm, e.goal_controls)
            if np.max(np.abs(a - b)) > 1e-6:
                problems.append("HandCont's arm offsets differ from GoalControls in ArmCont")
        try:
            n += 1
            scene.attach(obj, scene.conf(hand, h_closed), h)
            check(hand, h_closed, f"{obj} held (2 mm from everything)", level=1)
            check(arm, over, "GlassPosition (bottle held beside the glass)", level=1)
            for k, pour in enumerate(pours):
                check(arm, pour, f"PourControls row {k + 1} (pouring, 2 mm from everything)", level=1)
            check(arm, e.goal_controls, "GoalControls (bottle held, back on its spot)", level=1)
        except Exception as exc:                     # noqa: BLE001
            problems.append(f"attaching {obj}: {exc}")
    else:
        problems.append(f"unknown action <{e.tag}>")
    return Verdict(f"{e.tag} {' '.join(e.args)}", n, problems)


def verify(paths, log=print) -> bool:
    from kauthpy.formats.tampconfig_xml import check_tampconfig, parse_tampconfig
    scene = Scene()
    all_ok = True
    try:
        for path in paths:
            spec = parse_tampconfig(path)
            issues = check_tampconfig(spec)
            log(f"== {path}: {len(spec.entries)} entries; check_tampconfig: "
                f"{sum(i.level == 'error' for i in issues)} errors, "
                f"{sum(i.level == 'warning' for i in issues)} warnings")
            for i in issues:
                log(f"   {i.level}: {i}")
            all_ok &= not any(i.level == "error" for i in issues)
            for r in spec.robots:
                scene.reset()
                rep = scene.check(scene.conf(spec.resolve_control(r.control_file), r.controls))
                log(f"   {'ok  ' if rep.collision_free else 'FAIL'} <Robot {r.name}> initial controls"
                    + ("" if rep.collision_free else f": {_contacts(rep)}"))
                all_ok &= rep.collision_free
            counts = {}
            for e in spec.entries:
                v = verify_entry(scene, spec, e)
                counts[e.tag] = counts.get(e.tag, 0) + 1
                all_ok &= v.ok
                log(f"   {'ok  ' if v.ok else 'FAIL'} {v.entry:58s} {v.checks:2d} checks"
                    + ("" if v.ok else ": " + " | ".join(v.problems)))
            log("   entries: " + ", ".join(f"{k} {n}" for k, n in counts.items()))
    finally:
        scene.close()
    return all_ok


# ----------------------------------------------------------------------------------------- planning


def _plan(scene: Scene, cntr, init, goal, seed: int, time_limit: float | None):
    from kauthpy.planning import plan
    scene.conf(cntr, init)                                   # load the control set
    t = time.time()
    out = plan(scene.problem, world=scene.worlds[0], init_controls=init, goal_controls=goal, seed=seed,
               time_limit=time_limit)
    return out.solved, time.time() - t, (np.asarray(out.result.path) if out.solved else None)


class Refiner:
    """A reference refinement of a task plan with the tampconfig entries (what `kauthpy solve` must do):
    each step becomes its motions, planned in the collision world with the objects held so far."""

    def __init__(self, scene: Scene, spec, domain):
        self.scene, self.spec = scene, spec
        self.params = {a.name: [p.name for p in a.parameters] for a in domain.actions}
        self.world = scene.worlds[0]

    def reset(self):
        self.scene.reset()
        for o in self.spec.objects:
            x, y, z = o.pose[:3]
            self.world.set_obstacle_pose(o.kthname, np.array([x, y, z, 0.0, 0.0, 0.0, 1.0]))

    def step(self, action, seed: int, time_limit=None) -> list[tuple[str, bool, float]]:
        e = self.spec.find_entry((action.name, *action.args), param_names=self.params[action.name])
        cont = lambda name: self.spec.resolve_control(name)          # noqa: E731
        w, sc = self.world, self.scene
        out = []

        def motion(what, cntr, a, b):
            ok, dt, _ = _plan(sc, cntr, a, b, seed * 1000 + len(out), time_limit)
            out.append((what, ok, dt))
            return ok

        tag = e.tag.casefold()
        if tag in ("move", "approach_section", "retractarm"):
            motion(tag, cont(e.cont), e.init_controls, e.goal_controls)
        elif tag in ("pick", "place"):
            c = cont(e.cont)
            if motion(f"{tag} gripper", c, e.init_controls, e.goal_controls):
                if tag == "pick":
                    w.set_conf(sc.conf(c, e.goal_controls))
                    w.attach(e.obj, e.rob, e.link)
                else:
                    w.set_conf(sc.conf(c, e.goal_controls))
                    w.detach(e.obj)
        elif tag == "prepare_drink":
            arm, hand = cont(e.child("ArmCont").text.strip()), cont(e.child("HandCont").text.strip())
            over = e.child("GlassPosition").floats()
            pours = e.child("PourControls").rows() if e.child("PourControls") is not None else ()
            h0, h1 = e.child("HandInitControls").floats(), e.child("HandGoalControls").floats()
            ok = motion("to the bottle", arm, e.init_controls, e.goal_controls)
            ok = ok and motion("close on the bottle", hand, h0, h1)
            if ok:
                w.set_conf(sc.conf(hand, h1))
                w.attach(e.obj, e.rob, e.link)
            legs = [e.goal_controls, over, *pours, *([over] if pours else []), e.goal_controls]
            for k, (a, b) in enumerate(zip(legs, legs[1:])):
                ok = ok and motion(f"carry {k + 1}", arm, a, b)
            ok = ok and motion("release the bottle", hand, h1, h0)
            if ok:
                w.set_conf(sc.conf(hand, h0))
                w.detach(e.obj)
            ok and motion("retract", arm, e.goal_controls, e.init_controls)
        return out

    def run(self, plan, seed: int, time_limit=None):
        self.reset()
        log = []
        for k, a in enumerate(plan.actions):
            res = self.step(a, seed * 100 + k, time_limit)
            log.append((a, res))
            if not all(ok for _, ok, _ in res):
                return False, log
        return True, log


def simulate(paths, seeds: int, planner: str, time_limit=None, log=print) -> bool:
    from kauthpy.formats.tampconfig_xml import parse_tampconfig
    from kauthpy.task import plan_task
    from kauthpy.task.pddl import load_domain
    ok_all = True
    scene = Scene()
    try:
        for path in paths:
            spec = parse_tampconfig(path)
            f = spec.files
            task = plan_task(f.pddl_domain.path, f.pddl_problem.path, planner=planner)
            domain = load_domain(f.pddl_domain.path)
            ref = Refiner(scene, spec, domain)
            log(f"== {path}: {planner} plan of {len(task.plan.actions)} steps, {seeds} seeds")
            wins, times, worst = 0, [], 0.0
            for seed in range(seeds):
                t = time.time()
                ok, steps = ref.run(task.plan, seed, time_limit)
                times.append(time.time() - t)
                worst = max([worst] + [dt for _, res in steps for _, _, dt in res])
                wins += ok
                if not ok:
                    a, res = steps[-1]
                    log(f"   seed {seed}: FAILED at ({a.name} {' '.join(a.args)}): {res}")
            log(f"   solved {wins}/{seeds}; refinement {np.mean(times):.1f} s mean, {max(times):.1f} s max; "
                f"slowest motion {worst:.2f} s")
            ok_all &= wins == seeds
    finally:
        scene.close()
    return ok_all


# ----------------------------------------------------------------------------------------- main


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--write", action="store_true",
                    help="recompute the IK and rewrite controls/madar_*.cntr and tampconfigs/bartender*.xml")
    ap.add_argument("--plan", type=int, metavar="N", default=0,
                    help="refine the task plan of each tampconfig N times (seeds 0..N-1)")
    ap.add_argument("--planner", default="fast-downward", help="task planner for --plan (default fast-downward)")
    ap.add_argument("--time", type=float, default=None, help="planning time per motion (default: the problem's)")
    ap.add_argument("--tampconfig", action="append", default=None,
                    help="tampconfig(s) to verify / refine (default: both bartender files)")
    args = ap.parse_args(argv)
    paths = [Path(p).resolve() for p in args.tampconfig] if args.tampconfig else \
        [TAMPCONFIGS / n for n in TAMPCONFIG_VARIANTS]
    if args.write:
        scene = Scene()
        try:
            print("inverse kinematics (hand, section, cost = weighted joint distance to the retracted pose):")
            res = compute_all(scene)
            write_controls(scene.kin, res)
            write_tampconfigs(scene.kin, res)
        finally:
            scene.close()
    ok = verify(paths)
    if args.plan:
        ok &= simulate(paths, args.plan, args.planner, args.time)
    print("verdict:", "every entry is fine" if ok else "PROBLEMS (see FAIL lines)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
