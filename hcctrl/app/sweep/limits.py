"""The operational limit of a sweep: the limiting H_s against T_p, per length and for the
operation as a whole (``sweep.json``'s ``limiting_hs``).

At each (length, T_p) the grid is read upwards from calm seas, as for the allowable H_s
(:func:`~hcctrl.app.sweep.results.allowable_hs`): the last operable point h_k before the first
point h_k+1 that is not. Between the two, each criterion's utilisation u (worst seed) is taken
linear in H_s, and the limit is where the first of the criteria that fail at h_k+1 reaches
u = 1:

    H_s,lim = min over failing c of  h_k + (1 - u_c(h_k)) / (u_c(h_k+1) - u_c(h_k)) (h_k+1 - h_k)

so h_k <= H_s,lim < h_k+1: never above a point that fails. Where h_k+1 failed to run, is
unstable or unfinished (no utilisation to interpolate), the limit is h_k itself. With no
operable point the limit is 0 (the criterion of the lowest point binds); with every point
operable it is the grid's highest H_s (criterion :data:`GRID_TOP`: the sweep does not reach the
limit -- extend ``--hs``).

The operation's limit is the lowest over the swept lengths that the configured lowering passes
through (``lowering.start_length_m`` to ``end_length_m``), or over all swept lengths when none
lies in that range; the length that binds is kept with each point.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Sequence

from hcctrl.app.sweep.grid import SweepGrid
from hcctrl.app.sweep.results import GridPoint
from hcctrl.config import CRITERIA, LoweringConfig
from hcctrl.weather_window import LimitCurve

GRID_TOP = "grid_top"  # every grid point operable: the limit lies above the sweep
MISSING = "unfinished"  # a grid point whose runs have not all finished


def _crossing(below: GridPoint, above: GridPoint) -> tuple[float, str]:
    """(H_s where the first failing criterion reaches u = 1, that criterion)."""
    if above.limiting == "failed" or not above.utilisations:
        return below.hs_m, above.limiting
    found: list[tuple[float, str]] = []
    for name in CRITERIA:
        u0, u1 = below.utilisations.get(name), above.utilisations.get(name)
        if u1 is not None and u1 <= 1.0:
            continue  # passes at both points
        if u0 is None or u1 is None or not math.isfinite(u1):
            found.append((below.hs_m, name))  # unbounded above: nothing to interpolate
            continue
        found.append((below.hs_m + (1.0 - u0) / (u1 - u0) * (above.hs_m - below.hs_m), name))
    return min(found) if found else (below.hs_m, above.limiting)


def limit_curve(grid: SweepGrid, points: Sequence[GridPoint], length_m: float) -> LimitCurve:
    """The limiting H_s against the grid's T_p at one swept length (module docstring)."""
    at = {(p.hs_m, p.tp_s): p for p in points if p.length_m == length_m}
    hs_out, criteria = [], []
    for tp in grid.tp_s:
        column = [at.get((hs, tp)) for hs in grid.hs_m]
        k = -1
        while k + 1 < len(column) and column[k + 1] is not None and column[k + 1].operable:
            k += 1
        if k == len(column) - 1:
            limit, criterion = grid.hs_m[-1], GRID_TOP
        elif column[k + 1] is None:
            limit, criterion = (grid.hs_m[k] if k >= 0 else 0.0), MISSING
        elif k < 0:
            limit, criterion = 0.0, column[0].limiting
        else:
            limit, criterion = _crossing(column[k], column[k + 1])
        hs_out.append(float(limit))
        criteria.append(criterion)
    return LimitCurve(tp_s=tuple(grid.tp_s), hs_m=tuple(hs_out), criterion=tuple(criteria))


@dataclass(frozen=True)
class OperationLimit:
    """The limiting H_s of the whole operation and of each swept length.

    Attributes
    ----------
    per_length : dict
        ``{length_m: LimitCurve}`` of every swept length.
    lengths_m : tuple of float
        The lengths the operation's limit is taken over.
    within_lowering : bool
        Those lengths lie in the lowering's range (False: none did; all are used).
    lowering_range_m : (float, float)
        ``lowering.start_length_m``, ``lowering.end_length_m``.
    curve : LimitCurve
        The lowest of the lengths' limits at each T_p.
    binding_length_m : tuple of float
        The length whose limit is the lowest, per T_p.
    """

    per_length: dict[float, LimitCurve]
    lengths_m: tuple[float, ...]
    within_lowering: bool
    lowering_range_m: tuple[float, float]
    curve: LimitCurve
    binding_length_m: tuple[float, ...]

    def to_json_dict(self) -> dict[str, Any]:
        """``sweep.json``'s ``limiting_hs``."""
        return {
            "lengths": [{"length_m": L, "curve": c.rows()} for L, c in self.per_length.items()],
            "operation": {"lengths_m": list(self.lengths_m),
                          "within_lowering_range": self.within_lowering,
                          "lowering_range_m": list(self.lowering_range_m),
                          "curve": [{**row, "length_m": L} for row, L in
                                    zip(self.curve.rows(), self.binding_length_m)]}}


def operation_limit(grid: SweepGrid, points: Sequence[GridPoint],
                    lowering: LoweringConfig) -> OperationLimit:
    """The limiting H_s per swept length and for the operation (module docstring)."""
    per_length = {L: limit_curve(grid, points, L) for L in grid.length_m}
    low, high = sorted((lowering.start_length_m, lowering.end_length_m))
    inside = tuple(L for L in grid.length_m if low <= L <= high)
    lengths = inside or tuple(grid.length_m)
    hs, criteria, binding = [], [], []
    for i in range(len(grid.tp_s)):
        length = min(lengths, key=lambda L: per_length[L].hs_m[i])  # first of equals wins
        hs.append(per_length[length].hs_m[i])
        criteria.append(per_length[length].criterion[i])
        binding.append(length)
    return OperationLimit(per_length=per_length, lengths_m=lengths, within_lowering=bool(inside),
                          lowering_range_m=(lowering.start_length_m, lowering.end_length_m),
                          curve=LimitCurve(tuple(grid.tp_s), tuple(hs), tuple(criteria)),
                          binding_length_m=tuple(binding))
