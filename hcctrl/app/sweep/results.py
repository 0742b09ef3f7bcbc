"""From the cells of a sweep to its operability map: verdict per grid point, allowable H_s.

A grid point (H_s, T_p, length) is operable when every seed's run finished and passed every
criterion. Its limiting criterion is that of its worst seed (largest utilisation; ``failed``
when a run failed). The allowable H_s at (T_p, length) is the highest H_s of the grid below
which every grid point is operable: the map is read upwards from calm seas and stops at the
first non-operable point, so an operable point above a failing one never widens the window.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Sequence

from hcctrl.app.sweep.cell import CellRecord
from hcctrl.app.sweep.grid import SweepGrid
from hcctrl.config import CRITERIA


@dataclass(frozen=True)
class GridPoint:
    """The verdict of one (H_s, T_p, length) over its seeds.

    Attributes
    ----------
    hs_m, tp_s, length_m : float
    operable : bool
        Every seed finished and passed every criterion.
    limiting : str
        Limiting criterion of the worst seed, or ``failed``.
    utilisation : float or None
        Largest limiting utilisation over the seeds (None when a run failed or is unbounded).
    seeds_failed : int
        Seeds whose run failed.
    utilisations : dict
        Per criterion (:data:`sim.judge.CRITERIA`), the largest utilisation
        over the seeds (None: unbounded, or a run failed).
    dynamic_amplification_factor : float or None
        Largest F_max / F_static over the seeds (None when a run failed).
    """

    hs_m: float
    tp_s: float
    length_m: float
    operable: bool
    limiting: str
    utilisation: float | None
    seeds_failed: int
    utilisations: dict[str, float | None] = field(default_factory=dict)
    dynamic_amplification_factor: float | None = None

    def to_json_dict(self) -> dict[str, Any]:
        return dict(hs_m=self.hs_m, tp_s=self.tp_s, length_m=self.length_m,
                    operable=self.operable, limiting=self.limiting,
                    utilisation=self.utilisation, seeds_failed=self.seeds_failed,
                    dynamic_amplification_factor=self.dynamic_amplification_factor)


def _largest(values: Sequence[float | None]) -> float | None:
    """The largest value, None if any is None (unbounded or failed)."""
    return None if any(v is None for v in values) else max(values)


def _worst(records: Sequence[CellRecord]) -> CellRecord:
    failed = [r for r in records if not r.ok]
    if failed:
        return failed[0]
    return max(records, key=lambda r: math.inf if r.limiting_utilisation is None
               else r.limiting_utilisation)


def grid_points(grid: SweepGrid, records: Sequence[CellRecord]) -> list[GridPoint]:
    """The verdict of every grid point whose seeds have all finished, in grid order.

    Parameters
    ----------
    grid : SweepGrid
    records : sequence of CellRecord
        Cell records (:func:`hcctrl.app.sweep.cell.run_cell`).
    """
    by_point: dict[tuple, list[CellRecord]] = {}
    for r in records:
        by_point.setdefault((r.hs_m, r.tp_s, r.length_m), []).append(r)
    out = []
    for length in grid.length_m:
        for tp in grid.tp_s:
            for hs in grid.hs_m:
                recs = by_point.get((hs, tp, length), [])
                if len(recs) < len(grid.seeds):
                    continue
                worst = _worst(recs)
                out.append(GridPoint(
                    hs_m=hs, tp_s=tp, length_m=length,
                    operable=all(r.ok and r.operable for r in recs),
                    limiting=worst.limiting, utilisation=worst.limiting_utilisation,
                    seeds_failed=sum(not r.ok for r in recs),
                    utilisations={c: _largest([r.utilisation[c] for r in recs])
                                  for c in CRITERIA},
                    dynamic_amplification_factor=_largest(
                        [r.dynamic_amplification_factor for r in recs])))
    return out


def allowable_hs(grid: SweepGrid, points: Sequence[GridPoint]) -> dict[float, list[float | None]]:
    """Allowable H_s [m] per cable length, one value per grid T_p (None: not even the lowest).

    Points missing from ``points`` (unfinished) end the operable range like failing ones.
    """
    verdict = {(p.hs_m, p.tp_s, p.length_m): p.operable for p in points}
    out: dict[float, list[float | None]] = {}
    for length in grid.length_m:
        column = []
        for tp in grid.tp_s:
            allowed = None
            for hs in grid.hs_m:
                if not verdict.get((hs, tp, length), False):
                    break
                allowed = hs
            column.append(allowed)
        out[length] = column
    return out
