"""Convex pieces of many vertices simplified for speed (hulls._simplify) and closed convex obstacle
parts checked as convex bodies, and the exact verdicts the world keeps on top of them: a pair within
the pieces' deviations of touching is decided on a copy of the robot built on exact hulls, a piece
that may lie inside a convex part on a copy of the part's own triangles."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
import trimesh
from scipy.spatial import ConvexHull

from kauthpy.collision.hulls import SIMPLIFY_MIN, TOLERANCE, _simplify, solid_parts
from kauthpy.collision.pybullet_world import PybulletWorld
from kauthpy.geometry.distance import point_triangle_distances
from kauthpy.model.problem import load_problem

from corpus import DEMOS, MODELS, needs_corpus


def _piece(mesh: trimesh.Trimesh):
    hull = mesh.convex_hull
    return np.asarray(hull.vertices, float), np.asarray(hull.faces, np.int64)


@pytest.mark.parametrize("mesh", [trimesh.creation.icosphere(subdivisions=4, radius=0.1),
                                  trimesh.creation.cylinder(radius=0.05, height=0.3, sections=180),
                                  trimesh.creation.capsule(height=0.4, radius=0.06, count=[64, 64])],
                         ids=["sphere", "cylinder", "capsule"])
def test_simplified_piece_lies_inside_and_the_original_within_its_deviation(mesh):
    v, f = _piece(mesh)
    (sv, sf), d = _simplify((v, f), TOLERANCE)
    assert 0 < d <= TOLERANCE
    assert SIMPLIFY_MIN < len(v) and len(sv) < len(v) / 2
    # its vertices are original vertices: it lies inside the original hull
    assert all(np.min(np.linalg.norm(v - x, axis=1)) < 1e-12 for x in sv)
    simplified = trimesh.Trimesh(sv, sf)
    assert simplified.is_watertight and simplified.volume > 0
    # and every original vertex is within d of it (outside by at most d): the distance to a convex
    # hull's surface is at least the largest plane distance, so test the planes, then the triangles
    planes = ConvexHull(sv).equations
    outside = (v @ planes[:, :3].T + planes[:, 3]).max(axis=1)
    assert outside.max() <= d + 1e-12
    dist = point_triangle_distances(v[outside > 0], sv[sf])
    assert dist.max() <= d + 1e-12


def test_small_or_flat_pieces_are_kept():
    box = _piece(trimesh.creation.box([0.1, 0.2, 0.3]))
    assert _simplify(box, TOLERANCE) == (box, 0.0)
    flat = (np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float), np.array([[0, 1, 2]]))
    assert _simplify(flat, TOLERANCE) == (flat, 0.0)


def _walk(world, problem, seed: int, steps: int):
    """Conf rows of random walks in control space: they graze contacts often."""
    rng = np.random.default_rng(seed)
    c = rng.random(problem.robot_controls.size)
    rows = []
    for step in range(steps):
        c = rng.random(c.size) if step % 100 == 0 else np.clip(c + rng.normal(0, 0.003, c.size), 0, 1)
        rows.append(problem.conf(c))
    return np.array(rows)


@needs_corpus
@pytest.mark.parametrize("name", ["TX90_R6_mobileBase/OMPL_RRTConnect_Staubli_R6_mobileBase_two_columns.xml",
                                  "chess/OMPL_RRTconnect_chess_ur3_gripper_2_simple.xml"])
def test_verdicts_are_those_of_the_exact_pieces(name, tmp_path):
    problem = load_problem(DEMOS / name, models=(MODELS,))
    with PybulletWorld(problem, cache_dir=tmp_path) as fast, \
            PybulletWorld(problem, cache_dir=tmp_path, tolerance=0.0, solids=False) as exact:
        assert fast._dev and not exact._exact_of
        assert bool(fast._solid) == name.startswith("TX90")     # its columns are convex bodies
        asked = []
        confirm = fast._confirm
        fast._confirm = lambda *pair: asked.append(pair) or confirm(*pair)
        rows = _walk(fast, problem, 3, 1500)
        mine = [fast.is_valid(r) for r in rows]
        theirs = [exact.is_valid(r) for r in rows]
        assert mine == theirs
        assert asked, "no state came within the pieces' deviations of touching: the test proves nothing"
        assert fast.is_valid_batch(rows).tolist() == theirs
        for r in rows[::50]:
            a, b = fast.check(r), exact.check(r)
            assert a.collision_free == b.collision_free
            assert [(c.kind, c.link, c.other_link) for c in a.contacts] == \
                   [(c.kind, c.link, c.other_link) for c in b.contacts]
            assert [c.distance for c in a.contacts] == pytest.approx([c.distance for c in b.contacts], abs=1e-6)


DATA = Path(__file__).resolve().parent / "data" / "collision"
DRUM = """<?xml version="1.0"?>
<robot name="drum"><link name="body"><visual>
  <geometry><cylinder radius="{r}" length="0.4"/></geometry>
</visual></link></robot>
"""
PROBLEM = """<?xml version="1.0"?>
<Problem name="arm in a drum">
  <Robot robot="{arm}" scale="1.0"><Home X="0" Y="0" Z="0" WX="0" WY="0" WZ="1" TH="0"/></Robot>
  <Obstacle obstacle="drum.urdf" scale="1.0"><Home X="{x}" Y="0" Z="0.1" WX="0" WY="0" WZ="1" TH="0"/></Obstacle>
  <Controls robot="{cntr}"/>
  <Planner><Parameters><Name>omplRRTConnect</Name></Parameters>
    <Queries><Query><Init>0.5</Init><Goal>0.75</Goal></Query></Queries></Planner>
</Problem>
"""


@pytest.mark.parametrize("radius, x, free", [(0.6, 0.0, True), (0.45, 0.0, False), (0.3, 0.78, None)])
def test_a_link_inside_a_convex_part_touches_no_triangle(radius, x, free, tmp_path):
    """The 0.5 m beam turning inside a closed drum (80 triangles, over 0.5 m): Kautham tests
    triangles, so wholly inside (radius 0.6) is collision-free; a drum the whole turn crosses (0.45)
    is a collision; a drum beside the joint (0.3 at x 0.78) is met by the tip at some angles only.
    With the drum a convex body, every verdict is that of its triangles."""
    (tmp_path / "drum.urdf").write_text(DRUM.format(r=radius))
    (tmp_path / "p.xml").write_text(PROBLEM.format(arm=DATA / "arm.urdf", cntr=DATA / "arm.cntr", x=x))
    problem = load_problem(tmp_path / "p.xml")
    with PybulletWorld(problem, cache_dir=tmp_path) as world, \
            PybulletWorld(problem, cache_dir=tmp_path, solids=False) as triangles:
        assert len(world._solid) == 1 and not triangles._solid
        rows = np.array([problem.conf([c]) for c in np.linspace(0.0, 1.0, 41)])
        want = [triangles.is_valid(r) for r in rows]
        assert set(want) == ({free} if free is not None else {True, False})
        assert [world.is_valid(r) for r in rows] == want
        assert world.is_valid_batch(rows).tolist() == want
        assert [world.check(r).collision_free for r in rows] == want


def test_solid_parts_are_the_big_closed_convex_ones():
    drum = trimesh.creation.cylinder(radius=0.3, height=1.0, sections=40)
    can = trimesh.creation.cylinder(radius=0.03, height=0.1, sections=40)
    box = trimesh.creation.box([1.0, 1.0, 1.0])
    bowl = trimesh.creation.annulus(r_min=0.2, r_max=0.3, height=1.0, sections=40)   # closed, not convex
    can.apply_translation([2, 0, 0])
    box.apply_translation([4, 0, 0])
    bowl.apply_translation([6, 0, 0])
    solids, rest = solid_parts(trimesh.util.concatenate([drum, can, box, bowl]))
    assert len(solids) == 1 and len(solids[0][1].faces) == len(drum.faces)
    assert len(rest.faces) == len(can.faces) + len(box.faces) + len(bowl.faces)


def _triangle_set(mesh):
    return {tuple(sorted(map(tuple, np.round(t, 12).tolist()))) for t in mesh.triangles}


def test_solid_parts_keep_a_soup_of_loose_triangles_as_they_are():
    """Thousands of one-triangle parts beside a solid come back as the rest, triangle for triangle;
    an open part's hole is not filled (the rest is the mesh's own triangles)."""
    drum = trimesh.creation.cylinder(radius=0.3, height=1.0, sections=40)
    rng = np.random.default_rng(5)
    corners = rng.random((3000, 1, 3)) * 2 + [1, 0, 0] + rng.normal(scale=0.01, size=(3000, 3, 3))
    soup = trimesh.Trimesh(corners.reshape(-1, 3), np.arange(9000).reshape(-1, 3), process=False)
    open_box = trimesh.creation.box([1.0, 1.0, 1.0])
    open_box.update_faces(np.arange(len(open_box.faces)) != 0)      # one triangle missing
    open_box.apply_translation([5, 0, 0])
    mesh = trimesh.util.concatenate([soup, drum, open_box])
    solids, rest = solid_parts(mesh)
    assert len(solids) == 1 and len(solids[0][1].faces) == len(drum.faces)
    assert len(rest.faces) == len(soup.faces) + len(open_box.faces)
    assert _triangle_set(rest) == _triangle_set(soup) | _triangle_set(open_box)


def test_a_moved_convex_part_moves_its_triangles_too(tmp_path):
    """set_obstacle_pose moves a convex part and the twin that decides inside-or-not together."""
    (tmp_path / "drum.urdf").write_text(DRUM.format(r=0.6))
    (tmp_path / "p.xml").write_text(PROBLEM.format(arm=DATA / "arm.urdf", cntr=DATA / "arm.cntr", x=0.0))
    problem = load_problem(tmp_path / "p.xml")
    rows = [problem.conf([c]) for c in np.linspace(0.0, 1.0, 21)]
    with PybulletWorld(problem, cache_dir=tmp_path) as world, \
            PybulletWorld(problem, cache_dir=tmp_path, solids=False) as triangles:
        for x in (0.0, 0.3, 5.0, 0.0):      # inside, crossed at some angles, far away, inside again
            pose = [x, 0.0, 0.1, 0.0, 0.0, 0.0, 1.0]
            world.set_obstacle_pose("drum", pose)
            triangles.set_obstacle_pose("drum", pose)
            want = [triangles.is_valid(r) for r in rows]
            assert [world.is_valid(r) for r in rows] == want
            assert set(want) == ({True} if x in (0.0, 5.0) else {True, False})


def drum_crossed(tmp_path):
    """The arm beside a drum it crosses at some angles: (problem, 21 rows, their verdicts), cache in tmp_path."""
    (tmp_path / "drum.urdf").write_text(DRUM.format(r=0.6))
    (tmp_path / "p.xml").write_text(PROBLEM.format(arm=DATA / "arm.urdf", cntr=DATA / "arm.cntr", x=0.3))
    problem = load_problem(tmp_path / "p.xml")
    rows = [problem.conf([c]) for c in np.linspace(0.0, 1.0, 21)]
    with PybulletWorld(problem, cache_dir=tmp_path) as world:
        want = [world.is_valid(r) for r in rows]
    return problem, rows, want


def test_solid_parts_are_kept_on_disk_and_recomputed_when_the_file_is_damaged(tmp_path, monkeypatch):
    """A second world reads an obstacle's convex parts from the cache, the same arrays and the same
    verdicts; a damaged cache file is computed again, not an error."""
    import kauthpy.collision.hulls as hulls
    problem, rows, want = drum_crossed(tmp_path)
    kept = list(tmp_path.glob("solids-*.npz"))
    assert len(kept) == 1 and set(want) == {True, False}
    link = problem.obstacles[0].model.links[0]
    computed = solid_parts(hulls.link_trimesh(link))
    calls = []
    monkeypatch.setattr(hulls, "solid_parts", lambda mesh: calls.append(1) or computed)
    cache = hulls.HullCache(tmp_path)
    solids, rest = cache.solid_parts(link, cache.triangles(link))
    assert not calls and len(solids) == len(computed[0]) == 1
    (hv, hf), part = solids[0]
    (cv, cf), cpart = computed[0][0]
    assert np.array_equal(hv, cv) and np.array_equal(hf, cf)
    assert np.array_equal(part.vertices, cpart.vertices) and np.array_equal(part.faces, cpart.faces)
    assert (rest is None) == (computed[1] is None)
    with PybulletWorld(problem, cache_dir=tmp_path) as again:
        assert [again.is_valid(r) for r in rows] == want and not calls
    kept[0].write_bytes(kept[0].read_bytes()[:40])                 # a truncated file
    with PybulletWorld(problem, cache_dir=tmp_path) as damaged:
        assert [damaged.is_valid(r) for r in rows] == want and calls == [1]



def test_obstacle_triangles_are_kept_on_disk_and_a_warm_world_needs_no_trimesh(tmp_path):
    """A world whose geometry is all in the cache is built without importing trimesh or scipy (a
    second faster on every command); a damaged triangle file is read again from the mesh."""
    problem, rows, want = drum_crossed(tmp_path)
    kept = list(tmp_path.glob("tris-*.npz"))
    assert kept
    script = textwrap.dedent(f"""
        import sys
        import numpy as np
        from kauthpy.model.problem import load_problem
        from kauthpy.collision.pybullet_world import PybulletWorld
        problem = load_problem({str(tmp_path / "p.xml")!r})
        rows = [problem.conf([c]) for c in np.linspace(0.0, 1.0, 21)]
        with PybulletWorld(problem, cache_dir={str(tmp_path)!r}) as world:
            print([world.is_valid(r) for r in rows])
        print(sorted(m for m in sys.modules if m.split(".")[0] in ("trimesh", "scipy"))[:3])
    """)
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    verdicts, modules = out.stdout.splitlines()
    assert verdicts == str(want) and modules == "[]"
    for f in kept:
        f.write_bytes(b"PK\x03\x04 not a whole file")
    with PybulletWorld(problem, cache_dir=tmp_path) as again:
        assert [again.is_valid(r) for r in rows] == want


def _flip_first_vertex(text: str, new: str) -> str:
    lines = text.splitlines(keepends=True)
    k = next(i for i, line in enumerate(lines) if line.startswith("v "))
    lines[k] = new
    return "".join(lines)


@pytest.mark.parametrize("damage", ["empty", "garbage", "truncated", "old", "moved", "nan", "face"])
def test_a_damaged_hull_cache_file_is_computed_again_not_trusted(tmp_path, damage):
    """An emptied link file once meant 'this link has no pieces': the robot lost its geometry and a
    path through the wall came out 'solved'. A file that is not whole and intact (its last line holds
    the SHA-1 of the rest: one vertex moved, a NaN, which crashed pybullet, a face past the vertices)
    is computed again."""
    problem, rows, want = drum_crossed(tmp_path)
    assert set(want) == {True, False}
    for f in tmp_path.glob("*.obj"):
        text = f.read_text()
        f.write_text({"empty": "", "garbage": "v a b c\n", "truncated": text[: len(text) // 2],
                      "old": "\n".join(line for line in text.splitlines() if not line.startswith("#")) + "\n",
                      "moved": _flip_first_vertex(text, "v 9.0 9.0 9.0\n"),
                      "nan": _flip_first_vertex(text, "v nan nan nan\n"),
                      "face": text.replace("\nf ", "\nf 999999 ", 1)}[damage])
    with PybulletWorld(problem, cache_dir=tmp_path) as again:
        assert [again.is_valid(r) for r in rows] == want


def test_a_cache_entry_that_cannot_be_written_is_named(tmp_path):
    from kauthpy.collision.hulls import HullCache
    from kauthpy.errors import ModelError

    problem, _, _ = drum_crossed(tmp_path)
    link = problem.robots[0].model.links[1]
    cache = HullCache(tmp_path / "cache")
    path = cache.link_obj(link)
    path.unlink()
    path.mkdir()                                             # a folder where the file goes
    with pytest.raises(ModelError, match="cannot write the collision cache file .*link-") as info:
        HullCache(tmp_path / "cache").link_obj(link)          # the next process
    assert ".tmp" not in str(info.value) and not list((tmp_path / "cache").glob("*.tmp"))


def test_damaged_or_odd_npz_cache_entries_are_computed_again(tmp_path):
    """A pipe in place of a .npz entry once blocked the run; a solids entry that lied about its count
    dropped an obstacle from pybullet. Both are cache misses now."""

    problem, rows, want = drum_crossed(tmp_path)
    tris, solids = list(tmp_path.glob("tris-*.npz")), list(tmp_path.glob("solids-*.npz"))
    assert tris and solids
    for f in tris:
        f.unlink()
        os.mkfifo(f)
    for f in solids:
        data = dict(np.load(f))
        data["solids"] = np.array(-1)
        with open(f, "wb") as fh:
            np.savez(fh, **data)
    with PybulletWorld(problem, cache_dir=tmp_path) as again:
        assert [again.is_valid(r) for r in rows] == want


def test_a_mesh_edited_in_place_with_its_size_and_time_kept_is_not_served_stale(tmp_path):
    """Cache entries follow the mesh file's bytes, not its name, size and modification time: a binary
    STL moved onto the arm's path and given back its old mtime (as rsync -a or an archive would) gets
    its triangles read anew."""
    far, near = (trimesh.creation.box(extents=[1.2, 1.2, 0.4]) for _ in range(2))
    far.apply_translation([9.0, 0.0, 0.1])
    near.apply_translation([0.3, 0.0, 0.1])
    stl = tmp_path / "box.stl"
    far.export(stl)
    (tmp_path / "drum.urdf").write_text('<?xml version="1.0"?><robot name="drum"><link name="body"><collision>'
                                        '<geometry><mesh filename="box.stl"/></geometry></collision><visual><geometry>'
                                        '<mesh filename="box.stl"/></geometry></visual></link></robot>')
    (tmp_path / "p.xml").write_text(PROBLEM.format(arm=DATA / "arm.urdf", cntr=DATA / "arm.cntr", x=0.0))
    problem = load_problem(tmp_path / "p.xml")
    rows = [problem.conf([c]) for c in np.linspace(0.0, 1.0, 21)]
    with PybulletWorld(problem, cache_dir=tmp_path / "cache") as world:
        assert all(world.is_valid(r) for r in rows)
    before = stl.stat()
    near.export(stl)
    os.utime(stl, ns=(before.st_atime_ns, before.st_mtime_ns))
    assert (stl.stat().st_size, stl.stat().st_mtime_ns) == (before.st_size, before.st_mtime_ns)
    problem = load_problem(tmp_path / "p.xml")
    with PybulletWorld(problem, cache_dir=tmp_path / "cache") as warm, \
            PybulletWorld(problem, cache_dir=tmp_path / "cold") as cold:
        want = [cold.is_valid(r) for r in rows]
        assert False in want and [warm.is_valid(r) for r in rows] == want


def test_a_cache_that_cannot_be_written_still_serves_what_it_holds(tmp_path, monkeypatch):
    """A shared or read-only cache (a CI artifact, a lab-wide folder): its entries are read, nothing
    is computed again, and what is missing is written to a folder of the process's own."""
    import kauthpy.collision.hulls as hulls

    problem, rows, want = drum_crossed(tmp_path)
    before = sorted(p.name for p in tmp_path.iterdir())
    monkeypatch.setattr(hulls, "_writable", lambda folder: Path(folder) != tmp_path)

    def never(*args, **kwargs):
        raise AssertionError("computed again although the read-only cache holds it")

    for name in ("link_trimesh", "solid_parts", "_simplify"):
        monkeypatch.setattr(hulls, name, never)
    monkeypatch.setattr(hulls.HullCache, "_compute", never)
    with PybulletWorld(problem, cache_dir=tmp_path) as shared:
        assert shared._hulls.read_only == tmp_path and shared._hulls.dir != tmp_path
        assert [shared.is_valid(r) for r in rows] == want
    assert sorted(p.name for p in tmp_path.iterdir()) == before          # nothing written there


def test_cache_entries_follow_the_mesh_parsers(tmp_path, monkeypatch):
    """Another trimesh or pycollada (an upgrade, a reinstall) reads meshes afresh: the keys name them."""
    from kauthpy.collision.hulls import HullCache
    from kauthpy.geometry import meshes

    problem, _, _ = drum_crossed(tmp_path)
    link = problem.robots[0].model.links[1]
    before = HullCache(tmp_path / "cache").link_obj(link)
    assert "trimesh:" in meshes.parsers() and "collada:" in meshes.parsers()
    monkeypatch.setattr(meshes, "parsers", lambda: "trimesh:another|collada:another")
    after = HullCache(tmp_path / "cache").link_obj(link)
    assert after != before and before.is_file() and after.is_file()
