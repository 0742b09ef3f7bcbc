"""An output folder made ready before any computing: created, and writable.

Every command that writes into ``--out DIR`` (simulate, lower, sweep, window) calls
:func:`prepare_output_directory` before it computes, so that a folder that cannot be made is a
one-line error instead of a traceback after the work. What the folder may already hold is each
command's own rule (:mod:`hcctrl.app.output_folder`, :mod:`hcctrl.app.output_file`).
"""

from __future__ import annotations

import os
import tempfile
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
    if not path.is_dir():
        raise ConfigError(field, str(directory), "expected a directory (it is a file)")
    refused = creation_error(path)
    if refused is not None:
        raise ConfigError(field, str(directory),
                          f"expected a writable directory ({refused.strerror})")
    return path


def creation_error(folder: str | Path) -> OSError | None:
    """Why a new file cannot be created in ``folder``, or None when it can.

    A file is created there and removed again. ``os.access`` cannot tell: for root it answers
    "writable" for every folder, also where the file system refuses new files (``/proc``,
    ``/sys``, an NFS export that maps root to nobody), so the refusal came only after the work.

    Parameters
    ----------
    folder : str or Path
        An existing folder.

    Returns
    -------
    OSError or None
        The error that creating a file raised (its ``strerror`` says why).
    """
    try:
        handle, probe = tempfile.mkstemp(prefix=".hcctrl-write-check-", dir=folder)
    except OSError as exc:
        return exc
    try:
        os.close(handle)
    finally:  # removed whatever happens: the folder may be the user's
        os.unlink(probe)
    return None
