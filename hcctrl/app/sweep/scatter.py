"""Weather window: a site's H_s x T_p (or T_z) scatter diagram and the share of time operable.

File format (CSV; lines starting with ``#`` are comments, e.g. the source of the numbers)::

    hs_m/tp_s, 5, 7, 9, 11        <- first cell names the period: hs_m/tp_s or hs_m/tz_s,
    0.5, 120, 310, 90, 10            then the period class values [s]
    1.5, 60, 410, 260, 40         <- H_s class value [m], then the occurrences in each class
    ...

Occurrences are counts or probabilities in any unit (they are normalised by their total). Each
class is judged at its stated values, so give class upper limits for a conservative answer.
Zero-crossing periods are converted to the peak period of the sweep's spectrum at that H_s
(T_z = 2 pi sqrt(m0/m2) of the spectrum, solved for T_p).

The share of time operable at a cable length is the total probability of the classes whose H_s
is at most the allowable H_s (:func:`hcctrl.app.sweep.results.allowable_hs`) at their T_p.
Between two grid periods the lower allowable H_s of the two applies; classes outside the grid's
T_p range, or above its highest H_s, count as not operable (the sweep says nothing there).
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np
from scipy.optimize import brentq

from hcctrl.app.sweep.grid import Cell, SweepGrid, cell_config
from hcctrl.config import Config
from hcctrl.errors import ConfigError
from hcctrl.sea_state import summarize_spectrum
from hcctrl.spectra import spectrum_from_config
from hcctrl.textfile import read_text

PERIOD_KINDS = {"hs_m/tp_s": "tp", "hs_m/tz_s": "tz"}
TP_OVER_TZ_BRACKET = (1.0, 2.0)  # T_p / T_z of every spectrum here (1.41 PM, ~1.2 gamma 5)


@dataclass(frozen=True)
class ScatterTable:
    """A scatter diagram.

    Attributes
    ----------
    path : str
    period : str
        ``"tp"`` or ``"tz"``: which period the columns give.
    hs_m : ndarray
        H_s class values [m] (rows).
    period_s : ndarray
        Period class values [s] (columns).
    probability : ndarray
        Occurrence probability of each class, shape (rows, columns), summing to 1.
    """

    path: str
    period: str
    hs_m: np.ndarray
    period_s: np.ndarray
    probability: np.ndarray


def read_scatter(path: str | Path) -> ScatterTable:
    """Read a scatter diagram in the module's format.

    Raises
    ------
    ConfigError
        ``--scatter`` unreadable or not in the format.
    """
    def bad(what: str) -> ConfigError:
        return ConfigError("--scatter", str(path), f"expected a readable scatter CSV ({what}; "
                           "format: README, File formats)")

    text = read_text(path, "--scatter", "scatter CSV")
    rows = [[c.strip() for c in row] for row in csv.reader(
        ln for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#"))]
    if len(rows) < 2 or rows[0][0] not in PERIOD_KINDS:
        raise bad(f"the first row must start with {' or '.join(PERIOD_KINDS)}")
    try:
        periods = np.array([float(c) for c in rows[0][1:]])
        hs = np.array([float(r[0]) for r in rows[1:]])
        counts = np.array([[float(c) for c in r[1:]] for r in rows[1:]])
    except ValueError as exc:
        raise bad(f"a non-numeric cell: {exc}") from None
    if counts.shape != (hs.size, periods.size):
        raise bad("every row needs one value per period column")
    if not (np.all(np.isfinite(counts)) and np.all(counts >= 0) and counts.sum() > 0
            and np.all(hs > 0) and np.all(periods > 0)):
        raise bad("values must be finite, occurrences >= 0 with a positive total, classes > 0")
    return ScatterTable(path=str(path), period=PERIOD_KINDS[rows[0][0]], hs_m=hs,
                        period_s=periods, probability=counts / counts.sum())


def peak_period(config: Config, grid: SweepGrid, hs_m: float, tz_s: float) -> float | None:
    """The T_p [s] whose sweep spectrum at ``hs_m`` has the zero-crossing period ``tz_s``.

    None when no T_p in :data:`TP_OVER_TZ_BRACKET` times ``tz_s`` gives it, or the config
    rejects the sea state.
    """
    def tz_error(tp: float) -> float:
        cfg = cell_config(config, grid, Cell(hs_m, tp, grid.length_m[0], grid.seeds[0]))
        return summarize_spectrum(spectrum_from_config(cfg.sea)).tz_s - tz_s

    lo, hi = (r * tz_s for r in TP_OVER_TZ_BRACKET)
    try:
        if tz_error(lo) * tz_error(hi) > 0:
            return None
        return float(brentq(tz_error, lo, hi, xtol=1e-4))
    except ConfigError:
        return None


def _allowable_at(tp: float, grid_tp: Sequence[float], allowed: Sequence[float | None]) -> float:
    """Allowable H_s at a period between grid periods: the lower of the two neighbours."""
    if not grid_tp[0] <= tp <= grid_tp[-1]:
        return -math.inf
    i = int(np.searchsorted(grid_tp, tp, side="left"))
    neighbours = [allowed[i]] if grid_tp[i] == tp else [allowed[i - 1], allowed[i]]
    return -math.inf if None in neighbours else min(neighbours)


def operable_share(config: Config, grid: SweepGrid, table: ScatterTable,
                   allowable: dict[float, list[float | None]]) -> dict[float, float]:
    """Share of the time operable per cable length (module docstring).

    Parameters
    ----------
    config : Config
        The sweep's base config (its spectrum converts T_z to T_p).
    grid : SweepGrid
    table : ScatterTable
    allowable : dict
        :func:`hcctrl.app.sweep.results.allowable_hs`.

    Returns
    -------
    dict
        ``{length_m: share}`` with share in [0, 1].
    """
    tp = np.empty(table.probability.shape)
    for i, hs in enumerate(table.hs_m):
        for j, period in enumerate(table.period_s):
            if table.period == "tp":
                tp[i, j] = period
            else:
                converted = peak_period(config, grid, float(hs), float(period))
                tp[i, j] = math.nan if converted is None else converted
    out = {}
    for length, allowed in allowable.items():
        ok = np.array([[hs <= _allowable_at(tp[i, j], grid.tp_s, allowed)
                        if math.isfinite(tp[i, j]) else False
                        for j in range(tp.shape[1])] for i, hs in enumerate(table.hs_m)])
        out[length] = float(np.sum(table.probability[ok]))
    return out
