"""A reference commit checked out for a same-run comparison (the benchmarks' "before" column).

``with reference_tree("bf8e631") as path:`` extracts the commit with ``git archive`` into a
temporary folder; a benchmark runs the same measuring code in a subprocess with that folder
first on ``sys.path``, so that both columns come from the same machine state.
"""

from __future__ import annotations

import json
import subprocess
import sys
import tarfile
import tempfile
import time
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator

ROOT = Path(__file__).resolve().parents[1]
BEFORE = "bf8e631"  # main before issues 14-17: the figures the issues quote


@contextmanager
def reference_tree(revision: str) -> Iterator[Path]:
    """The source tree of ``revision`` in a temporary folder (removed afterwards)."""
    with tempfile.TemporaryDirectory() as tmp:
        archive = Path(tmp) / "ref.tar"
        subprocess.run(["git", "archive", "-o", str(archive), revision], cwd=ROOT, check=True)
        ref = Path(tmp) / "ref"
        with tarfile.open(archive) as tar:
            tar.extractall(ref, filter="data")
        yield ref


# the measuring snippets' timer, run inside a tree's subprocess: best of n calls [s]
BEST_OF = '''
import time


def best(f, n):
    times = []
    for _ in range(n):
        t = time.perf_counter(); f(); times.append(time.perf_counter() - t)
    return min(times)
'''
CLI = ("import sys; sys.path.insert(0, sys.argv[1]); "
       "from hcctrl.app.cli import main; sys.exit(main(sys.argv[2:]))")


def measured_in(source: Path, code: str, *args: str) -> dict[str, float]:
    """Run the measuring ``code`` in a subprocess with ``source`` first on ``sys.path``
    (``sys.argv[1]``; ``args`` follow) and return the JSON object its last line prints."""
    out = subprocess.run([sys.executable, "-c", code, str(source), *args],
                         check=True, capture_output=True, text=True, cwd=source).stdout
    return json.loads(out.strip().splitlines()[-1])


def command_seconds(source: Path, argv: list[str]) -> float:
    """Wall time [s] of ``hcctrl argv`` run from the tree ``source``, start-up included;
    NaN when the command fails (or does not exist in that tree)."""
    t = time.perf_counter()
    done = subprocess.run([sys.executable, "-c", CLI, str(source), *argv], cwd=source,
                          capture_output=True)
    elapsed = time.perf_counter() - t
    return elapsed if done.returncode == 0 else float("nan")
