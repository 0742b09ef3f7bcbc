"""One nonlinear verification run: config + gains + tip motion -> SimulationResult.

Before the run, its size is checked (:func:`check_run_size`): a run of more than
:data:`MAX_STEPS` fixed RK4 steps (hours of compute) or whose stored time series need more than
:data:`MAX_SERIES_BYTES` is refused with a ``ConfigError`` naming the ``[sim]`` keys to change.
A run that hauls the cable in (``winch.speed_m_s < 0``) ends where the cable length, a closed
form L0 + v_w t, reaches ``hcctrl.config.MIN_CABLE_LENGTH_M``, with a ``"cable_min_length"``
event (config validation refuses such runs already; this keeps the plant safe when a config is
built around the validation).
"""

from __future__ import annotations

import math
import time as _time

import numpy as np
from scipy.optimize import brentq

from hcctrl.config import MIN_CABLE_LENGTH_M, Config
from hcctrl.controller import ControllerGains, TensionGainTable
from hcctrl.errors import ConfigError
from hcctrl.tip_motion import TipMotion
from sim.components.mechanics import winch_payout
from sim.components.sensor import measurement_noise
from sim.energy import energy_audit
from sim.equilibrium import static_equilibrium
from sim.events import CABLE_MIN_LENGTH, Event, plant_event, suppressed_events
from sim.excitation import Excitation, excitation, tip_at
from sim.integrate import RawRun, integrate_fixed, integrate_reference, output_grid
from sim.layout import (
    CHANNELS,
    STATES,
    initial_state,
    plant_parameters,
    tension_gains,
)
from sim.result import SimulationResult

MAX_STEPS = 100_000_000  # fixed RK4 steps of one run: minutes of compute at 2e5-1e6 steps/s
MAX_SERIES_BYTES = 4 * 2 ** 30  # stored time series of one run [bytes]


def series_bytes(config: Config, integrator: str | None = None) -> int:
    """Estimated memory of a run's stored time series [bytes].

    Per output sample: the integrator's output row and the packaged channel copies (2 x
    ``len(CHANNELS)`` floats) and the time; the reference path also keeps solve_ivp's states
    and their contiguous copy (2 x ``len(STATES)``).
    """
    sim = config.sim
    n_out, _, _ = output_grid(sim.duration_s, sim.output_rate_hz, sim.dt_s)
    floats = 2 * len(CHANNELS) + 1
    if (integrator or sim.integrator) == "reference":
        floats += 2 * len(STATES)
    return (n_out + 1) * floats * 8


def check_run_size(config: Config, integrator: str | None = None) -> None:
    """Refuse a run that cannot finish in reasonable time or memory (module docstring).

    Raises
    ------
    ConfigError
        More than :data:`MAX_STEPS` steps (names ``sim.dt_s``), or more than
        :data:`MAX_SERIES_BYTES` of time series (names ``sim.output_rate_hz``).
    """
    sim = config.sim
    n_out, stride, _ = output_grid(sim.duration_s, sim.output_rate_hz, sim.dt_s)
    if (integrator or sim.integrator) == "fixed" and n_out * stride > MAX_STEPS:
        raise ConfigError("sim.dt_s", sim.dt_s,
                          f"expected a run of at most {MAX_STEPS:.0e} RK4 steps: "
                          f"sim.duration_s = {sim.duration_s:g} s at this step takes "
                          f"{n_out * stride:.2e}; a larger sim.dt_s or a shorter sim.duration_s")
    need = series_bytes(config, integrator)
    if need > MAX_SERIES_BYTES:
        raise ConfigError("sim.output_rate_hz", sim.output_rate_hz,
                          f"expected a run whose time series fit {MAX_SERIES_BYTES / 2 ** 30:g} "
                          f"GiB: {n_out + 1:.3g} samples over sim.duration_s = "
                          f"{sim.duration_s:g} s need about {need / 2 ** 30:.1f} GiB; a lower "
                          "sim.output_rate_hz or a shorter sim.duration_s")


def time_to_min_length(config: Config) -> float:
    """When hauling in brings the cable to ``MIN_CABLE_LENGTH_M`` [s]; inf if it never does.

    Follows the winch's payout profile (:func:`sim.components.mechanics.winch_payout`, speed
    ramp included); a winch that stops at ``winch.stop_length_m`` >= the minimum never gets there.
    """
    w, length = config.winch, config.cable.length_m
    if w.speed_m_s >= 0.0 or (w.stop_length_m is not None and w.stop_length_m >= MIN_CABLE_LENGTH_M):
        return math.inf
    distance = length - MIN_CABLE_LENGTH_M
    if distance <= 0.0:
        return 0.0
    speed = abs(w.speed_m_s)
    return float(brentq(lambda t: abs(winch_payout(t, w.speed_m_s, math.inf, w.ramp_s)[0]) - distance,
                        0.0, distance / speed + w.ramp_s))


def _default_tip(config: Config) -> TipMotion:
    from hcctrl.vessel import crane_tip_motion  # the foundation's sea-state -> tip chain

    return crane_tip_motion(config)


def run_simulation(config: Config, gains: ControllerGains, tip: TipMotion | None = None,
                   *, integrator: str | None = None,
                   gain_table: TensionGainTable | None = None) -> SimulationResult:
    """Simulate the compensator against the crane-tip motion.

    Parameters
    ----------
    config : Config
        System and run (``[sim]`` sets duration, step, output rate, ramp, integrator).
    gains : ControllerGains
        Numeric controller gains (``kp = "6dB"`` resolved by the caller).
    tip : TipMotion, optional
        Crane-tip heave; default ``hcctrl.vessel.crane_tip_motion(config)``.
    integrator : {"fixed", "reference"}, optional
        Overrides ``sim.integrator``.
    gain_table : TensionGainTable, optional
        Tension gains scheduled in the cable length L(t) (a lowering); they replace the
        K_I and K_P of ``gains``.

    Returns
    -------
    SimulationResult
        Never raises on a non-physical run: a non-finite state stops the run with
        ``completed = False`` and a ``"non_finite"`` event; a cable hauled in to its minimum
        length ends it with ``completed = False`` and a ``"cable_min_length"`` event.

    Raises
    ------
    ConfigError
        A run too long or too large to compute (:func:`check_run_size`), before any work.
    """
    method = integrator or config.sim.integrator
    check_run_size(config, method)
    if tip is None:
        tip = _default_tip(config)
    sim = config.sim
    t_short = time_to_min_length(config)
    duration = min(sim.duration_s, t_short)
    equilibrium = static_equilibrium(config, gains)
    params = plant_parameters(config, gains, equilibrium)
    tension = tension_gains(gains, gain_table)
    exc = excitation(tip, sim.ramp_s)
    x0 = initial_state(config, equilibrium)
    noise = measurement_noise(config.sensor, sim.duration_s)
    start = _time.perf_counter()
    if method == "reference":
        raw = integrate_reference(x0, params, tension, exc, noise, duration,
                                  sim.output_rate_hz, sim.reference_rtol)
    else:
        raw = integrate_fixed(x0, params, tension, exc, noise, duration, sim.output_rate_hz,
                              sim.dt_s)
    wall = _time.perf_counter() - start
    ended = None
    if t_short < sim.duration_s:
        ended = Event(time_s=t_short, kind=CABLE_MIN_LENGTH,
                      detail=f"cable hauled in to L = {MIN_CABLE_LENGTH_M:g} m (winch.speed_m_s "
                             f"= {config.winch.speed_m_s:g} m/s from {config.cable.length_m:g} "
                             "m); the run ends here")
    return _package(config, gains, float(params[0]["static_cable_force_N"]), params, exc, x0, raw,
                    wall, method, ended)


def _package(config: Config, gains: ControllerGains, f_c0: float, params: np.ndarray,
             exc: Excitation, x0: np.ndarray, raw: RawRun, wall: float, method: str,
             ended: Event | None) -> SimulationResult:
    rate = config.sim.output_rate_hz
    n = raw.output.shape[0]
    time_s = np.arange(n) / rate
    series = {name: np.ascontiguousarray(raw.output[:, i]) for i, name in enumerate(CHANNELS)}

    def tip_hv(t: float) -> tuple[float, float]:
        z, v, _ = tip_at(t, exc.compiled())
        return z, v

    audit = energy_audit(params, 0.0, x0, tip_hv(0.0), raw.final_time_s, raw.final_state,
                         tip_hv(raw.final_time_s))
    events = _events(raw, f_c0) + ((ended,) if ended else ())
    completed = raw.completed and ended is None
    return SimulationResult(
        time_s=time_s, series=series, events=events, energy=audit.as_dict(),
        energy_balance_error=audit.relative_error if raw.completed else math.nan,
        steps=raw.steps, wall_time_s=wall, completed=completed,
        static_cable_force_N=f_c0, config=config, gains=gains,
        analysis_start_s=config.sim.transient_s, integrator=method, step_s=raw.step_s)


def _events(raw: RawRun, f_c0: float) -> tuple[Event, ...]:
    events = [plant_event(float(t), int(k), float(v), f_c0)
              for t, k, v in zip(raw.event_time_s, raw.event_kind, raw.event_value)]
    events += [suppressed_events(raw.final_time_s, k, int(count))
               for k, count in enumerate(raw.suppressed) if count > 0]
    events.sort(key=lambda e: e.time_s)
    return tuple(events)
