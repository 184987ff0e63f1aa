"""The seed's two bartender benchmark studies (seed §4.3): run them, check the stage-2 pick, document them.

    python benchmarks/bartender_studies.py [-o /tmp/bartender_studies] [--jobs 2] [--no-run] [--no-docs]

Runs `kauthpy benchmark problems/bar/benchmark_{move,approach}.xml -o OUT/<study> --seed 1 --jobs 2`
(stage 1: the sweeps, 10 runs; stage 2: the best two of stage 1 over 30 runs), rebuilds the reports,
applies the selection rule (RULE) to stage 1 and checks that stage 2 of each file holds what it
picks, copies the plots to docs/img/ and writes the section "## Bartender studies (seed §4.3)" of
docs/benchmarks.md. Results stay outside the repository (OUT). Run it under the CPU lock:
`flock -x /tmp/kauthpy-cpu.lock python benchmarks/bartender_studies.py`.
"""

from __future__ import annotations

import argparse
import json
import os
import sqlite3
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from kauthpy.bench.report import build_report, summary_table  # noqa: E402
from kauthpy.fileio import atomic_write_text  # noqa: E402

from docsection import machine, write_section  # noqa: E402  (sibling module)

HEADING = "## Bartender studies (seed §4.3)"
STUDIES = ("move", "approach")
IMG = ROOT / "docs" / "img"
MAX_PNG = 150_000
SEED_PICK = "RRTConnect[Range=1]"      # the seed's conclusion (its Table 7), kept in stage 2 as a reference
RULE = ("per planner (the 16 PRM sampler x DistanceThreshold configurations count as one planner), the best "
        "configuration is the one with the highest success rate, then the shortest median path length, then "
        "the fewest median collision checks, then the first in file order; the two planners whose best "
        "configurations rank highest by the same key go to stage 2, with the seed's pick "
        f"{SEED_PICK} added as a reference when it is not one of them")


def run_study(study: str, out: Path, jobs: int) -> float:
    """Run one study's benchmark file into out/<study>; its wall time in seconds."""
    cmd = ["kauthpy", "benchmark", str(ROOT / "problems" / "bar" / f"benchmark_{study}.xml"),
           "-o", str(out / study), "--seed", "1", "--jobs", str(jobs), "--no-progress"]
    t0 = time.monotonic()
    if subprocess.run(cmd, cwd=ROOT).returncode:
        sys.exit(f"bartender_studies: '{' '.join(cmd)}' failed (its message is above)")
    return time.monotonic() - t0


def _checks(db: Path, experiment: int) -> dict[str, float]:
    """Median collision checks per planner name in one experiment (0-based index)."""
    con = sqlite3.connect(db)
    try:
        rows = con.execute("SELECT p.name, r.collision_checks FROM runs r JOIN plannerConfigs p ON "
                           "p.id = r.plannerid JOIN experiments e ON e.id = r.experimentid "
                           "WHERE e.experiment_index = ?", (experiment,)).fetchall()
    finally:
        con.close()
    by: dict[str, list[int]] = {}
    for name, c in rows:
        if c is not None:
            by.setdefault(name, []).append(c)
    return {k: statistics.median(v) for k, v in by.items()}


def _key(p, checks: dict[str, float], order: int) -> tuple:
    inf = float("inf")
    length = p.length.median if p.length.n else inf
    return (-p.solved_pct, round(length, 3), checks.get(p.name, inf), order)


def pick_best_two(summary, db: Path) -> list[str]:
    """The labels of stage 1's best configurations of its two best planners (RULE)."""
    checks = _checks(db, summary.index)
    keys = {p.label: _key(p, checks, i) for i, p in enumerate(summary.planners)}
    best: dict[str, object] = {}
    for p in summary.planners:
        if p.alias not in best or keys[p.label] < keys[best[p.alias].label]:
            best[p.alias] = p
    ranked = sorted(best.values(), key=lambda p: keys[p.label])
    return [p.label for p in ranked[:2]]


def copy_plots(report, study: str) -> list[Path]:
    """Copy the report's PNGs to docs/img/bartender_<study>_<plot>.png as 128-colour palette PNGs."""
    from PIL import Image

    IMG.mkdir(parents=True, exist_ok=True)
    out = []
    for src in report.plots:
        dst = IMG / f"bartender_{study}_{src.name}"
        tmp = dst.with_suffix(".tmp.png")
        Image.open(src).convert("RGB").quantize(128).save(tmp, optimize=True)
        os.replace(tmp, dst)                 # atomic: never a half-written image in docs/
        if dst.stat().st_size > MAX_PNG:
            print(f"warning: {dst} is {dst.stat().st_size} bytes (> {MAX_PNG})")
        out.append(dst)
    return out


def _md_table(s) -> list[str]:
    lines = [f"*{s.name}*: maxTime {s.time_limit:g} s, {s.run_count} runs per configuration", "",
             "| configuration | runs | solved | time [s]: median [q1, q3] | length: median [q1, q3] |",
             "|---|---|---|---|---|"]
    for p in s.planners:
        lines.append(f"| {p.label} | {p.runs} | {p.solved_pct:.0f}% | {p.time.text()} | {p.length.text()} |")
    return lines + [""]


def _by_label(s) -> dict:
    return {p.label: p for p in s.planners}


def unsolved(db: Path, experiment: int) -> list[tuple[str, str]]:
    """(configuration, why) of every unsolved run of one experiment: timeout, failed re-validation, ..."""
    con = sqlite3.connect(db)
    try:
        rows = con.execute("SELECT p.name, r.status, r.correct_solution FROM runs r JOIN plannerConfigs p ON "
                           "p.id = r.plannerid JOIN experiments e ON e.id = r.experimentid WHERE "
                           "e.experiment_index = ? AND NOT r.solved ORDER BY p.id, r.run_index",
                           (experiment,)).fetchall()
    finally:
        con.close()
    why = {4: "timeout", 6: "exact, but failed the re-validation", 7: "crash", 5: "approximate"}
    return [(name.removeprefix("geometric_"), why.get(status, f"status {status}")) for name, status, _ in rows]


def _ms(v: float) -> str:
    return f"{1000 * v:.1f} ms" if v < 1 else f"{v:.2f} s"


def _fmt(p) -> str:
    solved = "" if p.solved == p.runs else f"{p.solved}/{p.runs} solved, "
    return f"{p.point or p.label} {solved}{_ms(p.time.median)}, length {p.length.median:.3f}"


def _fails(fails: list[tuple[str, str]]) -> str:
    if not fails:
        return "every run solved"
    counts: dict[tuple[str, str], int] = {}
    for f in fails:
        counts[f] = counts.get(f, 0) + 1
    return "unsolved: " + "; ".join(f"{lab} {n} × {why}" for (lab, why), n in counts.items())


def _straight(p, length: float) -> str:
    n = sum(1 for v in p.lengths if abs(v - length) < 1e-6)
    return f"{n}/{p.runs}"


def reading(sums, picked: list[str], fails: list[list[tuple[str, str]]], checks: list[dict]) -> list[str]:
    """The short reading of one study, numbers from its results."""
    sweep = _by_label(sums[0])
    prm = [p for p in sums[0].planners if p.alias == "PRM"]
    prm_len = sorted({round(p.length.median, 4) for p in prm if p.length.n})
    prm_checks = sorted({checks[0].get(p.name) for p in prm})
    prm_ok = sum(p.solved for p in prm), sum(p.runs for p in prm)
    straight = prm[0].length.median
    rc = [sweep[f"RRTConnect[Range={r}]"] for r in ("0.5", "1", "1.5", "2")]
    lz = [sweep[f"LazyRRT[Range={r}]"] for r in ("1", "5", "10", "15")]
    ref = " (with the seed's pick as a reference)" if SEED_PICK not in picked else ""
    same = ("and the same median collision checks" if len(prm_checks) == 1 else
            f"and median collision checks {', '.join(f'{c:g}' for c in prm_checks)}")
    out = [
        f"PRM: {prm_ok[0]} of {prm_ok[1]} runs solved, with median path length "
        f"{', '.join(f'{v:g}' for v in prm_len)} (the straight motion) {same} ({prm_checks[0]:g}). The "
        "start and the goal are the first two milestones. The straight motion between them is free and "
        "shorter than every DistanceThreshold of the sweep, so the first connection solves. Sampler and "
        "threshold never come into play; the 16 median times "
        f"({_ms(min(p.time.median for p in prm))}–{_ms(max(p.time.median for p in prm))}) differ by noise.",
        "RRTConnect, median time, length and collision checks: " + "; ".join(
            f"{_fmt(p)}, {checks[0].get(p.name, 0):g} checks" for p in rc) + ".",
        "LazyRRT: " + "; ".join(f"{_fmt(p)}, straight path in {_straight(p, straight)} runs" for p in lz) + ".",
        f"Stage 1: {_fails(fails[0])}.",
        f"Stage 2, the rule's pick {' and '.join(picked)}{ref}, 30 runs: "
        + "; ".join(f"{p.label} {_fmt(p).split(' ', 1)[1]}" for p in sums[1].planners)
        + f"; {_fails(fails[1])}.",
    ]
    if any("re-validation" in why for f in fails for _, why in f):
        out.append("A run whose path fails kauthpy's independent re-validation counts as unsolved: the "
                   "planner's own edge checks missed a collision that the finer re-validation found.")
    return out


def conclusion(results: dict) -> str:
    """The comparison with the seed's conclusion, numbers from both studies."""
    mv, ap = (_by_label(results[s][0][0]) for s in STUDIES)
    ap_checks = results["approach"][2][0]
    straight = mv["PRM[Sampler=random,DistanceThreshold=20]"].length.median
    rc = [mv[f"RRTConnect[Range={r}]"] for r in ("0.5", "1", "1.5", "2")]
    longer = [100 * (p.length.median / straight - 1) for p in rc]
    a05, a1 = ap["RRTConnect[Range=0.5]"], ap["RRTConnect[Range=1]"]

    def n_straight(alias: str, by: dict) -> str:
        ps = [p for p in by.values() if p.alias == alias]
        ref = next(p for p in by.values() if p.alias == "PRM").length.median
        return f"{sum(1 for p in ps for v in p.lengths if abs(v - ref) < 1e-6)} of {sum(p.runs for p in ps)}"

    return (
        "**Compared with the seed.** In the seed's runs the PRMs were slow, and RRTConnect at Range 1 was "
        "the fastest planner with the simplest paths for the Move; for the Approach the seed found the "
        "same. In our bar both queries have a free straight motion, so the planners that try the direct "
        "connection win. PRM (any sampler, any threshold) returns exactly the straight path every time, in "
        f"milliseconds. In the sweeps, LazyRRT returns it in {n_straight('LazyRRT', mv)} runs on the Move "
        f"and {n_straight('LazyRRT', ap)} on the Approach, RRTConnect in {n_straight('RRTConnect', mv)} and "
        f"{n_straight('RRTConnect', ap)}: its trees take Range-long steps, and _Simplify Solution is 0. "
        "On the Move its median path is "
        f"{min(longer):.0f}–{max(longer):.0f}% longer than the straight one over the four Ranges. It is "
        "as fast as the others there (tens of milliseconds), whatever the Range. On the Approach, Range 1 "
        f"(the seed's choice) is {a1.time.median / a05.time.median:.0f} times slower than Range 0.5 "
        f"({_ms(a1.time.median)} against {_ms(a05.time.median)}), with "
        f"{ap_checks.get(a1.name, 0) / max(1, ap_checks.get(a05.name, 1)):.0f} times the collision checks "
        f"and a path {a1.length.median / a05.length.median:.1f} times as long. So the seed's conclusion "
        "does not carry over as the best choice here. For the base it does no harm: every run solves in "
        "tens of milliseconds. For the arm, a shorter Range (0.5) is clearly better. The seed's sweep "
        "values are meaningful for RRTConnect only; in our metric the PRM thresholds and LazyRRT's long "
        "Ranges are not (see Units, above). These queries are easy, and the study says nothing about the "
        "harder moves of the bartender. Of the ten Moves of the tampconfig, only TABLE1 → TABLE2 has its "
        "straight motion blocked.")


def section(results: dict, command: str, walls: dict, picks: dict, checks_ok: dict, fails: dict) -> str:
    """The docs/benchmarks.md section."""
    lines = [HEADING, "",
             f"Measured by `flock -x /tmp/kauthpy-cpu.lock {command}` on {machine()} (a shared machine). "
             "For each study it runs", "",
             "    " + "\n    ".join(f"kauthpy benchmark problems/bar/benchmark_{s}.xml -o OUT/{s} --seed 1 --jobs 2"
                                   for s in STUDIES),
             "", "and rebuilds the report as `kauthpy benchmark report OUT/<study>` does. Wall time of each "
             "benchmark command: " + ", ".join(f"{s} {walls[s]:.0f} s" for s in STUDIES if s in walls)
             + " (330 runs each).", "",
             "The seed (the robotic bartender report, §4.3) benchmarked the *Move* of the base between HOME "
             "and a point, and the left arm's *Approach_section*. It ran PRM with four samplers × "
             "DistanceThreshold 20, 30, 40, 50, RRTConnect with Range 0.5, 1, 1.5, 2 and LazyRRT with Range "
             "1, 5, 10, 15, 10 runs each with a 120 s limit, then its best two over 30 runs. It concluded "
             "RRTConnect, Range 1, for every motion of the bartender. Our files are "
             "`problems/bar/benchmark_move.xml` (query: the Move HOME → SHELF of `tampconfigs/bartender.xml`, "
             "base controls x, y, yaw) and `problems/bar/benchmark_approach.xml` (the Approach_section "
             "LEFT-HAND SHELF_1: the left arm's six joints from the retracted pose to the open gripper "
             "around glass1, base at SHELF). Both studies run all three planners; the seed's Approach study "
             "ran only the two RRTs. The planner files `problems/bar/bench_<study>_<planner>.xml` carry the "
             "seed's fixed parameters (PRM: BounceDistanceThreshold 5, BounceSteps 10, MaxNearestNeighbors "
             "5, MinExpandTime 5, MinGrowTime 5; all: _Simplify Solution 0, so lengths are the planners' raw "
             "paths). maxTime is 10 s instead of 120 s, because every run that solves does so in under 2 s "
             "here, and 10 s bounds the cost of a run that does not.", "",
             f"Selection rule for stage 2: {RULE}. Solve time is not in the rule. At these magnitudes "
             "(milliseconds) it is machine noise, while collision checks measure the same work "
             "deterministically under `--seed`. Stage 2 of each file was filled in from a first run of "
             "the sweep. This script applies the rule again to the stage 1 it has just run and checks that "
             "stage 2 holds the same configurations: "
             + ", ".join(f"{s} {'yes' if checks_ok[s] else 'NO (the rule now picks ' + ', '.join(picks[s]) + ')'}"
                         for s in STUDIES if s in checks_ok) + ".", "",
             "Units: the planning space is in metres and radians. OMPL's metric adds the base position in "
             "metres and the SO(3) arc, which is half the yaw angle, and the joint angles in radians. The "
             "Move's start and goal are 2.87 apart (2.08 m and a 90° turn), the Approach's 1.28 (six "
             "joints). The seed's values are kept, but in our metric only RRTConnect's Range 0.5–2 makes "
             "a meaningful sweep. Every DistanceThreshold from 20 to 50 exceeds the largest distance "
             "between two states of either query (about 8 for the base, 15.4 for six joints of ±π), so "
             "the PRM threshold filters nothing. LazyRRT's Range 5–15 exceeds both start–goal distances, "
             "so one goal-biased step can reach the goal.", ""]
    for s in STUDIES:
        if s not in results:
            continue
        sums, plots, _ = results[s]
        title = {"move": "Move HOME → SHELF (base)", "approach": "Approach_section, left arm, SHELF_1"}[s]
        lines += [f"### {title}", ""]
        for e in sums:
            lines += _md_table(e)
        names = {p.name for p in plots}
        for e in sums:
            row = [f"![{e.name}: {kind}](img/bartender_{s}_{e.slug}_{kind}.png)"
                   for kind in ("time", "length", "solved") if f"bartender_{s}_{e.slug}_{kind}.png" in names]
            lines += [" ".join(row), ""]
        lines += ["Reading:", ""] + [f"* {x}" for x in reading(sums, picks[s], fails[s], results[s][2])] + [""]
    if all(s in results for s in STUDIES):
        lines += [conclusion(results), ""]
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-o", "--out", default="/tmp/bartender_studies", help="results folder (outside the repo)")
    ap.add_argument("--jobs", type=int, default=2, help="parallel runs (default 2)")
    ap.add_argument("--no-run", action="store_true", help="only rebuild reports and docs from OUT")
    ap.add_argument("--no-docs", action="store_true", help="print only; leave docs/ alone")
    args = ap.parse_args(argv)
    out = Path(args.out)
    walls, results, picks, ok, fails = {}, {}, {}, {}, {}
    wall_file = out / "wall_times.json"
    if not args.no_run and any((out / s).exists() for s in STUDIES):
        sys.exit(f"bartender_studies: {out} already holds results (a rerun would resume them and time "
                 "nothing); give another -o, or --no-run to rebuild the docs from them")
    if args.no_run and wall_file.exists():
        walls = json.loads(wall_file.read_text())
    for s in STUDIES:
        if not args.no_run:
            walls[s] = run_study(s, out, args.jobs)
            atomic_write_text(wall_file, json.dumps(walls), force=True)
        rep = build_report(out / s)
        print(summary_table(rep.summaries))
        picks[s] = pick_best_two(rep.summaries[0], rep.database)
        stage2 = [p.label for p in rep.summaries[1].planners]
        ok[s] = all(lab in stage2 for lab in picks[s])
        print(f"{s}: the rule picks {picks[s]}; stage 2 holds {stage2}: {'ok' if ok[s] else 'MISMATCH'}")
        fails[s] = [unsolved(rep.database, e.index) for e in rep.summaries]
        plots = copy_plots(rep, s) if not args.no_docs else [IMG / f"bartender_{s}_{p.name}" for p in rep.plots]
        results[s] = (rep.summaries, plots, [_checks(rep.database, e.index) for e in rep.summaries])
    command = "python benchmarks/bartender_studies.py" + (f" --jobs {args.jobs}" if args.jobs != 2 else "")
    text = section(results, command, walls, picks, ok, fails)
    if not args.no_docs:
        write_section(HEADING, text)
        print(f"wrote the '{HEADING}' section of docs/benchmarks.md")
    else:
        print(text)
    return 0 if all(ok.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
