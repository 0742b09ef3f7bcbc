"""Cable-tension feedback on the piston reference (thesis section 6.7).

x_d = -z_tip/2 - K_I integral(F_c - F_c0) dt - K_P (F_c - F_c0): when the tension rises the
reference is lowered (cable paid out). The integral acts as a dashpot c = 1/(2 K_I) in series
with the cable spring, so it damps the cable-load mode; with an ideal servo the mode is
critically damped near K_I = w_c/K_c. P control alone leaves that mode *negatively* damped:
the finite stiffness of the P servo lets the cable force move the sheave with a phase lead and
feed energy into the load (the closed-loop pole of the mode lies in the right half-plane; the
drag adds only ~1e-4 of damping), so stiff, short cables resonate (fig. 6.15).

Stability is judged on the closed-loop poles of :func:`analysis.lift.lift_system` with zero
drag (conservative). With K_I > 0 and no drag the loop has one neutral pole at s = 0: it
regulates force, not load position, so a constant offset of the load is undetermined; that
pole is excluded from the test (drag makes it a slow stable pole). On short cables P control
alone is unstable, so K_I has a lower as well as an upper stability limit.

Recommended K_I: the gain that gives the cable-load mode the damping ratio 1/sqrt(2)
(well damped without overdamping it: larger K_I splits the mode into two real poles, one of
which creeps toward s = 0 and lets the load drift), but at most half the upper stability limit
(6 dB of gain margin, as (6.37) for K_p).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq, minimize_scalar

from analysis.lift import (cable_load_mass, cable_load_mode, cable_stiffness, damping_ratio,
                           lift_system)
from analysis.servo import ServoLinearization
from hcctrl.config import Config
from hcctrl.controller import ControllerGains

TARGET_CABLE_MODE_DAMPING = 1.0 / math.sqrt(2.0)
SCHEDULE_LENGTHS_M = (10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 3000.0)
_NEUTRAL_POLE_TOLERANCE = 1e-9  # |s| below this fraction of the fastest pole counts as s = 0


def _system(config, lin, k_p, k_i, k_pt, length_m):
    gains = ControllerGains(kp=k_p, tension_integral_gain=k_i, tension_proportional_gain=k_pt)
    return lift_system(config, lin, gains, length_m=length_m)


def _growth_rate(config, lin, k_p, k_i, k_pt, length_m) -> float:
    """Largest real part of the closed-loop poles except the neutral one [1/s]."""
    poles = np.linalg.eigvals(_system(config, lin, k_p, k_i, k_pt, length_m).A)
    keep = np.abs(poles) > _NEUTRAL_POLE_TOLERANCE * np.max(np.abs(poles))
    return float(np.max(poles[keep].real))


def _mode_damping(config, lin, k_p, k_i, k_pt, length_m) -> float:
    return damping_ratio(cable_load_mode(_system(config, lin, k_p, k_i, k_pt, length_m)))


@dataclass(frozen=True)
class TensionGainPoint:
    """Tension-feedback design at one cable length.

    Attributes
    ----------
    length_m : float
        Cable length L [m].
    omega_c_rad_s : float
        Cable-load frequency sqrt(K_c/M) (6.3) [rad/s].
    integral_gain_lower_limit : float
        Smallest stable K_I [m/(N s)] (0 when P control alone is stable).
    integral_gain_upper_limit : float
        Largest stable K_I [m/(N s)].
    integral_gain_recommended : float
        Recommended K_I [m/(N s)] (module docstring).
    mode_pole_p_only : complex
        Closed-loop pole of the cable-load mode without tension feedback [rad/s].
    mode_damping_p_only : float
        Its damping ratio (negative: unstable, the mode is excited).
    mode_pole_recommended : complex
        The same pole with the recommended K_I [rad/s].
    mode_damping_recommended : float
        Its damping ratio.
    """

    length_m: float
    omega_c_rad_s: float
    integral_gain_lower_limit: float
    integral_gain_upper_limit: float
    integral_gain_recommended: float
    mode_pole_p_only: complex
    mode_damping_p_only: float
    mode_pole_recommended: complex
    mode_damping_recommended: float


def tension_gain_limits(config: Config, lin: ServoLinearization, k_p: float, *,
                        length_m: float, proportional_gain: float = 0.0) -> tuple[float, float]:
    """Lower and upper stability limits of the integral tension gain K_I [m/(N s)].

    Found from the closed-loop poles (rightmost non-neutral pole crossing the imaginary axis),
    bracketed on a doubling grid in units of w_c/K_c and refined by Brent's method.

    Parameters
    ----------
    config : Config
    lin : ServoLinearization
    k_p : float
        Position gain [m/m].
    length_m : float
        Cable length [m].
    proportional_gain : float
        Proportional tension gain K_P [m/N].
    """
    scale = math.sqrt(cable_stiffness(config, length_m) / cable_load_mass(config, length_m)) \
        / cable_stiffness(config, length_m)
    rate = lambda k: _growth_rate(config, lin, k_p, k, proportional_gain, length_m)  # noqa: E731
    grid = scale * 2.0 ** np.arange(-12, 24)
    stable = [rate(k) < 0.0 for k in grid]
    if not any(stable):
        return math.nan, math.nan
    first = stable.index(True)
    lower = 0.0
    if rate(0.0) >= 0.0:
        lo = 0.0 if first == 0 else grid[first - 1]
        lower = brentq(rate, lo, grid[first], rtol=1e-6)
    last = first
    while last + 1 < len(grid) and stable[last + 1]:
        last += 1
    upper = math.inf if last + 1 == len(grid) else brentq(rate, grid[last], grid[last + 1],
                                                          rtol=1e-6)
    return lower, upper


def tension_design_at(config: Config, lin: ServoLinearization, k_p: float, *,
                      length_m: float, proportional_gain: float = 0.0) -> TensionGainPoint:
    """Limits, recommended K_I and the cable-load mode poles at one cable length.

    Parameters
    ----------
    config : Config
    lin : ServoLinearization
    k_p : float
        Position gain [m/m].
    length_m : float
        Cable length [m].
    proportional_gain : float
        Proportional tension gain K_P [m/N].
    """
    lower, upper = tension_gain_limits(config, lin, k_p, length_m=length_m,
                                       proportional_gain=proportional_gain)
    zeta = lambda k: _mode_damping(config, lin, k_p, k, proportional_gain, length_m)  # noqa: E731
    cap = 0.5 * upper
    k_start = max(lower * 1.001, 1e-6 * cap)
    if not (lower < cap):
        recommended = math.nan
    elif zeta(cap) >= TARGET_CABLE_MODE_DAMPING:
        k_hi = k_start
        while zeta(k_hi) < TARGET_CABLE_MODE_DAMPING:
            k_hi *= 2.0
        k_lo = max(k_hi / 2.0, k_start)
        recommended = k_hi if k_lo == k_hi else brentq(
            lambda k: zeta(k) - TARGET_CABLE_MODE_DAMPING, k_lo, min(k_hi, cap), rtol=1e-6)
    else:
        best = minimize_scalar(lambda x: -zeta(math.exp(x)), method="bounded",
                               bounds=(math.log(k_start), math.log(cap)))
        recommended = math.exp(best.x)
    p_only = cable_load_mode(_system(config, lin, k_p, 0.0, proportional_gain, length_m))
    p_rec = (cable_load_mode(_system(config, lin, k_p, recommended, proportional_gain, length_m))
             if np.isfinite(recommended) else complex(math.nan, math.nan))
    omega_c = math.sqrt(cable_stiffness(config, length_m) / cable_load_mass(config, length_m))
    return TensionGainPoint(
        length_m=length_m, omega_c_rad_s=omega_c, integral_gain_lower_limit=lower,
        integral_gain_upper_limit=upper, integral_gain_recommended=recommended,
        mode_pole_p_only=p_only, mode_damping_p_only=damping_ratio(p_only),
        mode_pole_recommended=p_rec,
        mode_damping_recommended=damping_ratio(p_rec) if np.isfinite(recommended) else math.nan)


@dataclass(frozen=True)
class TensionSchedule:
    """Integral tension gain schedule over cable length.

    Attributes
    ----------
    proportional_gain : float
        K_P used throughout [m/N].
    target_damping : float
        Damping ratio the recommended gains aim at for the cable-load mode.
    points : tuple of TensionGainPoint
        One per length, increasing.
    """

    proportional_gain: float
    target_damping: float
    points: tuple[TensionGainPoint, ...]


def tension_gain_schedule(config: Config, lin: ServoLinearization, k_p: float,
                          lengths_m: tuple[float, ...] = SCHEDULE_LENGTHS_M, *,
                          proportional_gain: float = 0.0) -> TensionSchedule:
    """:func:`tension_design_at` over a set of cable lengths (default 10 to 3000 m)."""
    points = tuple(tension_design_at(config, lin, k_p, length_m=float(length),
                                     proportional_gain=proportional_gain)
                   for length in sorted(lengths_m))
    return TensionSchedule(proportional_gain=proportional_gain,
                           target_damping=TARGET_CABLE_MODE_DAMPING, points=points)
