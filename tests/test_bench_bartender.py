"""The seed's two bartender benchmark studies as shipped: problems/bar/benchmark_{move,approach}.xml."""

from __future__ import annotations

import dataclasses
import sqlite3
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from kauthpy.bench.report import build_report
from kauthpy.bench.runner import plan_benchmark, run_benchmark
from kauthpy.formats.problem_xml import parse_problem

ROOT = Path(__file__).resolve().parents[1]
BAR = ROOT / "problems" / "bar"
STUDIES = ("move", "approach")
SAMPLERS = ("random", "halton", "sdk", "gaussian")
SEED_FIXED_PRM = {"BounceDistanceThreshold": "5", "BounceSteps": "10", "MaxNearestNeighbors": "5",
                  "MinExpandTime": "5", "MinGrowTime": "5", "_Simplify Solution": "0"}
# the tampconfig entry each study's query comes from: (element, attributes)
ENTRY = {"move": ("Move", {"region_from": "HOME", "region_to": "SHELF"}),
         "approach": ("Approach_section", {"hand": "LEFT-HAND", "location": "SHELF", "section": "SHELF_1"})}


def _scene(spec) -> list:
    return [dataclasses.replace(e, line=0) for e in spec.robots + spec.obstacles]


def _settings(config) -> dict[str, str]:
    return dict(line.split(" = ", 1) for line in config.settings)


@pytest.mark.parametrize("study", STUDIES)
def test_benchmark_file_expands_to_the_seed_study(study):
    plan = plan_benchmark(BAR / f"benchmark_{study}.xml")
    sweep, best = plan.experiments
    assert (sweep.spec.run_count, best.spec.run_count) == (10, 30)
    assert sweep.spec.max_time == best.spec.max_time == 10.0
    assert (sweep.log_name, best.log_name) == (f"{study}_sweep.log", f"{study}_best.log")
    prm = [f"PRM[Sampler={s},DistanceThreshold={d}]" for s in SAMPLERS for d in (20, 30, 40, 50)]
    rrtc = [f"RRTConnect[Range={r}]" for r in ("0.5", "1", "1.5", "2")]
    lazy = [f"LazyRRT[Range={r}]" for r in ("1", "5", "10", "15")]
    assert [c.label for c in sweep.configs] == prm + rrtc + lazy              # 4 x 4 + 4 + 4
    assert [c.label for c in best.configs] == ["PRM[Sampler=random,DistanceThreshold=20]", "LazyRRT[Range=5]",
                                               "RRTConnect[Range=1]"]
    assert plan.total_runs() == 24 * 10 + 3 * 30
    for c in sweep.configs + best.configs:
        eff = _settings(c)
        assert eff["_Max Planning Time"] == "10" and eff["_Simplify Solution"] == "0"
        if c.planner == "omplPRM":
            assert {k: eff[k] for k in SEED_FIXED_PRM} == SEED_FIXED_PRM
            assert eff["Sampler 0(r) 1(h) 2(sdk) 3(g)"] == str(SAMPLERS.index(c.label.split("=")[1].split(",")[0]))
            assert eff["DistanceThreshold"] == c.label.rsplit("=", 1)[1].rstrip("]")
        else:
            assert c.planner in ("omplRRTConnect", "omplLazyRRT")
            assert eff["Range"] == c.label.rsplit("=", 1)[1].rstrip("]")
    assert not sweep.notes and not best.notes       # every planner file has the first one's scene and query


@pytest.mark.parametrize("study", STUDIES)
def test_planner_files_have_the_bar_scene_and_the_tampconfig_query(study):
    bar = parse_problem(BAR / "bar.xml")
    tag, attrs = ENTRY[study]
    root = ET.parse(ROOT / "tampconfigs" / "bartender.xml").getroot()
    entries = [e for e in root.iter(tag) if all(e.get(k) == v for k, v in attrs.items())]
    assert len(entries) == 1
    entry = entries[0]
    values = lambda text: tuple(float(x) for x in text.split())  # noqa: E731
    for planner in ("prm", "rrtconnect", "lazyrrt"):
        spec = parse_problem(BAR / f"bench_{study}_{planner}.xml")
        assert _scene(spec) == _scene(bar)
        assert (BAR / spec.robot_controls).resolve() == (BAR / entry.findtext("Cont")).resolve()
        samples = {kind: v for kind, v, _ in spec.query.samples}
        assert samples == {"init": values(entry.findtext("InitControls")),
                           "goal": values(entry.findtext("GoalControls"))}


@pytest.mark.slow
def test_both_studies_run_end_to_end_trimmed(tmp_path):
    import sys

    sys.path.insert(0, str(ROOT / "benchmarks"))
    from bartender_studies import pick_best_two

    for study in STUDIES:
        plan = plan_benchmark(BAR / f"benchmark_{study}.xml", run_count=2, max_time=3.0)
        out = run_benchmark(plan, tmp_path / study, seed=1, jobs=2)
        assert out.ran == 27 * 2
        rep = build_report(tmp_path / study)
        sweep = {p.label: p for p in rep.summaries[0].planners}
        # the straight motion is free: every PRM run solves with the same (straight) path length
        prm = [p for p in sweep.values() if p.alias == "PRM"]
        assert all(p.solved == p.runs == 2 for p in prm)
        assert len({round(v, 9) for p in prm for v in p.lengths}) == 1
        straight = prm[0].lengths[0]
        assert all(v >= straight - 1e-9 for p in sweep.values() for v in p.lengths)
        assert pick_best_two(rep.summaries[0], rep.database)[0].startswith("PRM[")
        assert len(rep.plots) == 6 and all(p.stat().st_size > 0 for p in rep.plots)
        con = sqlite3.connect(rep.database)
        try:
            n, solved = con.execute("SELECT count(*), sum(solved) FROM runs").fetchone()
        finally:
            con.close()
        assert n == 54 and solved >= 48        # a few LazyRRT[Range=1] / RRTConnect runs may time out
