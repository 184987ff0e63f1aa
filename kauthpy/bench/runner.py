"""Plan and run a benchmark: experiments x planner configurations x runs, one fresh process per run.

The plan (configurations, jobs, seeds) is kauthpy.bench.plan; one process per run, kauthpy.bench.zygote.

Execution: a *zygote* process (started fresh, so no OMPL random generator exists in it) loads
every experiment's problem and collision world once, then forks one child per run; the child
seeds OMPL and numpy, plans, reports and exits. `--jobs N` lets the zygote keep N children
running; `--scheduler tcp://HOST:PORT` sends the runs to a dask.distributed cluster, where
each worker thread keeps its own zygote. The parent appends every finished run to the
database at once, so Ctrl-C or a crash keeps every finished run and the same command resumes.
"""

from __future__ import annotations

import contextlib
import dataclasses
import fcntl
import os
import shutil
import platform
import socket
import subprocess
import threading
import time
from collections import deque
from dataclasses import dataclass, field
from pathlib import Path

from .. import __version__
from ..errors import KauthpyError
from ..interrupts import held
from .layout import CONSOLE_DIR, LOCK_NAME, PLOT_DIR, REPORT_NAME
from .plan import (SEED_RULE, BenchmarkPlan, Experiment, Job, PlannerConfig, derive_seed, jobs_of,  # noqa: F401
                   plan_benchmark, value_text)
from .store import BenchmarkStore, ExperimentInit, StoreError, describe, find_database
from .zygote import PlannerRuns, Zygote, crash_values, error_payload, rebuild_error, zygote_main  # noqa: F401


# --------------------------------------------------------------------------- machine facts

def cpu_info() -> str:
    """`lscpu` output (as OMPL records it), or the platform's processor name."""
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, timeout=10).stdout
    except (OSError, subprocess.SubprocessError):
        out = ""
    out = "\n".join(ln for ln in out.splitlines() if not ln.startswith(("<<<|", "|>>>")))
    return out or (platform.processor() or platform.machine() or "unknown")


def cpu_model() -> str:
    """The CPU model name and core count, e.g. 'AMD EPYC, 2 cores'."""
    name = next((ln.split(":", 1)[1].strip() for ln in cpu_info().splitlines()
                 if ln.startswith("Model name")), platform.processor() or "unknown CPU")
    return f"{name}, {os.cpu_count()} cores"


def _ompl_version() -> str:
    try:
        from importlib.metadata import version
        return "OMPL " + version("ompl")
    except Exception:  # noqa: BLE001 - metadata missing: still a valid log
        return "OMPL 0.0.0"


def _prop_text(text: str) -> str:
    return " ".join(str(text).replace(" = ", " =").split()) or "-"


def _setup_text(plan: BenchmarkPlan, e: Experiment, seed: int) -> str:
    lines = [f"kauthpy {__version__} benchmark of {plan.file}",
             f"experiment {e.spec.index + 1} of {len(plan.experiments)} ('{e.spec.name}', line {e.spec.line})",
             f"scene and query: {e.scene_file}",
             "models directories: " + (", ".join(plan.models) or "(the problem files' own search path)"),
             f"edge resolution: {plan.resolution}",
             f"time limit per run: {value_text(e.spec.max_time)} s (maxTime; the files' _Max Planning Time is "
             "not used), memory limit per run: " + value_text(e.spec.max_mem) + " MB",
             f"each run is a fresh process forked from a loaded copy of the problem; base seed {seed}; "
             + SEED_RULE,
             "solved = exact solution that passed kauthpy's re-validation (OMPL also counts "
             "approximate ones)",
             "planners:"]
    for c in e.configs:
        sweep = ", ".join(f"{k} = {v}" for k, v in c.overrides)
        lines.append(f"  {c.name}: {c.planner} from {c.problem_file}" + (f" with {sweep}" if sweep else ""))
    lines.extend(f"note: {n}" for n in e.notes)
    return "\n".join(lines) + "\n"


def wanted_settings(plan: BenchmarkPlan) -> list[dict]:
    """The plan's experiments as store.stored_settings reads them back (to say what differs)."""
    return [{"name": e.spec.name, "max_time": float(e.spec.max_time), "max_mem": float(e.spec.max_mem),
             "resolution": plan.resolution, "planners": sorted(c.name for c in e.configs)} for e in plan.experiments]


def experiment_inits(plan: BenchmarkPlan, seed: int) -> list[ExperimentInit]:
    """The database's description of every experiment."""
    host = socket.gethostname().split()[0] if socket.gethostname().split() else "localhost"
    date = time.strftime("%Y-%m-%d %H:%M:%S")
    cpu = cpu_info()
    version = _ompl_version()
    out = []
    for i, e in enumerate(plan.experiments):
        props = (("benchmark_digest", "TEXT", plan.digest),
                 ("benchmark_file", "TEXT", _prop_text(plan.file)),
                 ("experiment_index", "INTEGER", i),
                 ("kauthpy_version", "TEXT", __version__),
                 ("log_file", "TEXT", _prop_text(e.log_name)),
                 ("planners", "TEXT", "[]"),
                 ("problem_file", "TEXT", _prop_text(e.scene_file)),
                 ("resolution", "TEXT", plan.resolution))
        out.append(ExperimentInit(i, e.spec.name, e.spec.max_time, e.spec.max_mem, e.spec.run_count,
                                  str(seed), version, host, date, _setup_text(plan, e, seed), cpu,
                                  props, tuple((c.name, c.settings) for c in e.configs)))
    return out


# --------------------------------------------------------------------------- executors

def _local(zygote: Zygote, jobs: list[Job]):
    """Yield (job, values, error, note) as the runs of a local zygote finish."""
    by_key = {j.key: j for j in jobs}
    pending = deque(jobs)
    outstanding = 0
    while pending or outstanding:
        while pending and outstanding < 2 * zygote.slots:
            zygote.submit(pending.popleft())
            outstanding += 1
        _, key, values, err, note = zygote.recv()
        outstanding -= 1
        yield by_key[key], values, err, note


def _dask_task(runner, slots_key: str, job: Job):
    """On a dask worker: run one job in this worker thread's zygote (started on first use)."""
    from distributed import get_worker

    cache = get_worker().__dict__.setdefault("_kauthpy_zygotes", {})
    key = (slots_key, threading.get_ident())
    z = cache.get(key)
    if z is None or not z.alive():
        z = Zygote(runner, 1)
        try:
            z.wait_ready()
        except KauthpyError as exc:
            return ("done", job.key, None, error_payload(exc), None)
        cache[key] = z
    z.submit(job)
    return z.recv()


def _dask_close(slots_key: str) -> int:
    """On a dask worker: stop the zygotes of one benchmark; how many there were."""
    from distributed import get_worker

    cache = get_worker().__dict__.get("_kauthpy_zygotes", {})
    n = 0
    for key in [k for k in cache if k[0] == slots_key]:
        cache.pop(key).close()
        n += 1
    return n


def dask_client(address: str, timeout: float = 20.0):
    """A dask.distributed client of the scheduler at `address` (KauthpyError when it cannot be reached)."""
    try:
        from distributed import Client
    except ImportError:
        raise KauthpyError("--scheduler needs dask.distributed: pip install dask distributed") from None
    try:
        return Client(address, timeout=f"{timeout}s")
    except (OSError, TimeoutError, ValueError) as exc:
        raise KauthpyError(f"cannot reach the dask scheduler at {address}: {exc}") from None


def _dask(runner, jobs: list[Job], address, key: str, timeout: float = 20.0):
    """Yield (job, values, error, note) as the runs finish on a dask.distributed cluster (`address`: a
    scheduler address, closed at the end, or a client, left open)."""
    from distributed import as_completed

    own = isinstance(address, str)
    client = dask_client(address, timeout) if own else address
    by_key = {j.key: j for j in jobs}
    session = os.urandom(4).hex()                   # never reuse another session's task keys
    futures = [client.submit(_dask_task, runner, key, j, pure=False,
                             key=f"kauthpy-run-{key[7:19]}-{session}-{j.experiment}-{j.config}-{j.run}")
               for j in jobs]
    try:
        for fut in as_completed(futures):
            try:
                _, k, values, err, note = fut.result()
            except KauthpyError:
                raise
            except Exception as exc:  # noqa: BLE001 - e.g. kauthpy missing on a worker
                raise KauthpyError(f"a run failed on the dask cluster: {type(exc).__name__}: {exc} (every "
                                   "worker needs kauthpy and the benchmark's files at the same paths)") from None
            yield by_key[k], values, err, note
    finally:
        client.cancel(futures)
        with contextlib.suppress(Exception):
            client.run(_dask_close, key)
        if own:
            client.close()


# --------------------------------------------------------------------------- running a benchmark

@dataclass
class RunEvent:
    """What the progress display hears after each stored run."""

    done: int
    total: int
    experiment: str
    planner: str
    values: dict
    note: str | None = None


@dataclass
class BenchmarkOutcome:
    """How a benchmark invocation went."""

    plan: BenchmarkPlan
    database: Path
    seed: int
    kept: int                    # runs found in the database at the start (resumed)
    ran: int                     # runs finished and stored by this invocation
    total: int                   # runs the plan asks for
    wall_time: float             # seconds spent running (after loading)
    call_time: float             # sum over the new runs of the planning call's own wall time
    planner_time: float          # sum over the new runs of solve + simplification time
    interrupted: bool = False
    notes: list[str] = field(default_factory=list)
    logs: list[Path] = field(default_factory=list)


def prepare(plan: BenchmarkPlan, out_dir: Path, seed: int | None) -> tuple[BenchmarkStore, int, int]:
    """Open or create the database of a plan in `out_dir`; (store, base seed, runs kept)."""
    existing = find_database(out_dir, plan.digest, wanted_settings(plan)) if out_dir.is_dir() else None
    if existing is not None:
        stored = int(describe(existing)["seed"])
        if seed is not None and int(seed) != stored:
            raise StoreError(f"{existing} holds runs made with --seed {stored}; resume with --seed "
                             f"{stored} (or no --seed), or use another -o folder (nothing was changed)")
        seed = stored
    elif seed is None:
        seed = int.from_bytes(os.urandom(4), "big") % (2**31 - 1) + 1
    store, _ = BenchmarkStore.create_or_resume(out_dir, plan.db_name, plan.digest,
                                               experiment_inits(plan, int(seed)))
    wanted = {(j.experiment, plan.experiments[j.experiment].configs[j.config].name, j.run)
              for j in jobs_of(plan, int(seed))}
    kept = len(store.finished() & wanted)
    return store, int(seed), kept


@contextlib.contextmanager
def _folder_lock(out_dir: Path):
    """Hold the results folder for this process (a second benchmark into it is refused)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    fd = os.open(out_dir / LOCK_NAME, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        os.close(fd)
        raise StoreError(f"{out_dir} is in use by another running kauthpy benchmark; wait for it to "
                         "finish or use another -o folder") from None
    try:
        yield
    finally:
        os.close(fd)


def run_benchmark(plan: BenchmarkPlan, out_dir: str | Path, *, seed: int | None = None, jobs: int = 1,
                  scheduler=None, runner=None, on_event=None, save_console: bool | None = None,
                  on_start=None, connect_timeout: float = 20.0) -> BenchmarkOutcome:
    """Run (or resume) every run of a plan not yet in `out_dir`'s database; write the logs."""
    if int(jobs) < 1:
        raise KauthpyError(f"--jobs must be at least 1, found {jobs}")
    out_dir = Path(out_dir)
    if out_dir.exists() and not out_dir.is_dir():
        raise StoreError(f"output {out_dir} exists and is not a folder")
    created = not out_dir.exists()
    locked = (out_dir / LOCK_NAME).exists()
    try:
        with _folder_lock(out_dir):
            return _run(plan, out_dir, seed, int(jobs), scheduler, runner or PlannerRuns.for_plan(plan),
                        on_event, save_console, on_start, connect_timeout)
    except BaseException:
        with contextlib.suppress(OSError):      # a lock file and a folder this call made go again
            if not locked:
                (out_dir / LOCK_NAME).unlink()
            if created:
                out_dir.rmdir()
        raise


def _inputs(plan: BenchmarkPlan) -> list[Path]:
    """The files a benchmark reads: the benchmark file, its problem files and their control files."""
    from ..formats.problem_xml import parse_problem
    from ..formats.resolve import SearchPath

    files = [plan.file]
    for e in plan.experiments:
        for problem in {e.scene_file, *(c.problem_file for c in e.configs)}:
            files.append(problem)
            spec = parse_problem(problem)
            search = SearchPath.for_problem(problem, plan.models)
            files.extend(p for p in (search.find(n) for n in (spec.robot_controls, spec.obstacle_controls) if n)
                         if p is not None)
    return files


def _refuse_overwriting_inputs(plan: BenchmarkPlan, out_dir: Path) -> None:
    """A log must not replace one of the files the benchmark reads (with -o beside them)."""
    logs = [out_dir / e.log_name for e in plan.experiments]
    if not any(p.exists() for p in logs):
        return
    for log in logs:
        for given in _inputs(plan):
            with contextlib.suppress(OSError):
                if log.exists() and log.samefile(given):
                    raise StoreError(f"the log {log} would overwrite {given}, which the benchmark reads; give "
                                     "'filename' another name or use another -o folder (nothing was changed)")


def _refuse_replacing_strangers(plan: BenchmarkPlan, out_dir: Path) -> None:
    """A folder without this benchmark's database did not get its logs, report or plots from it:
    files of those names there are someone else's, and are not replaced."""
    ours = [out_dir / e.log_name for e in plan.experiments] + [out_dir / n for n in (REPORT_NAME, PLOT_DIR, CONSOLE_DIR)]
    for path in ours:
        if os.path.lexists(path) and not _empty_folder(path):      # an empty folder holds nothing to lose
            raise StoreError(f"{path} exists, and {out_dir} holds no benchmark database that says this benchmark "
                             "wrote it; move it away or use another -o folder (nothing was changed)")


def _empty_folder(path: Path) -> bool:
    try:
        return path.is_dir() and not path.is_symlink() and not any(path.iterdir())
    except OSError:
        return False


def _discard(store) -> None:
    """Close and delete a database this run created and stored nothing in."""
    store.close()
    for suffix in ("", "-wal", "-shm", "-journal"):
        with contextlib.suppress(OSError):
            Path(f"{store.path}{suffix}").unlink()


def _run(plan, out_dir, seed, jobs, scheduler, runner, on_event, save_console, on_start,
         connect_timeout) -> BenchmarkOutcome:
    console_dir = None
    if save_console if save_console is not None else any(e.spec.save_console_output for e in plan.experiments):
        console_dir = str((out_dir / CONSOLE_DIR).resolve())
    existing = find_database(out_dir, plan.digest, wanted_settings(plan)) if out_dir.is_dir() else None  # refuse early
    _refuse_overwriting_inputs(plan, out_dir)
    if existing is None:
        _refuse_replacing_strangers(plan, out_dir)
    zygote = client = None
    if scheduler is None and existing is None:      # load before creating anything
        zygote = Zygote(runner, int(jobs), console_dir)
        try:
            zygote.wait_ready()
        except BaseException:
            zygote.close()
            raise
    elif isinstance(scheduler, str) and existing is None:   # reach the cluster before creating anything
        client = scheduler = dask_client(scheduler, connect_timeout)
    try:
        store, seed, kept = prepare(plan, out_dir, seed)
    except BaseException:
        if zygote is not None:
            zygote.close()
        if client is not None:
            client.close()
        raise
    made_console = bool(console_dir) and not os.path.lexists(console_dir)
    if console_dir:
        Path(console_dir).mkdir(parents=True, exist_ok=True)
    names = {(j.experiment, j.config): plan.experiments[j.experiment].configs[j.config].name
             for j in jobs_of(plan, seed)}
    done = store.finished()
    todo = [j for j in jobs_of(plan, seed) if (j.experiment, names[(j.experiment, j.config)], j.run) not in done]
    if save_console is not None:            # the caller's choice for every experiment
        todo = [dataclasses.replace(j, console=bool(save_console)) for j in todo]
    total = plan.total_runs()
    if zygote is not None and not todo:
        zygote.close()
        zygote = None
    if todo and scheduler is None and zygote is None:    # resuming: load only if there is work
        try:
            zygote = Zygote(runner, int(jobs), console_dir)
            zygote.wait_ready()
        except BaseException:
            store.close()
            raise
    outcome = BenchmarkOutcome(plan, store.path, seed, kept, 0, total, 0.0, 0.0, 0.0)
    for e in plan.experiments:
        outcome.notes.extend(e.notes)
    if on_start is not None:
        on_start(outcome)
    t_start = time.monotonic()
    last: dict[int, float] = {}
    by_key = {j.key: j for j in todo}

    def store_run(job: Job, values, err, note) -> None:
        if err is not None:
            raise rebuild_error(err)
        cfg = plan.experiments[job.experiment].configs[job.config]
        now = time.monotonic()
        with held():                  # a run is committed whole, or not at all
            store.add_run(job.experiment, cfg.name, values, now - last.get(job.experiment, t_start))
        last[job.experiment] = now
        outcome.ran += 1
        outcome.call_time += float(values.get("call_time") or 0.0)
        outcome.planner_time += (float(values.get("time") or 0.0)
                                 + float(values.get("simplification_time") or 0.0))
        if note:
            outcome.notes.append(f"{cfg.name} run {job.run}: {note}")
        if on_event is not None:
            on_event(RunEvent(kept + outcome.ran, total, plan.experiments[job.experiment].spec.name,
                              cfg.name, values, note))

    try:
        if not todo:
            results = iter(())
        elif zygote is not None:
            results = _local(zygote, todo)
        else:
            results = _dask(runner, todo, scheduler, plan.digest, connect_timeout)
        for job, values, err, note in results:
            store_run(job, values, err, note)
    except KauthpyError:
        if existing is None and outcome.ran == 0:   # nothing stored: leave no database and no empty log
            if zygote is not None:
                zygote.close()
                zygote = None
            _discard(store)
            store = None
            if made_console:                        # and no console folder of runs it did not keep
                shutil.rmtree(console_dir, ignore_errors=True)
        raise
    except KeyboardInterrupt:
        outcome.interrupted = True
        with contextlib.suppress(KauthpyError, OSError, KeyboardInterrupt):
            while zygote is not None:             # runs that finished while we were stopping
                msg = zygote.recv(timeout=0.2)
                if msg is None:
                    break
                if msg[3] is None and msg[1] in by_key:
                    store_run(by_key[msg[1]], msg[2], None, msg[4])
    finally:
        outcome.wall_time = time.monotonic() - t_start      # the runs; closing down is not a run's cost
        if zygote is not None:
            zygote.close()
        if client is not None:
            client.close()
        if store is not None:
            try:
                outcome.logs = store.write_logs(out_dir)
            finally:
                store.close()
    return outcome


__all__ = ["BenchmarkOutcome", "BenchmarkPlan", "Experiment", "Job", "PlannerConfig", "PlannerRuns",
           "RunEvent", "Zygote", "crash_values", "cpu_info", "cpu_model", "dask_client", "derive_seed",
           "experiment_inits", "jobs_of", "plan_benchmark", "prepare", "rebuild_error",
           "run_benchmark", "zygote_main"]
