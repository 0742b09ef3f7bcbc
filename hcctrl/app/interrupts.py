"""Ctrl-C and the worker processes the application starts.

Ctrl-C at a terminal sends SIGINT to the whole foreground process group, so to a command's
worker processes as well. The command alone answers it (the report ends, the sweep drains its
cells); a worker that saw it while it still imports would die with a traceback. A process
inherits the signal mask of the thread that starts it: the threads that start workers block
SIGINT first (:func:`block_ctrl_c_for_new_processes`).
"""

from __future__ import annotations

import signal
from multiprocessing import resource_tracker


def block_ctrl_c_for_new_processes() -> set[signal.Signals] | None:
    """Block SIGINT in the calling thread, so that the processes it starts from now on never
    see Ctrl-C (nor a fork server such a process starts, which imports before it ignores it).

    multiprocessing's resource tracker, which every process-based pool starts once, is
    started here first: starting it blocks SIGINT in the calling thread and then unblocks it,
    which would undo the block.

    Returns
    -------
    set of signal.Signals or None
        The thread's previous mask (for ``signal.pthread_sigmask(signal.SIG_SETMASK, ...)``),
        or None where there are no POSIX signal masks (nothing is done).
    """
    if not hasattr(signal, "pthread_sigmask"):
        return None
    resource_tracker.ensure_running()
    return signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
