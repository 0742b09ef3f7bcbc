"""Results along the depth: the metrics of a lowering run per window of cable length.

A lowering (``hcctrl lower``) pays the cable out from L0 while the waves act; one number for
the whole run would mix a 50 m cable with a 3000 m one. The run is cut into windows of cable
length, [L0 + k w, L0 + (k + 1) w), and, when the winch stops and holds, one more window for
the hold at the final length. Each window is judged like a short constant-length run
(:mod:`sim.metrics`), over its samples after the analysis start (``sim.transient_s``; windows
that end before it are left out):

* attenuation, std form: 1 - sigma(z_lo + payout, linearly detrended) / sigma(z_tip). The
  detrend takes out the quasi-static sinking of the load as the cable paid out stretches more,
  F_c0 L / EA (20 m at 3000 m for the baseline), which is not wave motion;
* the cable force range, the slack share, the largest snap load after a re-tensioning (within
  one cable-load period 2 pi / omega_c(L)), the piston stroke used, the spool use;
* ``stable``: no ``"unstable"`` or ``"non_finite"`` event in the window, no slack, a spool
  at its limit in at most :data:`SPOOL_SATURATION_LIMIT` of the samples (beyond it the valve
  no longer follows the loop: the unstable force loop of a too-high K_I settles into a
  saturated limit cycle instead of growing), and a cable-force oscillation about its set point
  (the tension feedback's, ``cable_force_set_point_N``: the static force plus the drag and
  inertia of the payout profile, so that the winch's stop is not an oscillation) that does
  not grow by more than :data:`sim.metrics.GROWTH_LIMIT` from the first to the last
  third of the window, unless it stays below :data:`GROWTH_FLOOR_RATIO` of F_c0 (the ratio of
  two small standard deviations of an irregular sea is noise on windows of 100 s).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import TYPE_CHECKING, Any

import numpy as np
from scipy.signal import detrend

from hcctrl.dimensioning import cable_load_frequency, static_cable_force
from hcctrl.dynamic_amplification import dynamic_amplification_factor
from hcctrl.jsonout import json_value
from sim.events import Event
from sim.metrics import GROWTH_LIMIT, growth_ratio, snap_load_peak

if TYPE_CHECKING:
    from sim.result import SimulationResult

PHASE_PAYOUT = "payout"
PHASE_HOLD = "hold"
_FAILING_EVENTS = ("unstable", "non_finite")
SPOOL_SATURATION_LIMIT = 0.01  # share of window samples with the spool at its limit
GROWTH_FLOOR_RATIO = 0.01  # sigma(F_c - F_c0) below this share of F_c0 is not judged


@dataclass(frozen=True)
class LengthWindow:
    """The judged results of one window of cable length; names are the ``--json`` keys.

    Attributes
    ----------
    phase : str
        ``"payout"`` (the winch running) or ``"hold"`` (at the final length).
    length_start_m, length_end_m : float
        Cable lengths bounding the window [m] (equal for the hold).
    time_start_s, time_end_s : float
        First and last sample time judged [s].
    attenuation : float
        1 - sigma(detrended z_lo + payout) / sigma(z_tip) (module docstring).
    tip_heave_std_m, load_heave_std_m : float
        The two sigmas [m].
    cable_force_min_N, cable_force_max_N : float
        Extremes of F_c [N].
    cable_force_static_N : float
        F_c0 at the window's mean length [N].
    dynamic_amplification_factor : float
        F_c,max / F_c0 (:func:`hcctrl.dynamic_amplification.dynamic_amplification_factor`;
        NaN when F_c0 is not positive).
    slack_fraction : float
        Share of samples with F_c <= 0.
    snap_load_max_N : float
        Largest F_c within one cable-load period after a re-tensioning [N] (0: never slack).
    stroke_used_m : float
        ptp(x_p) [m].
    piston_min_m, piston_max_m : float
        Extremes of x_p [m].
    spool_max_fraction : float
        max |x_v| / x_v,max.
    spool_saturation_fraction : float
        Share of samples with the spool at its limit.
    cable_force_growth_ratio : float
        sigma(F_c - set point) last third / first third.
    cable_load_frequency_rad_s : float
        omega_c (6.3) at the window's mean length [rad/s].
    stable : bool
        The judgement of the module docstring; ``instability_reasons`` says why not.
    instability_reasons : tuple of str
    events : tuple of Event
        The run's events inside the window.
    """

    phase: str
    length_start_m: float
    length_end_m: float
    time_start_s: float
    time_end_s: float
    attenuation: float
    tip_heave_std_m: float
    load_heave_std_m: float
    cable_force_min_N: float
    cable_force_max_N: float
    cable_force_static_N: float
    dynamic_amplification_factor: float
    slack_fraction: float
    snap_load_max_N: float
    stroke_used_m: float
    piston_min_m: float
    piston_max_m: float
    spool_max_fraction: float
    spool_saturation_fraction: float
    cable_force_growth_ratio: float
    cable_load_frequency_rad_s: float
    stable: bool
    instability_reasons: tuple[str, ...]
    events: tuple[Event, ...]

    def to_json_dict(self) -> dict[str, Any]:
        """Plain JSON-ready dict (events as {time_s, kind, detail}, non-finite as None)."""
        return {f.name: json_value(getattr(self, f.name)) for f in fields(self)}


def length_windows(result: SimulationResult, window_m: float) -> tuple[LengthWindow, ...]:
    """Cut a run into windows of cable length (and its hold) and judge each.

    Parameters
    ----------
    result : SimulationResult
        A run whose cable length changes monotonically (a winch paying out, possibly stopping).
    window_m : float
        Window width in cable length [m].

    Returns
    -------
    tuple of LengthWindow
        In time order; windows without samples after ``result.analysis_start_s`` are left out.
    """
    length = result.series["cable_length_m"]
    t = result.time_s
    judged = t >= result.analysis_start_s
    final = length[-1]
    held = length == final  # the plant clamps the payout: the hold is bit-exactly at L_end
    hold = held if np.count_nonzero(held) > 1 else np.zeros_like(held)
    start = length[0]
    span = abs(final - start)
    n_windows = int(math.ceil(span / window_m - 1e-9)) if span > 0 else 0
    direction = 1.0 if final >= start else -1.0
    distance = direction * (length - start)
    out = []
    for k in range(n_windows):
        low, high = k * window_m, min((k + 1) * window_m, span)
        last = k == n_windows - 1
        inside = (distance >= low) & ((distance <= high) if last else (distance < high))
        inside &= judged & ~hold
        if np.count_nonzero(inside) > 1:
            out.append(_judge(result, inside, PHASE_PAYOUT, start + direction * low,
                              start + direction * high))
    if np.count_nonzero(hold & judged) > 1:
        out.append(_judge(result, hold & judged, PHASE_HOLD, float(final), float(final)))
    return tuple(out)


def time_at_length(result: SimulationResult, length_m: float) -> float:
    """First time the cable length reaches ``length_m`` [s], interpolated between samples;
    NaN when the run never does (the length must change monotonically)."""
    length = result.series["cable_length_m"]
    direction = 1.0 if length[-1] >= length[0] else -1.0
    distance = direction * (length - length[0])
    target = direction * (length_m - length[0])
    i = int(np.searchsorted(distance, target, side="left"))
    if i == distance.size or target < 0.0:
        return math.nan
    if i == 0:
        return float(result.time_s[0])
    t0, t1 = result.time_s[i - 1], result.time_s[i]
    d0, d1 = distance[i - 1], distance[i]
    return float(t0 + (t1 - t0) * (target - d0) / (d1 - d0))


def _judge(result: SimulationResult, inside: np.ndarray, phase: str, length_start: float,
           length_end: float) -> LengthWindow:
    cfg = result.config
    s = result.series
    t = result.time_s[inside]
    length = s["cable_length_m"][inside]
    mean_length = float(np.mean(length))
    z_tip = s["tip_heave_m"][inside]
    z_lo = detrend(s["load_position_m"][inside] + s["winch_payout_m"][inside], type="linear")
    f_c = s["cable_force_N"][inside]
    f_set = s["cable_force_set_point_N"][inside]
    x_p = s["piston_position_m"][inside]
    spool = np.abs(s["spool_position_m"][inside]) / cfg.valve.spool_max_m
    omega_c = float(cable_load_frequency(cfg, mean_length))
    tip_std, load_std = float(np.std(z_tip)), float(np.std(z_lo))
    slack = float(np.mean(f_c <= 0.0))
    growth = growth_ratio(f_c - f_set)
    t0, t1 = float(t[0]), float(t[-1])
    events = tuple(e for e in result.events if t0 <= e.time_s <= t1)
    reasons = [f'the plant reported "{e.kind}" at {e.time_s:.1f} s' for e in events
               if e.kind in _FAILING_EVENTS][:1]
    if slack > 0.0:
        reasons.append(f"the cable is slack {100 * slack:.1f} % of the window")
    saturated = float(np.mean(spool >= 1.0))
    if saturated > SPOOL_SATURATION_LIMIT:
        reasons.append(f"the spool is at its limit {100 * saturated:.1f} % of the window")
    f_static = float(static_cable_force(cfg, mean_length))
    daf = dynamic_amplification_factor(float(np.max(f_c)), f_static)
    n_third = f_c.size // 3
    last_std = float(np.std((f_c - f_set)[-n_third:])) if n_third > 1 else 0.0
    if growth > GROWTH_LIMIT and last_std > GROWTH_FLOOR_RATIO * float(np.mean(f_set)):
        reasons.append(f"the cable-force oscillation grows x{growth:.2f} over the window")
    return LengthWindow(
        phase=phase, length_start_m=float(length_start), length_end_m=float(length_end),
        time_start_s=t0, time_end_s=t1,
        attenuation=1.0 - load_std / tip_std if tip_std > 0.0 else math.nan,
        tip_heave_std_m=tip_std, load_heave_std_m=load_std,
        cable_force_min_N=float(np.min(f_c)), cable_force_max_N=float(np.max(f_c)),
        cable_force_static_N=f_static,
        dynamic_amplification_factor=math.nan if daf is None else daf,
        slack_fraction=slack,
        snap_load_max_N=snap_load_peak(t, f_c, 2.0 * math.pi / omega_c),
        stroke_used_m=float(np.ptp(x_p)), piston_min_m=float(np.min(x_p)),
        piston_max_m=float(np.max(x_p)), spool_max_fraction=float(np.max(spool)),
        spool_saturation_fraction=saturated,
        cable_force_growth_ratio=growth, cable_load_frequency_rad_s=omega_c,
        stable=not reasons, instability_reasons=tuple(reasons), events=events)
