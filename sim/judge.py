"""The judge of a run: one function decides whether a window of a run is OK (thesis 6.4-6.9).

:func:`judge_window` judges the output samples of one window of a
:class:`~sim.result.SimulationResult` against the run's ``[criteria]``
(:class:`hcctrl.config.CriteriaConfig`, documented defaults). Every consumer takes its
judgement from it: the run's metrics (:func:`sim.metrics.compute_metrics`, one window: the
analysis window), the lowering's windows of cable length (:func:`sim.windows.length_windows`),
the sweep's cells and the report's verdict, so that "stable" and "operable" mean one thing.

Statistics are taken over the window's samples (after the ramp-in transient); events and snap
loads over everything after the previous window up to the window's last sample, and the last
window of a run takes everything to the run's end (a run that stopped early reports its stop
there):

* attenuation, std form 1 - sigma(z_lo - trend) / sigma(z_tip), and amplitude form
  1 - ptp / ptp. The trend of the load is its quasi-static path along the payout
  (:func:`hcctrl.payout.quasi_static_load_path`: -payout less the growth of the static
  stretch F_c0(L) L / EA, 20 m at 3000 m for the baseline), which is not wave motion; it
  bends where the winch starts and stops, which a straight line cannot follow (2 cm in the
  10 s stop at 0.5 m/s on 3000 m of the steel rope example). In a run that pays out cable
  (its length changes) the load motion less that path is also linearly detrended per
  window: a static-force error dF of the tension feedback (the engagement's estimate, the
  rope weight) moves the load by dF L / EA, slowly as L grows;
* the cable force range, F_c0 at the window's mean length (6.4), the dynamic amplification
  F_max / F_c0, the slack share, the largest snap load after a re-tensioning (within one
  cable-load period 2 pi / omega_c), the piston stroke, the spool use and the share of the
  window with the spool at its limit, the supply pressure range.

Stability (``stable``). A window is judged unstable when any of these holds:

* the run stopped early in it (a ``"non_finite"`` state, or ``"cable_min_length"``: the
  cable hauled in to its minimum length) or the plant reported ``"unstable"`` in it;
* it holds fewer than ``hcctrl.config.MIN_WINDOW_SAMPLES`` output samples (event
  ``"analysis_window"``): its statistics mean nothing, so nothing shows it stable;
* the run's energy audit does not close: the relative error exceeds
  ``criteria.energy_error_limit`` (event ``"energy_audit"``): the time series break energy
  conservation, so none of the results can be trusted;
* the cable went slack in it (the tension-only cable has left its linear operating range,
  fig. 6.15);
* the spool is at its limit in more than ``criteria.spool_saturation_limit`` of its samples:
  the valve no longer follows the loop, and an unstable force loop (a K_I above its upper
  limit, section 6.7) settles into such a saturated limit cycle instead of growing;
* the cable-force oscillation about the tension feedback's set point
  (``cable_force_set_point_N``: the static force along the payout profile plus its drag and
  inertia, so that a winch's start or stop is not an oscillation) grows: sigma over the last
  third of the window exceeds ``criteria.growth_limit`` times that over the first third, or
  ``criteria.mode_growth_limit`` times while the cable-load mode is excited (below) -- a
  resonating mode still building up (fig. 6.15, 6.20), whatever its size. Without an excited
  mode an oscillation that stays below ``criteria.growth_floor_ratio`` of F_c0 is not judged:
  the ratio of two small standard deviations of an irregular sea is noise (a well-compensated
  lowering's 100 s windows show x2-x12 at 0.1 % of F_c0). The plain limit is loose because the
  cable-force variance of an irregular sea fluctuates between thirds of a short window (x1.6
  measured on a stable 500 m run, 120 s window).

Excited cable-load mode (warning event ``"cable_load_mode"``, fig. 6.13 / 6.15): the band
omega_c / r .. omega_c * r around omega_c (6.3) at the window's mean length carries more than
``criteria.mode_share_limit`` of the load-velocity variance and its RMS velocity exceeds
``criteria.mode_velocity_ratio`` times the RMS crane-tip velocity. The warning alone does not
make a window unstable: a lightly damped mode that is present but bounded is what the thesis
shows on a 500 m cable without tension feedback.

Limits hit (``limits_hit``): the kinds of the plant's limit events in the window,
:data:`LIMIT_EVENTS` (slack, end stop, spool saturation, cavitation, relief valve).

Operability (``operable``), the criteria of ``hcctrl sweep``: every criterion has a
utilisation u = value / limit and passes when u <= 1; the limiting criterion is the one with
the largest u (an unstable window is limited by its instability):

=============== ========================================== ===================================
criterion        value                                      limit
=============== ========================================== ===================================
``min_tension``  dynamic force drop F_c0 - min F_c           (1 - min_tension_ratio) F_c0; the
                                                             DNV-RP-H103 (2011) 3.4.2 slack sling
                                                             criterion F_hyd <= 0.9 F_static
``max_tension``  max F_c                                     SWL x DAF (SWL absent = F_c0)
``stroke``       stroke used / stroke (1 on an end-stop hit) 1 - stroke_margin
``spool``        max abs(x_v) / x_v,max                      1 - spool_margin
``load_heave``   4 sigma(z_lo - trend), significant heave    load_heave_limit_m
``stable``       0 when the window is stable, else inf       1
=============== ========================================== ===================================
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import TYPE_CHECKING, Any, Mapping

import numpy as np
from scipy.signal import detrend

from hcctrl.config import CRITERIA, MIN_WINDOW_SAMPLES, CriteriaConfig
from hcctrl.dimensioning import cable_load_frequency, static_cable_force
from hcctrl.dynamic_amplification import dynamic_amplification_factor
from hcctrl.jsonout import json_value
from hcctrl.payout import quasi_static_load_path
from hcctrl.units import PA_PER_BAR
from sim.events import (
    ANALYSIS_WINDOW,
    CABLE_LOAD_MODE,
    CABLE_MIN_LENGTH,
    ENERGY_AUDIT,
    OSCILLATION_GROWTH,
    Event,
)
from sim.spectra import cable_load_band, load_velocity_spectrum

if TYPE_CHECKING:
    from sim.result import SimulationResult

SIGNIFICANT_FACTOR = 4.0  # significant amplitude of a narrow-band response: 4 sigma (H_1/3 = 4 sqrt m0)
NON_FINITE = "non_finite"  # the plant's event: a state became NaN/inf, the run stopped
UNSTABLE = "unstable"  # the plant's event: the cable force beyond its bound
STOP_EVENTS = (NON_FINITE, CABLE_MIN_LENGTH)  # the run stopped early
LIMIT_EVENTS = ("slack", "end_stop", "spool_saturation", "cavitation", "relief_valve")


@dataclass(frozen=True)
class Operability:
    """The operability criteria of one window (module docstring, table).

    Attributes
    ----------
    operable : bool
        Every criterion passes (a NaN utilisation fails).
    limiting : str
        The criterion with the largest utilisation (NaN counts as the largest; ``"stable"``
        for an unstable window).
    utilisation : mapping
        u = value / limit of every criterion, in :data:`CRITERIA` order.
    """

    operable: bool
    limiting: str
    utilisation: Mapping[str, float]

    @property
    def limiting_utilisation(self) -> float:
        """Utilisation of the limiting criterion."""
        return self.utilisation[self.limiting]


def operability(criteria: CriteriaConfig, *, cable_force_min_N: float, cable_force_max_N: float,
                cable_force_static_N: float, stroke_used_fraction: float, end_stop_hit: bool,
                spool_max_fraction: float, load_heave_std_m: float, stable: bool) -> Operability:
    """Judge a window's values against the operability criteria (module docstring, table).

    Parameters
    ----------
    criteria : CriteriaConfig
    cable_force_min_N, cable_force_max_N, cable_force_static_N : float
        Cable force extremes over the window and the static force F_c0 [N].
    stroke_used_fraction : float
        ptp(x_p) / stroke.
    end_stop_hit : bool
    spool_max_fraction : float
        max abs(x_v) / x_v,max.
    load_heave_std_m : float
        sigma(z_lo - trend) [m].
    stable : bool

    Returns
    -------
    Operability
    """
    f0 = cable_force_static_N
    swl = criteria.safe_working_load_N if criteria.safe_working_load_N is not None else f0
    stroke = 1.0 if end_stop_hit else stroke_used_fraction
    u = {
        "min_tension": (f0 - cable_force_min_N) / ((1.0 - criteria.min_tension_ratio) * f0),
        "max_tension": cable_force_max_N / (swl * criteria.dynamic_amplification_factor),
        "stroke": stroke / (1.0 - criteria.stroke_margin),
        "spool": spool_max_fraction / (1.0 - criteria.spool_margin),
        "load_heave": SIGNIFICANT_FACTOR * load_heave_std_m / criteria.load_heave_limit_m,
        "stable": 0.0 if stable else math.inf,
    }
    ranked = {name: (math.inf if math.isnan(v) else v) for name, v in u.items()}
    limiting = ("stable" if not stable
                else max(CRITERIA, key=lambda name: ranked[name]))  # first of equals wins
    return Operability(operable=ranked[limiting] <= 1.0, limiting=limiting, utilisation=u)


@dataclass(frozen=True)
class Judgement:
    """The judged results of one window of a run; field names are ``--json`` keys.

    Attributes
    ----------
    attenuation : float
        1 - sigma(z_lo - trend) / sigma(z_tip) (module docstring).
    attenuation_amplitude : float
        1 - ptp(z_lo - trend) / ptp(z_tip) (the regular-wave form).
    tip_heave_std_m, load_heave_std_m : float
        sigma(z_tip) and sigma(z_lo - trend) [m].
    cable_force_min_N, cable_force_max_N : float
        Extremes of F_c [N].
    cable_force_static_N : float
        F_c0 at the window's mean cable length [N].
    dynamic_amplification_factor : float
        F_c,max / F_c0 (NaN when F_c0 is not positive).
    slack_fraction : float
        Share of samples with F_c <= 0.
    snap_load_max_N : float
        Largest F_c within one cable-load period after a slack -> taut transition [N]; 0 when
        the cable never went slack.
    stroke_used_m : float
        ptp(x_p) [m].
    stroke_used_fraction : float
        stroke_used_m / active.stroke_m.
    piston_mean_m, piston_min_m, piston_max_m : float
        Mean and extremes of x_p relative to mid-stroke [m] (the tension feedback's drift
        shows in the mean).
    end_stop_hit : bool
        An ``"end_stop"`` event in the window.
    spool_max_fraction : float
        max |x_v| / x_v,max.
    spool_saturation_fraction : float
        Share of samples with the spool at its limit.
    piston_speed_max_m_s : float
        max |x_p'| [m/s].
    supply_pressure_min_bar, supply_pressure_max_bar : float
        Extremes of the supply pressure [bar].
    cable_load_frequency_rad_s : float
        omega_c (6.3) at the window's mean cable length [rad/s].
    cable_load_mode_share : float
        Share of the load-velocity variance in the cable-load band.
    cable_load_mode_velocity_ratio : float
        RMS load velocity in that band / RMS tip velocity.
    load_velocity_peak_rad_s : float
        Frequency of the load-velocity spectrum's peak [rad/s].
    cable_force_growth_ratio : float
        sigma(F_c - set point), last third / first third of the window.
    stable : bool
        The stability judgement of the module docstring; ``instability_reasons`` says why not.
    instability_reasons : tuple of str
    limits_hit : tuple of str
        Kinds of the plant's limit events in the window (:data:`LIMIT_EVENTS` order).
    operable : bool
        Every operability criterion passes (module docstring).
    limiting : str
        The criterion with the largest utilisation.
    utilisation : mapping
        u = value / limit per criterion (:data:`CRITERIA`; inf, ``null`` in JSON: unstable).
    events : tuple of Event
        The run's events in the window, followed by the judge's (``"analysis_window"``,
        ``"energy_audit"``, ``"oscillation_growth"``, ``"cable_load_mode"``).
    """

    attenuation: float
    attenuation_amplitude: float
    tip_heave_std_m: float
    load_heave_std_m: float
    cable_force_min_N: float
    cable_force_max_N: float
    cable_force_static_N: float
    dynamic_amplification_factor: float
    slack_fraction: float
    snap_load_max_N: float
    stroke_used_m: float
    stroke_used_fraction: float
    piston_mean_m: float
    piston_min_m: float
    piston_max_m: float
    end_stop_hit: bool
    spool_max_fraction: float
    spool_saturation_fraction: float
    piston_speed_max_m_s: float
    supply_pressure_min_bar: float
    supply_pressure_max_bar: float
    cable_load_frequency_rad_s: float
    cable_load_mode_share: float
    cable_load_mode_velocity_ratio: float
    load_velocity_peak_rad_s: float
    cable_force_growth_ratio: float
    stable: bool
    instability_reasons: tuple[str, ...]
    limits_hit: tuple[str, ...]
    operable: bool
    limiting: str
    utilisation: Mapping[str, float]
    events: tuple[Event, ...]

    @property
    def limiting_utilisation(self) -> float:
        """Utilisation of the limiting criterion."""
        return self.utilisation[self.limiting]

    def has_event(self, kind: str) -> bool:
        """True when an event of this kind is listed."""
        return any(e.kind == kind for e in self.events)

    def to_json_dict(self) -> dict[str, Any]:
        """Plain JSON-ready dict: events as {time_s, kind, detail}, non-finite numbers as None."""
        return {f.name: json_value(getattr(self, f.name)) for f in fields(self)}


def judgement_fields(judgement: Judgement) -> dict[str, Any]:
    """The :class:`Judgement` fields of ``judgement`` by name (to build a subclass from it)."""
    return {f.name: getattr(judgement, f.name) for f in fields(Judgement)}


def judge_window(result: SimulationResult, samples: np.ndarray, *,
                 events_after_s: float = -math.inf,
                 events_until_s: float = math.inf) -> Judgement:
    """Judge one window of a run against its ``[criteria]`` (module docstring).

    Parameters
    ----------
    result : SimulationResult
        The run; ``result.config.criteria`` holds the thresholds.
    samples : ndarray of bool
        The output samples the statistics are taken over (finite, after the transient).
    events_after_s, events_until_s : float
        The events and snap loads that belong to the window: times t with
        ``events_after_s < t <= events_until_s`` [s]; the defaults take the whole run. The
        window that ends the run takes ``events_until_s = inf``: a run that stopped early is
        judged there (its stop can fall after the last output sample).

    Returns
    -------
    Judgement
    """
    cfg = result.config
    criteria = cfg.criteria
    s = result.series
    n = int(np.count_nonzero(samples))
    w = _as_slice(samples, n)
    t = result.time_s[w]
    length = s["cable_length_m"]
    z_tip = s["tip_heave_m"][w]
    # the trend of the load: its quasi-static path along the payout (0 at rest)
    z_lo = s["load_position_m"][w] - quasi_static_load_path(cfg, s["winch_payout_m"][w])
    if z_lo.size > 1 and np.ptp(length) > 0.0:  # the run pays out: slow estimate errors
        z_lo = detrend(z_lo, type="linear")
    f_c = s["cable_force_N"][w]
    oscillation = f_c - s["cable_force_set_point_N"][w]
    x_p = s["piston_position_m"][w]
    spool = np.abs(s["spool_position_m"][w]) / cfg.valve.spool_max_m
    supply = s["supply_pressure_Pa"][w]

    mean_length = float(np.mean(length[w])) if t.size else cfg.cable.length_m
    f_static = float(static_cable_force(cfg, mean_length))
    omega_c = float(cable_load_frequency(cfg, mean_length))
    tip_std, load_std = _std(z_tip), _std(z_lo)
    tip_ptp = _ptp(z_tip)
    share, velocity_ratio, peak = _cable_load_mode(result, w, n, omega_c)
    growth = growth_ratio(oscillation)
    slack = float(np.mean(f_c <= 0.0)) if f_c.size else math.nan
    stroke = _ptp(x_p)
    daf = dynamic_amplification_factor(_max(f_c), f_static)

    # the window's share of the run: (events_after_s, events_until_s]; time_s is increasing
    own = slice(int(np.searchsorted(result.time_s, events_after_s, side="right")),
                int(np.searchsorted(result.time_s, events_until_s, side="right")))
    snap = snap_load_peak(result.time_s[own], s["cable_force_N"][own], 2.0 * math.pi / omega_c)
    run_events = tuple(e for e in result.events if events_after_s < e.time_s <= events_until_s)
    kinds = {e.kind for e in run_events}
    reasons, judged = _trust(result, criteria, run_events, t, n, events_until_s)
    if slack > 0.0:
        reasons.append(f"the cable is slack {100 * slack:.1f} % of the window")
    saturated = float(np.mean(spool >= 1.0)) if spool.size else math.nan
    if saturated > criteria.spool_saturation_limit:
        reasons.append(f"the spool is at its limit {100 * saturated:.1f} % of the window")
    mode_excited = (share > criteria.mode_share_limit
                    and velocity_ratio > criteria.mode_velocity_ratio)
    limit = criteria.mode_growth_limit if mode_excited else criteria.growth_limit
    if _grows(criteria, oscillation, growth, limit, mode_excited, f_static):
        reasons.append(f"the cable-force oscillation grows x{growth:.2f} over the window")
        judged.append(Event(time_s=float(t[-1]), kind=OSCILLATION_GROWTH,
                            detail=f"std(F_c - set point) last third / first third = "
                                   f"{growth:.2f} (limit {limit:g})"))
    if mode_excited:
        judged.append(Event(time_s=float(t[0]), kind=CABLE_LOAD_MODE,
                            detail=f"omega_c = {omega_c:.3f} rad/s carries {100 * share:.0f} % "
                                   f"of the load-velocity variance (RMS {velocity_ratio:.2f} x "
                                   f"tip velocity); spectrum peak at {peak:.3f} rad/s"))

    stable = not reasons
    end_stop = "end_stop" in kinds
    spool_max = _max(spool)
    stroke_fraction = stroke / cfg.active.stroke_m
    op = operability(criteria, cable_force_min_N=_min(f_c), cable_force_max_N=_max(f_c),
                     cable_force_static_N=f_static, stroke_used_fraction=stroke_fraction,
                     end_stop_hit=end_stop, spool_max_fraction=spool_max,
                     load_heave_std_m=load_std, stable=stable)
    return Judgement(
        attenuation=1.0 - load_std / tip_std if tip_std > 0.0 else math.nan,
        attenuation_amplitude=1.0 - _ptp(z_lo) / tip_ptp if tip_ptp > 0.0 else math.nan,
        tip_heave_std_m=tip_std,
        load_heave_std_m=load_std,
        cable_force_min_N=_min(f_c),
        cable_force_max_N=_max(f_c),
        cable_force_static_N=f_static,
        dynamic_amplification_factor=math.nan if daf is None else daf,
        slack_fraction=slack,
        snap_load_max_N=snap,
        stroke_used_m=stroke,
        stroke_used_fraction=stroke_fraction,
        piston_mean_m=float(np.mean(x_p)) if x_p.size else math.nan,
        piston_min_m=_min(x_p),
        piston_max_m=_max(x_p),
        end_stop_hit=end_stop,
        spool_max_fraction=spool_max,
        spool_saturation_fraction=saturated,
        piston_speed_max_m_s=_max(np.abs(s["piston_velocity_m_s"][w])),
        supply_pressure_min_bar=_min(supply) / PA_PER_BAR,
        supply_pressure_max_bar=_max(supply) / PA_PER_BAR,
        cable_load_frequency_rad_s=omega_c,
        cable_load_mode_share=share,
        cable_load_mode_velocity_ratio=velocity_ratio,
        load_velocity_peak_rad_s=peak,
        cable_force_growth_ratio=growth,
        stable=stable,
        instability_reasons=tuple(reasons),
        limits_hit=tuple(kind for kind in LIMIT_EVENTS if kind in kinds),
        operable=op.operable,
        limiting=op.limiting,
        utilisation=op.utilisation,
        events=run_events + tuple(judged),
    )


def _trust(result: SimulationResult, criteria: CriteriaConfig, run_events: tuple[Event, ...],
           t: np.ndarray, n: int, events_until_s: float) -> tuple[list[str], list[Event]]:
    """Reasons (and judged events) not to trust a window: the run stopped early in it, the
    plant reported "unstable" in it, too few samples, the run's energy audit does not close."""
    reasons: list[str] = []
    judged: list[Event] = []
    end = float(result.time_s[-1])
    stops = [e for e in run_events if e.kind in STOP_EVENTS]
    if stops or (events_until_s == math.inf and not result.completed):
        why = ("the cable was hauled in to its minimum length"
               if any(e.kind == CABLE_MIN_LENGTH for e in stops) else "a non-finite state")
        reasons.append(f"the run stopped early at t = {stops[0].time_s if stops else end:g} s "
                       f"({why})")
    if n < MIN_WINDOW_SAMPLES:
        start = float(t[0]) if t.size else result.analysis_start_s
        reasons.append(f"the window from t = {start:g} s holds {n} output samples (at least "
                       f"{MIN_WINDOW_SAMPLES} needed): too few to judge the run")
        judged.append(Event(time_s=float(t[-1]) if t.size else end, kind=ANALYSIS_WINDOW,
                            detail=f"{n} samples after t = {start:g} s (sim.transient_s = "
                                   f"{result.analysis_start_s:g} s); nothing to judge"))
    error = float(result.energy_balance_error)
    if error > criteria.energy_error_limit:  # NaN (a run stopped early) is judged by its stop
        reasons.append(f"the energy audit does not close ({100 * error:.1f} % error, limit "
                       f"{100 * criteria.energy_error_limit:g} %): the results are not "
                       "trustworthy")
        judged.append(Event(time_s=end, kind=ENERGY_AUDIT,
                            detail=f"energy balance off by {100 * error:.1f} % of the energy "
                                   "flows (a model or step-size problem)"))
    unstable = [e for e in run_events if e.kind == UNSTABLE]
    if unstable:
        reasons.append(f'the plant reported "{UNSTABLE}" at {unstable[0].time_s:.1f} s')
    return reasons, judged


def _grows(criteria: CriteriaConfig, oscillation: np.ndarray, growth: float, limit: float,
           mode_excited: bool, f_static: float) -> bool:
    """The cable-force oscillation grows beyond ``limit`` (module docstring): a resonance
    building up counts at any size, otherwise a small oscillation's ratio is noise."""
    third = oscillation.size // 3
    last_std = float(np.std(oscillation[-third:])) if third > 1 else 0.0
    return growth > limit and (mode_excited or last_std > criteria.growth_floor_ratio * f_static)


def _as_slice(samples: np.ndarray, n: int) -> slice | np.ndarray:
    """The samples as a slice when they are consecutive (a view: no copies per channel)."""
    index = np.flatnonzero(samples)
    if n and index[-1] - index[0] + 1 == n:
        return slice(int(index[0]), int(index[-1]) + 1)
    return samples


def _cable_load_mode(result: SimulationResult, samples: slice | np.ndarray, n: int,
                     omega_c: float) -> tuple[float, float, float]:
    """(share of load-velocity variance in the cable-load band, band RMS / tip RMS velocity,
    spectral peak frequency); NaN when the window is too short for a spectrum."""
    if n < MIN_WINDOW_SAMPLES:
        return math.nan, math.nan, math.nan
    spectrum = load_velocity_spectrum(result, samples)
    total = spectrum.variance
    band = spectrum.band_variance(*cable_load_band(omega_c))
    tip_velocity_std = _std(result.series["tip_velocity_m_s"][samples])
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
