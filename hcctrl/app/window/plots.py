"""Figures of ``hcctrl window``: the monthly weather windows of a hindcast, and a forecast
against its limit.

Each ``*_plot`` function follows :mod:`hcctrl.plotting` (an optional ``ax``, or ``axes`` for
the two monthly panels; returns what it drew on); :func:`window_figure` and
:func:`forecast_figure` draw them on a figure of their own, to save.
"""

from __future__ import annotations

from datetime import datetime, timezone
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from hcctrl.app.window import ForecastAnalysis, HindcastAnalysis
from hcctrl.plotting import axes_or_new, new_figure, panels_or_new
from hcctrl.weather_window import S_PER_H, WindowStatistics

MONTHS = ("Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec")
PANEL_SIZE_IN = (8.0, 3.6)  # a new figure of one monthly panel [in]
MONTHLY_SIZE_IN = (8.0, 6.0)  # the two monthly panels [in]
FORECAST_SIZE_IN = (8.0, 4.0)


def _values(stats: WindowStatistics, name: str) -> np.ndarray:
    return np.array([np.nan if getattr(m, name) is None else getattr(m, name)
                     for m in stats.months], dtype=float)


def window_probability_plot(stats: WindowStatistics, ax: Axes | None = None) -> Axes:
    """Per month: the probability that a window of T_R starting at a random time is workable
    (bars) and the share of the time workable (markers); months without data are left empty.

    Parameters
    ----------
    stats : WindowStatistics
    ax : Axes, optional
    """
    ax = axes_or_new(ax, PANEL_SIZE_IN)
    x = np.arange(12)
    ax.bar(x, 100 * _values(stats, "window_probability"), color="tab:blue", width=0.7,
           label=f"a window of T_R = {stats.reference_period_h:.3g} h starts")
    ax.plot(x, 100 * _values(stats, "share_workable"), "o", color="black", ms=5,
            label="share of the time workable")
    ax.set_xticks(x, MONTHS)
    ax.set_xlim(-0.6, 11.6)
    ax.set_ylim(0, 100)
    ax.set_ylabel("probability [%]")
    ax.grid(True, axis="y", alpha=0.3)
    ax.legend(fontsize=7, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncols=2)
    return ax


def waiting_time_plot(stats: WindowStatistics, ax: Axes | None = None) -> Axes:
    """Per month: mean and 90th-percentile waiting time to the next workable window [h].

    Parameters
    ----------
    stats : WindowStatistics
    ax : Axes, optional
    """
    ax = axes_or_new(ax, PANEL_SIZE_IN)
    x = np.arange(12)
    ax.bar(x - 0.18, _values(stats, "mean_wait_h"), width=0.36, color="tab:orange",
           label="mean")
    ax.bar(x + 0.18, _values(stats, "p90_wait_h"), width=0.36, color="tab:red", label="P90")
    ax.set_xticks(x, MONTHS)
    ax.set_xlim(-0.6, 11.6)
    ax.set_ylabel("waiting time to the next window [h]")
    ax.grid(True, axis="y", alpha=0.3)
    ax.legend(fontsize=7, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncols=2)
    return ax


def window_statistics_plot(analysis: HindcastAnalysis, axes: Any = None) -> np.ndarray:
    """The two monthly panels of a hindcast analysis (window probability above the waiting
    time), titled with what was judged.

    Parameters
    ----------
    analysis : HindcastAnalysis
    axes : array of 2 Axes, optional
        Top and bottom panel (best sharing x); a new figure when None.

    Returns
    -------
    ndarray
        The 2 x 1 array of Axes drawn on.
    """
    axes = panels_or_new(axes, (2, 1), MONTHLY_SIZE_IN, sharex=True)
    window_probability_plot(analysis.statistics, ax=axes[0, 0])
    waiting_time_plot(analysis.statistics, ax=axes[1, 0])
    s, setup = analysis.series, analysis.setup
    years = (s.end_s - float(s.time_s[0])) / (365.25 * 24 * S_PER_H)
    axes[0, 0].figure.suptitle(
        f"Weather windows against {setup.limit_name} (T_R = {setup.times.t_r_h:.3g} h): "
        f"{s.path}, {years:.1f} years", fontsize=9, wrap=True)  # a long path: more lines
    return axes


def window_figure(analysis: HindcastAnalysis) -> Figure:
    """:func:`window_statistics_plot` on a figure of its own, to save."""
    fig = new_figure(*MONTHLY_SIZE_IN)
    window_statistics_plot(analysis, fig.subplots(2, 1, sharex=True, squeeze=False))
    return fig


def forecast_figure(analysis: ForecastAnalysis) -> Figure:
    """:func:`forecast_plot` on a figure of its own, to save."""
    fig = new_figure(*FORECAST_SIZE_IN)
    forecast_plot(analysis, ax=fig.add_subplot())
    return fig


def forecast_plot(analysis: ForecastAnalysis, ax: Axes | None = None) -> Axes:
    """The whole forecast's H_s against the limit at its T_p, the window of T_R from its first
    time shaded green (GO) or red (NO-GO), the first failure marked.

    Parameters
    ----------
    analysis : ForecastAnalysis
    ax : Axes, optional
    """
    ax = axes_or_new(ax, FORECAST_SIZE_IN)
    d, s = analysis.decision, analysis.series

    def hours(t: np.ndarray | float) -> np.ndarray:
        return (np.asarray(t, dtype=float) - d.start_s) / S_PER_H

    # each record holds until the next one (or the end of the series): a step per record
    edges = hours(np.append(s.time_s, s.end_s))
    limit = analysis.setup.limit.hs_at(s.tp_s)
    ax.stairs(s.hs_m, edges, color="tab:blue", lw=1.5, label="forecast H_s")
    ax.stairs(np.where(np.isfinite(limit), limit, np.nan), edges, color="black", ls="--",
              label=f"{analysis.setup.limit_name} at the forecast T_p")
    bad = s.hs_m > limit
    ax.plot(hours(s.time_s[bad]), s.hs_m[bad], "x", color="tab:red", label="not workable")
    if d.first_failure_s is not None:
        ax.axvline(hours(d.first_failure_s), color="tab:red", lw=1.0, label="first failure")
    ax.axvspan(0.0, hours(d.end_s), color="tab:green" if d.go else "tab:red", alpha=0.1,
               label=f"T_R = {analysis.setup.times.t_r_h:.3g} h")
    start = datetime.fromtimestamp(d.start_s, tz=timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    ax.set_xlabel(f"hours from {start}")
    ax.set_ylabel("H_s [m]")
    ax.set_ylim(bottom=0.0)
    ax.set_title(f"{'GO' if d.go else 'NO-GO'} over T_R from the forecast's first time "
                 f"(binding: {d.binding_criterion})", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="lower center", bbox_to_anchor=(0.5, 1.08), ncols=3)
    return ax
