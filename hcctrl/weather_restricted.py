"""Weather-restricted operations: reference period, alpha factor and the forecasted limit.

DNV's marine-operation rules (the older *Rules for Planning and Execution of Marine Operations*,
DNV-OS-H101, now DNV-ST-N001 section 2.6) plan an operation of planned duration T_POP with a
contingency time T_C over the reference period T_R = T_POP + T_C; T_C = T_POP when it is not
known (T_R twice the planned time). An operation with T_R up to 72 h may be weather restricted:
it starts on a forecast, and its design limit OP_LIM is reduced by the alpha factor for the
forecast's uncertainty, OP_WF = alpha OP_LIM. A longer operation is not weather restricted: it
is designed for the seasonal extremes instead.

The alpha factor grows with the design H_s (a small sea state is harder to forecast in
proportion) and falls with the operation's length; the values depend on the forecast level and
the edition of the rules, so they come from a table the user supplies (:func:`read_alpha_table`).

Alpha table format (CSV, ``#`` lines are comments -- say there where the values come from)::

    t_r_h/hs_m, 1-2, 2-4, >4       <- first cell: which period indexes the rows, t_r_h (T_R)
    12, 0.68, 0.76, 0.80              or t_pop_h (T_POP); then the design H_s columns [m]
    ...                            <- a row: the period's upper limit [h] and one alpha per column

The columns are either all numbers -- design H_s points, alpha linear between them (the
DNV-ST-N001 tables) -- or all classes ``a-b`` and a last ``>a`` (the older rules' tables; a
value on a shared bound takes the lower class). Below the first column its alpha applies, above
the last the last's (the tables' "H_s <= 1 m" and "H_s >= 8 m" ends). A row applies up to its
period: the first row whose period is at or above the operation's. Periods and H_s columns must
increase, every cell must hold a number in (0, 1], and a period beyond the last row is refused.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hcctrl.errors import ConfigError
from hcctrl.textfile import read_text

WEATHER_RESTRICTED_MAX_H = 72.0  # DNV: operations with T_R above this are not weather restricted
ALPHA_INDEX = {"t_r_h/hs_m": "t_r", "t_pop_h/hs_m": "t_pop"}


@dataclass(frozen=True)
class ReferencePeriod:
    """The times of a weather-restricted operation (module docstring).

    Attributes
    ----------
    t_pop_h : float
        Planned operation time T_POP [h].
    t_c_h : float
        Contingency time T_C [h].
    """

    t_pop_h: float
    t_c_h: float

    @property
    def t_r_h(self) -> float:
        """Reference period T_R = T_POP + T_C [h]."""
        return self.t_pop_h + self.t_c_h

    @property
    def weather_restricted(self) -> bool:
        """T_R <= 72 h: the operation may be planned on a forecast."""
        return self.t_r_h <= WEATHER_RESTRICTED_MAX_H


def reference_period(t_pop_h: float, t_c_h: float | None = None) -> ReferencePeriod:
    """T_POP and T_C (default T_C = T_POP, the rules' value when it is not known).

    Raises
    ------
    ConfigError
        A time that is not a finite number > 0 (T_C >= 0).
    """
    if not (math.isfinite(t_pop_h) and t_pop_h > 0.0):
        raise ConfigError("--t-pop-h", t_pop_h, "expected a planned operation time > 0 [h]")
    t_c = t_pop_h if t_c_h is None else t_c_h
    if not (math.isfinite(t_c) and t_c >= 0.0):
        raise ConfigError("--t-c-h", t_c_h, "expected a contingency time >= 0 [h]")
    return ReferencePeriod(t_pop_h=float(t_pop_h), t_c_h=float(t_c))


@dataclass(frozen=True)
class AlphaTable:
    """Alpha factors by period and design H_s (module docstring).

    Attributes
    ----------
    path : str
    index : str
        ``"t_r"`` or ``"t_pop"``: the period of the rows.
    periods_h : tuple of float
        Row upper limits [h], increasing.
    hs_m : tuple of float
        Column H_s points, or the class lower bounds [m].
    classes : bool
        The columns are classes (constant alpha inside) rather than points.
    alpha : ndarray
        Shape (rows, columns).
    """

    path: str
    index: str
    periods_h: tuple[float, ...]
    hs_m: tuple[float, ...]
    classes: bool
    alpha: np.ndarray

    def period_of(self, times: ReferencePeriod) -> float:
        """The operation's period that indexes this table [h]."""
        return times.t_r_h if self.index == "t_r" else times.t_pop_h

    def row(self, period_h: float) -> int:
        """Index of the row that applies to ``period_h``.

        Raises
        ------
        ConfigError
            ``period_h`` beyond the last row.
        """
        for i, upper in enumerate(self.periods_h):
            if period_h <= upper:
                return i
        name = "T_R" if self.index == "t_r" else "T_POP"
        raise ConfigError("--alpha", self.path, f"a table that covers {name} = {period_h:g} h "
                          f"(its last row ends at {self.periods_h[-1]:g} h)")

    def factor(self, period_h: float, design_hs_m: float) -> float:
        """Alpha at the operation's period and a design H_s [m]."""
        values = self.alpha[self.row(period_h)]
        if not self.classes:
            return float(np.interp(design_hs_m, self.hs_m, values))
        # class k holds (bound_k, bound_k+1]; the first also everything below
        k = int(np.searchsorted(self.hs_m, design_hs_m, side="left")) - 1
        return float(values[min(max(k, 0), len(values) - 1)])


def _column(text: str) -> tuple[float, float | None]:
    """A column header: (H_s, None) for a point, (lower, upper) for a class (upper inf: >a)."""
    text = text.strip()
    if text.startswith(">"):
        return float(text[1:]), math.inf
    if "-" in text[1:]:
        lo, hi = text.split("-", 1)
        return float(lo), float(hi)
    return float(text), None


def read_alpha_table(path: str | Path) -> AlphaTable:
    """Read an alpha table in the module's format.

    Raises
    ------
    ConfigError
        Unreadable, not UTF-8, not in the format, or with a gap: naming ``--alpha``, the file
        and the line.
    """
    text = read_text(path, "--alpha", "alpha-factor CSV")

    def bad(line: int, what: str) -> ConfigError:
        return ConfigError("--alpha", f"{path}:{line}", f"expected an alpha table ({what}; "
                           "format: README, File formats)")

    numbered = [(i, ln) for i, ln in enumerate(text.splitlines(), 1)
                if ln.strip() and not ln.lstrip().startswith("#")]
    if not numbered:
        raise ConfigError("--alpha", str(path), "expected an alpha table (the file has no rows)")
    rows = [[c.strip() for c in r] for r in csv.reader(ln for _, ln in numbered)]
    lines = [i for i, _ in numbered]
    if rows[0][0] not in ALPHA_INDEX:
        raise bad(lines[0], f"the first cell must be {' or '.join(ALPHA_INDEX)}")
    try:
        columns = [_column(c) for c in rows[0][1:]]
    except ValueError:
        raise bad(lines[0], "H_s columns are numbers, or classes a-b and a last >a") from None
    classes = columns[0][1] is not None if columns else False
    if not columns or any((c[1] is not None) != classes for c in columns):
        raise bad(lines[0], "H_s columns are all numbers or all classes a-b (then >a)")
    if classes and (any(a[1] != b[0] for a, b in zip(columns, columns[1:]))
                    or any(c[1] <= c[0] for c in columns)):
        raise bad(lines[0], "H_s classes must follow each other, a-b, b-c, ..., >z")
    bounds = [c[0] for c in columns]
    if any(b <= a for a, b in zip(bounds, bounds[1:])) or bounds[0] < 0:
        raise bad(lines[0], "H_s columns must increase from >= 0")
    if len(rows) < 2:
        raise bad(lines[0], "at least one row of alpha values")
    periods, values = [], []
    for line, row in zip(lines[1:], rows[1:]):
        if len(row) != len(columns) + 1 or any(c == "" for c in row):
            raise bad(line, f"a period and {len(columns)} alpha values, no empty cell "
                      f"(found {sum(c != '' for c in row[1:])} values)")
        try:
            numbers = [float(c) for c in row]
        except ValueError as exc:
            raise bad(line, f"a non-numeric cell: {exc}") from None
        if not (math.isfinite(numbers[0]) and numbers[0] > 0):
            raise bad(line, "a period > 0 [h]")
        if not all(0.0 < a <= 1.0 for a in numbers[1:]):
            raise bad(line, "alpha values in (0, 1]")
        if periods and numbers[0] <= periods[-1]:
            raise bad(line, "periods increasing from row to row")
        periods.append(numbers[0])
        values.append(numbers[1:])
    return AlphaTable(path=str(path), index=ALPHA_INDEX[rows[0][0]], periods_h=tuple(periods),
                      hs_m=tuple(bounds), classes=classes, alpha=np.array(values))
