"""Proportional position control of the servo: limits, margins and poles (thesis 6.36-6.37).

The P law x_v = K_p (x_d - x_p) closes the loop L(s) = K_p G_v(s) around the servo
transfer function G_v = x_p/x_v of (6.33). For that third-order loop the Nyquist criterion
gives the stability limit (6.36) and the 6 dB gain (6.37) in closed form; margins, crossovers,
closed-loop poles and bandwidth are computed by python-control for any K_p. The stability limit
is also found independently, from the closed-loop poles of the full linear model
(6.30)-(6.32), see :func:`stability_limit_from_poles`. With second-order spool dynamics in the
loop, L(s) = K_p S(s) G_v(s) is of fifth order and (6.37) no longer holds: the gain for a 6 dB
margin is computed from python-control's margins (:func:`proportional_gain_for_margin_numeric`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import control as ct
import numpy as np
from scipy.optimize import brentq

from analysis.servo import (
    ServoLinearization,
    command_to_piston_tf,
    linearize_servo,
    servo_state_space,
    spool_tf,
)
from hcctrl.config import Config
from hcctrl.errors import ConfigError

BRACKET_STEPS = 60  # halvings / doublings of the gain bracket of stability_limit_from_poles


def proportional_gain_limit(lin: ServoLinearization) -> float:
    """Largest stable K_p of the (6.33) loop, K_p = 2 (A_p/K_q) zeta_h omega_h, (6.36) [m/m]."""
    return 2.0 * lin.piston_area_m2 / lin.K_q_m2_s * lin.zeta_h * lin.omega_h_rad_s


def proportional_gain_for_margin(lin: ServoLinearization) -> float:
    """K_p giving a 6 dB gain margin, K_p = (A_p/K_q) zeta_h omega_h, (6.37) [m/m]."""
    return lin.piston_area_m2 / lin.K_q_m2_s * lin.zeta_h * lin.omega_h_rad_s


GAIN_MARGIN_6DB = 2.0  # the "6 dB" of (6.37): K_p at half the stability limit


def proportional_gain_for_margin_numeric(lin: ServoLinearization,
                                         spool: ct.TransferFunction | None) -> float:
    """K_p giving a gain margin of 2 (6 dB, as (6.37)) to K_p S(s) G_v(s) [m/m].

    The loop is linear in K_p, so the gain margin of the unit-gain loop (python-control's
    :func:`control.stability_margins`, polynomial method) divided by 2 is the gain. Without
    spool dynamics it reproduces (6.37).

    Parameters
    ----------
    lin : ServoLinearization
    spool : control.TransferFunction or None
        Spool dynamics :func:`analysis.servo.spool_tf` (None = instantaneous).
    """
    gm = ct.stability_margins(command_to_piston_tf(lin, spool), method="poly")[0]
    return float(gm) / GAIN_MARGIN_6DB


def proportional_gain_6db(config: Config) -> float:
    """The gain used to resolve ``controller.kp = "6dB"`` [m of spool / m of piston].

    (6.37) with the instantaneous spool; with spool dynamics the gain that gives the same 6 dB
    margin to the loop that includes them, computed numerically. Linearised at
    :func:`analysis.servo.default_operating_point`.

    Parameters
    ----------
    config : Config

    Returns
    -------
    float
    """
    lin = linearize_servo(config)
    spool = spool_tf(config)
    if spool is None:
        return proportional_gain_for_margin(lin)
    return proportional_gain_for_margin_numeric(lin, spool)


def _max_real_closed_loop_pole(lin: ServoLinearization, k_p: float) -> float:
    plant = servo_state_space(lin)[0, 0]  # x_v -> x_p of (6.30)-(6.32)
    return float(np.max(ct.feedback(k_p * plant, 1).poles().real))


def stability_limit_from_poles(lin: ServoLinearization) -> float:
    """Largest stable K_p found from the closed-loop poles of the model (6.30)-(6.32) [m/m].

    Independent of (6.36): the gain where the rightmost closed-loop pole of the full linear
    model (which keeps the term B_p K_ce / A_p^2 that (6.33) drops) crosses the imaginary axis,
    bracketed by doubling from a gain with a 1 rad/s velocity loop and refined by Brent's method.
    The bracket search stops after ``BRACKET_STEPS`` halvings or doublings (a factor 2^60 ~ 1e18
    either way).

    Raises
    ------
    ConfigError
        No crossing in that range: no small gain is stable, or no large gain unstable (only
        for a model far outside any real servo, e.g. an absurd valve leakage).
    """
    k_lo = 1.0 / lin.velocity_gain_1_s
    for _ in range(BRACKET_STEPS):
        if _max_real_closed_loop_pole(lin, k_lo) < 0.0:
            break
        k_lo /= 2.0
    else:
        _no_crossing(lin, f"expected a servo that a small gain stabilises: no gain down to "
                     f"K_p = {k_lo:.3g} m/m gives a stable closed loop")
    k_hi = 2.0 * k_lo
    for _ in range(BRACKET_STEPS):
        if _max_real_closed_loop_pole(lin, k_hi) >= 0.0:
            break
        k_lo, k_hi = k_hi, 2.0 * k_hi
    else:
        _no_crossing(lin, f"expected a servo whose P loop turns unstable at some gain: every "
                     f"gain up to K_p = {k_hi:.3g} m/m gives a stable closed loop")
    return brentq(lambda k: _max_real_closed_loop_pole(lin, k), k_lo, k_hi, xtol=1e-12 * k_hi,
                  rtol=1e-12)


def _no_crossing(lin: ServoLinearization, allowed: str) -> None:
    raise ConfigError("valve", f"zeta_h = {lin.zeta_h:.3g}, K_ce = {lin.K_ce_m3_s_Pa:.3g} "
                      "m3/(s Pa)", f"{allowed} in the model (6.30)-(6.32); check "
                      "valve.internal_leakage_m3_s_Pa, valve.external_leakage_m3_s_Pa and "
                      "active.damping_ratio")


@dataclass(frozen=True, eq=False)
class ProportionalLoop:
    """The P position loop L(s) = K_p x_p/x_v of (6.33) and its closed loop x_p/x_d.

    Attributes
    ----------
    K_p : float
        Proportional gain [m/m].
    loop : control.TransferFunction
        Open loop x_d -> x_p (error to piston position).
    closed_loop : control.TransferFunction
        x_p/x_d = L/(1 + L).
    gain_margin : float
        Gain margin as a ratio (python-control's convention); inf if none.
    gain_margin_dB : float
        20 log10(gain_margin) [dB].
    phase_margin_deg : float
        [deg].
    phase_crossover_rad_s : float
        Frequency where the loop phase is -180 deg [rad/s] (omega_h for (6.33)).
    gain_crossover_rad_s : float
        Frequency where |L| = 1 [rad/s].
    closed_loop_poles : ndarray of complex
        Poles of x_p/x_d [rad/s].
    bandwidth_rad_s : float
        -3 dB bandwidth of x_p/x_d [rad/s].
    stable : bool
        All closed-loop poles in the open left half-plane.
    """

    K_p: float
    loop: ct.TransferFunction
    closed_loop: ct.TransferFunction
    gain_margin: float
    gain_margin_dB: float
    phase_margin_deg: float
    phase_crossover_rad_s: float
    gain_crossover_rad_s: float
    closed_loop_poles: np.ndarray
    bandwidth_rad_s: float
    stable: bool


def _loop_and_margins(lin: ServoLinearization, k_p: float, spool: ct.TransferFunction | None):
    """The P loop, its closed loop, (GM, PM, w_pc, w_gc) of :func:`control.stability_margins`
    (polynomial method) and the closed-loop poles."""
    loop = ct.tf(k_p * command_to_piston_tf(lin, spool), inputs="e", outputs="x_p",
                 name="P_loop")
    gm, pm, _, wpc, wgc, _ = ct.stability_margins(loop, method="poly")
    closed = ct.feedback(loop, 1)
    return loop, closed, (gm, pm, wpc, wgc), closed.poles()


def loop_margins(lin: ServoLinearization, k_p: float,
                 spool: ct.TransferFunction | None = None) -> tuple[float, float, np.ndarray]:
    """(gain margin [dB], phase margin [deg], closed-loop poles) of the P loop: the part of
    :func:`proportional_loop` that a check at many points needs (no bandwidth search)."""
    _, _, (gm, pm, _, _), poles = _loop_and_margins(lin, k_p, spool)
    return (20.0 * math.log10(gm) if np.isfinite(gm) else math.inf), float(pm), poles


def proportional_loop(lin: ServoLinearization, k_p: float,
                      spool: ct.TransferFunction | None = None) -> ProportionalLoop:
    """Margins, crossovers, poles and bandwidth of the P loop for any K_p.

    Margins come from :func:`control.stability_margins` with the polynomial method (exact
    for the lightly damped hydraulic resonance, unlike a frequency grid).

    Parameters
    ----------
    lin : ServoLinearization
    k_p : float
        Proportional gain [m/m], > 0.
    spool : control.TransferFunction, optional
        Spool dynamics in the loop (:func:`analysis.servo.spool_tf`); None = instantaneous.
    """
    loop, closed, (gm, pm, wpc, wgc), poles = _loop_and_margins(lin, k_p, spool)
    stable = bool(np.all(poles.real < 0.0))
    return ProportionalLoop(
        K_p=k_p, loop=loop, closed_loop=closed, gain_margin=float(gm),
        gain_margin_dB=20.0 * math.log10(gm) if np.isfinite(gm) else math.inf,
        phase_margin_deg=float(pm), phase_crossover_rad_s=float(wpc),
        gain_crossover_rad_s=float(wgc), closed_loop_poles=poles,
        bandwidth_rad_s=float(ct.bandwidth(closed)) if stable else math.nan, stable=stable)
