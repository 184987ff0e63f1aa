"""Picture of a translating robot's C-obstacle table, with a planned path on it.

    python benchmarks/cspace_picture.py [PROBLEM.xml] [--seed N] [-o docs/img/spassage_cspace.png]

Default problem: Kautham's s-passage RRTConnect demo (../shared).  The grid is the collision
world's slice table over the two conf numbers the controls move (kauthpy/collision/cspace.py):
white cells are free, black cells lie inside a C-obstacle, grey cells name the polytopes a state
there is tested against.  The path is `kauthpy.planning.plan`'s (raw and simplified), in world
coordinates of the robot's base.
"""

from __future__ import annotations

import argparse
import sys
import warnings
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from kauthpy.collision.pybullet_world import PybulletWorld  # noqa: E402
from kauthpy.model.problem import load_problem  # noqa: E402
from kauthpy.motion.native import row_table  # noqa: E402
from kauthpy.motion.space import Layout  # noqa: E402
from kauthpy.planning import motion_problem, plan  # noqa: E402

DEFAULT = (ROOT.parent / "shared" / "kautham-demos" / "demos" / "OMPL_geo_demos" / "Cube-sPassage_R2"
           / "OMPL_RRTconnect_bigcube-s-passage_R2_0.05.xml")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("problem", nargs="?", default=str(DEFAULT))
    ap.add_argument("--seed", type=int, default=3)
    ap.add_argument("-o", "--output", default=str(ROOT / "docs" / "img" / "spassage_cspace.png"))
    args = ap.parse_args(argv)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    warnings.simplefilter("ignore")
    problem = load_problem(args.problem)
    world = PybulletWorld(problem)
    try:
        mp = motion_problem(problem, world)
        rt = row_table(mp, Layout(mp.robots))
        if rt is None or rt.table.k != 2:
            print(f"{args.problem}: no two-dimensional C-obstacle table (the robot does not only translate "
                  "in a plane)", file=sys.stderr)
            return 1
        table = rt.table
        n = table.n
        img = np.array([1.0 if c is True else 0.0 if c is False else 0.6 for c in table.cells]).reshape(n, n)
        out = plan(problem, seed=args.seed, resolution="kautham")
    finally:
        world.close()
    fig, ax = plt.subplots(figsize=(6, 6))
    ax.imshow(img.T, origin="lower", cmap="gray", vmin=0, vmax=1, interpolation="nearest",
              extent=(table.lo[0], table.hi[0], table.lo[1], table.hi[1]))
    x, y = rt.cols
    r = out.result
    if r.solved:
        ax.plot(r.raw_path[:, x], r.raw_path[:, y], color="tab:orange", lw=1, label="raw path")
        ax.plot(r.path[:, x], r.path[:, y], color="tab:blue", lw=2, label="simplified path")
        ax.plot(*r.path[0, [x, y]], "o", color="tab:green", label="init")
        ax.plot(*r.path[-1, [x, y]], "s", color="tab:red", label="goal")
        ax.legend(loc="upper left", fontsize=8)
    ax.set_xlabel("base x")
    ax.set_ylabel("base y")
    ax.set_title(f"{Path(args.problem).name}\n{table.n}x{table.n} cells: {table.blocked} blocked, "
                 f"{table.mixed} to test, {table.polytopes} C-obstacles; solved in {r.solve_time:.3f} s "
                 f"(seed {args.seed})", fontsize=8)
    fig.tight_layout()
    Path(args.output).parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(args.output).with_suffix(".tmp.png")
    fig.savefig(tmp, dpi=110)
    tmp.replace(args.output)
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
