"""The benchmark machinery with a deterministic fake run function: store, resume, crashes, errors.

FakeRuns stands in for the planners ONLY in these tests of the machinery (database, resume,
process handling); tests/test_bench_e2e.py runs the real planners on the real benchmark files.
"""

from __future__ import annotations

import hashlib
import json
import os
import random
import re
import signal
import sqlite3
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import pytest

from kauthpy.bench.runner import plan_benchmark, run_benchmark
from kauthpy.bench.store import StoreError
from kauthpy.errors import KauthpyError

from corpus import ROOT

DOORWAY = ROOT / "problems" / "bar_doorway.xml"
DETERMINISTIC = ("run_index", "seed", "solved", "status", "approximate_solution", "correct_solution",
                 "graph_states", "collision_checks", "solution_length", "simplified_solution_length")


@dataclass(frozen=True)
class FakeRuns:
    """A run function whose every value derives from the run's seed (plus optional misbehaviour)."""

    delay: float = 0.0
    die_on: tuple = ()          # (config, run) pairs whose process dies
    raise_on: tuple = ()        # (config, run) pairs that raise
    alloc_mb: float = 0.0       # memory to hold during every run

    def load(self):
        return {"pid": os.getpid()}

    def run(self, ctx, job):
        if (job.config, job.run) in self.die_on:
            os._exit(3)
        if (job.config, job.run) in self.raise_on:
            raise ValueError(f"fake failure in run {job.run}")
        hold = bytearray(int(self.alloc_mb * 2**20)) if self.alloc_mb else None
        if hold is not None:
            for i in range(0, len(hold), 4096):
                hold[i] = 1
        rng = random.Random(job.seed)
        if self.delay:
            time.sleep(self.delay)
        ok = rng.random() < 0.75
        return {"approximate_solution": 0, "collision_checks": rng.randint(10, 10_000),
                "correct_solution": int(ok), "graph_states": rng.randint(5, 500),
                "simplification_time": 0.001 if ok else None,
                "simplified_solution_length": rng.uniform(3.0, 4.0) if ok else None,
                "solution_length": rng.uniform(4.0, 6.0) if ok else None, "solved": int(ok),
                "status": 6 if ok else 4, "time": rng.uniform(0.01, 0.5) if ok else job.time_limit}


def bench_file(tmp_path: Path, runs: int = 3, name: str = "bench.xml", ranges="0.05 0.1 0.2",
               max_mem: float = 4096) -> Path:
    p = tmp_path / name
    p.write_text(f"""<?xml version="1.0"?>
<Benchmark Name="doorway">
  <Problem File="{DOORWAY}" PlannerAlias="RRTC">
    <Sweep Parameter="Range" Values="{ranges}"/>
  </Problem>
  <Parameter Name="maxTime" Value="2"/>
  <Parameter Name="maxMem" Value="{max_mem}"/>
  <Parameter Name="runCount" Value="{runs}"/>
  <Parameter Name="filename" Value="doorway.log"/>
</Benchmark>
""")
    return p


def runs_of(db: Path, columns=DETERMINISTIC) -> dict:
    conn = sqlite3.connect(db)
    cols = ", ".join(columns)
    rows = conn.execute(f"SELECT p.name, {cols} FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid").fetchall()
    conn.close()
    return {(r[0], r[1]): r[1:] for r in rows}


def digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def test_runs_are_stored_and_deterministic(tmp_path):
    plan = plan_benchmark(bench_file(tmp_path))
    out = run_benchmark(plan, tmp_path / "a", seed=11, runner=FakeRuns())
    assert (out.kept, out.ran, out.total, out.interrupted) == (0, 9, 9, False)
    assert out.database == tmp_path / "a" / "bench.db" and out.logs == [tmp_path / "a" / "doorway.log"]
    first = runs_of(out.database)
    assert len(first) == 9 and {k[1] for k in first} == {0, 1, 2}
    again = run_benchmark(plan, tmp_path / "b", seed=11, runner=FakeRuns())
    assert runs_of(again.database) == first
    other = run_benchmark(plan, tmp_path / "c", seed=12, runner=FakeRuns())
    assert runs_of(other.database) != first


def test_rerun_resumes_and_more_runs_extend(tmp_path):
    plan = plan_benchmark(bench_file(tmp_path, runs=2))
    out = run_benchmark(plan, tmp_path / "o", seed=3, runner=FakeRuns())
    before = runs_of(out.database)
    again = run_benchmark(plan, tmp_path / "o", runner=FakeRuns())           # seed reused from the DB
    assert (again.kept, again.ran, again.seed) == (6, 0, 3)
    more = run_benchmark(plan_benchmark(bench_file(tmp_path, runs=4)), tmp_path / "o", runner=FakeRuns())
    assert (more.kept, more.ran) == (6, 6)
    after = runs_of(more.database)
    assert {k: v for k, v in after.items() if k in before} == before
    fresh = run_benchmark(plan_benchmark(bench_file(tmp_path, runs=4)), tmp_path / "f", seed=3, runner=FakeRuns())
    assert runs_of(fresh.database) == after          # resuming gives what one uninterrupted run gives
    fewer = run_benchmark(plan_benchmark(bench_file(tmp_path, runs=1)), tmp_path / "o", runner=FakeRuns())
    assert (fewer.kept, fewer.ran) == (3, 0) and runs_of(fewer.database) == after     # nothing deleted
    with sqlite3.connect(fewer.database) as db:                                       # nor miscounted
        assert db.execute("SELECT runcount FROM experiments").fetchall() == [(4,)]
    assert "4 runs per planner" in (tmp_path / "o" / fewer.plan.experiments[0].log_name).read_text()


def test_refuses_another_benchmarks_folder_and_keeps_its_runs(tmp_path):
    a = run_benchmark(plan_benchmark(bench_file(tmp_path)), tmp_path / "o", seed=1, runner=FakeRuns())
    before = digest(a.database)
    other = plan_benchmark(bench_file(tmp_path, name="other.xml", ranges="0.3 0.6"))
    with pytest.raises(StoreError, match="holds the database of another benchmark") as info:
        run_benchmark(other, tmp_path / "o", seed=1, runner=FakeRuns())
    assert "bench.db" in str(info.value) and "9 runs" in str(info.value)
    assert "has runs of geometric_RRTC[Range=0.05]" in str(info.value)          # says what differs
    slower = plan_benchmark(bench_file(tmp_path), max_time=9)
    with pytest.raises(StoreError, match="experiment 1.s maxTime was 2.0, is now 9.0"):
        run_benchmark(slower, tmp_path / "o", runner=FakeRuns())
    with pytest.raises(StoreError, match="--seed 1"):
        run_benchmark(plan_benchmark(bench_file(tmp_path)), tmp_path / "o", seed=2, runner=FakeRuns())
    assert digest(a.database) == before
    junk = tmp_path / "junk"
    junk.mkdir()
    (junk / "notes.db").write_bytes(b"not a database at all")
    with pytest.raises(StoreError, match="not a kauthpy benchmark database"):
        run_benchmark(plan_benchmark(bench_file(tmp_path)), junk, seed=1, runner=FakeRuns())
    assert (junk / "notes.db").read_bytes() == b"not a database at all"
    (tmp_path / "file").write_text("x")
    with pytest.raises(StoreError, match="not a folder"):
        run_benchmark(plan_benchmark(bench_file(tmp_path)), tmp_path / "file", runner=FakeRuns())
    stray = tmp_path / "stray"
    stray.mkdir()
    (stray / "bench.db-wal").write_bytes(b"a write-ahead log of some other database")
    with pytest.raises(StoreError, match="is left from a database that is gone"):
        run_benchmark(plan_benchmark(bench_file(tmp_path)), stray, seed=1, runner=FakeRuns())
    assert [p.name for p in stray.iterdir()] == ["bench.db-wal"]


def test_a_dead_run_process_is_a_crash_run(tmp_path):
    plan = plan_benchmark(bench_file(tmp_path, runs=2))
    out = run_benchmark(plan, tmp_path / "o", seed=5, runner=FakeRuns(die_on=((1, 0),)))
    runs = runs_of(out.database, ("run_index", "status", "solved", "time"))
    assert runs[("geometric_RRTC[Range=0.1]", 0)][1:3] == (7, 0)              # OMPL's "Crash"
    assert sum(1 for v in runs.values() if v[1] == 7) == 1
    assert any("process died" in n for n in out.notes)


def test_memory_limit_kills_the_run(tmp_path):
    plan = plan_benchmark(bench_file(tmp_path, runs=1, ranges="0.1", max_mem=200))
    out = run_benchmark(plan, tmp_path / "o", seed=5, runner=FakeRuns(alloc_mb=400, delay=2.0))
    (run,) = runs_of(out.database, ("run_index", "status", "memory")).values()
    assert run[1] == 7 and run[2] > 150
    assert any("maxMem 200 MB" in n for n in out.notes)


def test_a_run_that_outgrows_the_limit_too_fast_to_be_watched_is_a_crash_too(tmp_path):
    """A run that passes maxMem and returns before the watcher (every 50 ms) kills it is stored as a
    Crash all the same: its own peak says it passed the limit."""
    from multiprocessing.connection import Connection

    from kauthpy.bench.plan import jobs_of
    from kauthpy.bench.zygote import _run_in_child

    plan = plan_benchmark(bench_file(tmp_path, runs=2, ranges="0.1", max_mem=200))
    job = jobs_of(plan, 5)[0]
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:                                        # a run process, as the zygote forks one
        try:
            os.close(r)
            _run_in_child(FakeRuns(alloc_mb=300), {}, job, Connection(w, readable=False), None)
        finally:
            os._exit(0)
    os.close(w)
    _, key, values, err, note = Connection(r, writable=False).recv()
    os.waitpid(pid, 0)
    assert err is None and (values["status"], values["solved"]) == (7, 0) and values["memory"] > 200
    assert note.startswith("grew by") and "maxMem 200 MB" in note
    out = run_benchmark(plan, tmp_path / "o", seed=5, runner=FakeRuns(alloc_mb=300))
    runs = runs_of(out.database, ("run_index", "status", "solved", "memory")).values()
    assert [r[1:3] for r in runs] == [(7, 0), (7, 0)] and all(r[3] > 200 for r in runs)
    assert sum("maxMem 200 MB" in n for n in out.notes) == 2   # caught by the watcher or by the run itself
    fine = run_benchmark(plan_benchmark(bench_file(tmp_path, runs=2, ranges="0.1", max_mem=400)),
                         tmp_path / "p", seed=5, runner=FakeRuns(alloc_mb=300))
    assert all(r[1] != 7 for r in runs_of(fine.database, ("run_index", "status")).values())


def test_an_exception_in_a_run_stops_cleanly_and_keeps_finished_runs(tmp_path):
    plan = plan_benchmark(bench_file(tmp_path, runs=2))
    with pytest.raises(KauthpyError, match="internal error in a benchmark run: ValueError: fake failure"):
        run_benchmark(plan, tmp_path / "o", seed=5, runner=FakeRuns(raise_on=((1, 1),)))
    assert len(runs_of(tmp_path / "o" / "bench.db")) == 3
    again = run_benchmark(plan, tmp_path / "o", runner=FakeRuns())
    assert (again.kept, again.ran) == (3, 3)


def test_a_load_error_is_one_clear_error(tmp_path):
    bad = tmp_path / "collide.xml"
    bad.write_text(DOORWAY.read_text().replace("<Init>0.2 0.5 0.25</Init>", "<Init>0.5 0.9 0.25</Init>")
                   .replace("models/", str(DOORWAY.parent) + "/models/")
                   .replace("../controls/", str(DOORWAY.parent.parent) + "/controls/"))
    p = tmp_path / "b.xml"
    p.write_text(f'<Benchmark><Problem File="{bad}" PlannerAlias="A"/></Benchmark>')
    with pytest.raises(KauthpyError, match="in collision"):
        run_benchmark(plan_benchmark(p), tmp_path / "o", seed=1)
    assert not (tmp_path / "o" / "b.db").exists()


_DRIVER = """
import json, sys
sys.path.insert(0, {tests!r})
from test_bench_runner import FakeRuns
from kauthpy.bench.runner import plan_benchmark, run_benchmark
out = run_benchmark(plan_benchmark({bench!r}), {out!r}, seed=9, runner=FakeRuns(delay=0.25))
print(json.dumps({{"interrupted": out.interrupted, "ran": out.ran}}))
sys.exit(130 if out.interrupted else 0)
"""


def test_sigint_keeps_finished_runs_and_rerun_resumes(tmp_path):
    bench = bench_file(tmp_path, runs=6)
    out = tmp_path / "o"
    code = _DRIVER.format(tests=str(Path(__file__).parent), bench=str(bench), out=str(out))
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT)] + sys.path))
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True, env=env)
    db = out / "bench.db"
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        if db.exists() and len(runs_of(db)) >= 3:
            break
        time.sleep(0.05)
    proc.send_signal(signal.SIGINT)
    stdout, _ = proc.communicate(timeout=60)
    assert proc.returncode == 130
    report = json.loads(stdout.strip().splitlines()[-1])
    kept = runs_of(db)
    assert report["interrupted"] and report["ran"] == len(kept) and 3 <= len(kept) < 18
    assert (out / "doorway.log").exists()                  # the log of what was finished
    again = run_benchmark(plan_benchmark(bench), out, runner=FakeRuns())
    assert (again.kept, again.ran, again.seed) == (len(kept), 18 - len(kept), 9)
    full = runs_of(db)
    assert {k: full[k] for k in kept} == kept
    reference = run_benchmark(plan_benchmark(bench), tmp_path / "ref", seed=9, runner=FakeRuns())
    assert runs_of(reference.database) == full


def test_a_folder_in_use_is_refused(tmp_path):
    import fcntl

    from kauthpy.bench.runner import LOCK_NAME

    out = tmp_path / "o"
    out.mkdir()
    with open(out / LOCK_NAME, "w") as f:
        fcntl.flock(f, fcntl.LOCK_EX)                     # another benchmark is running here
        with pytest.raises(StoreError, match="in use by another running kauthpy benchmark"):
            run_benchmark(plan_benchmark(bench_file(tmp_path)), out, seed=1, runner=FakeRuns())
    assert not (out / "bench.db").exists()
    assert run_benchmark(plan_benchmark(bench_file(tmp_path)), out, seed=1, runner=FakeRuns()).ran == 9


@pytest.mark.parametrize("log, name, clash", [
    ("bench.db", "bench.db", "would overwrite a benchmark database"),
    ("./report.html", "report.html", "would overwrite the HTML report"),
    ("./.kauthpy-benchmark.lock", ".kauthpy-benchmark.lock", "would overwrite the folder's lock"),
    ("plots//x.log", "plots/x.log", "would write into the plots folder"),
    ("console/a.log", "console/a.log", "would write into the console output folder"),
    ("x" * 300 + ".log", "x" * 300 + ".log", "has a path component longer than 255 bytes")])
def test_a_log_name_that_would_overwrite_the_folders_own_files_is_refused(tmp_path, log, name, clash):
    p = bench_file(tmp_path)
    p.write_text(p.read_text().replace('Value="doorway.log"', f'Value="{log}"'))
    with pytest.raises(KauthpyError, match=f"the log name '{re.escape(name)}' {re.escape(clash)}") as info:
        plan_benchmark(p)
    assert info.value.file == str(p) and info.value.element == "Benchmark"


def test_a_log_that_would_replace_an_input_is_refused_and_nothing_is_changed(tmp_path):
    """With -o beside the inputs, a 'filename' naming the problem's control file is refused before any
    run, and a refused folder keeps no lock file of ours."""
    scene = tmp_path / "scene"
    scene.mkdir()
    models = DOORWAY.parent / "models"
    (scene / "bar_planar.cntr").write_bytes((ROOT / "controls" / "bar_planar.cntr").read_bytes())
    problem = scene / "doorway.xml"
    problem.write_text(DOORWAY.read_text().replace('"models/', f'"{models}/')
                       .replace("../controls/bar_planar.cntr", "bar_planar.cntr"))
    before = (scene / "bar_planar.cntr").read_bytes()
    bench = bench_file(scene, runs=1)
    bench.write_text(bench.read_text().replace(str(DOORWAY), str(problem))
                     .replace('Value="doorway.log"', 'Value="bar_planar.cntr"'))
    with pytest.raises(KauthpyError, match="bar_planar.cntr, which the benchmark reads"):
        run_benchmark(plan_benchmark(bench), scene, seed=1, runner=FakeRuns())
    assert (scene / "bar_planar.cntr").read_bytes() == before
    assert not (scene / ".kauthpy-benchmark.lock").exists() and not list(scene.glob("*.db"))


def test_console_files_are_numbered_as_the_plots_are(tmp_path):
    plan = plan_benchmark(bench_file(tmp_path, runs=2, ranges="0.1 0.2"))
    out = run_benchmark(plan, tmp_path / "o", seed=1, runner=FakeRuns(), save_console=True)
    names = sorted(p.name for p in (tmp_path / "o" / "console").iterdir())
    assert names == ["e1_c1_r0.txt", "e1_c1_r1.txt", "e1_c2_r0.txt", "e1_c2_r1.txt"] and out.ran == 4


def test_console_output_is_kept_for_the_experiments_that_ask_and_holds_ompls_messages(tmp_path):
    """saveConsoleOutput is per <Benchmark>: only that experiment's runs get console files, and a file
    holds what OMPL said about the run (as OMPL's benchmark keeps it), not an empty file."""
    one = bench_file(tmp_path, runs=1, ranges="0.1").read_text()
    body = one.split("?>", 1)[1]
    saving = body.replace('<Parameter Name="filename" Value="doorway.log"/>',
                          '<Parameter Name="filename" Value="a.log"/>\n  '
                          '<Parameter Name="saveConsoleOutput" Value="true"/>')
    quiet = body.replace('Name="doorway"', 'Name="quiet"').replace('Value="doorway.log"', 'Value="b.log"')
    bench = tmp_path / "two.xml"
    bench.write_text('<?xml version="1.0"?>' + saving + quiet)
    out = run_benchmark(plan_benchmark(bench), tmp_path / "o", seed=1)
    files = sorted((tmp_path / "o" / "console").iterdir())
    assert out.ran == 2 and [f.name for f in files] == ["e1_c1_r0.txt"]
    text = files[0].read_text()
    assert "kauthpy benchmark run: experiment 1, configuration 1, run 0" in text
    assert "RRTConnect" in text and "Created" in text, text


@pytest.mark.parametrize("name", ["report.html", "plots", "result.log"])
def test_a_folder_without_this_benchmarks_database_keeps_its_own_files(tmp_path, name):
    """A report, plots or a log of the same name that no database of this benchmark accounts for is
    someone else's: refused, nothing changed.  A finished benchmark's own are rebuilt on resume."""
    plan = plan_benchmark(bench_file(tmp_path))
    out = tmp_path / "o"
    out.mkdir()
    log = out / plan.experiments[0].log_name
    stranger = log if name == "result.log" else out / name
    stranger.write_text("precious")
    with pytest.raises(StoreError, match=f"{re.escape(str(stranger))} exists, and .* holds no benchmark database"):
        run_benchmark(plan, out, seed=1, runner=FakeRuns())
    assert stranger.read_text() == "precious" and sorted(p.name for p in out.iterdir()) == [stranger.name]
    stranger.unlink()
    run_benchmark(plan, out, seed=1, runner=FakeRuns())
    run_benchmark(plan, out, runner=FakeRuns())          # its own files: rewritten without a word
    assert log.exists()


def test_a_killed_runs_half_made_database_is_removed_when_a_new_one_is_made(tmp_path):
    from kauthpy.fileio import ORPHAN_AGE

    plan = plan_benchmark(bench_file(tmp_path))
    out = tmp_path / "o"
    out.mkdir()
    first = run_benchmark(plan, tmp_path / "probe", seed=1, runner=FakeRuns())   # the database's name
    name = first.database.name
    old = time.time() - 2 * ORPHAN_AGE
    orphans = [out / f".{name}.{2 ** 22 + 777}.partial{s}" for s in ("", "-journal")]
    for p in orphans:
        p.write_bytes(b"half")
        os.utime(p, (old, old))
    run_benchmark(plan, out, seed=1, runner=FakeRuns())
    assert not any(p.exists() for p in orphans) and (out / name).exists()


class _Refusing(FakeRuns):
    def run(self, ctx, job):
        print("console text of a run that is refused")
        raise KauthpyError("the planner refuses this problem")


def test_a_benchmark_whose_first_run_fails_leaves_nothing_and_runs_again_there(tmp_path):
    """Its console folder went with its empty database: a rerun is not refused as someone else's folder."""
    plan = plan_benchmark(bench_file(tmp_path))
    out = tmp_path / "o"
    with pytest.raises(KauthpyError, match="refuses"):
        run_benchmark(plan, out, seed=1, runner=_Refusing(), save_console=True)
    assert not out.exists()
    assert run_benchmark(plan, out, seed=1, runner=FakeRuns(), save_console=True).ran == 9
