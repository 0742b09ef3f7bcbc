"""The engagement of the tension feedback: when it happens and the slow transient it leaves.

With ``controller.static_force_estimate = "measured"`` a run with tension feedback runs it from
t = 0 on a running mean of the measured cable force less the payout part of its set point (so
that the mean, taken during a payout, is the static force of t = 0); after
``controller.engagement_average_s`` = T it engages with F^_c0 = that mean, bumpless
(:mod:`sim.components.controller`). :func:`engagement_time` puts t_e on the output
grid (and so on an integration step of either path: the fixed step divides the output
interval); with ``"load-mass"`` the tension feedback is engaged from t = 0 with the believed
static force (t_e = 0). The analysis window of such a run starts ``sim.transient_s`` after t_e.

:func:`engagement_transient` measures the slow transient after engagement that the linear
drift criterion bounds (:mod:`analysis.tension_search`, constraints "piston drift" and "load
drift"): the moving average over T of the piston position, and of the load position relative
to its quasi-static path along the payout, centred at every output sample from t_e on whose
window lies inside the run; its largest distance from the value before engagement (the mean
over the engagement phase [t_e - T, t_e); with t_e = 0 the static equilibrium at t = 0). The
quasi-static path of the load is -payout less the growth of the static stretch
F_c0(L) L / EA of (6.2) as the cable is paid out. The average over T = 60 s takes the wave band
(periods of 5-15 s) out to a few per cent of its amplitude.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from hcctrl.config import Config
from hcctrl.dimensioning import static_cable_force
from hcctrl.payout import quasi_static_load_path

if TYPE_CHECKING:
    from sim.result import SimulationResult


def has_engagement_phase(config: Config, tension_feedback: bool) -> bool:
    """A run with tension feedback and the measured static-force estimate."""
    return tension_feedback and config.controller.static_force_estimate == "measured"


def engagement_time(config: Config, tension_feedback: bool) -> float:
    """t_e [s]: ``controller.engagement_average_s`` on the output grid (at least one output
    interval) for a run with an engagement phase, else 0 (engaged from t = 0)."""
    if not has_engagement_phase(config, tension_feedback):
        return 0.0
    rate = config.sim.output_rate_hz
    return max(round(config.controller.engagement_average_s * rate), 1) / rate


@dataclass(frozen=True)
class EngagementTransient:
    """The slow transient after the tension feedback engages (module docstring).

    Attributes
    ----------
    engagement_time_s : float
        t_e [s] (0: engaged from t = 0).
    force_estimate_N : float
        F^_c0 the tension feedback engaged with [N] (the static force of t = 0 it believes).
    force_error_N : float
        F^_c0 less the true static cable force at t = 0 (6.4) [N].
    piston_peak_m : float
        Largest slow excursion of the piston from its value before engagement [m].
    load_drift_m : float
        Largest slow excursion of the load from its quasi-static path [m].
    """

    engagement_time_s: float
    force_estimate_N: float
    force_error_N: float
    piston_peak_m: float
    load_drift_m: float


def _moving_average(x: np.ndarray, n: int) -> np.ndarray:
    """Means of the n consecutive samples starting at each index (len(x) - n + 1 values)."""
    c = np.concatenate(([0.0], np.cumsum(x)))
    return (c[n:] - c[:-n]) / n


def engagement_transient(result: SimulationResult) -> EngagementTransient | None:
    """The engagement transient of a run with tension feedback (module docstring); None for a
    run without (nothing engages). NaN peaks when the run holds no averaging window after
    t_e."""
    if not result.tension_feedback:
        return None
    config = result.config
    t = result.time_s
    rate = config.sim.output_rate_hz
    t_e = result.engagement_time_s
    n = max(int(round(config.controller.engagement_average_s * rate)), 1)
    i_e = int(np.searchsorted(t, t_e - 0.25 / rate))  # the sample at t_e
    if i_e >= t.size:
        return EngagementTransient(t_e, math.nan, math.nan, math.nan, math.nan)
    estimate = float(result.series["static_force_estimate_N"][i_e])
    error = estimate - static_cable_force(config)
    piston = result.series["piston_position_m"]
    load = result.series["load_position_m"] - quasi_static_load_path(
        config, result.series["winch_payout_m"])
    peaks = []
    for x in (piston, load):
        before = float(np.mean(x[max(i_e - n, 0):i_e])) if i_e > 0 else float(x[0])
        averages = _moving_average(x, n)
        centred = np.arange(averages.size) + n // 2  # sample index of each window's centre
        after = averages[centred >= i_e]
        peaks.append(float(np.max(np.abs(after - before))) if after.size else math.nan)
    return EngagementTransient(t_e, estimate, error, peaks[0], peaks[1])
