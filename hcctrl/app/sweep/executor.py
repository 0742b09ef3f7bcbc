"""Executing a sweep's cells: in this process, on a local process pool, or on a Dask cluster.

Every executor calls ``on_result(record)`` in this process as each cell ends (in completion
order), so the caller can store it at once. Workers are long-lived: each compiles the plant
once (the pool initializer, or the first cell on a Dask worker), not once per cell.
"""

from __future__ import annotations

import itertools
import multiprocessing
import signal
import sys
import threading
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, as_completed, wait
from contextlib import contextmanager
from typing import Callable, Iterator, Sequence

from hcctrl.app.interrupts import block_ctrl_c_for_new_processes
from hcctrl.app.runs import warm_up
from hcctrl.app.sweep.cell import CellRecord, run_cell
from hcctrl.app.sweep.grid import Cell, SweepGrid
from hcctrl.config import Config
from hcctrl.errors import ConfigError

OnResult = Callable[[CellRecord], None]
DISTRIBUTED_HINT = 'the Dask extra is not installed: python -m pip install -e ".[distributed]"'


def run_serial(config: Config, grid: SweepGrid, cells: Sequence[Cell], on_result: OnResult) -> None:
    """Run the cells one after the other in this process."""
    for cell in cells:
        on_result(run_cell(config, grid, cell))


def _worker_init() -> None:
    # Ctrl-C reaches the whole process group: the parent alone handles it (run_local)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    warm_up()


@contextmanager
def _interrupt_deferred() -> Iterator[None]:
    """Hold a Ctrl-C back until the block ends, then raise it (a worker starts inside).

    Starting a worker is not atomic: interrupted half-way, the pool is left with a process it
    never fed (which then prints a traceback). A Ctrl-C inside the block is recorded and
    raised as KeyboardInterrupt when the block ends. SIGINT is also blocked in this thread
    (:func:`hcctrl.app.interrupts.block_ctrl_c_for_new_processes`), so that a worker started
    in the block never sees Ctrl-C, not even while it imports, before its initializer can
    ignore SIGINT. A process started with SIGINT ignored (``nohup``, a background job) keeps
    ignoring it: nothing to defer.
    """
    if (threading.current_thread() is not threading.main_thread()  # only it has handlers
            or not hasattr(signal, "pthread_sigmask")
            or signal.getsignal(signal.SIGINT) is signal.SIG_IGN):
        yield
        return
    caught: list[int] = []
    handler = signal.signal(signal.SIGINT, lambda signum, frame: caught.append(signum))
    mask = block_ctrl_c_for_new_processes()
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, mask)
        signal.signal(signal.SIGINT, handler)
    if caught:
        raise KeyboardInterrupt


def _drop_workers() -> None:
    """End the worker processes now (a second Ctrl-C: their cells are not waited for)."""
    for worker in multiprocessing.active_children():
        worker.terminate()


def run_local(config: Config, grid: SweepGrid, cells: Sequence[Cell], on_result: OnResult,
              workers: int) -> None:
    """Run the cells on ``workers`` local processes (spawned: each starts clean and warms up).

    One cell per worker is in flight at a time, so on Ctrl-C -- at any moment, also while the
    workers start -- only the cells in flight are left: they finish and are delivered, then
    the KeyboardInterrupt propagates; a second Ctrl-C ends the workers without waiting.
    """
    with _interrupt_deferred():
        pool = ProcessPoolExecutor(max_workers=workers, initializer=_worker_init,
                                   mp_context=multiprocessing.get_context("spawn"))
    todo = iter(cells)
    in_flight: set[Future] = set()

    def fill() -> None:
        for cell in itertools.islice(todo, workers - len(in_flight)):
            with _interrupt_deferred():  # submit may start a worker process
                in_flight.add(pool.submit(run_cell, config, grid, cell))

    try:
        try:
            fill()
            while in_flight:
                done, _ = wait(in_flight, return_when=FIRST_COMPLETED)
                for future in done:
                    in_flight.discard(future)
                    on_result(future.result())
                fill()
        except KeyboardInterrupt:
            try:
                if in_flight:
                    print(f"\ninterrupted: finishing the {len(in_flight)} running cells "
                          "(Ctrl-C again to drop them)", file=sys.stderr, flush=True)
                for future in as_completed(in_flight):
                    on_result(future.result())
                pool.shutdown(wait=True, cancel_futures=True)
            except KeyboardInterrupt:
                _drop_workers()
            raise
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def run_dask(config: Config, grid: SweepGrid, cells: Sequence[Cell], on_result: OnResult,
             scheduler: str) -> None:
    """Submit the cells to the Dask scheduler at ``scheduler`` (``tcp://HOST:PORT``).

    The workers that are connected now warm up first; workers joining later compile in their
    first cell. Every worker must import this hcctrl (the same installed version).

    Raises
    ------
    ConfigError
        The Dask extra is not installed, or the scheduler cannot be reached.
    """
    try:
        from distributed import Client
        from distributed import as_completed as dask_as_completed
    except ImportError:
        raise ConfigError("--scheduler", scheduler, DISTRIBUTED_HINT) from None
    try:
        client = Client(scheduler, timeout="20s")
    except (OSError, TimeoutError, ValueError) as exc:
        raise ConfigError("--scheduler", scheduler,
                          f"expected the address of a running Dask scheduler ({exc})") from None
    futures = []
    try:
        client.run(warm_up)  # compile on every worker now, not inside its first cell
        futures = client.map(run_cell, [config] * len(cells), [grid] * len(cells), cells,
                             pure=False)
        for future in dask_as_completed(futures):
            on_result(future.result())
    finally:
        client.cancel(futures)
        client.close()
