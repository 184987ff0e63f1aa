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
