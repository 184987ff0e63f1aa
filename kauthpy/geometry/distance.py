"""Exact point-to-triangle distances, vectorized (what trimesh.proximity does without its rtree)."""

from __future__ import annotations

import numpy as np


def point_triangle_distances(points: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Distance of each point (m, 3) to the nearest of the triangles (t, 3, 3)."""
    P = np.asarray(points, float).reshape(-1, 3)
    T = np.asarray(triangles, float).reshape(-1, 3, 3)
    out = np.full(len(P), np.inf)
    if not len(T):
        return out
    step = max(1, 200_000 // len(T))
    for s in range(0, len(P), step):
        d = _closest(P[s:s + step, None, :], T[None, :, 0], T[None, :, 1], T[None, :, 2])
        out[s:s + step] = np.sqrt(d.min(axis=1))
    return out


def _closest(p, a, b, c) -> np.ndarray:
    """Squared distance from p to triangle (a, b, c), broadcast (Ericson, Real-Time Collision
    Detection 5.1.5: the Voronoi region of the closest feature decides)."""
    ab, ac, ap = b - a, c - a, p - a
    d1, d2 = _dot(ab, ap), _dot(ac, ap)
    bp = p - b
    d3, d4 = _dot(ab, bp), _dot(ac, bp)
    cp = p - c
    d5, d6 = _dot(ab, cp), _dot(ac, cp)
    va, vb, vc = d3 * d6 - d5 * d4, d5 * d2 - d1 * d6, d1 * d4 - d3 * d2
    with np.errstate(divide="ignore", invalid="ignore"):
        den = va + vb + vc
        v = np.where(den != 0, vb / den, 0.0)
        w = np.where(den != 0, vc / den, 0.0)
        q = a + ab * v[..., None] + ac * w[..., None]                        # inside the face
        t_ab = np.clip(d1 / (d1 - d3), 0, 1)
        t_ac = np.clip(d2 / (d2 - d6), 0, 1)
        t_bc = np.clip((d4 - d3) / ((d4 - d3) + (d5 - d6)), 0, 1)
    region = [
        (d1 <= 0) & (d2 <= 0), (d3 >= 0) & (d4 <= d3), (d6 >= 0) & (d5 <= d6),
        (vc <= 0) & (d1 >= 0) & (d3 <= 0), (vb <= 0) & (d2 >= 0) & (d6 <= 0),
        (va <= 0) & (d4 - d3 >= 0) & (d5 - d6 >= 0),
    ]
    candidates = [a + 0 * p, b + 0 * p, c + 0 * p, a + ab * np.nan_to_num(t_ab)[..., None],
                  a + ac * np.nan_to_num(t_ac)[..., None], b + (c - b) * np.nan_to_num(t_bc)[..., None]]
    for mask, point in zip(reversed(region), reversed(candidates)):
        q = np.where(mask[..., None], point, q)
    diff = p - q
    return _dot(diff, diff)


def _dot(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    return np.einsum("...i,...i->...", x, y)
