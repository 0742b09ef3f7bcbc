"""``hcctrl sweep``'s engine: a grid of nonlinear runs judged by operability criteria.

:mod:`~hcctrl.app.sweep.grid` (cells and their config), :mod:`~hcctrl.app.sweep.controller`
(``--gains``), :mod:`~hcctrl.app.sweep.cell` (one cell's run, judged by
:func:`sim.judge.judge_window`, the judge of every run), :mod:`~.executor` (serial, local processes,
Dask), :mod:`~.store` (the folder, resumable), :mod:`~.results` (grid points, allowable H_s),
:mod:`~.limits` (the limiting H_s), :mod:`~.scatter` (share of time operable), :mod:`~.plots`
(the map). This module ties
them: :func:`execute` runs the pending cells into the store, :func:`summarize` reads the map
back out.
"""

from __future__ import annotations

import csv
import io
import json
from dataclasses import dataclass
from typing import Any

from hcctrl.app.sweep.cell import CellRecord
from hcctrl.app.sweep.grid import Cell, SweepGrid
from hcctrl.app.sweep.limits import OperationLimit, operation_limit
from hcctrl.app.sweep.progress import SweepProgress
from hcctrl.app.sweep.results import GridPoint, allowable_hs, grid_points
from hcctrl.app.sweep.scatter import ScatterTable, operable_share, read_scatter
from hcctrl.app.sweep.store import SweepStore, ordered


def execute(store: SweepStore, cells: list[Cell], *, workers: int = 1,
            scheduler: str | None = None, progress: SweepProgress | None = None) -> None:
    """Run ``cells`` of the store's sweep, appending each record to the store as it ends.

    Parameters
    ----------
    store : SweepStore
    cells : list of Cell
        The cells to run (normally ``store.pending()``).
    workers : int
        Local processes; 1 runs in this process. Ignored with ``scheduler``.
    scheduler : str, optional
        Address of a Dask scheduler to submit the cells to.
    progress : SweepProgress, optional
    """
    # the executors import the plant (cell runs); reading a sweep back needs none of it
    from hcctrl.app.sweep.executor import run_dask, run_local, run_serial

    with store.appender() as out:
        def on_result(record: CellRecord) -> None:
            out.append(record)
            if progress is not None:
                progress.update(not record.ok)

        if scheduler is not None:
            run_dask(store.config, store.grid, cells, on_result, scheduler)
        elif workers > 1 and len(cells) > 1:
            run_local(store.config, store.grid, cells, on_result, min(workers, len(cells)))
        else:
            run_serial(store.config, store.grid, cells, on_result)


@dataclass(frozen=True)
class SweepResult:
    """A sweep's results (the content of ``sweep.json``).

    Attributes
    ----------
    grid : SweepGrid
    cells : list of CellRecord
        One record per finished cell and seed, in grid order.
    points : list of GridPoint
    allowable : dict
        Allowable H_s per length, one value per grid T_p (:func:`allowable_hs`).
    limits : OperationLimit
        The limiting H_s per length and for the operation (:mod:`~.limits`).
    operability : dict or None
        Share of the time operable per length (with a scatter table).
    scatter : str or None
        The scatter table's path.
    """

    grid: SweepGrid
    cells: list[CellRecord]
    points: list[GridPoint]
    allowable: dict[float, list[float | None]]
    limits: OperationLimit
    operability: dict[float, float] | None
    scatter: str | None

    @property
    def failed(self) -> int:
        """Cells whose run failed."""
        return sum(not c.ok for c in self.cells)

    def to_json_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "grid": self.grid.to_json_dict(),
            "gains": self.grid.gains,
            "tension_gains": [g.to_json_dict() for g in self.grid.tension_gains],
            "cells_total": len(self.grid.cells()), "cells_finished": len(self.cells),
            "cells_failed": self.failed,
            "cells": [c.to_json_dict(timing=False) for c in self.cells],
            "points": [p.to_json_dict() for p in self.points],
            "allowable_hs": [{"length_m": L, "tp_s": list(self.grid.tp_s), "hs_m": hs}
                             for L, hs in self.allowable.items()],
            "limiting_hs": self.limits.to_json_dict(),
        }
        if self.operability is not None:
            out["scatter"] = self.scatter
            out["operability"] = [{"length_m": L, "share": share}
                                  for L, share in self.operability.items()]
        return out


def summarize(store: SweepStore, scatter: ScatterTable | None = None) -> SweepResult:
    """The results of the finished cells in the store."""
    records = ordered(store.grid, store.records())
    points = grid_points(store.grid, records)
    allowable = allowable_hs(store.grid, points)
    share = (operable_share(store.config, store.grid, scatter, allowable)
             if scatter is not None else None)
    return SweepResult(grid=store.grid, cells=records, points=points, allowable=allowable,
                       limits=operation_limit(store.grid, points, store.config.lowering),
                       operability=share, scatter=scatter.path if scatter is not None else None)


def load_sweep(folder: str) -> SweepResult:
    """The results of the sweep in ``folder`` (with its scatter table, if it had one).

    Raises
    ------
    ConfigError
        ``folder`` holds no sweep, or its scatter table is no longer readable.
    """
    store = SweepStore.open_existing(folder, field="--sweep", for_writing=False)
    written = store.folder / "sweep.json"
    scatter = json.loads(written.read_text(encoding="utf-8")).get("scatter") \
        if written.is_file() else None
    return summarize(store, read_scatter(scatter) if scatter else None)


def cells_csv(result: SweepResult) -> str:
    """``cells.csv``: one row per cell and seed, the record's keys as columns."""
    if not result.cells:
        return ""
    rows = [c.to_json_dict(timing=False) for c in result.cells]
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=list(rows[0]), lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({**row, "set": " ".join(row["set"])})
    return buf.getvalue()


def sweep_json(result: SweepResult) -> str:
    """``sweep.json`` text (strict JSON)."""
    return json.dumps(result.to_json_dict(), indent=1, allow_nan=False) + "\n"


__all__ = ["Cell", "SweepGrid", "SweepResult", "cells_csv", "execute", "load_sweep", "summarize",
           "sweep_json"]
