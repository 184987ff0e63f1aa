"""The planner runner: missing, crashing and hanging planners are clear errors; no process survives."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from kauthpy.errors import KauthpyError
from kauthpy.task import runner
from kauthpy.task.engine import ExternalPlanner, TaskStatus
from kauthpy.task.errors import PlannerCrashError, PlannerNotFoundError, PlannerTimeoutError
from kauthpy.task.fast_downward import FastDownward

from test_task_pddl import PROBE, corpus

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="process groups: Linux")


def script(tmp_path: Path, name: str, body: str) -> Path:
    path = tmp_path / name
    path.write_text("#!/bin/sh\n" + textwrap.dedent(body))
    path.chmod(0o755)
    return path


def sleeper(tmp_path: Path) -> tuple[Path, Path]:
    """A 'planner' that records its process group, starts a child and sleeps."""
    pidfile = tmp_path / "pgid"
    exe = script(tmp_path, "sleepy-planner", f"""\
        pwd > {pidfile}.cwd
        sed 's/.*) //' /proc/$$/stat | cut -d' ' -f3 > {pidfile}
        sleep 300 &
        echo "searching..."
        sleep 300
        """)
    return exe, pidfile


def live_members(pgid: int) -> list[int]:
    """Processes of the group that are not zombies (read from /proc)."""
    out = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
        except OSError:
            continue
        fields = stat.rsplit(")", 1)[1].split()
        if int(fields[2]) == pgid and fields[0] != "Z":
            out.append(int(entry.name))
    return out


def assert_group_gone(pgid: int) -> None:
    assert live_members(pgid) == []
    with pytest.raises(ProcessLookupError):               # not even a zombie is left
        os.killpg(pgid, 0)


def test_result_carries_output_and_files(tmp_path):
    exe = script(tmp_path, "echo-planner", """\
        cat domain.pddl > plan
        echo out; echo err >&2
        exit 3
        """)
    res = runner.run("echo", lambda d: [exe], time_limit=10, inputs={"domain.pddl": "(move a b)\n"},
                     outputs=["plan*"], ok_codes={0, 3})
    assert res.returncode == 3 and res.stdout == "out\n" and res.stderr == "err\n"
    assert res.files == {"plan": "(move a b)\n"}
    assert not runner.group_alive(res.pgid)


def test_missing_executable_is_a_clear_error(tmp_path):
    with pytest.raises(PlannerNotFoundError) as info:
        runner.run("ghost", ["kauthpy-no-such-planner", "x"], time_limit=5, hint="pip install ghost")
    assert "ghost" in str(info.value) and "not found" in str(info.value)
    assert "pip install ghost" in str(info.value)
    with pytest.raises(PlannerNotFoundError):
        runner.run("ghost", [str(tmp_path / "nothing")], time_limit=5)
    (tmp_path / "plain").write_text("not executable")
    with pytest.raises(PlannerNotFoundError) as info:
        runner.run("plain", [str(tmp_path / "plain")], time_limit=5)
    assert "not an executable" in str(info.value)


def test_crash_exit_139_is_a_clear_error(tmp_path):
    exe = script(tmp_path, "crashy", "echo 'Segmentation fault (core dumped)' >&2\nexit 139\n")
    with pytest.raises(PlannerCrashError) as info:
        runner.run("crashy", [exe], time_limit=10, ok_codes={0})
    err = info.value
    assert isinstance(err, KauthpyError) and err.returncode == 139
    assert "crashed" in str(err) and "SIGSEGV" in str(err) and "Segmentation fault" in str(err)


def test_killed_by_signal_is_a_crash(tmp_path):
    exe = script(tmp_path, "suicidal", "kill -SEGV $$\n")
    with pytest.raises(PlannerCrashError) as info:
        runner.run("suicidal", [exe], time_limit=10)
    assert "killed by SIGSEGV" in str(info.value)


def test_timeout_kills_the_planner_and_its_child(tmp_path):
    exe, pidfile = sleeper(tmp_path)
    start = time.monotonic()
    with pytest.raises(PlannerTimeoutError) as info:
        runner.run("sleepy", [exe], time_limit=0.5)
    assert time.monotonic() - start < 5
    err = info.value
    assert "sleepy" in str(err) and "0.5 s" in str(err) and "searching..." in err.log
    assert err.pgid == int(pidfile.read_text())
    assert_group_gone(err.pgid)
    assert not runner._LIVE


def test_keyboard_interrupt_kills_the_group(tmp_path):
    exe, pidfile = sleeper(tmp_path)

    def interrupt(signum, frame):
        raise KeyboardInterrupt
    old = signal.signal(signal.SIGALRM, interrupt)
    signal.setitimer(signal.ITIMER_REAL, 0.5)
    try:
        with pytest.raises(KeyboardInterrupt):
            runner.run("sleepy", [exe], time_limit=60)
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
    assert_group_gone(int(pidfile.read_text()))


def test_stragglers_are_killed_after_a_normal_exit(tmp_path):
    pidfile = tmp_path / "child"
    exe = script(tmp_path, "leaky", f"sleep 300 &\necho $! > {pidfile}\nexit 0\n")
    res = runner.run("leaky", [exe], time_limit=10)
    assert res.returncode == 0
    assert_group_gone(res.pgid)


def test_interpreter_exit_kills_live_groups(tmp_path):
    exe, pidfile = sleeper(tmp_path)
    code = textwrap.dedent(f"""
        import threading, time, pathlib
        from kauthpy.task import runner
        t = threading.Thread(target=runner.run, args=("sleepy", [{str(exe)!r}]),
                             kwargs={{"time_limit": 300}}, daemon=True)
        t.start()
        while not pathlib.Path({str(pidfile)!r}).exists():
            time.sleep(0.01)
        time.sleep(0.1)
    """)
    subprocess.run([sys.executable, "-c", code], check=True, timeout=60,
                   cwd=Path(__file__).resolve().parents[1])
    pgid = int(pidfile.read_text())
    deadline = time.monotonic() + 5
    while live_members(pgid) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert live_members(pgid) == []                      # zombies there belong to pid 1


class ScriptPlanner(ExternalPlanner):
    """A backend whose 'planner' is a script: what the engine makes of crashes and timeouts."""

    name = "script"
    features = frozenset({"strips", "typing", "negative-preconditions"})
    exit_codes = {0: TaskStatus.SOLVED_SATISFICING, 10: TaskStatus.UNSOLVABLE_PROVEN}
    grace = 0.0

    def __init__(self, exe: Path):
        self.exe = exe

    def command(self, domain, problem, plan_file, time_limit):
        return [str(self.exe), str(domain), str(problem), str(plan_file)]


def test_engine_turns_crash_and_timeout_into_results_and_errors(tmp_path):
    domain, problem = corpus(PROBE / "classical_domain.pddl"), PROBE / "classical_problem.pddl"
    crash = ScriptPlanner(script(tmp_path, "crash", "exit 139\n"))
    result = crash.solve(domain, problem, 10)
    assert result.status is TaskStatus.INTERNAL_ERROR and result.plan is None
    with pytest.raises(PlannerCrashError, match="exit code 139"):
        result.raise_for_status()
    exe, pidfile = sleeper(tmp_path)
    result = ScriptPlanner(exe).solve(domain, problem, 0.5)
    assert result.status is TaskStatus.TIMEOUT
    with pytest.raises(PlannerTimeoutError):
        result.raise_for_status()
    assert_group_gone(int(pidfile.read_text()))
    ok = ScriptPlanner(script(tmp_path, "ok", 'echo "(pick tiago can1 countera)" > "$3"\n'))
    result = ok.solve(domain, problem, 10)
    assert result.solved and str(result.plan.actions[0]) == "(pick tiago can1 countera)"
    empty = ScriptPlanner(script(tmp_path, "noplan", "exit 0\n"))
    assert empty.solve(domain, problem, 10).status is TaskStatus.INTERNAL_ERROR


def test_fast_downward_wrapper_with_a_crashing_or_missing_driver(tmp_path):
    domain, problem = corpus(PROBE / "classical_domain.pddl"), PROBE / "classical_problem.pddl"
    fake = script(tmp_path, "fake-downward", "echo 'search: Segmentation fault' >&2\nexit 139\n")
    result = FastDownward(driver=fake).solve(domain, problem, 10)
    assert result.status is TaskStatus.INTERNAL_ERROR
    assert "fast-downward crashed" in result.message and "Segmentation fault" in result.message
    with pytest.raises(PlannerNotFoundError):
        FastDownward(driver=tmp_path / "missing-driver").solve(domain, problem, 10)


def _runner_process(exe: Path, pidfile: Path, prelude: str = "", time_limit: float = 300,
                    body: str = "{run}"):
    """A Python process running a sleepy planner; returns it once the planner is up, with its group."""
    run = f"runner.run('sleepy', [{str(exe)!r}], time_limit={time_limit})"
    code = "from kauthpy.task import runner\n" + prelude + "\n" + body.format(run=run) + "\n"
    proc = subprocess.Popen([sys.executable, "-c", code], cwd=Path(__file__).resolve().parents[1],
                            stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 30
    while not (pidfile.exists() and pidfile.read_text().strip()) and time.monotonic() < deadline:
        time.sleep(0.01)
    return proc, int(pidfile.read_text())


def _gone_within(pgid: int, seconds: float) -> bool:
    deadline = time.monotonic() + seconds
    while live_members(pgid) and time.monotonic() < deadline:
        time.sleep(0.05)
    return live_members(pgid) == []


@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGTERM, signal.SIGHUP])
def test_no_planner_outlives_a_killed_kauthpy(tmp_path, sig):
    exe, pidfile = sleeper(tmp_path)
    proc, pgid = _runner_process(exe, pidfile)
    assert live_members(pgid)                           # the planner and its child are running
    folder = Path(Path(f"{pidfile}.cwd").read_text().strip())
    assert folder.is_dir() and folder.name.startswith("kauthpy-sleepy-")
    proc.send_signal(sig)
    proc.wait(timeout=30)
    assert proc.returncode == -sig                      # no cleanup code of ours ran
    assert _gone_within(pgid, 5)                        # the guard saw us go and killed the group
    deadline = time.monotonic() + 5
    while folder.exists() and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not folder.exists()                          # and removed the planner's temporary folder


def test_no_planner_outlives_a_stopped_kauthpy(tmp_path):
    exe, pidfile = sleeper(tmp_path)
    # the guard's deadline 0.5 s after the start (limit + grace + margin), the runner's own at 5 s
    proc, pgid = _runner_process(exe, pidfile, "runner._GUARD_MARGIN = -5.0", time_limit=5)
    proc.send_signal(signal.SIGSTOP)                    # alive, but it never reaches its own timeout
    try:
        assert _gone_within(pgid, 3)                    # the guard's own deadline ended the group
    finally:
        proc.send_signal(signal.SIGCONT)
        proc.wait(timeout=30)


def test_sigterm_under_the_cli_handler_cleans_up_as_ctrl_c(tmp_path):
    exe, pidfile = sleeper(tmp_path)
    prelude = "import sys\nfrom kauthpy.cli.signals import catch_termination, stopped\ncatch_termination()"
    body = ("try:\n    {run}\nexcept KeyboardInterrupt:\n    word, code = stopped()\n"
            "    print(word, 'live', sorted(runner._LIVE), file=sys.stderr)\n    sys.exit(code)")
    proc, pgid = _runner_process(exe, pidfile, prelude, body=body)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=30)
    assert proc.returncode == 143 and "terminated by SIGTERM live []" in err, err
    assert_group_gone(pgid)                             # killed and reaped by run()'s own cleanup


def test_an_executable_that_cannot_be_started_is_named(tmp_path):
    exe = script(tmp_path, "bad-interpreter", "")
    exe.write_text("#!/nonexistent/interpreter\n")
    with pytest.raises(PlannerNotFoundError, match=r"cannot start .*bad-interpreter.*: No such file"):
        runner.run("bad", [exe], time_limit=10)
    garbage = tmp_path / "garbage"
    garbage.write_bytes(b"\x7fELF not really")
    garbage.chmod(0o755)
    with pytest.raises(PlannerNotFoundError, match="Exec format error"):
        runner.run("bad", [garbage], time_limit=10)


def test_a_run_in_a_daemon_thread_at_exit_leaves_no_group_and_no_folder(tmp_path):
    """The main thread ends while a daemon thread waits for the planner: the atexit cleanup kills the
    group, guard included, so it also removes the folder the guard would have removed."""
    exe, pidfile = sleeper(tmp_path)
    body = ("import threading, time\n"
            "def work():\n    try:\n        {run}\n    except BaseException:\n        pass\n"
            f"threading.Thread(target=work, daemon=True).start()\n"
            f"while not open({str(pidfile)!r}, 'a+').tell():\n    time.sleep(0.01)")
    proc, pgid = _runner_process(exe, pidfile, body=body)
    proc.wait(timeout=30)
    folder = Path(Path(f"{pidfile}.cwd").read_text().strip())
    assert folder.name.startswith("kauthpy-sleepy-") and not folder.exists()
    assert _gone_within(pgid, 3)


def test_a_forked_child_does_not_keep_a_killed_parents_planner_alive(tmp_path):
    """The child inherited the guard's watch pipe: with the parent SIGKILLed the planner lived until
    its own time limit.  The child now closes it at the fork, and its exit kills nothing of the parent's."""
    exe, pidfile = sleeper(tmp_path)
    childfile = tmp_path / "child"
    body = ("import os, threading, time\n"
            "threading.Thread(target=lambda: {run}, daemon=True).start()\n"
            f"while not open({str(pidfile)!r}, 'a+').tell():\n    time.sleep(0.01)\n"
            "pid = os.fork()\n"
            f"if pid == 0:\n    time.sleep(30)\n    os._exit(0)\n"
            f"open({str(childfile)!r}, 'w').write(str(pid))\n"
            "time.sleep(300)")
    proc, pgid = _runner_process(exe, pidfile, body=body)
    deadline = time.monotonic() + 30
    while not (childfile.exists() and childfile.read_text()) and time.monotonic() < deadline:
        time.sleep(0.01)
    child = int(childfile.read_text())
    try:
        proc.kill()
        proc.wait(timeout=30)
        assert _gone_within(pgid, 3)                    # not the 300 s time limit
    finally:
        os.kill(child, signal.SIGKILL)
