"""Results along the depth: the judgement of a lowering run per window of cable length.

A lowering (``hcctrl lower``) pays the cable out from L0 while the waves act; one number for
the whole run would mix a 50 m cable with a 3000 m one. The run is cut into windows of cable
length, [L0 + k w, L0 + (k + 1) w), and, when the winch stops and holds, one more window for
the hold at the final length. Each window is judged by :func:`sim.judge.judge_window`, the
judge of every run, over its samples after the analysis start (``sim.transient_s``; windows
that end before it, or hold fewer than ``hcctrl.config.MIN_WINDOW_SAMPLES`` samples, are left
out): attenuation of the load motion about its quasi-static path along the payout (the
sinking of the load as the paid-out cable stretches, F_c0 L / EA, is not wave motion; the
judge's trend), force range and snap loads,
stroke and spool, stability and the operability criteria at the window's mean length. Every
event of the run belongs to exactly one window: the first takes those before it (the ramp-in),
each the ones after its predecessor's last sample, the last those to the run's end.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from hcctrl.config import MIN_WINDOW_SAMPLES
from hcctrl.jsonout import json_value
from sim.judge import Judgement, judge_window, judgement_fields
from sim.spectra import analysis_window

if TYPE_CHECKING:
    from sim.result import SimulationResult

PHASE_PAYOUT = "payout"
PHASE_HOLD = "hold"
_IDENTITY = ("phase", "length_start_m", "length_end_m", "time_start_s", "time_end_s")


@dataclass(frozen=True)
class LengthWindow(Judgement):
    """The judged results of one window of cable length; names are the ``--json`` keys.

    The statistics and the judgement are the fields of :class:`sim.judge.Judgement`; the
    window adds where it lies.

    Attributes
    ----------
    phase : str
        ``"payout"`` (the winch running) or ``"hold"`` (at the final length).
    length_start_m, length_end_m : float
        Cable lengths bounding the window [m] (equal for the hold).
    time_start_s, time_end_s : float
        First and last sample time judged [s].
    """

    phase: str
    length_start_m: float
    length_end_m: float
    time_start_s: float
    time_end_s: float

    def to_json_dict(self) -> dict[str, Any]:
        """Plain JSON-ready dict, where the window lies first (events as {time_s, kind, detail},
        non-finite as None)."""
        return {**{name: json_value(getattr(self, name)) for name in _IDENTITY},
                **super().to_json_dict()}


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
        In time order; windows with fewer than ``MIN_WINDOW_SAMPLES`` samples after
        ``result.analysis_start_s`` are left out (their events go to the next window).
    """
    length = result.series["cable_length_m"]
    judged = analysis_window(result)
    final = length[-1]
    held = length == final  # the plant clamps the payout: the hold is bit-exactly at L_end
    hold = held if np.count_nonzero(held) > 1 else np.zeros_like(held)
    start = length[0]
    span = abs(final - start)
    n_windows = int(math.ceil(span / window_m - 1e-9)) if span > 0 else 0
    direction = 1.0 if final >= start else -1.0
    distance = direction * (length - start)
    cuts: list[tuple[np.ndarray, str, float, float]] = []
    for k in range(n_windows):
        low, high = k * window_m, min((k + 1) * window_m, span)
        last = k == n_windows - 1
        inside = (distance >= low) & ((distance <= high) if last else (distance < high))
        cuts.append((inside & judged & ~hold, PHASE_PAYOUT, start + direction * low,
                     start + direction * high))
    cuts.append((hold & judged, PHASE_HOLD, float(final), float(final)))
    cuts = [c for c in cuts if np.count_nonzero(c[0]) >= MIN_WINDOW_SAMPLES]
    out = []
    after = -math.inf
    for i, (samples, phase, length_start, length_end) in enumerate(cuts):
        t = result.time_s[samples]
        until = math.inf if i == len(cuts) - 1 else float(t[-1])
        judgement = judge_window(result, samples, events_after_s=after, events_until_s=until)
        out.append(LengthWindow(**judgement_fields(judgement), phase=phase,
                                length_start_m=float(length_start),
                                length_end_m=float(length_end), time_start_s=float(t[0]),
                                time_end_s=float(t[-1])))
        after = until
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
