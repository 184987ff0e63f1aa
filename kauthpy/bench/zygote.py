"""One fresh process per run: what a run does, and the zygote that loads once and forks the runs.

A *zygote* process (started fresh, so no OMPL random generator exists in it) loads every
experiment's problem and collision world once, then forks one child per run; the child seeds
OMPL and numpy, plans, reports its result through a pipe and exits. It keeps up to N children
running (`--jobs N`), and kills a child that outlives its time limit.
"""

from __future__ import annotations

import contextlib
import dataclasses
import math
import os
import resource
import signal
import socket
import subprocess
import sys
import time
import traceback
import warnings
from collections import deque
from dataclasses import dataclass
from multiprocessing.connection import Connection, wait

from ..errors import KauthpyError
from ..formats.problem_xml import parse_problem
from .log import STATUS_CODES
from .plan import BenchmarkPlan, Job

KILL_GRACE = 10.0          # seconds beyond 2 x maxTime before a run is killed and recorded as a crash


# --------------------------------------------------------------------------- what a run does

@dataclass(frozen=True)
class PlannerRuns:
    """The real run function: kauthpy.planning.plan on the experiment's loaded problem and world."""

    experiments: tuple[tuple[str, tuple[tuple[str, tuple[tuple[str, str], ...]], ...]], ...]
    models: tuple[str, ...] = ()
    resolution: str = "default"
    restarts: bool = True

    @classmethod
    def for_plan(cls, plan: BenchmarkPlan) -> "PlannerRuns":
        """The run function of a plan: scene file and (planner file, overrides) per configuration."""
        return cls(tuple((str(e.scene_file), tuple((str(c.problem_file), c.overrides) for c in e.configs))
                         for e in plan.experiments), plan.models, plan.resolution, plan.restarts)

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
                   resolution=self.resolution, world=world, restarts=self.restarts)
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

def error_payload(exc: BaseException) -> tuple:
    """A picklable description of an exception raised in a run, for rebuild_error on the other side."""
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
    if console:                     # what OMPL says about the run, as its benchmark's console files hold
        from ..motion.planner import show_ompl_messages
        show_ompl_messages(True)
        print(f"kauthpy benchmark run: experiment {job.experiment + 1}, configuration {job.config + 1}, "
              f"run {job.run}, seed {job.seed}", flush=True)
    warnings.simplefilter("ignore")
    rss0 = _rss_mb()
    t0 = time.perf_counter()
    try:
        values = dict(runner.run(ctx, job))
        err = None
    except BaseException as exc:  # noqa: BLE001 - reported to the parent, never a traceback
        values, err = None, error_payload(exc)
    call = time.perf_counter() - t0
    note = None
    if values is not None:
        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
        memory = max(0.0, peak - rss0) if rss0 == rss0 else None
        values.update({"call_time": call, "memory": memory, "run_index": job.run, "seed": job.seed})
        if memory is not None and memory > job.max_mem:   # grew past the limit between two looks of the watcher
            values = crash_values(job, call, memory)
            note = f"grew by {memory:.1f} MB (maxMem {job.max_mem:g} MB)"
    results.send(("done", job.key, values, err, note))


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
                if self.console_dir and job.console:
                    console = os.path.join(self.console_dir,
                                           f"e{job.experiment + 1}_c{job.config + 1}_r{job.run}.txt")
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
        with contextlib.suppress(OSError):
            conn.send(("error", error_payload(exc)))
        return
    try:
        conn.send(("ready",))
    except OSError:                  # the parent went away while the problems were loading
        return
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
        code = f"from kauthpy.bench.zygote import zygote_main; zygote_main({fd})"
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


