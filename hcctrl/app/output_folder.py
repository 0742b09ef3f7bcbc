"""Output folders of ``hcctrl simulate --out DIR`` and ``hcctrl lower --out DIR``: nothing of the
user's is overwritten.

A command writes into DIR only when DIR is new, empty, or holds nothing but an earlier output of
the same command: the files listed in the folder's :data:`MANIFEST`, which the command keeps up to
date as it writes. Any other entry (a user's own ``timeseries.csv`` among them) makes the command
refuse the folder before it computes anything, naming what is there. (``hcctrl report`` and
``hcctrl sweep`` apply the same rule with their own markers.)
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable

from hcctrl.errors import ConfigError
from hcctrl.output_directory import prepare_output_directory

MANIFEST = ".hcctrl-output.json"
_SHOWN = 5  # foreign entries named in the error


@dataclass(frozen=True)
class OutputFolder:
    """A folder claimed by one command (:func:`claim_output_folder`).

    Attributes
    ----------
    path : Path
    command : str
        The command that owns it, e.g. ``"simulate"``.
    """

    path: Path
    command: str

    def record(self, files: Iterable[str | Path]) -> None:
        """Add written ``files`` (inside :attr:`path`) to the manifest."""
        names = set(_manifest_files(self.path, self.command) or ())
        names.update(Path(f).name for f in files)
        (self.path / MANIFEST).write_text(json.dumps(
            {"command": self.command, "files": sorted(names)}, indent=1) + "\n", encoding="utf-8")


def _manifest_files(folder: Path, command: str) -> list[str] | None:
    """The files the manifest lists for ``command``; None without a readable manifest of it."""
    try:
        manifest = json.loads((folder / MANIFEST).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if not isinstance(manifest, dict) or manifest.get("command") != command:
        return None
    files = manifest.get("files")
    return [f for f in files if isinstance(f, str)] if isinstance(files, list) else None


def claim_output_folder(directory: str | Path, command: str, *,
                        field: str = "--out") -> OutputFolder:
    """Create ``directory`` or accept it for ``command``, before any computing.

    Parameters
    ----------
    directory : str or Path
        The ``--out`` folder.
    command : str
        The command that will write there (its manifest entry).
    field : str
        The option, for errors.

    Returns
    -------
    OutputFolder

    Raises
    ------
    ConfigError
        ``directory`` is a file, cannot be created or written, or holds entries that are not
        an earlier output of ``command`` (module docstring).
    """
    path = Path(directory)
    if path.exists() and not path.is_dir():
        raise ConfigError(field, str(directory), "expected a folder, not an existing file")
    if path.is_dir():
        ours = set(_manifest_files(path, command) or ()) | {MANIFEST}
        foreign = sorted(p.name for p in path.iterdir() if p.name not in ours or not p.is_file())
        if foreign:
            shown = ", ".join(foreign[:_SHOWN]) + (f" and {len(foreign) - _SHOWN} more"
                                                   if len(foreign) > _SHOWN else "")
            raise ConfigError(field, str(directory), f"expected a new or empty folder, or an "
                              f"earlier `hcctrl {command} --out` folder ({MANIFEST}); it holds "
                              f"{shown}, which {command} would not overwrite")
    return OutputFolder(path=prepare_output_directory(path, field=field), command=command)
