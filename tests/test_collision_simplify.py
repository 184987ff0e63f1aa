"""Convex pieces of many vertices simplified for speed (hulls._simplify), and the exact verdicts the
world keeps on top of them: a pair within the pieces' deviations of touching is decided on a copy of
the robot built on exact hulls."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import trimesh

from kauthpy.collision.hulls import SIMPLIFY_MIN, TOLERANCE, _simplify
from kauthpy.collision.pybullet_world import PybulletWorld
from kauthpy.model.problem import load_problem

SHARED = Path(__file__).resolve().parents[1].parent / "shared"
DEMOS = SHARED / "kautham-demos" / "demos" / "OMPL_geo_demos"
MODELS = SHARED / "kautham-demos" / "demos" / "models"
needs_corpus = pytest.mark.skipif(not DEMOS.is_dir(), reason="the shared Kautham corpus is not present")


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
    # and every original vertex is within d of it (outside by at most d)
    inside = simplified.contains(v)
    dist = trimesh.proximity.closest_point(simplified, v[~inside])[1]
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
            PybulletWorld(problem, cache_dir=tmp_path, tolerance=0.0) as exact:
        assert fast._exact_of and not exact._exact_of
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
