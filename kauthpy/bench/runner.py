"""Plan and run a benchmark: experiments x planner configurations x runs, one fresh process per run.

Planning turns a parsed benchmark file into planner configurations (each `<Problem>` with its
own planner parameters, expanded by its sweeps) and jobs whose seeds derive from the base
seed alone, so a run's result does not depend on where or when it runs.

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
import hashlib
import itertools
import json
import math
import os
import platform
import resource
import signal
import socket
import subprocess
import sys
import threading
import time
import traceback
import warnings
from collections import deque
from dataclasses import dataclass, field
from multiprocessing.connection import Connection, wait
from pathlib import Path

from .. import __version__
from ..errors import KauthpyError, PlannerError
from ..formats.benchmark_xml import SAMPLER_KEY, BenchmarkSpec, ExperimentSpec, ProblemEntry, parse_benchmark
from ..formats.problem_xml import ProblemSpec, parse_problem
from .log import STATUS_CODES
from .store import BenchmarkStore, ExperimentInit, StoreError, describe, find_database

KILL_GRACE = 10.0          # seconds beyond 2 x maxTime before a run is killed and recorded as a crash
LOCK_NAME = ".kauthpy-benchmark.lock"
SEED_RULE = "run seed = 1 + sha256('seed/experiment/planner/run') mod (2^31 - 1)"


# --------------------------------------------------------------------------- the plan

@dataclass(frozen=True)
class PlannerConfig:
    """One planner configuration of an experiment: a problem entry with one point of its sweeps."""

    label: str                          # alias plus swept values, e.g. RRTC[Range=0.5]
    name: str                           # the planner's name in the log and database
    planner: str                        # Kautham planner name (omplRRTConnect)
    problem_file: Path                  # the file whose <Planner> section it uses
    overrides: tuple[tuple[str, str], ...]   # swept parameters (Kautham key, value text)
    settings: tuple[str, ...]           # "key = value" lines: the effective parameters
    line: int


@dataclass(frozen=True)
class Experiment:
    """One <Benchmark> element, planned."""

    spec: ExperimentSpec
    scene_file: Path                    # the first problem: robots, obstacles, controls, query
    configs: tuple[PlannerConfig, ...]
    log_name: str
    notes: tuple[str, ...] = ()


@dataclass(frozen=True)
class BenchmarkPlan:
    """Everything needed to run a benchmark file, before any run."""

    file: Path
    experiments: tuple[Experiment, ...]
    models: tuple[str, ...]
    resolution: str
    digest: str

    @property
    def db_name(self) -> str:
        """The database file name: the benchmark file's stem."""
        return self.file.stem + ".db"

    def total_runs(self) -> int:
        """Runs the plan asks for."""
        return sum(len(e.configs) * e.spec.run_count for e in self.experiments)


@dataclass(frozen=True)
class Job:
    """One run: which experiment and configuration, the run index and its seed."""

    experiment: int
    config: int
    run: int
    seed: int
    time_limit: float
    max_mem: float

    @property
    def key(self) -> tuple[int, int, int]:
        return (self.experiment, self.config, self.run)


def derive_seed(base: int, experiment: int, planner: str, run: int) -> int:
    """The seed of one run, from the base seed only (independent of the order of execution)."""
    h = hashlib.sha256(f"{base}/{experiment}/{planner}/{run}".encode()).digest()
    return 1 + int.from_bytes(h[:8], "big") % (2**31 - 1)


def _num(v) -> str:
    if v is None:
        return "auto"
    f = float(v)
    return str(int(f)) if f.is_integer() and abs(f) < 1e15 else repr(f)


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _scene_key(spec: ProblemSpec) -> tuple:
    ents = tuple((e.kind, e.file, e.scale, e.home, tuple(sorted(e.limits.items())), e.weight_se3,
                  e.kautham_name, e.collision) for e in spec.robots + spec.obstacles)
    q = spec.query
    query = (tuple((k, v) for k, v, _ in q.samples), q.init_obs,
             tuple((n, a, b) for n, a, b, _ in q.robot_controls),
             tuple((n, a) for n, a, _ in q.obstacle_controls))
    return ents, spec.robot_controls, spec.obstacle_controls, query, tuple(
        (a.robot, a.link, a.obstacle) for a in spec.attached)


def _sweep_points(entry: ProblemEntry) -> list[tuple[tuple[str, str, str], ...]]:
    """Every combination of the entry's sweeps: tuples of (key, value, label-part)."""
    axes = []
    for s in entry.sweeps:
        short = "Sampler" if s.parameter == SAMPLER_KEY else s.parameter
        axes.append([(s.parameter, v, f"{short}={lab}") for v, lab in zip(s.values, s.labels)])
    return list(itertools.product(*axes)) if axes else [()]


def _configs(exp: ExperimentSpec, file: str, notes: list[str]) -> list[PlannerConfig]:
    from ..motion.params import KauthpyWarning, param_specs, resolve_params
    from ..motion.registry import get_planner

    out: list[PlannerConfig] = []
    labels: dict[str, int] = {}
    for entry in exp.problems:
        spec = parse_problem(entry.file)
        pname = spec.planner.name
        try:
            get_planner(pname)
        except PlannerError as e:
            raise PlannerError(f"{entry.written}: {e.message}", file=file, line=entry.line,
                               element="Problem") from None
        specs = param_specs(pname)
        for s in entry.sweeps:
            if s.parameter == SAMPLER_KEY and SAMPLER_KEY not in specs:
                raise PlannerError(f"<Samplers>: {pname} ({entry.written}) has no sampler parameter; "
                                   "only the PRM planners choose a sampler", file=file, line=s.line,
                                   element=s.element)
            for v in s.values:
                try:
                    resolve_params(pname, {s.parameter: v}, strict=True)
                except PlannerError as e:
                    raise PlannerError(e.message, file=file, line=s.line, element=s.element) from None
        file_params = {k: v for k, v, _ in spec.planner.params}
        alias = entry.alias or (pname[4:] if pname.startswith("ompl") else pname)
        for point in _sweep_points(entry):
            overrides = tuple((k, v) for k, v, _ in point)
            label = alias + ("[" + ",".join(lab for _, _, lab in point) + "]" if point else "")
            if label in labels:
                raise PlannerError(f"planner name '{label}' is already used on line {labels[label]}; "
                                   "give the problems distinct PlannerAlias values", file=file,
                                   line=entry.line, element="Problem")
            labels[label] = entry.line
            merged = dict(file_params)
            merged.update(overrides)
            merged["_Max Planning Time"] = exp.max_time
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always", KauthpyWarning)
                try:
                    eff = resolve_params(pname, merged, strict=False)
                except PlannerError as e:
                    raise PlannerError(f"{entry.written}: {e.message}", file=file, line=entry.line,
                                       element="Problem") from None
            for w in caught:
                msg = f"{entry.written}: {w.message}"
                if msg not in notes:
                    notes.append(msg)
            settings = (f"planner = {pname}", f"planner file = {entry.written}") + tuple(
                f"{k} = {_num(v)}" for k, v in eff.items())
            out.append(PlannerConfig(label, "geometric_" + label, pname, entry.file, overrides,
                                     settings, entry.line))
    return out


def plan_benchmark(spec: BenchmarkSpec | str | Path, *, models: tuple[str, ...] = (),
                   resolution: str = "default", max_time: float | None = None,
                   run_count: int | None = None) -> BenchmarkPlan:
    """Plan a benchmark file (or parsed spec): configurations, log names and the digest."""
    if resolution not in ("default", "kautham"):
        raise KauthpyError(f"resolution must be 'default' or 'kautham', found {resolution!r}")
    if not isinstance(spec, BenchmarkSpec):
        spec = parse_benchmark(spec)
    file = str(spec.file)
    exps = []
    used_logs: set[str] = set()
    for e in spec.experiments:
        if max_time is not None or run_count is not None:
            e = dataclasses.replace(e, max_time=float(max_time) if max_time is not None else e.max_time,
                                    run_count=int(run_count) if run_count is not None else e.run_count)
        notes: list[str] = []
        configs = _configs(e, file, notes)
        scene = parse_problem(e.problems[0].file)
        for entry in e.problems[1:]:
            if _scene_key(parse_problem(entry.file)) != _scene_key(scene):
                notes.append(f"{entry.written}: its robots, obstacles, controls or query differ from "
                             f"those of {e.problems[0].written}; like Kautham, kauthpy benchmarks every "
                             "planner of an experiment on the first problem's scene and query")
        if e.filename:
            log = e.filename
        else:
            log = spec.file.stem + (f"_{e.index + 1}" if len(spec.experiments) > 1 else "") + ".log"
        if log in used_logs:
            raise KauthpyError(f"two experiments would write the log {log}; give them 'filename' "
                               "parameters", file=file, line=e.line, element="Benchmark")
        used_logs.add(log)
        exps.append(Experiment(e, e.problems[0].file, tuple(configs), log, tuple(notes)))
    ident = {"scheme": "kauthpy-benchmark-1", "resolution": resolution, "experiments": [
        {"name": x.spec.name, "index": x.spec.index, "max_time": x.spec.max_time,
         "max_mem": x.spec.max_mem, "scene": _sha256(x.scene_file),
         "configs": [[c.name, c.planner, list(c.settings), _sha256(c.problem_file)] for c in x.configs]}
        for x in exps]}
    digest = "sha256:" + hashlib.sha256(json.dumps(ident, sort_keys=True).encode()).hexdigest()
    return BenchmarkPlan(spec.file, tuple(exps), tuple(str(m) for m in models), resolution, digest)


def jobs_of(plan: BenchmarkPlan, seed: int) -> list[Job]:
    """Every run of the plan, planner by planner as OMPL runs them, with its derived seed."""
    out = []
    for ei, e in enumerate(plan.experiments):
        for ci, c in enumerate(e.configs):
            for r in range(e.spec.run_count):
                out.append(Job(ei, ci, r, derive_seed(seed, ei, c.name, r), e.spec.max_time,
                               e.spec.max_mem))
    return out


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
             f"time limit per run: {_num(e.spec.max_time)} s (maxTime; the files' _Max Planning Time is "
             "not used), memory limit per run: " + _num(e.spec.max_mem) + " MB",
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


# --------------------------------------------------------------------------- what a run does

@dataclass(frozen=True)
class PlannerRuns:
    """The real run function: kauthpy.planning.plan on the experiment's loaded problem and world."""

    experiments: tuple[tuple[str, tuple[tuple[str, tuple[tuple[str, str], ...]], ...]], ...]
    models: tuple[str, ...] = ()
    resolution: str = "default"

    @classmethod
    def for_plan(cls, plan: BenchmarkPlan) -> "PlannerRuns":
        """The run function of a plan: scene file and (planner file, overrides) per configuration."""
        return cls(tuple((str(e.scene_file), tuple((str(c.problem_file), c.overrides) for c in e.configs))
                         for e in plan.experiments), plan.models, plan.resolution)

    def load(self):
        """Load every experiment's problem and collision world (in the zygote, before any fork)."""
        from ..collision.pybullet_world import PybulletWorld
        from ..model.problem import load_problem
        from ..planning import motion_problem

        ctx = {}
        scenes: dict[str, tuple] = {}                   # experiments on one scene share its world
        for ei, (scene, configs) in enumerate(self.experiments):
            if scene not in scenes:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    loaded = load_problem(scene, self.models)
                w = PybulletWorld(loaded)
                motion_problem(loaded, w)               # refuses a colliding init or goal now
                scenes[scene] = (loaded, w)
            problem, world = scenes[scene]
            for ci, (pfile, overrides) in enumerate(configs):
                planner = parse_problem(pfile).planner
                p = dataclasses.replace(problem, spec=dataclasses.replace(problem.spec, planner=planner))
                ctx[(ei, ci)] = (p, world, dict(overrides))
        return ctx

    def run(self, ctx, job: Job) -> dict:
        """Plan one run; the database columns it fills."""
        from ..planning import plan

        problem, world, overrides = ctx[(job.experiment, job.config)]
        out = plan(problem, params=overrides, time_limit=job.time_limit, seed=job.seed,
                   resolution=self.resolution, world=world)
        r = out.result
        exact = r.status.name == "EXACT"
        approx = r.status.name == "APPROXIMATE"
        return {"approximate_solution": int(approx), "collision_checks": int(r.collision_checks),
                "correct_solution": int(exact and not out.failures), "graph_states": int(r.num_states),
                "simplification_time": float(r.simplify_time) if exact else None,
                "simplified_solution_length": float(r.length) if exact else None,
                "solution_difference": float(r.approx_difference) if approx else None,
                "solution_length": float(r.raw_length) if (exact or approx) else None,
                "solved": int(out.solved), "status": STATUS_CODES.get(r.status.name, 0),
                "time": float(r.solve_time)}


# --------------------------------------------------------------------------- the zygote

def _error_payload(exc: BaseException) -> tuple:
    if isinstance(exc, KauthpyError):
        return (type(exc).__module__, type(exc).__qualname__, exc.message, exc.file, exc.line,
                exc.element, "")
    return ("", "", f"{type(exc).__name__}: {exc}", None, None, None,
            "".join(traceback.format_exception(type(exc), exc, exc.__traceback__)))


def rebuild_error(payload: tuple) -> KauthpyError:
    """The KauthpyError a zygote or run reported (its class when importable)."""
    mod, qual, message, file, line, element, tb = payload
    cls = KauthpyError
    if mod and qual:
        try:
            cand = getattr(__import__(mod, fromlist=[qual]), qual)
            if isinstance(cand, type) and issubclass(cand, KauthpyError):
                cls = cand
        except Exception:  # noqa: BLE001
            pass
    if not mod:
        message = "internal error in a benchmark run: " + message + (
            f"\n{tb}" if os.environ.get("KAUTHPY_TRACEBACK") else " (set KAUTHPY_TRACEBACK=1 to see it)")
    return cls(message, file=file, line=line, element=element)


def _rss_mb(pid: int | str = "self") -> float:
    try:
        with open(f"/proc/{pid}/statm", encoding="ascii") as f:
            return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20
    except (OSError, ValueError, IndexError):
        return math.nan


def _run_in_child(runner, ctx, job: Job, results: Connection, console: str | None) -> None:
    """In a run process: plan, measure, report (the caller exits)."""
    fd = os.open(console or os.devnull, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
    os.dup2(fd, 1)
    os.dup2(fd, 2)
    os.close(fd)
    warnings.simplefilter("ignore")
    rss0 = _rss_mb()
    t0 = time.perf_counter()
    try:
        values = dict(runner.run(ctx, job))
        err = None
    except BaseException as exc:  # noqa: BLE001 - reported to the parent, never a traceback
        values, err = None, _error_payload(exc)
    call = time.perf_counter() - t0
    if values is not None:
        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
        values.update({"call_time": call, "memory": max(0.0, peak - rss0) if rss0 == rss0 else None,
                       "run_index": job.run, "seed": job.seed})
    results.send(("done", job.key, values, err))


def crash_values(job: Job, elapsed: float, memory: float | None) -> dict:
    """The run record of a run whose process died or was killed (OMPL's 'Crash' status)."""
    return {"approximate_solution": 0, "correct_solution": 0, "solved": 0,
            "status": STATUS_CODES["CRASH"], "time": elapsed, "call_time": elapsed,
            "memory": memory, "run_index": job.run, "seed": job.seed}


@dataclass(eq=False)
class _Child:
    """A forked run process, seen from the zygote."""

    pid: int
    jobs: Connection                 # zygote -> child: its one job
    results: Connection              # child -> zygote: its one result
    base: float                      # the zygote's resident memory at the fork, MB
    job: Job | None = None
    start: float = 0.0
    peak: float = 0.0                # peak growth of its resident memory, MB


class _Forker:
    """The zygote's work: fork run processes (one spare kept ready), watch them, report results."""

    def __init__(self, conn: Connection, runner, ctx, slots: int, console_dir: str | None):
        self.conn, self.runner, self.ctx, self.slots = conn, runner, ctx, slots
        self.console_dir = console_dir
        self.queue: deque[Job] = deque()
        self.running: dict[Connection, _Child] = {}
        self.spare: _Child | None = None
        self.exited: list[int] = []          # reported, not yet reaped
        self.stopping = False

    def fork(self) -> _Child:
        """A new run process, waiting for its job."""
        jr, jw = os.pipe()
        rr, rw = os.pipe()
        base = _rss_mb()
        pid = os.fork()
        if pid == 0:
            try:
                os.close(jw)
                os.close(rr)
                self.conn.close()
                for c in list(self.running.values()) + ([self.spare] if self.spare else []):
                    c.jobs.close()
                    c.results.close()
                jobs, results = Connection(jr, writable=False), Connection(rw, readable=False)
                try:
                    job = jobs.recv()
                except (EOFError, OSError):
                    os._exit(0)
                console = None
                if self.console_dir:
                    console = os.path.join(self.console_dir,
                                           f"e{job.experiment}_c{job.config}_r{job.run}.txt")
                _run_in_child(self.runner, self.ctx, job, results, console)
            finally:
                os._exit(0)
        os.close(jr)
        os.close(rw)
        return _Child(pid, Connection(jw, readable=False), Connection(rr, writable=False), base)

    def kill(self, child: _Child) -> None:
        """Kill a run process and close its pipes."""
        with contextlib.suppress(ProcessLookupError):
            os.kill(child.pid, signal.SIGKILL)
        for c in (child.jobs, child.results):
            with contextlib.suppress(OSError):
                c.close()
        self.exited.append(child.pid)

    def stop(self) -> None:
        """Drop everything: running runs, the spare, the queue."""
        self.stopping = True
        self.queue.clear()
        for child in list(self.running.values()) + ([self.spare] if self.spare else []):
            self.kill(child)
        self.running.clear()
        self.spare = None

    def start_jobs(self) -> None:
        """Hand queued jobs to free slots, then keep one spare process ready."""
        while self.queue and len(self.running) < self.slots:
            child, self.spare = self.spare or self.fork(), None
            child.job, child.start = self.queue.popleft(), time.monotonic()
            child.jobs.send(child.job)
            self.running[child.results] = child
        if self.spare is None and (self.queue or self.running):
            self.spare = self.fork()

    def collect(self, child: _Child) -> None:
        """A run process reported (or died): pass its result on."""
        del self.running[child.results]
        try:
            msg = child.results.recv()
        except (EOFError, OSError):
            msg = ("done", child.job.key, crash_values(child.job, time.monotonic() - child.start,
                                                       child.peak or None), None, "the run process died")
        for c in (child.jobs, child.results):
            c.close()
        self.exited.append(child.pid)
        self.conn.send(msg)

    def watch(self) -> None:
        """Reap exited processes; kill runs over their time or memory limit (a 'Crash' run)."""
        for pid in self.exited[:]:
            with contextlib.suppress(ChildProcessError):
                if os.waitpid(pid, os.WNOHANG)[0] == 0:
                    continue
            self.exited.remove(pid)
        now = time.monotonic()
        for child in list(self.running.values()):
            grown = _rss_mb(child.pid) - child.base         # NaN without /proc
            if grown == grown:
                child.peak = max(child.peak, grown)
            job = child.job
            why = None
            if now - child.start > 2 * job.time_limit + KILL_GRACE:
                why = f"killed after {now - child.start:.1f} s (maxTime {job.time_limit:g} s)"
            elif grown == grown and grown > job.max_mem:
                why = f"killed after growing by {grown:.0f} MB (maxMem {job.max_mem:g} MB)"
            if why:
                del self.running[child.results]
                self.kill(child)
                self.conn.send(("done", job.key, crash_values(job, now - child.start, child.peak), None, why))

    def serve(self) -> None:
        """Run jobs until the parent says stop or goes away."""
        try:
            while not self.stopping:
                self.start_jobs()
                busy = self.running or self.exited
                for c in wait([self.conn] + list(self.running), timeout=0.05 if busy else None):
                    if c is not self.conn:
                        if c in self.running:
                            self.collect(self.running[c])
                        continue
                    try:
                        msg = self.conn.recv()
                    except (EOFError, OSError):
                        msg = ("stop",)
                    if msg[0] == "run":
                        self.queue.append(msg[1])
                    elif msg[0] == "stop":
                        self.stop()
                        break
                self.watch()
        finally:
            self.stop()
            for pid in self.exited:
                with contextlib.suppress(ChildProcessError):
                    os.waitpid(pid, 0)


def zygote_main(fd: int) -> None:
    """Entry point of a zygote process: receive (runner, slots, console dir), load, serve runs."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)     # the parent decides what an interrupt means
    conn = Connection(fd)
    try:
        runner, slots, console_dir = conn.recv()
        ctx = runner.load()
    except (EOFError, OSError):
        return
    except BaseException as exc:  # noqa: BLE001 - sent to the parent as one clear error
        conn.send(("error", _error_payload(exc)))
        return
    conn.send(("ready",))
    _Forker(conn, runner, ctx, max(1, int(slots)), console_dir).serve()


class Zygote:
    """A fresh Python process holding the loaded problems; it forks one child per run."""

    def __init__(self, runner, slots: int = 1, console_dir: str | None = None):
        parent, child = socket.socketpair()
        env = dict(os.environ)
        env.setdefault("PYTHONHASHSEED", "0")
        for k in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
            env.setdefault(k, "1")
        paths = [p for p in sys.path if p and os.path.isdir(p)]
        env["PYTHONPATH"] = os.pathsep.join(paths + [env.get("PYTHONPATH", "")]).rstrip(os.pathsep)
        fd = child.fileno()
        code = f"from kauthpy.bench.runner import zygote_main; zygote_main({fd})"
        self.proc = subprocess.Popen([sys.executable, "-c", code], pass_fds=(fd,), env=env,
                                     stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                     start_new_session=True)
        child.close()
        self.conn = Connection(parent.detach())
        self.conn.send((runner, slots, console_dir))
        self.slots = slots

    def wait_ready(self) -> None:
        """Block until the problems are loaded; raise the zygote's error if loading failed."""
        try:
            msg = self.conn.recv()
        except (EOFError, OSError):
            code = self.proc.wait()
            raise KauthpyError(f"the benchmark process exited (code {code}) before loading the "
                               "problems") from None
        if msg[0] == "error":
            self.close()
            raise rebuild_error(msg[1])

    def submit(self, job: Job) -> None:
        """Queue one run."""
        self.conn.send(("run", job))

    def recv(self, timeout: float | None = None):
        """The next finished run ("done", key, values, error, note), or None after `timeout`."""
        if timeout is not None and not self.conn.poll(timeout):
            return None
        try:
            msg = self.conn.recv()
        except (EOFError, OSError):
            raise KauthpyError(f"the benchmark process died (exit code {self.proc.poll()})") from None
        return msg + (None,) * (5 - len(msg))

    def alive(self) -> bool:
        """Whether the zygote process still runs."""
        return self.proc.poll() is None

    def close(self) -> None:
        """Stop the zygote and its running children (unfinished runs are dropped)."""
        with contextlib.suppress(OSError):
            self.conn.send(("stop",))
        with contextlib.suppress(OSError):
            self.conn.close()
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()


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
            return ("done", job.key, None, _error_payload(exc), None)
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


def _dask(runner, jobs: list[Job], address, key: str, timeout: float = 20.0):
    """Yield (job, values, error, note) as the runs finish on a dask.distributed cluster."""
    try:
        from distributed import Client, as_completed
    except ImportError:
        raise KauthpyError("--scheduler needs dask.distributed: pip install dask distributed") from None
    try:
        client = address if not isinstance(address, str) else Client(address, timeout=f"{timeout}s")
    except (OSError, TimeoutError, ValueError) as exc:
        raise KauthpyError(f"cannot reach the dask scheduler at {address}: {exc}") from None
    own = isinstance(address, str)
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


@contextlib.contextmanager
def _sigint_deferred():
    """Hold Ctrl-C while a run is being committed (main thread only), then deliver it."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    hit = []
    old = signal.signal(signal.SIGINT, lambda *a: hit.append(a))
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)
        if hit:
            raise KeyboardInterrupt


def prepare(plan: BenchmarkPlan, out_dir: Path, seed: int | None) -> tuple[BenchmarkStore, int, int]:
    """Open or create the database of a plan in `out_dir`; (store, base seed, runs kept)."""
    existing = find_database(out_dir, plan.digest) if out_dir.is_dir() else None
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
    with _folder_lock(out_dir):
        return _run(plan, out_dir, seed, int(jobs), scheduler, runner or PlannerRuns.for_plan(plan),
                    on_event, save_console, on_start, connect_timeout)


def _run(plan, out_dir, seed, jobs, scheduler, runner, on_event, save_console, on_start,
         connect_timeout) -> BenchmarkOutcome:
    console_dir = None
    if save_console if save_console is not None else any(e.spec.save_console_output for e in plan.experiments):
        console_dir = str((out_dir / "console").resolve())
    existing = find_database(out_dir, plan.digest) if out_dir.is_dir() else None  # refuse early
    zygote = None
    if scheduler is None and existing is None:      # load before creating anything
        zygote = Zygote(runner, int(jobs), console_dir)
        try:
            zygote.wait_ready()
        except BaseException:
            zygote.close()
            raise
    try:
        store, seed, kept = prepare(plan, out_dir, seed)
    except BaseException:
        if zygote is not None:
            zygote.close()
        raise
    if console_dir:
        Path(console_dir).mkdir(parents=True, exist_ok=True)
    names = {(j.experiment, j.config): plan.experiments[j.experiment].configs[j.config].name
             for j in jobs_of(plan, seed)}
    done = store.finished()
    todo = [j for j in jobs_of(plan, seed) if (j.experiment, names[(j.experiment, j.config)], j.run) not in done]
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
        with _sigint_deferred():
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
        try:
            outcome.logs = store.write_logs(out_dir)
        finally:
            store.close()
    return outcome


__all__ = ["BenchmarkOutcome", "BenchmarkPlan", "Experiment", "Job", "PlannerConfig", "PlannerRuns",
           "RunEvent", "Zygote", "crash_values", "cpu_info", "cpu_model", "derive_seed",
           "experiment_inits", "jobs_of", "plan_benchmark", "prepare", "rebuild_error",
           "run_benchmark", "zygote_main"]
