"""Controller gains of the compensator laws (sections 6.5.2 and 6.7).

P position control x_v = K_p (x_d - x_p) toward x_d = -z_tip/2 (6.1), plus cable-tension
feedback on the reference: x_d -= K_I * integral(F_c - F_c0) dt + K_P * (F_c - F_c0), i.e.
x_d = -z_tip/2 - K_I integral(F_c - F_c0) dt - K_P (F_c - F_c0) with K_I, K_P >= 0: a tension
above the static F_c0 lowers the sheave (pays cable out). With this sign the integral term
damps the cable-load mode; with the opposite sign any K_I > 0 destabilises it
(analysis.tension_feedback, tests/test_analysis_tension.py).
Optional velocity feedforward adds K_v x_d' to the spool command, K_v = A_p/K_q, the inverse of
the servo's low-frequency velocity gain (6.33), so that the piston follows the reference
without the velocity lag of the P loop.
The config may say ``kp = "6dB"``; the number behind it, (6.37), comes from the linear
analysis, so the composition layer resolves it and hands the plant plain numbers.

Drift remedy (issue 10, part of the tension feedback whenever K_I or K_P > 0): the force
pushes the piston only where the cable is elastic; the static cable force is the submerged
weight whatever the piston does, so an error dF = F_c0 - F^_c0 in the static force the
controller subtracts is integrated for ever: x_p drifts at K_I dF. Two slow first-order
elements take that authority away below the wave band:

* the static force the controller subtracts is *tracked*, F^_c0' = (F_c - F^_c0)/T_f, starting
  from the value the controller believes (``controller.load_mass_estimate_kg``): the force
  error F_c - F^_c0 is a washout s T_f/(1 + s T_f) of the measured force;
* the integral leaks, I' = (F_c - F^_c0) - I/T_a: a slow position anchor that returns the
  tension shift of the reference, and with it the mean piston, to mid-stroke.

The tension shift is then x_t = -K_I I - K_P (F_c - F^_c0) with
I = s T_f T_a / ((1 + s T_f)(1 + s T_a)) F_c: K_I/s inside the wave band, zero at DC. A step
dF leaves a transient of peak of order K_I dF T/e (T_f = T_a = T; the closed loop adds ~40 %)
and no offset; a slow ramp of the static force (cable weight while paying out) a bounded offset
instead of a drift. The design (analysis.tension_feedback) bounds K_I by that transient.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from hcctrl.config import KP_6DB, Config

# How a lowering takes its tension gains (``hcctrl lower --gains``): the design's schedule
# interpolated in L(t), one length's gains, or none (P control only)
LOWERING_GAIN_MODES = ("scheduled", "fixed", "p-only")
# The thesis's tension feedback knows the static force F_c0 exactly, as config overrides: the
# load-mass estimate without uncertainty (no drift criterion in the design) and, in effect, no
# drift remedy (T_f = T_a = 1e5 s: a plain integral over any run). The report's thesis
# statements and the physics tests of the thesis's tension results run on it.
THESIS_STATIC_FORCE: dict[str, Any] = {"controller.static_force_estimate": "load-mass",
                                       "controller.load_mass_uncertainty": 0.0,
                                       "controller.force_reference_time_s": 1e5,
                                       "controller.integral_leak_time_s": 1e5}
# The controller of a sweep's cells (``hcctrl sweep --gains``): the tension feedback the design
# recommends at each cell's length, or the config's controller as it is
SWEEP_GAIN_MODES = ("recommended", "configured")


@dataclass(frozen=True)
class ControllerGains:
    """Numeric gains of the compensator controller.

    Attributes
    ----------
    kp : float
        Position gain K_p [m of spool per m of piston error].
    tension_integral_gain : float
        K_I [m/(N s)]: reference shift per time-integrated cable-force deviation.
    tension_proportional_gain : float
        K_P [m/N]: reference shift per cable-force deviation.
    force_reference_time_s : float
        T_f [s]: time constant of the low-pass that tracks the static force F^_c0 (drift
        remedy, module docstring); inf = F^_c0 held at the controller's estimate (no tracking).
    integral_leak_time_s : float
        T_a [s]: leak time constant of the force-error integral (the position anchor); inf =
        a pure integrator.
    velocity_feedforward_gain : float
        K_v [m of spool per m/s of reference velocity]; 0 = no feedforward.
    static_force_estimate : str
        Where F^_c0 comes from: ``"measured"`` (the running mean of the measured cable force
        over ``engagement_average_s``, the tension feedback running on it, before it engages)
        or ``"load-mass"``
        (``controller.load_mass_estimate_kg``).
    engagement_average_s : float
        The averaging time of the measured estimate [s].
    """

    kp: float
    tension_integral_gain: float = 0.0
    tension_proportional_gain: float = 0.0
    force_reference_time_s: float = math.inf
    integral_leak_time_s: float = math.inf
    velocity_feedforward_gain: float = 0.0
    static_force_estimate: str = "load-mass"
    engagement_average_s: float = 0.0

    @property
    def has_tension_feedback(self) -> bool:
        """K_I > 0 or K_P > 0."""
        return self.tension_integral_gain > 0.0 or self.tension_proportional_gain > 0.0

    @property
    def force_reference_rate(self) -> float:
        """1/T_f [1/s] (0: no tracking)."""
        return 1.0 / self.force_reference_time_s

    @property
    def integral_leak_rate(self) -> float:
        """1/T_a [1/s] (0: no leak)."""
        return 1.0 / self.integral_leak_time_s


def position_gain(config: Config, kp_6db: float) -> float:
    """K_p [m/m]: ``controller.kp``, or ``kp_6db`` (the 6 dB gain of (6.37), or computed with
    the spool dynamics) when it says ``"6dB"``."""
    c = config.controller
    return kp_6db if c.kp == KP_6DB else float(c.kp)


def velocity_feedforward_gain(config: Config, servo_velocity_gain_1_s: float) -> float:
    """K_v = A_p/K_q [m/(m/s)], the inverse of the servo's velocity gain K_q/A_p, with
    ``controller.velocity_feedforward``; else 0."""
    return 1.0 / servo_velocity_gain_1_s if config.controller.velocity_feedforward else 0.0


def resolve_gains(config: Config, kp_6db: float, servo_velocity_gain_1_s: float, *,
                  tension_gains: tuple[float, float] | None = None,
                  remedy_s: tuple[float, float] | None = None) -> ControllerGains:
    """The config's controller as numbers (the composition is
    :func:`analysis.controller_resolution.resolve_controller`, which supplies the numbers
    that come from the linear design).

    Parameters
    ----------
    config : Config
    kp_6db : float
        The gain for a 6 dB gain margin of this system's P loop ((6.37), or computed
        numerically with the spool dynamics), used when ``controller.kp = "6dB"``.
    servo_velocity_gain_1_s : float
        K_q/A_p of the linearised servo [1/s] (K_v = A_p/K_q with velocity feedforward).
    tension_gains : (float, float), optional
        (K_I, K_P) instead of the configured ones.
    remedy_s : (float, float), optional
        The recommended (T_f, T_a) [s], used for a time constant the config leaves absent;
        required then when the controller has tension feedback.

    Raises
    ------
    ValueError
        Tension feedback with a remedy time constant that is neither configured nor given.
    """
    c = config.controller
    kp = position_gain(config, kp_6db)
    k_v = velocity_feedforward_gain(config, servo_velocity_gain_1_s)
    k_i, k_pt = ((c.tension_integral_gain, c.tension_proportional_gain) if tension_gains is None
                 else tension_gains)
    t_f, t_a = c.force_reference_time_s, c.integral_leak_time_s
    if k_i > 0.0 or k_pt > 0.0:
        if (t_f is None or t_a is None) and remedy_s is None:
            raise ValueError("tension feedback without a configured remedy needs the "
                             "recommended T_f, T_a")
        t_f = remedy_s[0] if t_f is None else t_f
        t_a = remedy_s[1] if t_a is None else t_a
    else:
        t_f = math.inf if t_f is None else t_f
        t_a = math.inf if t_a is None else t_a
    return ControllerGains(kp=kp, tension_integral_gain=k_i, tension_proportional_gain=k_pt,
                           force_reference_time_s=t_f, integral_leak_time_s=t_a,
                           velocity_feedforward_gain=k_v,
                           static_force_estimate=c.static_force_estimate,
                           engagement_average_s=c.engagement_average_s)


@dataclass(frozen=True)
class TensionGainTable:
    """Tension-feedback gains scheduled over cable length (a gain schedule for a lowering).

    The plant interpolates (K_I, K_P) linearly in the current cable length L(t), held constant
    beyond the first and last knot. The integral gain acts on the rate of the integral state
    (the plant integrates K_I(L) (F_c - F_c0)), so a change of gain never steps the reference.

    Attributes
    ----------
    lengths_m : tuple of float
        Knot lengths [m], strictly increasing.
    integral_gains : tuple of float
        K_I at the knots [m/(N s)].
    proportional_gains : tuple of float
        K_P at the knots [m/N].
    """

    lengths_m: tuple[float, ...]
    integral_gains: tuple[float, ...]
    proportional_gains: tuple[float, ...]

    def __post_init__(self) -> None:
        n = len(self.lengths_m)
        if n == 0 or len(self.integral_gains) != n or len(self.proportional_gains) != n:
            raise ValueError("a gain table needs one K_I and one K_P per knot length")
        if any(b <= a for a, b in zip(self.lengths_m, self.lengths_m[1:])):
            raise ValueError(f"knot lengths must increase strictly: {self.lengths_m}")
