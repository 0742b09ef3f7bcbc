"""Output file paths given on the command line: resolved and checked before any computing.

Rules, the same for every ``--out FILE`` style option:

* an existing folder means "write into it" under the command's default file name;
* a name without an extension gets the default one (``bode`` -> ``bode.png``);
* an extension the writer cannot produce, a parent folder that does not exist, or one that
  cannot be written is refused as a :class:`ConfigError` naming the option, before the work.

The command then reports the path returned here, which is the file it writes.
"""

from __future__ import annotations

import os
from pathlib import Path

from hcctrl.errors import ConfigError
from hcctrl.output_directory import creation_error


def resolve_output_file(given: str | Path, field: str, default_name: str,
                        suffixes: tuple[str, ...]) -> Path:
    """The file to write for ``--out given``, checked writable (rules in the module docstring).

    Parameters
    ----------
    given : str or Path
        What the user gave.
    field : str
        The option, for errors (``"--out"``).
    default_name : str
        File name used inside an existing folder, e.g. ``"bode.png"``; its extension is the
        one added to a bare name.
    suffixes : tuple of str
        Extensions the writer supports, without the dot, lower case.

    Returns
    -------
    Path

    Raises
    ------
    ConfigError
        Unsupported extension, missing or unwritable parent folder.
    """
    path = Path(given)
    if path.is_dir():
        path = path / default_name
    elif not path.suffix:
        path = path.with_name(path.name + Path(default_name).suffix)
    suffix = path.suffix.lower().lstrip(".")
    if suffix not in suffixes:
        raise ConfigError(field, str(given), f"expected a file name ending in one of "
                          f"{', '.join('.' + s for s in suffixes)} (found .{suffix})")
    parent = path.parent
    if not parent.is_dir():
        raise ConfigError(field, str(given), f"expected a file in an existing folder "
                          f"({parent} does not exist)")
    refused = creation_error(parent)
    if refused is not None:
        raise ConfigError(field, str(given), f"expected a writable file ({parent} takes no new "
                          f"files: {refused.strerror})")
    if path.exists() and not os.access(path, os.W_OK):
        raise ConfigError(field, str(given), f"expected a writable file ({path} cannot be "
                          "written: permission denied)")
    return path


def check_output_folder(folder: str | Path, field: str, own: frozenset[str], what: str) -> set[str]:
    """Refuse an output folder that holds anything the command would not write itself.

    A command that writes its files into ``--out DIR`` may do so only into a new or empty
    folder, or one holding nothing but files of its own names (an earlier run's, which it
    rewrites; ``NAME.tmp`` leftovers of an interrupted atomic write included), so that a
    user's file is never overwritten.

    Parameters
    ----------
    folder : str or Path
    field : str
        The option, for errors (``"--out"``).
    own : frozenset of str
        The file names the command writes.
    what : str
        The folder the command accepts besides a new or empty one, in words (``"one of an
        earlier hcctrl sweep"``).

    Returns
    -------
    set of str
        The names the folder holds (empty for a new folder).

    Raises
    ------
    ConfigError
        ``folder`` is a file, or holds other files (the first three are named).
    """
    folder = Path(folder)
    if folder.exists() and not folder.is_dir():
        raise ConfigError(field, str(folder), "expected a directory (it is a file)")
    names = {p.name for p in folder.iterdir()} if folder.is_dir() else set()
    foreign = sorted(names - own - {n + ".tmp" for n in own})
    if foreign:
        listed = ", ".join(foreign[:3]) + (f" and {len(foreign) - 3} more" if len(foreign) > 3
                                          else "")
        raise ConfigError(field, str(folder), f"expected a new or empty directory, or {what} "
                          f"(it holds {listed}; nothing was changed)")
    return names
