"""The outcome of one nonlinear verification run: time series, events and the energy audit.

``SimulationResult`` is the data object every downstream consumer (metrics, spectra, plots,
CSV output, the ``hcctrl simulate`` command) reads. Its channels are declared in
:data:`sim.layout.CHANNELS`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

import numpy as np

from hcctrl.config import Config
from hcctrl.controller import ControllerGains
from sim.events import Event
from sim.layout import CHANNELS

__all__ = ["CHANNELS", "SimulationResult"]


@dataclass(frozen=True, eq=False)
class SimulationResult:
    """One nonlinear run.

    Attributes
    ----------
    time_s : ndarray
        Output grid at ``sim.output_rate_hz`` from 0 to the last sample at or before
        ``sim.duration_s`` [s] (shorter when the run stopped early, ``completed = False``).
    series : Mapping[str, ndarray]
        The channels of :data:`sim.layout.CHANNELS`, each as long as ``time_s``, SI units. Channels of an
        absent component (passive or active disabled) are constant and finite.
    events : tuple of Event
        Rate-limited event log, in time order.
    energy : Mapping[str, float]
        Energy audit [J]: integrated flows (``pump``, ``valve_throttling``, ``leakage``, ...)
        and changes of the stored energies (``gas``, ``cable_strain``, ...); see
        :mod:`sim.energy`.
    energy_balance_error : float
        Relative closure error of the audit, |residual| / sum of |flows|.
    steps : int
        Integrator steps taken.
    wall_time_s : float
        Wall-clock time of the integration [s].
    completed : bool
        False when the run stopped early: on a non-finite state (``"non_finite"`` event) or
        with the cable hauled in to its minimum length (``"cable_min_length"`` event).
    static_cable_force_N : float
        F_c0, the cable force at rest at t = 0 [N].
    config : Config
    gains : ControllerGains
    analysis_start_s : float
        Start of the analysis window (``sim.transient_s``) [s].
    integrator : str
        "fixed" (RK4 fast path) or "reference" (solve_ivp).
    step_s : float
        The integration step actually used (fixed path) [s]; it divides the output interval.
    """

    time_s: np.ndarray
    series: Mapping[str, np.ndarray]
    events: tuple[Event, ...]
    energy: Mapping[str, float]
    energy_balance_error: float
    steps: int
    wall_time_s: float
    completed: bool
    static_cable_force_N: float
    config: Config
    gains: ControllerGains
    analysis_start_s: float
    integrator: str = "fixed"
    step_s: float = float("nan")
