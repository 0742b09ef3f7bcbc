"""Cable-tension feedback on the piston reference (thesis section 6.7): limits and design.

x_d = -z_tip/2 - K_I integral(F_c - F_c0) dt - K_P (F_c - F_c0): when the tension rises the
reference is lowered (cable paid out). The integral acts as a dashpot c = 1/(2 K_I) in series
with the cable spring; at wave frequencies F_c ~ M z_lo'', so -K_I integral(F_c) is
load-velocity feedback (skyhook damping of the load) and more K_I means more attenuation, until
the force loop F_c -> x_d -> x_p -> F_c runs out of stability margin (its poles cross the
imaginary axis near the servo's phase crossover, ~120 rad/s for the baseline). P control alone
leaves the cable-load mode *negatively* damped: the finite stiffness of the P servo lets the
cable force move the sheave with a phase lead and feed energy into the load (the closed-loop
pole lies in the right half-plane; the drag adds only ~1e-4 of damping), so stiff, short cables
resonate (fig. 6.15). K_P adds a proportional path to the force loop: the phase lead of the PI
zero K_I/K_P raises the upper K_I limit on stiff (short) cables, where the cable spring seen by
the piston, 4 EA/L, is comparable with the oil spring.

Stability is judged on the closed-loop poles of :func:`analysis.lift.lift_system` with zero
drag (conservative). With K_I > 0 and no drag the loop has one neutral pole at s = 0: it
regulates force, not load position, so a constant offset of the load is undetermined; that
pole is excluded from the test (drag makes it a slow stable pole). On short cables P control
alone is unstable, so K_I has a lower as well as an upper stability limit.

Recommended design (the engineer's objective, :func:`tension_design_at`): K_I, K_P **and the
drift remedy's T_f, T_a** together, maximising the predicted irregular-sea attenuation (std
form, :func:`analysis.transmissibility.predict_irregular_attenuation` with the configured
crane-tip spectrum) over the admissible set of :mod:`analysis.tension_search` (6 dB margins on
both tension gains, cable-load mode damping >= :data:`MIN_CABLE_MODE_DAMPING`, the drift
criterion on the piston and on the load); the method and why it finds the optimum are stated
there. K_P > 0 is recommended only when it raises the predicted attenuation by at least
:data:`MIN_PROPORTIONAL_BENEFIT` over the best integral-only design (a second feedback path
that buys less is not worth its sensitivity to force-sensor noise). When nothing is admissible
the design says so (``status = "infeasible"``), names the binding constraint, recommends no
tension feedback and reports the best design without that constraint.

Drift criterion (issues 10, 14): the static force F^_c0 the controller subtracts is never
exact. With a plain integral an error dF makes the piston drift at K_I dF (:func:`drift_rate`);
the drift remedy of :mod:`hcctrl.controller` (tracked F_c0, leaky integral, part of the loop
analysed here) turns that into a transient. The error the design tolerates
(:func:`drift_loading`):

* ``controller.static_force_estimate = "measured"`` (default): the tension feedback runs from
  t = 0 on the running mean of the measured cable force (:mod:`sim.components.controller`;
  the loop of that averaging is constraint "engagement loop" of :mod:`analysis.tension_search`)
  and engages after ``controller.engagement_average_s`` = T with F^_c0 the mean over T. What
  the remedy's loop inherits is the equivalent step dF_eq of :mod:`analysis.tension_engagement`
  (the estimate's error, and the offset the integral collects while the running mean is
  slower than the remedy), a linear functional of the cable force over [0, T]: its variance is
  int S_F |G|^2 dw with S_F = |F_c/z_tip|^2 S_tip of each design's own loop (the first sample
  F_c(0) counted as a sample of the stationary force: conservative against a start at rest).
  The drift constraints take :data:`ENGAGEMENT_COVERAGE` = 3 standard deviations: the bound
  protects the end stops and the landing, so it should hold for all but about one engagement
  in 370 (Gaussian); the objective one (the expected variance of the run's drift).
* ``"load-mass"``: the step u M_lo g of ``controller.load_mass_uncertainty`` (issue 10).
* in both, during payout F^_c0 follows the configured rope weight; its error
  ``cable.weight_uncertainty`` x (submerged weight per metre) x g x payout speed is a ramp r
  [N/s] after engagement, whose steady offset with the remedy is K_I r T_f T_a (final-value
  theorem).

The piston's excursion must stay below the half stroke less the 3-hour extreme piston travel
z_max/2 of the configured sea and :data:`DRIFT_BAND_FRACTION` of the stroke (no end stop; the
mean piston of a 3-hour window within +-10 % of the stroke), and the load's below
``controller.load_drift_limit_m``.

The search holds the linearised drag at its P-only fixed point (it changes the attenuation by
< 1e-4 for the baseline); the chosen design is then re-evaluated with the drag fixed point of
:mod:`analysis.transmissibility`.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.integrate import simpson
from scipy.optimize import brentq

from analysis.dimensioning_checks import tip_extremes
from analysis.lift import (
    LiftFamily,
    cable_load_mode,
    damping_ratio,
)
from analysis.sea_inputs import tip_heave_spectrum
from analysis.servo import ServoLinearization
from analysis.tension_search import (
    CONSTRAINTS,
    GAIN_MARGIN_FACTOR,
    MIN_CABLE_MODE_DAMPING,
    Candidate,
    DriftLoad,
    TensionSearch,
)
from analysis.transmissibility import (
    AttenuationPrediction,
    noise_weighting,
    predict_irregular_attenuation,
    sensing_correction,
)
from hcctrl.config import Config
from hcctrl.controller import ControllerGains
from hcctrl.dimensioning import G
from hcctrl.errors import ConfigError

__all__ = ["CONSTRAINTS", "GAIN_MARGIN_FACTOR", "MIN_CABLE_MODE_DAMPING"]

MIN_PROPORTIONAL_BENEFIT = 1e-3  # attenuation K_P must add (0.1 percentage point)
SCHEDULE_LENGTHS_M = (10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 3000.0)
DRIFT_BAND_FRACTION = 0.1  # clearance to the end stops, and band of the mean piston [stroke]
DRIFT_RUN_S = 3.0 * 3600.0  # the run over which the extreme wave stroke is taken [s]
ENGAGEMENT_COVERAGE = 3.0  # standard deviations of the measured estimate's error tolerated
_P_ONLY_RATES = (1.0, 0.5)  # r_f, r_a of the (unobservable) remedy states without feedback


def drift_rate(gains: ControllerGains, force_error_N: float) -> float:
    """Piston drift rate of the plain integral (no remedy) on a static-force error [m/s].

    At rest the cable force equals the submerged weight whatever the piston does, so the error
    dF = F_c0 - F^_c0 stays, and x_d (followed by the position loop) moves at -K_I dF.
    """
    return -gains.tension_integral_gain * force_error_N


def drift_allowance(config: Config, tip_spectrum: tuple[np.ndarray, np.ndarray]) -> float:
    """Largest admissible piston excursion [m] (module docstring): half stroke less the
    3-hour extreme piston travel z_max/2 and DRIFT_BAND_FRACTION of the stroke."""
    w, s = tip_spectrum
    three_hours = config.replace(**{"sim.duration_s": DRIFT_RUN_S})
    z_max, _ = tip_extremes(three_hours, simpson(s, x=w), simpson(w ** 2 * s, x=w))
    stroke = config.active.stroke_m
    return 0.5 * stroke - 0.5 * z_max - DRIFT_BAND_FRACTION * stroke


def _p_only(k_p: float, velocity_feedforward_gain: float = 0.0) -> ControllerGains:
    """P control (with the remedy states' rates set: without feedback they are unobservable,
    and distinct rates keep the family's eigenvectors well conditioned)."""
    return ControllerGains(kp=k_p, force_reference_time_s=1.0 / _P_ONLY_RATES[0],
                           integral_leak_time_s=1.0 / _P_ONLY_RATES[1],
                           velocity_feedforward_gain=velocity_feedforward_gain)


def rope_weight_error_rate(config: Config, payout_speed_m_s: float) -> float:
    """The rope-weight error's rate during payout [N/s]: ``cable.weight_uncertainty`` x
    submerged weight per metre x g x |payout speed|."""
    cable = config.cable
    return cable.weight_uncertainty * abs(cable.submerged_weight_kg_m) * G * abs(payout_speed_m_s)


@dataclass(frozen=True)
class DriftLoading:
    """The static-force error the design tolerates (module docstring).

    Attributes
    ----------
    source : str
        ``controller.static_force_estimate``.
    step_N : float
        Error at engagement [N]: u M_lo g, or for "measured" ENGAGEMENT_COVERAGE standard
        deviations of the recommended design's equivalent step (nan before a design: each
        design has its own, :mod:`analysis.tension_engagement`).
    standard_error_N : float
        That standard deviation [N] (nan for "load-mass", and before a design).
    ramp_N_s : float
        Rope-weight error rate during payout [N/s].
    payout_speed_m_s : float
        The payout speed the ramp assumes [m/s].
    """

    source: str
    step_N: float
    standard_error_N: float
    ramp_N_s: float
    payout_speed_m_s: float


def drift_loading(config: Config, payout_speed_m_s: float) -> DriftLoading:
    """:class:`DriftLoading` of the configured estimate, before a design (the measured
    estimate's error is each design's own) with the rope-weight ramp at
    ``payout_speed_m_s``."""
    c = config.controller
    ramp = rope_weight_error_rate(config, payout_speed_m_s)
    if c.static_force_estimate == "measured":
        return DriftLoading("measured", math.nan, math.nan, ramp, payout_speed_m_s)
    return DriftLoading("load-mass", c.load_mass_uncertainty * config.load.mass_kg * G,
                        math.nan, ramp, payout_speed_m_s)


def _drift_load(config: Config, loading: DriftLoading, allowance_m: float) -> DriftLoad:
    """The search's :class:`DriftLoad`: the loading, the bounds, and the run's analysis
    window after engagement (``sim.transient_s`` to ``sim.duration_s``, less t_e)."""
    c, run = config.controller, config.sim
    measured = loading.source == "measured"
    t_e = c.engagement_average_s if measured else 0.0
    window = (run.transient_s, run.duration_s - t_e)
    return DriftLoad(0.0 if measured else loading.step_N, loading.ramp_N_s, allowance_m,
                     c.load_drift_limit_m, averaging_s=t_e, coverage=ENGAGEMENT_COVERAGE,
                     window_s=window if window[1] > window[0] else None)


_BRACKET_BLOCK = 16  # factors per eigenvalue call of the stability-limit bracket


def _growth_rates(family: LiftFamily, q: np.ndarray) -> np.ndarray:
    """Largest real part of the zero-drag closed-loop poles [1/s] of the designs q (..., 4)."""
    theta = np.concatenate([q, np.zeros(q.shape[:-1] + (1,))], axis=-1)
    return np.max(np.linalg.eigvals(family.a_matrix(theta)).real, axis=-1)


def _stable_end(family: LiftFamily, q: np.ndarray, index: int, factors: np.ndarray,
                beyond: float) -> float:
    """The end of the stable interval of coordinate ``index`` of q reached by scaling it with
    the increasing (or decreasing) ``factors``: the first unstable factor brackets it (batched
    eigenvalue calls over blocks of the factors, the next block only while all are stable),
    Brent's method refines it; ``beyond`` when every factor is stable."""
    def rate(v: float) -> float:
        r = q.copy()
        r[index] = v
        return float(_growth_rates(family, r))

    for start in range(0, len(factors), _BRACKET_BLOCK):
        trial = np.repeat(q[None], len(factors[start:start + _BRACKET_BLOCK]), axis=0)
        trial[:, index] *= factors[start:start + _BRACKET_BLOCK]
        unstable = np.flatnonzero(_growth_rates(family, trial) >= 0.0)
        if unstable.size:
            break
    else:
        return beyond
    j = start + unstable[0]
    inner = q[index] * (factors[j - 1] if j > 0 else 1.0)
    outer = q[index] * factors[j]
    return brentq(rate, min(inner, outer), max(inner, outer), rtol=1e-6)


def _stable_component(family: LiftFamily, q: np.ndarray, index: int) -> tuple[float, float]:
    """Ends of the stable interval of coordinate ``index`` (0: K_I, 1: K_P) that contains
    q[index], others held (0 when it reaches zero below 2^-60 of it, inf beyond 2^60)."""
    if q[index] <= 0.0 or _growth_rates(family, q) >= 0.0:
        return math.nan, math.nan
    steps = 2.0 ** (np.arange(1, 241) / 4.0)
    return (_stable_end(family, q, index, 1.0 / steps, 0.0),
            _stable_end(family, q, index, steps, math.inf))


def _least_damped_pole(family: LiftFamily, q: np.ndarray) -> complex:
    poles = np.linalg.eigvals(family.a_matrix(np.append(q, 0.0)))
    return complex(min(poles, key=damping_ratio))


def _k_i_upper_limit(family: LiftFamily) -> float:
    """Upper end of the stable K_I interval without K_P and remedy (the grid's scale)."""
    ref = math.sqrt(family.cable_stiffness_N_m / family.mass_kg) / family.cable_stiffness_N_m
    slow = 1e-5  # 1/T of the remedy: effectively the plain integral
    grid = ref * 2.0 ** np.arange(-16, 24)
    q = np.column_stack([grid, np.zeros_like(grid), np.full_like(grid, slow),
                         np.full_like(grid, 0.97 * slow)])
    stable = np.flatnonzero(_growth_rates(family, q) < 0.0)
    if not stable.size:
        return ref
    last = stable[-1]
    if last + 1 == len(grid):
        return float(grid[-1])
    return brentq(lambda k: float(_growth_rates(family, np.array([k, 0.0, slow, 0.97 * slow]))),
                  grid[last], grid[last + 1], rtol=1e-6)


@dataclass(frozen=True)
class DesignAlternative:
    """A design (K_I, K_P, T_f, T_a) and its predicted attenuation (search drag)."""

    integral_gain: float
    proportional_gain: float
    force_reference_time_s: float
    integral_leak_time_s: float
    attenuation: float

    @staticmethod
    def of(c: Candidate | None) -> "DesignAlternative | None":
        if c is None:
            return None
        return DesignAlternative(c.k_i, c.k_pt, c.t_f, c.t_a, c.attenuation)


@dataclass(frozen=True)
class TensionGainPoint:
    """Tension-feedback design at one cable length.

    Attributes
    ----------
    length_m : float
        Cable length L [m].
    omega_c_rad_s : float
        Cable-load frequency sqrt(K_c/M) (6.3) [rad/s].
    status : str
        ``"ok"``, or ``"infeasible"`` when no design meets every constraint.
    binding_constraint : str or None
        When infeasible: the first of :data:`CONSTRAINTS` that empties the admissible set.
    without_binding : DesignAlternative or None
        When infeasible: the best design of the constraints before the binding one.
    integral_gain_lower_limit, integral_gain_upper_limit : float
        Ends of the stable K_I interval [m/(N s)] containing the recommended K_I (the
        recommended K_P, T_f, T_a held; 0: it reaches K_I = 0); nan without tension feedback.
    integral_gain_recommended : float
        Recommended K_I [m/(N s)] (0 when infeasible: no tension feedback).
    proportional_gain_recommended : float
        Recommended K_P [m/N] (0 where integral feedback alone suffices, or infeasible).
    proportional_gain_upper_limit : float
        Upper end of the stable K_P interval [m/N] at the recommended K_I, T_f, T_a (nan when
        K_P = 0).
    force_reference_time_s, integral_leak_time_s : float
        The recommended (or the fixed) drift remedy T_f, T_a [s] (inf without feedback).
    mode_pole_p_only, mode_pole_recommended : complex
        Cable-load mode pole with P control only / the recommended design [rad/s].
    mode_damping_p_only, mode_damping_recommended, mode_damping_integral_only : float
        Their damping ratios (negative: unstable), and that of the best integral-only design.
    least_damped_pole_recommended : complex
        The least-damped closed-loop pole of the recommended design [rad/s].
    engagement_damping_recommended : float
        The least cable-load mode damping ratio of the recommended design's loop during the
        engagement's averaging (constraint "engagement loop"; inf without an averaging, nan
        when infeasible).
    attenuation_p_only, attenuation_recommended : AttenuationPrediction
        Std-form irregular prediction without / with the recommended design (drag fixed
        point); with the design, what the run measures: the wave band and the engagement's
        drift over the run's analysis window.
    attenuation_wave_band : float
        The recommended design's prediction of the wave band alone.
    drift_std_m : float
        Std of the load's drift after engagement over the analysis window [m] (search).
    attenuation_integral_only : float
        Std-form prediction of the best integral-only design (search drag; nan if none).
    integral_gain_integral_only : float
        Its K_I [m/(N s)] (nan if none).
    drift : DriftLoading
        The static-force error tolerated.
    drift_allowance_m, drift_peak_m : float
        Piston: the admissible excursion and the recommended design's [m].
    load_drift_limit_m, load_drift_peak_m : float
        Load: the admissible excursion and the recommended design's [m].
    drift_rate_without_remedy_m_s : float
        K_I dF: the drift of the recommended K_I without the remedy [m/s].
    attenuation_without_remedy : float
        Std-form prediction of the recommended gains with an exact, fixed F_c0 and a pure
        integral (search drag); minus ``attenuation_recommended`` it is the remedy's cost.
    grid_points : int
        Points of the search grid evaluated.
    """

    length_m: float
    omega_c_rad_s: float
    status: str
    binding_constraint: str | None
    without_binding: DesignAlternative | None
    integral_gain_lower_limit: float
    integral_gain_upper_limit: float
    integral_gain_recommended: float
    proportional_gain_recommended: float
    proportional_gain_upper_limit: float
    force_reference_time_s: float
    integral_leak_time_s: float
    mode_pole_p_only: complex
    mode_damping_p_only: float
    mode_pole_recommended: complex
    mode_damping_recommended: float
    mode_damping_integral_only: float
    least_damped_pole_recommended: complex
    engagement_damping_recommended: float
    attenuation_p_only: AttenuationPrediction
    attenuation_recommended: AttenuationPrediction
    attenuation_wave_band: float
    drift_std_m: float
    attenuation_integral_only: float
    integral_gain_integral_only: float
    drift: DriftLoading
    drift_allowance_m: float
    drift_peak_m: float
    load_drift_limit_m: float
    load_drift_peak_m: float
    drift_rate_without_remedy_m_s: float
    attenuation_without_remedy: float
    grid_points: int

    @property
    def gains(self) -> tuple[float, float]:
        """(K_I [m/(N s)], K_P [m/N]) recommended at this length."""
        return self.integral_gain_recommended, self.proportional_gain_recommended

    @property
    def remedy_s(self) -> tuple[float, float]:
        """(T_f, T_a) [s] recommended at this length."""
        return self.force_reference_time_s, self.integral_leak_time_s

    def to_json_dict(self) -> dict[str, Any]:
        """The design's tension keys: ``hcctrl design --json`` and one row of every
        serialised schedule (``design --schedule``, ``summary.json``)."""
        alt = self.without_binding
        return {
            "length_m": self.length_m,
            "omega_c_rad_s": self.omega_c_rad_s,
            "tension_design_status": self.status,
            "binding_constraint": self.binding_constraint,
            "tension_integral_gain_without_binding": None if alt is None else alt.integral_gain,
            "tension_proportional_gain_without_binding":
                None if alt is None else alt.proportional_gain,
            "force_reference_time_s_without_binding":
                None if alt is None else alt.force_reference_time_s,
            "integral_leak_time_s_without_binding":
                None if alt is None else alt.integral_leak_time_s,
            "predicted_attenuation_irregular_without_binding":
                None if alt is None else alt.attenuation,
            "tension_integral_gain_lower_limit": self.integral_gain_lower_limit,
            "tension_integral_gain_limit": self.integral_gain_upper_limit,
            "tension_integral_gain_recommended": self.integral_gain_recommended,
            "tension_proportional_gain_recommended": self.proportional_gain_recommended,
            "tension_proportional_gain_limit": self.proportional_gain_upper_limit,
            "force_reference_time_s_recommended": self.force_reference_time_s,
            "integral_leak_time_s_recommended": self.integral_leak_time_s,
            "predicted_attenuation_irregular_p_only": self.attenuation_p_only.attenuation,
            "predicted_attenuation_irregular_recommended":
                self.attenuation_recommended.attenuation,
            "predicted_attenuation_irregular_wave_band": self.attenuation_wave_band,
            "engagement_drift_std_m": self.drift_std_m,
            "predicted_attenuation_irregular_integral_only": self.attenuation_integral_only,
            "tension_integral_gain_integral_only": self.integral_gain_integral_only,
            "cable_mode_pole_p_only": [self.mode_pole_p_only.real, self.mode_pole_p_only.imag],
            "cable_mode_damping_ratio_p_only": self.mode_damping_p_only,
            "cable_mode_pole_recommended": [self.mode_pole_recommended.real,
                                            self.mode_pole_recommended.imag],
            "cable_mode_damping_ratio_recommended": self.mode_damping_recommended,
            "least_damped_pole_recommended": [self.least_damped_pole_recommended.real,
                                              self.least_damped_pole_recommended.imag],
            "engagement_loop_damping_ratio_recommended": self.engagement_damping_recommended,
            "static_force_estimate": self.drift.source,
            "static_force_error_N": self.drift.step_N,
            "static_force_standard_error_N": self.drift.standard_error_N,
            "rope_weight_error_rate_N_s": self.drift.ramp_N_s,
            "payout_speed_m_s": self.drift.payout_speed_m_s,
            "drift_allowance_m": self.drift_allowance_m,
            "drift_peak_m": self.drift_peak_m,
            "load_drift_limit_m": self.load_drift_limit_m,
            "load_drift_peak_m": self.load_drift_peak_m,
            "drift_rate_without_remedy_m_s": self.drift_rate_without_remedy_m_s,
            "predicted_attenuation_irregular_without_remedy": self.attenuation_without_remedy,
        }


def tension_design_at(config: Config, lin: ServoLinearization, k_p: float, *,
                      length_m: float, proportional_gain: float | None = None,
                      tip_spectrum: tuple[np.ndarray, np.ndarray] | None = None,
                      payout_speed_m_s: float | None = None,
                      velocity_feedforward_gain: float = 0.0,
                      fixed: dict[str, float] | None = None,
                      loading: DriftLoading | None = None) -> TensionGainPoint:
    """The best admissible tension design (K_I, K_P, T_f, T_a) at one cable length.

    Criterion and method: module docstring and :mod:`analysis.tension_search`. Configured
    ``controller.force_reference_time_s`` / ``integral_leak_time_s`` are held (overrides);
    absent, they are designed.

    Parameters
    ----------
    config : Config
    lin : ServoLinearization
    k_p : float
        Position gain [m/m] (the resolved one: with the spool dynamics when configured).
    length_m : float
        Cable length [m].
    proportional_gain : float, optional
        Hold K_P [m/N] at this value instead of recommending it.
    tip_spectrum : (ndarray, ndarray), optional
        Crane-tip heave spectrum (omega [rad/s], S_tip [m^2 s/rad]); defaults to
        :func:`analysis.sea_inputs.tip_heave_spectrum` of the config.
    payout_speed_m_s : float, optional
        Payout speed of the rope-weight ramp [m/s]; defaults to ``winch.speed_m_s``.
    velocity_feedforward_gain : float
        K_v of the resolved controller (part of the sensed response).
    fixed : dict, optional
        Further coordinates held (``"k_i"``, ``"k_pt"``, ``"t_f"``, ``"t_a"``).
    loading : DriftLoading, optional
        The static-force error to tolerate; default the configured estimate engaged at this
        length (:func:`drift_loading`).
    """
    w, s = tip_heave_spectrum(config) if tip_spectrum is None else tip_spectrum
    c = config.controller
    speed = config.winch.speed_m_s if payout_speed_m_s is None else payout_speed_m_s
    family = LiftFamily(config, lin, k_p, length_m)
    base = ControllerGains(kp=k_p, velocity_feedforward_gain=velocity_feedforward_gain)
    p_only_gains = _p_only(k_p, velocity_feedforward_gain)
    p_only = predict_irregular_attenuation(config, lin, p_only_gains, w, s, family=family)
    if loading is None:
        loading = drift_loading(config, speed)
    allowance = drift_allowance(config, (w, s))
    hold = dict(fixed or {})
    if c.force_reference_time_s is not None:
        hold.setdefault("t_f", c.force_reference_time_s)
    if c.integral_leak_time_s is not None:
        hold.setdefault("t_a", c.integral_leak_time_s)
    if proportional_gain is not None:
        hold["k_pt"] = proportional_gain
    search = TensionSearch(family, p_only.drag_N_s_m, w, s, sensing_correction(config, base, w),
                           noise_weighting(config, base), _k_i_upper_limit(family),
                           _drift_load(config, loading, allowance), fixed=hold)
    result = search.search()
    best, integral = result.best, result.best_integral_only
    if best is not None and integral is not None and best.k_pt > 0.0 \
            and best.attenuation < integral.attenuation + MIN_PROPORTIONAL_BENEFIT \
            and proportional_gain is None:
        best = integral
    p_mode = cable_load_mode(family.system(p_only_gains))
    omega_c = math.sqrt(family.cable_stiffness_N_m / family.mass_kg)
    common = dict(
        length_m=float(length_m), omega_c_rad_s=omega_c, mode_pole_p_only=p_mode,
        mode_damping_p_only=damping_ratio(p_mode), attenuation_p_only=p_only,
        attenuation_integral_only=math.nan if integral is None else integral.attenuation,
        integral_gain_integral_only=math.nan if integral is None else integral.k_i,
        mode_damping_integral_only=math.nan if integral is None else integral.mode_damping,
        drift_allowance_m=allowance, load_drift_limit_m=c.load_drift_limit_m,
        grid_points=result.grid_points)
    if best is None:
        nan_pole = complex(math.nan, math.nan)
        return TensionGainPoint(
            status="infeasible", binding_constraint=result.binding_constraint,
            without_binding=DesignAlternative.of(result.best_without_binding),
            integral_gain_lower_limit=math.nan, integral_gain_upper_limit=math.nan,
            integral_gain_recommended=0.0, proportional_gain_recommended=0.0,
            proportional_gain_upper_limit=math.nan, force_reference_time_s=math.inf,
            integral_leak_time_s=math.inf, mode_pole_recommended=p_mode,
            mode_damping_recommended=damping_ratio(p_mode), least_damped_pole_recommended=nan_pole,
            engagement_damping_recommended=math.nan,
            attenuation_recommended=p_only, attenuation_wave_band=p_only.attenuation,
            drift_std_m=0.0, drift=loading, drift_peak_m=0.0, load_drift_peak_m=0.0,
            drift_rate_without_remedy_m_s=0.0, attenuation_without_remedy=p_only.attenuation,
            **common)
    gains = ControllerGains(kp=k_p, tension_integral_gain=best.k_i,
                            tension_proportional_gain=best.k_pt,
                            force_reference_time_s=best.t_f, integral_leak_time_s=best.t_a,
                            velocity_feedforward_gain=velocity_feedforward_gain)
    wave_band = predict_irregular_attenuation(config, lin, gains, w, s, family=family)
    # what the run measures: the wave band and the engagement's drift over the window
    ratio = math.hypot(wave_band.heave_ratio, best.drift_std_m / math.sqrt(search.m0))
    recommended = dataclasses.replace(wave_band, attenuation=1.0 - ratio, heave_ratio=ratio)
    if loading.source == "measured":
        loading = dataclasses.replace(loading, step_N=ENGAGEMENT_COVERAGE * best.estimate_std_N,
                                      standard_error_N=best.estimate_std_N)
    q = search.q_of(best.k_i, best.k_pt, best.t_f, best.t_a)
    lower, upper = _stable_component(family, q, 0)
    kpt_upper = _stable_component(family, q, 1)[1] if best.k_pt > 0.0 else math.nan
    mode = cable_load_mode(family.system(gains))
    plain = search.q_of(best.k_i, best.k_pt, 1e12, 1e12)  # the plain integral, exact F_c0
    without = float(search.wave_attenuation(plain[None])[0])
    return TensionGainPoint(
        status="ok", binding_constraint=None, without_binding=None,
        integral_gain_lower_limit=lower, integral_gain_upper_limit=upper,
        integral_gain_recommended=best.k_i, proportional_gain_recommended=best.k_pt,
        proportional_gain_upper_limit=kpt_upper, force_reference_time_s=best.t_f,
        integral_leak_time_s=best.t_a, mode_pole_recommended=mode,
        mode_damping_recommended=damping_ratio(mode),
        least_damped_pole_recommended=_least_damped_pole(family, q),
        engagement_damping_recommended=best.engagement_damping,
        attenuation_recommended=recommended, attenuation_wave_band=wave_band.attenuation,
        drift_std_m=best.drift_std_m, drift=loading, drift_peak_m=best.piston_peak_m,
        load_drift_peak_m=best.load_peak_m,
        drift_rate_without_remedy_m_s=drift_rate(gains, loading.step_N),
        attenuation_without_remedy=without, **common)


@dataclass(frozen=True)
class TensionSchedule:
    """Tension design scheduled over cable length.

    Attributes
    ----------
    proportional_gain : float
        K_P held fixed [m/N], or nan when K_P is recommended per length.
    target_damping : float
        Minimum cable-load mode damping ratio the recommended gains respect.
    points : tuple of TensionGainPoint
        One per length, increasing.
    """

    proportional_gain: float
    target_damping: float
    points: tuple[TensionGainPoint, ...]

    def point(self, length_m: float) -> TensionGainPoint:
        """The design at a scheduled length.

        Raises
        ------
        ConfigError
            When ``length_m`` is not one of the scheduled lengths.
        """
        for point in self.points:
            if math.isclose(point.length_m, length_m, rel_tol=1e-9):
                return point
        raise ConfigError("cable.length_m", length_m,
                          "one of the scheduled lengths "
                          + ", ".join(f"{p.length_m:g}" for p in self.points))

    def recommended_gains(self, length_m: float) -> tuple[float, float]:
        """(K_I [m/(N s)], K_P [m/N]) recommended at a scheduled length."""
        return self.point(length_m).gains

    def rows(self) -> list[dict[str, Any]]:
        """One :meth:`TensionGainPoint.to_json_dict` per length: the one serialisation of a
        schedule row."""
        return [p.to_json_dict() for p in self.points]


def tension_gain_schedule(config: Config, lin: ServoLinearization, k_p: float,
                          lengths_m: tuple[float, ...] = SCHEDULE_LENGTHS_M, *,
                          proportional_gain: float | None = None,
                          velocity_feedforward_gain: float = 0.0) -> TensionSchedule:
    """The tension design a lowering of ``[lowering]`` uses at a set of cable lengths (default
    10 to 3000 m).

    The static-force error is the lowering's: the rope-weight ramp at ``lowering.speed_m_s``,
    and the estimate's error (load-mass: the step; measured: each length's design's own
    equivalent step, as if engaged there: the loop that runs at the start length is the one
    designed for it). The plant takes one drift remedy per
    run, so T_f and T_a are designed with K_I, K_P at the start length (where the tension
    feedback engages) and held there at the other lengths, whose K_I, K_P are designed for
    them (configured T_f, T_a override both). ``proportional_gain=None`` recommends K_P per
    length; a number holds it fixed.
    """
    spectrum = tip_heave_spectrum(config)
    loading = drift_loading(config, config.lowering.speed_m_s)

    def design(length: float, fixed: dict[str, float] | None = None) -> TensionGainPoint:
        return tension_design_at(config, lin, k_p, length_m=float(length),
                                 proportional_gain=proportional_gain, tip_spectrum=spectrum,
                                 velocity_feedforward_gain=velocity_feedforward_gain,
                                 fixed=fixed, loading=loading)

    start = config.lowering.start_length_m
    engaged = design(start)
    remedy = None
    if engaged.status == "ok":
        remedy = {"t_f": engaged.force_reference_time_s, "t_a": engaged.integral_leak_time_s}
    points = tuple(engaged if math.isclose(length, start, rel_tol=1e-9) else
                   design(length, remedy) for length in sorted(lengths_m))
    return TensionSchedule(
        proportional_gain=math.nan if proportional_gain is None else proportional_gain,
        target_damping=MIN_CABLE_MODE_DAMPING, points=points)


def tension_gain_limits(config: Config, lin: ServoLinearization, k_p: float, *,
                        length_m: float, proportional_gain: float = 0.0,
                        remedy_s: tuple[float, float] = (math.inf, math.inf)
                        ) -> tuple[float, float]:
    """Lower and upper stability limits of the integral tension gain K_I [m/(N s)] (the
    stable interval from the smallest stable K_I up), at K_P and the remedy (T_f, T_a).

    Found from the closed-loop poles (rightmost pole crossing the imaginary axis), bracketed on
    a doubling grid and refined by Brent's method.
    """
    family = LiftFamily(config, lin, k_p, length_m)
    r = [0.0 if math.isinf(t) else 1.0 / t for t in remedy_s]
    ref = math.sqrt(family.cable_stiffness_N_m / family.mass_kg) / family.cable_stiffness_N_m
    grid = ref * 2.0 ** np.arange(-16, 24)

    def rate(k: float) -> float:
        poles = np.linalg.eigvals(family.a_matrix(np.array([k, proportional_gain, *r, 0.0])))
        keep = np.abs(poles) > 1e-9 * np.max(np.abs(poles))  # the neutral pole of K_I, T = inf
        return float(np.max(poles[keep].real))

    stable = [rate(k) < 0.0 for k in grid]
    if not any(stable):
        return math.nan, math.nan
    first = stable.index(True)
    lower = 0.0 if rate(0.0) < 0.0 else brentq(rate, grid[first - 1] if first else 0.0,
                                               grid[first], rtol=1e-6)
    last = first
    while last + 1 < len(grid) and stable[last + 1]:
        last += 1
    upper = math.inf if last + 1 == len(grid) else brentq(rate, grid[last], grid[last + 1],
                                                          rtol=1e-6)
    return lower, upper
