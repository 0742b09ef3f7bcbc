"""Weather windows: when a metocean series allows an operation of reference period T_R.

An operational limit is a curve H_s,lim(T_p) (:class:`LimitCurve`). The series is laid on the
steps of its nominal time step Δ (the most common spacing of its records), from its first to
its last record; each record goes to its nearest step, so a late or early record (an NDBC buoy
moving its report from minute 50 to minute 0) keeps its place. A step is *workable* when its
record's H_s is at or below the limit at its T_p, the curve interpolated linearly in T_p;
outside the curve's T_p range nothing is known, so nothing is workable there. A step without a
record is a gap, and a gap is not workable (of two records on one step the worse counts).

A window of T_R starting at step t is workable when every step in [t, t + T_R) is: the
n = ceil(T_R / Δ) steps from t. Over the start steps whose whole window lies inside the
series, each equally likely, per calendar month of the start (UTC):

* ``window_probability`` -- the share of the start steps whose window is workable;
* the waiting time from a start step to the next start of a workable window (0 at one): its
  mean and 90th percentile (the empirical one: the smallest wait that at least 90 % of the
  starts do not exceed), ``mean_wait_h`` and ``p90_wait_h``. A start step after which the
  series holds no further window has no known waiting time and is left out of these two
  (``censored_h`` says how much time that was);
* ``share_workable`` -- the share of the month's steps (gaps included) that are workable.

Everything is a count of steps, so hand-made series can be checked by counting.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from hcctrl.metocean import MetoceanSeries

P90 = 0.9
S_PER_H = 3600.0
OUTSIDE_TP_RANGE = "tp_outside_limit"  # a binding criterion: T_p outside the known curve
GAP = "gap"  # a binding criterion: no data there


@dataclass(frozen=True)
class LimitCurve:
    """An operational limit: the highest workable H_s at each T_p of a grid.

    Attributes
    ----------
    tp_s : tuple of float
        Peak periods [s], strictly increasing.
    hs_m : tuple of float
        Limit H_s at each [m] (>= 0).
    criterion : tuple of str
        What binds at each (a sweep criterion's name).
    """

    tp_s: tuple[float, ...]
    hs_m: tuple[float, ...]
    criterion: tuple[str, ...]

    def __post_init__(self) -> None:
        if not (len(self.tp_s) == len(self.hs_m) == len(self.criterion) >= 1):
            raise ValueError("a limit curve needs one H_s and one criterion per T_p")
        if any(b <= a for a, b in zip(self.tp_s, self.tp_s[1:])):
            raise ValueError(f"limit-curve periods must increase strictly: {self.tp_s}")

    def hs_at(self, tp_s: np.ndarray | float) -> np.ndarray:
        """The limit H_s [m] at ``tp_s``, linear between grid periods; -inf outside them."""
        tp = np.asarray(tp_s, dtype=float)
        inside = (tp >= self.tp_s[0]) & (tp <= self.tp_s[-1])
        return np.where(inside, np.interp(tp, self.tp_s, self.hs_m), -np.inf)

    def criterion_at(self, tp_s: float) -> str:
        """The criterion binding at ``tp_s``: that of the lower of the two neighbouring grid
        points (:data:`OUTSIDE_TP_RANGE` outside the curve)."""
        if not self.tp_s[0] <= tp_s <= self.tp_s[-1]:
            return OUTSIDE_TP_RANGE
        i = int(np.searchsorted(self.tp_s, tp_s, side="left"))
        if self.tp_s[i] == tp_s or i == 0:
            return self.criterion[i]
        return self.criterion[min((i - 1, i), key=lambda k: self.hs_m[k])]

    def rows(self) -> list[dict[str, Any]]:
        """``[{tp_s, hs_m, criterion}]`` (JSON)."""
        return [{"tp_s": tp, "hs_m": hs, "criterion": c}
                for tp, hs, c in zip(self.tp_s, self.hs_m, self.criterion)]


@dataclass(frozen=True)
class StepSeries:
    """A series on the steps of its nominal time step (module docstring).

    Attributes
    ----------
    start_s : float
        Time of the first step [s since the epoch].
    step_s : float
        Δ [s].
    workable : ndarray of bool
        Per step.
    has_record : ndarray of bool
        Per step: False in a gap.
    outside_tp_range : ndarray of bool
        Per step: its record's T_p lies outside the limit curve.
    """

    start_s: float
    step_s: float
    workable: np.ndarray
    has_record: np.ndarray
    outside_tp_range: np.ndarray

    @property
    def time_s(self) -> np.ndarray:
        """Time of each step [s since the epoch]."""
        return self.start_s + self.step_s * np.arange(self.workable.size)

    def months(self) -> np.ndarray:
        """Calendar month (1-12, UTC) of each step."""
        t = np.round(self.time_s).astype(np.int64).astype("datetime64[s]")
        return t.astype("datetime64[M]").astype(np.int64) % 12 + 1

    def steps_in(self, duration_s: float) -> int:
        """Steps a window of ``duration_s`` covers: those in [t, t + duration)."""
        return max(1, math.ceil(duration_s / self.step_s - 1e-9))


def on_steps(series: MetoceanSeries, limit: LimitCurve) -> StepSeries:
    """Lay a series on its steps and judge each step against ``limit`` (module docstring)."""
    step = series.step_s
    index = np.rint((series.time_s - series.time_s[0]) / step).astype(np.int64)
    n = int(index[-1]) + 1
    ok_record = series.hs_m <= limit.hs_at(series.tp_s)
    workable = np.ones(n, dtype=bool)
    has_record = np.zeros(n, dtype=bool)
    outside = np.zeros(n, dtype=bool)
    has_record[index] = True
    np.logical_and.at(workable, index, ok_record)  # two records on a step: the worse one
    np.logical_or.at(outside, index, ~np.isfinite(limit.hs_at(series.tp_s)))
    return StepSeries(start_s=float(series.time_s[0]), step_s=step,
                      workable=workable & has_record, has_record=has_record,
                      outside_tp_range=outside)


@dataclass(frozen=True)
class PeriodStatistics:
    """Weather-window statistics of one calendar month over all years, or of the whole series.

    Attributes
    ----------
    month : int or None
        1-12, or None for the whole series.
    hours_of_data : float
        Covered time of the month in the series, gaps included [h].
    window_probability : float or None
        Share of the start times whose window of T_R is workable (None: no start time).
    mean_wait_h, p90_wait_h : float or None
        Mean and 90th percentile of the waiting time to the next workable window [h] (None:
        no start time with a known wait).
    share_workable : float or None
        Share of the covered time that is workable.
    censored_h : float
        Start time after which no window follows in the series (left out of the waits) [h].
    """

    month: int | None
    hours_of_data: float
    window_probability: float | None
    mean_wait_h: float | None
    p90_wait_h: float | None
    share_workable: float | None
    censored_h: float

    def to_json_dict(self) -> dict[str, Any]:
        return {"month": self.month, "hours_of_data": self.hours_of_data,
                "window_probability": self.window_probability, "mean_wait_h": self.mean_wait_h,
                "p90_wait_h": self.p90_wait_h, "share_workable": self.share_workable,
                "censored_h": self.censored_h}


@dataclass(frozen=True)
class WindowStatistics:
    """Weather windows of a hindcast against one limit (module docstring).

    Attributes
    ----------
    reference_period_h : float
        T_R [h].
    months : tuple of PeriodStatistics
        January to December.
    whole : PeriodStatistics
        The whole series.
    records : int
        Records used.
    outside_tp_range : int
        Records whose T_p lies outside the limit curve (counted not workable).
    """

    reference_period_h: float
    months: tuple[PeriodStatistics, ...]
    whole: PeriodStatistics
    records: int
    outside_tp_range: int


def window_starts(steps: StepSeries, reference_period_s: float) -> np.ndarray:
    """Per start step whose whole window lies in the series: its window is workable."""
    n = steps.steps_in(reference_period_s)
    bad = np.concatenate([[0], np.cumsum(~steps.workable)])
    return bad[n:] - bad[:-n] == 0


def waits_to_next_window(ok_start: np.ndarray) -> np.ndarray:
    """Per start step, the steps to the next start of a workable window (0 at one; -1: none
    follows in the series)."""
    index = np.arange(ok_start.size)
    marked = np.where(ok_start, index, ok_start.size)
    following = np.minimum.accumulate(marked[::-1])[::-1]
    return np.where(following < ok_start.size, following - index, -1)


def window_statistics(series: MetoceanSeries, limit: LimitCurve,
                      reference_period_s: float) -> WindowStatistics:
    """Weather-window statistics of a hindcast (module docstring).

    Parameters
    ----------
    series : MetoceanSeries
    limit : LimitCurve
    reference_period_s : float
        T_R [s], > 0.

    Returns
    -------
    WindowStatistics

    Raises
    ------
    ValueError
        T_R not positive, or longer than the series (no window fits).
    """
    steps = on_steps(series, limit)
    n_steps = steps.workable.size
    if not reference_period_s > 0.0 or steps.steps_in(reference_period_s) > n_steps:
        raise ValueError(f"T_R = {reference_period_s / S_PER_H:g} h must be > 0 and fit in the "
                         f"series ({n_steps * steps.step_s / S_PER_H:g} h)")
    ok_start = window_starts(steps, reference_period_s)
    wait = waits_to_next_window(ok_start) * steps.step_s / S_PER_H
    month = steps.months()
    start_month = month[:ok_start.size]
    dt_h = steps.step_s / S_PER_H

    def period(label: int | None, in_month: np.ndarray, starting: np.ndarray) -> PeriodStatistics:
        known = wait[starting][wait[starting] >= 0.0]
        return PeriodStatistics(
            month=label, hours_of_data=float(np.count_nonzero(in_month)) * dt_h,
            window_probability=float(np.mean(ok_start[starting])) if starting.any() else None,
            mean_wait_h=float(np.mean(known)) if known.size else None,
            p90_wait_h=(float(np.quantile(known, P90, method="inverted_cdf")) if known.size
                        else None),
            share_workable=float(np.mean(steps.workable[in_month])) if in_month.any() else None,
            censored_h=float(np.count_nonzero(wait[starting] < 0.0)) * dt_h)

    months = tuple(period(m, month == m, start_month == m) for m in range(1, 13))
    return WindowStatistics(
        reference_period_h=reference_period_s / S_PER_H, months=months,
        whole=period(None, np.ones(n_steps, bool), np.ones(ok_start.size, bool)),
        records=int(series.time_s.size),
        outside_tp_range=int(np.count_nonzero(steps.outside_tp_range)))


@dataclass(frozen=True)
class ForecastDecision:
    """A forecast checked against a limit over [t0, t0 + T_R) from its first time t0.

    Attributes
    ----------
    go : bool
        Every step in the window is workable (which leaves no gap).
    start_s, end_s : float
        t0 and t0 + T_R [s since the epoch].
    first_failure_s : float or None
        Time of the first step that is not workable (a record's, or a gap's step).
    binding_criterion : str
        At the first failure (:data:`GAP`, :data:`OUTSIDE_TP_RANGE` or the limit's criterion);
        for a GO, the criterion at the record nearest its limit (largest H_s / limit).
    time_s, hs_m, tp_s, limit_hs_m : ndarray
        The records inside the window and the limit at each [s, m, s, m] (-inf: outside the
        limit's T_p range).
    """

    go: bool
    start_s: float
    end_s: float
    first_failure_s: float | None
    binding_criterion: str
    time_s: np.ndarray
    hs_m: np.ndarray
    tp_s: np.ndarray
    limit_hs_m: np.ndarray


def check_forecast(series: MetoceanSeries, limit: LimitCurve,
                   reference_period_s: float) -> ForecastDecision:
    """GO when every step of the window of T_R from the forecast's first time is workable.

    Parameters
    ----------
    series : MetoceanSeries
    limit : LimitCurve
        The forecasted limit OP_WF.
    reference_period_s : float
        T_R [s], > 0.

    Raises
    ------
    ValueError
        The forecast ends before t0 + T_R.
    """
    steps = on_steps(series, limit)
    n = steps.steps_in(reference_period_s)
    if not reference_period_s > 0.0 or n > steps.workable.size:
        raise ValueError(f"the forecast covers {steps.workable.size * steps.step_s / S_PER_H:g}"
                         f" h, less than T_R = {reference_period_s / S_PER_H:g} h")
    t0 = steps.start_s
    end = t0 + reference_period_s
    inside = series.time_s < end
    times = series.time_s[inside].astype(float)
    hs, tp = series.hs_m[inside], series.tp_s[inside]
    lim = limit.hs_at(tp)
    failing = np.flatnonzero(~steps.workable[:n])
    if failing.size:
        k = int(failing[0])
        when = t0 + k * steps.step_s
        if not steps.has_record[k]:
            criterion = GAP
        elif steps.outside_tp_range[k]:
            criterion = OUTSIDE_TP_RANGE
        else:
            on_step = np.flatnonzero(np.rint((times - t0) / steps.step_s) == k)
            worst = int(on_step[np.argmax(hs[on_step] - lim[on_step])])
            when, criterion = times[worst], limit.criterion_at(float(tp[worst]))
        return ForecastDecision(False, t0, end, float(when), criterion, times, hs, tp, lim)
    nearest = int(np.argmax(np.divide(hs, lim, out=np.ones_like(hs), where=lim > 0)))
    return ForecastDecision(True, t0, end, None, limit.criterion_at(float(tp[nearest])),
                            times, hs, tp, lim)
