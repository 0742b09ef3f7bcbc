"""How the plant's functions are compiled (numba), in one place.

Every compiled function is cached on disk (``cache=True``). numba builds, for each function,
a wrapper that Python can call and another that C can call; the plant's functions that only
compiled code calls do without both (less to compile and cache on the first run):

* :data:`jit_internal` -- called from compiled code only;
* :data:`jit_entry` -- also called from Python (the integrators' entry points, the energy
  audit, the laws the tests and the run composition evaluate directly);
* :data:`jit_inline` -- inlined into its caller at numba IR level (the component blocks of
  :func:`sim.plant.evaluate`, small helpers whose constant arguments should fold); never
  compiled on its own, so its argument types never reach a cache index;
* :data:`jit_vectorised` -- as :data:`jit_internal`, for the loops over the wave components
  whose sums LLVM may reassociate (vectorise) and contract to fused multiply-adds (rounding at
  the 1e-16 relative level).

Processes that share numba's cache and start together (a sweep's workers, the test suite's,
two commands at once) would each compile the plant on a new install, about 12 s of CPU each:
:func:`compiled_for` compiles an entry point under a lock on the machine
(:func:`cache_lock`), so that one process compiles and the others, waiting meanwhile, load
what it cached.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import stat
import sys
import tempfile
import time
from pathlib import Path
from typing import Any, Iterator

import numba
from numba import njit

COMPILE_WAIT_S = 180.0  # longest wait for another process's compile, then compile here [s]
_POLL_S = 0.05  # how often a waiting process tries the lock [s]

jit_internal = njit(cache=True, no_cfunc_wrapper=True, no_cpython_wrapper=True)
jit_entry = njit(cache=True, no_cfunc_wrapper=True)
jit_inline = njit(cache=True, inline="always", no_cfunc_wrapper=True)
jit_vectorised = njit(cache=True, fastmath={"reassoc", "contract"}, no_cfunc_wrapper=True,
                      no_cpython_wrapper=True)


def lock_path() -> Path:
    """The lock file of the processes sharing this numba cache: one per cache folder
    (``NUMBA_CACHE_DIR``, else the one next to these sources), Python and numba release, in the
    temporary folder (always writable, where the sources' folder may not be)."""
    key = "|".join((os.environ.get("NUMBA_CACHE_DIR", ""), str(Path(__file__).resolve().parent),
                    sys.version, numba.__version__))
    digest = hashlib.sha256(key.encode()).hexdigest()[:16]
    return Path(tempfile.gettempdir()) / f"hcctrl-plant-compile-{digest}.lock"


@contextlib.contextmanager
def cache_lock(wait_s: float = COMPILE_WAIT_S) -> Iterator[bool]:
    """Hold the machine-wide compile lock (:func:`lock_path`) for the block; yields whether it
    is held.

    A process waiting longer than ``wait_s`` (the holder stopped, say) goes on without it, as
    does one where the lock cannot be taken (no ``fcntl``: not POSIX; the file not openable,
    or not a regular file: a symlink is not followed, a FIFO not waited on).
    The lock is the kernel's (``flock``): it ends with its process, however that ends.
    """
    try:
        import fcntl
        # the temporary folder is shared and what lies there could be anyone's: not through a
        # symlink, and without blocking (opening a FIFO waits for a writer)
        flags = os.O_RDONLY | os.O_CREAT | os.O_NONBLOCK | getattr(os, "O_NOFOLLOW", 0)
        fd = os.open(lock_path(), flags, 0o644)
    except (ImportError, OSError):
        yield False
        return
    if not stat.S_ISREG(os.fstat(fd).st_mode):
        os.close(fd)
        yield False
        return
    try:
        deadline = time.monotonic() + wait_s
        while True:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                held = True
                break
            except BlockingIOError:
                if time.monotonic() >= deadline:
                    held = False
                    break
                time.sleep(_POLL_S)
        try:
            yield held
        finally:
            if held:
                fcntl.flock(fd, fcntl.LOCK_UN)
    finally:
        os.close(fd)


def compiled_for(dispatcher: Any, args: tuple) -> None:
    """Have ``dispatcher``'s machine code for the types of ``args`` in this process, before
    its first call: loaded from numba's disk cache, or compiled (and cached) under
    :func:`cache_lock`, so that a process arriving meanwhile waits and then loads it. Once the
    dispatcher holds machine code, nothing (a call with other types compiles as numba does).

    Parameters
    ----------
    dispatcher : numba dispatcher
        A function of this package decorated with one of the ``jit_*`` above, callable from
        Python (:data:`jit_entry`); with ``NUMBA_DISABLE_JIT=1`` the plain function, for
        which there is nothing to do.
    args : tuple
        The arguments it is about to be called with (their types select the machine code).
    """
    overloads = getattr(dispatcher, "overloads", None)  # None: a plain function (no JIT)
    if overloads is None or overloads:  # or this process has it (one signature: the plant's)
        return
    signature = tuple(dispatcher.typeof_pyval(a) for a in args)  # milliseconds: first call only
    with cache_lock():
        dispatcher.compile(signature)  # the disk cache first, compiled only if not there
