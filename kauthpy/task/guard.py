"""Keeps a planner's process group from outliving kauthpy, however kauthpy ends.

Run by the planner runner as `python -I -S guard.py FD LIMIT FOLDER -- ARGV...` in the planner's own
session, so this process leads the group the planner and its children join. It starts ARGV, then
waits for the first of three things: the planner ends (this process exits the same way, its code
or its signal), the pipe FD reaches end-of-file (every writer is gone: kauthpy exited, crashed, was
killed with SIGKILL), or LIMIT seconds pass (kauthpy is alive but stuck or stopped). In the last
two cases it kills the whole group; when kauthpy is gone it also removes FOLDER, the planner's
temporary folder that kauthpy would have removed. SIGTERM, SIGHUP and SIGINT sent to the group do not end it
early: the runner sends SIGTERM to ask the planner to stop and SIGKILL to end everyone.

Standard library only, and cheap to start: it is not imported as part of kauthpy.
"""

import os
import select
try:                                         # the C module: `signal` would import enum (5 ms)
    import _signal as signal
except ImportError:                          # pragma: no cover
    import signal
import sys
import time

EXEC_ERROR = "kauthpy-guard: exec failed errno"    # first stderr line when ARGV cannot be started
EXEC_ERROR_CODE = 127
_POLL = 0.05
_LONGEST = 1e5          # seconds in one poll() (its milliseconds must fit a C int)


def _ignore(signum, frame):
    pass


def _spawn(argv):
    """Fork and exec ARGV; return its pid, or raise OSError with the exec's errno."""
    rd, wr = os.pipe()                       # close-on-exec: end-of-file means the exec worked
    pid = os.fork()
    if pid == 0:                             # the child: caught signals revert to default at exec
        try:
            os.close(rd)
            os.execvp(argv[0], argv)
        except OSError as e:
            os.write(wr, str(e.errno or 0).encode())
        finally:
            os._exit(EXEC_ERROR_CODE)
    os.close(wr)
    with os.fdopen(rd, "rb") as f:
        failed = f.read()
    if failed:
        os.waitpid(pid, 0)
        raise OSError(int(failed), os.strerror(int(failed)))
    return pid


def _group_members(pgid):
    """The other live processes of a process group (read from /proc), or None without /proc."""
    try:
        entries = os.listdir("/proc")
    except OSError:
        return None
    out = []
    for name in entries:
        if not name.isdigit() or int(name) == pgid:
            continue
        try:
            with open(f"/proc/{name}/stat", "rb") as f:
                fields = f.read().rsplit(b")", 1)[1].split()
        except (OSError, IndexError):
            continue
        if int(fields[2]) == pgid and fields[0] != b"Z":
            out.append(int(name))
    return out


def _orphaned(folder):
    """kauthpy is gone: kill the rest of the group, remove the planner's folder, then go too."""
    me = os.getpid()
    for _ in range(200):
        members = _group_members(me)
        if members is None:                  # no /proc: the group goes at once, the folder stays
            break
        if not members:
            import shutil
            shutil.rmtree(folder, ignore_errors=True)
            break
        for pid in members:
            try:
                os.kill(pid, signal.SIGKILL)
            except OSError:
                pass
        try:
            while os.waitpid(-1, os.WNOHANG)[0]:
                pass
        except ChildProcessError:
            pass
        time.sleep(0.01)
    os.killpg(0, signal.SIGKILL)


def _wait(pid, watch_fd, deadline, folder):
    """Wait for pid's status; end the group when watch_fd closes (and remove `folder`) or the
    deadline passes (the folder stays: kauthpy reads the logs in it)."""
    try:
        pidfd = os.pidfd_open(pid)
    except (AttributeError, OSError):
        pidfd = None
    poller = select.poll()
    for fd in (watch_fd, pidfd):
        if fd is not None:
            poller.register(fd, select.POLLIN)
    while True:
        done, status = os.waitpid(pid, os.WNOHANG)
        if done:
            return status
        left = deadline - time.monotonic()
        if left <= 0:
            os.killpg(0, signal.SIGKILL)
        timeout = min(left, _POLL if pidfd is None else _LONGEST)
        ready = [fd for fd, _ in poller.poll(timeout * 1000.0)]
        if watch_fd in ready:
            _orphaned(folder)


def _exit_like(status):
    """End this process as the planner ended: the same exit code or the same signal."""
    if os.WIFSIGNALED(status):
        sig = os.WTERMSIG(status)
        signal.signal(sig, signal.SIG_DFL)
        os.kill(os.getpid(), sig)
        os._exit(128 + sig)
    os._exit(os.waitstatus_to_exitcode(status))


def main(args):
    watch_fd, limit, folder = int(args[0]), float(args[1]), args[2]
    argv = args[4:] if args[3:4] == ["--"] else args[3:]
    for sig in (signal.SIGTERM, signal.SIGHUP, signal.SIGINT):
        signal.signal(sig, _ignore)
    deadline = time.monotonic() + limit
    try:
        pid = _spawn(argv)
    except OSError as e:
        os.write(2, f"{EXEC_ERROR} {e.errno}\n".encode())
        os._exit(EXEC_ERROR_CODE)
    _exit_like(_wait(pid, watch_fd, deadline, folder))


if __name__ == "__main__":
    main(sys.argv[1:])
