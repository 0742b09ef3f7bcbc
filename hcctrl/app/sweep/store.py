"""The sweep's folder: its manifest, the append-only cell store and the final output files.

``DIR/manifest.json`` names the grid and the config of the sweep (``DIR/config.toml`` holds the
config again as a file that ``--config`` reads); ``DIR/cells.jsonl`` gets one JSON line per
finished cell, flushed to disk as each cell ends, so an interrupted sweep (Ctrl-C, kill, crash)
loses at most the cells that were running. A folder holding anything else is never written to.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import tomli_w

from hcctrl.app.output_file import check_output_folder
from hcctrl.app.sweep.cell import CellRecord
from hcctrl.app.sweep.controller import TensionGains
from hcctrl.app.sweep.grid import Cell, SweepGrid, with_designed_gains
from hcctrl.config import Config, load_config
from hcctrl.errors import ConfigError
from hcctrl.output_directory import prepare_output_directory

MANIFEST = "manifest.json"
CONFIG = "config.toml"
STORE = "cells.jsonl"
FORMAT = "hcctrl-sweep-1"
# every file a sweep writes: a folder holding only these can be resumed
OWN_FILES = frozenset({MANIFEST, CONFIG, STORE, "cells.csv", "sweep.json", "operability_map.png",
                       "limiting_hs.png", "dynamic_amplification.png"})


def _plain(value: Any) -> Any:
    """JSON round trip: tuples become lists, so that specs compare as stored."""
    return json.loads(json.dumps(value))


def _manifest(grid: SweepGrid, config: Config) -> dict[str, Any]:
    return _plain({"format": FORMAT, "grid": grid.to_json_dict(), "gains": grid.gains,
                   "tension_gains": [g.to_json_dict() for g in grid.tension_gains],
                   "config": config.to_dict()})


def _identity(manifest: dict[str, Any]) -> dict[str, Any]:
    """What makes two sweeps the same one: all but the designed gains, which follow from it
    (a manifest from before ``--gains`` ran the configured controller)."""
    return {"gains": "configured",
            **{k: v for k, v in manifest.items() if k != "tension_gains"}}


def _grid(manifest: dict[str, Any]) -> SweepGrid:
    g = manifest["grid"]
    return SweepGrid(hs_m=tuple(g["hs_m"]), tp_s=tuple(g["tp_s"]),
                     length_m=tuple(g["length_m"]), seeds=tuple(g["seeds"]),
                     spectrum=g["spectrum"], gains=manifest.get("gains", "configured"),
                     tension_gains=tuple(TensionGains.from_json_dict(t)
                                         for t in manifest.get("tension_gains", [])))


class SweepStore:
    """The folder of one sweep; open it with :meth:`create_or_open` or :meth:`open_existing`.

    Parameters
    ----------
    folder : Path
    grid : SweepGrid
    config : Config
    """

    def __init__(self, folder: Path, grid: SweepGrid, config: Config) -> None:
        self.folder = folder
        self.grid = grid
        self.config = config

    @staticmethod
    def _check_folder(folder: Path) -> bool:
        """True if ``folder`` holds a sweep; raises if it holds foreign files."""
        names = check_output_folder(folder, "--out", OWN_FILES, "one of an earlier hcctrl sweep")
        if names and MANIFEST not in names:  # a sweep's files without its manifest
            raise ConfigError("--out", str(folder), "expected a new or empty directory, or one "
                              f"of an earlier hcctrl sweep (it holds {', '.join(sorted(names)[:3])}"
                              f" but no {MANIFEST}; nothing was changed)")
        return MANIFEST in names

    @staticmethod
    def holds_sweep(folder: str | Path) -> bool:
        """``folder`` holds a sweep's manifest (reopening it designs nothing)."""
        return (Path(folder) / MANIFEST).is_file()

    @classmethod
    def create_or_open(cls, folder: str | Path, grid: SweepGrid, config: Config) -> "SweepStore":
        """Start a sweep in ``folder`` or reopen the same sweep there.

        A new sweep's recommended gains are designed here
        (:func:`~hcctrl.app.sweep.grid.with_designed_gains`), after the folder was checked and
        before it is written; a reopened one keeps the gains in its manifest.

        Raises
        ------
        ConfigError
            ``folder`` holds foreign files, or a sweep of another grid, controller or config;
            no admissible recommended gains at a length.
        """
        folder = Path(folder)
        if cls._check_folder(folder):
            stored = json.loads((folder / MANIFEST).read_text(encoding="utf-8"))
            # its config as this version reads it: keys added since at their defaults
            stored["config"] = _plain(load_config(folder / CONFIG).to_dict())
            if _identity(stored) != _identity(_manifest(grid, config)):
                raise ConfigError("--out", str(folder),
                                  "holds a sweep of another grid, --gains or config; run the "
                                  "same command, or --resume alone, or use another directory")
            return cls(folder, _grid(stored), config)
        grid = with_designed_gains(config, grid)
        prepare_output_directory(folder)
        _write_atomic(folder / CONFIG, tomli_w.dumps(config.to_dict()))
        _write_atomic(folder / MANIFEST, json.dumps(_manifest(grid, config), indent=1) + "\n")
        return cls(folder, grid, config)

    @classmethod
    def open_existing(cls, folder: str | Path, *, field: str = "--resume",
                      for_writing: bool = True) -> "SweepStore":
        """Reopen the sweep in ``folder`` from its manifest (``--resume`` without a grid).

        Parameters
        ----------
        folder : str or Path
        field : str
            The argument named in the error.
        for_writing : bool
            The sweep will go on: refuse a folder that also holds foreign files.

        Raises
        ------
        ConfigError
            No sweep in ``folder`` (or foreign files in it, ``for_writing``).
        """
        folder = Path(folder)
        if for_writing:
            cls._check_folder(folder)
        if not folder.is_dir() or MANIFEST not in {p.name for p in folder.iterdir()}:
            raise ConfigError(field, str(folder), "expected a folder of an earlier hcctrl sweep "
                              f"(with {MANIFEST})")
        stored = json.loads((folder / MANIFEST).read_text(encoding="utf-8"))
        return cls(folder, _grid(stored), load_config(folder / CONFIG))

    def records(self) -> dict[tuple, CellRecord]:
        """The finished cells by :attr:`Cell.key`, parsed once from the store (a line cut
        short by a crash is dropped; records of older versions are read too).

        Raises
        ------
        ConfigError
            A complete line of the store is not a cell record.
        """
        out: dict[tuple, CellRecord] = {}
        path = self.folder / STORE
        if not path.is_file():
            return out
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            try:
                stored = json.loads(line)
            except json.JSONDecodeError:
                continue
            try:
                rec = CellRecord.from_json_dict(stored)
            except (KeyError, TypeError) as exc:
                raise ConfigError(f"{path}:{number}", line[:60] + ("..." if len(line) > 60
                                                                   else ""),
                                  f"expected a cell record of hcctrl sweep (no {exc}); "
                                  "remove the line to run the cell again") from None
            out[Cell(rec.hs_m, rec.tp_s, rec.length_m, rec.seed).key] = rec
        return out

    def pending(self) -> list[Cell]:
        """The grid's cells not yet in the store, in grid order."""
        done = self.records()
        return [c for c in self.grid.cells() if c.key not in done]

    def appender(self) -> "_Appender":
        """A context manager whose ``append(record)`` adds one line and syncs it to disk."""
        return _Appender(self.folder / STORE)

    def write_outputs(self, files: dict[str, str | bytes]) -> None:
        """Write the final output files atomically (names in :data:`OWN_FILES`)."""
        for name, content in files.items():
            assert name in OWN_FILES, name
            _write_atomic(self.folder / name, content)


class _Appender:
    """Appends records to the store file, one synced line each (see :meth:`SweepStore.appender`)."""

    def __init__(self, path: Path) -> None:
        self.path = path

    def __enter__(self) -> "_Appender":
        # a crash mid-line leaves an unterminated tail: cut it so the next line starts clean
        if self.path.is_file():
            data = self.path.read_bytes()
            if data and not data.endswith(b"\n"):
                with self.path.open("r+b") as fh:
                    fh.truncate(data.rfind(b"\n") + 1)
        self._fh = self.path.open("a", encoding="utf-8")
        return self

    def append(self, record: CellRecord) -> None:
        self._fh.write(json.dumps(record.to_json_dict(), allow_nan=False) + "\n")
        self._fh.flush()
        os.fsync(self._fh.fileno())

    def __exit__(self, *exc: object) -> None:
        self._fh.close()


def _write_atomic(path: Path, content: str | bytes) -> None:
    tmp = path.with_name(path.name + ".tmp")
    if isinstance(content, bytes):
        tmp.write_bytes(content)
    else:
        tmp.write_text(content, encoding="utf-8")
    os.replace(tmp, path)


def ordered(grid: SweepGrid, records: dict[tuple, CellRecord]) -> list[CellRecord]:
    """The stored records of ``grid``'s cells in grid order (cells not finished are left out)."""
    return [records[c.key] for c in grid.cells() if c.key in records]

