"""A reference commit checked out for a same-run comparison (the benchmarks' "before" column).

``with reference_tree("bf8e631") as path:`` extracts the commit with ``git archive`` into a
temporary folder; a benchmark runs the same measuring code in a subprocess with that folder
first on ``sys.path``, so that both columns come from the same machine state.
"""

from __future__ import annotations

import subprocess
import tarfile
import tempfile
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
