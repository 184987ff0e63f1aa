"""Open Inventor 2.1 ASCII and VRML (1.0, common 2.0 subset) geometry, read the way Coin does.

A lark LALR grammar turns the text into nodes; a small traversal then replays Coin's state rules
(Separator saves transform and material, Group does not, DEF/USE share a node) and yields one
`Shape` per Cube/Sphere/Cylinder/Cone/face set, with its transform in the file frame.

Nodes it does not know are skipped whole, fields and children included. Nodes it knows are checked
like Coin does: an unknown field, a missing or extra number, or a stray value raises `MeshError`
naming the file and line.

Simplifications (Coin is the reference): polygons are fan-triangulated (right for the default
`ShapeHints { faceType CONVEX }`); `parts`, `side`, `top` and `bottom` of cylinders and cones are
ignored (always closed); `LOD` shows its first (most detailed) child; `PROTO` instances,
`Inline`/`WWWInline`/`File`, text, NURBS, `QuadMesh`, `ElevationGrid` and `Extrusion` give no
geometry; a missing header is read as Inventor.
"""

from __future__ import annotations

import gzip
import math
import re
import warnings
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import lark
import numpy as np

from kauthpy.errors import MeshError
from kauthpy.formats.grammar import lalr_parser
from kauthpy.lazy import trimesh



def _warn(message: str) -> None:
    """A warning about the model (kauthpy check and the problem's warnings list it)."""
    warnings.warn(message, stacklevel=3)


# facets around cylinders, cones and spheres; spheres have SEGMENTS // 2 bands pole to pole, so
# poles, equator and the axis points lie on the true surface. Coin's own tessellation depends
# on SoComplexity and is not reproduced.
SEGMENTS = 20

_GRAMMAR = r"""
start: _top*
_top: _node | proto | externproto | route

_node: node | def_node | use_node
node: NAME body
def_node: "DEF" REF NAME body
use_node: "USE" REF
body: "{" _item* "}"
_item: _node | NAME | NUMBER | STRING | NUMLIST | list | mask | "|" | "~"
list: LSQB _item* "]"
mask: "(" (NAME | "|")* ")"
proto: "PROTO" NAME list body
externproto: "EXTERNPROTO" NAME list (STRING | list)
route: "ROUTE" REF "TO" REF

LSQB: "["
REF: /[^\x00-\x20"'#,\[\]\\{}()|]+/
NAME: /[^\x00-\x20"'#,.\[\]\\{}()|~0-9+\-][^\x00-\x20"'#,.\[\]\\{}()|~]*/
NUMBER: /[+-]?(?:0[xX][0-9a-fA-F]+|(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)/
STRING: /"(?:[^"\\]|\\.)*"/s
// a whole bracketed list of plain numbers (comments allowed) is one token: the fast path
NUMLIST.2: /\[[\s,0-9eE+\-.]*(?:#[^\n]*\n[\s,0-9eE+\-.]*)*\]/
COMMENT: /#[^\n]*/
WS: /[\s,]+/
%ignore WS
%ignore COMMENT
"""

_READABLE = {
    "LBRACE": "'{'", "RBRACE": "'}'", "LSQB": "'['", "RSQB": "']'", "LPAR": "'('",
    "RPAR": "')'", "VBAR": "'|'", "TILDE": "'~'", "NAME": "a name", "REF": "a DEF/USE name",
    "NUMBER": "a number", "NUMLIST": "a list", "STRING": "a string", "DEF": "DEF", "USE": "USE",
    "PROTO": "PROTO", "EXTERNPROTO": "EXTERNPROTO", "ROUTE": "ROUTE", "TO": "TO",
    "$END": "end of file",
}


@dataclass(frozen=True, eq=False)
class Shape:
    """One solid of the file: a primitive or a triangle mesh, placed by `transform` (file frame).

    size: box (x, y, z); sphere (radius,); cylinder (radius, height), along +Y, centred;
    cone (bottomRadius, height), along +Y, centred, apex at +height/2; mesh ().
    vertices (n, 3) float64 and faces (m, 3) int64 are local to `transform`, for 'mesh' only.
    rgba is the first diffuse colour and 1 - transparency of the Material in effect, or None.
    """

    kind: str
    size: tuple[float, ...]
    transform: np.ndarray
    rgba: tuple[float, float, float, float] | None = None
    vertices: np.ndarray | None = None
    faces: np.ndarray | None = None
    line: int = 0


# --------------------------------------------------------------------------------- public API


def parse_inventor(text: str, file: str = "<string>") -> list[Shape]:
    """Parse Inventor/VRML text into the list of shapes it draws, in traversal order."""
    # a byte-order mark is no token; a lone CR ends a line (and a comment) as in Coin's reader
    text = text.removeprefix("\ufeff").replace("\r\n", "\n").replace("\r", "\n")
    mode = _mode(text, file)
    try:
        tree = _parser().parse(text)
    except lark.exceptions.UnexpectedInput as exc:
        raise _syntax_error(exc, text, file) from None
    shapes: list[Shape] = []
    try:
        _Walker(file, mode, shapes).walk_all(_Builder(file).roots(tree), _State())
    except RecursionError:
        raise MeshError("nodes are nested too deeply", file=file) from None
    return shapes


def read_inventor(path) -> list[Shape]:
    """Read an .iv/.wrl file (plain or gzip-compressed) and return its shapes."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise MeshError(f"cannot read file: {exc.strerror}", file=str(path)) from None
    if data[:2] == b"\x1f\x8b":
        try:
            data = gzip.decompress(data)
        except (OSError, EOFError) as exc:
            raise MeshError(f"broken gzip data: {exc}", file=str(path)) from None
    return parse_inventor(data.decode("utf-8", errors="replace"), file=str(path))


def shape_mesh(shape: Shape) -> trimesh.Trimesh:
    """Tessellate one shape (SEGMENTS around curved surfaces) and place it in the file frame."""
    kind, size = shape.kind, shape.size
    if kind == "box":
        mesh = trimesh.creation.box(extents=[abs(s) for s in size])
    elif kind == "sphere":
        mesh = sphere_mesh(abs(size[0]))
    elif kind == "cylinder":
        mesh = trimesh.creation.cylinder(radius=abs(size[0]), height=abs(size[1]),
                                         sections=SEGMENTS)
        mesh.apply_transform(_z_to_y())
    elif kind == "cone":
        mesh = trimesh.creation.cone(radius=abs(size[0]), height=abs(size[1]), sections=SEGMENTS)
        mesh.apply_translation([0.0, 0.0, -abs(size[1]) / 2.0])
        mesh.apply_transform(_z_to_y())
    elif kind == "mesh":
        used, faces = np.unique(shape.faces, return_inverse=True)
        mesh = trimesh.Trimesh(shape.vertices[used], faces.reshape(-1, 3), process=False)
    else:
        raise ValueError(f"unknown shape kind {kind!r}")
    mesh.apply_transform(shape.transform)
    return mesh


def sphere_mesh(radius: float) -> trimesh.Trimesh:
    """A closed UV sphere about the origin: SEGMENTS facets around, SEGMENTS // 2 bands."""
    theta = np.linspace(0.0, np.pi, SEGMENTS // 2 + 1)
    profile = np.column_stack((np.sin(theta), -np.cos(theta))) * radius
    profile[[0, -1], 0] = 0.0  # exact poles
    return trimesh.creation.revolve(profile, sections=SEGMENTS)


def inventor_mesh(path, scale=(1.0, 1.0, 1.0)) -> trimesh.Trimesh:
    """Load an .iv/.wrl file as one triangle mesh in the file frame, scaled per axis."""
    path = Path(path)
    meshes = [shape_mesh(s) for s in read_inventor(path)]
    if not meshes:
        raise MeshError("no triangles (no Cube, Sphere, Cylinder, Cone or face set)",
                        file=str(path))
    mesh = trimesh.util.concatenate(meshes) if len(meshes) > 1 else meshes[0]
    mesh.apply_scale(np.broadcast_to(np.asarray(scale, dtype=np.float64), (3,)))
    if len(mesh.faces) == 0:
        raise MeshError("no triangles", file=str(path))
    return mesh


# ------------------------------------------------------------------------------------ parsing


@lru_cache(maxsize=None)
def _parser() -> lark.Lark:
    return lalr_parser(_GRAMMAR, lexer="contextual")


def _mode(text: str, file: str) -> str:
    """'vrml2' for a VRML 2.0 / X3D header, else 'inventor' (Inventor and VRML 1.0 alike)."""
    head = text.lstrip("\ufeff")[:80]
    if head.startswith("#Inventor") and "binary" in head.split("\n", 1)[0]:
        raise MeshError("binary Open Inventor files are not supported (convert to ASCII)",
                        file=file, line=1)
    if head.startswith("#VRML V2") or head.startswith("#X3D"):
        return "vrml2"
    return "inventor"


def _describe(token) -> str:
    if token.type == "$END":
        return "end of file"
    value = token.value if len(token.value) <= 40 else token.value[:37] + "..."
    return repr(value)


def _syntax_error(exc, text: str, file: str) -> MeshError:
    if isinstance(exc, lark.exceptions.UnexpectedCharacters):
        what = "an unterminated string" if exc.char == '"' else f"character {exc.char!r}"
        return MeshError(f"syntax error: unexpected {what}", file=file, line=exc.line)
    token = getattr(exc, "token", None)
    expected = sorted({_READABLE.get(t, t) for t in getattr(exc, "expected", ()) or ()})
    if token is None or token.type == "$END":
        opened = _last_open(exc)
        hint = f" ({opened})" if opened else ""
        return MeshError(f"syntax error: unexpected end of file{hint}", file=file,
                         line=text.rstrip().count("\n") + 1)
    wanted = ", ".join(expected) if expected else "something else"
    return MeshError(f"syntax error: expected {wanted}; found {_describe(token)}", file=file,
                     line=token.line)


def _last_open(exc) -> str:
    """Name the innermost bracket still open when the input ended, from lark's value stack."""
    try:
        stack = exc.interactive_parser.parser_state.value_stack
    except AttributeError:
        return ""
    for i in range(len(stack) - 1, -1, -1):
        item = stack[i]
        if isinstance(item, lark.Token) and item.type in ("LBRACE", "LSQB"):
            if item.type == "LSQB":
                return f"missing ']' for the list opened at line {item.line}"
            before = stack[i - 1] if i else None
            name = f"{before.value} " if isinstance(before, lark.Token) else ""
            return f"missing '}}' for the {name}node opened at line {item.line}"
    return ""


# ----------------------------------------------------------------------- generic node model


@dataclass(eq=False)
class _Value:
    """A field value item: number, word, string, number list, generic list or bit mask."""

    kind: str  # 'num' | 'word' | 'str' | 'numlist' | 'list' | 'mask'
    value: object
    line: int
    parsed: np.ndarray | None = None  # a numlist's numbers, once read


@dataclass(eq=False)
class _Field:
    name: str
    line: int
    kind: str  # schema type, '?' for unknown nodes
    values: list = field(default_factory=list)


@dataclass(eq=False)
class _Node:
    name: str
    line: int
    fields: dict = field(default_factory=dict)
    children: list = field(default_factory=list)


# schema types: f float, i int, v3 3 floats, r rotation (4), m matrix (16), e enum word or mask,
# b bool word, s string, mf/mi/mv3 multiple floats/ints/vec3, n node, nn nodes, x anything.
_ARITY = {"f": 1, "i": 1, "v3": 3, "r": 4, "m": 16}
_BBOX = {"bboxCenter": "v3", "bboxSize": "v3"}
_SCHEMA: dict[str, dict[str, str]] = {
    "Separator": {"renderCaching": "e", "boundingBoxCaching": "e", "renderCulling": "e",
                  "pickCulling": "e"},
    "TransformSeparator": {},
    "Group": {"children": "nn", **_BBOX},
    "Switch": {"whichChild": "i", "choice": "nn", "whichChoice": "i"},
    "LOD": {"range": "mf", "center": "v3", "level": "nn"},
    "Anchor": {"children": "nn", "url": "x", "parameter": "x", "description": "s", **_BBOX},
    "Billboard": {"children": "nn", "axisOfRotation": "v3", **_BBOX},
    "Collision": {"children": "nn", "collide": "b", "proxy": "n", **_BBOX},
    "Transform": {"translation": "v3", "rotation": "r", "scaleFactor": "v3", "scale": "v3",
                  "scaleOrientation": "r", "center": "v3", "children": "nn", **_BBOX},
    "Translation": {"translation": "v3"},
    "Rotation": {"rotation": "r"},
    "RotationXYZ": {"axis": "e", "angle": "f"},
    "Scale": {"scaleFactor": "v3"},
    "MatrixTransform": {"matrix": "m"},
    "ResetTransform": {"whatToReset": "e"},
    "Units": {"units": "e"},
    "Material": {"ambientColor": "mv3", "diffuseColor": "mv3", "specularColor": "mv3",
                 "emissiveColor": "mv3", "shininess": "mf", "transparency": "mf",
                 "ambientIntensity": "f"},
    "Coordinate3": {"point": "mv3"},
    "Coordinate": {"point": "mv3"},
    "VertexProperty": {"vertex": "mv3", "normal": "mv3", "texCoord": "x", "texCoord3": "x",
                       "orderedRGBA": "x", "normalBinding": "e", "materialBinding": "e"},
    "Cube": {"width": "f", "height": "f", "depth": "f"},
    "Box": {"size": "v3"},
    "Sphere": {"radius": "f"},
    "Cylinder": {"radius": "f", "height": "f", "parts": "e", "side": "b", "top": "b",
                 "bottom": "b"},
    "Cone": {"bottomRadius": "f", "height": "f", "parts": "e", "side": "b", "bottom": "b"},
    "IndexedFaceSet": {"coordIndex": "mi", "materialIndex": "mi", "normalIndex": "mi",
                       "textureCoordIndex": "mi", "vertexProperty": "n", "coord": "n",
                       "color": "n", "normal": "n", "texCoord": "n", "ccw": "b",
                       "colorIndex": "mi", "colorPerVertex": "b", "convex": "b",
                       "creaseAngle": "f", "normalPerVertex": "b", "solid": "b",
                       "texCoordIndex": "mi"},
    "IndexedTriangleStripSet": {"coordIndex": "mi", "materialIndex": "mi", "normalIndex": "mi",
                                "textureCoordIndex": "mi", "vertexProperty": "n"},
    "FaceSet": {"startIndex": "i", "numVertices": "mi", "vertexProperty": "n"},
    "TriangleStripSet": {"startIndex": "i", "numVertices": "mi", "vertexProperty": "n"},
    "Shape": {"appearance": "n", "geometry": "n"},
    "Appearance": {"material": "n", "texture": "n", "textureTransform": "n"},
    "Info": {"string": "s"},
    "WorldInfo": {"title": "s", "info": "x"},
    "ShapeHints": {"vertexOrdering": "e", "shapeType": "e", "faceType": "e", "windingType": "e",
                   "useVBO": "b", "creaseAngle": "f"},
}
# known nodes that may hold child nodes directly in their body (Inventor / VRML 1.0 style)
_GROUPS = {"Separator", "TransformSeparator", "Group", "Switch", "LOD", "Anchor", "Billboard",
           "Collision"}
# unknown nodes: words taken as values, and fields taken to hold nodes
_VALUE_WORDS = {"TRUE", "FALSE", "NULL", "ON", "OFF", "AUTO"}
_NODE_FIELDS = {"children", "choice", "level", "geometry", "appearance", "material", "texture",
                "textureTransform", "coord", "color", "normal", "texCoord", "vertexProperty",
                "proxy", "fontStyle", "source"}
# geometry-bearing nodes this reader does not support: worth a warning when skipped
_UNSUPPORTED_GEOMETRY = {"Inline", "WWWInline", "File", "QuadMesh", "NurbsSurface",
                         "IndexedNurbsSurface", "Text3", "AsciiText", "Text", "ElevationGrid",
                         "Extrusion", "IndexedTriangleMesh", "IndexedTriangleSet", "TriangleSet"}


class _Builder:
    """Turn the lark tree into _Node objects, resolving DEF/USE in document order."""

    def __init__(self, file: str):
        self.file = file
        self.defs: dict[str, _Node] = {}
        self.protos: set[str] = set()

    def roots(self, tree) -> list[_Node]:
        out = []
        for child in tree.children:
            if child.data in ("proto", "externproto"):
                self.protos.add(str(child.children[0]))
            elif child.data != "route":
                out.append(self.node(child))
        return out

    def node(self, tree) -> _Node:
        if tree.data == "use_node":
            ref = tree.children[0]
            if ref.value not in self.defs:
                raise MeshError(f"USE {ref.value}: no node was DEFined with that name before",
                                file=self.file, line=ref.line)
            return self.defs[ref.value]
        if tree.data == "def_node":
            ref, name, body = tree.children
            node = self.body(name, body)
            self.defs[ref.value] = node
            return node
        name, body = tree.children
        return self.body(name, body)

    def item(self, item):
        if isinstance(item, lark.Token):
            kind = item.type
            if kind == "NAME":
                return _Value("word", item.value, item.line)
            if kind == "NUMBER":
                text = item.value
                num = int(text, 16) if "x" in text.lower() else float(text)
                if not math.isfinite(num):       # 1e400 reads as inf
                    raise MeshError(f"the number {text} is beyond a double's range", file=self.file,
                                    line=item.line)
                return _Value("num", num, item.line)
            if kind == "STRING":
                return _Value("str", re.sub(r"\\(.)", r"\1", item.value[1:-1]), item.line)
            if kind == "NUMLIST":
                return _Value("numlist", item, item.line)
            raise AssertionError(kind)
        if item.data == "list":
            bracket, *items = item.children
            return _Value("list", [self.item(i) for i in items], bracket.line)
        if item.data == "mask":
            words = [str(t) for t in item.children]
            line = item.children[0].line if item.children else 0
            return _Value("mask", words, line)
        return self.node(item)

    def body(self, name_token, body) -> _Node:
        name = name_token.value
        node = _Node(name, name_token.line)
        schema = _SCHEMA.get(name)
        if schema is None and name in self.protos:
            _warn(f"{self.file}:{node.line}: PROTO instance {name} is not expanded (no geometry)")
        current: _Field | None = None
        for raw in body.children:
            item = self.item(raw)
            if isinstance(item, _Node):
                current = self._add_node(node, schema, current, item)
            elif item.kind == "word":
                current = self._add_word(node, schema, current, item)
            else:
                self._add_value(node, schema, current, item)
        if schema is not None and current is not None:
            self._close(node, current, None)
        return node

    # -- grouping of a body's flat items into fields and children

    def _add_word(self, node, schema, current, word):
        if schema is None:
            if current is not None and not current.values and (
                    word.value in _VALUE_WORDS or current.name not in _NODE_FIELDS):
                # unknown node: a word right after a field name is most likely an enum value
                # (a following field then looks like a value too, which is harmless: skipped)
                current.values.append(word)
                return current
            new = _Field(word.value, word.line, "?")
            node.fields[word.value] = new
            return new
        if current is not None and not current.values and (
                current.kind in ("e", "b", "x") or (current.kind == "n" and word.value == "NULL")):
            current.values.append(word)  # enum or bool value, or NULL for a node field
            return current
        if current is not None:
            self._close(node, current, word)
        if word.value not in schema:
            known = ", ".join(sorted(schema)) or "none"
            raise MeshError(f"unknown field {word.value!r} in {node.name} (its fields: {known})",
                            file=self.file, line=word.line)
        new = _Field(word.value, word.line, schema[word.value])
        node.fields[word.value] = new
        return new

    def _add_value(self, node, schema, current, value):
        if current is None:
            if schema is None:
                return
            raise MeshError(f"{node.name}: found {_show(value)} where a field name belongs",
                            file=self.file, line=value.line)
        if schema is not None:
            where = f"{node.name}.{current.name}"
            arity = _ARITY.get(current.kind)
            if arity is not None and value.kind != "num":
                raise MeshError(f"{where}: expected {_numbers(arity)}, found {_show(value)}",
                                file=self.file, line=value.line)
            if arity is not None and len(current.values) >= arity:
                raise MeshError(f"{where}: expected {_numbers(arity)}, found one more: "
                                f"{_show(value)}", file=self.file, line=value.line)
            if current.kind in ("n", "nn") and value.kind not in ("list", "numlist"):
                raise MeshError(f"{where}: expected a node, found {_show(value)}",
                                file=self.file, line=value.line)
        current.values.append(value)

    def _add_node(self, node, schema, current, child):
        if schema is None:
            wants = current is not None and current.name in _NODE_FIELDS
        else:
            wants = current is not None and current.kind in ("n", "nn")
        if wants and not current.values:
            current.values.append(child)
            return None
        if schema is not None:
            if current is not None:
                self._close(node, current, child)
            if node.name not in _GROUPS:
                raise MeshError(f"{node.name} cannot contain a {child.name} node",
                                file=self.file, line=child.line)
        node.children.append(child)
        return None

    def _close(self, node, current, following):
        """Check a finished field of a known node has its values; `following` ended it."""
        where = f"{node.name}.{current.name}"
        arity = _ARITY.get(current.kind)
        if arity is None:
            if current.kind in ("e", "b", "s") and not current.values:
                raise MeshError(f"{where}: missing value", file=self.file, line=current.line)
            return
        count = len(current.values)
        if count == arity:
            return
        if following is None:
            found, line = "'}'", current.line
        else:
            line = following.line
            found = f"a {following.name} node" if isinstance(following, _Node) else _show(
                following)
        got = found if count == 0 else f"only {count} before {found}"
        raise MeshError(f"{where}: expected {_numbers(arity)}, found {got}", file=self.file,
                        line=line)


def _numbers(n: int) -> str:
    return "1 number" if n == 1 else f"{n} numbers"


def _show(value: _Value) -> str:
    if value.kind == "word":
        return repr(value.value)
    if value.kind == "str":
        return "a string"
    if value.kind in ("list", "numlist"):
        return "a list"
    if value.kind == "mask":
        return "a (...) mask"
    return f"{value.value:g}"


# ---------------------------------------------------------------------------- field access


def _parse_numlist(token, file: str, where: str) -> np.ndarray:
    """Numbers of a NUMLIST token; a malformed one is reported with its own line."""
    text = token.value[1:-1]
    if "#" in text:  # blank out comments, keeping offsets for line numbers
        text = re.sub(r"#[^\n]*", lambda m: " " * len(m.group()), text)
    parts = text.replace(",", " ").split()
    try:
        values = np.array(parts, dtype=np.float64)
        if np.isfinite(values).all():
            return values
    except ValueError:
        pass
    for match in re.finditer(r"[^\s,]+", text):
        try:
            ok = math.isfinite(float(match.group()))
        except ValueError:
            ok = False
        if not ok:
            line = token.line + text.count("\n", 0, match.start())
            raise MeshError(f"{where}: expected a finite number, found {match.group()!r}", file=file,
                            line=line) from None
    raise AssertionError("unreachable")


class _Fields:
    """Typed access to one known node's fields, with defaults and line-numbered errors."""

    def __init__(self, node: _Node, file: str):
        self.node, self.file = node, file

    def error(self, message: str, line: int | None = None, name: str = "") -> MeshError:
        where = f"{self.node.name}.{name}" if name else self.node.name
        return MeshError(f"{where}: {message}", file=self.file, line=line or self.node.line)

    def has(self, name: str) -> bool:
        return name in self.node.fields

    def numbers(self, name: str) -> np.ndarray | None:
        fld = self.node.fields.get(name)
        if fld is None:
            return None
        out = []
        for value in fld.values:
            out.extend(self._flatten(fld, value))
        parts = [p if isinstance(p, np.ndarray) else np.array([p], dtype=np.float64) for p in out]
        return np.concatenate(parts) if parts else np.zeros(0)

    def _flatten(self, fld, value):
        if value.kind == "num":
            return [float(value.value)]
        if value.kind == "numlist":
            if value.parsed is None:  # parse once, however often the node is USEd
                value.parsed = _parse_numlist(value.value, self.file,
                                              f"{self.node.name}.{fld.name}")
            return [value.parsed]
        if value.kind == "list":
            out = []
            for item in value.value:
                if isinstance(item, _Node) or item.kind not in ("num", "numlist", "list"):
                    what = f"a {item.name} node" if isinstance(item, _Node) else _show(item)
                    raise self.error(f"expected a number, found {what}",
                                     getattr(item, "line", fld.line), fld.name)
                out.extend(self._flatten(fld, item))
            return out
        raise self.error(f"expected a number, found {_show(value)}", value.line, fld.name)

    def sf(self, name: str, default):
        values = self.numbers(name)
        if values is None:
            return np.asarray(default, dtype=np.float64)
        return values if values.size > 1 else values[0]

    def vectors(self, name: str, width: int, default=None) -> np.ndarray | None:
        values = self.numbers(name)
        if values is None:
            return None if default is None else np.asarray(default, dtype=np.float64)
        if values.size % width:
            line = self.node.fields[name].line
            raise self.error(f"expected groups of {width} numbers, found {values.size} numbers",
                             line, name)
        return values.reshape(-1, width)

    def ints(self, name: str, default=()) -> np.ndarray:
        values = self.numbers(name)
        if values is None:
            return np.asarray(default, dtype=np.int64)
        ints = values.astype(np.int64)
        if not np.array_equal(ints, values):
            raise self.error("expected integers", self.node.fields[name].line, name)
        return ints

    def word(self, name: str, default: str) -> str:
        fld = self.node.fields.get(name)
        if fld is None or not fld.values:
            return default
        value = fld.values[0]
        if isinstance(value, _Node) or value.kind not in ("word", "mask"):
            raise self.error("expected a keyword", fld.line, name)
        return value.value if value.kind == "word" else "|".join(value.value)

    def node_value(self, name: str) -> _Node | None:
        fld = self.node.fields.get(name)
        if fld is None or not fld.values:
            return None
        value = fld.values[0]
        return value if isinstance(value, _Node) else None

    def nodes(self, name: str) -> list[_Node]:
        fld = self.node.fields.get(name)
        if fld is None:
            return []
        out = []
        for value in fld.values:
            if isinstance(value, _Node):
                out.append(value)
            elif value.kind == "list":
                for item in value.value:
                    if not isinstance(item, _Node):
                        raise self.error(f"expected a node, found {_show(item)}", item.line,
                                         name)
                    out.append(item)
            elif value.kind == "numlist" and value.value.value[1:-1].strip(" \t\r\n,") == "":
                continue
            elif not (value.kind == "word" and value.value == "NULL"):
                raise self.error(f"expected a node, found {_show(value)}", value.line, name)
        return out


# -------------------------------------------------------------------------------- traversal

@lru_cache(maxsize=1)
def _z_to_y() -> np.ndarray:
    """Open Inventor's cylinder and cone axis (y) from trimesh's (z): -90 degrees about x."""
    return trimesh.transformations.rotation_matrix(-math.pi / 2.0, [1.0, 0.0, 0.0])


_UNITS = {"METERS": 1.0, "CENTIMETERS": 0.01, "MILLIMETERS": 0.001, "MICROMETERS": 1e-6,
          "MICRONS": 1e-6, "NANOMETERS": 1e-9, "ANGSTROMS": 1e-10, "KILOMETERS": 1000.0,
          "FEET": 0.3048, "INCHES": 0.0254, "POINTS": 0.0254 / 72.0, "YARDS": 0.9144,
          "MILES": 1609.344, "NAUTICAL_MILES": 1852.0}


@dataclass
class _State:
    """What Coin's traversal state holds that matters here; Separator copies it."""

    matrix: np.ndarray = field(default_factory=lambda: np.eye(4))
    rgba: tuple | None = None
    coords: np.ndarray | None = None
    units: float = 1.0

    def copy(self) -> "_State":
        return _State(self.matrix.copy(), self.rgba, self.coords, self.units)


def _translation(v) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = v
    return m


def _rotation(r) -> np.ndarray:
    axis = np.asarray(r[:3], dtype=np.float64)
    norm = float(np.linalg.norm(axis))
    if norm == 0.0 or r[3] == 0.0:
        return np.eye(4)
    return trimesh.transformations.rotation_matrix(float(r[3]), axis / norm)


def _transform_matrix(t, r, s, so, c) -> np.ndarray:
    """T(t) T(c) R(r) R(so) S(s) R(so)^-1 T(-c): Inventor SoTransform and VRML Transform."""
    rso = _rotation(so)
    scale = np.diag([float(s[0]), float(s[1]), float(s[2]), 1.0])
    return (_translation(t) @ _translation(c) @ _rotation(r) @ rso @ scale @ rso.T
            @ _translation(-np.asarray(c, dtype=np.float64)))


MAX_VISITS = 100_000     # nodes a traversal may visit, DEF/USE expanded (the corpus: at most 51)


class _Walker:
    """Replay Coin's traversal over the node graph, appending a Shape for each solid drawn."""

    def __init__(self, file: str, mode: str, out: list[Shape]):
        self.file, self.mode, self.out = file, mode, out
        self.visits = 0

    def walk_all(self, nodes, state: _State) -> None:
        for node in nodes:
            self.walk(node, state)

    def walk(self, node: _Node, state: _State) -> None:
        self.visits += 1
        if self.visits > MAX_VISITS:           # a DEF/USE bomb: each level USEs the last twice
            raise MeshError(f"the scene graph expands to more than {MAX_VISITS} nodes (USE of USE ...); "
                            "not a model Kautham could load", file=self.file, line=node.line)
        handler = getattr(self, "_" + node.name, None) if node.name in _SCHEMA else None
        if handler is None:
            if node.name in _UNSUPPORTED_GEOMETRY:
                _warn(f"{self.file}:{node.line}: {node.name} nodes are not supported; skipped")
            return
        handler(node, _Fields(node, self.file), state)

    # -- grouping

    def _kids(self, node, f: _Fields) -> list[_Node]:
        return node.children + f.nodes("children")

    def _isolates(self, f: _Fields) -> bool:
        return self.mode == "vrml2" or f.has("children")

    def _Separator(self, node, f, state):
        self.walk_all(self._kids(node, f), state.copy())

    def _TransformSeparator(self, node, f, state):
        saved = state.matrix.copy()
        self.walk_all(self._kids(node, f), state)
        state.matrix = saved

    def _Group(self, node, f, state):
        self.walk_all(self._kids(node, f), state.copy() if self._isolates(f) else state)

    _Anchor = _Billboard = _Collision = _Group

    def _Switch(self, node, f, state):
        if f.has("choice") or f.has("whichChoice"):
            kids, which = f.nodes("choice"), int(f.sf("whichChoice", -1))
            state = state.copy()
        else:
            kids, which = node.children, int(f.sf("whichChild", -1))
        if which == -3:  # SO_SWITCH_ALL
            self.walk_all(kids, state)
        elif 0 <= which < len(kids):
            self.walk(kids[which], state)

    def _LOD(self, node, f, state):
        kids = f.nodes("level") or node.children
        if kids:
            self.walk(kids[0], state.copy() if f.has("level") else state)

    # -- transforms

    def _Transform(self, node, f, state):
        name = "scale" if f.has("scale") else "scaleFactor"
        scale = self._flat_warning(node, f.sf(name, (1.0, 1.0, 1.0)), name)
        matrix = _transform_matrix(f.sf("translation", (0.0, 0.0, 0.0)),
                                   f.sf("rotation", (0.0, 0.0, 1.0, 0.0)), scale,
                                   f.sf("scaleOrientation", (0.0, 0.0, 1.0, 0.0)),
                                   f.sf("center", (0.0, 0.0, 0.0)))
        if self.mode == "vrml2" or f.has("children"):
            inner = state.copy()
            inner.matrix = inner.matrix @ matrix
            self.walk_all(self._kids(node, f), inner)
        else:
            state.matrix = state.matrix @ matrix

    def _Translation(self, node, f, state):
        state.matrix = state.matrix @ _translation(f.sf("translation", (0.0, 0.0, 0.0)))

    def _Rotation(self, node, f, state):
        state.matrix = state.matrix @ _rotation(f.sf("rotation", (0.0, 0.0, 1.0, 0.0)))

    def _RotationXYZ(self, node, f, state):
        axis = f.word("axis", "X")
        vectors = {"X": (1.0, 0.0, 0.0), "Y": (0.0, 1.0, 0.0), "Z": (0.0, 0.0, 1.0)}
        if axis not in vectors:
            raise f.error(f"axis must be X, Y or Z, not {axis!r}", node.fields["axis"].line)
        state.matrix = state.matrix @ _rotation((*vectors[axis], float(f.sf("angle", 0.0))))

    def _Scale(self, node, f, state):
        s = self._flat_warning(node, f.sf("scaleFactor", (1.0, 1.0, 1.0)), "scaleFactor")
        state.matrix = state.matrix @ np.diag([s[0], s[1], s[2], 1.0])

    def _flat_warning(self, node, scale, name: str):
        """The scale as given; a zero factor is worth a warning (the shapes below it are flat)."""
        if np.size(scale) == 3 and np.any(np.asarray(scale) == 0):
            factors = " ".join(f"{v:g}" for v in np.ravel(scale))
            _warn(f"{self.file}:{node.line}: {name} {factors} has a zero factor: the shapes it scales are flat")
        return scale

    def _MatrixTransform(self, node, f, state):
        # Inventor matrices are row-major for row vectors: translation is the last row
        m = f.sf("matrix", np.eye(4).ravel()).reshape(4, 4).T
        if not np.allclose(m[3], [0.0, 0.0, 0.0, 1.0], rtol=0.0, atol=1e-12):
            raise f.error("a projective matrix (its last column is not 0 0 0 1) is not supported: only "
                          "rotation, scale, shear and translation place shapes", node.fields["matrix"].line)
        sv = np.linalg.svd(m[:3, :3], compute_uv=False)
        if sv[-1] <= 1e-12 * sv[0]:                  # rank below 3 (relative: a small scale is no flattening)
            _warn(f"{self.file}:{node.line}: MatrixTransform is singular: the shapes it places are flat")
        state.matrix = state.matrix @ m

    def _ResetTransform(self, node, f, state):
        if "TRANSFORM" in f.word("whatToReset", "TRANSFORM"):
            state.matrix = np.eye(4)

    def _Units(self, node, f, state):
        name = f.word("units", "METERS")
        if name not in _UNITS:
            raise f.error(f"unknown units {name!r}", node.fields["units"].line)
        factor = _UNITS[name] / state.units
        state.matrix = state.matrix @ np.diag([factor, factor, factor, 1.0])
        state.units = _UNITS[name]

    # -- properties

    def _Material(self, node, f, state):
        diffuse = f.vectors("diffuseColor", 3)
        transparency = f.numbers("transparency")
        rgb = diffuse[0] if diffuse is not None and len(diffuse) else (0.8, 0.8, 0.8)
        alpha = 1.0
        if transparency is not None and transparency.size:
            alpha = 1.0 - float(transparency[0])
        state.rgba = (float(rgb[0]), float(rgb[1]), float(rgb[2]), alpha)

    def _Coordinate3(self, node, f, state):
        state.coords = self._points(f, "point")

    def _VertexProperty(self, node, f, state):
        if f.has("vertex"):
            state.coords = self._points(f, "vertex")

    def _points(self, f, name):
        points = f.vectors(name, 3)
        return np.zeros((0, 3)) if points is None else points

    def _no_op(self, node, f, state):
        pass

    _Info = _ShapeHints = _WorldInfo = _Coordinate = _Appearance = _no_op

    # -- shapes

    def _emit(self, node, kind, size, state, vertices=None, faces=None):
        if vertices is None and any(float(v) == 0.0 for v in size):
            _warn(f"{self.file}:{node.line}: a {node.name} of size {' '.join(f'{float(v):g}' for v in size)} is flat "
                  "(a zero dimension): it has no volume to collide with")
        matrix = state.matrix.copy()
        matrix.flags.writeable = False
        if vertices is not None:
            vertices.flags.writeable = False
            faces.flags.writeable = False
        self.out.append(Shape(kind, tuple(float(s) for s in size), matrix, state.rgba, vertices,
                              faces, node.line))

    def _Cube(self, node, f, state):
        size = (f.sf("width", 2.0), f.sf("height", 2.0), f.sf("depth", 2.0))
        self._emit(node, "box", size, state)

    def _Box(self, node, f, state):
        self._emit(node, "box", f.sf("size", (2.0, 2.0, 2.0)), state)

    def _Sphere(self, node, f, state):
        self._emit(node, "sphere", (f.sf("radius", 1.0),), state)

    def _Cylinder(self, node, f, state):
        self._emit(node, "cylinder", (f.sf("radius", 1.0), f.sf("height", 2.0)), state)

    def _Cone(self, node, f, state):
        self._emit(node, "cone", (f.sf("bottomRadius", 1.0), f.sf("height", 2.0)), state)

    def _Shape(self, node, f, state):
        geometry = f.node_value("geometry")
        if geometry is None:
            return
        inner = state.copy()
        inner.rgba = None
        appearance = f.node_value("appearance")
        material = _Fields(appearance, self.file).node_value("material") if (
            appearance is not None and appearance.name == "Appearance") else None
        if material is not None and material.name == "Material":
            self._Material(material, _Fields(material, self.file), inner)
        self.walk(geometry, inner)

    def _coords_for(self, node, f, state) -> np.ndarray:
        """Coordinates a face set uses: its coord or vertexProperty node, else the state's."""
        for name, point_field in (("coord", "point"), ("vertexProperty", "vertex")):
            own = f.node_value(name)
            if own is not None and point_field in own.fields:
                return self._points(_Fields(own, self.file), point_field)
        if state.coords is None:
            raise f.error("no coordinates: a Coordinate3 (or coord/vertexProperty) must "
                          "come first")
        return state.coords

    def _mesh(self, node, f, state, coords, faces):
        if len(faces) == 0:
            return
        if faces.min() < 0 or faces.max() >= len(coords):
            bad = int(faces.max() if faces.max() >= len(coords) else faces.min())
            raise f.error(f"vertex index {bad} is out of range (there are {len(coords)} "
                          "coordinates)")
        self._emit(node, "mesh", (), state, np.asarray(coords, dtype=np.float64),
                   faces.astype(np.int64))

    def _IndexedFaceSet(self, node, f, state):
        index = f.ints("coordIndex")
        if index.size == 0:
            return
        coords = self._coords_for(node, f, state)
        self._mesh(node, f, state, coords, _fans(index, f))

    def _IndexedTriangleStripSet(self, node, f, state):
        index = f.ints("coordIndex")
        if index.size == 0:
            return
        coords = self._coords_for(node, f, state)
        self._mesh(node, f, state, coords, _strips(index, f))

    def _FaceSet(self, node, f, state, strips=False):
        coords = self._coords_for(node, f, state)
        start = int(f.sf("startIndex", 0))
        counts = f.ints("numVertices", (-1,))
        index = []
        at = start
        for count in counts:
            count = len(coords) - at if count == -1 else int(count)  # -1: all the rest
            if count < 0 or at + count > len(coords):
                raise f.error(f"numVertices asks for vertices {at}..{at + count - 1} but "
                              f"there are {len(coords)} coordinates")
            index.extend(range(at, at + count))
            index.append(-1)
            at += count
        index = np.asarray(index, dtype=np.int64)
        self._mesh(node, f, state, coords, _strips(index, f) if strips else _fans(index, f))

    def _TriangleStripSet(self, node, f, state):
        self._FaceSet(node, f, state, strips=True)


def _runs(index: np.ndarray, f: _Fields) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Split a -1 separated index list into (index, starts, lengths) of its runs."""
    if (index < -1).any():
        raise f.error(f"coordIndex holds {int(index.min())}; only -1 may separate faces")
    if index[-1] != -1:
        index = np.append(index, -1)
    ends = np.flatnonzero(index == -1)
    starts = np.concatenate(([0], ends[:-1] + 1))
    return index, starts, ends - starts


def _fans(index: np.ndarray, f: _Fields) -> np.ndarray:
    """Fan-triangulate -1 separated polygons (vectorised); faces with < 3 vertices vanish."""
    index, starts, lengths = _runs(index, f)
    counts = np.clip(lengths - 2, 0, None)
    total = int(counts.sum())
    first = np.repeat(starts, counts)
    k = np.arange(total) - np.repeat(np.cumsum(counts) - counts, counts)
    return np.stack([index[first], index[first + k + 1], index[first + k + 2]], axis=1)


def _strips(index: np.ndarray, f: _Fields) -> np.ndarray:
    """Triangles of -1 separated triangle strips, every other one flipped to keep the winding."""
    index, starts, lengths = _runs(index, f)
    counts = np.clip(lengths - 2, 0, None)
    total = int(counts.sum())
    k = np.arange(total) - np.repeat(np.cumsum(counts) - counts, counts)
    at = np.repeat(starts, counts) + k
    tri = np.stack([index[at], index[at + 1], index[at + 2]], axis=1)
    odd = (k % 2) == 1
    tri[odd] = tri[odd][:, [1, 0, 2]]
    return tri
