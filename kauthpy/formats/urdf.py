"""URDF as Kautham reads it: links in document order, joints, limits, visual and collision geometry.

Kautham's reader differs from generic URDF loaders (yourdfpy, pybullet) in ways that change the
result, so this module reads the XML itself: links are taken in document order (link 0 is the base
whatever the joints say), `<collision_checking>` (a Kautham extension) takes precedence over
`<collision>`, `<safety_controller>` soft limits replace `<limit>`, a joint may carry a Kautham
`<weight value>`, `<mimic>` is ignored, and materials without a name are tolerated.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..errors import ModelError
from .xmlio import MAX_NUMBER, MIN_SCALE, attr_bounded, child, children, decimal, nonfinite_word, parse_xml, tag


@dataclass(frozen=True)
class GeometrySpec:
    """One <visual>, <collision> or <collision_checking> geometry."""

    kind: str                                  # "mesh" | "box" | "cylinder" | "sphere"
    size: tuple[float, ...]                    # box (x,y,z); cylinder (radius, length); sphere (radius,)
    filename: str | None                       # mesh filename as written
    mesh_scale: tuple[float, float, float]
    xyz: tuple[float, float, float]
    rpy: tuple[float, float, float]
    line: int


@dataclass(frozen=True)
class LinkSpec:
    name: str
    visuals: tuple[GeometrySpec, ...]
    collisions: tuple[GeometrySpec, ...]      # <collision_checking> if any, else <collision>
    line: int


@dataclass(frozen=True)
class JointSpec:
    name: str
    type: str
    parent: str
    child: str
    xyz: tuple[float, float, float]
    rpy: tuple[float, float, float]
    axis: tuple[float, float, float]
    lower: float
    upper: float
    soft: tuple[float, float] | None           # safety_controller soft limits, when present
    weight: float
    line: int


@dataclass(frozen=True)
class UrdfSpec:
    file: str
    name: str
    links: tuple[LinkSpec, ...]
    joints: tuple[JointSpec, ...]


JOINT_TYPES = ("revolute", "continuous", "prismatic", "fixed")


def _vec(el, name: str, default: tuple[float, ...], file: str) -> tuple[float, ...]:
    text = el.get(name) if el is not None else None
    if text is None or not text.strip():
        return default
    parts = text.split()
    if len(parts) != len(default):
        raise ModelError(f"attribute '{name}': expected {len(default)} numbers, found {text!r}",
                         file=file, line=el.sourceline, element=tag(el))
    out = []
    for p in parts:
        value = float("nan") if nonfinite_word(p) else decimal(p)
        if value is None:
            raise ModelError(f"attribute '{name}': expected a number, found {p!r}", file=file,
                             line=el.sourceline, element=tag(el)) from None
        out.append(value)
        if not abs(out[-1]) <= MAX_NUMBER:          # also NaN
            raise ModelError(f"attribute '{name}': expected finite numbers of at most {MAX_NUMBER:g} in size, "
                             f"found {text!r}", file=file, line=el.sourceline, element=tag(el))
    return tuple(out)


def _number(el, name: str, default: float | None, file: str, *, positive: bool = False) -> float:
    return attr_bounded(el, name, default, file=file, positive=positive, error=ModelError)


def _geometry(el, file: str) -> GeometrySpec | None:
    g = child(el, "geometry")
    if g is None:
        raise ModelError("missing <geometry>", file=file, line=el.sourceline, element=tag(el))
    shapes = children(g)
    if not shapes:
        raise ModelError("empty <geometry>", file=file, line=g.sourceline, element="geometry")
    s = shapes[0]
    origin = child(el, "origin")
    xyz = _vec(origin, "xyz", (0.0, 0.0, 0.0), file)
    rpy = _vec(origin, "rpy", (0.0, 0.0, 0.0), file)
    if s.tag == "mesh":
        fn = (s.get("filename") or "").strip()
        if not fn:
            raise ModelError("<mesh> without a filename", file=file, line=s.sourceline, element="mesh")
        scale = _vec(s, "scale", (1.0, 1.0, 1.0), file)
        if any(abs(f) < MIN_SCALE for f in scale):
            raise ModelError(f"attribute 'scale': a mesh scaled by less than {MIN_SCALE:g} in size is flat or "
                             f"vanishes, found {s.get('scale')!r}", file=file, line=s.sourceline, element="mesh")
        return GeometrySpec("mesh", (), fn, scale, xyz, rpy, s.sourceline)
    if s.tag == "box":
        if not (s.get("size") or "").strip():
            _missing(s, "size", file)
        size = _vec(s, "size", (0.0, 0.0, 0.0), file)
        if not min(size) > 0:
            raise ModelError(f"attribute 'size': a box needs three positive sizes, found {s.get('size')!r}",
                             file=file, line=s.sourceline, element="box")
        return GeometrySpec("box", size, None, (1.0, 1.0, 1.0), xyz, rpy, s.sourceline)
    if s.tag == "cylinder":
        return GeometrySpec("cylinder", (_number(s, "radius", None, file, positive=True),
                                         _number(s, "length", None, file, positive=True)),
                            None, (1.0, 1.0, 1.0), xyz, rpy, s.sourceline)
    if s.tag == "sphere":
        return GeometrySpec("sphere", (_number(s, "radius", None, file, positive=True),), None,
                            (1.0, 1.0, 1.0), xyz, rpy, s.sourceline)
    raise ModelError(f"unsupported geometry <{s.tag}> (expected mesh, box, cylinder or sphere)",
                     file=file, line=s.sourceline, element=s.tag)


def _missing(el, name: str, file: str):
    raise ModelError(f"missing attribute '{name}'", file=file, line=el.sourceline, element=tag(el))


def _joint(el, file: str) -> JointSpec:
    name = (el.get("name") or "").strip()
    jtype = (el.get("type") or "").strip()
    if not jtype:
        raise ModelError(f"joint '{name}' has no type", file=file, line=el.sourceline, element="joint")
    if jtype not in JOINT_TYPES:
        raise ModelError(f"joint '{name}' has type {jtype!r}; Kautham reads {', '.join(JOINT_TYPES)}", file=file,
                         line=el.sourceline, element="joint")
    p, c = child(el, "parent"), child(el, "child")
    if p is None or c is None or not p.get("link") or not c.get("link"):
        raise ModelError(f"joint '{name}' needs <parent link> and <child link>", file=file,
                         line=el.sourceline, element="joint")
    origin = child(el, "origin")
    axis = _vec(child(el, "axis"), "xyz", (1.0, 0.0, 0.0), file)
    lim = child(el, "limit")
    lower = _number(lim, "lower", 0.0, file) if lim is not None else 0.0
    upper = _number(lim, "upper", 0.0, file) if lim is not None else 0.0
    if lower > upper and jtype in ("revolute", "prismatic"):
        raise ModelError(f"joint '{name}': lower limit {lower:g} above the upper limit {upper:g}", file=file,
                         line=lim.sourceline, element="limit")
    sc = child(el, "safety_controller")
    soft = None
    if sc is not None:
        soft = (_number(sc, "soft_lower_limit", 0.0, file), _number(sc, "soft_upper_limit", 0.0, file))
        if soft[0] > soft[1] and jtype in ("revolute", "prismatic"):
            raise ModelError(f"joint '{name}': soft lower limit {soft[0]:g} above the soft upper limit {soft[1]:g}",
                             file=file, line=sc.sourceline, element="safety_controller")
    w = child(el, "weight")
    weight = _number(w, "value", 1.0, file, positive=True) if w is not None else 1.0
    return JointSpec(name, jtype, p.get("link").strip(), c.get("link").strip(),
                     _vec(origin, "xyz", (0.0, 0.0, 0.0), file), _vec(origin, "rpy", (0.0, 0.0, 0.0), file),
                     axis, lower, upper, soft, weight, el.sourceline)


def parse_urdf(path: str | Path) -> UrdfSpec:
    """Parse a URDF file the way Kautham does (see the module docstring)."""
    file = str(path)
    root = parse_xml(path, "URDF file")
    if tag(root) != "robot":
        raise ModelError(f"expected root element <robot>, found <{tag(root)}>", file=file,
                         line=root.sourceline)
    name = (root.get("name") or "").strip()
    links = []
    for el in children(root, "link"):
        lname = (el.get("name") or "").strip()
        if not lname:
            raise ModelError("<link> without a name", file=file, line=el.sourceline, element="link")
        visuals = tuple(_geometry(v, file) for v in children(el, "visual"))
        checking = children(el, "collision_checking")
        colls = tuple(_geometry(v, file) for v in (checking or children(el, "collision")))
        links.append(LinkSpec(lname, visuals, colls, el.sourceline))
    if not links:
        raise ModelError("URDF has no <link>", file=file, line=root.sourceline, element="robot")
    joints = tuple(_joint(j, file) for j in children(root, "joint"))
    return UrdfSpec(file, name, tuple(links), joints)
