"""Open Inventor / VRML reader: the demo corpus, grammar coverage on small inline files, errors."""

from __future__ import annotations

import math
import time

import numpy as np
import pytest

from kauthpy.errors import MeshError
from kauthpy.formats.inventor import inventor_mesh, parse_inventor, read_inventor, shape_mesh

from corpus import CORPUS, MODELS

IV = "#Inventor V2.1 ascii\n"


def corpus_files(*suffixes):
    if not MODELS.is_dir():
        return []
    return sorted(p.relative_to(MODELS).as_posix() for s in suffixes for p in MODELS.rglob("*" + s))


def needs_corpus():
    if not MODELS.is_dir():
        pytest.skip(f"Kautham demo corpus not found at {CORPUS}")


def rx(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def ry(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def box_corners(center, size):
    signs = np.array([[i, j, k] for i in (-1, 1) for j in (-1, 1) for k in (-1, 1)], float)
    return np.asarray(center, float) + signs * np.asarray(size, float) / 2


def columns_bounds():
    """columns.iv by hand: Transform rotations Rx(1.57) then Ry(1.57) leak out of the DEF'd
    Group, and so does its Translation total (0, 65.2, 0), which the later Translation
    (45, -65.2, 0) cancels in y. The 20 x 5 x 20 cubes are wider than the r = 8 cylinders."""
    m = rx(1.57) @ ry(1.57)
    local = np.vstack([box_corners((x, y, 0), (20, 5, 20)) for x in (0, 45) for y in (0, 65.2)])
    world = local @ m.T
    return world.min(axis=0), world.max(axis=0)


# expected bounds worked out from the files (boxes: centre +- size/2; table: its cylinders
# stand along -Z after Rotation 1 0 0 1.5707963 maps local y to world z)
EXPECTED = {
    "obstacles/2D-environments/bigbox.iv": ([-12, -15, -7], [12, 15, 7]),
    "obstacles/2D-environments/cluttered2D.iv": ([0.15, 0.15, -0.04], [0.85, 0.85, 0.06]),
    "obstacles/2D-environments/floor.iv": ([0, 0, -0.05], [1, 1, 0.05]),
    "obstacles/2D-environments/rooms2.iv": ([-151, -151, -1], [151, 151, 100]),
    "obstacles/2D-environments/s-passage.iv": ([0, 0, -0.05], [1, 1, 0.06]),
    "obstacles/2D-environments/smallbox.iv": ([-6.5, -7, -4], [6.5, 7, 4]),
    "obstacles/2D-environments/twowalls.iv": ([0, 0, -0.05], [1, 1, 0.065]),
    "obstacles/2D-environments/wall.iv": ([0, 0, -0.05], [1, 1, 0.06]),
    "obstacles/2D-environments/walls.iv": ([-0.01, -0.01, -0.04], [1.01, 1.01, 0.06]),
    "obstacles/3D-environments/columns.iv": columns_bounds(),
    "obstacles/3D-environments/hole.iv": ([-150, -2.5, -150.6], [150, 2.5, 150.6]),
    "obstacles/3D-environments/transparentbox.iv": ([-150] * 3, [150] * 3),
    "robots/freeflying/bigcube.iv": ([-0.025, -0.005, -0.025], [0.025, 0.005, 0.025]),
    "robots/freeflying/ele.iv": ([-25, -5, -5], [25, 55.6, 5]),
    "robots/freeflying/minicube.iv": ([-0.005] * 3, [0.005] * 3),
    "robots/freeflying/minicubeGreen.iv": ([-0.005] * 3, [0.005] * 3),
    "robots/freeflying/minicubeRed.iv": ([-0.005] * 3, [0.005] * 3),
    "robots/freeflying/minicubeWhite.iv": ([-0.005] * 3, [0.005] * 3),
    "robots/freeflying/table.iv": ([-35, -25, -22.05], [35, 25, 1]),
    "robots/tx90_base/base_mobile.wrl": ([-0.2, -0.2, -0.05], [0.2, 0.2, 0.05]),
}


def bounds_of(text):
    shapes = parse_inventor(text)
    points = np.vstack([shape_mesh(s).vertices for s in shapes])
    return points.min(axis=0), points.max(axis=0)


# ------------------------------------------------------------------------------------ corpus


@pytest.mark.parametrize("name", corpus_files(".iv", ".wrl") or ["(corpus missing)"])
def test_corpus_file_parses_with_expected_bounds(name):
    needs_corpus()
    mesh = inventor_mesh(MODELS / name)
    assert len(mesh.faces) > 0 and np.isfinite(mesh.vertices).all()
    assert name in EXPECTED, f"no hand-computed bounds for {name}: add them"
    low, high = EXPECTED[name]
    np.testing.assert_allclose(mesh.bounds, [low, high], atol=1e-5)


def test_corpus_has_every_expected_file():
    needs_corpus()
    assert set(corpus_files(".iv", ".wrl")) >= set(EXPECTED)


def test_s_passage_shapes_and_colours():
    needs_corpus()
    shapes = read_inventor(MODELS / "obstacles/2D-environments/s-passage.iv")
    assert [s.kind for s in shapes] == ["box"] * 5
    assert shapes[0].rgba == (0.7, 0.7, 0.7, 1.0)
    assert all(s.rgba == (1.0, 0.0, 0.0, 1.0) for s in shapes[1:])
    np.testing.assert_allclose(shapes[3].transform[:3, 3], [0.435, 0.46, 0.01])
    assert shapes[3].size == (0.07, 0.12, 0.1)


def test_columns_group_state_leaks_like_coin():
    needs_corpus()
    shapes = read_inventor(MODELS / "obstacles/3D-environments/columns.iv")
    assert [s.kind for s in shapes] == ["box", "cylinder", "box"] * 2
    rotation = rx(1.57) @ ry(1.57)
    for shape in shapes:
        np.testing.assert_allclose(shape.transform[:3, :3], rotation, atol=1e-12)
    # second column: local offset (45, 0, 0) after the leaked (0, 65.2, 0) is cancelled
    np.testing.assert_allclose(shapes[3].transform[:3, 3], rotation @ [45, 0, 0], atol=1e-9)
    assert shapes[1].size == (8.0, 60.0) and shapes[1].rgba == (0.0, 0.0, 1.0, 1.0)


def test_bigcube_is_a_centred_box_and_transparency_becomes_alpha():
    needs_corpus()
    (shape,) = read_inventor(MODELS / "robots/freeflying/bigcube.iv")
    assert shape.kind == "box" and shape.size == (0.05, 0.01, 0.05)
    np.testing.assert_array_equal(shape.transform, np.eye(4))
    (big,) = read_inventor(MODELS / "obstacles/2D-environments/bigbox.iv")
    assert big.rgba == (0.0, 1.0, 1.0, 0.5)


def test_wrl_with_inventor_header_and_def_root():
    needs_corpus()
    (shape,) = read_inventor(MODELS / "robots/tx90_base/base_mobile.wrl")
    assert shape.size == (0.40000001, 0.40000001, 0.1)
    assert shape.rgba == (1.0, 0.8, 0.8, 1.0)


# ---------------------------------------------------------------------------------- grammar


def test_def_use_shares_a_node_under_the_current_transform():
    shapes = parse_inventor(IV + """
        DEF B Cube { width 1 height 2 depth 3 }
        Translation { translation 10 0 0 }
        USE B
    """)
    assert [s.size for s in shapes] == [(1, 2, 3), (1, 2, 3)]
    np.testing.assert_allclose(shapes[1].transform[:3, 3], [10, 0, 0])


def test_def_inside_unknown_node_can_be_used_later():
    shapes = parse_inventor(IV + """
        Separator { SomeKit { part DEF S Sphere { radius 2 } other [ 1 2 3 ] } }
        USE S
    """)
    assert [(s.kind, s.size) for s in shapes] == [("sphere", (2.0,))]


def test_nested_separators_restore_transform_and_material():
    shapes = parse_inventor(IV + """
        Separator {
            Material { diffuseColor 1 0 0 }
            Translation { translation 1 0 0 }
            Separator {
                Material { diffuseColor 0 1 0 transparency 0.25 }
                Translation { translation 0 1 0 }
                Cube {}
            }
            Cube {}
        }
        Cube {}
    """)
    moves = [tuple(s.transform[:3, 3]) for s in shapes]
    assert moves == [(1, 1, 0), (1, 0, 0), (0, 0, 0)]
    assert [s.rgba for s in shapes] == [(0, 1, 0, 0.75), (1, 0, 0, 1), None]
    assert shapes[0].size == (2, 2, 2)  # Cube defaults


def test_group_and_top_level_do_not_restore_state():
    shapes = parse_inventor(IV + """
        Group { Translation { translation 5 0 0 } }
        Cube {}
        Separator { Translation { translation 0 5 0 } }
        Sphere {}
    """)
    assert [tuple(s.transform[:3, 3]) for s in shapes] == [(5, 0, 0), (5, 0, 0)]


def test_transform_separator_restores_only_the_transform():
    (shape, after) = parse_inventor(IV + """
        TransformSeparator { Translation { translation 3 0 0 } Material { diffuseColor 0 0 1 } }
        Cube {} Translation { translation 0 0 0 } Cone {}
    """)
    assert tuple(shape.transform[:3, 3]) == (0, 0, 0) and shape.rgba == (0, 0, 1, 1)
    assert after.kind == "cone"


def test_transform_with_rotation_and_translation():
    low, high = bounds_of(IV + """
        Transform { translation 1 2 3 rotation 0 0 1 1.5707963267948966 }
        Cube { width 2 height 4 depth 6 }
    """)
    np.testing.assert_allclose(low, [-1, 1, 0], atol=1e-12)
    np.testing.assert_allclose(high, [3, 3, 6], atol=1e-12)


def test_transform_center_scale_orientation_order():
    (shape,) = parse_inventor(IV + """
        Transform { scaleFactor 2 1 1 center 1 0 0 scaleOrientation 0 0 1 1.5707963267948966 }
        Cube { }
    """)
    # scaleOrientation turns the x scale onto y: x' = x, y' = 2 y; the centre (1, 0, 0) stays put
    m = shape.transform
    np.testing.assert_allclose(m @ [1, 0, 0, 1], [1, 0, 0, 1], atol=1e-12)
    np.testing.assert_allclose(m @ [1, 1, 0, 1], [1, 2, 0, 1], atol=1e-12)
    np.testing.assert_allclose(m @ [2, 0, 0, 1], [2, 0, 0, 1], atol=1e-12)


def test_rotation_nodes_scale_and_matrix_transform():
    shapes = parse_inventor(IV + """
        Separator { RotationXYZ { axis Z angle 1.5707963267948966 } Cube { width 4 } }
        Separator { Rotation { rotation 1 0 0 3.141592653589793 } Scale { scaleFactor 1 2 3 }
                    Cube { } }
        Separator { MatrixTransform { matrix 1 0 0 0  0 1 0 0  0 0 1 0  7 8 9 1 } Sphere { } }
    """)
    np.testing.assert_allclose(shape_mesh(shapes[0]).extents, [2, 4, 2], atol=1e-9)
    np.testing.assert_allclose(shapes[1].transform[:3, :3], np.diag([1, -2, -3]), atol=1e-12)
    np.testing.assert_allclose(shapes[2].transform[:3, 3], [7, 8, 9])


def test_indexed_face_set_with_quads_makes_a_closed_unit_cube():
    (shape,) = parse_inventor(IV + """
        Separator {
          Coordinate3 { point [ 0 0 0, 1 0 0, 1 1 0, 0 1 0,
                                0 0 1, 1 0 1, 1 1 1, 0 1 1 ] }
          IndexedFaceSet { coordIndex [ 0 3 2 1 -1, 4 5 6 7 -1, 0 1 5 4 -1,
                                        1 2 6 5 -1, 2 3 7 6 -1, 3 0 4 7 ] }
        }
    """)
    mesh = shape_mesh(shape)
    assert shape.kind == "mesh" and len(mesh.faces) == 12
    assert mesh.is_watertight and math.isclose(mesh.volume, 1.0)


def test_polygon_fans_faceset_and_strips():
    shapes = parse_inventor(IV + """
        Coordinate3 { point [0 0 0, 2 0 0, 2 1 0, 1 2 0, 0 1 0] }
        IndexedFaceSet { coordIndex [0, 1, 2, 3, 4, -1, 0, 1] }
        FaceSet { numVertices [3, 2] }
        IndexedTriangleStripSet { coordIndex [0 1 4 2 3 -1] }
        TriangleStripSet { numVertices 4 }
    """)
    assert [len(s.faces) for s in shapes] == [3, 1, 3, 2]
    assert shapes[0].faces.tolist() == [[0, 1, 2], [0, 2, 3], [0, 3, 4]]
    assert shapes[2].faces.tolist() == [[0, 1, 4], [4, 1, 2], [4, 2, 3]]


def test_vertex_property_field_supplies_coordinates():
    (shape,) = parse_inventor(IV + """
        IndexedFaceSet { vertexProperty VertexProperty { vertex [0 0 0, 1 0 0, 0 1 0] }
                         coordIndex [0 1 2 -1] }
    """)
    assert shape.vertices.shape == (3, 3)


def test_cylinder_and_cone_stand_along_plus_y():
    cylinder, cone = parse_inventor(IV + "Cylinder { radius 0.5 height 3 } Cone { bottomRadius 2 "
                                         "height 4 }")
    np.testing.assert_allclose(shape_mesh(cylinder).bounds, [[-0.5, -1.5, -0.5], [0.5, 1.5, 0.5]],
                               atol=1e-12)
    mesh = shape_mesh(cone)
    np.testing.assert_allclose(mesh.bounds, [[-2, -2, -2], [2, 2, 2]], atol=1e-12)
    apex = mesh.vertices[np.argmax(mesh.vertices[:, 1])]
    np.testing.assert_allclose(apex, [0, 2, 0], atol=1e-12)


def test_vrml2_transform_shape_and_def_use():
    shapes = parse_inventor("""#VRML V2.0 utf8
        # a comment line
        Transform {
          translation 1 0 0
          children [
            DEF S Shape {
              appearance Appearance { material Material { diffuseColor 1 0 0 transparency .5 } }
              geometry Box { size 1 2 3 }
            }
            Transform { rotation 1 0 0 1.5707963267948966 children Shape {
                geometry Cylinder { radius 1 height 4 } } }
          ]
        }
        Transform { translation 0 0 5 children [ USE S ] }
        Group { children [ Shape { geometry Sphere { } } Shape { geometry Cone { } } ] }
        Shape { geometry IndexedFaceSet { coord Coordinate { point [0 0 0 1 0 0 0 1 0] }
                                          coordIndex [0 1 2] solid FALSE } }
    """)
    assert [s.kind for s in shapes] == ["box", "cylinder", "box", "sphere", "cone", "mesh"]
    assert shapes[0].rgba == (1.0, 0.0, 0.0, 0.5) and shapes[1].rgba is None
    np.testing.assert_allclose(shapes[2].transform[:3, 3], [0, 0, 5])
    np.testing.assert_allclose(shape_mesh(shapes[1]).bounds, [[0, -1, -2], [2, 1, 2]],
                               atol=1e-9)
    # VRML 2.0 Transform is a grouping node: nothing leaks to the later siblings
    np.testing.assert_array_equal(shapes[3].transform, np.eye(4))


def test_vrml1_header_reads_as_inventor():
    (shape,) = parse_inventor("#VRML V1.0 ascii\nSeparator { Transform { translation 0 1 0 } "
                              "Sphere { radius 3 } }")
    assert shape.size == (3.0,) and shape.transform[1, 3] == 1


def test_comments_commas_and_number_formats():
    shapes = parse_inventor(IV + """# header comment
        Separator {   # trailing comment {
          Translation { translation 1e-3, -.5, 5. }   # commas are white space
          Cube { width 0.40000001 height +2 depth 1E+1 }
          Coordinate3 { point [ 0 0 0  # first point ]
                                1 0 0, # second
                                0 1 0 ] }
          IndexedFaceSet { coordIndex [ 0, 1, 2, -1, ] }
        }
    """)
    np.testing.assert_allclose(shapes[0].transform[:3, 3], [0.001, -0.5, 5.0])
    assert shapes[0].size == (0.40000001, 2.0, 10.0)
    assert shapes[1].vertices.tolist() == [[0, 0, 0], [1, 0, 0], [0, 1, 0]]


def test_unknown_nodes_and_fields_of_unknown_nodes_are_skipped():
    shapes = parse_inventor(IV + """
        Separator {
          Info { string "not a } comment # nor this" }
          ShapeHints { vertexOrdering COUNTERCLOCKWISE shapeType SOLID faceType CONVEX }
          Cylinder { parts (SIDES | TOP) radius 1 height 1 }
          PerspectiveCamera { position 0 0 10 orientation 0 0 1 0 heightAngle 0.78 }
          DirectionalLight { on TRUE direction 0 0 -1 }
          Texture2 { filename "wood.png" model DECAL }
          FancyNode { fields [ SFFloat a, MFNode kids ] a 1 kids [ Cube {} ] mode ON
                      nested Separator { Cube {} } list [ "a" "b" ] }
          Cube {}
        }
    """)
    assert [s.kind for s in shapes] == ["cylinder", "box"]


def test_switch_selects_its_child():
    shapes = parse_inventor(IV + """
        Switch { whichChild 1 Cube {} Sphere {} Cone {} }
        Switch { Cube {} }
        Switch { whichChild -3 Cube {} Cone {} }
    """)
    assert [s.kind for s in shapes] == ["sphere", "box", "cone"]


def test_units_node_scales_what_follows():
    (shape,) = parse_inventor(IV + "Units { units MILLIMETERS } Cube { width 1000 }")
    np.testing.assert_allclose(np.diag(shape.transform)[:3], [0.001] * 3)


def test_inventor_mesh_applies_scale_in_the_file_frame(tmp_path):
    path = tmp_path / "moved.iv"
    path.write_text(IV + "Translation { translation 1 0 0 } Cube { width 2 height 2 depth 2 }")
    mesh = inventor_mesh(path, scale=(2, 3, 4))
    np.testing.assert_allclose(mesh.bounds, [[0, -3, -4], [4, 3, 4]])


def test_gzipped_vrml_is_read(tmp_path):
    import gzip

    path = tmp_path / "zipped.wrl"
    path.write_bytes(gzip.compress(b"#VRML V2.0 utf8\nShape { geometry Box { size 1 1 1 } }"))
    assert [s.kind for s in read_inventor(path)] == ["box"]


@pytest.mark.slow
def test_parse_speed_of_a_100k_vertex_face_set():
    rng = np.random.default_rng(0)
    points = rng.random((100_000, 3))
    faces = rng.integers(0, len(points), size=(200_000, 3))
    text = (IV + "Separator { Coordinate3 { point [\n"
            + ",\n".join(f"{x:.7g} {y:.7g} {z:.7g}" for x, y, z in points)
            + "\n] }\nIndexedFaceSet { coordIndex [\n"
            + ",\n".join(f"{a}, {b}, {c}, -1" for a, b, c in faces) + "\n] } }\n")
    start = time.perf_counter()
    (shape,) = parse_inventor(text)
    elapsed = time.perf_counter() - start
    assert shape.vertices.shape == (100_000, 3) and shape.faces.shape == (200_000, 3)
    assert elapsed < 5.0, f"parsing 8 MB took {elapsed:.2f} s"


# ----------------------------------------------------------------------------------- errors


def error_of(text, file="bad.iv") -> MeshError:
    with pytest.raises(MeshError) as info:
        parse_inventor(text, file=file)
    error = info.value
    # never a chained lark traceback
    assert error.__cause__ is None and (error.__context__ is None or error.__suppress_context__)
    assert error.file == file
    return error


def test_truncated_file_names_the_unclosed_node():
    error = error_of(IV + "Separator {\n  Cube { width 1 }\n  Separator {\n    Sphere {}\n")
    assert error.line == 5
    assert "end of file" in error.message and "Separator node opened at line 4" in error.message


def test_truncated_number_list():
    error = error_of(IV + "Coordinate3 {\n point [ 0 0 0,\n 1 1 1\n")
    assert error.line == 4 and "']'" in error.message and "line 3" in error.message


def test_non_number_where_a_number_belongs():
    error = error_of(IV + "Separator {\n  Cube {\n    width abc\n  }\n}\n")
    assert error.line == 4 and "Cube.width" in error.message and "'abc'" in error.message
    error = error_of(IV + "Translation { translation 1 x 3 }")
    assert error.line == 2 and "'x'" in error.message
    error = error_of(IV + "Coordinate3 { point [ 0 0 0,\n 1 y 1 ] }")
    assert error.line == 3 and "'y'" in error.message
    error = error_of(IV + "Coordinate3 { point [ 0 0 0,\n\n 1 -- 1 ] }")
    assert error.line == 4 and "'--'" in error.message


def test_wrong_count_unknown_field_and_stray_values():
    assert "found only 2" in error_of(IV + "Translation { translation 1 2 }").message
    assert "one more" in error_of(IV + "Translation { translation 1 2 3 4 }").message
    error = error_of(IV + "\nCube { widht 2 }")
    assert error.line == 3 and "unknown field 'widht' in Cube" in error.message
    assert "where a field name belongs" in error_of(IV + "Cube { 2 }").message
    assert "cannot contain" in error_of(IV + "Cube { Sphere { } }").message
    assert "3 numbers" in error_of(IV + "Coordinate3 { point [0 0 0 1] }").message


def test_syntax_errors_name_line_and_what_was_found():
    error = error_of(IV + "Separator { Cube { } }\n}")
    assert error.line == 3 and "found '}'" in error.message
    error = error_of(IV + "Separator {\n Info { string \"never closed }\n")
    assert error.line == 3 and "unterminated string" in error.message
    assert error_of(IV + "1 2 3").line == 2


def test_reference_errors():
    error = error_of(IV + "Separator { USE nothing }")
    assert "USE nothing" in error.message and error.line == 2
    error = error_of(IV + "Coordinate3 { point [0 0 0] } IndexedFaceSet { coordIndex [0 1 2] }")
    assert "out of range" in error.message
    assert "no coordinates" in error_of(IV + "IndexedFaceSet { coordIndex [0 1 2] }").message
    assert "binary" in error_of("#Inventor V2.1 binary\n\x00\x01").message
