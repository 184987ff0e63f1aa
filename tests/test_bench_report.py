"""Reports rebuilt from the database alone: console table, PNG plots, the HTML page, the logs."""

from __future__ import annotations

import shutil
import sqlite3

import numpy as np
import pytest

from kauthpy.bench.report import Quartiles, build_report, summary_table
from kauthpy.bench.runner import plan_benchmark, run_benchmark
from test_bench_runner import FakeRuns, bench_file


def test_quartiles():
    q = Quartiles.of([4.0, 1.0, None, 3.0, 2.0, float("nan")])
    assert (q.q1, q.median, q.q3, q.n) == (1.75, 2.5, 3.25, 4)
    assert Quartiles.of([]).text() == "-" and q.text(2) == "2.50 [1.75, 3.25]"


def test_report_rebuilds_from_the_database_alone(tmp_path, capsys):
    from kauthpy.cli.main import main

    bench = bench_file(tmp_path, runs=4)
    out = run_benchmark(plan_benchmark(bench), tmp_path / "o", seed=21, runner=FakeRuns())
    moved = tmp_path / "elsewhere"
    shutil.move(str(tmp_path / "o"), moved)                  # only the folder travels
    bench.unlink()                                           # the benchmark file is gone
    assert main(["benchmark", "report", str(moved)]) == 0
    printed = capsys.readouterr().out
    for name in ("report.html", "doorway.log", "plots/e1_doorway_time.png", "plots/e1_doorway_length.png",
                 "plots/e1_doorway_solved.png"):
        assert (moved / name).stat().st_size > 0, name
    assert (moved / "plots" / "e1_doorway_time.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    html = (moved / "report.html").read_text()
    assert html.count("data:image/png;base64,") == 3 and "RRTC[Range=0.1]" in html
    # the table's numbers are the database's
    conn = sqlite3.connect(moved / out.database.name)
    times = [r[0] for r in conn.execute(
        "SELECT time FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid WHERE p.name = "
        "'geometric_RRTC[Range=0.2]'")]
    solved = conn.execute("SELECT SUM(solved), COUNT(*) FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid "
                          "WHERE p.name = 'geometric_RRTC[Range=0.2]'").fetchone()
    row = next(ln for ln in printed.splitlines() if ln.strip().startswith("RRTC[Range=0.2]"))
    assert f"{np.median(times):.4f}" in row and f"{100 * solved[0] / solved[1]:.1f}%" in row
    rep = build_report(moved)
    assert summary_table(rep.summaries) in printed


def test_report_of_a_folder_without_database(tmp_path):
    from kauthpy.bench.store import StoreError

    with pytest.raises(StoreError, match="no kauthpy benchmark database"):
        build_report(tmp_path)


@pytest.fixture()
def results(tmp_path):
    """A results folder of a finished benchmark (fake runs), without its logs and report."""
    out = run_benchmark(plan_benchmark(bench_file(tmp_path, runs=1)), tmp_path / "o", seed=3, runner=FakeRuns())
    for p in ("report.html", "doorway.log"):
        (tmp_path / "o" / p).unlink(missing_ok=True)
    shutil.rmtree(tmp_path / "o" / "plots", ignore_errors=True)
    return tmp_path / "o", out.database


@pytest.mark.parametrize("sql, words", [
    ("UPDATE experiments SET log_file='doorway.db'", "log_file 'doorway.db' would overwrite a benchmark database"),
    ("UPDATE experiments SET log_file='../../escaped.log'", "is not a relative file name inside the results folder"),
    ("UPDATE experiments SET log_file='/tmp/abs.log'", "is not a relative file name inside the results folder"),
    ("UPDATE experiments SET log_file='report.html'", "would overwrite the HTML report"),
    ("UPDATE experiments SET experiment_index=NULL", "the database cannot be read (TypeError"),
    ("UPDATE experiments SET planners='not json'", "the database cannot be read (JSONDecodeError"),
])
def test_a_report_from_a_damaged_database_writes_nothing(results, sql, words):
    from kauthpy.bench.store import StoreError

    folder, db = results
    conn = sqlite3.connect(db)
    conn.execute(sql)
    conn.commit()
    conn.close()
    with pytest.raises(StoreError) as info:
        build_report(folder)
    assert words in info.value.message
    assert db.read_bytes()[:16] == b"SQLite format 3\x00"               # still the database, runs and all
    assert sqlite3.connect(db).execute("SELECT COUNT(*) FROM runs").fetchone()[0] == 3
    assert sorted(p.name for p in folder.iterdir() if not p.name.startswith(".")) == [db.name]
    assert not (folder.parent.parent / "escaped.log").exists()


def test_a_report_whose_outputs_are_in_the_way_writes_nothing(results):
    from kauthpy.bench.store import StoreError

    folder, db = results
    (folder / "plots").write_text("mine")
    with pytest.raises(StoreError, match="plots is a file"):
        build_report(folder)
    (folder / "plots").unlink()
    (folder / "report.html").mkdir()
    with pytest.raises(StoreError, match="report.html is a folder"):
        build_report(folder)
    assert sorted(p.name for p in folder.iterdir() if not p.name.startswith(".")) == [db.name, "report.html"]


def test_a_report_in_a_read_only_folder_says_so(tmp_path, monkeypatch):
    from kauthpy.bench import report as report_module
    from kauthpy.bench.store import StoreError

    out = run_benchmark(plan_benchmark(bench_file(tmp_path, runs=1)), tmp_path / "o", seed=1, runner=FakeRuns())

    def readonly(*args, **kwargs):
        raise sqlite3.OperationalError("attempt to write a readonly database")
    monkeypatch.setattr(report_module, "BenchmarkStore", readonly)
    with pytest.raises(StoreError, match="is read-only; copy the folder somewhere writable"):
        build_report(tmp_path / "o", out.database)
