"""From a problem file to a checked collision world: what `kauthpy check` costs a user.

    python benchmarks/load_time.py [--repeat R] [--no-docs]

Times, as wall clock of separate processes (what a user waits for):
  * `import kauthpy.cli.main` (the start-up every command pays);
  * `kauthpy check FILE` on corpus problems (../shared) and on two generated heavy meshes, cold
    (an empty collision cache: meshes read, convex pieces computed and written) and warm (the
    cache kept by the cold run, as a user's second command finds it).
The generated meshes are one obstacle each beside kauthpy's bar robot: a 327,680-triangle sphere
and a soup of 327,680 loose triangles (every triangle its own connected part, the worst case for
the search for convex parts). Every figure is the best of R tries (the machine is shared).
Writes the section "## Loading a problem" of docs/benchmarks.md (only that section).
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from docsection import DEMOS, command_line, machine, publish  # noqa: E402  (sibling module)

HEADING = "## Loading a problem"
CORPUS = ("Cube-sPassage_R2/OMPL_RRTconnect_bigcube-s-passage_R2_0.05.xml",
          "UR5/ur5_table.xml",
          "TX90_R6_mobileBase/OMPL_RRTConnect_Staubli_R6_mobileBase_two_columns.xml",
          "chess/OMPL_RRTconnect_chess_ur3_gripper_2_simple.xml",
          "Tiago_warehouse/tiago_warehouse_counterABC_full.xml")
FACES = 327_680
STACK = "import kauthpy.collision.pybullet_world, kauthpy.planning, kauthpy.checks"
URDF = """<?xml version="1.0"?>
<robot name="heavy"><link name="base">
<visual><geometry><mesh filename="heavy.stl"/></geometry></visual>
<collision><geometry><mesh filename="heavy.stl"/></geometry></collision></link></robot>
"""


def heavy_problems(where: Path) -> dict[str, Path]:
    """Two problems with one generated heavy STL obstacle each: a sphere and a triangle soup."""
    import trimesh
    bar = (ROOT / "problems" / "bar_doorway.xml").read_text()
    rng = np.random.default_rng(0)
    sphere = trimesh.creation.icosphere(subdivisions=7, radius=0.3)
    corners = rng.random((FACES, 1, 3)) * [1.0, 1.0, 0.5] + rng.normal(scale=0.01, size=(FACES, 3, 3))
    soup = trimesh.Trimesh(corners.reshape(-1, 3), np.arange(3 * FACES).reshape(-1, 3), process=False)
    out = {}
    sphere.apply_translation([2.0, 1.5, 0.3])       # both clear of the query's two bar positions
    soup.apply_translation([1.5, 1.0, 0.0])
    for name, mesh in ((f"sphere, {len(sphere.faces):,} triangles", sphere),
                       (f"soup of {FACES:,} loose triangles", soup)):
        d = where / name.split(",")[0].split()[0]
        d.mkdir()
        mesh.export(d / "heavy.stl")
        (d / "heavy.urdf").write_text(URDF)
        text = (bar.replace("models/robots/bar.urdf", str(ROOT / "problems/models/robots/bar.urdf"))
                .replace("models/obstacles/two_rooms.urdf", "heavy.urdf")
                .replace("../controls/bar_planar.cntr", str(ROOT / "controls/bar_planar.cntr")))
        (d / "problem.xml").write_text(text)
        out[name] = d / "problem.xml"
    return out


def wall(argv: list[str], env: dict) -> float:
    """Seconds one process takes; raises if it fails."""
    t = time.perf_counter()
    subprocess.run(argv, env=env, check=True, stdout=subprocess.DEVNULL, timeout=900)
    return time.perf_counter() - t


def check_times(problem: Path, repeat: int, scratch: Path) -> tuple[float, float]:
    """(cold, warm) wall clock of `kauthpy check problem`, each the best of `repeat`."""
    cold, warm = [], []
    for k in range(repeat):
        env = dict(os.environ, XDG_CACHE_HOME=str(scratch / f"cache-{problem.stem}-{k}"))
        argv = [sys.executable, "-m", "kauthpy.cli.main", "check", str(problem)]
        cold.append(wall(argv, env))
        warm.append(wall(argv, env))
    return min(cold), min(warm)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=3, help="tries per figure, the best kept (default 3)")
    ap.add_argument("--no-docs", action="store_true", help="print only; leave docs/benchmarks.md alone")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        scratch = Path(tmp)
        env = dict(os.environ, XDG_CACHE_HOME=str(scratch / "cache-import"))
        start = min(wall([sys.executable, "-c", "import kauthpy.cli.main"], env) for _ in range(args.repeat))
        stack = min(wall([sys.executable, "-c", STACK], env) for _ in range(args.repeat))
        problems = {name: DEMOS / name for name in CORPUS if (DEMOS / name).is_file()}
        problems.update(heavy_problems(scratch))
        rows = []
        for name, path in problems.items():
            cold, warm = check_times(path, args.repeat, scratch)
            rows.append(f"| {name} | {cold:.2f} | {warm:.2f} |")
            print(rows[-1], flush=True)
    text = "\n".join([
        HEADING, "",
        f"Machine: {machine()}. Command: `{command_line('load_time.py', argv)}`. Wall clock of separate "
        f"processes, best of {args.repeat}; cold = an empty collision cache, warm = the cache the cold "
        "run left.", "",
        f"`import kauthpy.cli.main`: {start:.2f} s (every command pays it); the modules `check` and `plan` "
        f"load (pybullet, OMPL and kauthpy's world and planners; trimesh and scipy only when a mesh is read "
        f"or pieces computed, kauthpy/lazy.py): {stack:.2f} s"
        + (" (PYTHONDONTWRITEBYTECODE is set here, so every process also compiles kauthpy's modules)"
           if os.environ.get("PYTHONDONTWRITEBYTECODE") else "") + ".", "",
        "| `kauthpy check` on | cold [s] | warm [s] |", "|---|---|---|", *rows, "",
        "Before d6ebaac the soup took 72.7 s cold: the search for convex parts built one trimesh mesh per "
        "connected part (327,680 of them); it now groups face indices and builds a mesh only for parts "
        "of at least 64 triangles. Since bc7f63b an obstacle's convex parts are kept on disk beside the "
        "robots' hulls: a warm run skips the welding, the parts and qhull (the sphere warm 10.5 -> 5.8 s, "
        "the soup 7.4 -> 5.1 s, Tiago 3.1 -> 2.7 s). "
        "Since a19787c an obstacle's triangles are kept there too: a warm run parses no mesh file and "
        "imports neither trimesh nor scipy (1.3 s of imports here; warm before -> after: UR5 1.84 -> 0.47"
        " s, Tiago 2.68 -> 0.82 s, the sphere 5.82 -> 2.88 s, the soup 5.11 -> 2.53 s); what is left warm"
        " is the imports above, building pybullet's shapes and the compiled checker's tables.", ""])
    return publish(HEADING, text, args.no_docs)


if __name__ == "__main__":
    sys.exit(main())
