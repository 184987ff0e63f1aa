"""The second pybullet client of a PybulletWorld: copies of every robot, one detection pass for
several Conf rows (PybulletWorld.is_valid_batch)."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from ..errors import KauthpyError, ModelError
from ..model.se3 import pose_to_matrix
from .contacts import BREAKING, STATIC_GROUP, Certainty, sort_points

if TYPE_CHECKING:
    from .pybullet_world import PybulletWorld

PARK = 1.0e4       # where unused copies wait, far from everything and from each other


class BatchWorld:
    """A second DIRECT client holding the obstacles and `slots` copies of every robot.

    Copy k of every robot is in collision group 1 << (k + 2) with mask group | static, so copies of
    different slots never meet, while each slot sees the obstacles, its own robots' self pairs (with
    the same pair filters as the main world) and its robot-robot pairs: one detection pass decides
    `slots` states.  Every state is decided with `is_valid`'s rule (every pair reported past the limit,
    and every obstacle pair, gets a fresh getClosestPoints on that slot's copies), so its verdict is
    the same.  A slot not used by a pass is parked far away at the last state it proved collision-free.
    """

    def __init__(self, world: PybulletWorld, slots: int):
        p = self._p = world._p
        self.world = world
        self.slots = int(slots)
        self.cid = p.connect(p.DIRECT)
        if self.cid < 0:
            raise KauthpyError("pybullet could not start a second DIRECT client")
        self.margin: dict[int, float | tuple] = {}
        self.dev: dict[int, float | tuple] = {}    # robot copy -> how much its pieces were simplified
        self.wmin: dict[int, float | tuple] = {}   # robot copy -> thinnest piece per link
        self.solid: set[int] = set()               # copies of closed convex obstacle parts
        self.rules = Certainty(self.dev, self.solid, self.wmin, self.margin)
        self.concave: set[int] = set()
        self.obstacles: dict[str, list[int]] = {}
        self.slot_of: dict[int, int] = {}
        self.bodies: list[list[int]] = []          # slot -> body of each robot
        self.controls = None
        try:
            self._build()
        except BaseException:
            self.close()
            raise

    def _build(self) -> None:
        p, cid, w = self._p, self.cid, self.world
        p.setPhysicsEngineParameter(contactBreakingThreshold=max(BREAKING, w.touch + BREAKING), physicsClientId=cid)
        margin = max(0.0, w.touch)
        for name, ob in w._obstacles.items():
            copies = []
            if ob.bodies:
                frames = ob.model.link_transforms(pose_to_matrix(ob.pose), ob.joints)
                for link, frame in zip(ob.model.links, frames):
                    bids = []
                    for bid, solid, _ in w._link_bodies(link, f"{name}/{link.name}", frame, cid, False):
                        self.margin[bid] = margin
                        (self.solid if solid else self.concave).add(bid)
                        bids.append(bid)
                    copies.append(bids)
            self.obstacles[name] = copies
        shapes = [[w._convex_shape(link, f"{rob.name}/{link.name}", cid) for link in rob.model.links]
                  for rob in w._robots]
        for k in range(self.slots):
            group = 1 << (k + 2)
            row = []
            for rob, body, sh in zip(w._robots, w.problem.robots, shapes):
                bid, index_of = w._robot_body(body, cid, sh)
                if index_of != rob.index_of:
                    raise ModelError(f"pybullet numbered the links of a copy of robot '{rob.name}' differently")
                for a, b in rob.rigid:
                    p.setCollisionFilterPair(bid, bid, a, b, 0, physicsClientId=cid)
                for link in range(-1, p.getNumJoints(bid, physicsClientId=cid)):
                    p.setCollisionFilterGroupMask(bid, link, group, group | STATIC_GROUP, physicsClientId=cid)
                self.margin[bid] = rob.margin
                if rob.body in w._dev:
                    self.dev[bid] = w._dev[rob.body]
                self.wmin[bid] = w._wmin[rob.body]
                self.slot_of[bid] = k
                row.append(bid)
            self.bodies.append(row)
        self.seen: dict | None = None              # obstacle-pair points of the last pass (see sort_points)
        self.safe: list | None = None              # a row proved collision-free, for parking
        self.parked = [False] * self.slots
        self.state_ok = [False] * self.slots      # the slot's state was proved collision-free
        for k in range(self.slots):
            self._park(k)

    def layout(self) -> None:
        """Follow the main world's Conf-row layout (the problem's robot control set)."""
        w = self.world
        self.plans = [[(bid,) + plan[1:] for bid, plan in zip(row, w._plan)] for row in self.bodies]
        self.homes = [(r.home[:3].tolist(), r.home[3:].tolist(), r.se3) for r in w._robots]
        self.controls = w._controls
        self.safe = None
        self.seen = None
        for k in range(self.slots):
            self.parked[k] = False
            self.state_ok[k] = False
            self._park(k)

    def _park(self, k: int) -> None:
        p, cid = self._p, self.cid
        if not self.state_ok[k] and self.safe is not None:
            self._apply(k, self.safe)              # no self-collision while waiting
            self.state_ok[k] = True
        for r, bid in enumerate(self.bodies[k]):
            p.resetBasePositionAndOrientation(bid, [PARK + 100.0 * k, PARK + 100.0 * r, PARK], [0, 0, 0, 1],
                                              physicsClientId=cid)
        self.parked[k] = True

    def _apply(self, k: int, values: list) -> None:
        p, cid = self._p, self.cid
        if self.parked[k]:
            for bid, (pos, orn, se3) in zip(self.bodies[k], self.homes):
                if not se3:
                    p.resetBasePositionAndOrientation(bid, pos, orn, physicsClientId=cid)
            self.parked[k] = False
        for body, se3, s, joints, columns in self.plans[k]:
            if se3:
                p.resetBasePositionAndOrientation(body, values[s:s + 3], values[s + 3:s + 7], physicsClientId=cid)
            if joints:
                p.resetJointStatesMultiDof(body, joints, [[values[c]] for c in columns], physicsClientId=cid)

    def verdicts(self, part: list[list[float]], first_only: bool) -> list[bool]:
        """Verdicts of up to `slots` rows from one detection pass; with first_only, up to the first False."""
        p, cid = self._p, self.cid
        m = len(part)
        for k, values in enumerate(part):
            self._apply(k, values)
        for k in range(m, self.slots):
            if not self.parked[k]:
                self._park(k)
        p.performCollisionDetection(physicsClientId=cid)
        points = p.getContactPoints(physicsClientId=cid)
        seen, self.seen = self.seen, {}
        pairs: list[dict] = [{} for _ in range(m)]
        deep: list = [None] * m
        if points:
            by_slot: list[list] = [[] for _ in range(self.slots)]
            slot_of = self.slot_of
            for cp in points:
                k = slot_of.get(cp[1])
                by_slot[slot_of[cp[2]] if k is None else k].append(cp)
            margin, touch, concave = self.margin, self.world.touch, self.concave
            for k, got in enumerate(by_slot):       # every slot's points go on record
                if got:
                    found = sort_points(got, margin, touch, concave, seen, self.seen, self.world._deep)
                    if k < m:
                        pairs[k], deep[k] = found
        out = []
        certain = self.rules.certain
        for k in range(m):
            ok = deep[k] is None
            if ok and pairs[k]:
                got = pairs[k]
                for a, b, la, lb, limit in sorted(got, key=got.__getitem__):
                    d = min((pt[8] for pt in p.getClosestPoints(a, b, limit, la, lb, physicsClientId=cid)),
                            default=math.inf)
                    if d <= limit:
                        # not sure (simplified pieces, or a piece that may be inside a convex part):
                        # the main world decides the state on its exact copies
                        if certain(d, limit, a, b, la, lb):
                            ok = False
                        else:
                            ok = self.world.is_valid(part[k])
                            self.world.checks -= 1     # counted by the batch call already
                        break
            self.state_ok[k] = ok
            out.append(ok)
            if ok:
                self.safe = part[k]
            elif first_only:
                for j in range(k + 1, m):
                    self.state_ok[j] = False
                break
        return out

    def close(self) -> None:
        cid = self.cid
        if cid >= 0:
            self.cid = -1
            try:
                self._p.disconnect(physicsClientId=cid)
            except Exception:
                pass


__all__ = ["BatchWorld"]
