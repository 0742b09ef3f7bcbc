"""Verification metrics of one nonlinear run (DESIGN.md "Attenuation"; thesis 6.4-6.9).

Performance statistics are taken over the analysis window [``analysis_start_s``, end] (after
the ramp-in transient); events, end-stop hits and snap loads over the whole run.

Stability judgement (``stable``). A run is judged unstable when any of these holds:

* it stopped early (``completed = False``: a non-finite state, or the cable hauled in to its
  minimum length) or the plant reported an ``"unstable"`` or ``"non_finite"`` event;
* its energy audit does not close: the relative error exceeds :data:`ENERGY_ERROR_LIMIT`
  (event ``"energy_audit"``) — the time series break energy conservation, so none of the
  results can be trusted;
* its analysis window holds fewer than ``hcctrl.config.MIN_WINDOW_SAMPLES`` output samples
  (event ``"analysis_window"``): its statistics mean nothing (an empty window gives NaN,
  ``null`` in JSON), so nothing shows the run stable;
* the cable went slack inside the analysis window (slack / snap loads: the tension-only cable
  has left its linear operating range, fig. 6.15);
* the cable-force oscillation grows: the standard deviation of F_c - F_c0 over the last third of
  the analysis window exceeds :data:`GROWTH_LIMIT` times that over the first third, or
  :data:`MODE_GROWTH_LIMIT` times while the cable-load mode is excited (below) — a resonating
  mode that is still building up (fig. 6.15, 6.20). The plain limit is loose because the
  cable-force variance of an irregular sea fluctuates between thirds of a short window
  (x1.6 measured on a stable 500 m run, 120 s window).

Excited cable-load mode (warning event ``"cable_load_mode"``, fig. 6.13 / 6.15): the band
omega_c / r .. omega_c * r around omega_c = sqrt(K_c / M) carries more than
:data:`MODE_SHARE_LIMIT` of the load-velocity variance and its RMS velocity exceeds
:data:`MODE_VELOCITY_RATIO` times the RMS crane-tip velocity. The warning alone does not make a
run unstable: a lightly damped mode that is present but bounded is what the thesis shows on a
500 m cable without tension feedback.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Mapping

import numpy as np

from hcctrl.config import MIN_WINDOW_SAMPLES
from hcctrl.dimensioning import cable_load_frequency
from hcctrl.jsonout import json_value
from hcctrl.units import PA_PER_BAR
from sim.events import (
    ANALYSIS_WINDOW,
    CABLE_LOAD_MODE,
    CABLE_MIN_LENGTH,
    ENERGY_AUDIT,
    OSCILLATION_GROWTH,
    Event,
)
from sim.spectra import analysis_window, cable_load_band, load_velocity_spectrum

if TYPE_CHECKING:
    from sim.result import SimulationResult

GROWTH_LIMIT = 2.0  # cable-force std, last third over first third of the window
MODE_GROWTH_LIMIT = 1.25  # the same, while the cable-load mode is excited
MODE_SHARE_LIMIT = 0.5  # share of the load-velocity variance in the cable-load band
MODE_VELOCITY_RATIO = 0.05  # band RMS load velocity / RMS tip velocity
# Energy-audit closure error above which a run is not trusted; a sound run closes to ~1e-6 or
# better (2e-11 on the baseline), so a few per cent is a broken balance, not round-off.
ENERGY_ERROR_LIMIT = 0.03


@dataclass(frozen=True)
class Metrics:
    """The judged results of one run; field names are the ``hcctrl simulate --json`` keys.

    Attributes
    ----------
    attenuation : float
        1 - sigma(z_lo - trend) / sigma(z_tip) over the window; the trend is -winch payout.
    attenuation_amplitude : float
        1 - ptp(z_lo - trend) / ptp(z_tip) over the window (the regular-wave form).
    tip_heave_std_m, load_heave_std_m : float
        sigma(z_tip) and sigma(z_lo - trend) [m].
    cable_force_min_N, cable_force_max_N : float
        Extremes of F_c in the window [N].
    cable_force_static_N : float
        F_c0, the static cable force [N].
    slack_fraction : float
        Share of window samples with F_c <= 0.
    snap_load_max_N : float
        Largest F_c reached after a slack interval, within one cable-load period of
        re-tensioning, anywhere in the run [N]; 0 when the cable never went slack.
    stroke_used_m : float
        ptp(x_p) in the window [m].
    stroke_used_fraction : float
        stroke_used_m / active.stroke_m.
    piston_mean_m, piston_min_m, piston_max_m : float
        Mean and extremes of x_p in the window, relative to mid-stroke [m] (the drift of the
        tension feedback shows in the mean).
    end_stop_hit : bool
        An ``"end_stop"`` event occurred.
    spool_max_fraction : float
        max |x_v| / x_v,max in the window.
    piston_speed_max_m_s : float
        max |x_p'| in the window [m/s].
    supply_pressure_min_bar, supply_pressure_max_bar : float
        Extremes of the supply pressure in the window [bar].
    energy_balance_error : float
        Relative closure error of the energy audit.
    stable : bool
        The judgement of the module docstring; ``instability_reasons`` says why not.
    instability_reasons : tuple of str
    events : tuple of Event
        The plant's events followed by the metric warnings (``"cable_load_mode"``,
        ``"oscillation_growth"``).
    cable_load_frequency_rad_s : float
        omega_c for the mean cable length in the window [rad/s].
    cable_load_mode_share : float
        Share of the load-velocity variance in the cable-load band.
    cable_load_mode_velocity_ratio : float
        RMS load velocity in that band / RMS tip velocity.
    load_velocity_peak_rad_s : float
        Frequency of the load-velocity spectrum's peak [rad/s].
    cable_force_growth_ratio : float
        sigma(F_c) last third / first third of the window.
    analysis_start_s, duration_s : float
        Window start and simulated time [s].
    completed : bool
        False when the run stopped early (non-finite state, or cable at its minimum length).
    steps : int
    wall_time_s : float
    energy_J : mapping
        The energy audit [J].
    """

    attenuation: float
    attenuation_amplitude: float
    tip_heave_std_m: float
    load_heave_std_m: float
    cable_force_min_N: float
    cable_force_max_N: float
    cable_force_static_N: float
    slack_fraction: float
    snap_load_max_N: float
    stroke_used_m: float
    stroke_used_fraction: float
    piston_mean_m: float
    piston_min_m: float
    piston_max_m: float
    end_stop_hit: bool
    spool_max_fraction: float
    piston_speed_max_m_s: float
    supply_pressure_min_bar: float
    supply_pressure_max_bar: float
    energy_balance_error: float
    stable: bool
    instability_reasons: tuple[str, ...]
    events: tuple[Event, ...]
    cable_load_frequency_rad_s: float
    cable_load_mode_share: float
    cable_load_mode_velocity_ratio: float
    load_velocity_peak_rad_s: float
    cable_force_growth_ratio: float
    analysis_start_s: float
    duration_s: float
    completed: bool
    steps: int
    wall_time_s: float
    energy_J: Mapping[str, float] = field(default_factory=dict)

    def has_event(self, kind: str) -> bool:
        """True when an event of this kind is listed."""
        return any(e.kind == kind for e in self.events)

    def to_json_dict(self) -> dict[str, Any]:
        """Plain JSON-ready dict: events as {time_s, kind, detail}, non-finite numbers as None."""
        return {name: json_value(getattr(self, name)) for name in self.__dataclass_fields__}


def compute_metrics(result: SimulationResult) -> Metrics:
    """Judge one run: attenuation, force range, usage of stroke/valve/supply, stability.

    Parameters
    ----------
    result : SimulationResult

    Returns
    -------
    Metrics
        See the module docstring for the window and the stability criterion.
    """
    cfg = result.config
    s = result.series
    w = analysis_window(result)
    t = result.time_s[w]
    trend = -s["winch_payout_m"][w]
    z_tip = s["tip_heave_m"][w]
    z_lo = s["load_position_m"][w] - trend
    f_c = s["cable_force_N"][w]
    f_c0 = result.static_cable_force_N
    x_p = s["piston_position_m"][w]

    tip_std, load_std = _std(z_tip), _std(z_lo)
    attenuation = 1.0 - load_std / tip_std if tip_std > 0 else math.nan
    tip_ptp = _ptp(z_tip)
    attenuation_amplitude = 1.0 - _ptp(z_lo) / tip_ptp if tip_ptp > 0 else math.nan

    omega_c = cable_load_frequency(cfg, float(np.mean(s["cable_length_m"][w])) if w.any()
                                   else cfg.cable.length_m)
    share, velocity_ratio, peak = _cable_load_mode(result, omega_c, w)
    growth = growth_ratio(f_c - f_c0)
    slack_fraction = float(np.mean(f_c <= 0.0)) if f_c.size else math.nan

    events = list(result.events)
    reasons: list[str] = []
    t_end = float(t[-1]) if t.size else result.analysis_start_s
    if not result.completed:
        why = ("the cable was hauled in to its minimum length" if any(
            e.kind == CABLE_MIN_LENGTH for e in result.events) else "a non-finite state")
        reasons.append(f"the run stopped early at t = {float(result.time_s[-1]):g} s ({why})")
    samples = int(np.count_nonzero(w))
    if samples < MIN_WINDOW_SAMPLES:
        reasons.append(f"the analysis window from t = {result.analysis_start_s:g} s holds "
                       f"{samples} output samples (at least {MIN_WINDOW_SAMPLES} needed): "
                       "too few to judge the run")
        events.append(Event(time_s=float(result.time_s[-1]), kind=ANALYSIS_WINDOW,
                            detail=f"{samples} samples after sim.transient_s = "
                                   f"{result.analysis_start_s:g} s; nothing to judge"))
    error = float(result.energy_balance_error)
    if error > ENERGY_ERROR_LIMIT:  # NaN (a run stopped early) is judged by its own reason
        reasons.append(f"the energy audit does not close ({100 * error:.1f} % error, limit "
                       f"{100 * ENERGY_ERROR_LIMIT:g} %): the results are not trustworthy")
        events.append(Event(time_s=float(result.time_s[-1]), kind=ENERGY_AUDIT,
                            detail=f"energy balance off by {100 * error:.1f} % of the energy "
                                   "flows (a model or step-size problem)"))
    if any(e.kind == "unstable" for e in result.events):
        reasons.append('the plant reported "unstable"')
    if slack_fraction > 0.0:
        reasons.append(f"the cable is slack {100 * slack_fraction:.1f} % of the analysis window")
    mode_excited = share > MODE_SHARE_LIMIT and velocity_ratio > MODE_VELOCITY_RATIO
    growth_limit = MODE_GROWTH_LIMIT if mode_excited else GROWTH_LIMIT
    if growth > growth_limit:
        reasons.append(f"the cable-force oscillation grows x{growth:.2f} over the window")
        events.append(Event(time_s=t_end, kind=OSCILLATION_GROWTH,
                            detail=f"std(F_c) last third / first third = {growth:.2f} "
                                   f"(limit {growth_limit:g})"))
    if mode_excited:
        events.append(Event(time_s=result.analysis_start_s, kind=CABLE_LOAD_MODE,
                            detail=f"omega_c = {omega_c:.3f} rad/s carries {100 * share:.0f} % "
                                   f"of the load-velocity variance (RMS {velocity_ratio:.2f} x "
                                   f"tip velocity); spectrum peak at {peak:.3f} rad/s"))

    spool = s["spool_position_m"][w]
    supply = s["supply_pressure_Pa"][w]
    stroke = _ptp(x_p)
    return Metrics(
        attenuation=attenuation,
        attenuation_amplitude=attenuation_amplitude,
        tip_heave_std_m=tip_std,
        load_heave_std_m=load_std,
        cable_force_min_N=_min(f_c),
        cable_force_max_N=_max(f_c),
        cable_force_static_N=f_c0,
        slack_fraction=slack_fraction,
        snap_load_max_N=_snap_load_max(result, omega_c),
        stroke_used_m=stroke,
        stroke_used_fraction=stroke / cfg.active.stroke_m,
        piston_mean_m=float(np.mean(x_p)) if x_p.size else math.nan,
        piston_min_m=_min(x_p),
        piston_max_m=_max(x_p),
        end_stop_hit=any(e.kind == "end_stop" for e in result.events),
        spool_max_fraction=_max(np.abs(spool)) / cfg.valve.spool_max_m,
        piston_speed_max_m_s=_max(np.abs(s["piston_velocity_m_s"][w])),
        supply_pressure_min_bar=_min(supply) / PA_PER_BAR,
        supply_pressure_max_bar=_max(supply) / PA_PER_BAR,
        energy_balance_error=float(result.energy_balance_error),
        stable=not reasons,
        instability_reasons=tuple(reasons),
        events=tuple(events),
        cable_load_frequency_rad_s=omega_c,
        cable_load_mode_share=share,
        cable_load_mode_velocity_ratio=velocity_ratio,
        load_velocity_peak_rad_s=peak,
        cable_force_growth_ratio=growth,
        analysis_start_s=float(result.analysis_start_s),
        duration_s=float(result.time_s[-1]),
        completed=bool(result.completed),
        steps=int(result.steps),
        wall_time_s=float(result.wall_time_s),
        energy_J=dict(result.energy),
    )


def _cable_load_mode(result: SimulationResult, omega_c: float,
                     window: np.ndarray) -> tuple[float, float, float]:
    """(share of load-velocity variance in the cable-load band, band RMS / tip RMS velocity,
    spectral peak frequency); NaN when the window is too short for a spectrum."""
    if window.sum() < 4:
        return math.nan, math.nan, math.nan
    spectrum = load_velocity_spectrum(result)
    total = spectrum.variance
    band = spectrum.band_variance(*cable_load_band(omega_c))
    tip_velocity_std = _std(result.series["tip_velocity_m_s"][window])
    share = band / total if total > 0 else 0.0
    ratio = math.sqrt(band) / tip_velocity_std if tip_velocity_std > 0 else 0.0
    return share, ratio, spectrum.peak_frequency()


def growth_ratio(x: np.ndarray) -> float:
    """std of the last third of x over std of its first third (NaN if undefined)."""
    n = x.size // 3
    if n < 2:
        return math.nan
    first = float(np.std(x[:n]))
    last = float(np.std(x[-n:]))
    if first == 0.0:
        return math.inf if last > 0.0 else 1.0
    return last / first


def _snap_load_max(result: SimulationResult, omega_c: float) -> float:
    """Largest F_c within one cable-load period after each slack -> taut transition [N]."""
    return snap_load_peak(result.time_s, result.series["cable_force_N"],
                          2.0 * math.pi / omega_c)


def snap_load_peak(t: np.ndarray, f: np.ndarray, horizon_s: float) -> float:
    """Largest cable force within ``horizon_s`` after each slack -> taut transition of ``f``
    sampled at times ``t`` [N]; 0 when the cable never went slack."""
    finite = np.isfinite(f)
    slack = (f <= 0.0) & finite
    retension = np.flatnonzero(slack[:-1] & ~slack[1:] & finite[1:]) + 1
    if retension.size == 0:
        return 0.0
    peak = 0.0
    for i in retension:
        j = np.searchsorted(t, t[i] + horizon_s, side="right")
        segment = f[i:j]
        peak = max(peak, float(np.max(segment[np.isfinite(segment)])))
    return peak


def _std(x: np.ndarray) -> float:
    return float(np.std(x)) if x.size else math.nan


def _ptp(x: np.ndarray) -> float:
    return float(np.ptp(x)) if x.size else math.nan


def _min(x: np.ndarray) -> float:
    return float(np.min(x)) if x.size else math.nan


def _max(x: np.ndarray) -> float:
    return float(np.max(x)) if x.size else math.nan
