"""Verification metrics of one nonlinear run (thesis 6.4-6.9): the attenuation
1 - std(z_lo - trend)/std(z_tip), the load's motion about its expected position -payout.

The run is judged as one window by :func:`sim.judge.judge_window`: statistics over the analysis
window [``analysis_start_s``, end] (after the ramp-in transient), events, end-stop hits and
snap loads over the whole run, stability and operability against the run's ``[criteria]``
(the rules are in :mod:`sim.judge`). :class:`Metrics` adds what belongs to the run as a whole:
its energy audit, duration, completion and cost.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Mapping

from sim.judge import Judgement, judge_window, judgement_fields
from sim.spectra import analysis_window

if TYPE_CHECKING:
    from sim.result import SimulationResult


@dataclass(frozen=True)
class Metrics(Judgement):
    """The judged results of one run; field names are the ``hcctrl simulate --json`` keys.

    The statistics and the judgement of the analysis window are the fields of
    :class:`sim.judge.Judgement`; the run adds these.

    Attributes
    ----------
    energy_balance_error : float
        Relative closure error of the energy audit.
    analysis_start_s, duration_s : float
        Window start and simulated time [s].
    completed : bool
        False when the run stopped early (non-finite state, or cable at its minimum length).
    steps : int
    wall_time_s : float
    energy_J : mapping
        The energy audit [J].
    """

    energy_balance_error: float
    analysis_start_s: float
    duration_s: float
    completed: bool
    steps: int
    wall_time_s: float
    energy_J: Mapping[str, float] = field(default_factory=dict)


def compute_metrics(result: SimulationResult) -> Metrics:
    """Judge one run: attenuation, force range, usage of stroke/valve/supply, stability,
    operability.

    Parameters
    ----------
    result : SimulationResult

    Returns
    -------
    Metrics
        The analysis window judged by :func:`sim.judge.judge_window`, and the run's audit.
    """
    judgement = judge_window(result, analysis_window(result))
    return Metrics(**judgement_fields(judgement),
                   energy_balance_error=float(result.energy_balance_error),
                   analysis_start_s=float(result.analysis_start_s),
                   duration_s=float(result.time_s[-1]),
                   completed=bool(result.completed),
                   steps=int(result.steps),
                   wall_time_s=float(result.wall_time_s),
                   energy_J=dict(result.energy))
