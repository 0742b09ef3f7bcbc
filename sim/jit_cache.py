"""Keep numba's on-disk cache of the plant consistent across source edits.

numba's ``cache=True`` keys each compiled function on its own source file only: a function
that calls or reads constants from another module (the integrator loop calling
:func:`sim.plant.evaluate`, the plant reading the ``P_*`` indices of :mod:`sim.parameters`)
keeps its stale machine code when only that other module changes. :func:`ensure_fresh` runs on
import of :mod:`sim`, before anything is compiled: it fingerprints all ``sim`` sources and
drops the package's cached machine code when the fingerprint changed.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parent
_STAMP = PACKAGE_DIR / "__pycache__" / "jit_sources.sha256"


def _fingerprint() -> str:
    digest = hashlib.sha256()
    for path in sorted(PACKAGE_DIR.rglob("*.py")):
        digest.update(path.relative_to(PACKAGE_DIR).as_posix().encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()


def ensure_fresh() -> None:
    """Delete the package's numba cache files if any ``sim`` source changed since they were
    written (silently does nothing on a read-only install)."""
    try:
        current = _fingerprint()
        if _STAMP.is_file() and _STAMP.read_text() == current:
            return
        for pattern in ("*.nbi", "*.nbc"):
            for cached in PACKAGE_DIR.rglob(f"__pycache__/{pattern}"):
                cached.unlink(missing_ok=True)
        _STAMP.parent.mkdir(exist_ok=True)
        _STAMP.write_text(current)
    except OSError:
        pass
