"""Kautham's collision verdicts computed with pybullet, on one DIRECT client per world.

Layout (each choice measured against Kautham's verdicts; see docs/benchmarks.md, "Collision checking"):

* every obstacle link is a static (mass 0) body holding its geometry as one concave triangle mesh
  with collision margin 0 (or `touch` if positive), so a body inside a closed obstacle mesh,
  touching no triangle, is not a collision, as with Kautham's FCL mesh-mesh test; a big closed
  convex part of the mesh is a convex body of its own instead, with its triangles kept aside for
  the contacts that could be a piece inside it (`_link_bodies`, `contacts.Certainty`);
* every robot is one pybullet multibody built from kauthpy's own kinematics (Kautham link order and
  joint origins, zero inertial offsets, so pybullet's link frames are the URDF link frames); each
  link is a compound of convex pieces (`hulls.py`) with Bullet's fixed 1 mm margin (MARGIN), which
  the contact test subtracts again, less the up to 0.5 mm a piece of many vertices was simplified
  by (`hulls._simplify`: the piece then grows back over its exact hull, never under it);
  self-collision is on, and `setCollisionFilterPair` removes the pairs Kautham skips (consecutive
  links), while pybullet already skips parent-child pairs;
* one state costs `resetBasePositionAndOrientation` + `resetJointStatesMultiDof` per robot, one
  `performCollisionDetection` and one `getContactPoints`. A contact counts when its distance plus
  the margins is ≤ `touch` (default 0: touching is a collision, as in FCL). Bullet keeps contact
  points from earlier states (persistent manifolds; a point that moved along its normal is never
  dropped, and grows deeper: e.g. a finger that passed through a glass wall), so a reported point
  only names a pair: every reported pair that is not clear by a margin is decided by a fresh
  `getClosestPoints`, deepest first, and the last colliding pairs are re-tested first (HOT_PAIRS);
* link pairs Kautham checks but no joint can move apart are decided once, at build time;
* `is_valid_batch` / `first_invalid` (the motion checker's edge test) decide `batch_slots` states
  per detection pass on a second DIRECT client that holds the obstacles and that many copies of
  every robot, each copy in a collision group of its own slot (`batch_world.py`), with is_valid's rule
  for every state: the same verdicts, fewer pybullet calls per state for light robots;
* in front of all this, when the package was built with its C extension, the compiled checker
  (`fastcheck.py`) decides each row in one C call on the same exact geometry and rules, held
  obstacles included, and leaves to pybullet only the rows within its band of touching (1e-4 per
  metre of the scene), where the two could differ: a world with it gives every verdict a world
  without it (`compiled=False`) gives (benchmarks/fastcheck_agreement.py), 2-20x faster.  pybullet
  is then moved to a row only when something reads its state (`_flush`).
"""

from __future__ import annotations

import math
import warnings
from contextlib import contextmanager
from dataclasses import dataclass, field
from time import perf_counter
from pathlib import Path
from typing import Sequence

import numpy as np

from ..errors import ControlError, KauthpyError, ModelError, QueryError
from ..model.problem import Problem
from ..model.robot import RobotModel
from ..model.se3 import matrix_to_quat, pose_to_matrix, quat_to_matrix, transform
from .batch_world import BatchWorld
from .bullet import quiet_pybullet
from .contacts import (BREAKING, MARGIN, STATIC_GROUP, STATIC_MASK, TRUST, Certainty, margin_of, per_link,
                       sort_points)
from .cspace import SliceTable, band, build_table, slice_polytopes
from .fastcheck import CompiledChecker, Held, RobotSpec, prepare, self_pairs
from .fastcheck import available as compiled_available
from .hulls import TOLERANCE, HullCache

MAX_MULTIBODY_LINKS = 127    # measured: createMultiBody takes 127 links beside the base, GetJointInfo fails past
from .world import CollisionReport, Contact

HOT_PAIRS = 2       # link pairs found colliding lately, re-tested first by a fresh query
HOT_DECAY = 1 / 16  # weight of the newest check in the hot pairs' running hit rate and timings
BATCH_SLOTS = 4     # states one detection pass of is_valid_batch decides (copies of every robot)
BATCH_MAX_LINKS = 12  # batch passes only pay off for light robots (see PybulletWorld.batch_slots)
TABLES_KEPT = 8     # slice tables a world keeps (one per obstacle placement and slice), oldest dropped


@dataclass
class _Robot:
    index: int
    name: str
    model: RobotModel
    body: int
    movable: list[int]              # Kautham indices of the links with a non-fixed joint
    joints: list[int]               # their pybullet joint indices
    home: np.ndarray
    index_of: list[int]             # Kautham link k → pybullet link index (-1: the base)
    link_of: dict[int, int]         # pybullet link index → Kautham link
    se3: bool = False               # does the Conf row hold its base pose (set by _layout)
    start: int = 0                  # first number of this robot in a Conf row
    columns: list[int] = field(default_factory=list)   # positions of the movable joints in the row
    rigid: list[tuple[int, int]] = field(default_factory=list)   # pybullet link pairs decided at build
    margin: float | tuple = MARGIN  # MARGIN less how much its pieces were simplified (see hulls._simplify):
                                    # one number, or one per pybullet link index + 1 (see margin_of)
    exact: int = -1                 # a copy on its exact hulls, outside every detection pass (-1: none)

    def pyb(self, k: int) -> int:
        """pybullet link index of Kautham link k."""
        return self.index_of[k]


@dataclass
class _Obstacle:
    name: str
    model: RobotModel
    collision: bool
    pose: np.ndarray
    joints: np.ndarray
    bodies: list[list[int]] = field(default_factory=list)   # per link its static bodies (see _link_bodies)


@dataclass
class _Attached:
    obstacle: str
    robot: int
    link: int
    relative: np.ndarray            # link → obstacle transform, frozen when attached
    body: int                       # the moving convex stand-in of the obstacle (-1: no collision)
    offset: tuple = ()              # the same transform on pybullet's link frame: (position, quaternion)
    row: list | None = None         # the Conf row of the last move, until the exact pose is computed


class PybulletWorld:
    """Collision world of a loaded problem on its own pybullet DIRECT client (never a GUI).

    touch: a pair collides when its distance is ≤ touch (metres), every pair Kautham checks (a
    robot's own links too: a clearance asks fresh queries of the moving pairs, `_clear`); decompose: how robot links become
    convex pieces ("parts", "hull" or "vhacd", see `HullCache`); cache_dir: where pieces are kept;
    tolerance: how much (metres, < 0.001) a piece of many vertices may be simplified by for speed,
    the verdicts staying those of the exact pieces (0: never simplify); solids: closed convex parts
    of obstacle meshes become convex bodies for speed, the verdicts staying those of their triangles
    (False: every obstacle is one triangle mesh); compiled: decide rows with the compiled checker
    first (fastcheck.py), pybullet deciding only the rows it leaves undecided (False: pybullet alone).
    """

    def __init__(self, problem: Problem, *, touch: float = 0.0, decompose: str = "parts",
                 cache_dir: str | Path | None = None, tolerance: float = TOLERANCE, solids: bool = True,
                 compiled: bool = True):
        self._p = pybullet = quiet_pybullet()
        self.problem = problem
        self.touch = float(touch)
        self.checks = 0
        self.hot_pairs = HOT_PAIRS
        self._hot_rate = 1.0                              # recent share of checks a hot pair decided
        self._t_miss = 0.0                                # seconds the hot queries take when all miss
        self._t_pass = 1.0                                # seconds of a detection pass and its points
        self._hulls = HullCache(cache_dir, decompose, tolerance)
        self._solids = bool(solids)
        self._owner: dict[int, tuple[str, object]] = {}   # body → ("robot"|"obstacle"|"attached", record)
        self._margin: dict[int, float | tuple] = {}      # body -> margin (see margin_of)
        self._dev: dict[int, float | tuple] = {}         # robot body -> how much its pieces were simplified
        self._exact_of: dict[int, int] = {}              # robot -> copy on exact hulls; solid part -> twin
        self._exact_row: list | None = None              # the Conf row the exact copies are at
        self._deep = TRUST                               # how deep a new point must be to decide alone
        self._solid: set[int] = set()                    # static bodies of closed convex obstacle parts
        self._wmin: dict[int, float | tuple] = {}        # robot / held body -> thinnest piece (per link)
        self._concave: set[int] = set()                   # static triangle-mesh bodies
        self._rules = Certainty(self._dev, self._solid, self._wmin, self._margin)
        self._obstacles: dict[str, _Obstacle] = {}
        self._robots: list[_Robot] = []
        self._attached: dict[str, _Attached] = {}
        self._hot: list[tuple] = []                       # (a, b, link a, link b, limit), newest first
        self._seen: dict | None = None                    # obstacle-pair points of the last detection pass
        self._always: list[Contact] = []                  # rigidly joined link pairs touching for good
        self._batch: BatchWorld | None = None            # the second client of is_valid_batch
        self._tables: dict[tuple, SliceTable | None] = {}  # slice_table's answers
        self._fast: CompiledChecker | None = None         # compiled verdicts (fastcheck.py), or None
        self._stale = False                               # pybullet is not at the row _now yet
        self._fresh = True                                # the compiled checker has today's triangles
        self._local: dict[str, list] = {}                 # obstacle -> per link: triangles in its frame
        self._prepared: dict = {}                         # robot / ("held", obstacle) -> prepared pieces
        self._use_compiled = False                        # the compiled checker was asked for and built
        self._moving: list | None = None                  # _moving_pairs, until an attach or detach
        self._edge: tuple | None = None                   # the edge whose last checked row _now is
        self.undecided = 0                                # rows the compiled checker left to pybullet
        # Measured on the planners' own edge checks (docs/benchmarks.md, "Motion planning"): one pass
        # over 4 copies decides an edge's interior states 20-50 % faster than 4 single checks for
        # the cube, the Ele_hole piece, the UR5 and the TX90 mobile base (pybullet's per-call cost
        # and one broad phase shared), but is slower for the two 21-link UR3 + gripper robots of the
        # chess problems, where the per-state work (forward kinematics, narrow phase) dominates and
        # cycling through copies runs colder.  1 = row by row with is_valid.
        links = sum(len(b.model.links) for b in problem.robots)
        self.batch_slots = BATCH_SLOTS if links <= BATCH_MAX_LINKS else 1
        self._cid = pybullet.connect(pybullet.DIRECT)
        if self._cid < 0:
            raise KauthpyError("pybullet could not start a DIRECT client")
        try:
            pybullet.setPhysicsEngineParameter(contactBreakingThreshold=max(BREAKING, self.touch + BREAKING),
                                               physicsClientId=self._cid)
            self._build_obstacles()
            self._build_robots()
            if compiled and compiled_available():
                self._fast = self._compiled()
                self._use_compiled = True
            if problem.attached:
                self.set_conf(problem.conf(problem.init))
                for a in problem.attached:
                    self.attach(a.obstacle, a.robot, a.link)
        except pybullet.error as exc:
            self.close()
            raise ModelError(f"pybullet refused the collision model: {exc}", file=str(problem.file)) from None
        except BaseException:
            self.close()
            raise

    # ------------------------------------------------------------------ construction

    def _build_obstacles(self) -> None:
        cid = self._cid
        states = self.problem.obstacle_states()
        for body in self.problem.obstacles:
            pose, joints = states[body.name]
            ob = _Obstacle(body.name, body.model, body.collision, np.array(pose, float),
                           np.array(joints, float))
            self._obstacles[body.name] = ob
            if not body.collision:
                continue
            frames = body.model.link_transforms(pose_to_matrix(ob.pose), ob.joints)
            margin = max(0.0, self.touch)
            for link, frame in zip(body.model.links, frames):
                bids = []
                for bid, solid, twin in self._link_bodies(link, f"{body.name}/{link.name}", frame, cid, True):
                    self._owner[bid] = ("obstacle", (ob, link.index))
                    self._margin[bid] = margin
                    (self._solid if solid else self._concave).add(bid)
                    if twin >= 0:
                        self._exact_of[bid] = twin
                    bids.append(bid)
                ob.bodies.append(bids)

    def _link_bodies(self, link, what: str, frame: np.ndarray, cid: int,
                     twins: bool) -> list[tuple[int, bool, int]]:
        """The static bodies of an obstacle link on client cid: (body, solid, twin) for each.

        A closed convex part of the mesh is one convex body (solid): Bullet's GJK on it is far cheaper
        than on its triangles (1.8x for the TX90 among its columns).  Kautham tests triangles, so a piece
        wholly inside such a part does not touch it: with twins, each solid gets a copy of its own
        triangles outside every detection pass (twin), which decides when a piece may be inside
        (see Certainty).  The other parts stay one concave triangle mesh (twin -1).
        """
        mesh = self._hulls.triangles(link)
        if mesh is None:
            return []
        p = self._p
        pos, orn = frame[:3, 3].tolist(), matrix_to_quat(frame[:3, :3]).tolist()
        # triangles get no margin, or `touch` when a clearance is asked: Bullet only looks for
        # contacts within the margins (the Minkowski sum is exactly "distance <= touch")
        margin = max(0.0, self.touch)

        def body(shape: int) -> int:
            bid = p.createMultiBody(0, shape, basePosition=pos, baseOrientation=orn, physicsClientId=cid)
            p.changeDynamics(bid, -1, collisionMargin=margin, physicsClientId=cid)
            return bid

        solids, rest = self._hulls.solid_parts(link, mesh) if self._solids else ([], mesh)
        out = []
        for k, (piece, part) in enumerate(solids):
            path = self._hulls.write_obj([piece], tag="solid")
            shape = p.createCollisionShape(p.GEOM_MESH, fileName=str(path), physicsClientId=cid)
            if shape < 0:
                raise ModelError(f"pybullet refused the convex part {k} of {what}")
            twin = -1
            if twins:
                twin = body(self._concave_shape(part, f"{what} (part {k})", cid))
                p.setCollisionFilterGroupMask(twin, -1, 0, 0, physicsClientId=cid)
            out.append((body(shape), True, twin))
        if rest is not None:
            out.append((body(self._concave_shape(rest, what, cid)), False, -1))
        return out

    def _concave_shape(self, mesh, what: str, cid: int | None = None) -> int:
        p = self._p
        cid = self._cid if cid is None else cid
        # from a cache file, never as lists: pybullet 3.2.7 keeps every uploaded vertex list for good
        # (about 58 KB per 300 vertices and world), while a mesh file is read and freed
        try:
            path = self._hulls.write_obj([(mesh.vertices, mesh.faces)], tag="concave")
            sid = p.createCollisionShape(p.GEOM_MESH, fileName=str(path), flags=p.GEOM_FORCE_CONCAVE_TRIMESH,
                                         physicsClientId=cid)
        except ModelError:                  # no cache file can be written (a full disk): lists, kept for good
            sid = p.createCollisionShape(p.GEOM_MESH, vertices=mesh.vertices.tolist(),
                                         indices=mesh.faces.reshape(-1).tolist(),
                                         flags=p.GEOM_FORCE_CONCAVE_TRIMESH, physicsClientId=cid)
        if sid < 0:
            raise ModelError(f"pybullet refused the collision mesh of {what}")
        return sid

    def _convex_shape(self, link, what: str, cid: int | None = None, exact: bool = False) -> int:
        path = self._hulls.link_obj(link, exact=exact)
        if path is None:
            return -1
        cid = self._cid if cid is None else cid
        sid = self._p.createCollisionShape(self._p.GEOM_MESH, fileName=str(path), physicsClientId=cid)
        if sid < 0:
            raise ModelError(f"pybullet refused the convex pieces of {what}")
        return sid

    def _build_robots(self) -> None:
        p = self._p
        for i, body in enumerate(self.problem.robots):
            bid, index_of = self._robot_body(body, self._cid)
            model = body.model
            links = model.links
            movable = [k for k in range(1, len(links)) if links[k].joint_type != "fixed"]
            rob = _Robot(i, body.name, model, bid, movable, [index_of[k] for k in movable],
                         np.array(body.home, float), index_of, {j: k for k, j in enumerate(index_of)})
            # a simplified piece lies up to its deviation inside its exact hull: the contact test
            # grows it back by taking that much off the margin it subtracts, and the pairs that are
            # then within the deviations of touching are decided on a copy built on exact hulls
            dev = [self._hulls.deviation(links[rob.link_of[j]]) for j in range(-1, len(links) - 1)]
            rob.margin = per_link([MARGIN - d for d in dev])
            if max(dev) > 0:
                rob.exact, exact_index = self._robot_body(body, self._cid, exact=True)
                if exact_index != index_of:
                    raise ModelError(f"pybullet numbered the links of the exact copy of robot '{body.name}' "
                                     "differently")
                for link in range(-1, len(links) - 1):
                    p.setCollisionFilterGroupMask(rob.exact, link, 0, 0, physicsClientId=self._cid)
                self._exact_of[bid] = rob.exact
                self._dev[bid] = per_link(dev)
                # a deep point is on an obstacle pair: only the robot side was simplified
                self._deep = max(self._deep, TRUST + max(dev))
            self._wmin[bid] = per_link([self._hulls.min_width(links[rob.link_of[j]])
                                         for j in range(-1, len(links) - 1)])
            self._robots.append(rob)
            self._owner[bid] = ("robot", rob)
            self._margin[bid] = rob.margin
            self._settle_rigid_pairs(rob)
        self._controls = None
        self._now: list = []                         # the Conf row the robots are at
        self._layout()

    def _robot_body(self, body, cid: int, shapes: list[int] | None = None,
                    exact: bool = False) -> tuple[int, list[int]]:
        """Build one robot multibody on client cid; (body id, Kautham link -> pybullet link index)."""
        p = self._p
        model = body.model
        links = model.links
        if shapes is None:
            shapes = [self._convex_shape(link, f"{body.name}/{link.name}", cid, exact) for link in links]
        kinds, axes, pos, orn, parents = [], [], [], [], []
        for link in links[1:]:
            kinds.append(p.JOINT_FIXED if link.joint_type == "fixed" else
                         p.JOINT_REVOLUTE if link.rotational else p.JOINT_PRISMATIC)
            axes.append(link.axis.tolist())
            pos.append(link.origin[:3, 3].tolist())
            orn.append(matrix_to_quat(link.origin[:3, :3]).tolist())
            parents.append(link.parent)     # pybullet: 0 is the base and k is link k-1, i.e. Kautham's k
        n = len(links) - 1
        if n > MAX_MULTIBODY_LINKS:
            raise ModelError(f"robot '{body.name}' has {len(links)} links; pybullet's collision world holds a "
                             f"robot of at most {MAX_MULTIBODY_LINKS + 1} (a base and {MAX_MULTIBODY_LINKS} links)",
                             file=str(model.file))
        home = np.array(body.home, float)
        # base mass > 0: a static base would never be tested against the (static) obstacles
        bid = p.createMultiBody(
            baseMass=1.0, baseCollisionShapeIndex=shapes[0], basePosition=home[:3].tolist(),
            baseOrientation=home[3:].tolist(), linkMasses=[1.0] * n,
            linkCollisionShapeIndices=shapes[1:], linkVisualShapeIndices=[-1] * n,
            linkPositions=pos, linkOrientations=orn, linkInertialFramePositions=[[0.0, 0.0, 0.0]] * n,
            linkInertialFrameOrientations=[[0.0, 0.0, 0.0, 1.0]] * n, linkParentIndices=parents,
            linkJointTypes=kinds, linkJointAxis=axes, flags=p.URDF_USE_SELF_COLLISION,
            physicsClientId=cid)
        if bid < 0:
            raise ModelError(f"pybullet could not build robot '{body.name}'", file=str(model.file))
        index_of = self._link_order(bid, n, body.name, cid)
        for b in range(1, len(links)):          # Kautham skips consecutive links, parent or not
            if links[b].parent != b - 1:
                p.setCollisionFilterPair(bid, bid, index_of[b - 1], index_of[b], 0, physicsClientId=cid)
        return bid, index_of

    def _layout(self) -> None:
        """Where each robot's numbers sit in a Conf row under the problem's current robot control set."""
        controls = self.problem.robot_controls
        states = ([(r.home.tolist(), [0.0] * r.model.dof) for r in self._robots] if self._controls is None
                  else self._split(self._row_now()))
        start, now = 0, []
        for rob, se3, (pose, joints) in zip(self._robots, controls.se3, states):
            rob.se3, rob.start = bool(se3), start
            offset = start + 7 * rob.se3
            rob.columns = [offset + k - 1 for k in rob.movable]
            start = offset + rob.model.dof
            if not rob.se3:                          # Kautham leaves such a robot at its Home
                pose = rob.home.tolist()
                for bid in (rob.body, rob.exact) if rob.exact >= 0 else (rob.body,):
                    self._p.resetBasePositionAndOrientation(bid, pose[:3], pose[3:], physicsClientId=self._cid)
            now += (list(pose) if rob.se3 else []) + list(joints)
        self._row_size = start
        self._now = now
        self._stale = True
        if self._fast is not None:
            for rob in self._robots:
                self._fast.set_layout(rob.index, rob.se3, rob.start)
        self._plan = [(r.body, r.se3, r.start, r.joints, r.columns) for r in self._robots]
        self._hot.clear()
        self._seen = None
        self._exact_row = None
        self._controls = controls

    def _split(self, values) -> list[tuple[list, list]]:
        """(base pose, joint values) of every robot in a Conf row of the current layout."""
        out = []
        for rob in self._robots:
            s = rob.start
            pose = list(values[s:s + 7]) if rob.se3 else rob.home.tolist()
            s += 7 * rob.se3
            out.append((pose, list(values[s:s + rob.model.dof])))
        return out

    def _link_order(self, bid: int, n: int, name: str, cid: int | None = None) -> list[int]:
        """pybullet numbers multibody links depth-first; its link names keep the order they were given."""
        index_of = [-1] + [0] * n
        seen = set()
        cid = self._cid if cid is None else cid
        for j in range(n):
            label = self._p.getJointInfo(bid, j, physicsClientId=cid)[12].decode()
            k = int(label[4:]) if label.startswith("link") and label[4:].isdigit() else -1
            if not 1 <= k <= n or k in seen:
                raise ModelError(f"pybullet renamed the links of robot '{name}' ('{label}'); kauthpy "
                                 "cannot map them back")
            seen.add(k)
            index_of[k] = j
        return index_of

    def _settle_rigid_pairs(self, rob: _Robot) -> None:
        """Decide once the checked link pairs no joint can move apart (e.g. the fixed parts of a hand)."""
        p, cid, links = self._p, self._cid, rob.model.links
        body = rob.exact if rob.exact >= 0 else rob.body     # both still at Home
        limit = self.touch - 2 * MARGIN
        for b in range(2, len(links)):
            for a in range(b - 1):
                if links[b].parent == a or not _rigid(links, a, b):
                    continue
                pts = p.getClosestPoints(body, body, limit, rob.pyb(a), rob.pyb(b), physicsClientId=cid)
                hits = [pt[8] for pt in pts if pt[8] <= limit]
                if hits:
                    self._always.append(Contact("self", rob.name, links[a].name, rob.name, links[b].name,
                                                min(hits) + 2 * MARGIN))
                p.setCollisionFilterPair(rob.body, rob.body, rob.pyb(a), rob.pyb(b), 0, physicsClientId=cid)
                rob.rigid.append((rob.pyb(a), rob.pyb(b)))

    # ------------------------------------------------------------------ lifetime

    def close(self) -> None:
        """Disconnect the pybullet client (idempotent)."""
        batch = getattr(self, "_batch", None)
        if batch is not None:
            self._batch = None
            batch.close()
        cid = getattr(self, "_cid", -1)
        if cid >= 0:
            self._cid = -1
            try:
                self._p.disconnect(physicsClientId=cid)
            except Exception:       # already disconnected, or the interpreter is shutting down
                pass

    @property
    def closed(self) -> bool:
        """True once close() ran: the world answers no more checks."""
        return getattr(self, "_cid", -1) < 0

    def __enter__(self) -> "PybulletWorld":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def __del__(self):
        self.close()

    # ------------------------------------------------------------------ state

    def _values(self, row) -> list:
        if self.problem.robot_controls is not self._controls:
            self._layout()
        values = row.tolist() if isinstance(row, np.ndarray) else list(row)
        if len(values) != self._row_size:
            raise ControlError(f"a Conf row of this problem has {self._row_size} numbers, found {len(values)}",
                               file=str(self.problem.file))
        try:
            total = math.fsum(values)
        except (TypeError, ValueError):
            raise ControlError(f"a Conf row holds numbers only, found {values!r}") from None
        if not math.isfinite(total):
            raise ControlError(f"a Conf row must be finite, found {values!r}")
        return values

    def set_conf(self, row: Sequence[float]) -> None:
        """Move the robots (and what they hold) to a Conf row without checking it."""
        self._apply(self._values(row))

    def _apply(self, values: list) -> None:
        self._now, self._edge = values, None
        self._stale = False
        p, cid = self._p, self._cid
        for body, se3, s, joints, columns in self._plan:
            if se3:
                p.resetBasePositionAndOrientation(body, values[s:s + 3], values[s + 3:s + 7], physicsClientId=cid)
            if joints:
                p.resetJointStatesMultiDof(body, joints, [[values[c]] for c in columns], physicsClientId=cid)
        if self._attached:
            self._move_attached(values)

    def _link_frames(self, rob: _Robot, values) -> list[np.ndarray]:
        s = rob.start
        base = pose_to_matrix(np.asarray(values[s:s + 7], float) if rob.se3 else rob.home)
        s += 7 * rob.se3
        return rob.model.link_transforms(base, np.asarray(values[s:s + rob.model.dof], float))

    def _pyb_link_frame(self, rob: _Robot, link: int) -> tuple:
        """(position, quaternion) of a robot link as pybullet places it now."""
        p, cid = self._p, self._cid
        if link == 0:
            return p.getBasePositionAndOrientation(rob.body, physicsClientId=cid)
        st = p.getLinkState(rob.body, rob.pyb(link), computeForwardKinematics=True, physicsClientId=cid)
        return st[4], st[5]

    def _move_attached(self, values) -> None:
        # The collision stand-in rides on the link as pybullet places it (the link's own geometry),
        # one C++ forward-kinematics call per check; the obstacle's recorded pose (kauthpy's forward
        # kinematics, as Kautham's) is computed only when asked for (`_exact_pose`).
        p, cid = self._p, self._cid
        for att in self._attached.values():
            att.row = values
            if att.body >= 0:
                pos, orn = self._pyb_link_frame(self._robots[att.robot], att.link)
                pos, orn = p.multiplyTransforms(pos, orn, *att.offset)
                p.resetBasePositionAndOrientation(att.body, pos, orn, physicsClientId=cid)

    def _exact_pose(self, att: _Attached) -> None:
        """Bring an attached obstacle's recorded pose to the link's frame at the last Conf row."""
        self._flush()
        if att.row is None:
            return
        t = self._link_frames(self._robots[att.robot], att.row)[att.link] @ att.relative
        self._obstacles[att.obstacle].pose = np.concatenate([t[:3, 3], matrix_to_quat(t[:3, :3])])
        att.row = None

    def link_poses(self, robot: int = 0) -> list[np.ndarray]:
        """World 4x4 frame of every link of a robot as pybullet holds it now."""
        rob = self._robot(robot)
        self._flush()
        p, cid = self._p, self._cid
        out = [_matrix(*p.getBasePositionAndOrientation(rob.body, physicsClientId=cid))]
        n = rob.model.dof
        if n:
            states = p.getLinkStates(rob.body, rob.index_of[1:], computeForwardKinematics=True,
                                     physicsClientId=cid)
            out.extend(_matrix(st[4], st[5]) for st in states)
        return out

    def set_obstacle_pose(self, name: str, pose, joints=None) -> None:
        """Place an obstacle (not an attached one) at a 7-number pose, optionally with joint values."""
        ob = self._obstacle(name)
        if name in self._attached:
            raise QueryError(f"obstacle '{name}' is attached to a robot; detach it before moving it")
        pose = np.asarray(pose, dtype=float).reshape(-1)
        if pose.size != 7 or not np.all(np.isfinite(pose)) or not np.linalg.norm(pose[3:]) > 0:
            raise QueryError(f"an obstacle pose is 7 finite numbers x y z qx qy qz qw with a non-zero "
                             f"quaternion, found {pose.tolist()}")
        if joints is not None:
            joints = np.asarray(joints, dtype=float).reshape(-1)
            if joints.size != ob.model.dof or not np.all(np.isfinite(joints)):
                raise QueryError(f"obstacle '{name}' takes {ob.model.dof} finite joint values, found "
                                 f"{joints.tolist()}")
            ob.joints = joints
        ob.pose = np.concatenate([pose[:3], pose[3:] / np.linalg.norm(pose[3:])])
        self._place_obstacle(ob)

    def obstacle_pose(self, name: str) -> np.ndarray:
        """Current 7-number pose of an obstacle (an attached one follows its link)."""
        ob = self._obstacle(name)
        if name in self._attached:
            self._exact_pose(self._attached[name])
        return ob.pose.copy()

    def _place_obstacle(self, ob: _Obstacle) -> None:
        self._seen = None                  # its stale contact points move with it (see is_valid)
        if ob.collision:
            self._fresh = False            # the compiled checker's triangles, until is_valid asks
        if self._batch is not None:
            self._batch.seen = None
        if not ob.bodies:
            return
        frames = ob.model.link_transforms(pose_to_matrix(ob.pose), ob.joints)
        copies = self._batch.obstacles.get(ob.name, ()) if self._batch is not None else ()
        p = self._p
        for k, (bids, frame) in enumerate(zip(ob.bodies, frames)):
            pos, orn = frame[:3, 3].tolist(), matrix_to_quat(frame[:3, :3]).tolist()
            for j, bid in enumerate(bids):
                p.resetBasePositionAndOrientation(bid, pos, orn, physicsClientId=self._cid)
                if bid in self._exact_of:
                    p.resetBasePositionAndOrientation(self._exact_of[bid], pos, orn, physicsClientId=self._cid)
                if copies:
                    p.resetBasePositionAndOrientation(copies[k][j], pos, orn, physicsClientId=self._batch.cid)

    def _obstacle(self, name: str) -> _Obstacle:
        ob = self._obstacles.get(name)
        if ob is None:
            raise QueryError(f"no obstacle called '{name}' (known: {', '.join(self._obstacles) or 'none'})")
        return ob

    def _robot(self, robot: int | str) -> _Robot:
        if isinstance(robot, str):
            found = [r for r in self._robots if r.name == robot]
            if not found:
                raise QueryError(f"no robot called '{robot}' (known: {', '.join(r.name for r in self._robots)})")
            return found[0]
        if not 0 <= robot < len(self._robots):
            raise QueryError(f"robot index {robot} is out of range (the problem has {len(self._robots)} robots)")
        return self._robots[robot]

    # ------------------------------------------------------------------ attach / detach

    def attach(self, obstacle: str, robot: int | str, link: int | str) -> None:
        """Attach a one-link obstacle to a robot link at the current configuration (Kautham's rules).

        The link→obstacle transform is frozen now; the obstacle then follows the link, is tested
        against the robots as before and, as an attached object, against the other obstacles.
        """
        ob = self._obstacle(obstacle)
        rob = self._robot(robot)
        if isinstance(link, str):
            index = rob.model.link_index(link)
            if index < 0:
                raise QueryError(f"robot '{rob.name}' has no link '{link}'")
            link = index
        if not 0 <= link < len(rob.model.links):
            raise QueryError(f"robot '{rob.name}' has no link {link} (it has {len(rob.model.links)})")
        if obstacle in self._attached:
            raise QueryError(f"obstacle '{obstacle}' is already attached")
        self._flush()
        if len(ob.model.links) != 1:
            raise QueryError(f"obstacle '{obstacle}' has {len(ob.model.links)} links; only a one-link "
                             "obstacle can be attached")
        if ob.collision and self._touches(rob, ob):
            raise QueryError(f"obstacle '{obstacle}' touches robot '{rob.name}'; Kautham does not attach "
                             "an obstacle in collision")
        p, cid = self._p, self._cid
        frame = self._link_frames(rob, self._now)[link]
        relative = np.linalg.inv(frame) @ pose_to_matrix(ob.pose)
        bid = -1
        if ob.collision and ob.bodies and ob.bodies[0]:
            for static in ob.bodies[0]:
                p.setCollisionFilterGroupMask(static, -1, 0, 0, physicsClientId=cid)
            shape = self._convex_shape(ob.model.links[0], f"{obstacle}/{ob.model.links[0].name}", exact=True)
            bid = p.createMultiBody(1.0, shape, basePosition=ob.pose[:3].tolist(),
                                    baseOrientation=ob.pose[3:].tolist(), physicsClientId=cid)
            p.changeDynamics(bid, -1, collisionMargin=MARGIN, physicsClientId=cid)
            # the holding link cannot move relative to the object, and was checked clear just now
            p.setCollisionFilterPair(bid, rob.body, -1, rob.pyb(link), 0, physicsClientId=cid)
            self._margin[bid] = MARGIN
            self._wmin[bid] = self._hulls.min_width(ob.model.links[0], exact=True)
        pos, orn = self._pyb_link_frame(rob, link)
        off = np.linalg.inv(_matrix(pos, orn)) @ pose_to_matrix(ob.pose)
        att = _Attached(obstacle, rob.index, link, relative, bid,
                        (off[:3, 3].tolist(), matrix_to_quat(off[:3, :3]).tolist()))
        if bid >= 0:
            self._owner[bid] = ("attached", att)
        self._attached[obstacle] = att
        self._hot.clear()
        self._seen = None
        self._moving = None
        if self._use_compiled:
            self._fast = self._compiled()

    def _touches(self, rob: _Robot, ob: _Obstacle) -> bool:
        p, cid = self._p, self._cid
        p.performCollisionDetection(physicsClientId=cid)
        for bid in (b for bids in ob.bodies for b in bids):
            for cp in p.getContactPoints(bodyA=rob.body, bodyB=bid, physicsClientId=cid):
                if self._confirm(cp[1], cp[2], cp[3], cp[4]) is not None:
                    return True
        return False

    def detach(self, obstacle: str) -> None:
        """Release an attached obstacle where it is now."""
        ob = self._obstacle(obstacle)
        att = self._attached.get(obstacle)
        if att is None:
            raise QueryError(f"obstacle '{obstacle}' is not attached")
        self._exact_pose(att)
        del self._attached[obstacle]
        p, cid = self._p, self._cid
        if att.body >= 0:
            p.removeBody(att.body, physicsClientId=cid)
            del self._owner[att.body]
            del self._margin[att.body]
            self._wmin.pop(att.body, None)
        if ob.bodies and ob.bodies[0]:
            self._place_obstacle(ob)
            for static in ob.bodies[0]:
                p.setCollisionFilterGroupMask(static, -1, STATIC_GROUP, STATIC_MASK, physicsClientId=cid)
        self._hot.clear()
        self._seen = None
        self._moving = None
        if self._use_compiled:
            self._fast = self._compiled()

    @property
    def attached(self) -> dict[str, tuple[int, int]]:
        """Attached obstacle name → (robot index, link index)."""
        return {k: (a.robot, a.link) for k, a in self._attached.items()}

    # ------------------------------------------------------------------ checks

    def _limit(self, a: int, b: int, la: int, lb: int) -> float:
        """The contact limit of a link pair on exact geometry (the bodies _exact_of maps them to)."""
        return self.touch - self._exact_margin(a, la) - self._exact_margin(b, lb)

    def _confirm(self, a: int, b: int, la: int, lb: int) -> float | None:
        """Distance of a link pair by a fresh query on exact hulls, or None if they do not touch."""
        ea, eb = self._exact_of.get(a, a), self._exact_of.get(b, b)
        if ea != a or eb != b:
            self._sync_exact()
        limit = self._limit(a, b, la, lb)
        pts = self._p.getClosestPoints(ea, eb, limit, la, lb, physicsClientId=self._cid)
        d = min((pt[8] for pt in pts), default=math.inf)
        return d + self.touch - limit if d <= limit else None

    def _exact_margin(self, body: int, link: int) -> float:
        return MARGIN if body in self._dev else margin_of(self._margin[body], link)

    def _hit(self, a: int, b: int, la: int, lb: int, limit: float, d: float) -> bool:
        """Does a pair a fresh query put at d <= limit (on simplified pieces) touch on exact hulls?

        d is any of the query's points within the limit: deep enough, it decides; otherwise the
        exact copies are asked about the whole pair."""
        return (self._rules.certain(d, limit, a, b, la, lb)
                or self._confirm(a, b, la, lb) is not None)

    def _sync_exact(self) -> None:
        """Bring the exact-hull copies to the Conf row the robots are at."""
        values = self._now
        if self._exact_row is values:
            return
        p, cid = self._p, self._cid
        for rob in self._robots:
            if rob.exact < 0:
                continue
            s = rob.start
            if rob.se3:
                p.resetBasePositionAndOrientation(rob.exact, values[s:s + 3], values[s + 3:s + 7],
                                                  physicsClientId=cid)
            if rob.joints:
                p.resetJointStatesMultiDof(rob.exact, rob.joints, [[values[c]] for c in rob.columns],
                                           physicsClientId=cid)
        self._exact_row = values

    def is_valid(self, row: Sequence[float]) -> bool:
        """True when the Conf row is collision-free under Kautham's rules (the planners' hot path)."""
        self.checks += 1
        if self.problem.robot_controls is not self._controls:
            self._layout()                         # the problem's control file was swapped
        values = row.tolist() if isinstance(row, np.ndarray) else list(row)
        try:
            ok = len(values) == self._row_size and math.isfinite(sum(values))
        except TypeError:
            ok = False
        if not ok:
            values = self._values(values)          # raises a clear ControlError
        if self._always:
            self._apply(values)
            return False
        if self._fast is not None:
            if not self._fresh:
                self._refresh()
            verdict = self._fast.verdict(values)
            if verdict >= 0:
                self._now, self._edge, self._stale = values, None, True
                return verdict == 1
            self.undecided += 1
        return self._decide(values)

    def _fast_codes(self, rows: np.ndarray, first_only: bool) -> bytes | None:
        """The compiled checker's codes of checked Conf rows (see CompiledChecker.verdicts), or None
        without it."""
        if self._fast is None:
            return None
        if not self._fresh:
            self._refresh()
        codes = self._fast.verdicts(rows, first_only)
        if codes:
            self._now, self._edge, self._stale = rows[len(codes) - 1].tolist(), None, True
        return codes

    def _decide(self, values: list) -> bool:
        """is_valid's verdict by pybullet, for a checked Conf row."""
        self._apply(values)
        p, cid = self._p, self._cid
        hot = self._hot
        # The hot pairs go first while what their hits save (a detection pass) outweighs what their
        # misses cost: many colliding states in a row, as when a planner extends into an obstacle, or
        # a robot whose detection pass is dear.  Timings steer only the order, never a verdict.
        rate = self._hot_rate
        cleared = hot if rate * self._t_pass >= (1.0 - rate) * self._t_miss else ()
        exact = self._exact_of             # empty unless some pieces were simplified (see _hit)
        if cleared:
            t0 = perf_counter()
            for i, (a, b, la, lb, limit) in enumerate(cleared):
                for pt in p.getClosestPoints(a, b, limit, la, lb, physicsClientId=cid):
                    if pt[8] <= limit:
                        if exact and not self._hit(a, b, la, lb, limit, pt[8]):
                            break          # clear on exact hulls
                        if i:
                            hot.insert(0, hot.pop(i))
                        self._hot_rate += (1.0 - rate) * HOT_DECAY
                        return False
            t1 = perf_counter()
            self._t_miss += (t1 - t0 - self._t_miss) * HOT_DECAY
        else:
            t1 = perf_counter()
        # from here on `cleared` holds the pairs a fresh query has just found clear at this state
        self._hot_rate -= rate * HOT_DECAY
        p.performCollisionDetection(physicsClientId=cid)
        points = p.getContactPoints(physicsClientId=cid)
        self._t_pass += (perf_counter() - t1 - self._t_pass) * HOT_DECAY
        seen, self._seen = self._seen, {}
        if not points:
            return self._clear()
        margin, touch, concave = self._margin, self.touch, self._concave
        pairs, deep = sort_points(points, margin, touch, concave, seen, self._seen, self._deep)
        if deep is not None:
            if not cleared and deep in hot:
                self._hot_rate += HOT_DECAY
            self._remember(deep)
            return False
        for key in sorted(pairs, key=pairs.__getitem__):
            a, b, la, lb, limit = key
            if cleared and key in cleared:
                continue           # the same fresh query would give the same answer
            for pt in p.getClosestPoints(a, b, limit, la, lb, physicsClientId=cid):
                if pt[8] <= limit:
                    if exact and not self._hit(a, b, la, lb, limit, pt[8]):
                        break              # clear on exact hulls
                    if not cleared and key in hot:     # a hot query would have decided it
                        self._hot_rate += HOT_DECAY
                    self._remember(key)
                    return False
        return self._clear()

    def _clear(self) -> bool:
        """With a clearance (touch > 0), no pair of moving bodies is within it: Bullet's detection
        pass reports two robot links (or a held object and a link) only within their 1 mm margins,
        obstacles having touch as their own margin, so those pairs get fresh queries at the limit."""
        if self.touch <= 0.0:
            return True
        p, cid, exact = self._p, self._cid, self._exact_of
        for a, b, la, lb in self._moving_pairs():
            limit = self.touch - margin_of(self._margin[a], la) - margin_of(self._margin[b], lb)
            for pt in p.getClosestPoints(a, b, limit, la, lb, physicsClientId=cid):
                if pt[8] <= limit:
                    if exact and not self._hit(a, b, la, lb, limit, pt[8]):
                        break
                    return False
        return True

    def _self_pairs(self, rob: _Robot) -> list[tuple[int, int]]:
        """The Kautham link pairs (a < b) of a robot checked at every state: Kautham's, less the
        rigidly joined ones decided once at build time (rob.rigid)."""
        rigid = [tuple(sorted((rob.link_of[x], rob.link_of[y]))) for x, y in rob.rigid]
        return self_pairs(rob.model, rigid)

    def _moving_pairs(self) -> list[tuple[int, int, int, int]]:
        """(body, body, pybullet link, pybullet link) of every pair of moving geometry Kautham checks:
        each robot's self pairs, every two robots' links, each held object and the links but its holder
        (kept until an obstacle is attached or detached)."""
        if self._moving is not None:
            return self._moving
        out = []
        for rob in self._robots:
            links = rob.model.links
            out += [(rob.body, rob.body, rob.pyb(a), rob.pyb(b)) for a, b in self._self_pairs(rob)]
            for other in self._robots[rob.index + 1:]:
                out += [(rob.body, other.body, rob.pyb(a), other.pyb(b))
                        for a in range(len(links)) for b in range(len(other.model.links))]
        held = [att for att in self._attached.values() if att.body >= 0]
        for n, att in enumerate(held):
            for rob in self._robots:
                out += [(att.body, rob.body, -1, rob.pyb(k)) for k in range(len(rob.model.links))
                        if not (rob.index == att.robot and k == att.link)]
            out += [(att.body, other.body, -1, -1) for other in held[n + 1:]]
        self._moving = out
        return out

    def slice_table(self, base: Sequence[float], M, lo, hi) -> SliceTable | None:
        """Exact verdicts of the Conf rows base + M z, z in the box [lo, hi], when only one robot's
        base position varies along them (see cspace.py); None when the world cannot give them."""
        values = self._values(base)
        M = np.asarray(M, float)
        lo, hi = np.asarray(lo, float), np.asarray(hi, float)
        if (self._attached or self._always or self.touch != 0.0 or M.ndim != 2
                or M.shape[0] != len(values) or not 1 <= M.shape[1] <= 3):
            return None
        varying = set(np.flatnonzero(np.abs(M).max(axis=1) > 0).tolist())
        robs = [r for r in self._robots if r.se3 and varying and varying <= {r.start, r.start + 1, r.start + 2}]
        if len(robs) != 1:
            return None
        rob = robs[0]
        key = (tuple(r.se3 for r in self._robots), np.asarray(values).tobytes(), M.tobytes(), lo.tobytes(),
               hi.tobytes(),
               tuple((ob.pose.tobytes(), ob.joints.tobytes()) for ob in self._obstacles.values()))
        if key in self._tables:
            return self._tables[key]
        # what the translation cannot change must be clear: self contacts, the others' contacts
        if any(c.kind == "self" or rob.name not in (c.body, c.other) for c in self.check(values).contacts):
            table = None
        else:
            def world_pieces(r: _Robot) -> list[np.ndarray]:
                out = []
                for link, frame in zip(r.model.links, self._link_frames(r, values)):
                    for v, _ in self._hulls.pieces(link, exact=True):
                        out.append(np.asarray(v, float) @ frame[:3, :3].T + frame[:3, 3])
                return out

            tris = self.obstacle_triangles()
            others = [q for r in self._robots if r is not rob for q in world_pieces(r)]
            moving = world_pieces(rob)
            eps = band(tris, *moving, *others)
            polys = slice_polytopes(moving, tris, others, M[rob.start:rob.start + 3], lo, hi, eps)
            table = None if polys is None else build_table(polys, lo, hi, eps)
        if len(self._tables) >= TABLES_KEPT:
            self._tables.pop(next(iter(self._tables)))
        self._tables[key] = table
        return table

    def _link_triangles(self, link) -> np.ndarray:
        """(t, 3, 3) collision triangles of an obstacle link in its own frame."""
        mesh = self._hulls.triangles(link)
        if mesh is None:
            return np.zeros((0, 3, 3))
        return mesh.vertices[mesh.faces]

    def obstacle_triangles(self) -> np.ndarray:
        """(t, 3, 3) world triangles of every collision obstacle not attached, as placed now."""
        triangles = []
        for ob in self._obstacles.values():
            if not ob.collision or ob.name in self._attached:
                continue
            local = self._local.get(ob.name)
            if local is None:
                local = self._local[ob.name] = [self._link_triangles(link) for link in ob.model.links]
            frames = ob.model.link_transforms(pose_to_matrix(ob.pose), ob.joints)
            triangles += [t @ frame[:3, :3].T + frame[:3, 3] for t, frame in zip(local, frames) if len(t)]
        return np.concatenate(triangles) if triangles else np.zeros((0, 3, 3))

    def _refresh(self) -> None:
        """Give the compiled checker the obstacles' triangles where they are now."""
        self._fast.set_triangles(self.obstacle_triangles())
        self._fresh = True

    def _compiled(self) -> CompiledChecker | None:
        """The compiled checker of this world's robots, held and other obstacles (see fastcheck.py),
        or None (with a warning) when it refuses the model; pybullet then decides alone."""
        try:
            return self._build_compiled()
        except (ValueError, MemoryError) as exc:
            warnings.warn(f"{self.problem.file}: the compiled collision checker refused this scene ({exc}); "
                          "pybullet decides every check alone", stacklevel=3)
            return None

    def _build_compiled(self) -> CompiledChecker:
        prepared = self._prepared
        specs = []
        for rob in self._robots:
            links = rob.model.links
            if rob.index not in prepared:
                prepared[rob.index] = [prepare(self._hulls.pieces(link, exact=True)) for link in links]
            held = []
            for att in self._attached.values():
                ob = self._obstacles[att.obstacle]
                if att.robot == rob.index and ob.collision:
                    key = ("held", att.obstacle)
                    if key not in prepared:
                        prepared[key] = prepare(self._hulls.pieces(ob.model.links[0], exact=True))
                    held.append(Held(att.link, att.relative, prepared[key]))
            specs.append(RobotSpec(rob.model, rob.home, prepared[rob.index], self._self_pairs(rob), held))
        fast = CompiledChecker(specs, self.obstacle_triangles(), self.touch)
        for rob in self._robots:
            fast.set_layout(rob.index, rob.se3, rob.start)
        self._fresh = True
        return fast

    def _flush(self) -> None:
        """Bring pybullet to the last row checked (the compiled checker does not move it)."""
        if self._stale:
            row = self._row_now()
            if row:
                self._apply(row)

    def _row_now(self) -> list:
        """The last Conf row checked (the row of an edge the compiled checker walked is computed
        only when asked for)."""
        if self._edge is not None:
            row_between, *args = self._edge
            self._now, self._edge = row_between(*args), None
        return self._now

    def _remember(self, key: tuple) -> None:
        hot = self._hot
        if key in hot:
            hot.remove(key)
        hot.insert(0, key)
        del hot[self.hot_pairs:]

    def _batch_rows(self, rows) -> np.ndarray:
        """Checked (m, d) float array of Conf rows (a clear ControlError otherwise)."""
        if self.problem.robot_controls is not self._controls:
            self._layout()
        arr = np.ascontiguousarray(rows, dtype=float)
        if arr.ndim != 2 or arr.shape[1] != self._row_size:
            raise ControlError(f"expected an (m, {self._row_size}) array of Conf rows, found shape {arr.shape}")
        if not np.isfinite(arr).all():
            bad = arr[~np.isfinite(arr).all(axis=1)][0]
            self._values(bad)                      # raises the ControlError of is_valid
        return arr

    def is_valid_batch(self, rows) -> np.ndarray:
        """(m,) bool verdicts of an (m, d) array of Conf rows, each exactly `is_valid`'s.

        The compiled checker decides them in one call, pybullet the rows it leaves undecided; without
        it, `batch_slots` at a time by one detection pass over copies of the robots in a second
        pybullet client (see `BatchWorld`), or row by row with `is_valid` (an attached obstacle,
        batch_slots <= 1).
        """
        arr = self._batch_rows(rows)
        out = np.ones(len(arr), dtype=bool)
        if self._always:
            self.checks += len(arr)
            out[:] = False
            return out
        codes = self._fast_codes(arr, first_only=False)
        if codes is not None:
            self.checks += len(arr)
            out[:] = np.frombuffer(codes, dtype=np.uint8) == 1
            if 2 in codes:
                for i, code in enumerate(codes):
                    if code == 2:
                        self.undecided += 1
                        out[i] = self._decide(arr[i].tolist())
            return out
        values = arr.tolist()
        batch = self._batch_world()
        if batch is None:
            for i, v in enumerate(values):
                out[i] = self.is_valid(v)
            return out
        k = batch.slots
        for start in range(0, len(values), k):
            part = values[start:start + k]
            out[start:start + len(part)] = batch.verdicts(part, first_only=False)
        self.checks += len(values)
        return out

    def first_invalid(self, rows) -> int:
        """Index of the first row (in the given order) that `is_valid` rejects, or -1 if none.

        The motion checker's call: the compiled checker stops at the first colliding row (pybullet
        deciding the rows before it that it leaves undecided); without it, rows are decided in
        passes of `batch_slots` states and the work stops after the pass that holds the first
        invalid row.  Rows after it are not decided.
        """
        arr = self._batch_rows(rows)
        if not len(arr):
            return -1
        if self._always:
            self.checks += 1
            return 0
        codes = self._fast_codes(arr, first_only=True)
        if codes is not None:
            i = self._first_bad(codes, lambda k: arr[k].tolist())
            self.checks += len(codes) if i < 0 else i + 1
            return i
        values = arr.tolist()
        batch = self._batch_world()
        if batch is None:
            for i, v in enumerate(values):
                if not self.is_valid(v):
                    return i
            return -1
        k = batch.slots
        for start in range(0, len(values), k):
            part = values[start:start + k]
            verdicts = batch.verdicts(part, first_only=True)
            self.checks += len(verdicts)
            if not verdicts[-1]:
                return start + len(verdicts) - 1
        return -1

    def first_invalid_between(self, a: list, b: list, ts: np.ndarray, cols: np.ndarray, lo: np.ndarray,
                              hi: np.ndarray, quats: np.ndarray, qeps: float) -> int | None:
        """Index of the first row of the edge a -> b at the fractions ts (in order; linear, the
        quaternions at quats slerped: the motion checker's interpolation) that is out of bounds (see
        CompiledChecker.between) or that is_valid rejects, or -1; None when the compiled checker is
        not there to answer (then ask first_invalid).  Rows after the first bad one are not decided."""
        if self._fast is None or self._always:
            return None
        if self.problem.robot_controls is not self._controls:
            self._layout()
        if len(a) != self._row_size or len(b) != self._row_size:
            return None                            # first_invalid gives the clear error
        if not self._fresh:
            self._refresh()
        fast = self._fast
        codes = fast.between(a, b, ts, cols, lo, hi, quats, qeps)
        checked = len(codes) - (codes[-1:] == b"\x03")
        self.checks += checked
        if checked:
            self._edge, self._stale = (fast.row_between, a, b, float(ts[checked - 1]), quats, qeps), True
        return self._first_bad(codes, lambda k: fast.row_between(a, b, float(ts[k]), quats, qeps))

    def _first_bad(self, codes: bytes, row) -> int:
        """Index of the first code not free (1) once pybullet has decided the undecided ones (2), or
        -1; row(k) is the Conf row of code k."""
        for k in range(len(codes) - len(codes.lstrip(b"\x01")), len(codes)):
            code = codes[k]
            if code == 1:
                continue
            if code != 2:
                return k
            self.undecided += 1
            if not self._decide(row(k)):
                return k
        return -1

    @contextmanager
    def pybullet_only(self):
        """Inside the block every verdict is pybullet's own, the compiled checker aside (the
        independent re-validation of a path: a second implementation of every check)."""
        self._flush()
        fast, self._fast = self._fast, None
        try:
            yield self
        finally:
            self._fast = fast

    def prepare_batch(self) -> None:
        """Build the batch client now (otherwise the first is_valid_batch / first_invalid builds it)."""
        self._batch_world()

    def _batch_world(self) -> "BatchWorld | None":
        if self._attached or self.batch_slots <= 1 or self.touch > 0.0:
            return None                            # an attached obstacle moves with a link, a clearance
                                                   # asks fresh queries (_clear): one at a time
        b = self._batch
        if b is None or b.slots != self.batch_slots:
            if b is not None:
                b.close()
                self._batch = None
            b = self._batch = BatchWorld(self, self.batch_slots)
        if b.controls is not self._controls:
            b.layout()
        return b

    def check(self, row: Sequence[float]) -> CollisionReport:
        """Verdict and every touching pair of bodies/links for a Conf row (slower than is_valid)."""
        self.set_conf(row)
        self._p.performCollisionDetection(physicsClientId=self._cid)
        self._seen = None                          # a pass is_valid did not record (see is_valid)
        closest: dict[tuple, Contact] = {}        # an obstacle link of several bodies is one pair
        found = self._contacts(self._p.getContactPoints(physicsClientId=self._cid)) + self._always
        if self.touch > 0.0:                       # moving pairs within a clearance (see _clear)
            for a, b, la, lb in self._moving_pairs():
                d = self._confirm(a, b, la, lb)
                if d is not None:
                    found.append(self._describe(a, b, la, lb, d))
        for c in found:
            key = (c.kind, c.body, c.link, c.other, c.other_link)
            if key not in closest or c.distance < closest[key].distance:
                closest[key] = c
        contacts = [closest[k] for k in sorted(closest)]
        return CollisionReport(not contacts, tuple(contacts))

    def _contacts(self, points) -> list[Contact]:
        seen: dict[tuple, float | None] = {}
        for cp in points:
            a, b, la, lb = cp[1], cp[2], cp[3], cp[4]
            key = (a, b, la, lb) if (a, la) <= (b, lb) else (b, a, lb, la)
            if key not in seen:
                seen[key] = self._confirm(a, b, la, lb)
        return [self._describe(*key, d) for key, d in seen.items() if d is not None]

    def _describe(self, a: int, b: int, la: int, lb: int, distance: float) -> Contact:
        order = {"robot": 0, "attached": 1, "obstacle": 2}
        ka, ra = self._owner[a]
        kb, rb = self._owner[b]
        if order[ka] > order[kb] or (ka == kb == "robot" and a != b and ra.index < rb.index):
            a, la, ka, ra, b, lb, kb, rb = b, lb, kb, rb, a, la, ka, ra
        if ka == "robot":
            kind = "self" if a == b else "robot-robot" if kb == "robot" else "robot-obstacle"
        else:
            kind = "attached"
        return Contact(kind, *self._name(ka, ra, la), *self._name(kb, rb, lb), distance)

    def _name(self, kind: str, rec, link: int) -> tuple[str, str]:
        if kind == "robot":
            return rec.name, rec.model.links[rec.link_of[link]].name
        if kind == "attached":
            ob = self._obstacles[rec.obstacle]
            return ob.name, ob.model.links[0].name
        ob, index = rec
        return ob.name, ob.model.links[index].name


def _rigid(links, a: int, b: int) -> bool:
    """True when no movable joint lies on the tree path between links a and b."""
    def chain(k: int) -> list[int]:
        out = []
        while k >= 0:
            out.append(k)
            k = links[k].parent
        return out
    ca, cb = chain(a), chain(b)
    common = next(k for k in ca if k in cb)
    path = ca[:ca.index(common)] + cb[:cb.index(common)]
    return not any(links[k].movable for k in path)


def _matrix(pos, orn) -> np.ndarray:
    return transform(np.asarray(pos, float), quat_to_matrix(np.asarray(orn, float)))


__all__ = ["MARGIN", "PybulletWorld"]
