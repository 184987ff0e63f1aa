"""Mesh loading: suffix dispatch, cache, scale, COLLADA conventions, the demo corpus, errors."""

from __future__ import annotations

import os
import struct
from pathlib import Path

import numpy as np
import pytest
from lxml import etree

from kauthpy.errors import MeshError, MissingFileError
from kauthpy.geometry import meshes
from kauthpy.geometry.meshes import (SUPPORTED_SUFFIXES, clear_cache, collada_frame, load_mesh,
                                     load_mesh_parts, primitive_mesh)

from corpus import CORPUS, MODELS

IV = "#Inventor V2.1 ascii\n"


def referenced_meshes(*suffixes):
    """Every existing mesh file a corpus URDF names (URDF directory + filename, as Kautham)."""
    if not MODELS.is_dir():
        return []
    found = set()
    for urdf in MODELS.rglob("*.urdf"):
        for mesh in etree.parse(str(urdf)).iter("mesh"):
            path = Path(str(urdf.parent) + "/" + mesh.get("filename").lstrip("/"))
            if path.suffix.lower() in suffixes and path.is_file():
                found.add(path.resolve().relative_to(MODELS.resolve()).as_posix())
    return sorted(found)


def needs_corpus():
    if not MODELS.is_dir():
        pytest.skip(f"Kautham demo corpus not found at {CORPUS}")


def collada(tmp_path, name="part.dae", unit="", up="", matrix="1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1"):
    """A one-triangle COLLADA file with the given <unit>, <up_axis> and node matrix."""
    text = f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset>{unit}{up}</asset>
  <library_geometries>
    <geometry id="tri"><mesh>
      <source id="pos"><float_array id="pos-a" count="9">1 0 0  0 2 0  0 0 3</float_array>
        <technique_common><accessor source="#pos-a" count="3" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/>
          <param name="Z" type="float"/></accessor></technique_common></source>
      <vertices id="v"><input semantic="POSITION" source="#pos"/></vertices>
      <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p>
      </triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="s">
    <node id="n"><matrix>{matrix}</matrix><instance_geometry url="#tri"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>"""
    path = tmp_path / name
    path.write_text(text)
    return path


# ----------------------------------------------------------------------------- dispatching


def test_inventor_files_load_through_load_mesh(tmp_path):
    path = tmp_path / "box.iv"
    path.write_text(IV + "Separator { Material { diffuseColor 1 0 0 } Cube { width 1 } "
                         "Translation { translation 5 0 0 } Sphere { radius 0.5 } }")
    mesh = load_mesh(path)
    np.testing.assert_allclose(mesh.bounds, [[-0.5, -1, -1], [5.5, 1, 1]], atol=1e-12)
    parts = load_mesh_parts(path)
    assert [rgba for _, rgba in parts] == [(1.0, 0.0, 0.0, 1.0)] * 2
    assert sum(len(m.faces) for m, _ in parts) == len(mesh.faces)


def test_scale_is_applied_per_axis_in_the_file_frame():
    needs_corpus()
    mesh = load_mesh(MODELS / "robots/freeflying/bigcube.iv", scale=(2, 3, 4))
    np.testing.assert_allclose(mesh.bounds, [[-0.05, -0.015, -0.1], [0.05, 0.015, 0.1]])
    mirrored = load_mesh(MODELS / "robots/freeflying/bigcube.iv", scale=(-1, 1, 1))
    assert mirrored.volume > 0  # a mirroring scale keeps the faces pointing outwards


def test_stl_loads_and_obj_ply_off_go_through_trimesh(tmp_path):
    box = primitive_mesh("box", (1, 2, 3))
    for suffix in (".stl", ".obj", ".ply", ".off"):
        path = tmp_path / ("box" + suffix)
        box.export(path)
        mesh = load_mesh(path)
        np.testing.assert_allclose(mesh.extents, [1, 2, 3], err_msg=suffix)


def test_cache_parses_once_and_returns_independent_copies(tmp_path, monkeypatch):
    path = tmp_path / "cube.iv"
    path.write_text(IV + "Cube {}")
    calls = []
    read = meshes.read_inventor
    monkeypatch.setattr(meshes, "read_inventor", lambda p: calls.append(p) or read(p))
    clear_cache()
    first = load_mesh(path)
    first.apply_translation([100, 0, 0])  # callers own their copy
    for _ in range(32):
        again = load_mesh(tmp_path / "." / "cube.iv", scale=(2, 2, 2))
    load_mesh_parts(path)[0][0].apply_scale(10)
    assert len(calls) == 1
    np.testing.assert_allclose(again.bounds, [[-2, -2, -2], [2, 2, 2]])
    np.testing.assert_allclose(load_mesh(path).bounds, [[-1, -1, -1], [1, 1, 1]])


def test_cache_notices_a_changed_file(tmp_path):
    path = tmp_path / "cube.iv"
    path.write_text(IV + "Cube {}")
    assert load_mesh(path).extents.tolist() == [2, 2, 2]
    path.write_text(IV + "Cube { width 4 }")
    stat = path.stat()
    os.utime(path, ns=(stat.st_atime_ns, stat.st_mtime_ns + 10**9))
    assert load_mesh(path).extents.tolist() == [4, 2, 2]


# ------------------------------------------------------------------------------ primitives


def test_primitives_follow_urdf_conventions():
    np.testing.assert_allclose(primitive_mesh("box", (1, 2, 3)).bounds,
                               [[-0.5, -1, -1.5], [0.5, 1, 1.5]])
    cylinder = primitive_mesh("cylinder", (0.5, 4))  # along Z, centred
    np.testing.assert_allclose(cylinder.bounds, [[-0.5, -0.5, -2], [0.5, 0.5, 2]], atol=1e-12)
    assert len(cylinder.faces) == 4 * meshes.SEGMENTS
    sphere = primitive_mesh("sphere", (2,))
    assert np.allclose(np.linalg.norm(sphere.vertices, axis=1), 2)
    assert sphere.is_watertight and cylinder.is_watertight
    with pytest.raises(ValueError):
        primitive_mesh("capsule", (1, 2))
    with pytest.raises(ValueError):
        primitive_mesh("box", (1, 2))


# -------------------------------------------------------------------------------- COLLADA


def test_collada_default_keeps_node_transforms_and_ignores_unit_and_up_axis(tmp_path):
    path = collada(tmp_path, unit='<unit name="millimeter" meter="0.001"/>',
                   up="<up_axis>Z_UP</up_axis>", matrix="1 0 0 10 0 1 0 0 0 0 1 0 0 0 0 1")
    vertices = load_mesh(path).vertices
    np.testing.assert_allclose(sorted(vertices.tolist()), [[10, 0, 3], [10, 2, 0], [11, 0, 0]])


def test_collada_assimp_and_z_up_conventions(tmp_path):
    path = collada(tmp_path, unit='<unit meter="0.001"/>', up="<up_axis>Z_UP</up_axis>")
    assimp = load_mesh(path, collada="assimp").vertices  # (x, y, z) -> (x, z, -y), in metres
    np.testing.assert_allclose(sorted(assimp.tolist()),
                               sorted([[0.001, 0, 0], [0, 0, -0.002], [0, 0.003, 0]]))
    z_up = load_mesh(path, collada="z_up").vertices  # already Z-up: only the unit
    np.testing.assert_allclose(sorted(z_up.tolist()),
                               sorted([[0.001, 0, 0], [0, 0.002, 0], [0, 0, 0.003]]))
    y_up = collada(tmp_path, name="y.dae")  # no <up_axis>: Y_UP by the spec
    np.testing.assert_allclose(collada_frame(y_up, "z_up")[:3, :3],
                               [[1, 0, 0], [0, 0, -1], [0, 1, 0]])
    np.testing.assert_array_equal(collada_frame(y_up, "assimp"), np.eye(4))
    with pytest.raises(ValueError):
        load_mesh(path, collada="blender")


def test_collada_convention_constant_is_the_default(tmp_path, monkeypatch):
    path = collada(tmp_path, up="<up_axis>Z_UP</up_axis>")
    monkeypatch.setattr(meshes, "COLLADA_CONVENTION", "assimp")
    np.testing.assert_allclose(load_mesh(path).bounds, [[0, 0, -2], [1, 3, 0]])


def test_corpus_y_up_files_are_z_up_inside():
    """Evidence for the "nodes" default: TIAGo's (Y_UP-labelled, ROS) base is 0.295 m high
    along file Z, and the ioclab desk (Y_UP) is 0.74 m high along Z with an identity Home in
    OMPL_geo_demos/MADAR/madar_full.xml; only the big ioclab table has its height on Y, and
    its Home there is a 120 degree turn about (1, 1, 1), which takes Y to Z."""
    needs_corpus()
    base = load_mesh(MODELS / "robots/tiago/tiago/meshes/base/base_collision.dae")
    np.testing.assert_allclose(base.extents, [0.538, 0.538, 0.295], atol=1e-3)
    desk = load_mesh(MODELS / "obstacles/ioclab/ioclab_files/desk.dae")
    assert abs(desk.bounds[1, 2] - 0.74) < 1e-3 and abs(desk.bounds[0, 2]) < 1e-3
    table = load_mesh(MODELS / "obstacles/ioclab/ioclab_files/white_table_995_1195_765.dae")
    assert abs(table.bounds[1, 1] - 0.765) < 1e-3 and abs(table.bounds[0, 1]) < 1e-3


def test_collada_colours_come_from_materials():
    needs_corpus()
    parts = load_mesh_parts(MODELS / "obstacles/ioclab/ioclab_files/chair.dae")
    colours = {rgba for _, rgba in parts}
    assert len(colours) > 1 and all(len(c) == 4 and 0 <= min(c) <= max(c) <= 1 for c in colours)


def test_collada_that_pycollada_rejects_is_retried_without_lines():
    needs_corpus()
    # its <lines> have <input>s without offset: pycollada raises TypeError, Assimp reads 0
    mesh = load_mesh(MODELS / "obstacles/ioclab/ioclab_files/steel_cupboard.dae")
    assert len(mesh.faces) == 928
    np.testing.assert_allclose(mesh.extents, [0.42, 1.95, 0.915], atol=1e-3)


# ---------------------------------------------------------------------------------- corpus


@pytest.mark.parametrize("name", referenced_meshes(".stl", ".dae") or ["(corpus missing)"])
def test_every_referenced_stl_and_dae_loads(name):
    needs_corpus()
    mesh = load_mesh(MODELS / name)
    assert len(mesh.faces) > 0 and len(mesh.vertices) > 0
    assert np.isfinite(mesh.vertices).all() and (mesh.faces < len(mesh.vertices)).all()
    assert 1e-4 < mesh.scale < 5e3  # metres (ioclab_layout is in centimetres: 0.01 in the XML)


def test_corpus_references_meshes_of_every_kind():
    needs_corpus()
    kinds = {Path(n).suffix for n in referenced_meshes(".stl", ".dae", ".iv", ".wrl")}
    assert kinds == {".stl", ".dae", ".iv", ".wrl"}
    assert len(referenced_meshes(".stl", ".dae")) >= 100


def test_every_referenced_inventor_file_loads_with_its_colours():
    needs_corpus()
    for name in referenced_meshes(".iv", ".wrl"):
        parts = load_mesh_parts(MODELS / name)
        assert parts and all(rgba is not None for _, rgba in parts), name


# ---------------------------------------------------------------------------------- errors


def test_unknown_suffix_names_it_and_the_supported_ones(tmp_path):
    path = tmp_path / "model.3ds"
    path.write_bytes(b"\x00" * 10)
    with pytest.raises(MeshError) as info:
        load_mesh(path)
    assert info.value.file == str(path) and "'.3ds'" in info.value.message
    assert all(suffix in info.value.message for suffix in SUPPORTED_SUFFIXES)


def test_missing_file(tmp_path):
    with pytest.raises(MissingFileError) as info:
        load_mesh(tmp_path / "nowhere.stl")
    assert info.value.file.endswith("nowhere.stl")


def test_files_without_triangles_are_errors(tmp_path):
    empty_iv = tmp_path / "empty.iv"
    empty_iv.write_text(IV + "Separator { Material { diffuseColor 1 0 0 } Info { } }")
    empty_stl = tmp_path / "empty.stl"
    empty_stl.write_bytes(b"\x00" * 80 + struct.pack("<I", 0))
    for path in (empty_iv, empty_stl):
        with pytest.raises(MeshError) as info:
            load_mesh(path)
        assert info.value.file == str(path) and "no triangles" in info.value.message


def test_broken_files_are_mesh_errors_naming_the_file(tmp_path):
    for name, data in (("broken.dae", b"<COLLADA><library_geometries>"),
                       ("broken.stl", b"solid x\n facet normal 0 0 1\n outer loop\n vertex 1 2\n"),
                       ("broken.ply", b"ply\nformat ascii 1.0\nelement vertex 3\n")):
        path = tmp_path / name
        path.write_bytes(data)
        with pytest.raises(MeshError) as info:
            load_mesh(path)
        assert info.value.file == str(path), name


@pytest.mark.parametrize("text, says", [
    ("OFF\n8 12 0\n0 0 0\n1 0 0\n1 1 0\n", "the header declares 8 vertices and 12 faces, the file has 3 rows after it"),
    ("OFF\n4 1 0\n0 0 0\n1 0 0\n1 1\n0 1 0\n3 0 1 2\n", "line 5: a vertex needs 3 numbers, found 2"),
    ("OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 7\n", "line 7: the face names vertex 7 of 4"),
])
def test_a_broken_off_file_says_what_its_layout_lacks(tmp_path, text, says):
    path = tmp_path / "broken.off"
    path.write_text(text)
    assert refused(path).message == f"cannot read .off file: {says}"


def refused(path: Path) -> MeshError:
    """The MeshError loading `path` raises, checked to name the file."""
    with pytest.raises(MeshError) as info:
        load_mesh(path)
    assert info.value.file == str(path)
    return info.value


def test_parse_errors_keep_their_line(tmp_path):
    path = tmp_path / "bad.wrl"
    path.write_text(IV + "Separator {\n  Cube { width 1 depth two }\n}\n")
    with pytest.raises(MeshError) as info:
        load_mesh(path)
    assert info.value.file == str(path) and info.value.line == 3
    assert str(info.value).startswith(f"{path}:3: ")


def test_bad_scale(tmp_path):
    path = tmp_path / "cube.iv"
    path.write_text(IV + "Cube {}")
    for scale in ((1, 0, 1), (1, 2), (1, float("nan"), 1)):
        with pytest.raises(MeshError):
            load_mesh(path, scale=scale)


def test_point_triangle_distances_match_a_dense_sampling():
    """Each Voronoi region of a triangle (3 vertices, 3 edges, the face) gives the exact distance."""
    from kauthpy.geometry.distance import point_triangle_distances
    tri = np.array([[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]])
    cases = {(0.2, 0.2, 0.5): 0.5, (-1.0, -1.0, 0.0): 2 ** 0.5, (2.0, 0.0, 0.0): 1.0, (0.0, 3.0, 4.0): 20 ** 0.5,
             (0.5, -2.0, 0.0): 2.0, (-3.0, 0.5, 0.0): 3.0, (1.0, 1.0, 0.0): 0.5 ** 0.5}
    got = point_triangle_distances(np.array(list(cases)), tri)
    np.testing.assert_allclose(got, list(cases.values()), atol=1e-12)
    rng = np.random.default_rng(0)
    tris = rng.normal(size=(7, 3, 3))
    pts = rng.normal(size=(50, 3)) * 2
    u, w = np.meshgrid(np.linspace(0, 1, 301), np.linspace(0, 1, 301))
    keep = u + w <= 1
    u, w = u[keep], w[keep]
    samples = np.concatenate([t[0] + np.outer(u, t[1] - t[0]) + np.outer(w, t[2] - t[0]) for t in tris])
    dense = np.linalg.norm(pts[:, None] - samples[None], axis=2).min(axis=1)
    exact = point_triangle_distances(pts, tris)
    assert (exact <= dense + 1e-12).all() and np.allclose(exact, dense, atol=0.02)


def test_coordinates_beyond_reason_are_errors_and_a_zero_scale_a_warning(tmp_path):
    huge = tmp_path / "huge.iv"
    huge.write_text(IV + "Separator { Scale { scaleFactor 1e308 1e308 1e308 } Cube { width 10 } }\n")
    with pytest.raises(MeshError) as info:
        load_mesh(huge)
    assert info.value.file == str(huge)
    assert info.value.message == "a vertex coordinate is inf; expected finite coordinates of at most 1e+06 in size"
    flat = tmp_path / "flat.iv"
    flat.write_text(IV + "Separator {\n Scale { scaleFactor 0 1 1 }\n Cube { }\n}\n")
    with pytest.warns(UserWarning, match=rf"{flat}:3: scaleFactor 0 1 1 has a zero factor"):
        mesh = load_mesh(flat)
    assert np.ptp(mesh.vertices[:, 0]) == 0.0 and np.ptp(mesh.vertices[:, 1]) == 2.0


def test_a_zero_size_inventor_shape_warns(tmp_path):
    flat = tmp_path / "flat_cube.iv"
    flat.write_text(IV + "Separator {\n Cube { width 0 height 1 depth 1 }\n}\n")
    with pytest.warns(UserWarning, match=rf"{flat}:3: a Cube of size 0 1 1 is flat"):
        load_mesh(flat)


def _binary_stl(triangles, declared=None) -> bytes:
    import struct
    tris = np.asarray(triangles, dtype="<f4").reshape(-1, 3, 3)
    body = b"".join(b"\0" * 12 + t.tobytes() + b"\0\0" for t in tris)
    return b"\0" * 80 + struct.pack("<I", len(tris) if declared is None else declared) + body


TETRA = [[[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 0, 0], [0, 1, 0], [0, 0, 1]],
         [[0, 0, 0], [0, 0, 1], [1, 0, 0]], [[1, 0, 0], [0, 1, 0], [0, 0, 1]]]
FACET = "facet normal 0 0 1\n outer loop\n{}  endloop\nendfacet\n"


def _ascii_stl(*loops: str) -> bytes:
    return ("solid t\n" + "".join(FACET.format(v) for v in loops) + "endsolid t\n").encode()


V3 = "  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 1 0\n"


@pytest.mark.parametrize("name, data, words", [
    ("nan.stl", _binary_stl([[[np.nan, 0, 0], [1, 0, 0], [0, 1, 0]]] + TETRA), "triangle 1 has a vertex coordinate"),
    ("over.stl", _binary_stl(TETRA, declared=50), "declares 50 triangle(s)"),
    ("under.stl", _binary_stl(TETRA, declared=1), "the file has 284 bytes (4 whole triangles)"),
    ("four.stl", _ascii_stl(V3 + "  vertex 1 1 1\n"), "line 3: a facet's loop has 4 vertices"),
    ("comma.stl", _ascii_stl("  vertex 0,5 0 0\n  vertex 1 0 0\n  vertex 0 1 0\n"), "line 4: a vertex is 3 numbers"),
    ("inf.stl", _ascii_stl("  vertex inf 0 0\n  vertex 1 0 0\n  vertex 0 1 0\n"), "line 4: a vertex coordinate is not a finite"),
    ("cut.stl", b"solid t\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n", "ends inside a facet's loop"),
    ("zero.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "line 4: face index 0 names no vertex"),
    ("far.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "face index 9 names no vertex (the file has 3"),
    ("back.obj", b"v 0 0 0\nf -2 -1 -3\nv 1 0 0\nv 0 1 0\n", "face index -2 names no vertex"),
])
def test_a_mesh_file_laid_out_wrong_is_named_with_its_line(tmp_path, name, data, words):
    """What trimesh would drop (a NaN triangle), wrap (OBJ index 0 -> the last vertex) or report in
    its own terms is read first and named."""
    path = tmp_path / name
    path.write_bytes(data)
    assert words in refused(path).message


@pytest.mark.parametrize("name, data, faces", [
    ("tetra.stl", _binary_stl(TETRA), 4),
    ("tri.stl", _ascii_stl(V3), 1),
    ("relative.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n", 1),
])
def test_well_formed_meshes_still_load(tmp_path, name, data, faces):
    path = tmp_path / name
    path.write_bytes(data)
    assert len(load_mesh(path).faces) == faces


@pytest.mark.parametrize("text, words", [
    ('<?xml version="1.0"?>\n<!DOCTYPE COLLADA [ <!ENTITY s SYSTEM "file:///etc/hostname"> ]>\n'
     '<COLLADA><asset><contributor><author>&s;</author></contributor></asset></COLLADA>', "entity declarations"),
    ('<COLLADA><asset><unit meter="abc"/></asset></COLLADA>', "<unit meter='abc'> is not a number"),
    ('<COLLADA><asset/><library_visual_scenes/></COLLADA>', "no <geometry>"),
    ("", "malformed XML"),
])
def test_a_collada_file_pycollada_refuses_is_named_in_kauthpys_words(tmp_path, text, words):
    path = tmp_path / "m.dae"
    path.write_text(text)
    message = refused(path).message
    assert words in message and "NoneType" not in message


def test_a_mesh_of_triangles_without_area_warns(tmp_path):
    path = tmp_path / "line.stl"
    path.write_bytes(_binary_stl([[[0, 0, 0], [1, 0, 0], [2, 0, 0]]]))
    with pytest.warns(UserWarning, match="have no area"):
        assert len(load_mesh(path).faces) == 1


DAE = """<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="g" name="g"><mesh>
      <source id="p"><float_array id="pa" count="12">{positions}</float_array>
        <technique_common><accessor count="4" source="#pa" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor>
        </technique_common></source>
      <source id="n"><float_array id="na" count="3">nan nan nan</float_array>
        <technique_common><accessor count="1" source="#na" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor>
        </technique_common></source>
      <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
      <triangles count="4"><input offset="0" semantic="VERTEX" source="#v"/><p>{indices}</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#g"/></node></visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
"""
POSITIONS, INDICES = "0 0 0 1 0 0 0 1 0 0 0 1", "0 1 2 0 1 3 0 2 3 1 2 3"
PLY = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n" \
      "element face 4\nproperty list uchar int vertex_indices\nend_header\n{v}\n3 0 1 2\n3 0 1 3\n3 0 2 3\n3 {f}\n"


@pytest.mark.parametrize("name, data, words", [
    ("nan.dae", DAE.format(positions="0 0 0 nan 0 0 0 1 0 0 0 1", indices=INDICES),
     "line 6: <float_array id='pa'> holds the vertex coordinate 'nan'"),
    ("big.dae", DAE.format(positions="0 0 0 1e400 0 0 0 1 0 0 0 1", indices=INDICES), "'1e400', not a finite number"),
    ("negative.dae", DAE.format(positions=POSITIONS, indices="0 1 2 0 1 -2 0 2 3 1 2 3"),
     "<p> holds the index -2; indices count from 0"),
    ("overflow.stl", _ascii_stl(V3, "  vertex 0 0 1e400\n  vertex 1 0 0\n  vertex 0 1 0\n"),
     "line 11: a vertex coordinate is not a finite number ('0 0 1e400')"),
    ("nan.ply", PLY.format(v="0 0 0\n1 0 0\nnan 1 0\n0 0 1", f="1 2 3"), "a vertex coordinate is nan"),
    ("negative.ply", PLY.format(v="0 0 0\n1 0 0\n0 1 0\n0 0 1", f="1 2 -2"), "a face names vertex -2; the file gives 4"),
    ("nan.off", b"OFF\n4 4 0\n0 0 0\n1 0 0\nnan 1 0\n0 0 1\n3 0 1 2\n3 0 1 3\n3 0 2 3\n3 1 2 3\n",
     "a vertex coordinate is nan"),
    ("cut.stl", b"solid t\n" + FACET.format(V3).encode(), "has none (is it cut short?)"),
])
def test_what_trimesh_and_pycollada_would_drop_or_wrap_is_refused(tmp_path, name, data, words):
    """Non-finite positions (pycollada, trimesh's processing) and negative indices (numpy) would
    otherwise change the geometry silently."""
    path = tmp_path / name
    path.write_bytes(data.encode() if isinstance(data, str) else data)
    assert words in refused(path).message


@pytest.mark.parametrize("name, data, faces", [
    ("nan_normal.stl", _ascii_stl(V3).replace(b"facet normal 0 0 1", b"facet normal nan nan nan"), 1),
    ("inf_name.stl", _ascii_stl(V3).replace(b"solid t", b"solid inf"), 1),
    ("bom.stl", b"\xef\xbb\xbf" + _ascii_stl(V3), 1),
    ("cr.stl", _ascii_stl(V3).replace(b"\n", b"\r"), 1),
    ("bom.obj", b"\xef\xbb\xbfv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", 1),
    ("cr.obj", b"v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 3\r", 1),
    ("tabs.obj", b"v\t0 0 0\n  v 1 0 0\nv 0\t1 0\n\tf 1 2 3\n", 1),
    ("nan_normals.dae", DAE.format(positions=POSITIONS, indices=INDICES).encode(), 4),
])
def test_files_exporters_write_load(tmp_path, name, data, faces):
    """NaN facet normals, a solid named inf, a byte-order mark, CR line ends, tabs and indentation."""
    path = tmp_path / name
    path.write_bytes(data)
    mesh = load_mesh(path)
    assert len(mesh.faces) == faces and np.isfinite(mesh.vertices).all()
    assert mesh.bounds.tolist() == [[0, 0, 0], [1, 1, 1 if faces == 4 else 0]]


def test_a_comment_ended_by_a_lone_cr_ends_there_and_a_bom_is_no_token(tmp_path):
    """Coin ends a comment at CR: the post after it is geometry, not comment."""
    text = IV + "Separator { Cube { width 1 height 1 depth 1 } }\r# a post\rSeparator { Translation { " \
                "translation 5 0 0 } Cube { width 1 height 1 depth 1 } }\r"
    path = tmp_path / "cr.iv"
    path.write_bytes(text.encode())
    assert load_mesh(path).bounds[1][0] == pytest.approx(5.5)
    bom = tmp_path / "bom.iv"
    bom.write_bytes(b"\xef\xbb\xbf" + (IV + "Cube { width 1 height 1 depth 1 }\n").encode())
    assert len(load_mesh(bom).faces) == 12


@pytest.mark.parametrize("body, words", [
    ("Translation { translation 1e400 0 0 }\nCube { }\n", ":3: the number 1e400 is beyond a double's range"),
    ("Coordinate3 { point [ 0 0 0, 1 0 0,\n 0 1e400 0 ] }\nIndexedFaceSet { coordIndex [ 0, 1, 2, -1 ] }\n",
     ":4: Coordinate3.point: expected a finite number, found '1e400'"),
])
def test_an_inventor_number_beyond_a_double_is_named_with_its_line(tmp_path, body, words):
    path = tmp_path / "big.iv"
    path.write_text(IV + "\n" + body)
    with pytest.raises(MeshError) as info:
        load_mesh(path)
    assert words in str(info.value)


GOOD_DAE = DAE.format(positions=POSITIONS, indices=INDICES)


@pytest.mark.parametrize("old, new, words", [
    ('semantic="VERTEX"', 'semantic="NORMAL"', "line 15: <triangles> has no <input semantic='VERTEX'>"),
    ('<input semantic="POSITION" source="#p"/>', '<input semantic="POSITION" source="#nope"/>',
     "line 14: <input semantic='POSITION' source='#nope'> names nothing in the file"),
    (f"<p>{INDICES}</p>", "<p>0 1 2 0 1</p>", "<p> holds 5 indices; <triangles> with 1 input offset(s) needs a multiple"),
    (f"<p>{INDICES}</p>", "<p>0 1 2 0 1 9 0 2 3 1 2 3</p>", "<p> names vertex 9; the positions give 4"),
    (f"<p>{INDICES}</p>", "<p>0 1 2 0 1 x 0 2 3 1 2 3</p>", "<p> holds 'x', not an index"),
    (POSITIONS, "0 0 0 1 0 0 0 1", "line 6: <float_array id='pa'> holds 8 numbers; its accessor reads 4 x 3"),
    (POSITIONS, "0 0 0 1 0 0 0 one 0 0 0 1", "<float_array id='pa'> holds 'one', not a number"),
    ('<instance_geometry url="#g"/>', '<instance_geometry url="other.dae#g"/>', "names another file"),
    ('<instance_geometry url="#g"/>', '<instance_geometry url="#nothere"/>', "url='#nothere'> names nothing"),
    ('<instance_geometry url="#g"/>', '<instance_node url="#n"/><instance_geometry url="#g"/>',
     "<instance_node url='#n'> instances a node inside itself"),
])
def test_a_collada_file_laid_out_wrong_is_named_with_its_line(tmp_path, old, new, words):
    """pycollada would say 'max() arg is an empty sequence', 'NoneType has no attribute id' or
    'cannot reshape array', or trimesh 'no triangles'."""
    assert old in GOOD_DAE
    path = tmp_path / "m.dae"
    path.write_text(GOOD_DAE.replace(old, new, 1))
    message = refused(path).message
    assert words in message and "pycollada" not in message


@pytest.mark.parametrize("old, new, words", [
    ('<node id="n">', '<node id="n"><matrix>1 0 0 0 0 1 0 0 0 0 1 0 5 5 5 1</matrix>', "<matrix> is projective"),
    ('<node id="n">', '<node id="n"><matrix>1 0 0 0 0 1 0 0</matrix>', "<matrix> holds 8 numbers; a 4 x 4 matrix is 16"),
    ('<node id="n">', '<node id="n"><matrix>1 0 0 nan 0 1 0 0 0 0 1 0 0 0 0 1</matrix>', "holds a number that is not finite"),
])
def test_a_collada_node_matrix_that_cannot_place_geometry_is_named(tmp_path, old, new, words):
    path = tmp_path / "m.dae"
    path.write_text(GOOD_DAE.replace(old, new, 1))
    assert words in refused(path).message


def test_an_inventor_projective_matrix_is_refused_and_a_singular_one_warns(tmp_path):
    path = tmp_path / "proj.iv"
    path.write_text(IV + "MatrixTransform { matrix 1 0 0 5  0 1 0 5  0 0 1 5  0 0 0 1 }\nCube { }\n")
    with pytest.raises(MeshError, match=":2: MatrixTransform: a projective matrix"):
        load_mesh(path)
    flat = tmp_path / "flat.iv"
    flat.write_text(IV + "MatrixTransform { matrix 0 0 0 0  0 1 0 0  0 0 1 0  0 0 0 1 }\nCube { }\n")
    with pytest.warns(UserWarning, match="MatrixTransform is singular"):
        load_mesh(flat)
