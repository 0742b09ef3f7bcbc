"""Running the report's computations: in this process, or on worker processes in parallel.

The report is a set of :class:`Task` s: each a module-level function of picklable arguments
and of the outputs of the tasks it needs (a dependency graph, no cycles). :func:`execute`
runs them all and returns every output by key. Each task is a pure function of its inputs, so
the outputs do not depend on where or in which order the tasks run: a parallel report equals
the serial one (tests/test_report_parallel.py).

On a :class:`WorkerPool` (processes that start clean, as the sweep's pool) every worker
holds one task at a time, so that

* the next task is chosen when a worker is free: of the ready tasks, the one that heads the
  longest remaining chain of work (its :attr:`Task.cost` plus the longest chain waiting on it),
  so that the long chains (the lowering, the robust design) start first and the cores stay
  busy to the end;
* a task may wait for others without taking their outputs (:attr:`Task.after`): the report's
  plant runs wait for one task that compiles the plant (numba, cached on disk) while the other
  workers take the linear work; they then load it from the cache instead of compiling it again
  each beside the others;
* on Ctrl-C or SIGTERM the workers are terminated at once and joined before the exception
  propagates, so that nothing writes into the report's staging folder after it is removed;
* the numerical libraries of a worker run on one thread (:data:`ONE_THREAD`): the workers are
  the parallelism, and a BLAS pool per worker would compete with the other workers' cores
  (the report's matrices are small).

A task's time is its CPU time (of the process that ran it), so that a step's time is its
compute cost whatever else the machine runs.

A worker that dies (killed, out of memory) fails the report with an error naming its task,
never a hang; an exception raised in a task reaches the caller as itself, its worker
traceback added as a note. A worker ends by itself when this process ends, even killed.
"""

from __future__ import annotations

import importlib
import multiprocessing
import os
import pickle
import signal
import sys
import threading
import time
import traceback
from dataclasses import dataclass
from multiprocessing.connection import Connection, wait
from multiprocessing.reduction import ForkingPickler
from typing import TYPE_CHECKING, Any, Callable, Iterable, Mapping, Sequence

from hcctrl.app.interrupts import block_ctrl_c_for_new_processes
from hcctrl.app.report.progress import Progress

if TYPE_CHECKING:
    import control as ct


def _state_space(sys: ct.StateSpace) -> tuple[Callable[..., ct.StateSpace], tuple]:
    return _rebuild_state_space, (sys.A, sys.B, sys.C, sys.D, sys.dt, sys.name,
                                  sys.input_labels, sys.output_labels, sys.state_labels)


def _rebuild_state_space(a, b, c, d, dt, name, inputs, outputs, states) -> ct.StateSpace:
    import control as ct

    return ct.ss(a, b, c, d, dt, name=name, inputs=inputs, outputs=outputs, states=states)


def _register_reducers() -> None:
    """Teach the pipes' pickler python-control's StateSpace, which keeps two lambdas and
    cannot be pickled (python-control#1162): between the report's processes it travels as its
    matrices and signal names. Called where python-control is loaded anyway (a worker before
    it sends an output, once a task has imported it; this process when it runs the tasks), so
    that importing this module and starting a pool import nothing of it."""
    import control as ct

    ForkingPickler.register(ct.StateSpace, _state_space)


ONE_THREAD = {name: "1" for name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS",
                                     "MKL_NUM_THREADS", "NUMBA_NUM_THREADS")}
"""Environment of the workers where the user has not set these (read when a library loads)."""
PRELOAD = ("hcctrl.app.report.assemble",)
"""What a report worker imports when it starts: the report's tasks and the numerical stack."""


@dataclass(frozen=True)
class Task:
    """One computation of the report.

    Attributes
    ----------
    key : str
        Unique name; its output is ``outputs[key]``.
    step : str
        The progress step it belongs to (a step is done when all its tasks are).
    function : callable
        A module-level function (workers receive it by reference); called as
        ``function(*args, *(outputs[k] for k in needs))``.
    args : tuple
        Picklable arguments.
    needs : tuple of str
        Keys of the tasks whose outputs follow ``args``.
    after : tuple of str
        Keys of tasks that must have finished first, their outputs not taken.
    cost : float
        Relative compute time, for the order of the work only (a 600 s plant run with its
        figures is about 1).
    """

    key: str
    step: str
    function: Callable[..., Any]
    args: tuple[Any, ...] = ()
    needs: tuple[str, ...] = ()
    after: tuple[str, ...] = ()
    cost: float = 1.0

    @property
    def waits_for(self) -> tuple[str, ...]:
        """Every task that must finish first."""
        return (*self.needs, *self.after)


def _ranks(tasks: Sequence[Task]) -> dict[str, float]:
    """Each task's cost plus the longest chain of costs that waits on it; checks the graph."""
    by_key = {t.key: t for t in tasks}
    if len(by_key) != len(tasks):
        raise ValueError("duplicate task keys: " + ", ".join(
            sorted({t.key for t in tasks if sum(u.key == t.key for u in tasks) > 1})))
    dependents: dict[str, list[str]] = {t.key: [] for t in tasks}
    for t in tasks:
        for k in t.waits_for:
            if k not in by_key:
                raise ValueError(f"task {t.key!r} waits for {k!r}, which is no task")
            dependents[k].append(t.key)
    ranks: dict[str, float] = {}
    visiting: set[str] = set()

    def rank(key: str) -> float:
        if key not in ranks:
            if key in visiting:
                raise ValueError(f"the tasks depend on each other in a cycle through {key!r}")
            visiting.add(key)
            ranks[key] = by_key[key].cost + max((rank(d) for d in dependents[key]), default=0.0)
        return ranks[key]

    for t in tasks:
        rank(t.key)
    return ranks


class _Schedule:
    """Which tasks are ready, which to start next, and the steps' progress."""

    def __init__(self, tasks: Sequence[Task], progress: Progress, parallel: bool) -> None:
        rank = _ranks(tasks)
        # parallel: the longest remaining chain first; serial: in the order given
        self.priority = {t.key: ((-rank[t.key] if parallel else 0.0), i)
                         for i, t in enumerate(tasks)}
        self.progress = progress
        self.outputs: dict[str, Any] = {}
        self.pending = {t.key: t for t in tasks}
        self.running: dict[str, Task] = {}
        self.step_tasks: dict[str, int] = {}
        for t in tasks:
            self.step_tasks[t.step] = self.step_tasks.get(t.step, 0) + 1
        self.step_seconds = dict.fromkeys(self.step_tasks, 0.0)

    def next_task(self) -> Task | None:
        """The ready task to start now, or None."""
        ready = [t for t in self.pending.values() if all(k in self.outputs for k in t.waits_for)]
        return min(ready, key=lambda t: self.priority[t.key], default=None)

    def start(self, task: Task) -> tuple[Any, ...]:
        """Mark ``task`` running; its call arguments."""
        del self.pending[task.key]
        self.running[task.key] = task
        self.progress.running(self._running_steps())
        return (*task.args, *(self.outputs[k] for k in task.needs))

    def finish(self, task: Task, output: Any, seconds: float) -> None:
        del self.running[task.key]
        self.outputs[task.key] = output
        self.step_seconds[task.step] += seconds
        self.step_tasks[task.step] -= 1
        if self.step_tasks[task.step] == 0:
            self.progress.finished(task.step, self.step_seconds[task.step])
        self.progress.running(self._running_steps())

    def _running_steps(self) -> list[str]:
        return list(dict.fromkeys(t.step for t in self.running.values()))

    @property
    def done(self) -> bool:
        return not self.pending and not self.running


# --------------------------------------------------------------------------------------------
# Worker processes
# --------------------------------------------------------------------------------------------


def _portable(exc: BaseException, where: str) -> BaseException:
    """``exc`` with its worker traceback as a note, or a RuntimeError carrying it when the
    exception does not survive pickling."""
    text = "".join(traceback.format_exception(exc))
    try:
        exc.add_note(f"(raised in a report worker, {where}):\n{text}")
        copy = pickle.loads(pickle.dumps(exc))
        if type(copy) is type(exc):
            return exc
    except Exception:  # noqa: BLE001 - anything that cannot travel travels as text
        pass
    return RuntimeError(f"{type(exc).__name__} in a report worker, {where}:\n{text}")


def _exit_with(parent: multiprocessing.process.BaseProcess) -> None:
    """End this worker when ``parent`` ends, however it ended (even SIGKILL, which leaves it
    no time to end its workers)."""
    parent.join()
    os._exit(1)


def _worker_main(conn: Connection, preload: tuple[str, ...]) -> None:
    # Ctrl-C reaches the whole process group: the parent alone handles it (and ends us)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    parent = multiprocessing.parent_process()
    if parent is not None:
        threading.Thread(target=_exit_with, args=(parent,), daemon=True).start()
    # off-screen drawing, without importing matplotlib here for a pool that never draws
    os.environ["MPLBACKEND"] = "Agg"
    if "matplotlib" in sys.modules:  # a fork server's preload imported it: backend as the user's
        sys.modules["matplotlib"].use("Agg")
    for name in preload:  # import the numerical stack while the parent plans
        importlib.import_module(name)
    while True:
        try:
            job = conn.recv()
        except EOFError:  # the report ended (interrupted) before it could give us a task
            return
        if job is None:
            return
        key, function, args = job
        started = time.process_time()
        try:
            output = function(*args)
        except BaseException as exc:  # noqa: BLE001 - every failure goes back to the parent
            conn.send((False, _portable(exc, f"task {key!r}"), time.process_time() - started))
            continue
        seconds = time.process_time() - started
        if "control" in sys.modules:  # a task's output may hold python-control's systems
            _register_reducers()
        try:
            conn.send((True, output, seconds))
        except Exception as exc:  # noqa: BLE001 - an output that cannot be pickled
            conn.send((False, _portable(exc, f"sending the output of task {key!r}"), seconds))


@dataclass
class _Worker:
    process: multiprocessing.process.BaseProcess
    conn: Connection
    task: Task | None = None


def _context(preload: tuple[str, ...]) -> multiprocessing.context.BaseContext:
    """The fork server where the platform has one, else spawn: both start the workers clean
    (not copies of this process); the fork server imports ``preload`` once, in parallel with
    this process, and forks every worker from there with the numerical stack loaded, where
    spawn has each worker import it again (seconds of CPU each)."""
    if "forkserver" not in multiprocessing.get_all_start_methods():
        return multiprocessing.get_context("spawn")
    context = multiprocessing.get_context("forkserver")
    context.set_forkserver_preload(list(preload))  # taken when the server starts
    return context


class WorkerPool:
    """``workers`` worker processes for :func:`execute`; a context manager.

    Start it early: the workers import ``preload`` (module names) while this process goes on
    (:func:`_context`). Leaving the ``with`` block normally stops them; by an exception
    (Ctrl-C, SIGTERM, a failed task) terminates them at once, and returns only when they have
    ended.

    Parameters
    ----------
    workers : int
        Number of processes (>= 1).
    preload : iterable of str
        Modules each worker imports when it starts (with a fork server: the first pool's
        list is the server's).
    """

    def __init__(self, workers: int, preload: Iterable[str] = PRELOAD) -> None:
        if workers < 1:
            raise ValueError(f"a worker pool needs at least one worker, not {workers}")
        self.workers: list[_Worker] = []
        self._start_error: BaseException | None = None
        self._lock = threading.Lock()  # between the starter and terminate()
        self._abandoned = False  # terminate() was called: a worker started now ends at once
        # A fork server answers only once it has imported the preload: start the workers
        # from a thread, so that this process imports its own modules meanwhile.
        self._starter = threading.Thread(target=self._start, args=(workers, tuple(preload)),
                                         name="hcctrl-report-pool-start", daemon=True)
        self._starter.start()

    def _start(self, workers: int, preload: tuple[str, ...]) -> None:
        block_ctrl_c_for_new_processes()  # this thread only starts them: for good
        # set while the workers start, which copy the environment (whether this process's own
        # libraries, loading meanwhile, see them does not matter: its computing is the workers')
        unset = [name for name in ONE_THREAD if name not in os.environ]
        os.environ.update({name: ONE_THREAD[name] for name in unset})
        try:
            context = _context(preload)
            for _ in range(workers):
                parent, child = context.Pipe()
                process = context.Process(target=_worker_main, args=(child, preload),
                                          name="hcctrl-report-worker", daemon=True)
                process.start()
                child.close()
                with self._lock:
                    if self._abandoned:  # no task was sent to it: nothing to wait for
                        process.terminate()
                        process.join()
                        return
                    self.workers.append(_Worker(process, parent))
        except BaseException as exc:  # noqa: BLE001 - raised in this process's thread
            self._start_error = exc
        finally:
            for name in unset:
                os.environ.pop(name, None)

    def started(self) -> list[_Worker]:
        """The workers, once all have started.

        Raises
        ------
        Exception
            What starting them raised.
        """
        self._starter.join()
        if self._start_error is not None:
            raise self._start_error
        return self.workers

    def __enter__(self) -> WorkerPool:
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        if exc_type is None:
            self.close()
        else:
            self.terminate()

    def close(self) -> None:
        """Let the workers finish and end."""
        self._starter.join()
        for w in self.workers:
            try:
                w.conn.send(None)
            except OSError:
                pass  # already gone
        for w in self.workers:
            w.process.join()

    def terminate(self) -> None:
        """End the workers now (SIGTERM) and wait until they have.

        A pool still starting (its fork server importing the preload: the command refused
        its input meanwhile) is not waited for: its workers have had no task, and each ends
        as it starts."""
        with self._lock:
            self._abandoned = True
        for w in self.workers:
            w.process.terminate()
        for w in self.workers:
            w.process.join()

    def run(self, schedule: _Schedule) -> None:
        """Run the schedule's tasks to the end, one per worker at a time."""
        _register_reducers()
        workers = self.started()
        while not schedule.done:
            for w in workers:
                if w.task is None:
                    task = schedule.next_task()
                    if task is None:
                        break
                    w.task = task
                    w.conn.send((task.key, task.function, schedule.start(task)))
            busy = [w for w in workers if w.task is not None]
            if not busy:
                raise RuntimeError("no task can start: " + ", ".join(schedule.pending))
            ready = wait([w.conn for w in busy] + [w.process.sentinel for w in busy])
            for w in busy:
                if w.conn not in ready and w.process.sentinel not in ready:
                    continue
                try:
                    ok, output, seconds = w.conn.recv()
                except (EOFError, OSError):  # it died: its end of the pipe closed
                    w.process.join()
                    raise RuntimeError(f"a report worker ended (exit code "
                                       f"{w.process.exitcode}) while computing "
                                       f"{w.task.key!r}") from None
                task, w.task = w.task, None
                if not ok:
                    raise output
                schedule.finish(task, output, seconds)


def execute(tasks: Sequence[Task], progress: Progress,
            pool: WorkerPool | None = None) -> Mapping[str, Any]:
    """Run every task, each once its needs are done; their outputs by key.

    Parameters
    ----------
    tasks : sequence of Task
        Keys unique, needs among the keys, no cycle.
    progress : Progress
        Told each step as its last task finishes.
    pool : WorkerPool, optional
        Run the tasks on these workers; without one, here, one after the other in the order
        given (each after its needs).

    Returns
    -------
    mapping
        Task key -> output, in the order of ``tasks`` (whatever the order they ran in).

    Raises
    ------
    ValueError
        The tasks do not form a valid graph (a programming error).
    """
    schedule = _Schedule(tasks, progress, parallel=pool is not None)
    if pool is not None:
        pool.run(schedule)
    else:
        while (task := schedule.next_task()) is not None:
            args = schedule.start(task)
            started = time.process_time()
            output = task.function(*args)
            schedule.finish(task, output, time.process_time() - started)
    return {t.key: schedule.outputs[t.key] for t in tasks}
