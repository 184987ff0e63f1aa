"""Mesh files and URDF primitives as trimesh triangle meshes in the file frame, with a parse cache.

`load_mesh` and `load_mesh_parts` return fresh copies of cached meshes: callers may modify them.
The cache is keyed by resolved path, the file's content digest and COLLADA convention; the scale is
applied to each copy, so one file is parsed once whatever scales it is used with.
"""

from __future__ import annotations

import io
import re
import warnings
from functools import lru_cache
from pathlib import Path

import numpy as np
from lxml import etree

from kauthpy.errors import MeshError, MissingFileError
from kauthpy.formats.inventor import SEGMENTS, read_inventor, shape_mesh, sphere_mesh
from kauthpy.fileio import content_digest
from kauthpy.formats.xmlio import MAX_NUMBER
from kauthpy.lazy import trimesh


INVENTOR_SUFFIXES = (".iv", ".wrl")
MAX_MESH_BYTES = 2 * 1024 ** 3            # a COLLADA file's XML is read whole, as pycollada reads it
TRIMESH_SUFFIXES = (".stl", ".dae", ".obj", ".ply", ".off")
SUPPORTED_SUFFIXES = INVENTOR_SUFFIXES + TRIMESH_SUFFIXES

# How COLLADA <unit> and <up_axis> are treated; see collada_frame(). Pass collada=... to
# load_mesh/load_mesh_parts to try another convention without touching this default.
COLLADA_CONVENTION = "nodes"
COLLADA_CONVENTIONS = ("nodes", "assimp", "z_up")

Part = tuple["trimesh.Trimesh", "tuple | None"]  # (mesh, rgba in [0, 1] or None)


@lru_cache(maxsize=1)
def parsers() -> str:
    """Which trimesh and pycollada read the meshes, for cache keys: their package files' path, size and time.

    Found without importing them (a warm cache never does); an upgrade or a reinstall changes it."""
    import importlib.util
    import os

    out = []
    for name in ("trimesh", "collada"):
        try:
            spec = importlib.util.find_spec(name)
            st = os.stat(spec.origin) if spec is not None and spec.origin else None
        except (ImportError, ValueError, OSError):
            st = None
        out.append(f"{name}:{spec.origin}:{st.st_size}:{st.st_mtime_ns}" if st is not None else f"{name}:-")
    return "|".join(out)


def load_mesh(path, scale=(1.0, 1.0, 1.0), *, collada: str | None = None) -> trimesh.Trimesh:
    """Load a mesh file as one non-empty triangle mesh in the file frame, scaled per axis."""
    path, key = _key(path, collada)
    mesh = _cached_mesh(*key).copy()
    mesh.apply_scale(_scale(scale, path))
    return mesh


def load_mesh_parts(path, scale=(1.0, 1.0, 1.0), *, collada: str | None = None) -> list[Part]:
    """Load a mesh file as (mesh, rgba or None) parts for pictures, in the file frame, scaled."""
    path, key = _key(path, collada)
    factors = _scale(scale, path)
    out = []
    for mesh, rgba in _cached_parts(*key):
        mesh = mesh.copy()
        mesh.apply_scale(factors)
        out.append((mesh, rgba))
    return out


def primitive_mesh(kind: str, size) -> trimesh.Trimesh:
    """Tessellate a centred URDF primitive: box (x, y, z), cylinder (radius, length), sphere (r,).

    The cylinder lies along Z (URDF convention). Curved surfaces get SEGMENTS (32) facets
    around; spheres have 16 bands, so poles, equator and axis points are on the surface.
    """
    size = tuple(float(s) for s in np.atleast_1d(size))
    if kind == "box" and len(size) == 3:
        return trimesh.creation.box(extents=size)
    if kind == "cylinder" and len(size) == 2:
        return trimesh.creation.cylinder(radius=size[0], height=size[1], sections=SEGMENTS)
    if kind == "sphere" and len(size) == 1:
        return sphere_mesh(size[0])
    raise ValueError(f"bad primitive {kind!r} {size}: expected box (x, y, z), "
                     "cylinder (radius, length) or sphere (radius,)")


def clear_cache() -> None:
    """Forget every parsed mesh (e.g. after editing files in place within one second)."""
    _cached_parts.cache_clear()
    _cached_mesh.cache_clear()


# ------------------------------------------------------------------------------------ COLLADA


def collada_frame(path, convention: str | None = None) -> np.ndarray:
    """The 4x4 matrix put in front of a COLLADA file's node transforms under `convention`.

    "nodes" (default): identity. Only the <node> transforms of the visual scene count; <unit>
        and <up_axis> are ignored. This is trimesh's behaviour: trimesh.exchange.dae composes
        every node's matrix down the hierarchy, records <unit meter> only as
        metadata["units"] (e.g. "0.001 * meters") without scaling, and never reads <up_axis>.
        It is also, by reading the sources, what Kautham ends up with: Assimp 5.x's
        ColladaLoader puts the unit scale and the up-axis change (Z_UP: (x, y, z) ->
        (x, z, -y); X_UP: (x, y, z) -> (-y, x, z)) into the *root* node's transformation,
        and Kautham's Assimp2Inventor (src/problem/assimpImport.cpp, addNode) adds an
        SoTransform only for nodes that have a parent, so the root transformation is dropped.
        rviz and Gazebo drop it the same way, so ROS meshes (TIAGo's Y_UP files) are authored
        for it; and OMPL_geo_demos/MADAR turns the Y_UP ioclab table (height along file Y) by
        120 degrees about (1, 1, 1) but leaves the Y_UP desk (height along file Z) unturned.
    "assimp": unit scale times the conversion to Y-up, i.e. Assimp's root transformation
        kept, as an Assimp consumer that honours the root node would see the file.
    "z_up": unit scale times the conversion to Z-up (Y_UP: (x, y, z) -> (x, -z, y)), the
        COLLADA-spec reading in a Z-up world.
    Missing values follow the COLLADA spec: no <unit> is 1 metre, no <up_axis> is Y_UP.
    `convention` None means COLLADA_CONVENTION.
    """
    convention = convention or COLLADA_CONVENTION
    if convention not in COLLADA_CONVENTIONS:
        raise ValueError(f"COLLADA convention {convention!r} is not one of {COLLADA_CONVENTIONS}")
    if convention == "nodes":
        return np.eye(4)
    meter, up = _collada_asset(Path(path))
    rotations = {
        "assimp": {"X_UP": [[0, -1, 0], [1, 0, 0], [0, 0, 1]],
                   "Z_UP": [[1, 0, 0], [0, 0, 1], [0, -1, 0]]},
        "z_up": {"X_UP": [[0, 0, -1], [0, 1, 0], [1, 0, 0]],
                 "Y_UP": [[1, 0, 0], [0, 0, -1], [0, 1, 0]]},
    }[convention]
    frame = np.eye(4)
    frame[:3, :3] = meter * np.asarray(rotations.get(up, np.eye(3)), dtype=np.float64)
    return frame


def collada_parts(path, convention: str | None = None) -> list[Part]:
    """Read a .dae file through trimesh/pycollada as (mesh, rgba) parts under `convention`.

    trimesh keeps <triangles>, <polylist> and <polygons> (fan-triangulated by pycollada) and
    drops lines. If pycollada chokes on a file, it is retried once after dropping <lines> and
    <linestrips> (never triangles, in trimesh or in Kautham) and giving an <input> without
    `offset` the offset 0, as Assimp does (obstacles/ioclab/.../steel_cupboard.dae needs this).
    """
    path = Path(path)
    root = _safe_xml(path)                  # entities and DTDs are refused before pycollada parses it
    why = _collada_defects(root)
    if why:                                 # pycollada and trimesh would drop or wrap these silently
        raise MeshError(f"cannot read COLLADA file: {why}", file=str(path))
    frame = collada_frame(path, convention)
    try:
        scene = trimesh.load_scene(str(path), file_type="dae")
    except Exception:  # pycollada raises anything from TypeError to its own DaeError
        try:
            scene = trimesh.load_scene(io.BytesIO(_sanitized_collada(path)), file_type="dae",
                                       resolver=trimesh.resolvers.FilePathResolver(str(path)))
        except Exception as exc:
            why = _collada_problem(path) or f"pycollada: {type(exc).__name__}: {exc}"
            raise MeshError(f"cannot read COLLADA file: {why}", file=str(path)) from None
    return [(mesh.apply_transform(frame), rgba) for mesh, rgba in _scene_parts(scene)]


def _safe_xml(path: Path):
    """The root of a COLLADA file read by kauthpy's safe parser; MeshError when it is not plain XML."""
    from kauthpy.errors import KauthpyError
    from kauthpy.formats.xmlio import parse_xml

    try:
        return parse_xml(path, "COLLADA file", max_bytes=MAX_MESH_BYTES)
    except KauthpyError as exc:
        where = f"line {exc.line}: " if exc.line else ""
        raise MeshError(f"cannot read COLLADA file: {where}{exc.message}", file=str(path)) from None


_PRIMITIVES = ("triangles", "polylist", "polygons")
_INDEX = re.compile(r"-?[0-9]+")            # ASCII digits only: str.isdigit() also takes '²'


def _words(element) -> list[str]:
    return (element.text or "").split()


def _first(words: list[str], bad) -> str:
    return next(w for w in words if bad(w))


def _collada_defects(root) -> str | None:
    """The first defect of a COLLADA tree that pycollada and trimesh would drop, wrap or report in
    their own terms (with its line), or None: see _positions, _primitives and _placements."""
    ids = {e.get("id"): e for e in root.iter() if isinstance(e.tag, str) and e.get("id")}
    try:
        counts: dict[str, int] = {}
        return _positions(root, ids, counts) or _primitives(root, ids, counts) or _placements(root, ids)
    except (ValueError, OverflowError, ZeroDivisionError) as exc:      # a number no check foresaw
        return f"a number pycollada cannot read ({type(exc).__name__}: {exc})"


def _positions(root, ids: dict, counts: dict) -> str | None:
    """A POSITION source that names nothing, holds a word or a number that is not finite, or fewer
    numbers than its accessor reads; fills counts (<vertices> id -> positions)."""
    for vertices in root.iter("{*}vertices"):
        for i in vertices.iterfind("{*}input"):
            if (i.get("semantic") or "").upper() != "POSITION":
                continue
            source = ids.get((i.get("source") or "").lstrip("#"))
            if source is None:
                return f"line {i.sourceline}: <input semantic='POSITION' source={i.get('source')!r}> names nothing in the file"
            array = source.find("{*}float_array")
            if array is None:
                continue
            words = _words(array)
            try:
                values = np.array(words, dtype=np.float64)
            except ValueError:
                word = _first(words, lambda w: not _is_float(w))
                return f"line {array.sourceline}: <float_array id={array.get('id')!r}> holds {word!r}, not a number"
            bad = np.flatnonzero(~np.isfinite(values))
            if bad.size:
                return (f"line {array.sourceline}: <float_array id={array.get('id')!r}> holds the vertex coordinate "
                        f"{words[int(bad[0])]!r}, not a finite number")
            accessor = source.find("{*}technique_common/{*}accessor")
            stride = _int(accessor.get("stride"), 1) if accessor is not None else 3
            count = _int(accessor.get("count"), len(values) // max(stride, 1)) if accessor is not None else len(values) // 3
            if stride >= 1 and count * stride > len(values):
                return (f"line {array.sourceline}: <float_array id={array.get('id')!r}> holds {len(values)} numbers; its "
                        f"accessor reads {count} x {stride}")
            counts[vertices.get("id")] = count
    return None


def _primitives(root, ids: dict, counts: dict) -> str | None:
    """A <triangles>, <polylist> or <polygons> without VERTEX input, with an input that names nothing
    or a negative offset, or whose <p> or <vcount> holds a word, a negative index, the wrong number of
    indices or a vertex its positions do not give."""
    for element in root.iter(*(f"{{*}}{t}" for t in _PRIMITIVES)):
        tag = etree.QName(element).localname
        inputs = element.findall("{*}input")
        for i in inputs:
            if (i.get("source") or "").lstrip("#") not in ids:
                return f"line {i.sourceline}: <input semantic={i.get('semantic')!r} source={i.get('source')!r}> names nothing in the file"
            if _int(i.get("offset"), 0) < 0:
                return f"line {i.sourceline}: <input offset={i.get('offset')!r}>: offsets count from 0"
        vertex = next((i for i in inputs if (i.get("semantic") or "").upper() == "VERTEX"), None)
        if vertex is None:
            return f"line {element.sourceline}: <{tag}> has no <input semantic='VERTEX'> (no positions)"
        stride = max(_int(i.get("offset"), 0) for i in inputs) + 1
        at = _int(vertex.get("offset"), 0)
        n = counts.get((vertex.get("source") or "").lstrip("#"))
        lists = element.findall("{*}p")
        for plist in lists:
            words = _words(plist)
            if any(not _INDEX.fullmatch(w) for w in words):
                return f"line {plist.sourceline}: <p> holds {_first(words, lambda w: not _INDEX.fullmatch(w))!r}, not an index"
            if any(w.startswith("-") for w in words):
                return f"line {plist.sourceline}: <p> holds the index {_first(words, lambda w: w.startswith('-'))}; indices count from 0"
            per = 3 * stride if tag == "triangles" else stride
            if len(words) % per:
                need = f"3 x {stride}" if tag == "triangles" else f"{stride}"
                return (f"line {plist.sourceline}: <p> holds {len(words)} indices; <{tag}> with {stride} input offset(s) "
                        f"needs a multiple of {need}")
            top = max((int(w) for w in words[at::stride]), default=-1)      # Python ints: no overflow
            if n is not None and top >= n:
                return f"line {plist.sourceline}: <p> names vertex {top}; the positions give {n} (counted from 0)"
        vcount = element.find("{*}vcount")
        if vcount is not None:
            words = _words(vcount)
            if any(not _INDEX.fullmatch(w) or w.startswith("-") for w in words):
                word = _first(words, lambda w: not _INDEX.fullmatch(w) or w.startswith("-"))
                return f"line {vcount.sourceline}: <vcount> holds {word!r}; polygon sizes are counts from 0 up"
            corners, held = sum(int(w) for w in words), sum(len(_words(plist)) for plist in lists)
            if corners * stride != held:
                return (f"line {vcount.sourceline}: <vcount> adds up to {corners} corners of {stride} "
                        f"index(es) each, and <p> holds {held} indices")
    return None


def _placements(root, ids: dict) -> str | None:
    """A node <matrix> that is not 16 finite numbers of an affine map, or an <instance_geometry> or
    <instance_node> that names another file, nothing, or a node it is inside of."""
    for matrix in root.iter("{*}matrix"):
        words = _words(matrix)
        try:
            values = np.array(words, dtype=np.float64)
        except ValueError:
            return f"line {matrix.sourceline}: <matrix> holds {_first(words, lambda w: not _is_float(w))!r}, not a number"
        if values.size != 16:
            return f"line {matrix.sourceline}: <matrix> holds {values.size} numbers; a 4 x 4 matrix is 16"
        if not np.isfinite(values).all():
            return f"line {matrix.sourceline}: <matrix> holds a number that is not finite"
        if not np.allclose(values[12:], [0.0, 0.0, 0.0, 1.0], rtol=0.0, atol=1e-12):
            return (f"line {matrix.sourceline}: <matrix> is projective (its last row is not 0 0 0 1): only rotation, "
                    "scale, shear and translation place geometry")
    for element in root.iter("{*}instance_geometry", "{*}instance_node"):
        kind = etree.QName(element).localname
        url = element.get("url") or ""
        if not url.startswith("#"):
            return f"line {element.sourceline}: <{kind} url={url!r}> names another file; one COLLADA file is read, as Kautham reads it"
        target = ids.get(url[1:])
        if target is None:
            return f"line {element.sourceline}: <{kind} url={url!r}> names nothing in the file"
        if kind == "instance_node" and (target is element.getparent() or target in element.iterancestors()):
            return f"line {element.sourceline}: <instance_node url={url!r}> instances a node inside itself"
    return None


def _is_float(word: str) -> bool:
    try:
        float(word)
        return True
    except ValueError:
        return False


def _int(text: str | None, default: int) -> int:
    try:
        return int(text)
    except (TypeError, ValueError):
        return default


def _collada_problem(path: Path) -> str | None:
    """What a COLLADA file pycollada refused lacks (the root, a number, geometry, a scene), or None."""
    try:
        root = _safe_xml(path)
    except MeshError:                        # collada_parts read it safely already
        return None
    if etree.QName(root).localname != "COLLADA":
        return f"the root element is <{etree.QName(root).localname}>, not <COLLADA>"
    for unit in root.iterfind("{*}asset/{*}unit"):
        try:
            float(unit.get("meter", "1"))
        except ValueError:
            return f"line {unit.sourceline}: <unit meter={unit.get('meter')!r}> is not a number"
    if root.find(".//{*}library_geometries/{*}geometry") is None:
        return "it holds no <geometry> in a <library_geometries>"
    if root.find("{*}scene") is None:
        return "it has no <scene> (nothing places its geometry)"
    return None


def _collada_asset(path: Path) -> tuple[float, str]:
    """(unit metres, up axis) from the top-level <asset>, reading no further than it."""
    meter, up, depth = 1.0, "Y_UP", 0
    try:
        for event, element in etree.iterparse(str(path), events=("start", "end")):
            depth += 1 if event == "start" else -1
            if event != "end":
                continue
            tag = etree.QName(element).localname
            if tag == "unit" and element.get("meter"):
                meter = float(element.get("meter"))
            elif tag == "up_axis" and element.text:
                up = element.text.strip()
            if depth == 1:  # the root's first child has ended: <asset> comes first
                break
    except (etree.XMLSyntaxError, ValueError) as exc:
        raise MeshError(f"cannot read COLLADA <asset>: {exc}", file=str(path)) from None
    return meter, up


def _sanitized_collada(path: Path) -> bytes:
    tree = etree.parse(str(path))
    for element in list(tree.iter("{*}lines", "{*}linestrips")):
        element.getparent().remove(element)
    for element in tree.iter("{*}triangles", "{*}polylist", "{*}polygons", "{*}tristrips",
                             "{*}trifans"):
        for child in element.iterfind("{*}input"):
            if child.get("offset") is None:
                child.set("offset", "0")
    return etree.tostring(tree)


# ------------------------------------------------------------------------------------ helpers


def _key(path, collada: str | None) -> tuple[Path, tuple]:
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in SUPPORTED_SUFFIXES:
        raise MeshError(f"unsupported mesh format {path.suffix or '(no suffix)'!r}; supported: "
                        + ", ".join(SUPPORTED_SUFFIXES), file=str(path))
    try:
        resolved = path.resolve(strict=True)
        digest = content_digest(resolved)       # parses follow the bytes, not the name, size and mtime
    except (OSError, RuntimeError):
        raise MissingFileError("mesh file not found", file=str(path)) from None
    convention = (collada or COLLADA_CONVENTION) if suffix == ".dae" else ""
    if convention and convention not in COLLADA_CONVENTIONS:
        raise ValueError(f"COLLADA convention {convention!r} is not one of {COLLADA_CONVENTIONS}")
    return path, (str(resolved), digest, convention)


def _scale(scale, path: Path) -> np.ndarray:
    factors = np.asarray(scale, dtype=np.float64).reshape(-1)
    if factors.size == 1:
        factors = np.repeat(factors, 3)
    if factors.size != 3 or not np.all(np.isfinite(factors)) or np.any(factors == 0):
        raise MeshError(f"bad mesh scale {tuple(np.atleast_1d(scale))}: expected 3 finite, "
                        "non-zero factors", file=str(path))
    return factors


@lru_cache(maxsize=256)
def _cached_parts(resolved: str, digest: str, convention: str) -> tuple[Part, ...]:
    with np.errstate(all="ignore"):         # overflowing transforms are caught below, by the coordinates
        return _read_parts(Path(resolved), convention)


def _read_parts(path: Path, convention: str) -> tuple[Part, ...]:
    suffix = path.suffix.lower()
    if suffix in INVENTOR_SUFFIXES:
        parts = [(shape_mesh(s), s.rgba) for s in read_inventor(path)]
    elif suffix == ".dae":
        parts = collada_parts(path, convention)
    else:
        data, fixed = _mesh_bytes(path, suffix)
        layout = _LAYOUT_PROBLEMS.get(suffix)
        why = layout(data, False) if layout is not None else None
        if why:                              # read before trimesh, which drops or wraps what is wrong
            raise MeshError(f"cannot read {suffix} file: {why}", file=str(path))
        # trimesh's processing drops vertices that are not finite: PLY and OFF have no check of their own
        options = {"process": suffix not in (".ply", ".off")}
        if fixed:                            # a byte-order mark or lone CRs taken out: read from memory
            options["resolver"] = trimesh.resolvers.FilePathResolver(str(path))
        try:
            scene = trimesh.load_scene(io.BytesIO(data) if fixed else str(path), file_type=suffix[1:], **options)
        except Exception as exc:  # trimesh's loaders raise many kinds of errors
            why = layout(data, True) if layout is not None else None
            raise MeshError(f"cannot read {suffix} file: {why or exc}", file=str(path)) from None
        parts = _scene_parts(scene)
        if layout is not None and not any(len(mesh.faces) for mesh, _ in parts):
            why = layout(data, True)
            if why:
                raise MeshError(f"cannot read {suffix} file: {why}", file=str(path))
    parts = [(mesh, rgba) for mesh, rgba in parts if len(mesh.faces)]
    if not parts:
        raise MeshError("the file holds no triangles", file=str(path))
    for mesh, _ in parts:
        faces, n = mesh.faces, len(mesh.vertices)
        if faces.min() < 0 or faces.max() >= n:    # numpy would wrap a negative one silently
            bad = int(faces.min()) if faces.min() < 0 else int(faces.max())
            raise MeshError(f"a face names vertex {bad}; the file gives {n} (counted from 0)", file=str(path))
        reach = float(np.max(np.abs(mesh.vertices))) if len(mesh.vertices) else 0.0
        if not reach <= MAX_NUMBER:         # NaN, inf, or a scale or unit gone wrong
            raise MeshError(f"a vertex coordinate is {reach:g}; expected finite coordinates of at most "
                            f"{MAX_NUMBER:g} in size", file=str(path))
    if not any(float(mesh.area) > 0.0 for mesh, _ in parts):
        warnings.warn(MeshWarning(f"{path}: its {sum(len(m.faces) for m, _ in parts)} triangle(s) have no area "
                                  "(every one is a line or a point): the model is as good as absent"),
                      stacklevel=2)
    return tuple(parts)


class MeshWarning(UserWarning):
    """A mesh file that loads but is very likely not what was meant."""


_STL_RECORD = np.dtype([("normal", "<f4", 3), ("vertices", "<f4", (3, 3)), ("attribute", "<u2")])
_STL_VERTEX = re.compile(rb"(?im)^[ \t]*vertex[ \t]+([^\r\n]*)")
_BOM = b"\xef\xbb\xbf"
_LONE_CR = re.compile(rb"\r(?!\n)")
_OBJ_BLANKS = re.compile(rb"\t|^[ \t]+\S", re.M)
_OBJ_INDENT = re.compile(rb"^[ \t]+", re.M)


def _stl_binary(data: bytes) -> tuple[bool, int]:
    """(whether an STL file's bytes are binary STL, the triangle count its header declares or -1)."""
    count = int.from_bytes(data[80:84], "little") if len(data) >= 84 else -1
    fits = count >= 0 and len(data) == 84 + 50 * count
    solid = data.removeprefix(_BOM)[:5].lower() == b"solid"     # ASCII, or a binary header that starts so
    return (not solid or (fits and b"facet" not in data[:4096])), count


def _mesh_bytes(path: Path, suffix: str) -> tuple[bytes, bool]:
    """A trimesh-read mesh file's bytes, and whether a text file's UTF-8 byte-order mark or lone CR
    line ends (which trimesh's readers take for data) were taken out of them."""
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise MeshError(f"cannot read file: {exc.strerror}", file=str(path)) from None
    text = suffix in (".obj", ".off") or (suffix == ".stl" and not _stl_binary(data)[0])
    if not text:
        return data, False
    bom, cr = data.startswith(_BOM), _LONE_CR.search(data) is not None
    if bom:
        data = data[len(_BOM):]
    if cr:
        data = data.replace(b"\r\n", b"\n").replace(b"\r", b"\n")
    # OBJ separates with any blanks and may indent; trimesh's reader wants "v x y z" from the line's start
    spaced = suffix == ".obj" and _OBJ_BLANKS.search(data) is not None
    if spaced:
        data = _OBJ_INDENT.sub(b"", data).replace(b"\t", b" ")
    return data, bom or cr or spaced


def _stl_problem(data: bytes, full: bool = True) -> str | None:
    """What is wrong with an STL file's layout (a binary count that does not fit the file, facets
    without 3 vertices, vertex coordinates that are not finite numbers), or None. Without `full` an
    ASCII file's vertices are only checked for finite numbers (a line-by-line read of a big file costs
    seconds)."""
    binary, count = _stl_binary(data)
    if binary:
        if count < 0:
            return f"a binary STL has an 84-byte header; the file has {len(data)} bytes"
        if len(data) != 84 + 50 * count:
            held = (len(data) - 84) // 50
            return (f"the binary header declares {count} triangle(s) ({84 + 50 * count} bytes), the file has "
                    f"{len(data)} bytes ({held} whole triangles)")
        records = np.frombuffer(data, _STL_RECORD, count=count, offset=84)
        bad = np.flatnonzero(~np.isfinite(records["vertices"]).all(axis=(1, 2)))
        if bad.size:
            return f"triangle {int(bad[0]) + 1} has a vertex coordinate that is not a finite number"
        return None
    found = _stl_non_finite(data)
    if found or not full:
        return found
    text = data.decode("latin-1")
    in_loop, vertices, loop_line = False, 0, 0
    for number, line in enumerate(text.splitlines(), 1):
        words = line.split()
        if not words:
            continue
        key = words[0].lower()
        if key == "outer":
            in_loop, vertices, loop_line = True, 0, number
        elif key == "vertex":
            if len(words) != 4:
                return f"line {number}: a vertex needs 3 numbers, found {len(words) - 1}"
            try:
                [float(w) for w in words[1:]]
            except ValueError:
                return f"line {number}: a vertex is 3 numbers, found {line.strip()!r}"
            vertices += 1
        elif key == "endloop":
            if vertices != 3:
                return f"line {loop_line}: a facet's loop has {vertices} vertices, an STL facet has 3"
            in_loop = False
    if in_loop:
        return f"line {loop_line}: the file ends inside a facet's loop"
    if not re.search(rb"(?im)^[ \t]*endsolid", data):
        return "an ASCII STL ends with an 'endsolid' line; this one has none (is it cut short?)"
    return None


def _stl_non_finite(data: bytes) -> str | None:
    """The first ASCII STL vertex line with a coordinate that is no finite number (nan, inf, 1e400),
    or None; facet normals are not looked at (exporters write nan ones for degenerate facets)."""
    rows = _STL_VERTEX.findall(data)
    try:
        values = np.array(b" ".join(rows).split(), dtype=np.float64)
    except ValueError:
        return None                                  # a word among the numbers: the full read names it
    if np.isfinite(values).all():
        return None
    for match in _STL_VERTEX.finditer(data):
        try:
            if np.isfinite(np.array(match.group(1).split(), dtype=np.float64)).all():
                continue
        except ValueError:
            continue
        number = data.count(b"\n", 0, match.start()) + 1
        return f"line {number}: a vertex coordinate is not a finite number ({match.group(1).strip().decode()!r})"
    return None


def _obj_problem(data: bytes, full: bool = True) -> str | None:
    """What is wrong with an OBJ file's vertices and face indices (OBJ counts from 1; -1 is the last
    vertex so far; 0 names none), or None."""
    lines = data.decode("utf-8", errors="replace").splitlines()
    total, vertices = sum(1 for line in lines if line.startswith("v ")), 0
    for number, line in enumerate(lines, 1):
        if line.startswith("v "):
            values = line.split()[1:4]
            try:
                coords = [float(v) for v in values]
            except ValueError:
                return f"line {number}: a vertex is 3 numbers, found {line.strip()!r}"
            if len(coords) < 3 or not all(np.isfinite(coords)):
                return f"line {number}: a vertex is 3 finite numbers, found {line.strip()!r}"
            vertices += 1
        elif line.startswith("f "):
            for token in line.split()[1:]:
                try:
                    i = int(token.split("/")[0])
                except ValueError:
                    return f"line {number}: a face index is an integer, found {token!r}"
                if i == 0 or not -vertices <= i <= total:
                    return (f"line {number}: face index {i} names no vertex (the file has {total}; OBJ counts "
                            "from 1, and -1 is the last one so far)")
    return None


def _off_problem(data: bytes, full: bool = True) -> str | None:
    """What is wrong with an OFF file's layout (header counts, vertex rows, face indices), or None
    (only looked at after trimesh failed: `full` False finds nothing)."""
    if not full:
        return None
    text = data.decode("utf-8", errors="replace")
    rows = [(k + 1, line.split("#")[0].split()) for k, line in enumerate(text.splitlines())]
    rows = [(k, r) for k, r in rows if r]
    if not rows or not rows[0][1][0].upper().endswith("OFF"):
        return "the first line is not an OFF header"
    head = rows[0][1][1:] or (rows[1][1] if len(rows) > 1 else [])
    body = rows[1:] if rows[0][1][1:] else rows[2:]
    try:
        nv, nf = int(head[0]), int(head[1])
    except (IndexError, ValueError):
        return "the header does not give the vertex and face counts"
    if len(body) < nv + nf:
        return f"the header declares {nv} vertices and {nf} faces, the file has {len(body)} rows after it"
    for line, r in body[:nv]:
        if len(r) < 3:
            return f"line {line}: a vertex needs 3 numbers, found {len(r)}"
    for line, r in body[nv:nv + nf]:
        try:
            ids = [int(v) for v in r[1:1 + int(r[0])]]
        except ValueError:
            return f"line {line}: a face is a count and vertex indices, found {' '.join(r)!r}"
        bad = [i for i in ids if not 0 <= i < nv]
        if bad or len(ids) != int(r[0]):
            return f"line {line}: the face names vertex {bad[0] if bad else '(missing)'} of {nv}"
    return None


@lru_cache(maxsize=256)
def _cached_mesh(resolved: str, digest: str, convention: str) -> trimesh.Trimesh:
    meshes = [mesh for mesh, _ in _cached_parts(resolved, digest, convention)]
    if len(meshes) == 1:
        return meshes[0].copy()
    vertices, faces, offset = [], [], 0
    for mesh in meshes:
        vertices.append(mesh.vertices)
        faces.append(mesh.faces + offset)
        offset += len(mesh.vertices)
    return trimesh.Trimesh(np.concatenate(vertices), np.concatenate(faces), process=False)


def _scene_parts(scene: trimesh.Scene) -> list[Part]:
    """Each triangle geometry of a trimesh scene, placed by the scene graph, as a plain mesh."""
    parts = []
    for node in scene.graph.nodes_geometry:
        matrix, name = scene.graph[node]
        geometry = scene.geometry[name]
        if not isinstance(geometry, trimesh.Trimesh) or len(geometry.faces) == 0:
            continue  # point clouds and paths carry no triangles
        mesh = trimesh.Trimesh(geometry.vertices.copy(), geometry.faces.copy(), process=False)
        mesh.apply_transform(matrix)
        parts.append((mesh, _rgba(geometry)))
    return parts


def _rgba(geometry: trimesh.Trimesh):
    """Main colour of a trimesh geometry as floats in [0, 1], or None when it has none."""
    visual = geometry.visual
    try:
        if visual.kind is None:
            return None
        color = visual.material.main_color if visual.kind == "texture" else visual.main_color
    except AttributeError:
        return None
    return tuple(float(c) / 255.0 for c in np.asarray(color).reshape(-1)[:4])


_LAYOUT_PROBLEMS = {".stl": _stl_problem, ".obj": _obj_problem, ".off": _off_problem}
