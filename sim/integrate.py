"""The two integrators of the one right-hand side :func:`sim.plant.evaluate`.

* :func:`integrate_fixed` - the production path: classical RK4 at a fixed step, the whole run
  in compiled code. Per step: the tip motion at the step's end and midpoint
  (:mod:`sim.excitation`), the motion sensor's inputs (the tip motion a delay tau earlier and
  the measurement noise, :mod:`sim.components.sensor`), one RK4 step (:func:`rk4_step`), the
  output sample every ``stride`` steps and the event detection (:mod:`sim.events`) at every
  step.
* :func:`integrate_reference` - ``scipy.integrate.solve_ivp`` (DOP853) at tight tolerance on
  the same compiled right-hand side through a thin wrapper; events are detected on the
  output grid only.

States, signals and parameters are numba records (:mod:`sim.layout`); RK4 combines the states
as the float vector of the same memory. Both integrators return a :class:`RawRun` that
:mod:`sim.run` turns into a SimulationResult.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from scipy.integrate import solve_ivp

from sim.compiled import compiled_for, jit_entry, jit_inline, jit_internal
from sim.components.controller import engage
from sim.components.sensor import (
    MeasurementNoise,
    delay_line,
    delay_steps,
    delayed,
    noise_along,
    noise_at,
    push,
)
from sim.events import (
    DETECTOR_FLAGS,
    PlantEvent,
    append,
    detect,
    detect_at,
    event_log,
    recorded,
)
from sim.excitation import (
    Excitation,
    apply_ramp,
    exact_phasors,
    hermite_midpoint,
    motion_at,
    phasor_sum,
    resync_due,
    rotate_phasors,
    sampled_at,
    tip_at,
    wave_phasors,
)
from sim.layout import (
    CHANNEL_SOURCE_INDEX,
    CHANNELS,
    SIGNALS,
    STATES,
    present_states,
    state_scales,
)
from sim.plant import clamp_pressures, evaluate


@dataclass(frozen=True, eq=False)
class RawRun:
    """What an integrator produced, before packaging.

    Attributes
    ----------
    output : ndarray, shape (n_out, len(CHANNELS))
    final_state : ndarray
        One :data:`sim.layout.STATES` record (shape (1,)).
    final_time_s : float
    steps : int
    completed : bool
    event_time_s, event_kind, event_value : ndarray
        Recorded events (kind = :class:`sim.events.PlantEvent` code).
    suppressed : ndarray
        Events not recorded per kind (rate limit or capacity).
    step_s : float
    """

    output: np.ndarray
    final_state: np.ndarray
    final_time_s: float
    steps: int
    completed: bool
    event_time_s: np.ndarray
    event_kind: np.ndarray
    event_value: np.ndarray
    suppressed: np.ndarray
    step_s: float


def _raw_run(output: np.ndarray, final_state: np.ndarray, final_time_s: float, steps: int,
             completed: bool, log: np.record, step_s: float) -> RawRun:
    times, codes, values = recorded(log)
    return RawRun(output=output, final_state=final_state, final_time_s=final_time_s,
                  steps=steps, completed=completed, event_time_s=times, event_kind=codes,
                  event_value=values, suppressed=log["suppressed"][0].copy(), step_s=step_s)


@jit_entry
def record(row: np.ndarray, states: np.ndarray, signals: np.ndarray,
           sources: np.ndarray) -> None:
    """One output row: channel j is element ``sources[j]`` of [state floats, signal floats]
    (:data:`sim.layout.CHANNEL_SOURCE_INDEX`)."""
    n_states = states.size
    for j in range(sources.size):
        k = sources[j]
        row[j] = states[k] if k < n_states else signals[k - n_states]


@jit_internal
def _all_finite(x: np.ndarray) -> bool:
    for i in range(x.size):
        if not math.isfinite(x[i]):
            return False
    return True


class StateBank(NamedTuple):
    """Six state records and their float rows (the same memory): the state, the rates of the
    four RK4 stages and the stage state. Compiled code reads and writes the records by name
    and RK4 combines the rows; both are made here, outside compiled code."""

    records: np.ndarray  # (6,) of sim.layout.STATES
    floats: np.ndarray  # (6, len(STATES)) float64 view


STATE, K1, K2, K3, K4, STAGE = range(6)  # rows of a StateBank


def state_bank(x0: np.ndarray) -> StateBank:
    """A bank whose state row starts at ``x0`` (one state record, shape (1,))."""
    records = np.zeros(6, STATES.dtype)
    records[STATE] = np.asarray(x0).reshape(1)[0]
    return StateBank(records, records.view(np.float64).reshape(6, len(STATES)))


@jit_inline
def rk4_step(t: float, dt: float, records: np.ndarray, floats: np.ndarray, p: np.record,
             tension: np.record, mid: tuple, end: tuple, sig: np.record) -> None:
    """One classical RK4 step of a :class:`StateBank`'s state from ``t``, in place.

    The rates at ``t`` (row ``K1``) are the caller's evaluation, which also reports that
    instant's signals; ``mid`` and ``end`` are the plant's inputs (tip, delayed tip, noise) at
    t + dt/2 and t + dt; ``sig`` takes the other stages' signals.
    """
    n = floats.shape[1]
    half = 0.5 * dt
    for m in range(n):
        floats[STAGE, m] = floats[STATE, m] + half * floats[K1, m]
    evaluate(t + half, records[STAGE], p, tension, mid[0], mid[1], mid[2], records[K2], sig)
    for m in range(n):
        floats[STAGE, m] = floats[STATE, m] + half * floats[K2, m]
    evaluate(t + half, records[STAGE], p, tension, mid[0], mid[1], mid[2], records[K3], sig)
    for m in range(n):
        floats[STAGE, m] = floats[STATE, m] + dt * floats[K3, m]
    evaluate(t + dt, records[STAGE], p, tension, end[0], end[1], end[2], records[K4], sig)
    for m in range(n):
        floats[STATE, m] += dt / 6.0 * (floats[K1, m] + 2.0 * floats[K2, m]
                                         + 2.0 * floats[K3, m] + floats[K4, m])
    clamp_pressures(records[STATE])


@jit_entry
def _fixed_loop(records: np.ndarray, floats: np.ndarray, signals: np.ndarray,
                signal_floats: np.ndarray, params: np.ndarray, tension_gains: np.ndarray,
                source: tuple, waves: tuple, sensor: tuple, noise: tuple, dt: float,
                n_steps: int, stride: int, engage_step: int, sources: np.ndarray,
                out: np.ndarray,
                detector_flags: np.ndarray, event_log: np.ndarray) -> tuple[int, bool]:
    """RK4 over ``n_steps`` steps of ``dt`` from the state of a :class:`StateBank`
    (``records``, ``floats``; advanced in place); returns (steps done, completed). At the
    start of step ``engage_step`` (t_e; -1: never) the tension feedback engages
    (:func:`sim.components.controller.engage`), before that step's output sample.
    ``params``, ``tension_gains``, ``detector_flags`` and ``event_log`` are one record each
    (shape (1,)); ``source`` and ``noise`` are the tip motion and the sensor noise in their
    compiled form (:meth:`sim.excitation.Excitation.compiled`,
    :meth:`MeasurementNoise.compiled`), ``waves`` their phasors
    (:func:`sim.excitation.wave_phasors`), ``sensor`` the delay line and the delay in steps
    (:func:`sim.components.sensor.delay_line`, :func:`~sim.components.sensor.delay_steps`).

    Per step: the tip motion at the step's end and midpoint (the rotated phasors and their
    quintic Hermite midpoint, or the replayed record's spline); the motion sensor's inputs,
    the tip motion tau earlier from its delay line and the noise; the plant at the step's
    start, its output sample and its events; the RK4 step. What the step computes at its end
    serves the next step's start.
    """
    p, tension, flags, log = params[0], tension_gains[0], detector_flags[0], event_log[0]
    x, xv = records[STATE], floats[STATE]
    sig, sv = signals[0], signal_floats[0]  # the signals at each step's start
    harmonic, omega, amp, phase, breaks, coef, ramp_s = source
    re, im, rot_c, rot_s, omega2 = waves  # the phasors a_n e^{i(w_n t + phi_n)}
    ring, lag_steps, lag_fraction = sensor
    noise_breaks, noise_coef = noise
    tau = p.sensor_delay_s
    sensed = tau > 0.0
    half = 0.5 * dt
    z0 = motion_at(0.0, source)  # unramped tip motion at the step's start
    tip0 = apply_ramp(0.0, ramp_s, z0)
    d0 = delayed(ring, 0, lag_steps, lag_fraction, dt)  # unramped, tau earlier
    sensor0 = apply_ramp(-tau, ramp_s, d0) if sensed else tip0
    noise0, piece = noise_along(0.0, noise_breaks, noise_coef, 0)
    for i in range(n_steps):
        t = i * dt
        t1 = t + dt
        # the tip motion at the step's end and midpoint
        if harmonic:
            if resync_due(i + 1):
                exact_phasors(t1, re, im, amp, omega, phase)
                z1 = phasor_sum(re, im, omega, omega2)
            else:
                z1 = rotate_phasors(re, im, rot_c, rot_s, omega, omega2)
            zm = hermite_midpoint(dt, z0, z1)
        else:
            zm, z1 = sampled_at(t + half, breaks, coef), sampled_at(t1, breaks, coef)
        tip_m = apply_ramp(t + half, ramp_s, zm)
        tip1 = apply_ramp(t1, ramp_s, z1)
        # the motion sensor's inputs: the tip motion tau earlier, the noise
        if sensed:
            push(ring, i + 1, z1)
            d1 = delayed(ring, i + 1, lag_steps, lag_fraction, dt)
            sensor_m = apply_ramp(t + half - tau, ramp_s, hermite_midpoint(dt, d0, d1))
            sensor1 = apply_ramp(t1 - tau, ramp_s, d1)
            d0 = d1
        else:
            sensor_m, sensor1 = tip_m, tip1
        noise_m, piece = noise_along(t + half, noise_breaks, noise_coef, piece)
        noise1, piece = noise_along(t1, noise_breaks, noise_coef, piece)
        # the plant at the step's start: its output sample and its events; the step
        if i == engage_step:  # the averaging of the static force ends at t_e
            engage(x)
        evaluate(t, x, p, tension, tip0, sensor0, noise0, records[K1], sig)
        if i % stride == 0:
            record(out[i // stride], xv, sv, sources)
        detect(t, x, sig, p, flags, log)
        rk4_step(t, dt, records, floats, p, tension, (tip_m, sensor_m, noise_m),
                 (tip1, sensor1, noise1), signals[1])
        if not _all_finite(xv):  # the caller records the non_finite event
            return i + 1, False
        z0, tip0, sensor0, noise0 = z1, tip1, sensor1, noise1
    t_end = n_steps * dt
    evaluate(t_end, x, p, tension, tip0, sensor0, noise0, records[K1], sig)
    if n_steps % stride == 0:
        record(out[n_steps // stride], xv, sv, sources)
    detect(t_end, x, sig, p, flags, log)
    return n_steps, True


def output_grid(duration_s: float, output_rate_hz: float, dt_s: float) -> tuple[int, int, float]:
    """Output intervals, RK4 steps per output interval and the step actually used.

    The step is the largest one <= ``dt_s`` that divides the output interval. The run ends at
    the last output sample at or before ``duration_s`` (never after it: rounding up turned a
    90 s run at 0.001 Hz into a 1000 s one).
    """
    interval = 1.0 / output_rate_hz
    n_out = max(int(math.floor(duration_s * output_rate_hz + 1e-6)), 1)
    stride = max(int(math.ceil(interval / dt_s - 1e-9)), 1)
    return n_out, stride, interval / stride


def integrate_fixed(x0: np.ndarray, params: np.ndarray, tension: np.ndarray,
                    exc: Excitation, noise: MeasurementNoise, duration_s: float,
                    output_rate_hz: float, dt_s: float) -> RawRun:
    """Fixed-step RK4 run of the plant from ``x0`` over ``duration_s`` (the tension feedback
    engaged at the step of ``params``' ``engagement_time_s``, aligned to this path's step by
    :func:`sim.engagement.engagement_time`).

    Parameters
    ----------
    x0 : ndarray
        Initial state, one :data:`sim.layout.STATES` record (shape (1,)).
    params : ndarray
        :func:`sim.layout.plant_parameters` (one record).
    tension : ndarray
        The tension feedback's gains (:func:`sim.layout.tension_gains`, one record).
    exc : Excitation
        Tip motion.
    noise : MeasurementNoise
        The motion sensor's noise realisation.
    duration_s, output_rate_hz, dt_s : float
        Run length [s], output rate [Hz], requested step [s] (see :func:`output_grid`).
    """
    n_out, stride, dt = output_grid(duration_s, output_rate_hz, dt_s)
    n_steps = n_out * stride
    out = np.zeros((n_out + 1, len(CHANNELS)))
    bank = state_bank(x0)
    signals = np.zeros(2, SIGNALS.dtype)
    log = event_log()
    source, delay = exc.compiled(), float(params[0]["sensor_delay_s"])
    t_e = float(params[0]["engagement_time_s"])
    engage_step = int(round(t_e / dt)) if t_e > 0.0 else -1
    args = (bank.records, bank.floats, signals,
            signals.view(np.float64).reshape(2, len(SIGNALS)), params, tension, source,
            wave_phasors(exc, dt), (delay_line(source, dt, delay), *delay_steps(delay, dt)),
            noise.compiled(), dt, n_steps, stride, engage_step, CHANNEL_SOURCE_INDEX, out,
            DETECTOR_FLAGS.zeros(), log)
    compiled_for(_fixed_loop, args)  # processes starting together compile it once
    steps, completed = _fixed_loop(*args)
    if not completed:
        append(log, steps * dt, PlantEvent.NON_FINITE)
    rows = n_out + 1 if completed else (steps - 1) // stride + 1
    return _raw_run(out[:rows], bank.records[STATE:STATE + 1].copy(), steps * dt, steps,
                    completed, log, dt)


@jit_entry
def derivative(t: float, x: np.ndarray, params: np.ndarray, tension_gains: np.ndarray,
               source: tuple, noise: tuple, dx: np.ndarray, signals: np.ndarray) -> None:
    """The plant at ``t`` with the true and the delayed tip motion evaluated directly (the
    solve_ivp right-hand side): rates into ``dx``, signals into ``signals``. Called from
    Python, it takes each record as an array of one (the dispatcher types those from a cached
    key; a record scalar costs microseconds per argument); ``source`` and ``noise`` as for
    :func:`_fixed_loop`."""
    p = params[0]
    tip = tip_at(t, source)
    tau = p.sensor_delay_s
    late = tip_at(t - tau, source) if tau > 0.0 else tip
    evaluate(t, x[0], p, tension_gains[0], tip, late, noise_at(t, noise[0], noise[1]), dx[0],
             signals[0])


@jit_entry
def engage_records(x: np.ndarray) -> None:
    """:func:`sim.components.controller.engage` called from Python (the state as an array of
    one, as for :func:`derivative`)."""
    engage(x[0])


def integrate_reference(x0: np.ndarray, params: np.ndarray, tension: np.ndarray,
                        exc: Excitation, noise: MeasurementNoise, duration_s: float,
                        output_rate_hz: float, rtol: float) -> RawRun:
    """solve_ivp (DOP853) run of the same plant at relative tolerance ``rtol``.

    Events are detected on the output grid only (coarser than the fixed path's per-step
    detection). The states of absent sensor and spool elements (constant) are left out of the
    integration (:func:`sim.layout.present_states`). With an engagement phase, [0, t_e] and
    [t_e, T] are integrated separately and the tension feedback engaged between them (the
    output sample at t_e is the engaged one, as on the fixed path).
    """
    n_out, _, _ = output_grid(duration_s, output_rate_hz, 1.0 / output_rate_hz)
    t_end = n_out / output_rate_hz
    time = np.arange(n_out + 1) / output_rate_hz
    bank = state_bank(x0)
    x, dx = bank.records[STATE:STATE + 1], bank.records[K1:K1 + 1]
    xv, dxv = bank.floats[STATE], bank.floats[K1]
    signals = SIGNALS.zeros()
    sv = SIGNALS.floats(signals)
    active = np.flatnonzero(present_states(params))
    source, noise_spline = exc.compiled(), noise.compiled()

    compiled_for(derivative, (0.0, x, params, tension, source, noise_spline, dx, signals))

    def fun(t: float, y: np.ndarray) -> np.ndarray:
        xv[active] = y
        derivative(t, x, params, tension, source, noise_spline, dx, signals)
        return dxv[active]

    atol = rtol * state_scales(params)[active]
    t_e = float(params[0]["engagement_time_s"])
    bounds = [0.0, t_e, t_end] if 0.0 < t_e < t_end else [0.0, t_end]
    out = np.zeros((time.size, len(CHANNELS)))
    flags = DETECTOR_FLAGS.zeros()
    log = event_log()
    rows, nfev, completed, t_last = 0, 0, True, 0.0
    for k, (t0, t1) in enumerate(zip(bounds[:-1], bounds[1:])):
        last = k == len(bounds) - 2
        grid = time[(time >= t0) & ((time <= t1) if last else (time < t1))]
        sol = solve_ivp(fun, (t0, t1), xv[active], method="DOP853",
                        t_eval=grid if last else np.append(grid, t1), rtol=rtol, atol=atol)
        nfev += int(sol.nfev)
        for i, t in enumerate(sol.t[:grid.size]):  # the output grid: channels and events
            xv[active] = sol.y[:, i]
            derivative(t, x, params, tension, source, noise_spline, dx, signals)
            out[rows] = np.concatenate((xv, sv))[CHANNEL_SOURCE_INDEX]
            detect_at(t, x, signals, params, flags, log)
            rows += 1
        t_last = float(sol.t[-1]) if sol.t.size else t0
        completed = bool(sol.success) and bool(np.all(np.isfinite(sol.y)))
        if not completed:
            break
        if not last:  # the state at t_e, the end of the averaging
            xv[active] = sol.y[:, -1]
            engage_records(x)
    if not completed:
        append(log, t_last, PlantEvent.NON_FINITE)
    return _raw_run(out[:rows], bank.records[STATE:STATE + 1].copy(), t_last, nfev,
                    completed, log, float("nan"))
