"""The seed's two bartender benchmark studies (seed §4.3): run them, check the stage-2 pick, document them.

    python benchmarks/bartender_studies.py [-o /tmp/bartender_studies] [--jobs 2] [--no-run] [--no-docs]

Runs `kauthpy benchmark problems/bar/benchmark_{move,approach}.xml -o OUT/<study> --seed 1 --jobs 2`
(stage 1: the sweeps, 10 runs; stage 2: the best two of stage 1 over 30 runs), rebuilds the reports,
applies the selection rule (RULE) to stage 1 and checks that stage 2 of each file holds what it
picks, checks each query's straight motion for collisions, copies the plots to docs/img/ (and
removes bartender plots no longer referenced) and writes the section "## Bartender studies (seed
§4.3)" of docs/benchmarks.md. Results stay outside the repository (OUT). Run it under the CPU lock:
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
BAR = ROOT / "problems" / "bar"
STEPS = 200                           # segments of the straight motion checked by straight_motion()
IMG = ROOT / "docs" / "img"
MAX_PNG = 150_000
SEED_PICK = "RRTConnect[Range=1]"      # the seed's conclusion (its Table 7), kept in stage 2 as a reference
RULE = ("per planner (the 16 PRM sampler x DistanceThreshold configurations count as one planner), the best "
        "configuration is the one with the highest success rate, then the shortest median path length, then "
        "the fewest median collision checks, then the first in file order; the two planners whose best "
        "configurations rank highest by the same key go to stage 2, with the seed's pick "
        f"{SEED_PICK} added as a reference when it is not one of them")


def straight_motion(study: str) -> dict:
    """The study query's straight motion (controls linear from Init to Goal): its length and its collisions."""
    import math

    import numpy as np

    from kauthpy.collision.pybullet_world import PybulletWorld
    from kauthpy.formats.problem_xml import parse_problem
    from kauthpy.model.problem import load_problem

    file = BAR / f"bench_{study}_rrtconnect.xml"
    q = {kind: np.array(v) for kind, v, _ in parse_problem(file).query.samples}
    problem = load_problem(file)
    rc = problem.robot_controls
    a, b = (rc.conf(rc.check(q[k], f"{file.name}: {k}")) for k in ("init", "goal"))
    # the planning metric: base position (m) + SO(3) arc (half the turn) + joint angles (rad)
    metres, arc = float(np.linalg.norm(b[:3] - a[:3])), math.acos(min(1.0, abs(float(np.dot(a[3:7], b[3:7])))))
    length = metres + arc + float(np.linalg.norm(b[7:] - a[7:]))
    hits, obstacles = [], set()
    with PybulletWorld(problem) as world:
        for i in range(STEPS + 1):
            c = q["init"] + (q["goal"] - q["init"]) * i / STEPS
            conf = rc.conf(c)
            rep = world.check(conf)
            if not rep.collision_free:
                hits.append(conf[:2])
                obstacles |= {k.other for k in rep.contacts}
    return {"length": length, "metres": metres, "turn": math.degrees(2 * arc), "states": STEPS + 1,
            "colliding": len(hits), "obstacles": sorted(obstacles),
            "first": hits[0] if hits else None, "last": hits[-1] if hits else None}


def max_solved_time(db: Path) -> float:
    """The longest solve time of a solved run in a results database."""
    con = sqlite3.connect(db)
    try:
        return con.execute("SELECT max(time) FROM runs WHERE solved").fetchone()[0] or 0.0
    finally:
        con.close()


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


def _stage2(sums, picked: list[str], fails) -> str:
    ref = " (with the seed's pick as a reference)" if SEED_PICK not in picked else ""
    return (f"Stage 2, the rule's pick {' and '.join(picked)}{ref}, 30 runs: "
            + "; ".join(f"{p.label} {_fmt(p).split(' ', 1)[1]}" for p in sums[1].planners)
            + f"; {_fails(fails[1])}.")


def _revalidation_note(fails) -> list[str]:
    if any("re-validation" in why for f in fails for _, why in f):
        return ["A run whose path fails kauthpy's independent re-validation counts as unsolved: the "
                "planner's own edge checks missed a collision that the finer re-validation found."]
    return []


def _span(values, fmt=lambda v: f"{v:.3f}") -> str:
    lo, hi = min(values), max(values)
    return fmt(lo) if fmt(lo) == fmt(hi) else f"{fmt(lo)}–{fmt(hi)}"


def reading_move(sums, picked: list[str], fails, checks: list[dict], straight: dict) -> list[str]:
    """The short reading of the Move study (straight motion blocked), numbers from its results."""
    sweep = _by_label(sums[0])
    prm = [p for p in sums[0].planners if p.alias == "PRM"]
    samplers = {}
    for p in prm:
        samplers.setdefault(p.label.split("Sampler=")[1].split(",")[0], []).append(p)
    med = {s: statistics.median(p.time.median for p in ps) for s, ps in samplers.items()}
    fast, slow = min(med, key=med.get), max(med, key=med.get)
    shortest = min(v for e in sums for p in e.planners for v in p.lengths)
    first, last = (f"({v[0]:.2f}, {v[1]:.2f})" for v in (straight["first"], straight["last"]))
    rc = [sweep[f"RRTConnect[Range={r}]"] for r in ("0.5", "1", "1.5", "2")]
    lz = [sweep[f"LazyRRT[Range={r}]"] for r in ("1", "5", "10", "15")]
    return [
        f"The straight motion (x, y and yaw linear from HOME to TABLE1-EAST) is blocked: {straight['colliding']} "
        f"of its {straight['states']} evenly spaced states collide with {', '.join(straight['obstacles'])}, the "
        f"base centre from {first} to {last}. Its length, {straight['length']:.3f}, bounds every path length "
        f"from below; the shortest path of any run is {shortest:.3f}.",
        f"PRM: {sum(p.solved for p in prm)} of {sum(p.runs for p in prm)} runs solved. Per sampler, over its four "
        "thresholds, median length, median time and median collision checks: " + "; ".join(
            f"{s} {_span([p.length.median for p in ps])}, {_span([p.time.median for p in ps], _ms)}, "
            f"{_span([checks[0].get(p.name, 0) for p in ps], lambda v: f'{v:g}')}" for s, ps in samplers.items())
        + ". DistanceThreshold filters nothing here (see Units), so the four configurations of a sampler are "
        "the same planner, and their spread is what a 10-run median varies by. The samplers' length ranges "
        f"overlap; the sampler shows in the cost: {fast} is the fastest ({_ms(med[fast])}, median of its four "
        f"median times), {slow} the "
        f"slowest ({_ms(med[slow])}).",
        _rrtconnect_line(rc, checks),
        "LazyRRT: " + "; ".join(f"{_fmt(p)}, {checks[0].get(p.name, 0):g} checks" for p in lz) + ".",
    ] + _stages(sums, picked, fails)


def reading_approach(sums, picked: list[str], fails, checks: list[dict], straight: dict) -> list[str]:
    """The short reading of the Approach study (straight motion free), numbers from its results."""
    sweep = _by_label(sums[0])
    prm = [p for p in sums[0].planners if p.alias == "PRM"]
    prm_len = sorted({round(p.length.median, 4) for p in prm if p.length.n})
    prm_checks = sorted({checks[0].get(p.name) for p in prm})
    prm_ok = sum(p.solved for p in prm), sum(p.runs for p in prm)
    line = straight["length"]
    rc = [sweep[f"RRTConnect[Range={r}]"] for r in ("0.5", "1", "1.5", "2")]
    lz = [sweep[f"LazyRRT[Range={r}]"] for r in ("1", "5", "10", "15")]
    same = ("and the same median collision checks" if len(prm_checks) == 1 else
            f"and median collision checks {', '.join(f'{c:g}' for c in prm_checks)}")
    return [
        (f"The straight motion (the six joints linear) is free: none of its {straight['states']} evenly spaced "
         f"states collides; its length is {line:.4f}." if not straight["colliding"] else
         f"WARNING: {straight['colliding']} states of the straight motion collide; the reading below assumes "
         "it is free."),
        f"PRM: {prm_ok[0]} of {prm_ok[1]} runs solved, with median path length "
        f"{', '.join(f'{v:g}' for v in prm_len)} (the straight motion) {same} ({prm_checks[0]:g}). The "
        "start and the goal are the first two milestones. The straight motion between them is free and "
        "shorter than every DistanceThreshold of the sweep, so the first connection solves. Sampler and "
        "threshold never come into play; the 16 median times "
        f"({_ms(min(p.time.median for p in prm))}–{_ms(max(p.time.median for p in prm))}) differ by noise.",
        _rrtconnect_line(rc, checks),
        "LazyRRT: " + "; ".join(f"{_fmt(p)}, straight path in {_straight(p, line)} runs" for p in lz) + ".",
    ] + _stages(sums, picked, fails)


def _rrtconnect_line(rc, checks: list[dict]) -> str:
    """The readings' RRTConnect sentence: median time, length and collision checks per Range."""
    return "RRTConnect, median time, length and collision checks: " + "; ".join(
        f"{_fmt(p)}, {checks[0].get(p.name, 0):g} checks" for p in rc) + "."


def _stages(sums, picked: list[str], fails) -> list[str]:
    """The readings' closing sentences: stage 1 failures, stage 2 and the re-validation note."""
    return [f"Stage 1: {_fails(fails[0])}.", _stage2(sums, picked, fails)] + _revalidation_note(fails)


def _pvalue(a, b) -> float:
    """Two-sided Mann-Whitney U p-value of two samples."""
    from scipy.stats import mannwhitneyu

    return float(mannwhitneyu(a, b, alternative="two-sided").pvalue)


def _versus(p, o) -> tuple[str, int, int]:
    """How p's 30 runs compare with o's: the text and, for length and time, +1 / -1 when p is significantly
    better / worse (Mann-Whitney, 5%), else 0."""
    lp, lo, tp, to = p.length.median, o.length.median, p.time.median, o.time.median
    pl, pt = _pvalue(p.lengths, o.lengths), _pvalue(p.times, o.times)
    text = (f"{p.label}'s median path, {lp:.3f} [{p.length.q1:.3f}, {p.length.q3:.3f}], is "
            f"{100 * abs(lp / lo - 1):.0f}% {'shorter' if lp < lo else 'longer'} than {o.label}'s, {lo:.3f} "
            f"[{o.length.q1:.3f}, {o.length.q3:.3f}] (Mann–Whitney p = {pl:.2g}), in "
            f"{100 * abs(tp / to - 1):.0f}% {'less' if tp < to else 'more'} median time ({_ms(tp)} against "
            f"{_ms(to)}, p = {pt:.2g})")
    sign = lambda better, pv: 0 if pv >= 0.05 else (1 if better else -1)  # noqa: E731
    return text, sign(lp < lo, pl), sign(tp < to, pt)


def _move_verdict(mv1: dict, mv2: dict, picked: list[str]) -> str:
    """The stage-1 margin of the pick and the stage-2 comparison of the seed's pick with the rule's others."""
    prm = [p for p in mv1.values() if p.alias == "PRM"]
    spread = {}
    for p in prm:
        spread.setdefault(p.label.split("Sampler=")[1].split(",")[0], []).append(p.length.median)
    widest = max(spread, key=lambda k: max(spread[k]) - min(spread[k]))
    a, b = (mv1[lab].length.median for lab in picked)
    out = (f" In stage 1 the rule ranks {picked[0]} first by {100 * (b / a - 1):.1f}% of median length, less than "
           f"the spread of the 10-run medians of one PRM sampler over its four (identical) thresholds ({widest}: "
           f"{_span(spread[widest])}); stage 2 decides.")
    seed = mv2.get(SEED_PICK)
    if seed is None:
        return out
    parts = [_versus(seed, o) for lab, o in mv2.items() if lab != SEED_PICK]
    out += " Over 30 runs, " + "; ".join(x for x, _, _ in parts) + "."
    rc = [mv1[f"RRTConnect[Range={r}]"].length.median for r in ("0.5", "1", "1.5", "2")]
    ranges = (" Its Range matters little for the base (stage 1 median lengths "
              f"{', '.join(f'{v:.3f}' for v in rc)} for Range 0.5, 1, 1.5, 2).")
    if all(ln > 0 for _, ln, _ in parts):
        out += (" So for the base, around a table, the seed's conclusion holds here: RRTConnect with Range 1 "
                "gives the shortest raw paths of stage 2." + ranges)
    elif any(ln < 0 for _, ln, _ in parts):
        out += " So for the base the seed's conclusion does not hold here: its pick's raw paths are longer."
    elif all(ln == 0 and tm == 0 for _, ln, tm in parts):
        out += (" Neither difference is significant at 5%: for the base the seed's pick ties with the rule's "
                "best PRM; it is a sound choice but not a better one." + ranges)
    else:
        out += (" The path-length difference is not significant at 5%: for the base the seed's pick is a sound "
                "choice, its time aside." + ranges)
    return out


def conclusion(results: dict, straight: dict, picks: dict) -> str:
    """The comparison with the seed's conclusion, numbers from both studies."""
    mv1, ap1 = (_by_label(results[s][0][0]) for s in STUDIES)
    mv2 = _by_label(results["move"][0][1])
    ap_checks = results["approach"][2][0]
    rc = [mv1[f"RRTConnect[Range={r}]"] for r in ("0.5", "1", "1.5", "2")]
    lz = [mv1[f"LazyRRT[Range={r}]"] for r in ("1", "5", "10", "15")]
    prm = [p for p in mv1.values() if p.alias == "PRM"]
    a05, a1 = ap1["RRTConnect[Range=0.5]"], ap1["RRTConnect[Range=1]"]
    times = [p.time.median for by in (mv1, ap1) for p in by.values() if p.time.n]
    return (
        "**Compared with the seed.** The seed concluded RRTConnect, Range 1, for every motion of the bartender: "
        "in its runs the PRMs were slow, and RRTConnect at Range 1 was the fastest planner with the simplest "
        "paths for the Move; for the Approach the seed found the same. On our Move around table1, every "
        f"configuration solves every run, in a median of {_span([p.time.median for p in mv1.values()], _ms)}, "
        "so the study separates the planners by path length more than by time. Median path lengths in stage "
        f"1: PRM {_span([p.length.median for p in prm])} (16 configurations), RRTConnect "
        f"{_span([p.length.median for p in rc])} (Range 0.5–2), LazyRRT {_span([p.length.median for p in lz])} "
        f"(Range 1–15); the blocked straight motion would be {straight['length']:.3f}."
        + _move_verdict(mv1, mv2, picks["move"])
        + " On the Approach, whose straight motion is free, PRM and LazyRRT return the straight path, and "
        f"RRTConnect's Range 1 (the seed's choice) is {a1.time.median / a05.time.median:.0f} times slower than "
        f"Range 0.5 ({_ms(a1.time.median)} against {_ms(a05.time.median)}), with "
        f"{ap_checks.get(a1.name, 0) / max(1, ap_checks.get(a05.name, 1)):.0f} times the collision checks "
        f"and a path {a1.length.median / a05.length.median:.1f} times as long: for the arm a shorter Range "
        "is clearly better. The seed's sweep values are meaningful for RRTConnect only; in our metric the PRM "
        "thresholds and LazyRRT's long Ranges are not (see Units, above). The bar is an open room: every "
        f"configuration of both studies has a median time of {_span(times, _ms)}, far from the seed's "
        "120 s limit.")


READINGS = {"move": reading_move, "approach": reading_approach}
TITLES = {"move": "Move HOME → TABLE1-EAST (base, around table1)", "approach": "Approach_section, left arm, SHELF_1"}


def section(results: dict, command: str, walls: dict, picks: dict, checks_ok: dict, fails: dict,
            straight: dict, slowest: float) -> str:
    """The docs/benchmarks.md section."""
    runs = {s: sum(p.runs for e in results[s][0] for p in e.planners) for s in results}
    mv = straight["move"]
    lines = [HEADING, "",
             f"Measured by `flock -x /tmp/kauthpy-cpu.lock {command}` on {machine()} (a shared machine). "
             "For each study it runs", "",
             "    " + "\n    ".join(f"kauthpy benchmark problems/bar/benchmark_{s}.xml -o OUT/{s} --seed 1 --jobs 2"
                                   for s in STUDIES),
             "", "and rebuilds the report as `kauthpy benchmark report OUT/<study>` does. Wall time of each "
             "benchmark command: " + ", ".join(f"{s} {walls[s]:.0f} s ({runs[s]} runs)" for s in STUDIES
                                               if s in walls and s in runs) + ".", "",
             "The seed (the robotic bartender report, §4.3) benchmarked the *Move* of the base between HOME "
             "and a point, and the left arm's *Approach_section*. It ran PRM with four samplers × "
             "DistanceThreshold 20, 30, 40, 50, RRTConnect with Range 0.5, 1, 1.5, 2 and LazyRRT with Range "
             "1, 5, 10, 15, 10 runs each with a 120 s limit, then its best two over 30 runs. It concluded "
             "RRTConnect, Range 1, for every motion of the bartender. Our files are "
             "`problems/bar/benchmark_move.xml` and `problems/bar/benchmark_approach.xml`. The Move goes from "
             "HOME (2.6, 2.3, yaw 0) to TABLE1-EAST (5.06, 1.2, yaw 180°), the far side of customer table 1: "
             "the robot faces the table from the east, its front 0.16 m from the table's edge, as it does "
             "from the west at TABLE1 (base controls x, y, yaw; both arms retracted). Table 1 stands in the "
             f"way: {mv['colliding']} of {mv['states']} states of the straight motion collide with it, so the "
             "base has to go round it. This replaces an earlier query, the Move HOME → SHELF of the "
             "tampconfig, whose straight motion is free: every PRM run returned the straight path in "
             "milliseconds, and that study said nothing about the planners (of the ten Moves of the "
             "tampconfig only TABLE1 → TABLE2 has its straight motion blocked). The Approach is the "
             "Approach_section LEFT-HAND SHELF_1 of `tampconfigs/bartender.xml`: the left arm's six joints "
             "from the retracted pose to the open gripper around glass1, base at SHELF; its straight motion "
             "is free, but it separates RRTConnect's Ranges, so it is kept. Both studies run all three "
             "planners; the seed's Approach study ran only the two RRTs. The planner files "
             "`problems/bar/bench_<study>_<planner>.xml` carry the seed's fixed parameters (PRM: "
             "BounceDistanceThreshold 5, BounceSteps 10, MaxNearestNeighbors 5, MinExpandTime 5, MinGrowTime "
             "5; all: _Simplify Solution 0, so lengths are the planners' raw paths). maxTime is 10 s instead "
             f"of 120 s: the slowest solved run of both studies took {_ms(slowest)}, and 10 s bounds the cost "
             "of a run that does not solve.", "",
             f"Selection rule for stage 2: {RULE}. Solve time is not in the rule. At these magnitudes "
             "(milliseconds) it is machine noise, while collision checks measure the same work "
             "deterministically under `--seed`. Stage 2 of each file was filled in from a first run of "
             "the sweep. This script applies the rule again to the stage 1 it has just run and checks that "
             "stage 2 holds the same configurations: "
             + ", ".join(f"{s} {'yes' if checks_ok[s] else 'NO (the rule now picks ' + ', '.join(picks[s]) + ')'}"
                         for s in STUDIES if s in checks_ok) + ".", "",
             "Units: the planning space is in metres and radians. OMPL's metric adds the base position in "
             "metres and the SO(3) arc, which is half the yaw angle, and the joint angles in radians. The "
             f"Move's start and goal are {mv['length']:.2f} apart ({mv['metres']:.2f} m and a {mv['turn']:.0f}° "
             "turn), the Approach's "
             f"{straight['approach']['length']:.2f} (six joints). The seed's values are kept, but in our metric "
             "only RRTConnect's Range 0.5–2 makes a meaningful sweep. Every DistanceThreshold from 20 to 50 "
             "exceeds the largest distance between two states of either query (about 8 for the base, 15.4 "
             "for six joints of ±π), so the PRM threshold filters nothing. LazyRRT's Range 5–15 exceeds both "
             "start–goal distances, so one goal-biased step can reach the goal.", ""]
    for s in STUDIES:
        if s not in results:
            continue
        sums, plots, checks = results[s]
        lines += [f"### {TITLES[s]}", ""]
        for e in sums:
            lines += _md_table(e)
        names = {p.name for p in plots}
        for e in sums:
            row = [f"![{e.name}: {kind}](img/bartender_{s}_{e.slug}_{kind}.png)"
                   for kind in ("time", "length", "solved") if f"bartender_{s}_{e.slug}_{kind}.png" in names]
            lines += [" ".join(row), ""]
        lines += ["Reading:", ""] + [f"* {x}" for x in READINGS[s](sums, picks[s], fails[s], checks,
                                                                  straight[s])] + [""]
    if all(s in results for s in STUDIES):
        lines += [conclusion(results, straight["move"], picks), ""]
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-o", "--out", default="/tmp/bartender_studies", help="results folder (outside the repo)")
    ap.add_argument("--jobs", type=int, default=2, help="parallel runs (default 2)")
    ap.add_argument("--no-run", action="store_true", help="only rebuild reports and docs from OUT")
    ap.add_argument("--no-docs", action="store_true", help="print only; leave docs/ alone")
    args = ap.parse_args(argv)
    out = Path(args.out)
    walls, results, picks, ok, fails, slowest = {}, {}, {}, {}, {}, 0.0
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
        slowest = max(slowest, max_solved_time(rep.database))
    command = "python benchmarks/bartender_studies.py" + (f" --jobs {args.jobs}" if args.jobs != 2 else "")
    straight = {s: straight_motion(s) for s in STUDIES}
    text = section(results, command, walls, picks, ok, fails, straight, slowest)
    if not args.no_docs:
        write_section(HEADING, text)
        print(f"wrote the '{HEADING}' section of docs/benchmarks.md")
        for old in sorted(IMG.glob("bartender_*.png")):
            if f"img/{old.name}" not in text:       # a plot of an experiment no longer in the files
                old.unlink()
                print(f"removed {old} (no longer referenced)")
    else:
        print(text)
    return 0 if all(ok.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
