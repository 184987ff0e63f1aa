"""--jobs N and a dask.distributed cluster give, per seed, exactly the runs of a serial benchmark."""

from __future__ import annotations

import pytest

from kauthpy.bench.runner import plan_benchmark, run_benchmark
from test_bench_runner import FakeRuns, bench_file, runs_of


def test_jobs_two_equals_serial(tmp_path):
    plan = plan_benchmark(bench_file(tmp_path, runs=4))
    serial = run_benchmark(plan, tmp_path / "s", seed=31, runner=FakeRuns(delay=0.02))
    par = run_benchmark(plan, tmp_path / "p", seed=31, jobs=2, runner=FakeRuns(delay=0.02))
    assert par.ran == serial.ran == 12
    assert runs_of(par.database) == runs_of(serial.database)


def test_dask_local_cluster_equals_serial(tmp_path):
    distributed = pytest.importorskip("distributed")
    plan = plan_benchmark(bench_file(tmp_path, runs=2))
    serial = run_benchmark(plan, tmp_path / "s", seed=32, runner=FakeRuns())
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False, protocol="tcp",
                                  host="127.0.0.1", dashboard_address=None) as cluster:
        out = run_benchmark(plan, tmp_path / "d", seed=32, scheduler=cluster.scheduler_address,
                            runner=FakeRuns())
    assert cluster.scheduler_address.startswith("tcp://127.0.0.1:")
    assert out.ran == 6
    assert runs_of(out.database) == runs_of(serial.database)


def test_unreachable_scheduler_is_a_clear_error(tmp_path):
    pytest.importorskip("distributed")
    from kauthpy.errors import KauthpyError

    plan = plan_benchmark(bench_file(tmp_path, runs=1))
    with pytest.raises(KauthpyError, match="cannot reach the dask scheduler"):
        run_benchmark(plan, tmp_path / "d", seed=1, scheduler="tcp://127.0.0.1:9", runner=FakeRuns(),
                      connect_timeout=1.0)
    assert not (tmp_path / "d").exists()              # nothing written: no folder, database or log
    (tmp_path / "mine").mkdir()
    with pytest.raises(KauthpyError, match="cannot reach the dask scheduler"):
        run_benchmark(plan, tmp_path / "mine", seed=1, scheduler="tcp://127.0.0.1:9", runner=FakeRuns(),
                      connect_timeout=1.0)
    assert [p.name for p in (tmp_path / "mine").iterdir() if not p.name.startswith(".")] == []
