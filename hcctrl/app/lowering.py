"""A whole deployment in one nonlinear run (``hcctrl lower``), composed.

The ``[lowering]`` section becomes a run of the plant: the cable starts at
``lowering.start_length_m``, the winch pays out at ``lowering.speed_m_s`` and stops at
``lowering.end_length_m`` (``winch.stop_length_m``), then the run holds for ``lowering.hold_s``.
K_c = EA/L(t), the lumped cable mass and the submerged weight (and with it the tension
feedback's set point F_c0(L)) follow L(t) inside the plant. The tension gains:

* ``scheduled`` - the recommended (K_I, K_P) of the tension schedule
  (:func:`analysis.tension_feedback.tension_gain_schedule`) at the knots
  :data:`analysis.tension_feedback.SCHEDULE_LENGTHS_M` inside the lowering range plus its two
  ends, interpolated linearly in L(t) by the plant (K_I enters the rate of the integral term,
  so the gain changes are bumpless);
* ``fixed`` - the recommended gains of one length (``lowering.fixed_length_m``, default the
  end length), held through the whole lowering;
* ``p-only`` - no tension feedback.

The run is judged per window of cable length (:func:`sim.windows.length_windows`), and the
resonance crossings say where and when omega_c(L) of (6.3) (cable mass included, as in the
plant) meets the sea state's waves: for irregular seas the edges of the half-power band and
the modal frequency of :func:`analysis.resonance.resonance_map`, for regular waves their
frequency.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

import analysis
import sim
from analysis.resonance import resonance_length, resonance_map
from analysis.sea_inputs import modal_frequency, wave_spectrum
from analysis.servo import linearize_servo
from analysis.tension_feedback import (
    SCHEDULE_LENGTHS_M,
    TensionSchedule,
    tension_gain_schedule,
)
from hcctrl.config import MAX_RUN_S, MIN_WINDOW_SAMPLES, Config, LoweringConfig
from hcctrl.controller import LOWERING_GAIN_MODES as GAIN_MODES
from hcctrl.controller import ControllerGains, TensionGainTable
from hcctrl.errors import ConfigError
from hcctrl.jsonout import json_value
from hcctrl.payout import lowering_duration
from sim.windows import LengthWindow, length_windows, time_at_length

MAX_WINDOWS = 10_000  # per-window results of one lowering (each is judged on its samples)


@dataclass(frozen=True)
class ResonanceCrossing:
    """Where omega_c(L) (6.3) crosses a wave frequency during the lowering.

    Attributes
    ----------
    what : str
        ``"band_upper"`` (omega_c enters the half-power band from above), ``"modal"`` (2.8),
        ``"band_lower"`` (leaves it), or ``"regular"`` (the regular-wave frequency).
    omega_rad_s : float
        The wave frequency crossed [rad/s].
    length_m : float
        Cable length with omega_c(L) = omega [m].
    time_s : float
        When the run reaches that length [s].
    """

    what: str
    omega_rad_s: float
    length_m: float
    time_s: float


@dataclass(frozen=True, eq=False)
class LoweringRun:
    """A finished lowering with its per-window judgement.

    Attributes
    ----------
    gains_mode : str
        One of :data:`GAIN_MODES`.
    gains : ControllerGains
        K_p, and the fixed tension gains (zeros for ``scheduled``: the table holds them).
    gain_table : TensionGainTable or None
        The schedule the plant interpolated (``scheduled`` only).
    result : sim.SimulationResult
    windows : tuple of LengthWindow
    band_rad_s : (float, float)
        Half-power band of the wave spectrum [rad/s].
    resonance_band_m : (float, float)
        Cable lengths whose omega_c lies in the band, cable mass included [m].
    crossings : tuple of ResonanceCrossing
        The crossings inside the lowering range, in time order.
    """

    gains_mode: str
    gains: ControllerGains
    gain_table: TensionGainTable | None
    result: sim.SimulationResult
    windows: tuple[LengthWindow, ...]
    band_rad_s: tuple[float, float]
    resonance_band_m: tuple[float, float]
    crossings: tuple[ResonanceCrossing, ...]

    @property
    def stable(self) -> bool:
        """Every window judged stable and the run completed."""
        return self.result.completed and all(w.stable for w in self.windows)

    @property
    def operable(self) -> bool:
        """Every window passes the operability criteria (``[criteria]``) and the run
        completed."""
        return self.result.completed and all(w.operable for w in self.windows)

    def payload(self) -> dict[str, Any]:
        """The ``hcctrl lower --json`` dict."""
        r = self.result
        table = self.gain_table
        return {
            "gains": self.gains_mode,
            "kp": self.gains.kp,
            "tension_integral_gain": None if table else self.gains.tension_integral_gain,
            "tension_proportional_gain": None if table else self.gains.tension_proportional_gain,
            "gain_table": None if table is None else {
                "lengths_m": list(table.lengths_m),
                "tension_integral_gain": list(table.integral_gains),
                "tension_proportional_gain": list(table.proportional_gains)},
            "start_length_m": float(r.series["cable_length_m"][0]),
            "reached_length_m": float(r.series["cable_length_m"][-1]),
            "duration_s": float(r.time_s[-1]),
            "completed": bool(r.completed),
            "stable": self.stable,
            "operable": self.operable,
            "windows": [w.to_json_dict() for w in self.windows],
            "band_rad_s": list(self.band_rad_s),
            "resonance_band_m": list(self.resonance_band_m),
            "resonance_crossings": json_value(self.crossings),
            "events": json_value(r.events),
            "energy_balance_error": json_value(r.energy_balance_error),
            "energy_J": json_value(r.energy),
            "wall_time_s": r.wall_time_s,
        }


def lowering_config(config: Config) -> Config:
    """The run config of the lowering: start length, winch speed and stop, duration.

    Raises
    ------
    ConfigError
        When the lowering is shorter than ``sim.transient_s`` (nothing would be judged) or
        longer than a run may be (:data:`hcctrl.config.MAX_RUN_S`).
    """
    low = config.lowering
    duration = lowering_duration(config)
    if duration > MAX_RUN_S:  # named by the lowering's own keys, not the derived duration
        raise ConfigError("lowering.speed_m_s", low.speed_m_s,
                          f"expected a lowering (payout + hold = {duration:.7g} s) of at most "
                          f"{MAX_RUN_S:g} s: a faster lowering.speed_m_s, a shorter span "
                          f"(lowering.start_length_m to end_length_m) or a shorter "
                          f"lowering.hold_s")
    if duration <= config.sim.transient_s:
        raise ConfigError("lowering.speed_m_s", low.speed_m_s,
                          f"a lowering (payout + hold = {duration:g} s) longer than "
                          f"sim.transient_s = {config.sim.transient_s:g} s")
    _check_windows(config)
    return config.replace(**{"cable.length_m": low.start_length_m,
                             "winch.speed_m_s": low.speed_m_s,
                             "winch.stop_length_m": low.end_length_m,
                             "sim.duration_s": duration})


def _check_windows(config: Config) -> None:
    """Refuse a window width that would give more than :data:`MAX_WINDOWS` windows, or windows
    too short to hold the ``MIN_WINDOW_SAMPLES`` output samples a window is judged on."""
    low = config.lowering
    span = low.end_length_m - low.start_length_m
    if span > 0.0 and span / low.window_m > MAX_WINDOWS:
        raise ConfigError("lowering.window_m", low.window_m,
                          f"expected >= {span / MAX_WINDOWS:g} [m]: at most {MAX_WINDOWS} "
                          f"windows over lowering.start_length_m - end_length_m "
                          f"({low.start_length_m:g}-{low.end_length_m:g} m)")
    shortest = MIN_WINDOW_SAMPLES * low.speed_m_s / config.sim.output_rate_hz
    if span > 0.0 and low.window_m < shortest:
        raise ConfigError("lowering.window_m", low.window_m,
                          f"expected >= {shortest:g} [m]: {MIN_WINDOW_SAMPLES} output samples "
                          "per window at "
                          f"lowering.speed_m_s = {low.speed_m_s:g} m/s and sim.output_rate_hz "
                          f"= {config.sim.output_rate_hz:g} Hz")


def schedule_lengths(low: LoweringConfig) -> tuple[float, ...]:
    """Knots of the gain schedule: the schedule lengths inside the range and both ends [m]."""
    inner = [L for L in SCHEDULE_LENGTHS_M if low.start_length_m < L < low.end_length_m]
    return tuple(sorted({low.start_length_m, *inner, low.end_length_m}))


def _schedule_at(config: Config, gains: ControllerGains, lengths: tuple[float, ...],
                 schedule: TensionSchedule | None) -> TensionSchedule:
    """``schedule`` when it holds every length, else the tension schedule at ``lengths``."""
    if schedule is not None and all(any(math.isclose(p.length_m, L, rel_tol=1e-9)
                                        for p in schedule.points) for L in lengths):
        return schedule
    return tension_gain_schedule(config, linearize_servo(config), gains.kp, lengths,
                                 velocity_feedforward_gain=gains.velocity_feedforward_gain)


def gain_table(config: Config, gains: ControllerGains,
               schedule: TensionSchedule | None = None) -> tuple[TensionGainTable, TensionSchedule]:
    """The recommended tension gains at :func:`schedule_lengths` (:mod:`analysis`), and the
    schedule they come from (a knot where nothing is admissible has no tension feedback: its
    design's ``status`` says why).

    Parameters
    ----------
    config : Config
    gains : ControllerGains
        The resolved controller (position gain, K_v).
    schedule : TensionSchedule, optional
        An already computed schedule of this system (the report's); used when it holds every
        knot.
    """
    lengths = schedule_lengths(config.lowering)
    schedule = _schedule_at(config, gains, lengths, schedule)
    knots = [schedule.recommended_gains(L) for L in lengths]
    return (TensionGainTable(lengths_m=lengths, integral_gains=tuple(g[0] for g in knots),
                             proportional_gains=tuple(g[1] for g in knots)), schedule)


def _with_remedy(config: Config, gains: ControllerGains, remedy_s: tuple[float, float]
                 ) -> ControllerGains:
    """The configured T_f, T_a, else ``remedy_s`` (the plant takes one pair for a run)."""
    c = config.controller
    return replace(gains,
                   force_reference_time_s=(remedy_s[0] if c.force_reference_time_s is None
                                           else c.force_reference_time_s),
                   integral_leak_time_s=(remedy_s[1] if c.integral_leak_time_s is None
                                         else c.integral_leak_time_s))


def lowering_gains(config: Config, mode: str, schedule: TensionSchedule | None = None
                   ) -> tuple[ControllerGains, TensionGainTable | None]:
    """Gains of a lowering in ``mode`` (one of :data:`GAIN_MODES`): fixed gains and table
    (``schedule``: as for :func:`gain_table`). The plant takes one remedy (T_f, T_a) per run:
    with a schedule, the configured one, else the design's at the first knot with an admissible
    design (where the tension feedback engages)."""
    if mode not in GAIN_MODES:
        raise ConfigError("--gains", mode, "one of " + ", ".join(GAIN_MODES))
    base = analysis.resolve_controller(config, tension="off")
    if mode == "p-only":
        return base, None
    if mode == "scheduled":
        table, sched = gain_table(config, base, schedule)
        engaged = next((p for p in (sched.point(L) for L in table.lengths_m)
                        if p.status == "ok"), None)
        return _with_remedy(config, base, (math.inf, math.inf) if engaged is None
                            else engaged.remedy_s), table
    low = config.lowering
    length = low.end_length_m if low.fixed_length_m is None else low.fixed_length_m
    point = _schedule_at(config, base, (length,), schedule).point(length)
    k_i, k_pt = point.gains
    return _with_remedy(config, replace(base, tension_integral_gain=k_i,
                                        tension_proportional_gain=k_pt), point.remedy_s), None


def resonance_crossings(config: Config, result: sim.SimulationResult
                        ) -> tuple[tuple[float, float], tuple[float, float],
                                   tuple[ResonanceCrossing, ...]]:
    """(wave band [rad/s], resonance band of lengths [m], crossings inside the run)."""
    res = resonance_map(config, modal_frequency(config), *wave_spectrum(config))
    low_w, high_w = res.band_rad_s
    if config.sea.kind == "regular":
        marks = [("regular", res.regular_omega_rad_s)]
    else:
        marks = [("band_upper", high_w), ("modal", res.modal_omega_rad_s), ("band_lower", low_w)]
    crossings = []
    for what, omega in marks:
        length = resonance_length(config, omega)
        t = time_at_length(result, length)
        if math.isfinite(t):
            crossings.append(ResonanceCrossing(what=what, omega_rad_s=float(omega),
                                               length_m=float(length), time_s=t))
    band_m = (resonance_length(config, high_w), resonance_length(config, low_w))
    crossings.sort(key=lambda c: c.time_s)
    return (float(low_w), float(high_w)), band_m, tuple(crossings)


def lowering_run(config: Config, mode: str = "scheduled",
                 schedule: TensionSchedule | None = None) -> LoweringRun:
    """Run the lowering of ``config.lowering`` with the gains of ``mode`` and judge it.

    Parameters
    ----------
    config : Config
    mode : str
        One of :data:`GAIN_MODES`.
    schedule : TensionSchedule, optional
        An already computed tension schedule of this system, reused for the gains when it
        holds the lengths needed.

    Returns
    -------
    LoweringRun
    """
    run_config = lowering_config(config)
    gains, table = lowering_gains(run_config, mode, schedule)
    result = sim.run_simulation(run_config, gains, gain_table=table)
    band, band_m, crossings = resonance_crossings(run_config, result)
    return LoweringRun(gains_mode=mode, gains=gains, gain_table=table, result=result,
                       windows=length_windows(result, config.lowering.window_m),
                       band_rad_s=band, resonance_band_m=band_m, crossings=crossings)
