"""``hcctrl window``'s engine: from a sweep's operational limit to weather windows.

:func:`window_setup` gathers the planning inputs -- the operation's limiting H_s of the sweep
(:mod:`hcctrl.app.sweep.limits`), T_POP (default: the configured lowering's duration), T_C, T_R
and the alpha factors -- into a :class:`WindowSetup`, whose :attr:`~WindowSetup.limit` is the
curve the metocean series is judged against: OP_WF = alpha x OP_LIM, alpha from the table at
each T_p's OP_LIM as the design H_s (alpha = 1 without a table: OP_LIM itself). Then
:func:`hindcast_analysis` gives the monthly window statistics of a hindcast
(:func:`hcctrl.weather_window.window_statistics`) and :func:`forecast_analysis` the go/no-go of
a forecast (:func:`hcctrl.weather_window.check_forecast`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from hcctrl.app.sweep import SweepResult
from hcctrl.app.sweep.limits import GRID_TOP
from hcctrl.config import Config
from hcctrl.errors import ConfigError
from hcctrl.metocean import MetoceanSeries, iso_utc, read_metocean
from hcctrl.payout import lowering_duration
from hcctrl.weather_restricted import (
    WEATHER_RESTRICTED_MAX_H,
    AlphaTable,
    ReferencePeriod,
    reference_period,
)
from hcctrl.weather_window import (
    S_PER_H,
    ForecastDecision,
    LimitCurve,
    WindowStatistics,
    check_forecast,
    window_statistics,
)


@dataclass(frozen=True)
class WindowSetup:
    """The planning inputs of a weather-window analysis.

    Attributes
    ----------
    sweep_folder : str
    sweep : SweepResult
    times : ReferencePeriod
        T_POP, T_C (and T_R).
    t_pop_from_lowering : bool
        T_POP is the configured lowering's duration (not given on the command line).
    alpha_table : AlphaTable or None
    alpha : tuple of float
        Alpha at each T_p of the limit (all 1 without a table).
    op_lim : LimitCurve
        The operation's limiting H_s (OP_LIM).
    limit : LimitCurve
        The curve used: OP_WF = alpha x OP_LIM.
    notes : tuple of str
        What the reader must know about these inputs, in words.
    """

    sweep_folder: str
    sweep: SweepResult
    times: ReferencePeriod
    t_pop_from_lowering: bool
    alpha_table: AlphaTable | None
    alpha: tuple[float, ...]
    op_lim: LimitCurve
    limit: LimitCurve
    notes: tuple[str, ...]

    @property
    def limit_name(self) -> str:
        """``"OP_WF"`` with an alpha table, else ``"OP_LIM"``."""
        return "OP_WF" if self.alpha_table is not None else "OP_LIM"

    def to_json_dict(self) -> dict[str, Any]:
        """The inputs' part of ``hcctrl window --json``."""
        limits = self.sweep.limits
        return {
            "sweep": self.sweep_folder, "gains": self.sweep.grid.gains,
            "reference_period_h": self.times.t_r_h, "t_pop_h": self.times.t_pop_h,
            "t_c_h": self.times.t_c_h,
            "t_pop_source": "lowering" if self.t_pop_from_lowering else "--t-pop-h",
            "weather_restricted": self.times.weather_restricted,
            "alpha_table": None if self.alpha_table is None else self.alpha_table.path,
            "alpha": [{"tp_s": tp, "op_lim_hs_m": hs, "alpha": a}
                      for tp, hs, a in zip(self.op_lim.tp_s, self.op_lim.hs_m, self.alpha)],
            "limit_kind": self.limit_name,
            "limit": self.limit.rows(),
            "operation_lengths_m": list(limits.lengths_m),
            "lengths_within_lowering_range": limits.within_lowering,
            "notes": list(self.notes),
        }


def window_setup(sweep_folder: str, sweep: SweepResult, config: Config,
                 t_pop_h: float | None = None, t_c_h: float | None = None,
                 alpha_table: AlphaTable | None = None) -> WindowSetup:
    """The planning inputs (module docstring).

    Parameters
    ----------
    sweep_folder : str
    sweep : SweepResult
    config : Config
        The lift (the sweep's config): its lowering gives the default T_POP.
    t_pop_h, t_c_h : float, optional
        T_POP and T_C [h]; defaults the lowering's duration and T_POP.
    alpha_table : AlphaTable, optional

    Raises
    ------
    ConfigError
        A time that is not positive, or an alpha table that does not cover the operation's
        period.
    """
    from_lowering = t_pop_h is None
    times = reference_period(lowering_duration(config) / S_PER_H if from_lowering else t_pop_h,
                             t_c_h)
    op_lim = sweep.limits.curve
    notes = []
    low = config.lowering
    if from_lowering:
        notes.append(f"T_POP = {times.t_pop_h:.3g} h is the configured lowering "
                     f"({low.start_length_m:g} to {low.end_length_m:g} m at "
                     f"{low.speed_m_s:g} m/s, hold {low.hold_s:g} s); other phases of the "
                     "operation are not in it: state the whole planned time with --t-pop-h")
    if t_c_h is None:
        notes.append("T_C = T_POP (no --t-c-h: the rules' value when the contingency time is "
                     "not known)")
    if not times.weather_restricted:
        notes.append(f"T_R = {times.t_r_h:.3g} h > {WEATHER_RESTRICTED_MAX_H:g} h: not a "
                     "weather-restricted operation; the rules ask for a limit from the "
                     "seasonal extremes instead, so the numbers below are for information only")
    if alpha_table is None:
        alpha = tuple(1.0 for _ in op_lim.tp_s)
        notes.append("alpha = 1 (no --alpha table): the limit is OP_LIM itself, with no "
                     "allowance for the uncertainty of a forecast")
    else:
        period = alpha_table.period_of(times)
        alpha = tuple(alpha_table.factor(period, hs) for hs in op_lim.hs_m)
        first, last = alpha_table.hs_m[0], alpha_table.hs_m[-1]
        outside = [hs for hs in op_lim.hs_m if hs < first or (hs > last and not
                                                             alpha_table.classes)]
        if outside:
            notes.append(f"design H_s {min(outside):.2f} m lies outside the alpha table's H_s "
                         f"columns ({first:g} to {last:g} m): the nearest column's alpha is "
                         "used there")
    limits = sweep.limits
    if not limits.within_lowering:
        notes.append("no swept length lies in the lowering's range "
                     f"{limits.lowering_range_m[0]:g}-{limits.lowering_range_m[1]:g} m: the "
                     "limit is the lowest over all swept lengths")
    top = [tp for tp, c in zip(op_lim.tp_s, op_lim.criterion) if c == GRID_TOP]
    if top:
        notes.append("at T_p = " + ", ".join(f"{tp:g}" for tp in top) + " s every swept H_s "
                     "was operable: the limit there is at least the sweep's highest H_s "
                     f"({sweep.grid.hs_m[-1]:g} m); extend --hs to find it")
    limit = LimitCurve(op_lim.tp_s, tuple(a * hs for a, hs in zip(alpha, op_lim.hs_m)),
                       op_lim.criterion)
    return WindowSetup(sweep_folder=sweep_folder, sweep=sweep, times=times,
                       t_pop_from_lowering=from_lowering, alpha_table=alpha_table, alpha=alpha,
                       op_lim=op_lim, limit=limit, notes=tuple(notes))


def _checked_series(path: str, field: str, setup: WindowSetup) -> MetoceanSeries:
    series = read_metocean(path, field)
    if series.duration_s < setup.times.t_r_h * S_PER_H:
        raise ConfigError(field, path, f"a series longer than T_R = {setup.times.t_r_h:.3g} h "
                          f"(it covers {series.duration_s / S_PER_H:.3g} h)")
    return series


def series_json(series: MetoceanSeries) -> dict[str, Any]:
    """What was read: ``path``, ``format``, ``records``, ``missing``, ``step_h``, ``start``,
    ``end``."""
    return {"path": series.path, "format": series.kind, "records": int(series.time_s.size),
            "missing": series.missing, "step_h": series.step_s / S_PER_H,
            "start": iso_utc(float(series.time_s[0])), "end": iso_utc(series.end_s)}


@dataclass(frozen=True)
class HindcastAnalysis:
    """A hindcast's weather windows against a setup's limit."""

    setup: WindowSetup
    series: MetoceanSeries
    statistics: WindowStatistics

    def to_json_dict(self) -> dict[str, Any]:
        """``hcctrl window --hindcast --json``."""
        s = self.statistics
        return {**self.setup.to_json_dict(),
                "hindcast": {**series_json(self.series),
                             "outside_tp_range": s.outside_tp_range},
                "months": [m.to_json_dict() for m in s.months],
                "whole_series": s.whole.to_json_dict()}


def hindcast_analysis(setup: WindowSetup, path: str) -> HindcastAnalysis:
    """Read a hindcast and compute its weather windows.

    Raises
    ------
    ConfigError
        The file is not a clean series (:func:`hcctrl.metocean.read_metocean`), or it is
        shorter than T_R.
    """
    series = _checked_series(path, "--hindcast", setup)
    return HindcastAnalysis(setup, series,
                            window_statistics(series, setup.limit, setup.times.t_r_h * S_PER_H))


@dataclass(frozen=True)
class ForecastAnalysis:
    """A forecast's go/no-go against a setup's limit."""

    setup: WindowSetup
    series: MetoceanSeries
    decision: ForecastDecision

    def to_json_dict(self) -> dict[str, Any]:
        """``hcctrl window --forecast --json``."""
        d = self.decision
        return {**self.setup.to_json_dict(), "forecast": series_json(self.series),
                "decision": "GO" if d.go else "NO-GO",
                "window_start": iso_utc(d.start_s), "window_end": iso_utc(d.end_s),
                "first_failure_time": (None if d.first_failure_s is None
                                       else iso_utc(d.first_failure_s)),
                "binding_criterion": d.binding_criterion,
                "steps": [{"time": iso_utc(float(t)), "hs_m": float(hs), "tp_s": float(tp),
                           "limit_hs_m": float(lim) if math.isfinite(lim) else None,
                           "workable": bool(hs <= lim)}
                          for t, hs, tp, lim in zip(d.time_s, d.hs_m, d.tp_s, d.limit_hs_m)]}


def forecast_analysis(setup: WindowSetup, path: str) -> ForecastAnalysis:
    """Read a forecast and decide GO / NO-GO over T_R from its first time.

    Raises
    ------
    ConfigError
        The file is not a clean series, or it is shorter than T_R.
    """
    series = _checked_series(path, "--forecast", setup)
    return ForecastAnalysis(setup, series,
                            check_forecast(series, setup.limit, setup.times.t_r_h * S_PER_H))
