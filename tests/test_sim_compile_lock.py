"""The plant is compiled once on a machine, not once per process (:mod:`sim.compiled`): a
process that needs machine code another process is compiling waits for it and loads what that
one cached; the lock is the kernel's, gone with its holder."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import threading
from pathlib import Path

import pytest

from sim.compiled import cache_lock, compiled_for

ROOT = Path(__file__).resolve().parents[1]

TOY = """
from sim.compiled import jit_entry

@jit_entry
def add_one(x):
    return x + 1.0
"""

# holds the lock, says so, and on a line from stdin compiles the toy (into the cache) and ends
HOLDER = """
import sys
from numba import float64
from sim.compiled import cache_lock
with cache_lock() as held:
    print("held" if held else "not held", flush=True)
    sys.stdin.readline()
    if len(sys.argv) > 1:
        import toy
        toy.add_one.compile((float64,))
"""

# says it starts, then asks for the toy's machine code; prints the cache hits
WAITER = """
import toy
from sim.compiled import compiled_for
print("asking", flush=True)
compiled_for(toy.add_one, (1.0,))
print(sum(toy.add_one._cache_hits.values()), toy.add_one(1.0), flush=True)
"""


def _python(code: str, env: dict[str, str], *args: str) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-c", textwrap.dedent(code), *args], env=env,
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)


def _env(tmp_path: Path) -> dict[str, str]:
    return {**os.environ, "PYTHONPATH": os.pathsep.join((str(tmp_path), str(ROOT))),
            "NUMBA_CACHE_DIR": os.environ.get("NUMBA_CACHE_DIR", str(tmp_path / "cache"))}


def test_the_lock_excludes_other_processes_and_ends_with_its_holder(tmp_path, monkeypatch):
    """While another process holds the lock it is not granted here (a wait with a time limit
    goes on without it); killed, the holder leaves it free at once."""
    env = _env(tmp_path)
    monkeypatch.setenv("NUMBA_CACHE_DIR", env["NUMBA_CACHE_DIR"])  # the same lock file
    holder = _python(HOLDER, env)
    try:
        assert holder.stdout.readline().strip() == "held"
        with cache_lock(wait_s=0.3) as held:
            assert not held
    finally:
        holder.send_signal(signal.SIGKILL)
        holder.wait()
        holder.stdout.close()
        holder.stdin.close()
    with cache_lock(wait_s=10.0) as held:
        assert held


def test_a_process_arriving_while_another_compiles_waits_and_loads_its_cache(tmp_path):
    """Process B asks for machine code while process A holds the lock to compile it: B
    compiles nothing itself, it waits for A and loads A's cache entry (one cache hit); without
    the lock it would have compiled its own (no hit)."""
    (tmp_path / "toy.py").write_text(TOY)
    env = _env(tmp_path)
    env["NUMBA_CACHE_DIR"] = str(tmp_path / "cache")  # an empty cache of its own
    compiler = _python(HOLDER, env, "compile")
    waiter = None
    try:
        assert compiler.stdout.readline().strip() == "held"
        waiter = _python(WAITER, env)
        assert waiter.stdout.readline().strip() == "asking"
        # B is now at the lock (or, were there none, compiling on its own); let A compile
        compiler.stdin.write("go\n")
        compiler.stdin.flush()
        assert compiler.wait(timeout=120) == 0
        out, _ = waiter.communicate(timeout=120)
        assert waiter.returncode == 0
        assert out.split() == ["1", "2.0"]
    finally:
        for proc in (compiler, waiter):
            if proc is not None and proc.poll() is None:
                proc.kill()
                proc.wait()


def test_with_the_jit_disabled_there_is_no_machine_code_to_get(monkeypatch):
    """``NUMBA_DISABLE_JIT=1`` leaves the entry points plain functions (how
    benchmarks/bench_sim.py times the uncompiled right-hand side): nothing to compile, no lock
    to take."""
    def plain(x):
        return x + 1.0

    def no_lock(*args, **kwargs):
        raise AssertionError("the lock was taken")

    monkeypatch.setattr("sim.compiled.cache_lock", no_lock)
    compiled_for(plain, (1.0,))


def test_a_symlink_in_place_of_the_lock_file_is_not_followed(tmp_path, monkeypatch):
    """The lock file lies in the shared temporary folder: a symlink there (anyone's) is not
    followed, nothing is created where it points, and the caller goes on without the lock."""
    from sim.compiled import lock_path

    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "cache"))  # a lock file of its own
    target = tmp_path / "elsewhere"
    link = lock_path()
    link.unlink(missing_ok=True)
    link.symlink_to(target)
    try:
        with cache_lock(wait_s=0.0) as held:
            assert not held
        assert not target.exists()
    finally:
        link.unlink()


def test_a_fifo_in_place_of_the_lock_file_is_not_waited_on(tmp_path, monkeypatch):
    """A FIFO at the lock file's name (anyone's, in the shared temporary folder) would block
    the open until a writer came: it is not waited on, the caller goes on without the lock."""
    from sim.compiled import lock_path

    if not hasattr(os, "mkfifo"):
        pytest.skip("no FIFOs on this system")
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "cache"))  # a lock file of its own
    fifo = lock_path()
    fifo.unlink(missing_ok=True)
    os.mkfifo(fifo)
    held = []

    def take() -> None:
        with cache_lock(wait_s=0.0) as got:
            held.append(got)

    taker = threading.Thread(target=take, daemon=True)
    try:
        taker.start()
        taker.join(timeout=10.0)
        assert not taker.is_alive(), "the open waits for a writer of the FIFO"
        assert held == [False]
    finally:
        if taker.is_alive():  # release it: a writer's open ends the reader's wait
            os.close(os.open(fifo, os.O_WRONLY | os.O_NONBLOCK))
        fifo.unlink()
