"""The seed's two bartender benchmark studies as shipped: problems/bar/benchmark_{move,approach}.xml."""

from __future__ import annotations

import dataclasses
import math
import sqlite3
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from kauthpy.bench.report import build_report
from kauthpy.bench.runner import plan_benchmark, run_benchmark
from kauthpy.formats.problem_xml import parse_problem
from kauthpy.model.problem import load_problem

from corpus import ROOT

BAR = ROOT / "problems" / "bar"
sys.path.insert(0, str(ROOT / "benchmarks"))
from bartender_studies import pick_best_two, straight_motion  # noqa: E402

STUDIES = ("move", "approach")
SAMPLERS = ("random", "halton", "sdk", "gaussian")
SEED_FIXED_PRM = {"BounceDistanceThreshold": "5", "BounceSteps": "10", "MaxNearestNeighbors": "5",
                  "MinExpandTime": "5", "MinGrowTime": "5", "_Simplify Solution": "0"}
# the tampconfig entry each study's query comes from: (element, attributes); the Move's goal is TABLE1-EAST,
# no location of the tampconfig, so only its start (HOME, the InitControls of Move HOME -> SHELF) comes from there
ENTRY = {"move": ("Move", {"region_from": "HOME", "region_to": "SHELF"}),
         "approach": ("Approach_section", {"hand": "LEFT-HAND", "location": "SHELF", "section": "SHELF_1"})}
TABLE1_EAST = (5.06, 1.2, math.pi)          # base x, y, yaw: facing table1 (x 3.8..4.6) from the east
STAGE2 = {"move": ["PRM[Sampler=sdk,DistanceThreshold=50]", "RRTConnect[Range=1]"],
          "approach": ["PRM[Sampler=random,DistanceThreshold=20]", "LazyRRT[Range=5]", "RRTConnect[Range=1]"]}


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
    assert [c.label for c in best.configs] == STAGE2[study]
    assert plan.total_runs() == 24 * 10 + len(STAGE2[study]) * 30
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
        assert samples["init"] == values(entry.findtext("InitControls"))
        if study == "approach":
            assert samples["goal"] == values(entry.findtext("GoalControls"))
        else:       # TABLE1-EAST through madar_base.cntr: x = 0.5 + 5 c, y = 0.5 + 4 c, yaw = 2 pi c
            conf = load_problem(BAR / f"bench_move_{planner}.xml").robot_controls.conf(np.array(samples["goal"]))
            yaw = 2 * math.atan2(conf[5], conf[6])
            assert np.allclose([conf[0], conf[1], yaw, conf[2]], [*TABLE1_EAST, 0.0], atol=1e-6)


def test_move_goes_around_table1_and_the_approach_is_straight():
    move, approach = straight_motion("move"), straight_motion("approach")
    # start and goal free, the straight motion between them blocked by table1 (and nothing else)
    assert move["states"] == 201 and 0 < move["colliding"] < move["states"] - 2
    assert move["obstacles"] == ["table1"]
    assert move["length"] == pytest.approx(math.hypot(5.06 - 2.6, 1.2 - 2.3) + math.pi / 2)
    assert approach["colliding"] == 0 and approach["length"] == pytest.approx(1.28365, abs=1e-4)


@pytest.mark.slow
def test_both_studies_run_end_to_end_trimmed(tmp_path):
    for study in STUDIES:
        plan = plan_benchmark(BAR / f"benchmark_{study}.xml", run_count=2, max_time=3.0)
        out = run_benchmark(plan, tmp_path / study, seed=1, jobs=2)
        n_configs = 24 + len(STAGE2[study])
        assert out.ran == n_configs * 2
        rep = build_report(tmp_path / study)
        sweep = {p.label: p for p in rep.summaries[0].planners}
        prm = [p for p in sweep.values() if p.alias == "PRM"]
        assert all(p.solved == p.runs == 2 for p in prm)
        straight = straight_motion(study)["length"]
        lengths = [v for p in sweep.values() for v in p.lengths]
        assert all(v >= straight - 1e-6 for v in lengths)     # no path beats the straight motion
        picked = pick_best_two(rep.summaries[0], rep.database)
        assert len(picked) == 2 and len({lab.split("[")[0] for lab in picked}) == 2
        if study == "approach":
            # the straight motion is free: every PRM run returns it, and PRM ranks first
            assert all(abs(v - straight) < 1e-6 for p in prm for v in p.lengths)
            assert picked[0].startswith("PRM[")
        else:
            # blocked: every path goes round table1, clearly longer than the straight motion
            assert min(lengths) > straight + 0.05
            assert len({round(v, 6) for p in prm for v in p.lengths}) > 1
        assert len(rep.plots) == 6 and all(p.stat().st_size > 0 for p in rep.plots)
        con = sqlite3.connect(rep.database)
        try:
            n, solved = con.execute("SELECT count(*), sum(solved) FROM runs").fetchone()
        finally:
            con.close()
        assert n == n_configs * 2 and solved >= n - 6   # a few LazyRRT[Range=1] / RRTConnect runs may time out
