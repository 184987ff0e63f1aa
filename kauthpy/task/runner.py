"""The shared runner for external planners: temp files, a process group, a wall-clock limit, logs.

`run()` writes the input files into a fresh temporary folder, starts the command there in its own
session (so its process group holds the planner and every child it starts), waits at most
`time_limit` seconds, and then kills the whole group: on a timeout, on KeyboardInterrupt or any
other exception, and after a normal exit too (stragglers). The group's leader is a small guard
(`guard.py`) that starts the planner and kills the group itself when this process goes away
without doing so (SIGKILL, a crash) or stops answering past the limit, so no planner outlives us.
While a run is live this process is a
child subreaper (Linux), so grandchildren orphaned by the kill are reparented here and reaped
instead of lingering as zombies. Live groups are also killed at interpreter exit. Stdout and
stderr go to files in the folder (no pipe can fill up), come back in the result, and the folder
is removed.
"""

from __future__ import annotations

import atexit
import ctypes
import os
import select
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Collection, Mapping, Sequence

from . import guard
from .errors import PlannerCrashError, PlannerNotFoundError, PlannerTimeoutError

# The one mutable module global: process groups of live runs, with their folders and the write end of
# their guards' watch pipes, for the atexit cleanup (and for a forked child to let go of).
_LIVE: dict[int, tuple[Path, int | None]] = {}
_LOCK = threading.Lock()
_PR_SET_CHILD_SUBREAPER = 36
_TERM_GRACE = 0.5            # seconds between SIGTERM and SIGKILL on a timeout
_REAP_WAIT = 2.0             # seconds to wait for a killed group to disappear
_GUARD_MARGIN = 5.0          # the guard's own deadline: the time limit, the grace and this


@dataclass(frozen=True)
class RunResult:
    """What a finished planner process left: exit code, output, the files asked for, timing."""

    planner: str
    command: tuple[str, ...]
    returncode: int
    stdout: str
    stderr: str
    elapsed: float
    pgid: int
    files: Mapping[str, str] = field(default_factory=dict)

    @property
    def log(self) -> str:
        return self.stdout + (("\n" + self.stderr) if self.stderr.strip() else "")


def _set_subreaper(on: bool) -> None:
    if not sys.platform.startswith("linux"):
        return
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(_PR_SET_CHILD_SUBREAPER, 1 if on else 0, 0, 0, 0)
    except (OSError, AttributeError):                       # pragma: no cover
        pass


def _register(pgid: int, folder: Path, watch: int | None) -> None:
    with _LOCK:
        if not _LIVE:
            _set_subreaper(True)
        _LIVE[pgid] = (folder, watch)


def _unregister(pgid: int) -> None:
    with _LOCK:
        _LIVE.pop(pgid, None)
        if not _LIVE:
            _set_subreaper(False)


def group_alive(pgid: int) -> bool:
    """Whether any process (a zombie included) is still in the process group."""
    try:
        os.killpg(pgid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:                                 # pragma: no cover
        return True
    return True


def kill_group(pgid: int, sig: int = signal.SIGKILL) -> None:
    """Send a signal to a whole process group, ignoring a group that is already gone."""
    try:
        os.killpg(pgid, sig)
    except (ProcessLookupError, PermissionError):
        pass


def _reap_group(pgid: int, deadline: float) -> None:
    """Kill the group and reap its members (ours, as subreaper) until it is gone or time is up."""
    kill_group(pgid)
    while True:
        try:
            while True:
                pid, _ = os.waitpid(-pgid, os.WNOHANG)
                if pid == 0:
                    break
        except ChildProcessError:
            pass
        if not group_alive(pgid) or time.monotonic() > deadline:
            return
        kill_group(pgid)
        time.sleep(0.005)


@atexit.register
def _kill_live_groups() -> None:
    """At exit with a run still going (a daemon thread's): its group killed, its folder removed."""
    for pgid, (folder, _) in list(_LIVE.items()):
        _reap_group(pgid, time.monotonic() + 0.5)     # the guard dies too: the folder is ours to remove
        shutil.rmtree(folder, ignore_errors=True)


def _forget_runs_in_child() -> None:
    """In a forked child: the parent's runs are not ours.  Close their watch pipes (else a guard would
    not see the parent die while the child lives) and keep the child's exit from killing them."""
    global _LOCK
    _LOCK = threading.Lock()                 # another thread may have held it at the fork
    for _, watch in _LIVE.values():
        if watch is not None:
            try:
                os.close(watch)
            except OSError:
                pass
    _LIVE.clear()


os.register_at_fork(after_in_child=_forget_runs_in_child)


def _executable(planner: str, argv: Sequence[str], hint: str) -> None:
    exe = argv[0] if argv else ""
    found = shutil.which(exe) if os.sep not in exe else (exe if os.path.exists(exe) else None)
    tail = f"; {hint}" if hint else ""
    if not found:
        raise PlannerNotFoundError(f"task planner {planner}: executable {exe!r} not found{tail}",
                                   planner=planner)
    if not os.access(found, os.X_OK) or os.path.isdir(found):
        raise PlannerNotFoundError(f"task planner {planner}: {found!r} is not an executable file"
                                   f"{tail}", planner=planner)


def signal_name(code: int) -> str | None:
    """'SIGSEGV' for -11 (killed) or 139 (128 + 11, as a shell reports it), else None."""
    num = -code if code < 0 else code - 128 if 128 < code < 128 + 65 else None
    if num is None:
        return None
    try:
        return signal.Signals(num).name
    except ValueError:
        return f"signal {num}"


def describe_exit(code: int) -> str:
    """'exit code 3', 'killed by SIGSEGV' or 'exit code 139 (128 + SIGSEGV)'."""
    name = signal_name(code)
    if code < 0:
        return f"killed by {name}"
    return f"exit code {code}" + (f" ({name} as a shell reports it)" if name else "")


def tail(text: str, lines: int = 12) -> str:
    """The last non-blank lines of a log."""
    rows = [r for r in text.strip().splitlines() if r.strip()]
    return "\n".join(rows[-lines:])


def _read(path: Path) -> str:
    try:
        return path.read_text(encoding="utf-8", errors="replace")
    except OSError:
        return ""


def run(planner: str, command: Sequence[str] | Callable[[Path], Sequence[str]], *,
        time_limit: float, inputs: Mapping[str, str] | None = None,
        outputs: Sequence[str] = (), ok_codes: Collection[int] | None = None,
        env: Mapping[str, str] | None = None, hint: str = "",
        keep_dir: Path | None = None) -> RunResult:
    """Run a planner command in a temp folder; kill its process group on timeout or error.

    `command` is an argv, or a function of the folder returning one (to name the input files
    written there from `inputs`, name -> text). Files matching the `outputs` glob patterns come
    back in `RunResult.files`. Raises PlannerNotFoundError (no executable), PlannerTimeoutError
    (over `time_limit` seconds, group killed) and PlannerCrashError (killed by a signal, or an
    exit code outside `ok_codes` when that is given).
    """
    folder = Path(tempfile.mkdtemp(prefix=f"kauthpy-{planner}-"))
    try:
        for name, text in (inputs or {}).items():
            (folder / name).write_text(text, encoding="utf-8")
        argv = [str(a) for a in (command(folder) if callable(command) else command)]
        _executable(planner, argv, hint)
        out_path, err_path = folder / ".stdout", folder / ".stderr"
        start = time.monotonic()
        with open(out_path, "wb") as out, open(err_path, "wb") as err:
            try:
                proc, watch = _start(argv, folder, out, err, env, time_limit)
            except (FileNotFoundError, PermissionError, OSError) as e:
                raise _cannot_start(planner, argv, e.strerror or str(e), hint) from None
        pgid = proc.pid
        _register(pgid, folder, watch)
        timed_out = False
        try:
            try:
                _wait(proc, max(time_limit, 0.0))
            except subprocess.TimeoutExpired:
                timed_out = True
                kill_group(pgid, signal.SIGTERM)
                try:
                    proc.wait(timeout=_TERM_GRACE)
                except subprocess.TimeoutExpired:
                    pass
        finally:                                            # also on KeyboardInterrupt
            kill_group(pgid)
            if proc.returncode is None:
                proc.wait()
            _reap_group(pgid, time.monotonic() + _REAP_WAIT)
            _unregister(pgid)
            if watch is not None:
                os.close(watch)
        elapsed = time.monotonic() - start
        stdout, stderr = _read(out_path), _read(err_path)
        if proc.returncode == guard.EXEC_ERROR_CODE and stderr.startswith(guard.EXEC_ERROR):
            errno = stderr[len(guard.EXEC_ERROR):].split()[0]
            raise _cannot_start(planner, argv, os.strerror(int(errno)) if errno.isdigit() else errno,
                                hint)
        files = {p.name: _read(p) for pattern in outputs for p in sorted(folder.glob(pattern))
                 if p.is_file()}
        if keep_dir is not None:
            shutil.copytree(folder, keep_dir, dirs_exist_ok=True)
        log = stdout + ("\n" + stderr if stderr.strip() else "")
        if timed_out:
            raise PlannerTimeoutError(
                f"task planner {planner} gave no answer within {time_limit:.3g} s; it and its child "
                f"processes were killed", planner=planner, log=log, pgid=pgid)
        code = proc.returncode
        if code < 0 or (ok_codes is not None and code not in ok_codes):
            last = tail(log)
            raise PlannerCrashError(
                f"task planner {planner} crashed: {describe_exit(code)}"
                + (f"; its last output:\n{last}" if last else " and printed nothing"),
                planner=planner, log=log, returncode=code)
        return RunResult(planner, tuple(argv), code, stdout, stderr, elapsed, pgid, files)
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def _wait(proc: subprocess.Popen, timeout: float) -> int:
    """proc.wait(timeout), woken the moment the process ends (a pidfd; Popen.wait polls every 50 ms)."""
    try:
        fd = os.pidfd_open(proc.pid)
    except (AttributeError, OSError):
        return proc.wait(timeout=timeout)
    try:
        poller = select.poll()                  # not select(): no limit on the descriptor's number
        poller.register(fd, select.POLLIN)
        deadline = time.monotonic() + timeout
        while not poller.poll(min(max(deadline - time.monotonic(), 0.0), 1e5) * 1000.0):
            if time.monotonic() >= deadline:
                raise subprocess.TimeoutExpired(proc.args, timeout)
    finally:
        os.close(fd)
    return proc.wait()


def _cannot_start(planner: str, argv: Sequence[str], why: str, hint: str) -> PlannerNotFoundError:
    return PlannerNotFoundError(f"task planner {planner}: cannot start {argv[0]!r}: {why}"
                                + (f"; {hint}" if hint else ""), planner=planner)


def _start(argv, folder: Path, out, err, env, time_limit: float) -> tuple[subprocess.Popen, int | None]:
    """Start argv under the guard, in a session of its own; the guard holds a pipe we never write."""
    env = dict(env) if env is not None else None
    if not sys.executable:                                  # pragma: no cover - embedded Python
        return subprocess.Popen(argv, cwd=folder, stdin=subprocess.DEVNULL, stdout=out, stderr=err,
                                start_new_session=True, env=env), None
    rd, wr = os.pipe()
    try:
        backstop = max(time_limit, 0.0) + _TERM_GRACE + _GUARD_MARGIN
        proc = subprocess.Popen([sys.executable, "-I", "-S", guard.__file__, str(rd), repr(backstop),
                                 str(folder), "--", *argv], cwd=folder, stdin=subprocess.DEVNULL, stdout=out,
                                stderr=err, start_new_session=True, env=env, pass_fds=(rd,))
    except BaseException:
        os.close(wr)
        raise
    finally:
        os.close(rd)
    return proc, wr
