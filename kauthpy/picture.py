"""Pictures of a scene and a path (PNG): the collision geometry the world checks, drawn with matplotlib.

The obstacles are their collision triangles as placed; each robot is its links' collision meshes at
the first row (blue), the last row (green) and a few rows between (orange, faint); a red line traces
the origin of each robot's last link through every row.  Two views: a perspective one and the view
from above.  Obstacles of many triangles are thinned for drawing (every k-th triangle), never the
robots.
"""

from __future__ import annotations

import io
from collections.abc import Sequence

import numpy as np

MAX_OBSTACLE_TRIANGLES = 20_000   # more are thinned: matplotlib's 3D view draws polygons one by one
BETWEEN = 4                       # rows drawn faintly between the first and the last
COLOURS = {"obstacle": "#9a9a9a", "first": "#1f77b4", "last": "#2ca02c", "between": "#ff7f0e",
           "trace": "#d62728"}


def _link_meshes(world, robot: int) -> list[tuple[np.ndarray, np.ndarray] | None]:
    """Per link of a robot: (vertices, faces) of its collision geometry in the link frame, or None."""
    from .collision.hulls import link_trimesh

    out = []
    for link in world.problem.robots[robot].model.links:
        mesh = link_trimesh(link)
        out.append(None if mesh is None else (np.asarray(mesh.vertices, float), np.asarray(mesh.faces)))
    return out


def _robot_triangles(world, meshes, robot: int, row) -> tuple[np.ndarray, np.ndarray]:
    """((t, 3, 3) world triangles of a robot at a Conf row, origin of its last link)."""
    world.set_conf(list(map(float, row)))
    frames = world.link_poses(robot)
    tris = [(v @ f[:3, :3].T + f[:3, 3])[faces] for m, f in zip(meshes, frames) if m is not None
            for v, faces in (m,)]
    return (np.concatenate(tris) if tris else np.zeros((0, 3, 3))), frames[-1][:3, 3].copy()


def path_picture(world, rows: Sequence[Sequence[float]], *, title: str = "") -> bytes:
    """PNG bytes of the world's obstacles and robots along `rows` (Conf rows; one row: the robots there)."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.collections import PolyCollection
    from matplotlib.figure import Figure
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    rows = [list(map(float, r)) for r in rows]
    if not rows:
        raise ValueError("a picture needs at least one Conf row")
    obstacles = world.obstacle_triangles()
    if len(obstacles) > MAX_OBSTACLE_TRIANGLES:
        obstacles = obstacles[::-(-len(obstacles) // MAX_OBSTACLE_TRIANGLES)]
    nrob = len(world.problem.robots)
    meshes = [_link_meshes(world, r) for r in range(nrob)]
    picked = sorted({0, len(rows) - 1, *np.linspace(0, len(rows) - 1, BETWEEN + 2).round().astype(int).tolist()})
    layers = []                                         # (triangles, colour, alpha)
    traces = [[] for _ in range(nrob)]
    for i, row in enumerate(rows):
        for r in range(nrob):
            tris, tip = _robot_triangles(world, meshes[r], r, row)
            traces[r].append(tip)
            if i in picked:
                kind = "first" if i == 0 else "last" if i == len(rows) - 1 else "between"
                layers.append((tris, COLOURS[kind], 0.85 if kind != "between" else 0.25))
    everything = [t.reshape(-1, 3) for t, _, _ in layers if len(t)] + ([obstacles.reshape(-1, 3)] if len(obstacles) else [])
    pts = np.concatenate(everything) if everything else np.zeros((1, 3))
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    span = np.maximum(hi - lo, 1e-3 * max(float(np.max(hi - lo)), 1e-9) + 1e-9)

    fig = Figure(figsize=(12, 5.5), dpi=100)
    fig.subplots_adjust(left=0.02, right=0.97, wspace=0.25)
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    top = fig.add_subplot(1, 2, 2)
    if len(obstacles):
        ax.add_collection3d(Poly3DCollection(obstacles, facecolor=COLOURS["obstacle"], edgecolor="none", alpha=0.3))
        top.add_collection(PolyCollection(obstacles[:, :, :2], facecolor=COLOURS["obstacle"], edgecolor="none",
                                          alpha=0.3))
    for tris, colour, alpha in layers:
        if len(tris):
            ax.add_collection3d(Poly3DCollection(tris, facecolor=colour, edgecolor="none", alpha=alpha))
            top.add_collection(PolyCollection(tris[:, :, :2], facecolor=colour, edgecolor="none", alpha=alpha))
    for trace in traces:
        t = np.array(trace)
        ax.plot(t[:, 0], t[:, 1], t[:, 2], color=COLOURS["trace"], lw=1.5)
        top.plot(t[:, 0], t[:, 1], color=COLOURS["trace"], lw=1.5)
    ax.set_xlim(lo[0], lo[0] + span[0])
    ax.set_ylim(lo[1], lo[1] + span[1])
    ax.set_zlim(lo[2], lo[2] + span[2])
    ax.set_box_aspect(tuple(span / span.max()))
    ax.locator_params(nbins=4)
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    top.set_xlim(lo[0], lo[0] + span[0])
    top.set_ylim(lo[1], lo[1] + span[1])
    top.set_aspect("equal")
    top.set_xlabel("x")
    top.set_ylabel("y")
    top.set_title("from above")
    what = "the robots at one configuration" if len(rows) == 1 else \
        f"{len(rows)} rows: first (blue), last (green), between (orange); red: the last link's origin"
    fig.suptitle(f"{title}\n{what}" if title else what, fontsize=10)
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    return buf.getvalue()


__all__ = ["path_picture"]
