"""Collision geometry of a link for the engine: one concave mesh, or convex pieces kept as .obj files."""

from __future__ import annotations

import atexit
import contextlib
import hashlib
import io
import os
import shutil
import tempfile
import warnings
from pathlib import Path
from typing import NamedTuple

import numpy as np

from ..errors import MeshError, ModelError
from ..fileio import cache_root, content_digest
from ..geometry import meshes
from ..geometry.distance import point_triangle_distances
from ..geometry.meshes import load_mesh, primitive_mesh
from ..lazy import spatial, trimesh
from ..model.robot import Geometry, Link


DECOMPOSITIONS = ("parts", "hull", "vhacd")
CACHE_VERSION = "5"         # bump when the way pieces are computed or kept changes
TOLERANCE = 5e-4            # metres a convex piece may lose when simplified (the world adds them back)
SIMPLIFY_MIN = 64           # pieces with more hull vertices than this are simplified
_DEVIATION = "# kauthpy deviation "   # first line of a link's .obj: how much its pieces were simplified

Piece = tuple[np.ndarray, np.ndarray]          # (k, 3) vertices, (m, 3) faces, in the link frame


class Triangles(NamedTuple):
    """Triangles of collision geometry in a link frame, as worlds are built from them (no trimesh)."""

    vertices: np.ndarray        # (n, 3) float64
    faces: np.ndarray           # (m, 3) int64

    @classmethod
    def of(cls, mesh) -> "Triangles":
        """The triangles of a trimesh mesh (or of anything with vertices and faces)."""
        return cls(np.asarray(mesh.vertices, np.float64), np.asarray(mesh.faces, np.int64))


def geometry_mesh(g: Geometry) -> trimesh.Trimesh:
    """One collision geometry as a triangle mesh in its link frame."""
    if g.kind == "mesh":
        mesh = load_mesh(g.path, g.scale)
    else:
        try:
            mesh = primitive_mesh(g.kind, g.size)
        except ValueError as exc:
            raise ModelError(str(exc)) from None
    mesh.apply_transform(g.origin)
    return mesh


def link_trimesh(link: Link) -> trimesh.Trimesh | None:
    """All collision geometries of a link as one triangle mesh in the link frame (None if empty)."""
    meshes_ = [m for m in (geometry_mesh(g) for g in link.collision) if len(m.faces)]
    if not meshes_:
        return None
    if len(meshes_) == 1:
        return meshes_[0]
    return trimesh.util.concatenate(meshes_)


def _writable(folder: Path) -> bool:
    """Can cache entries be written into `folder` (created if missing)?"""
    try:
        folder.mkdir(parents=True, exist_ok=True)
        probe = folder / f".probe-{os.getpid()}"
        probe.write_text("")
        probe.unlink()
        return True
    except OSError:
        return False


def default_cache_dir() -> Path:
    """Where convex pieces are kept: the collision folder of kauthpy's cache (fileio.cache_root)."""
    return cache_root() / "collision"


class HullCache:
    """Convex pieces of link geometry, computed once and kept on disk as .obj files (one object a piece).

    decompose: "parts" (default) — the convex hull of each connected part of each mesh geometry
    (coincident vertices welded first), dropping parts that lie inside another part's hull;
    "hull" — one convex hull per collision geometry; "vhacd" — a V-HACD decomposition of each
    mesh geometry. URDF primitives are always one hull (they are convex).
    """

    def __init__(self, cache_dir: str | Path | None = None, decompose: str = "parts",
                 tolerance: float = TOLERANCE):
        if decompose not in DECOMPOSITIONS:
            raise ModelError(f"unknown convex decomposition '{decompose}' (choose one of "
                             f"{', '.join(DECOMPOSITIONS)})")
        if not 0.0 <= tolerance < 1e-3:
            raise ModelError(f"hull simplification tolerance must be in [0, 0.001) m, found {tolerance}")
        self.decompose = decompose
        self.tolerance = float(tolerance)
        self._deviation: dict[Path, float] = {}
        self._checked: dict[str, tuple[Path, int]] = {}   # .obj entries found whole: (file, piece count)
        self._triangles: dict[str, Triangles] = {}    # triangle entries read (by name)
        self._digests: dict[str, str] = {}            # mesh file -> SHA-1 of its bytes (see _digest)
        self.dir = Path(cache_dir) if cache_dir is not None else default_cache_dir()
        self.read_only: Path | None = None  # a cache that can be read but not written (entries come from it)
        if not _writable(self.dir):         # new entries go to a folder of this process's own, removed at exit
            if self.dir.is_dir() and os.access(self.dir, os.R_OK | os.X_OK):
                self.read_only = self.dir   # (a shared or read-only cache still serves what it holds)
            self.dir = Path(tempfile.mkdtemp(prefix="kauthpy-collision-"))
            atexit.register(shutil.rmtree, self.dir, True)

    def _entry(self, name: str, read):
        """(file, read(file)) of the cache entry `name`: this cache's, else the read-only one's when it is
        whole there; (this cache's file, None) when neither has it (compute it and write it there)."""
        path = self.dir / name
        found = read(path)
        if found is None and self.read_only is not None:
            shared = read(self.read_only / name)
            if shared is not None:
                return self.read_only / name, shared
        return path, found

    def _obj_entry(self, name: str, compute) -> tuple[Path, int]:
        """(file, piece count) of the .obj entry `name`, written by compute(file) -> count when missing."""
        known = self._checked.get(name)
        if known is None:
            path, kept = self._entry(name, _kept_pieces)
            if kept is None:                # missing, or not whole and intact: computed again
                kept = compute(path)
            known = self._checked[name] = (path, kept)
        return known

    def link_obj(self, link: Link, exact: bool = False) -> Path | None:
        """The .obj file of a link's convex pieces (computed on first use), or None if it has none.

        Pieces of many vertices are simplified within `tolerance` (see `deviation`), unless exact.
        """
        tolerance = 0.0 if exact else self.tolerance

        def compute(path: Path) -> int:
            pieces = self._compute(link)
            deviation = 0.0
            if tolerance > 0:
                simplified = [_simplify(p, tolerance) for p in pieces]
                pieces = [p for p, _ in simplified]
                deviation = max((d for _, d in simplified), default=0.0)
            _write_obj(path, pieces, f"{_DEVIATION}{deviation!r}" if deviation > 0 else None)
            return len(pieces)

        path, kept = self._obj_entry(f"link-{self._key(link, tolerance)}.obj", compute)
        return path if kept else None

    def deviation(self, link: Link) -> float:
        """How far (metres) the link's convex pieces may lie inside its exact hulls (0: not simplified)."""
        path = self.link_obj(link)
        if path is None:
            return 0.0
        d = self._deviation.get(path)
        if d is None:
            with open(path) as fh:
                head = [fh.readline(), fh.readline()]
            line = next((h for h in head if h.startswith(_DEVIATION)), None)
            d = self._deviation[path] = float(line[len(_DEVIATION):]) if line else 0.0
        return d

    def pieces(self, link: Link, exact: bool = False) -> list[Piece]:
        """Convex pieces (vertices, hull faces) of a link's collision geometry, in the link frame."""
        path = self.link_obj(link, exact=exact)
        return _read_obj(path) if path is not None else []

    def min_width(self, link: Link, exact: bool = False) -> float:
        """The smallest width of any of the link's convex pieces (0 if a piece is flat or there are none)."""
        widths = [_width(p) for p in self.pieces(link, exact)]
        return min(widths) if widths else 0.0

    def write_obj(self, pieces: list[Piece], tag: str) -> Path:
        """A content-addressed .obj file holding `pieces` as separate objects."""
        h = hashlib.sha1(f"{CACHE_VERSION}|{tag}".encode())
        for v, f in pieces:
            h.update(np.ascontiguousarray(v, dtype=np.float64).tobytes())
            h.update(np.ascontiguousarray(f, dtype=np.int64).tobytes())

        def compute(path: Path) -> int:
            _write_obj(path, pieces)
            return len(pieces)

        return self._obj_entry(f"{tag}-{h.hexdigest()[:24]}.obj", compute)[0]

    def triangles(self, link: Link) -> Triangles | None:
        """A link's collision triangles (`link_trimesh(link)`), kept on disk; None if it has none."""
        name = f"tris-{self._key(link, None)}.npz"
        kept = self._triangles.get(name)
        if kept is None:
            path, kept = self._entry(name, _read_triangles)
            if kept is None:
                mesh = link_trimesh(link)
                kept = Triangles.of(mesh) if mesh is not None else Triangles(np.zeros((0, 3)),
                                                                              np.zeros((0, 3), np.int64))
                _save_npz(path, {"vertices": kept.vertices, "faces": kept.faces})
            self._triangles[name] = kept
        return kept if len(kept.faces) else None

    def solid_parts(self, link: Link, mesh: Triangles) -> tuple[list[tuple[Piece, Triangles]], Triangles | None]:
        """`solid_parts` of a link's collision triangles (`triangles(link)`), kept on disk."""
        path, kept = self._entry(f"solids-{self._key(link, None)}-{SOLID_MIN_FACES}-{SOLID_MIN_SIZE!r}-"
                                 f"{MAX_SOLIDS}.npz", _read_solids)
        if kept is not None:
            solids, rest, plain = kept
            return ([], mesh) if plain else (solids, rest)
        solids, rest = solid_parts(trimesh.Trimesh(mesh.vertices, mesh.faces, process=False))
        _write_solids(path, solids, rest)
        if not solids:
            return [], mesh
        return [(piece, Triangles.of(part)) for piece, part in solids], None if rest is None else Triangles.of(rest)

    def _key(self, link: Link, tolerance: float | None) -> str:
        """The cache key of a link's geometry; tolerance None: of what depends on the triangles alone
        (not on the decomposition or the simplification), shared by every HullCache setting."""
        pieces = "triangles" if tolerance is None else f"{self.decompose}|{tolerance!r}"
        h = hashlib.sha1(f"{CACHE_VERSION}|{pieces}|{meshes.COLLADA_CONVENTION}|{meshes.SEGMENTS}|"
                         f"{meshes.parsers()}".encode())
        for g in link.collision:
            h.update(f"|{g.kind}|{g.size!r}|{g.scale!r}|".encode())
            h.update(np.ascontiguousarray(g.origin, dtype=np.float64).tobytes())
            if g.path is not None:
                h.update(f"{Path(g.path).suffix.lower()}|{self._digest(Path(g.path))}".encode())
        return h.hexdigest()[:24]

    def _digest(self, path: Path) -> str:
        """The SHA-1 of a mesh file's bytes, read once per cache object (one world): entries follow the
        content, so an edit that keeps the size and the modification time (touch -d, rsync -a, an
        archive) still gets its pieces computed anew."""
        key = str(path)
        digest = self._digests.get(key)
        if digest is None:
            try:
                digest = self._digests[key] = content_digest(path)
            except OSError:
                raise MeshError("collision mesh file not found or unreadable", file=str(path)) from None
        return digest

    def _compute(self, link: Link) -> list[Piece]:
        out: list[Piece] = []
        for g in link.collision:
            mesh = geometry_mesh(g)
            if not len(mesh.faces):
                continue
            if g.kind != "mesh" or self.decompose == "hull":
                out.append(_hull(mesh))
            elif self.decompose == "parts":
                out.extend(_prune([_hull(m) for m in _parts(mesh)]))
            else:
                out.extend(_vhacd(mesh))
        return out


MAX_SOLIDS = 16            # an obstacle link with more closed convex parts keeps them all as triangles
SOLID_MIN_FACES = 64       # closed convex parts of at least this many triangles,
SOLID_MIN_SIZE = 0.5       # and at least this long a bounding-box diagonal, become convex bodies:
                           # measured, a column's long curved strips meet every link near it, while a
                           # box (12 triangles) or a can costs less as triangles than as a convex body


def solid_parts(mesh: trimesh.Trimesh) -> tuple[list[tuple[Piece, trimesh.Trimesh]], trimesh.Trimesh | None]:
    """The connected parts of an obstacle mesh that are big, closed and convex ((hull piece, part)
    each), and the other parts as one mesh (None if there are none): together, the mesh's triangles.
    The mesh itself is the rest when no part qualifies."""
    welded, components = _components(mesh)
    solids, rest = [], []
    for faces in components:
        if len(faces) < SOLID_MIN_FACES:        # a small part is never solid: no mesh built for it
            rest.append(faces)
            continue
        part = welded.submesh([faces], append=True)
        size = float(np.linalg.norm(np.ptp(part.vertices, axis=0)))
        piece = _hull(part) if size >= SOLID_MIN_SIZE and part.is_watertight else None
        if piece is not None and _planes(piece) is not None:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")     # trimesh divides by a zero volume of flat parts
                volume, own = trimesh.Trimesh(*piece, process=False).volume, abs(part.volume)
            if volume > 0 and abs(own - volume) <= 1e-6 * volume:
                solids.append((piece, part))
                continue
        rest.append(faces)
    if not solids or len(solids) > MAX_SOLIDS:
        return [], mesh
    if not rest:
        return solids, None
    return solids, _gather(welded, rest)


def _gather(mesh: trimesh.Trimesh, components: list[np.ndarray]) -> trimesh.Trimesh:
    """One mesh of the given face groups, each with its own vertices in index order, one group after
    the other (what concatenating their submeshes gives, without a mesh per group)."""
    faces = np.concatenate(components)
    group = np.repeat(np.arange(len(components)), [len(c) for c in components])
    corners = mesh.faces[faces]
    keys = np.column_stack([np.repeat(group, 3), corners.ravel()])
    unique, inverse = np.unique(keys, axis=0, return_inverse=True)
    return trimesh.Trimesh(mesh.vertices[unique[:, 1]], inverse.reshape(-1, 3), process=False)


def _width(piece: Piece) -> float:
    """Smallest width of a convex piece over its face normals (0 if it is flat)."""
    planes = _planes(piece)
    if planes is None:
        return 0.0
    proj = piece[0] @ planes[:, :3].T
    return float(np.min(proj.max(axis=0) - proj.min(axis=0)))


def _parts(mesh: trimesh.Trimesh) -> list[trimesh.Trimesh]:
    """Connected parts of a mesh after welding coincident vertices (as Kautham's FCL model does)."""
    welded, components = _components(mesh)
    parts = welded.submesh(components, only_watertight=False, repair=False) if components else []
    return [m for m in parts if len(m.faces)] or [mesh]


def _components(mesh: trimesh.Trimesh) -> tuple[trimesh.Trimesh, list[np.ndarray]]:
    """The mesh with coincident vertices welded, and its connected parts as face index arrays."""
    welded = trimesh.Trimesh(mesh.vertices, mesh.faces, process=False)
    welded.merge_vertices(merge_tex=True, merge_norm=True)
    if not len(welded.faces):
        return welded, []
    components = trimesh.graph.connected_components(
        edges=welded.face_adjacency, nodes=np.arange(len(welded.faces)), min_len=1)
    return welded, [np.asarray(c, np.int64) for c in components]


def _hull(mesh: trimesh.Trimesh) -> Piece:
    """The convex hull of a mesh; a flat or degenerate mesh keeps its own triangles."""
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            hull = mesh.convex_hull
        if len(hull.faces) >= 4 and hull.volume > 0:
            return np.asarray(hull.vertices, float), np.asarray(hull.faces, np.int64)
    except Exception:       # qhull refuses flat input
        pass
    return np.asarray(mesh.vertices, float), np.asarray(mesh.faces, np.int64)


def _prune(pieces: list[Piece], tol: float = 1e-9) -> list[Piece]:
    """Drop pieces lying inside the hull of a bigger one: they cannot add a contact."""
    def extent(p: Piece) -> float:
        v = p[0]
        return float(np.prod(np.ptp(v, axis=0) + 1e-12))
    ordered = sorted(pieces, key=extent, reverse=True)
    kept: list[tuple[Piece, np.ndarray | None]] = []
    for piece in ordered:
        v = piece[0]
        if any(planes is not None and np.all(v @ planes[:, :3].T - planes[:, 3] <= tol)
               for _, planes in kept):
            continue
        kept.append((piece, _planes(piece)))
    return [p for p, _ in kept]


def _planes(piece: Piece) -> np.ndarray | None:
    """Outward face planes (n, d) with n·x ≤ d inside, of a closed convex piece; None if flat."""
    v, f = piece
    tri = v[f]
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    norm = np.linalg.norm(n, axis=1)
    ok = norm > 1e-15
    if ok.sum() < 4:
        return None
    n = n[ok] / norm[ok, None]
    d = np.einsum("ij,ij->i", n, tri[ok, 0])
    centre = v.mean(axis=0)
    if np.any(n @ centre - d > 1e-12):       # not a closed outward-oriented hull
        return None
    return np.hstack([n, d[:, None]])


def _simplify(piece: Piece, tol: float) -> tuple[Piece, float]:
    """A convex piece on a subset of its hull vertices, and how far the original sticks out of it.

    CAD meshes of robot links give hulls of hundreds of vertices, and Bullet's support function
    walks all of them at every GJK / EPA step.  Vertices are added to an initial set of extremes
    while some hull vertex lies more than `tol` outside the current hull (plane test, then the exact
    point-to-surface distance).  The result lies inside the original and the original within the
    returned deviation of it, so growing it by that much (PybulletWorld does) can only add contacts.
    """
    v, f = piece
    if len(v) <= SIMPLIFY_MIN or _planes(piece) is None:
        return piece, 0.0
    try:
        pts = v[spatial.ConvexHull(v).vertices]
    except spatial.QhullError:
        return piece, 0.0
    if len(pts) <= SIMPLIFY_MIN:
        return piece, 0.0
    dirs = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1], [1, 1, -1], [1, -1, 1], [-1, 1, 1]], float)
    proj = pts @ dirs.T
    keep = set(np.argmax(proj, axis=0).tolist()) | set(np.argmin(proj, axis=0).tolist())
    while len(keep) < len(pts):
        idx = sorted(keep)
        try:
            hull = spatial.ConvexHull(pts[idx])
        except spatial.QhullError:          # the extremes are flat: add an even spread of points
            keep |= set(range(0, len(pts), max(1, len(pts) // 16)))
            continue
        eq = hull.equations
        outside = pts @ eq[:, :3].T + eq[:, 3]          # (points, facets): > 0 outside a facet
        bad = outside.max(axis=0) > tol
        if bad.any():
            keep |= set(np.argmax(outside[:, bad], axis=0).tolist())
            continue
        sub = pts[idx]
        mesh = trimesh.convex.convex_hull(sub)
        out = outside.max(axis=1) > 0.0
        dist = np.zeros(len(pts))
        if out.any():
            dist[out] = point_triangle_distances(pts[out], mesh.triangles)
        if dist.max() > tol:        # near a sharp edge a point can be further than its plane
            keep.add(int(np.argmax(dist)))
            continue
        return (np.asarray(mesh.vertices, float), np.asarray(mesh.faces, np.int64)), float(dist.max())
    return piece, 0.0


def _vhacd(mesh: trimesh.Trimesh) -> list[Piece]:
    try:
        parts = trimesh.decomposition.convex_decomposition(mesh)
    except Exception as exc:        # vhacdx missing, or failing on a degenerate mesh
        raise MeshError(f"convex decomposition (V-HACD) failed: {exc}") from None
    if isinstance(parts, dict):
        parts = [parts]
    return [_hull(trimesh.Trimesh(**p)) for p in parts]


def _write_solids(path: Path, solids: list[tuple[Piece, trimesh.Trimesh]], rest: trimesh.Trimesh | None) -> None:
    """Keep what solid_parts found: no solids (the mesh stays whole), or each solid's hull and part and the rest."""
    arrays: dict[str, np.ndarray] = {"solids": np.array(len(solids)), "rest": np.array(rest is not None)}
    for k, ((v, f), part) in enumerate(solids):
        arrays.update({f"hull_v{k}": v, f"hull_f{k}": f, f"part_v{k}": part.vertices, f"part_f{k}": part.faces})
    if solids and rest is not None:
        arrays.update(rest_v=rest.vertices, rest_f=rest.faces)
    _save_npz(path, arrays)


def _save_npz(path: Path, arrays: dict[str, np.ndarray]) -> None:
    """Write arrays to a cache file whole, or not at all (a full or read-only cache: computed again next time)."""
    buf = io.BytesIO()
    np.savez(buf, **arrays)
    _cache_write(path, buf.getvalue())


def _cache_write(path: Path, data: bytes) -> OSError | None:
    """Write a cache entry whole (a temporary file, synced, renamed) or not at all; the OSError that
    stopped it, if one did. Ctrl-C while writing leaves no temporary file either."""
    tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")
    try:
        with open(tmp, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())           # a crash never leaves a renamed but empty file
        os.replace(tmp, path)
        return None
    except BaseException as exc:
        with contextlib.suppress(OSError):
            tmp.unlink()
        if isinstance(exc, OSError):
            return exc
        raise


def _well_formed(v: np.ndarray, f: np.ndarray) -> bool:
    """Finite (n, 3) vertices and (m, 3) faces that index them: what a cache file must hold."""
    return (v.ndim == 2 and v.shape[1] == 3 and f.ndim == 2 and f.shape[1] == 3 and bool(np.isfinite(v).all())
            and (not f.size or 0 <= f.min() <= f.max() < len(v)))


def _load_npz(path: Path, read):
    """read(data) of a cache .npz, or None when it is not a whole, readable regular file (a pipe in its
    place would block, a damaged zip raises anything from BadZipFile to MemoryError: all mean
    'compute it again')."""
    try:
        if not path.is_file():
            return None
        with np.load(path, allow_pickle=False) as data:
            return read(data)
    except Exception:           # noqa: BLE001 - any failure to read a cache entry is a cache miss
        return None


def _read_triangles(path: Path) -> Triangles | None:
    """The Triangles a cache file holds, or None when there is no whole, well-formed file."""
    def read(data):
        v, f = np.asarray(data["vertices"], np.float64), np.asarray(data["faces"], np.int64)
        return Triangles(v, f) if _well_formed(v, f) else None
    return _load_npz(path, read)


def _read_solids(path: Path):
    """(solids, rest, plain) as _write_solids kept them, or None when there is no whole, well-formed file."""
    def mesh(data, v, f):
        v, f = np.asarray(data[v], np.float64), np.asarray(data[f], np.int64)
        if not _well_formed(v, f):
            raise ValueError("not a mesh")
        return v, f

    def read(data):
        count, has_rest = data["solids"], data["rest"]
        if count.shape != () or has_rest.shape != () or count.dtype.kind not in "iu" or has_rest.dtype != bool:
            return None
        count, has_rest = int(count), bool(has_rest)
        if not 0 <= count <= MAX_SOLIDS:
            return None
        if not count:
            return [], None, True
        solids = [(mesh(data, f"hull_v{k}", f"hull_f{k}"), Triangles(*mesh(data, f"part_v{k}", f"part_f{k}")))
                  for k in range(count)]
        rest = Triangles(*mesh(data, "rest_v", "rest_f")) if has_rest else None
        return solids, rest, False
    return _load_npz(path, read)


_PIECES = "# kauthpy collision pieces "   # first line of every .obj kept: how many pieces follow
_END = b"# end "     # last line: "# end " and the SHA-1 of everything before it (the file is whole and intact)


def _kept_pieces(path: Path) -> int | None:
    """How many pieces a cached .obj holds, or None when it is missing, not a file or not whole
    (empty, truncated, garbled, of an older kauthpy): then it is computed and written again."""
    try:
        if not path.is_file():
            return None
        data = path.read_bytes()
    except OSError:
        return None
    head = data.split(b"\n", 1)[0].decode("ascii", "replace")
    cut = data.rfind(b"\n", 0, len(data) - 1) + 1           # where the last line starts
    if not head.startswith(_PIECES) or not data.endswith(b"\n") or not data.startswith(_END, cut):
        return None
    if data[cut + len(_END):-1] != hashlib.sha1(data[:cut]).hexdigest().encode():   # a flipped bit
        return None
    try:
        count = int(head[len(_PIECES):])
    except ValueError:
        return None
    return count if data.count(b"\no ") == count else None


def _write_obj(path: Path, pieces: list[Piece], header: str | None = None) -> None:
    lines, base = [f"{_PIECES}{len(pieces)}"] + ([header] if header else []), 1
    for k, (v, f) in enumerate(pieces):
        lines.append(f"o piece{k}")
        lines.extend(f"v {x!r} {y!r} {z!r}" for x, y, z in np.asarray(v, float).tolist())
        lines.extend(f"f {a + base} {b + base} {c + base}" for a, b, c in np.asarray(f, int).tolist())
        base += len(v)
    body = ("\n".join(lines) + "\n").encode("ascii")
    exc = _cache_write(path, body + _END + hashlib.sha1(body).hexdigest().encode("ascii") + b"\n")
    if exc is not None:
        raise ModelError(f"cannot write the collision cache file {path}: {exc.strerror or exc}; free some space, "
                         "remove what is in the way, or set KAUTHPY_CACHE to another folder")


def _read_obj(path: Path) -> list[Piece]:
    pieces: list[Piece] = []
    verts: list[list[float]] = []
    faces: list[list[int]] = []
    base = 1
    for line in path.read_text().splitlines() + ["o end"]:
        if line.startswith("o "):
            if verts:
                pieces.append((np.array(verts, float), np.array(faces, np.int64).reshape(-1, 3) - base))
                base += len(verts)
            verts, faces = [], []
        elif line.startswith("v "):
            verts.append([float(x) for x in line.split()[1:4]])
        elif line.startswith("f "):
            faces.append([int(x.split("/")[0]) for x in line.split()[1:4]])
    return pieces
