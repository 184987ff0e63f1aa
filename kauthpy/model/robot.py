"""Kinematic model of a Kautham robot or obstacle: links in URDF order, joints, limits, geometry."""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import ModelError
from ..fileio import MISSING, path_kind, regular
from ..formats.urdf import GeometrySpec, UrdfSpec, parse_urdf
from .se3 import axis_rotation, rpy_to_matrix, transform

ROTATIONAL = ("revolute", "continuous")


class ModelWarning(UserWarning):
    """Something Kautham would refuse or drop, which kauthpy loads anyway (e.g. a missing visual mesh)."""


@dataclass(frozen=True)
class Geometry:
    """A shape in a link frame: `origin` (4x4, translation already times the robot scale)."""

    kind: str                      # "mesh" | "box" | "cylinder" | "sphere"
    size: tuple[float, ...]        # primitive size, already times the robot scale
    path: Path | None              # resolved mesh file
    scale: tuple[float, float, float]  # mesh scale times the robot scale
    origin: np.ndarray


@dataclass(frozen=True)
class Link:
    """One link; link 0 is the base (its `parent` is -1 and its joint fields are unused)."""

    name: str
    index: int
    parent: int
    joint: str | None
    joint_type: str
    origin: np.ndarray             # 4x4 joint origin in the parent frame (translation scaled)
    axis: np.ndarray               # unit joint axis
    lower: float
    upper: float
    weight: float
    collision: tuple[Geometry, ...]
    visual: tuple[Geometry, ...]

    @property
    def movable(self) -> bool:
        """Kautham: a link moves iff its joint is not fixed and its limits differ."""
        return self.joint_type != "fixed" and self.lower != self.upper

    @property
    def rotational(self) -> bool:
        return self.joint_type in ROTATIONAL

    def value(self, param: float) -> float:
        """Joint value for a normalized parameter (clamped to [0,1]); 0 for non-movable links."""
        if not self.movable:
            return 0.0
        p = min(1.0, max(0.0, param))
        v = self.lower + p * (self.upper - self.lower)
        return min(max(v, min(self.lower, self.upper)), max(self.lower, self.upper))


@dataclass(frozen=True)
class RobotModel:
    """A URDF read with Kautham's rules, scaled, with resolved mesh paths."""

    name: str                      # URDF <robot name> (KauthamName is applied by the problem)
    file: Path
    scale: float
    links: tuple[Link, ...]

    @property
    def dof(self) -> int:
        """n = number of links − 1 (fixed links included)."""
        return len(self.links) - 1

    def link_index(self, name: str) -> int:
        """Index of the link called `name`, or -1."""
        for link in self.links:
            if link.name == name:
                return link.index
        return -1

    def link_transforms(self, base: np.ndarray, joints) -> list[np.ndarray]:
        """World 4x4 transform of every link for a base transform and n joint values."""
        out = [base]
        for link in self.links[1:]:
            q = joints[link.index - 1]
            t = out[link.parent] @ link.origin
            if link.joint_type == "fixed" or q == 0.0:
                out.append(t)
            elif link.rotational:
                out.append(t @ transform(rot=axis_rotation(link.axis, q)))
            else:
                out.append(t @ transform(xyz=link.axis * q))
        return out


def _geometry(g: GeometrySpec, urdf_dir: Path, scale: float, file: str, visual: bool,
              missing: list[tuple[str, str]]) -> Geometry | None:
    origin = transform(np.array(g.xyz) * scale, rpy_to_matrix(*g.rpy))
    if g.kind == "mesh":
        fn = g.filename or ""
        if fn.startswith("package://") or fn.startswith("file://"):
            fn = fn.split("://", 1)[1]
            if g.filename.startswith("package://"):
                fn = fn.split("/", 1)[1] if "/" in fn else fn
        # Kautham concatenates the URDF directory and the filename, so "/meshes/x.dae" is relative.
        path = urdf_dir / fn.lstrip("/")
        if not regular(path) and Path(fn).is_absolute():
            path = Path(fn)
        kind = path_kind(path)
        if kind is not None:
            found = f"not found (looked for {path})" if kind == MISSING else f"{path} is {kind}, not a mesh file"
            if visual:
                missing.append((fn, f"visual mesh '{g.filename}' (line {g.line}): {found}"))
                return None
            raise ModelError(f"collision mesh '{g.filename}': {found}", file=file, line=g.line, element="mesh")
        return Geometry("mesh", (), path.resolve(), tuple(s * scale for s in g.mesh_scale), origin)
    return Geometry(g.kind, tuple(s * scale for s in g.size), None, (scale,) * 3, origin)


def build_robot(spec: UrdfSpec, scale: float = 1.0) -> RobotModel:
    """Build the kinematic model of a parsed URDF, checking its joint tree."""
    file = spec.file
    urdf_dir = Path(file).resolve().parent
    by_child: dict[str, object] = {}
    link_names = [link.name for link in spec.links]
    if len(set(link_names)) != len(link_names):
        dup = next(n for n in link_names if link_names.count(n) > 1)
        raise ModelError(f"link name '{dup}' is declared twice", file=file, element="link")
    for j in spec.joints:
        for end in (j.parent, j.child):
            if end not in link_names:
                raise ModelError(f"joint '{j.name}' names link '{end}', which is not declared",
                                 file=file, line=j.line, element="joint")
        if j.child in by_child:
            raise ModelError(f"link '{j.child}' is the child of two joints", file=file, line=j.line,
                             element="joint")
        by_child[j.child] = j
    if spec.links[0].name in by_child:
        raise ModelError(f"the first link '{spec.links[0].name}' is Kautham's base but is the child "
                         "of a joint", file=file, line=by_child[spec.links[0].name].line, element="joint")
    index = {n: i for i, n in enumerate(link_names)}
    links: list[Link] = []
    missing: list[tuple[str, str]] = []          # (file name, why) of each visual mesh left out
    for i, ls in enumerate(spec.links):
        visual = tuple(g for g in (_geometry(v, urdf_dir, scale, file, True, missing)
                                   for v in ls.visuals) if g is not None)
        collision = tuple(_geometry(c, urdf_dir, scale, file, False, missing) for c in ls.collisions)
        if not ls.visuals:
            raise ModelError(f"link '{ls.name}' has no <visual> (Kautham requires one)", file=file,
                             line=ls.line, element="link")
        if not collision:
            collision = visual
            if not visual:
                why = f": {missing[-1][1]}" if missing else ""
                raise ModelError(f"link '{ls.name}' has no geometry that can be loaded{why}", file=file,
                                 line=ls.line, element="link")
        if i == 0:
            links.append(Link(ls.name, 0, -1, None, "fixed", np.eye(4), np.array([1.0, 0, 0]), 0.0,
                              0.0, 1.0, collision, visual))
            continue
        j = by_child.get(ls.name)
        if j is None:
            raise ModelError(f"link '{ls.name}' is not the child of any joint (only the first link "
                             "may be the base)", file=file, line=ls.line, element="link")
        parent = index[j.parent]
        if j.parent == ls.name:
            raise ModelError(f"joint '{j.name}' connects link '{ls.name}' to itself", file=file, line=j.line,
                             element="joint")
        if parent >= i:
            raise ModelError(f"link '{ls.name}' is declared before its parent '{j.parent}' (Kautham "
                             "would leave it unlinked)", file=file, line=j.line, element="joint")
        axis = np.array(j.axis, dtype=float)
        norm = np.linalg.norm(axis)
        if norm == 0 and j.type == "fixed":
            axis, norm = np.array([1.0, 0.0, 0.0]), 1.0      # urdfdom does not read a fixed joint's axis
        elif norm == 0:
            raise ModelError(f"joint '{j.name}' has a zero axis", file=file, line=j.line, element="axis")
        axis = axis / norm
        lower, upper = j.soft if j.soft is not None else (j.lower, j.upper)
        if j.type == "continuous":
            lower, upper = -2 * math.pi, 2 * math.pi
        elif j.type not in ROTATIONAL + ("fixed",):
            lower, upper = lower * scale, upper * scale
        origin = transform(np.array(j.xyz) * scale, rpy_to_matrix(*j.rpy))
        links.append(Link(ls.name, i, parent, j.name, j.type, origin, axis, lower, upper, j.weight,
                          collision, visual))
    if missing:
        warnings.warn(ModelWarning(f"{file}: visual mesh(es) not found, drawn without them: "
                                   + ", ".join(sorted({fn for fn, _ in missing}))), stacklevel=2)
    return RobotModel(spec.name, Path(file).resolve(), scale, tuple(links))


def load_robot(path: str | Path, scale: float = 1.0) -> RobotModel:
    """Read a URDF file and build its model (only .urdf is accepted, as in Kautham)."""
    p = Path(path)
    if p.suffix.lower() == ".dh":
        raise ModelError(".dh files are no longer supported by Kautham; convert it to URDF", file=str(p))
    if p.suffix.lower() != ".urdf":
        raise ModelError(f"robots and obstacles must be URDF files (found '{p.suffix}'); wrap the mesh "
                         "in a URDF", file=str(p))
    return build_robot(parse_urdf(p), scale)
