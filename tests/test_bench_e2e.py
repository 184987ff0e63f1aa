"""End to end with the real planners: Kautham's s-passage benchmark files and our doorway example."""

from __future__ import annotations

import os
import signal
import sqlite3
import subprocess
import sys
import time

import pytest

from test_bench_runner import DETERMINISTIC, ROOT, runs_of
from test_bench_store import dump, statistics_script

from corpus import SHARED

SPASSAGE = SHARED / "kautham-demos" / "demos" / "OMPL_geo_demos" / "Cube-sPassage_R2"
DOORWAY = ROOT / "problems" / "bar_doorway.xml"
needs_corpus = pytest.mark.skipif(not SPASSAGE.is_dir(), reason="shared/kautham-demos not present")


def cli(*args: str, timeout: float = 600) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT)] + sys.path))
    return subprocess.run([sys.executable, "-m", "kauthpy.cli.main", "benchmark", *args], capture_output=True,
                          text=True, timeout=timeout, env=env)


@needs_corpus
def test_rrtconnect_benchmark_file_end_to_end(tmp_path):
    out = tmp_path / "results"
    r = cli(str(SPASSAGE / "benchmarking_RRTconnect.xml"), "-o", str(out), "--seed", "1", "--runs", "1",
            "--jobs", "2")
    assert r.returncode == 0, r.stderr
    for alias in ("RRTconnect_002", "RRTconnect_005", "RRTconnect_010"):
        assert any(ln.strip().startswith(alias) for ln in r.stdout.splitlines()), r.stdout
    assert "run/s" not in r.stdout + r.stderr            # a pipe gets no progress frames (a log would hold them)
    log, db = out / "resultRRTconnect.log", out / "benchmarking_RRTconnect.db"
    ref = tmp_path / "ref.db"
    statistics_script([log], ref)
    assert dump(db, run_ids=False) == dump(ref, run_ids=False)
    conn = sqlite3.connect(db)
    rows = conn.execute("SELECT status, time, graph_states, collision_checks, call_time FROM runs").fetchall()
    assert len(rows) == 3
    for status, t, states, checks, call in rows:
        assert status in (4, 5, 6) and 0 < t <= call and states > 0 and checks > 0
    assert (out / "report.html").exists() and len(list((out / "plots").glob("*.png"))) == 3


def test_sweep_on_the_doorway_example(tmp_path):
    bench = tmp_path / "doorway_sweep.xml"
    bench.write_text(f"""<Benchmark Name="doorway sweep">
  <Problem File="{DOORWAY}" PlannerAlias="RRTC"><Sweep Parameter="Range" Values="0.1 0.4"/></Problem>
  <Parameter Name="maxTime" Value="10"/>
  <Parameter Name="runCount" Value="2"/>
</Benchmark>""")
    r = cli(str(bench), "-o", str(tmp_path / "o"), "--seed", "3", "--no-progress")
    assert r.returncode == 0, r.stderr
    runs = runs_of(tmp_path / "o" / "doorway_sweep.db")
    assert sorted(runs) == [("geometric_RRTC[Range=0.1]", 0), ("geometric_RRTC[Range=0.1]", 1),
                            ("geometric_RRTC[Range=0.4]", 0), ("geometric_RRTC[Range=0.4]", 1)]
    assert all(v[2] == 1 for v in runs.values())                             # every run solved
    again = cli(str(bench), "-o", str(tmp_path / "o"), "--no-progress")
    assert again.returncode == 0 and "kept 4 finished run(s), 0 to run" in again.stderr


@pytest.mark.slow
@needs_corpus
def test_jobs_two_and_dask_equal_serial_with_real_planners(tmp_path):
    distributed = pytest.importorskip("distributed")
    from kauthpy.bench.runner import plan_benchmark, run_benchmark

    plan = plan_benchmark(SPASSAGE / "benchmarking_RRTconnect.xml", max_time=60, run_count=2)
    serial = run_benchmark(plan, tmp_path / "s", seed=5)
    par = run_benchmark(plan, tmp_path / "p", seed=5, jobs=2)
    reference = runs_of(serial.database)
    assert len(reference) == 6 and runs_of(par.database) == reference
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False, protocol="tcp",
                                  host="127.0.0.1", dashboard_address=None) as cluster:
        dask = run_benchmark(plan, tmp_path / "d", seed=5, scheduler=cluster.scheduler_address)
    assert runs_of(dask.database) == reference


@pytest.mark.slow
@needs_corpus
@pytest.mark.parametrize("sig, word, code", [(signal.SIGINT, "interrupted", 130),
                                             (signal.SIGTERM, "terminated by SIGTERM", 143)])
def test_sigint_and_resume_with_real_planners(tmp_path, sig, word, code):
    out = tmp_path / "o"
    args = [str(SPASSAGE / "benchmarking_RRTconnect.xml"), "-o", str(out), "--seed", "2", "--runs", "3",
            "--max-time", "60", "--no-progress"]
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT)] + sys.path))
    proc = subprocess.Popen([sys.executable, "-m", "kauthpy.cli.main", "benchmark", *args],
                            stderr=subprocess.PIPE, stdout=subprocess.PIPE, text=True, env=env)
    db = out / "benchmarking_RRTconnect.db"
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline and not (db.exists() and len(runs_of(db)) >= 2):
        time.sleep(0.1)
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == code, err
    kept = runs_of(db)
    assert f"{word}: {len(kept)} finished run(s) kept" in err
    r = cli(*args)
    assert r.returncode == 0, r.stderr
    assert f"kept {len(kept)} finished run(s), {9 - len(kept)} to run" in r.stderr
    full = runs_of(db)
    assert len(full) == 9 and {k: full[k] for k in kept} == kept
    assert DETERMINISTIC[0] == "run_index"


@pytest.mark.slow
@needs_corpus
def test_prm_samplers_and_threshold_sweep_on_the_s_passage(tmp_path):
    from kauthpy.bench.runner import plan_benchmark, run_benchmark

    bench = tmp_path / "spassage_prm_sweep.xml"
    bench.write_text(f"""<Benchmark Name="PRM samplers x DistanceThreshold">
  <Problem File="{SPASSAGE / 'OMPL_PRM_bigcube-s-passage_R2.xml'}" PlannerAlias="PRM">
    <Samplers Values="random halton sdk gaussian"/>
    <Sweep Parameter="DistanceThreshold" Values="0.1 0.3"/>
  </Problem>
  <Problem File="{SPASSAGE / 'OMPL_RRTconnect_bigcube-s-passage_R2_0.05.xml'}" PlannerAlias="RRTConnect">
    <Sweep Parameter="Range" Values="0.05 0.1"/>
  </Problem>
  <Parameter Name="maxTime" Value="10"/>
  <Parameter Name="runCount" Value="1"/>
</Benchmark>""")
    out = run_benchmark(plan_benchmark(bench), tmp_path / "o", seed=4, jobs=2)
    runs = runs_of(out.database, ("run_index", "solved", "status"))
    assert len(runs) == 10 and all(v[2] in (4, 5, 6) for v in runs.values())
    conn = sqlite3.connect(out.database)
    settings = dict(conn.execute("SELECT name, settings FROM plannerConfigs"))
    assert "Sampler 0(r) 1(h) 2(sdk) 3(g) = 1\n;" in settings["geometric_PRM[Sampler=halton,DistanceThreshold=0.3]"]
    assert "DistanceThreshold = 0.3\n;" in settings["geometric_PRM[Sampler=halton,DistanceThreshold=0.3]"]


def test_the_progress_bar_is_drawn_on_a_terminal(tmp_path):
    """On a terminal stderr the bar is there (on a pipe it is not: see the end-to-end test above)."""
    import pty

    import fcntl
    import struct
    import termios

    master, slave = pty.openpty()
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 100, 0, 0))     # a terminal 100 wide
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT)] + sys.path))
    bench = tmp_path / "b.xml"
    bench.write_text(f'<Benchmark Name="b"><Problem File="{DOORWAY}" PlannerAlias="RRTC"/>'
                     '<Parameter Name="runCount" Value="2"/><Parameter Name="maxTime" Value="2"/></Benchmark>')
    proc = subprocess.Popen([sys.executable, "-m", "kauthpy.cli.main", "benchmark", str(bench), "-o",
                             str(tmp_path / "o"), "--seed", "1"], stdout=subprocess.DEVNULL, stderr=slave, env=env)
    os.close(slave)
    seen = b""
    while True:
        try:
            chunk = os.read(master, 4096)
        except OSError:                   # the terminal closed: the command ended
            break
        if not chunk:
            break
        seen += chunk
    os.close(master)
    assert proc.wait(timeout=300) == 0 and b"run/s" in seen
