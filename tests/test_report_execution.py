"""The report's task execution (hcctrl.app.report.execution): every task once, after what it
needs, the same outputs in this process and on worker processes, failures that reach the
caller as themselves, a dead worker that fails the report instead of hanging it, and progress
lines for steps that overlap."""

from __future__ import annotations

import io
import os
import signal
import subprocess
import sys
import time

import pytest

from hcctrl.app.report.execution import Task, WorkerPool, _Schedule, execute
from hcctrl.app.report.progress import Progress
from hcctrl.errors import ConfigError


# task functions: module level, so that spawned workers import them by name
def double(x: float) -> float:
    return 2.0 * x


def add(*values: float) -> float:
    return sum(values)


def pid() -> int:
    return os.getpid()


def refuse(value: float) -> None:
    raise ConfigError("load.mass_kg", value, "expected a number > 0 [kg]")


def die() -> None:
    os.kill(os.getpid(), signal.SIGKILL)


def nap(seconds: float) -> float:
    time.sleep(seconds)
    return seconds


def spin(cpu_seconds: float) -> float:
    started = time.process_time()
    while time.process_time() - started < cpu_seconds:
        pass
    return cpu_seconds


def _tasks() -> list[Task]:
    """A diamond and a chain over two steps: a -> (b, c) -> d, e alone."""
    return [Task("d", "sum", add, (1.0,), needs=("b", "c")),
            Task("a", "first", double, (1.0,)),
            Task("b", "first", double, (), needs=("a",)),
            Task("c", "sum", add, (10.0,), needs=("a",)),
            Task("e", "first", double, (5.0,))]


def _quiet() -> Progress:
    return Progress(3, quiet=True)


@pytest.fixture(scope="module")
def pool():
    """Two workers without the numerical stack (this module's tasks need none of it: the
    report's own preload is exercised by every report the suite builds), shared by the
    module's pool tests, which are one xdist group so that one xdist worker starts it."""
    with WorkerPool(2, preload=()) as workers:
        yield workers


# the tests of the shared pool: on one xdist worker, which starts the pool once
shared_pool = pytest.mark.xdist_group("report_execution_pool")


def test_each_task_runs_once_after_its_needs_and_outputs_follow_the_task_order():
    out = execute(_tasks(), _quiet())
    assert out == {"d": 1.0 + 4.0 + 12.0, "a": 2.0, "b": 4.0, "c": 12.0, "e": 10.0}
    assert list(out) == ["d", "a", "b", "c", "e"]


@shared_pool
def test_worker_processes_give_the_same_outputs(pool):
    assert execute(_tasks(), _quiet(), pool) == execute(_tasks(), _quiet())


@shared_pool
def test_the_tasks_run_in_the_worker_processes(pool):
    out = execute([Task(f"p{i}", "pids", pid) for i in range(6)], _quiet(), pool)
    workers = {w.process.pid for w in pool.workers}
    assert set(out.values()) <= workers and os.getpid() not in out.values()


@shared_pool
def test_an_error_in_a_worker_reaches_the_caller_as_itself(pool):
    with pytest.raises(ConfigError) as info:
        execute([Task("bad", "refuse", refuse, (-1.0,))], _quiet(), pool)
    assert info.value.field == "load.mass_kg" and info.value.value == -1.0
    assert any("report worker" in note and "refuse" in note for note in info.value.__notes__)
    # the pool is still usable afterwards
    assert execute([Task("a", "first", double, (2.0,))], _quiet(), pool) == {"a": 4.0}


def test_a_worker_that_dies_fails_the_report_naming_its_task():
    with pytest.raises(RuntimeError, match="'killed'"), WorkerPool(1) as workers:
        execute([Task("killed", "die", die)], _quiet(), workers)


def test_invalid_graphs_are_refused():
    with pytest.raises(ValueError, match="duplicate"):
        execute([Task("a", "s", pid), Task("a", "s", pid)], _quiet())
    with pytest.raises(ValueError, match="waits for 'x'"):
        execute([Task("a", "s", pid, needs=("x",))], _quiet())
    with pytest.raises(ValueError, match="waits for 'y'"):
        execute([Task("a", "s", pid, after=("y",))], _quiet())
    with pytest.raises(ValueError, match="cycle"):
        execute([Task("a", "s", add, needs=("b",)), Task("b", "s", add, needs=("a",))],
                _quiet())


def test_the_task_heading_the_longest_chain_starts_first():
    tasks = [Task("short", "s", pid, cost=1.0),
             Task("long", "s", pid, cost=2.0),
             Task("after_long", "s", pid, needs=("long",), cost=5.0)]
    schedule = _Schedule(tasks, _quiet(), parallel=True)
    assert schedule.next_task().key == "long"  # 2 + 5 ahead of 1
    assert _Schedule(tasks, _quiet(), parallel=False).next_task().key == "short"  # as given


def test_a_task_after_another_waits_for_it_without_taking_its_output():
    """The report's plant runs wait for the task that compiles the plant, while the linear work
    goes on."""
    tasks = [Task("compile", "s", pid, cost=0.5),
             Task("linear", "s", pid, cost=1.0),
             Task("run", "r", double, (3.0,), after=("compile",), cost=2.0)]
    schedule = _Schedule(tasks, _quiet(), parallel=True)
    first = schedule.next_task()
    assert first.key == "compile"  # heads the longest chain: 0.5 + 2
    schedule.start(first)
    assert schedule.next_task().key == "linear"  # the run waits
    schedule.finish(first, 123, 0.1)
    assert schedule.next_task().key == "run"
    assert execute(tasks, _quiet())["run"] == 6.0  # the output of "compile" is not passed


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


@shared_pool
def test_overlapping_steps_print_their_lines_as_they_end(pool):
    stream = io.StringIO()
    progress = Progress(3, stream=stream)
    tasks = [Task("slow", "slow step", spin, (0.6,)),
             Task("quick1", "quick step", spin, (0.05,)),
             Task("quick2", "quick step", spin, (0.05,))]
    execute(tasks, progress, pool)
    lines = stream.getvalue().splitlines()
    assert lines[0].startswith("[ 1/3] quick step ...") and lines[0].endswith(" s")
    assert lines[1].startswith("[ 2/3] slow step ...")
    assert float(lines[1].split("...")[1].removesuffix(" s")) >= 0.6 - 0.05  # its CPU time
    with progress.step("writing"):
        pass
    assert stream.getvalue().splitlines()[-1].startswith("[ 3/3] writing ... ")


def test_a_terminal_shows_the_running_steps_and_clears_them():
    stream = _Terminal()
    progress = Progress(1, stream=stream)
    progress.running(["lowering", "robustness"])
    assert stream.getvalue().endswith("running: lowering; robustness")
    progress.finished("lowering", 1.0)
    text = stream.getvalue()
    assert "[ 1/1] lowering ... 1.0 s\n" in text and text.endswith("running: lowering; robustness")
    progress.running([])
    assert stream.getvalue().endswith("\r\033[K")
    quiet = _Terminal()
    Progress(1, quiet=True, stream=quiet).running(["x"])
    assert quiet.getvalue() == ""


_ORPHAN = """
import sys, time
from hcctrl.app.report.execution import Task, WorkerPool, execute
from hcctrl.app.report.progress import Progress
import test_report_execution as t
with WorkerPool(1, preload=()) as pool:  # the tasks below need none of the numerical stack
    print(execute([Task("pid", "pid", t.pid)], Progress(1, quiet=True), pool)["pid"], flush=True)
    execute([Task("nap", "nap", t.nap, (600.0,))], Progress(1, quiet=True), pool)
"""


def _running(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/status") as f:
            return next(line for line in f if line.startswith("State:")).split()[1] != "Z"
    except FileNotFoundError:
        return False


@pytest.mark.skipif(not os.path.isdir("/proc"), reason="reads /proc (Linux)")
def test_a_worker_ends_when_the_report_is_killed():
    """SIGKILL leaves the report no time to end its workers: a worker in the middle of a
    task ends by itself."""
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(
        [os.path.dirname(__file__), os.path.dirname(os.path.dirname(__file__))])}
    proc = subprocess.Popen([sys.executable, "-c", _ORPHAN], stdout=subprocess.PIPE, text=True,
                            env=env)
    worker = int(proc.stdout.readline())
    assert _running(worker)
    proc.kill()
    proc.wait()
    deadline = time.monotonic() + 30.0
    while _running(worker) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not _running(worker)


_ABANDONED = """
import os, sys, threading, time
from pathlib import Path
from hcctrl.app.report.execution import WorkerPool
gate = Path(sys.argv[1])
pool = WorkerPool(2, preload=("gated_preload",))
time.sleep(0.5)  # the fork server is importing the preload, which waits for the gate
pool.terminate()
print("terminated", "open" if gate.exists() else "closed", flush=True)
gate.write_text("open")
pool._starter.join(60)
print("starter", "ended" if not pool._starter.is_alive() else "running", len(pool.workers),
      flush=True)
"""
_GATED_PRELOAD = """
import time
from pathlib import Path
while not Path(GATE).exists():
    time.sleep(0.02)
"""


def test_a_pool_abandoned_while_it_starts_is_not_waited_for(tmp_path):
    """The report starts its pool before it checks its input: refused input ends the command
    at once, not after the fork server's import of the numerical stack (here a preload that
    waits for a gate file); the workers that start later end at once, none kept."""
    gate = tmp_path / "gate"
    (tmp_path / "gated_preload.py").write_text(f"GATE = {str(gate)!r}\n" + _GATED_PRELOAD)
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(
        [str(tmp_path), os.path.dirname(os.path.dirname(__file__))])}
    done = subprocess.run([sys.executable, "-c", _ABANDONED, str(gate)], env=env,
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split("\n")[:2] == ["terminated closed", "starter ended 0"], done.stdout


_INTERRUPTED = """
import signal
from hcctrl.app.report.execution import WorkerPool
pool = WorkerPool(1, preload=("marked_preload",))
try:
    signal.pause()  # until Ctrl-C
except KeyboardInterrupt:
    pool.terminate()
    print("interrupted", flush=True)
"""
_MARKED_PRELOAD = """
import time
from pathlib import Path
Path(MARK).write_text("importing")
while not Path(GATE).exists():
    time.sleep(0.02)
"""


@pytest.mark.skipif(not hasattr(signal, "pthread_sigmask"), reason="needs POSIX signal masks")
def test_ctrl_c_while_the_fork_server_imports_is_answered_by_the_report_alone(
        tmp_path, sigint_as_at_a_terminal):
    """Ctrl-C (SIGINT to the whole process group) in the first seconds, while the fork server
    still imports the numerical stack: the report ends quietly, and the fork server prints no
    KeyboardInterrupt traceback (it inherits SIGINT blocked from the thread that starts it; it
    used to die of the signal inside its imports, tracebacks after "interrupted")."""
    mark, gate = tmp_path / "mark", tmp_path / "gate"
    (tmp_path / "marked_preload.py").write_text(
        f"MARK, GATE = {str(mark)!r}, {str(gate)!r}\n" + _MARKED_PRELOAD)
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(
        [str(tmp_path), os.path.dirname(os.path.dirname(__file__))])}
    proc = subprocess.Popen([sys.executable, "-c", _INTERRUPTED], env=env, text=True,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            start_new_session=True)
    try:
        deadline = time.monotonic() + 60.0
        while not mark.exists() and time.monotonic() < deadline:
            time.sleep(0.02)
        assert mark.exists(), "the fork server imports the preload"
        os.killpg(proc.pid, signal.SIGINT)
        assert proc.wait(timeout=30) == 0
    finally:
        gate.write_text("open")  # the fork server ends once its imports are done
    out, err = proc.communicate(timeout=60)
    assert out == "interrupted\n"
    assert err == ""
