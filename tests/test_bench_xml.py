"""Benchmark files: Kautham's <Benchmark> format, kauthpy's sweep extension, and bad input."""

from __future__ import annotations

from pathlib import Path

import pytest

from kauthpy.errors import FormatError, KauthpyError, MissingFileError, PlannerError
from kauthpy.formats.benchmark_xml import SAMPLER_KEY, parse_benchmark

from corpus import ROOT, SHARED

SPASSAGE = SHARED / "kautham-demos" / "demos" / "OMPL_geo_demos" / "Cube-sPassage_R2"
DOORWAY = ROOT / "problems" / "bar_doorway.xml"

needs_corpus = pytest.mark.skipif(not SPASSAGE.is_dir(), reason="shared/kautham-demos not present")


def write(tmp_path: Path, text: str, name: str = "bench.xml") -> Path:
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def doorway_bench(tmp_path: Path, body: str, params: str = "") -> Path:
    return write(tmp_path, f"""<?xml version="1.0"?>
<Benchmark Name="doorway">
  <Problem File="{DOORWAY}" PlannerAlias="RRTC">{body}</Problem>
  <Parameter Name="runCount" Value="2"/>{params}
</Benchmark>
""")


@needs_corpus
@pytest.mark.parametrize("name, aliases, max_time, log", [
    ("benchmarking_PRM.xml", ["PRMrnd", "PRMhal", "PRMsdk", "PRMgau"], 10.0, "resultPRM.log"),
    ("benchmarking_RRT-RRTstar.xml", ["RRT", "RRTstar"], 3.0, "resultRRTstar.log"),
    ("benchmarking_RRTconnect.xml", ["RRTconnect_002", "RRTconnect_005", "RRTconnect_010"], 1.5,
     "resultRRTconnect.log"),
])
def test_corpus_files(name, aliases, max_time, log):
    spec = parse_benchmark(SPASSAGE / name)
    (e,) = spec.experiments
    assert e.name == "experiment" and e.run_count == 10 and e.max_time == max_time
    assert [p.alias for p in e.problems] == aliases
    assert e.filename == log and e.display_progress is True
    assert all(p.file.is_file() and p.file.parent == SPASSAGE for p in e.problems)


def test_several_benchmarks_keep_line_numbers(tmp_path):
    p = write(tmp_path, f"""<?xml version="1.0" encoding="UTF-8"?>
<!-- two experiments in one file, as Kautham allows -->
<Benchmark Name="first">
  <Problem File="{DOORWAY}" PlannerAlias="A"/>
  <Parameter Name="runCount" Value="10"/>
  <Parameter Name="filename" Value="first.log"/>
</Benchmark>

<Benchmark Name="second">
  <Problem File="{DOORWAY}" PlannerAlias="A"/>
  <Parameter Name="runCount" Value="30"/>
  <Parameter Name="filename" Value="second.log"/>
</Benchmark>
""")
    spec = parse_benchmark(p)
    assert [(e.name, e.line, e.run_count, e.problems[0].line) for e in spec.experiments] == [
        ("first", 3, 10, 4), ("second", 9, 30, 10)]
    assert spec.experiments[0].max_time == 5.0 and spec.experiments[0].max_mem == 4096.0   # OMPL defaults


def test_sweep_syntax(tmp_path):
    p = doorway_bench(tmp_path, """
    <Samplers Values="random halton sdk gaussian"/>
    <Sweep Parameter="DistanceThreshold" Values="20, 30 40 50"/>""")
    (entry,) = parse_benchmark(p).experiments[0].problems
    s, d = entry.sweeps
    assert (s.parameter, s.values, s.labels) == (SAMPLER_KEY, ("0", "1", "2", "3"),
                                                  ("random", "halton", "sdk", "gaussian"))
    assert (d.parameter, d.values, d.line) == ("DistanceThreshold", ("20", "30", "40", "50"), 5)


@pytest.mark.parametrize("params, exc, words, line", [
    ('<Parameter Name="useThreads" Value="1"/>', FormatError, "Incorrect name", 5),
    ('<Parameter Name="maxtime" Value="1"/>', FormatError, "did you mean 'maxTime'", 5),
    ('<Parameter Name="maxTime" Value="fast"/>', FormatError, "expected a number", 5),
    ('<Parameter Name="maxTime" Value="1_0"/>', FormatError, "expected a number, found '1_0'", 5),
    ('<Parameter Name="maxTime" Value="-1"/>', FormatError, "positive number of seconds", 5),
    ('<Parameter Name="maxTime" Value="1e-320"/>', FormatError, "at least 1e-06 seconds", 5),
    ('<Parameter Name="maxMem" Value="0"/>', FormatError, "positive number of MB", 5),
    ('<Parameter Name="runCount" Value="-3"/>', FormatError, "whole number of runs", 5),
    ('<Parameter Name="runCount" Value="2.5"/>', FormatError, "whole number of runs", 5),
    ('<Parameter Name="runCount" Value="4"/>', FormatError, "already given on line 4", 5),
    ('<Parameter Name="displayProgress" Value="maybe"/>', FormatError, "true or false", 5),
    ('<Parameter Name="filename" Value="../out.log"/>', FormatError, "relative file name", 5),
    ('<Parameter Name="filename" Value="."/>', FormatError, "relative file name", 5),
    ('<Parameter Name="filename" Value="logs/."/>', FormatError, "relative file name", 5),
    ('<Parameter Name="filename"/>', FormatError, "missing attribute 'Value'", 5),
    ('<Planner/>', FormatError, "unknown element <Planner>", 5),
])
def test_bad_parameters(tmp_path, params, exc, words, line):
    p = doorway_bench(tmp_path, "", "\n  " + params)
    with pytest.raises(exc) as info:
        parse_benchmark(p)
    assert words in str(info.value) and info.value.line == line and str(p) in str(info.value)


def test_missing_problem_file(tmp_path):
    p = write(tmp_path, """<Benchmark Name="x">
  <Problem File="nowhere.xml" PlannerAlias="A"/>
</Benchmark>""")
    with pytest.raises(MissingFileError) as info:
        parse_benchmark(p)
    assert "nowhere.xml" in str(info.value) and info.value.line == 2


def test_duplicate_alias(tmp_path):
    p = write(tmp_path, f"""<Benchmark>
  <Problem File="{DOORWAY}" PlannerAlias="A"/>
  <Problem File="{DOORWAY}" PlannerAlias="A"/>
</Benchmark>""")
    with pytest.raises(FormatError, match="PlannerAlias 'A' is already used on line 2") as info:
        parse_benchmark(p)
    assert info.value.line == 3


@pytest.mark.parametrize("text, words, line", [
    ("", "no <Benchmark>", 1),
    ("<Problem/>", "expected <Benchmark>", 1),
    ("<Benchmark>\n</Benchmark>", "at least one <Problem", 1),
    ("<Benchmark>\n<Problem File='a.xml'\n</Benchmark>", "malformed XML", 3),
    ("<Benchmark Name='a'><Problem PlannerAlias='A'/></Benchmark>", "missing attribute 'File'", 1),
    ("<!DOCTYPE x [<!ENTITY a 'b'>]><Benchmark/>", "DOCTYPE", 1),
    ("<!-- a <!DOCTYPE in a comment is fine -->\n<!DOCTYPE x>\n<Benchmark/>", "DOCTYPE", 2),
    ("<Benchmark/> stray text", "text outside", 1),
])
def test_malformed_files(tmp_path, text, words, line):
    p = write(tmp_path, text)
    with pytest.raises(FormatError, match=words) as info:
        parse_benchmark(p)
    assert info.value.line == line


@pytest.mark.parametrize("body, words", [
    ('<Sweep Parameter="Range" Values=""/>', "at least one value"),
    ('<Sweep Parameter="Range" Values="0.1 big"/>', "expected a number, found 'big'"),
    ('<Sweep Parameter="Range" Values="0.1 0.1"/>', "listed twice"),
    ('<Sweep Values="0.1"/>', "missing attribute 'Parameter'"),
    ('<Samplers Values="random sobol"/>', "unknown sampler 'sobol'"),
    ('<Sweep Parameter="Range" Values="1"/><Sweep Parameter="Range" Values="2"/>', "already swept"),
    ('<Sweep Parameter="Range" Values="1 1.0"/>', "values '1' and '1.0' are the same number"),
    ('<Sweep Parameter="_Max Planning Time" Values="0.5 2"/>', "sweeping the problem's '_Max Planning Time'"),
    ('<Sweep Parameter="Range" Values="1 2"><Sweep Parameter="Goal Bias" Values="0.1"/></Sweep>',
     "<Sweep> holds elements"),
    ('stray words', "text inside <Problem>"),
    ('<Grid/>', "unknown element <Grid>"),
])
def test_bad_sweeps(tmp_path, body, words):
    with pytest.raises(FormatError, match=words) as info:
        parse_benchmark(doorway_bench(tmp_path, body))
    assert info.value.line == 3


def test_missing_benchmark_file(tmp_path):
    with pytest.raises(MissingFileError):
        parse_benchmark(tmp_path / "absent.xml")


# ------------------------------------------------------------------ planning: sweeps and parameter checks

def test_plan_expands_sweeps(tmp_path):
    from kauthpy.bench.runner import derive_seed, jobs_of, plan_benchmark

    p = doorway_bench(tmp_path, '<Sweep Parameter="Range" Values="0.05 0.1 0.2 0.4"/>')
    plan = plan_benchmark(p)
    (e,) = plan.experiments
    assert [c.name for c in e.configs] == [f"geometric_RRTC[Range={v}]" for v in ("0.05", "0.1", "0.2", "0.4")]
    assert e.configs[2].overrides == (("Range", "0.2"),)
    assert "Range = 0.2" in e.configs[2].settings and "_Max Planning Time = 5" in e.configs[2].settings
    jobs = jobs_of(plan, 7)
    assert len(jobs) == 8 == plan.total_runs()
    assert jobs[3].seed == derive_seed(7, 0, "geometric_RRTC[Range=0.1]", 1)
    assert len({j.seed for j in jobs}) == 8


def test_plan_cross_product_of_prm_samplers_and_threshold(tmp_path):
    from kauthpy.bench.runner import plan_benchmark

    p = write(tmp_path, f"""<Benchmark Name="prm">
  <Problem File="{DOORWAY}" PlannerAlias="PRM">
    <Sweep Parameter="DistanceThreshold" Values="20 30 40 50"/>
    <Samplers Values="random halton sdk gaussian"/>
  </Problem>
</Benchmark>""")
    # the doorway file names RRTConnect; a PRM study needs a PRM problem file: reuse it through a copy
    prm = tmp_path / "doorway_prm.xml"
    prm.write_text(DOORWAY.read_text().replace("omplRRTConnect", "omplPRM")
                   .replace('"Range">0.1', '"MinGrowTime">0.2').replace("models/", str(DOORWAY.parent) + "/models/")
                   .replace("../controls/", str(DOORWAY.parent.parent) + "/controls/"))
    p.write_text(p.read_text().replace(str(DOORWAY), str(prm)))
    (e,) = plan_benchmark(p).experiments
    names = [c.label for c in e.configs]
    assert len(names) == 16
    assert names[:5] == ["PRM[Sampler=random,DistanceThreshold=20]", "PRM[Sampler=random,DistanceThreshold=30]",
                         "PRM[Sampler=random,DistanceThreshold=40]", "PRM[Sampler=random,DistanceThreshold=50]",
                         "PRM[Sampler=halton,DistanceThreshold=20]"]
    assert f"{SAMPLER_KEY} = 3" in e.configs[-1].settings


@pytest.mark.parametrize("body, error, words", [
    ('<Sweep Parameter="Rnage" Values="1 2"/>', PlannerError, "unknown parameter(s) 'Rnage'"),
    ('<Sweep Parameter="Range" Values="0.5 -1"/>', PlannerError, "'Range' = '-1' is not valid"),
    ('<Samplers Values="random halton"/>', PlannerError, "has no sampler parameter"),
    ('<Sweep Parameter="Range" Values="0.5 1e-320"/>', PlannerError, "Range 1e-320 is too small"),
])
def test_plan_refuses_bad_sweeps(tmp_path, body, error, words):
    from kauthpy.bench.runner import plan_benchmark

    p = doorway_bench(tmp_path, body)
    with pytest.raises(error) as info:
        plan_benchmark(p)
    assert words in str(info.value) and info.value.line == 3 and info.value.file == str(p.resolve())


def test_plan_refuses_unsupported_planner_and_default_alias_clash(tmp_path):
    from kauthpy.bench.runner import plan_benchmark

    sbl = tmp_path / "sbl.xml"
    sbl.write_text(DOORWAY.read_text().replace("omplRRTConnect", "omplSBL"))
    p = write(tmp_path, f'<Benchmark><Problem File="{sbl}"/></Benchmark>')
    with pytest.raises(PlannerError, match="omplSBL"):
        plan_benchmark(p)
    p = write(tmp_path, f'<Benchmark><Problem File="{DOORWAY}"/>\n<Problem File="{DOORWAY}"/></Benchmark>')
    with pytest.raises(PlannerError, match="'RRTConnect' is already used"):
        plan_benchmark(p)


def test_plan_notes_a_later_problem_with_another_scene(tmp_path):
    from kauthpy.bench.runner import plan_benchmark

    other = tmp_path / "other.xml"
    other.write_text(DOORWAY.read_text().replace("<Init>0.2 0.5 0.25</Init>", "<Init>0.3 0.5 0.25</Init>")
                     .replace("models/", str(DOORWAY.parent) + "/models/")
                     .replace("../controls/", str(DOORWAY.parent.parent) + "/controls/"))
    p = write(tmp_path, f"""<Benchmark><Problem File="{DOORWAY}" PlannerAlias="A"/>
<Problem File="{other}" PlannerAlias="B"/></Benchmark>""")
    (e,) = plan_benchmark(p).experiments
    assert any("first problem's scene and query" in n for n in e.notes)


def test_cli_usage_errors(tmp_path, capsys):
    from kauthpy.cli.main import main

    p = doorway_bench(tmp_path, "")
    assert main(["benchmark", str(p)]) == 2
    assert "needs -o DIR" in capsys.readouterr().err
    assert main(["benchmark", str(p), "-o", str(tmp_path / "o"), "--jobs", "0"]) == 2
    assert main(["benchmark", "report"]) == 2
    assert main(["benchmark", "report", str(tmp_path / "nothing")]) == 2
    assert "not found" in capsys.readouterr().err
    assert isinstance(KauthpyError("x"), Exception)
