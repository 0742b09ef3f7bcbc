"""An output folder made ready before any computing: created, and writable.

Every command that writes into ``--out DIR`` (simulate, lower, sweep, window) calls
:func:`prepare_output_directory` before it computes, so that a folder that cannot be made is a
one-line error instead of a traceback after the work. What the folder may already hold is each
command's own rule (:mod:`hcctrl.app.output_folder`, :mod:`hcctrl.app.output_file`).
"""

from __future__ import annotations

import os
from pathlib import Path

from hcctrl.errors import ConfigError


def prepare_output_directory(directory: str | Path, *, field: str = "--out") -> Path:
    """Create ``directory`` if needed and check that it is writable.

    Parameters
    ----------
    directory : str or Path
    field : str
        The option, for errors.

    Returns
    -------
    Path

    Raises
    ------
    ConfigError
        If it cannot be created or written to.
    """
    path = Path(directory)
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ConfigError(field, str(directory),
                          f"expected a directory that can be created ({exc.strerror})") from None
    if not path.is_dir() or not os.access(path, os.W_OK | os.X_OK):
        raise ConfigError(field, str(directory), "expected a writable directory")
    return path
