"""The compiled checker against pybullet alone: agreement on every decided row, and the speed-up.

    python benchmarks/fastcheck_agreement.py [--states N] [--touch T] [--no-docs] [PROBLEM ...]

For every problem of Kautham's corpus (../shared; or the ones named, relative to OMPL_geo_demos/)
whose world the compiled checker serves: N random Conf rows from the problem's control set, and
rows on both sides of the pybullet world's own free/colliding boundary (bisected to 2^-30 of a
segment between a free and a colliding random control vector: the hardest rows there are).  Each
row is decided by `CompiledChecker.verdict` and by a `PybulletWorld(compiled=False)`.  A row the
compiled checker decides must get pybullet's verdict; "undecided" rows go to pybullet in the world.
--touch T compares the two at a clearance of T metres (both worlds built with touch=T).
Writes the section "## Compiled collision checker" of docs/benchmarks.md (only that section).
"""

from __future__ import annotations

import argparse
import sys
import time
import warnings
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from kauthpy.collision.pybullet_world import PybulletWorld  # noqa: E402
from kauthpy.errors import KauthpyError  # noqa: E402
from kauthpy.model.problem import load_problem  # noqa: E402

from docsection import DEMOS, command_line, corpus_missing, machine, publish  # noqa: E402  (sibling module)

HEADING = "## Compiled collision checker"


def boundary_rows(problem, world, rng, pairs: int) -> list[np.ndarray]:
    """Rows on both sides of the world's free/colliding boundary (bisected segments)."""
    n = len(problem.robot_controls.names)
    out = []
    for _ in range(pairs):
        a, b = rng.random(n), rng.random(n)
        va = world.is_valid(problem.conf(a))
        if va == world.is_valid(problem.conf(b)):
            continue
        for _ in range(30):
            m = (a + b) / 2
            if world.is_valid(problem.conf(m)) == va:
                a = m
            else:
                b = m
        out += [problem.conf(a), problem.conf(b)]
    return out


def measure(name: str, states: int, touch: float = 0.0) -> dict | None:
    """Agreement and per-row times of one problem, or None when the compiled checker is not used."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        problem = load_problem(DEMOS / name)
    fast = PybulletWorld(problem, touch=touch)
    slow = PybulletWorld(problem, touch=touch, compiled=False)
    try:
        checker = fast._fast
        if checker is None:
            return None
        rng = np.random.default_rng(0)
        n = len(problem.robot_controls.names)
        random = [problem.conf(rng.random(n)) for _ in range(states)]
        edge = boundary_rows(problem, slow, rng, states // 4)
        rows = [list(map(float, r)) for r in random + edge]
        t0 = time.perf_counter()
        codes = [checker.verdict(r) for r in rows]
        t_fast = (time.perf_counter() - t0) / len(rows)
        t0 = time.perf_counter()
        truth = [slow.is_valid(r) for r in rows]
        t_slow = (time.perf_counter() - t0) / len(rows)
        undecided = sum(c < 0 for c in codes)
        wrong = sum(c >= 0 and (c == 1) != t for c, t in zip(codes, truth))
        undecided_random = sum(c < 0 for c in codes[:len(random)])
        return dict(name=name, rows=len(rows), boundary=len(edge), wrong=wrong, undecided=undecided,
                    undecided_random=undecided_random, t_fast=t_fast, t_slow=t_slow,
                    eps=checker.eps, stats=checker.stats())
    finally:
        fast.close()
        slow.close()


def corpus() -> list[str]:
    """The corpus problem files kauthpy loads."""
    out = []
    for path in sorted(DEMOS.glob("*/*.xml")):
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                load_problem(path)
        except KauthpyError:
            continue
        out.append(str(path.relative_to(DEMOS)))
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("problems", nargs="*", help="problem files relative to OMPL_geo_demos/ (default: all)")
    ap.add_argument("--states", type=int, default=400, help="random rows per problem (default 400)")
    ap.add_argument("--touch", type=float, default=0.0, help="the clearance of both worlds, metres (default 0)")
    ap.add_argument("--no-docs", action="store_true", help="print only; leave docs/benchmarks.md alone")
    args = ap.parse_args(argv)
    if corpus_missing():
        return 2
    names = args.problems or corpus()
    lines = [HEADING, "",
             f"Machine: {machine()}. Command: `{command_line('fastcheck_agreement.py', argv)}`.", "",
             "Every row decided by the compiled checker (kauthpy/collision/csrc/) against the "
             "pybullet world alone (`PybulletWorld(compiled=False)`), on random rows and on rows bisected "
             "to the pybullet world's own free/colliding boundary; an undecided row (within the band "
             "of touching) is the pybullet world's to decide. Times are per row, this process alone.", "",
             "| problem | rows (boundary) | band (m) | disagree | undecided: random / boundary | "
             "compiled µs | pybullet µs | speed-up |",
             "|---|---|---|---|---|---|---|---|"]
    total_wrong = 0
    for name in names:
        got = measure(name, args.states, args.touch)
        if got is None:
            lines.append(f"| {name} | — | — | — | compiled checker not used (an attached obstacle) | — | — | — |")
            continue
        total_wrong += got["wrong"]
        ub = got["undecided"] - got["undecided_random"]
        lines.append(f"| {name} | {got['rows']} ({got['boundary']}) | {got['eps']:.1e} | {got['wrong']} | "
                     f"{got['undecided_random']} / {ub} | {got['t_fast'] * 1e6:.1f} | "
                     f"{got['t_slow'] * 1e6:.1f} | {got['t_slow'] / got['t_fast']:.1f}× |")
        print(lines[-1], flush=True)
    lines += ["", f"Disagreements in all: {total_wrong}."]
    publish(HEADING, "\n".join(lines) + "\n", args.no_docs)
    return 1 if total_wrong else 0


if __name__ == "__main__":
    sys.exit(main())
