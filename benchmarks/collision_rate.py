"""Collision checks per second: kauthpy's pybullet world against a naive per-joint pybullet loop.

    python benchmarks/collision_rate.py [--states N] [--repeat R] [--no-docs] [--no-others]

On UR5/ur5_table.xml (Kautham's corpus, ../shared): N random control vectors mapped through the
problem's control set, the same rows for every variant, and N states along 50-state straight
segments between random control vectors (what a planner's motion check asks). Variants:
  * kauthpy: PybulletWorld.is_valid (the planners' hot path: the compiled checker, pybullet for the
    rows it leaves undecided);
  * kauthpy, pybullet only: PybulletWorld(compiled=False).is_valid, and the same without the
    recently-colliding-pairs shortcut (hot_pairs = 0);
  * naive: in the same pybullet world, resetJointState per joint, then getClosestPoints per
    robot link and obstacle body and per checked self pair, stopping at the first hit;
  * on the other problems, for a robot that only translates (the s-passage cube): its C-obstacle
    table, which the planners ask first (pybullet deciding what it leaves open).
Every figure is the best of R tries (the machine is shared). Prints a Markdown table with the
machine and the command, a profile of the hot path, and writes the section "## Collision
checking" of docs/benchmarks.md (only that section).
"""

from __future__ import annotations

import argparse
import cProfile
import io
import math
import os
import pstats
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from kauthpy.collision.pybullet_world import PybulletWorld  # noqa: E402
from kauthpy.model.problem import load_problem  # noqa: E402

from docsection import DEMOS, command_line, corpus_missing, machine, publish  # noqa: E402  (sibling module)

SHARED = ROOT.parent / "shared"
MODELS = SHARED / "kautham-demos" / "demos" / "models"
DOCS = ROOT / "docs" / "benchmarks.md"
HEADING = "## Collision checking"
MAIN = "UR5/ur5_table.xml"
TABLE = "C-obstacle table"
PYBULLET = "kauthpy, pybullet only"   # PybulletWorld(compiled=False): without the compiled checker   # the checker variant of a robot that only translates (collision/cspace.py)
OTHERS = ("Cube-sPassage_R2/OMPL_RRTconnect_bigcube-s-passage_R2_0.05.xml",
          "coupledminicubes/OMPL_RRTStar_4minicubes-TwoObstacle.xml",
          "Tiago_warehouse/tiago_warehouse_counterABC_full.xml",
          "TX90_R6_mobileBase/OMPL_RRT_Staubli_R6_mobileBase_two_columns.xml",
          "chess/OMPL_RRTconnect_chess_ur3_gripper_2.xml")




def workloads(problem, n: int, seed: int = 1) -> dict[str, np.ndarray]:
    """Random states, and states along straight segments between random control vectors."""
    rng = np.random.default_rng(seed)
    p = problem.robot_controls.size
    random = np.array([problem.conf(c) for c in rng.random((n, p))])
    edges = []
    while len(edges) < n:
        a, b = rng.random((2, p))
        edges.extend(problem.conf(a + (b - a) * t) for t in np.linspace(0.0, 1.0, 50))
    return {"random": random, "edges": np.array(edges[:n])}


class NaiveChecker:
    """The textbook loop: one resetJointState per joint, one getClosestPoints per pair, first hit wins
    (on exact geometry: the world's exact copy of a robot whose pieces it simplified, the triangles
    of an obstacle part it checks as a convex body)."""

    def __init__(self, world: PybulletWorld):
        self.world = world
        p, cid = world._p, world._cid
        self.p, self.cid = p, cid
        self.robots = []
        obstacles = [b for b, (kind, _) in world._owner.items() if kind == "obstacle"]
        for rob in world._robots:
            links = rob.model.links
            pairs = [(rob.pyb(a), rob.pyb(b)) for b in range(2, len(links)) for a in range(b - 1)
                     if links[b].parent != a]
            self.robots.append((rob, pairs))
        self.obstacles = obstacles
        self.limit = world._limit
        self.exact = lambda body: world._exact_of.get(body, body)

    def is_valid(self, row) -> bool:
        p, cid, exact = self.p, self.cid, self.exact
        values = list(row)
        for rob, pairs in self.robots:
            s, body = rob.start, exact(rob.body)
            if rob.se3:
                p.resetBasePositionAndOrientation(body, values[s:s + 3], values[s + 3:s + 7], physicsClientId=cid)
            for j, c in zip(rob.joints, rob.columns):
                p.resetJointState(body, j, values[c], physicsClientId=cid)
        bodies = self.robots
        for i, (rob, pairs) in enumerate(bodies):
            body = exact(rob.body)
            for ob in self.obstacles:
                for la in [-1] + rob.index_of[1:]:
                    for pt in p.getClosestPoints(body, exact(ob), 0.0, la, -1, physicsClientId=cid):
                        if pt[8] <= self.limit(rob.body, ob, la, -1):
                            return False
            for other, _ in bodies[:i]:
                for pt in p.getClosestPoints(body, exact(other.body), 0.0, physicsClientId=cid):
                    if pt[8] <= self.limit(rob.body, other.body, pt[3], pt[4]):
                        return False
            for la, lb in pairs:
                for pt in p.getClosestPoints(body, body, 0.0, la, lb, physicsClientId=cid):
                    if pt[8] <= self.limit(rob.body, rob.body, la, lb):
                        return False
        return True


def table_checker(problem, world: PybulletWorld):
    """The planners' check of a robot that only translates: its C-obstacle table, pybullet where the
    table leaves a state open or the row is off its slice; None for other robots."""
    from kauthpy.motion.native import row_table
    from kauthpy.motion.space import Layout
    from kauthpy.planning import motion_problem
    mp = motion_problem(problem, world)
    rt = row_table(mp, Layout(mp.robots))
    if rt is None:
        return None
    free, cols, rest, is_valid = rt.free, rt.cols, rt.rest, world.is_valid

    def check(row) -> bool:
        v = free([row[c] for c in cols]) if all(row[i] == x for i, x in rest) else None
        return is_valid(row) if v is None else v
    return check


def rate(check, rows: np.ndarray, repeat: int) -> tuple[float, np.ndarray]:
    """Best checks/s over `repeat` passes, and the verdicts."""
    values = rows.tolist()
    best, verdicts = 0.0, None
    for _ in range(repeat):
        t0 = time.perf_counter()
        verdicts = [check(r) for r in values]
        best = max(best, len(values) / (time.perf_counter() - t0))
    return best, np.array(verdicts, dtype=bool)


def profile(world: PybulletWorld, rows: np.ndarray) -> list[tuple[str, float]]:
    """Share of the hot path's time per function (pybullet calls by name, the rest as Python)."""
    values = rows.tolist()
    prof = cProfile.Profile()
    prof.enable()
    for r in values:
        world.is_valid(r)
    prof.disable()
    stats = pstats.Stats(prof, stream=io.StringIO())
    total = sum(v[2] for v in stats.stats.values())         # tottime
    shares: dict[str, float] = {}
    for (_, _, name), v in stats.stats.items():
        label = f"pybullet.{name[len('<built-in method pybullet.'):-1]}" if "pybullet." in name else "Python"
        if "pybullet." in name:
            label = name.split("pybullet.")[1].rstrip(">")
            label = f"`{label}`"
        shares[label] = shares.get(label, 0.0) + v[2]
    return sorted(((k, v / total) for k, v in shares.items()), key=lambda kv: -kv[1])


class _Recorder:
    """Stands in for the pybullet module: records what every call returns, then replays the record."""

    def __init__(self, real):
        self.log: list = []
        for name in dir(real):
            attr = getattr(real, name)
            if name.startswith("_") or not callable(attr):
                continue
            setattr(self, name, self._recording(attr))

    def _recording(self, fn):
        log = self.log

        def call(*args, **kwargs):
            out = fn(*args, **kwargs)
            log.append(out)
            return out
        return call

    def replay(self) -> None:
        """From now on every call returns the next recorded answer (one cheap call each)."""
        answers = iter(self.log)

        def call(*args, **kwargs):
            return next(answers)
        for name in list(vars(self)):
            if name != "log":
                setattr(self, name, call)


def python_cost(problem, rows: np.ndarray, cache: Path) -> float:
    """µs of Python per is_valid: the same checks replayed with every pybullet call answered from a record."""
    values = rows.tolist()
    with PybulletWorld(problem, cache_dir=cache, compiled=False) as world:
        real = world._p
        rec = world._p = _Recorder(real)
        state = (list(world._hot), world._hot_rate, world._seen)
        t_miss, t_pass = world._t_miss, world._t_pass   # hot pairs always first: the same calls both times
        for r in values:
            world._t_miss, world._t_pass = 0.0, 1.0
            world.is_valid(r)
        world._hot[:], world._hot_rate, world._seen = state[0], state[1], state[2]
        world._t_miss, world._t_pass = 0.0, 1.0
        rec.replay()
        t0 = time.perf_counter()
        for r in values:
            world._t_miss, world._t_pass = 0.0, 1.0
            world.is_valid(r)
        spent = time.perf_counter() - t0
        world._p = real
        world._t_miss, world._t_pass = t_miss, t_pass
    return 1e6 * spent / len(values)


def measure(problem_name: str, n: int, repeat: int, naive: bool, cache: Path) -> dict:
    problem = load_problem(DEMOS / problem_name, models=(MODELS,))
    loads = workloads(problem, n)
    out = {"problem": problem_name, "free": {}, "rates": {}}
    with PybulletWorld(problem, cache_dir=cache) as world:
        alone = PybulletWorld(problem, cache_dir=cache, compiled=False)
        cold = PybulletWorld(problem, cache_dir=cache, compiled=False)
        cold.hot_pairs = 0
        checkers = {"kauthpy": world.is_valid, PYBULLET: alone.is_valid}
        if naive:
            checkers[f"{PYBULLET}, hot_pairs=0"] = cold.is_valid
            checkers["naive per-joint loop"] = NaiveChecker(cold).is_valid
        table = table_checker(problem, world)
        if table is not None:
            checkers[TABLE] = table
        verdicts = {}
        for load, rows in loads.items():
            for name, check in checkers.items():
                r, v = rate(check, rows, repeat)
                out["rates"][(name, load)] = r
                verdicts[(name, load)] = v
            out["free"][load] = float(verdicts[("kauthpy", load)].mean())
            for name in checkers:
                if not np.array_equal(verdicts[(name, load)], verdicts[("kauthpy", load)]):
                    d = int((verdicts[(name, load)] != verdicts[("kauthpy", load)]).sum())
                    out.setdefault("mismatch", []).append(f"{name} / {load}: {d} verdicts differ")
        out["compiled"] = world._fast is not None
        out["undecided"] = world.undecided / max(1, world.checks)
        out["profile"] = profile(alone, loads["random"])
        cold.close()
        alone.close()
    out["python_us"] = python_cost(problem, loads["random"], cache)
    return out


def section(main: dict, others: list[dict], command: str, n: int, repeat: int) -> str:
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else math.nan
    lines = [HEADING, "",
             f"Measured by `{command}` on {machine()} (load average before the run {load:.2f}; the "
             f"machine is shared: each figure is the best of {repeat} passes).", "",
             f"State checks per second on `{main['problem']}`: {n} random control vectors mapped "
             "through its control set (\"random\"), and "
             f"{n} states along 50-state straight segments between random control vectors (\"edges\", "
             "what a motion check asks). The same rows for every variant; all variants return the "
             "same verdicts." if not main.get("mismatch") else
             f"Verdicts differ: {'; '.join(main['mismatch'])}.", "",
             "| checker | random [checks/s] | edges [checks/s] |", "|---|---|---|"]
    names = sorted({k[0] for k in main["rates"]}, key=lambda s: (not s.startswith("kauthpy"), len(s)))
    for name in names:
        lines.append(f"| {name} | {main['rates'][(name, 'random')]:,.0f} | {main['rates'][(name, 'edges')]:,.0f} |")
    lines += ["", f"Collision-free share: random {main['free']['random']:.0%}, edges {main['free']['edges']:.0%}.",
              "", "`kauthpy` is the planners' check: the compiled checker (kauthpy/collision/csrc/: "
              "forward kinematics, bounding spheres, an AABB tree of the obstacle triangles and GJK on the "
              "exact convex pieces, one C call a row) decides every row but those within its band of "
              f"touching, which go to the pybullet world ({main['undecided']:.2%} of the rows here); "
              f"`{PYBULLET}` is that world alone (`PybulletWorld(compiled=False)`), the checker of "
              "kauthpy before it. Where the pybullet world's time goes (cProfile, random states, own time):",
              "", "| function | share |", "|---|---|"]
    lines += [f"| {k} | {v:.0%} |" for k, v in main["profile"][:6]]
    lines += ["", f"cProfile inflates the Python share: replayed with every pybullet call answered from a "
              f"record, the Python of a check (Conf row to joint values, the reset call's arguments, reading "
              f"the contact list) costs {main['python_us']:.1f} µs of the "
              f"{1e6 / main['rates'][(PYBULLET, 'random')]:.0f} µs a random check takes there; the rest is "
              "pybullet. A deep penetration is what costs: Bullet runs EPA for every penetrating convex–triangle "
              "and convex–convex pair, in `performCollisionDetection` as in the fresh `getClosestPoints` that "
              "re-tests the last colliding link pairs first (`hot_pairs`, 2 by default, queried first only "
              "while their recent hit rate times a detection pass's cost beats their misses' cost). "
              "Bullet's persistent contact manifolds keep points from earlier "
              "states (a point that moved along its normal is never dropped), so a reported point decides "
              "alone only when it is deep and new, i.e. its position on the static obstacle was not reported "
              "by the previous pass; the others get a fresh query (tests/test_collision_stale.py). The "
              "compiled checker needs none of that: it answers yes or no, stops at the first colliding pair "
              "(the last one first) and at the first separating plane of a pair (GJK), and has no contact "
              "cache to go stale."]
    if others:
        lines += ["", "Other corpus problems (random / edges; share collision-free):", "",
                  "| problem | checker | random [checks/s] | edges [checks/s] | free (random) |",
                  "|---|---|---|---|---|"]
        for o in others:
            for name in ("kauthpy", PYBULLET, TABLE):
                if (name, "random") in o["rates"]:
                    lines.append(f"| `{o['problem']}` | {name} | {o['rates'][(name, 'random')]:,.0f} | "
                                 f"{o['rates'][(name, 'edges')]:,.0f} | {o['free']['random']:.0%} |")
        wrong = [m for o in others for m in o.get("mismatch", [])]
        lines += ["", "Verdicts differ: " + "; ".join(wrong) + "." if wrong else
                  "Every variant gave the same verdicts as `kauthpy` on every problem. The C-obstacle "
                  "table is what the planners ask first for a robot that only translates (README, "
                  "Collision verdicts), in front of `kauthpy`'s check; it leaves a state to that check "
                  "within 1e-5 of a C-obstacle's boundary."]
    lines.append("")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--states", type=int, default=3000, help="states per workload (default 3000)")
    ap.add_argument("--repeat", type=int, default=5, help="passes per figure, the best is kept (default 5)")
    ap.add_argument("--no-docs", action="store_true", help="do not update docs/benchmarks.md")
    ap.add_argument("--no-others", action="store_true", help="only UR5, not the other corpus problems")
    args = ap.parse_args(argv)
    if corpus_missing(DEMOS / MAIN):
        return 2
    command = command_line("collision_rate.py", argv)
    with tempfile.TemporaryDirectory() as tmp:
        cache = Path(tmp)
        main_row = measure(MAIN, args.states, args.repeat, True, cache)
        others = [] if args.no_others else [
            measure(p, min(args.states, 1000), max(1, args.repeat // 2), False, cache) for p in OTHERS]
    text = section(main_row, others, command, args.states, args.repeat)
    return publish(HEADING, text, args.no_docs)


if __name__ == "__main__":
    raise SystemExit(main())
