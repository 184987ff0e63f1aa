"""The OMPL log and the Planner Arena database: OMPL's own reader and statistics script agree with us."""

from __future__ import annotations

import sqlite3
import subprocess
import sys
from pathlib import Path

import pytest

from kauthpy.bench.log import RUN_COLUMNS, RUN_PROPERTIES, format_log, value_text
from kauthpy.bench.runner import plan_benchmark, run_benchmark
from kauthpy.errors import KauthpyError
from test_bench_runner import DOORWAY, FakeRuns, bench_file


def dump(db: Path, *, run_ids: bool = True) -> dict:
    """Every table (and the schema) of a database; runs without their ids if run_ids is False."""
    conn = sqlite3.connect(db)
    out = {"schema": sorted(conn.execute("SELECT type, name, tbl_name, sql FROM sqlite_master").fetchall(),
                            key=str)}
    for (t,) in conn.execute("SELECT name FROM sqlite_master WHERE type='table'"):
        rows = conn.execute(f"SELECT * FROM {t}").fetchall()
        if t == "runs" and not run_ids:
            rows = sorted((r[1:] for r in rows), key=repr)
        out[t] = rows
    conn.close()
    return out


def statistics_script(logs: list[Path], db: Path) -> None:
    """`python -m ompl.ompl_benchmark_statistics LOG... -d DB`, the script Kautham's README uses."""
    subprocess.run([sys.executable, "-m", "ompl.ompl_benchmark_statistics", *map(str, logs), "-d", str(db)],
                   check=True, capture_output=True)


def two_experiments(tmp_path: Path) -> Path:
    p = tmp_path / "two.xml"
    p.write_text(f"""<Benchmark Name="sweep">
  <Problem File="{DOORWAY}" PlannerAlias="RRTC"><Sweep Parameter="Range" Values="0.1 0.2"/></Problem>
  <Parameter Name="runCount" Value="3"/>
  <Parameter Name="filename" Value="sweep.log"/>
</Benchmark>
<Benchmark Name="best">
  <Problem File="{DOORWAY}" PlannerAlias="RRTC"><Sweep Parameter="Range" Values="0.2"/></Problem>
  <Problem File="{DOORWAY}" PlannerAlias="plain"/>
  <Parameter Name="runCount" Value="4"/>
  <Parameter Name="maxTime" Value="3"/>
  <Parameter Name="filename" Value="logs/best.log"/>
</Benchmark>""")
    return p


def test_database_equals_what_the_ompl_script_builds_from_the_logs(tmp_path):
    out = run_benchmark(plan_benchmark(two_experiments(tmp_path)), tmp_path / "o", seed=4, runner=FakeRuns())
    assert [p.relative_to(tmp_path / "o").as_posix() for p in out.logs] == ["sweep.log", "logs/best.log"]
    ref = tmp_path / "ref.db"
    statistics_script(out.logs, ref)
    ours, theirs = dump(out.database), dump(ref)
    assert ours == theirs                                     # schema, ids, every value, the views
    assert len(ours["runs"]) == 2 * 3 + 2 * 4
    assert len(ours["experiments"]) == 2 and len(ours["plannerConfigs"]) == 4
    assert not Path(str(out.database) + "-wal").exists()      # a single file, ready for Planner Arena


def test_parallel_database_equals_up_to_run_order(tmp_path):
    out = run_benchmark(plan_benchmark(two_experiments(tmp_path)), tmp_path / "o", seed=4, jobs=2,
                        runner=FakeRuns(delay=0.01))
    ref = tmp_path / "ref.db"
    statistics_script(out.logs, ref)
    assert dump(out.database, run_ids=False) == dump(ref, run_ids=False)


def test_an_interrupted_benchmark_still_has_valid_logs(tmp_path):
    plan = plan_benchmark(bench_file(tmp_path, runs=3))
    with pytest.raises(KauthpyError):
        run_benchmark(plan, tmp_path / "o", seed=2, runner=FakeRuns(raise_on=((2, 0),)))
    log = tmp_path / "o" / "doorway.log"
    ref = tmp_path / "ref.db"
    statistics_script([log], ref)
    assert dump(tmp_path / "o" / "bench.db") == dump(ref)
    assert len(dump(ref)["runs"]) == 6


def test_ompl_reader_accepts_the_log_in_process(tmp_path):
    from ompl.tools import readBenchmarkLog

    out = run_benchmark(plan_benchmark(bench_file(tmp_path, runs=2)), tmp_path / "o", seed=8, runner=FakeRuns())
    db = tmp_path / "read.db"
    readBenchmarkLog(str(db), [str(out.logs[0])], False)
    conn = sqlite3.connect(db)
    cols = [r[1] for r in conn.execute("PRAGMA table_info(runs)")]
    assert cols == ["id", "experimentid", "plannerid", *RUN_COLUMNS]
    names = [r[0] for r in conn.execute("SELECT name FROM plannerConfigs ORDER BY id")]
    assert names == ["geometric_RRTC[Range=0.05]", "geometric_RRTC[Range=0.1]", "geometric_RRTC[Range=0.2]"]
    settings = conn.execute("SELECT settings FROM plannerConfigs WHERE id=2").fetchone()[0]
    assert "planner = omplRRTConnect\n;" in settings and "Range = 0.1\n;" in settings
    (exp,) = conn.execute("SELECT name, timelimit, memorylimit, runcount, seed, version, log_file, "
                          "benchmark_digest FROM experiments").fetchall()
    assert exp[:5] == ("doorway", 2.0, 4096.0, 2, "8") and exp[5].startswith("OMPL ")
    assert exp[6] == "doorway.log" and exp[7].startswith("sha256:")
    assert conn.execute("SELECT COUNT(*) FROM enums WHERE name='status'").fetchone()[0] == 10
    text = out.logs[0].read_text()
    assert f"{len(RUN_PROPERTIES)} properties for each run" in text and "collision checks INTEGER" in text


def test_values_as_the_log_writes_them():
    import numpy as np

    assert [value_text(v) for v in (None, True, 3, np.int64(4), 0.1, np.float64(1e-5), float("nan"),
                                    float("inf"))] == ["", "1", "3", "4", "0.1", "1e-05", "", ""]


def test_format_refuses_block_markers():
    from kauthpy.bench.log import LogExperiment

    exp = LogExperiment("x", "OMPL 2.0.1", "h", "d", "|>>> sneaky", None, "1", 1.0, 1.0, 1, 0.0)
    with pytest.raises(ValueError, match="block line"):
        format_log(exp)


@pytest.mark.parametrize("text, words", [("database or disk is full", "no space is left"),
                                         ("attempt to write a readonly database", "read-only")])
def test_a_database_that_cannot_be_written_is_one_store_error(tmp_path, text, words):
    import sqlite3

    from kauthpy.bench.store import StoreError, _writing

    with pytest.raises(StoreError, match=words) as info:
        with _writing(tmp_path / "b.db"):
            raise sqlite3.OperationalError(text)
    assert str(tmp_path / "b.db") in str(info.value)
    with pytest.raises(sqlite3.OperationalError):           # anything else is a bug, shown as one
        with _writing(tmp_path / "b.db"):
            raise sqlite3.OperationalError("no such column: x")
