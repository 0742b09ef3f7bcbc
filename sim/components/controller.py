"""Compensator control law: P position control toward x_d = -z_meas/2 (6.1) with cable-tension
feedback on the reference (section 6.7), optional velocity feedforward K_v x_d' and delay
compensation of the measured heave (first-order prediction z + tau z'), and the sheave
feedforward of the cable's elastic stretch under the set point's drag and inertia along the
winch's payout (:func:`stretch_feedforward`).

:func:`control_law` is the controller's block in :func:`sim.plant.evaluate`: measured heave and
cable force in, spool command out; it integrates the tension feedback's two states (the
integral term and the tracked static force of the drift remedy, :mod:`hcctrl.controller`).

Engagement phase (``controller.static_force_estimate = "measured"``, :mod:`sim.engagement`):
the tension feedback runs from t = 0, so the loop of the averaging is the damped one the design
checks (a P-only phase leaves the cable-load mode of short cables growing). Until t_e its
F^_c0 is the running mean of the measured cable force less the payout part of its set point:
the tracked static force F^ starts at the first sample F_c(0) and follows
F^' = (F_c - F_set) / max(t, T_0), T_0 = min(T_f, t_e) (:func:`running_mean_rate`): the
remedy's tracking for t < T_0, then the rate 1/t of a cumulative mean, so that F^(t_e) is the
mean over [0, t_e] (the first T_0 weighted exponentially). :func:`engage` ends the averaging:
from t_e the remedy tracks at 1/T_f. Nothing jumps at t_e (the reference shift and both
tension states are continuous): only the rate of F^ changes.

The controller's data is declared in :data:`CONTROLLER`.
"""

from __future__ import annotations

import numpy as np

from hcctrl.controller import ControllerGains
from hcctrl.dimensioning import static_cable_force
from sim.compiled import jit_entry, jit_inline, jit_internal
from sim.components.mechanics import Cable, morison_drag
from sim.declaration import Declaration, OperatingPoint, state
from sim.equilibrium import controller_static_force, rope_weight_estimate
from sim.records import real, switch


@jit_internal
def predicted_heave(z: float, z_dot: float, z_ddot: float,
                    horizon_s: float) -> tuple[float, float]:
    """Heave predicted ``horizon_s`` ahead, z + h z', and its derivative z' + h z'' [m, m/s].

    The delay compensation: the first-order Taylor series of z(t + h), i.e. the lead
    (1 + s h) on the measured heave, which cancels e^{-s tau} to O((w tau)^2) and amplifies
    the measurement noise by |1 + j w h| (h = 0: no prediction).
    """
    return z + horizon_s * z_dot, z_dot + horizon_s * z_ddot


@jit_internal
def piston_reference(tip_heave_m: float, force_error_N: float, integral_shift_m: float,
                     proportional_gain: float) -> float:
    """x_d = -z_tip/2 - int K_I (F_c - F_c0) dt - K_P (F_c - F_c0) [m].

    The tension terms lower the cable top while the cable is tighter than static (z up): the
    compensator then acts as a damper in series with the cable spring and takes energy out of
    the cable-load mode (the opposite sign would pump energy into it). The integral term
    ``integral_shift_m`` is the integral of K_I (F_c - F_c0) (:func:`integral_shift_rate`), not
    K_I times the integral of the error: a scheduled K_I(L) then changes the rate of the
    shift, never the shift itself (bumpless gain changes); for a constant K_I both are equal.
    """
    return -0.5 * tip_heave_m - integral_shift_m - proportional_gain * force_error_N


@jit_internal
def integral_shift_rate(force_error_N: float, integral_gain: float, integral_shift_m: float,
                        leak_rate_1_s: float) -> float:
    """d/dt of the integral term of :func:`piston_reference` [m/s]: K_I (F_c - F_set) less the
    leak of the drift remedy's position anchor, shift / T_a (:mod:`hcctrl.controller`); for a
    constant K_I this is K_I times the leaky integral I' = (F_c - F_set) - I/T_a."""
    return integral_gain * force_error_N - leak_rate_1_s * integral_shift_m


@jit_entry
def gains_at(length_m: float, tension: np.record) -> tuple[float, float]:
    """(K_I [m/(N s)], K_P [m/N]) at cable length ``length_m`` from a
    :data:`sim.layout.TENSION_GAINS` record: interpolated linearly between the knots,
    constant beyond the end knots.

    Written out rather than two ``np.interp`` calls: one knot search serves both gains and
    nothing is allocated in the right-hand side.
    """
    lengths_m = tension.lengths_m
    integral_gains, proportional_gains = tension.integral_gains, tension.proportional_gains
    if length_m <= lengths_m[0]:
        return integral_gains[0], proportional_gains[0]
    last = tension.knots - 1
    if length_m >= lengths_m[last]:
        return integral_gains[last], proportional_gains[last]
    j = 1
    while lengths_m[j] < length_m:
        j += 1
    w = (length_m - lengths_m[j - 1]) / (lengths_m[j] - lengths_m[j - 1])
    return (integral_gains[j - 1] + w * (integral_gains[j] - integral_gains[j - 1]),
            proportional_gains[j - 1] + w * (proportional_gains[j] - proportional_gains[j - 1]))


@jit_internal
def payout_dynamic_force(payout_m: float, payout_speed_m_s: float, payout_accel_m_s2: float,
                         p: np.record) -> float:
    """The part of the set point the winch's motion adds to the static force [N]: the drag
    (6.5) at the load's quasi-static speed and the inertia of the load and the lumped cable
    at its quasi-static acceleration (the load moves down, z up, as the winch pays out).

    The load's quasi-static path is -payout less the growth of the static stretch
    F_c0(L) L / EA (6.2), whose slope in the payout is c = (F_c0(L) + w g L) / EA: the load
    moves at payout' (1 + c) and accelerates at payout'' (1 + c) (the v^2 dc/dL term is
    below 1e-8 m/s^2). The factor matters at depth: 1 + c = 1.007 at 3000 m of the steel
    rope example, 120 N of the stop's 17 kN, which the integral term would otherwise turn
    into a centimetre of load motion.
    """
    w = p.rope_weight_estimate_kg_m  # the believed submerged weight per length
    length = p.length0_m + payout_m
    static = p.static_cable_force_N + w * p.g * payout_m
    path_rate = 1.0 + (static + w * p.g * length) / p.ea_N  # 1 + c
    return (morison_drag(p.drag_half_rho_cd_a, -payout_speed_m_s * path_rate)
            - (p.load_mass_kg + p.cable_mass_per_length_kg_m * length)
            * payout_accel_m_s2 * path_rate)


@jit_internal
def set_point_payout_part(payout_m: float, dynamic_force_N: float, p: np.record) -> float:
    """What the winch's payout adds to the tension feedback's set point [N], F_set - F^: the
    set point is the cable force that carries the load along the winch's payout profile,
    (6.4) without waves. The static F_c0(L) = F_c0(0) + mu g payout (the submerged weight grows
    with the cable paid out, at the rope weight w^ the controller believes,
    ``controller.rope_weight_estimate_kg_m``) plus ``dynamic_force_N`` of
    :func:`payout_dynamic_force`, the drag and inertia of the load moving with the winch.
    Without the latter the integral term would drive the sheave to pull the cable in as the
    winch pays it out: at a payout speed v an error dF moves the sheave by dF / (2 dD/dv) per
    second (a neutral mode of force control).
    """
    return p.rope_weight_estimate_kg_m * p.g * payout_m + dynamic_force_N


@jit_internal
def stretch_feedforward(dynamic_force_N: float, length_m: float, ea_N: float) -> float:
    """Sheave feedforward x_ff = dF L / (2 EA) of a set-point change dF [m] (up positive).

    The cable (6.2) stretches by dF L / EA under dF; a sheave displacement x lengthens the
    cable's path by 2x (two cable parts, fig. 6.1), so raising the sheave by half the stretch
    keeps the load where it was. With dF = :func:`payout_dynamic_force` this is the inverse
    of the lumped cable-load model along the payout: the load follows its quasi-static path
    with the cable force of the set point (x_ff = -(M + mu L) payout'' (1 + c) L / (2 EA)
    during the ramps, less the drag's small share), and the winch's start and stop give the
    cable-load mode no input. The servo's lag behind x_ff is what remains (the velocity
    feedforward K_v acts on the motion part of the reference only).
    """
    return 0.5 * dynamic_force_N * length_m / ea_N


@jit_internal
def spool_command(kp: float, reference_m: float, piston_m: float, spool_max_m: float,
                  offset_m: float) -> float:
    """x_v = K_p (x_d - x_p) + offset, saturated at +-x_v,max [m] (offset: the velocity
    feedforward K_v x_d' in runs, plus an open-loop spool input for linearisation)."""
    return min(max(kp * (reference_m - piston_m) + offset_m, -spool_max_m), spool_max_m)


@jit_inline
def control_law(t: float, x: np.record, p: np.record, tension: np.record, cable: Cable,
                measured: tuple[float, float, float], bypass_opening: float, dx: np.record,
                sig: np.record) -> float:
    """The spool command [m] at time ``t`` [s] from the measured heave (z, z', z'') and the
    cable force.

    The set point follows the payout profile (a lowering) plus the drift remedy's tracked
    offset of the static force, and the reference the elastic stretch of its drag and inertia
    (:func:`stretch_feedforward`, ``controller.stretch_feedforward``); the tension gains
    (``tension``, a :data:`sim.layout.TENSION_GAINS` record) follow L(t). The fault reaction
    centres the spool as the bypass opens (section 6.8.2); no active cylinder, no command.
    """
    z_m, v_m = predicted_heave(measured[0], measured[1], measured[2], p.prediction_horizon_s)
    v_w, a_w = cable.payout_speed_m_s, cable.payout_acceleration_m_s2
    dynamic = payout_dynamic_force(cable.payout_m, v_w, a_w, p)  # once: set point and x_ff
    f_set = set_point_payout_part(cable.payout_m, dynamic, p) + x.force_estimate_N
    force_error = cable.force_N - f_set
    x_ff = (stretch_feedforward(dynamic, cable.length_m, p.ea_N) if p.stretch_feedforward
            else 0.0)
    k_i, k_pt = gains_at(cable.length_m, tension)
    x_d = x_ff + piston_reference(z_m, force_error, x.tension_integral_m, k_pt)
    dx.tension_integral_m = integral_shift_rate(force_error, k_i, x.tension_integral_m,
                                                p.integral_leak_rate)
    if x.tension_engaged > 0.5:
        dx.force_estimate_N = p.force_reference_rate * force_error
    else:  # the averaging of the engagement phase: F^ is the running mean of F_c - payout part
        dx.force_estimate_N = running_mean_rate(t, p) * force_error
    dx.tension_engaged = 0.0
    sig.piston_reference_m = x_d
    sig.cable_force_set_point_N = f_set
    if not p.active_enabled:
        return 0.0
    # velocity feedforward K_v x_d' on the motion part x_d = -z_meas/2 of the reference
    feedforward = -0.5 * p.velocity_feedforward_gain * v_m
    return (1.0 - bypass_opening) * spool_command(p.kp, x_d, x.x_p, p.spool_max_m,
                                                  p.spool_offset_m + feedforward)


@jit_internal
def running_mean_rate(t: float, p: np.record) -> float:
    """1/max(t, T_0) [1/s], T_0 = min(T_f, t_e): the rate at which the tracked static force
    follows F_c - F_set during the averaging (module docstring). F^' = (F_c - F^)/t is the
    cumulative mean (d/dt of int_0^t F_c / t); capped at the remedy's 1/T_f, the first T_0
    seconds are the remedy's exponential tracking from F_c(0)."""
    t_0 = p.engagement_time_s
    if p.force_reference_rate > 0.0:
        t_0 = min(t_0, 1.0 / p.force_reference_rate)
    return 1.0 / max(t, t_0)


@jit_internal
def engage(x: np.record) -> None:
    """End the averaging at t_e (state ``x`` at t_e), in place: from now on the tracked static
    force F^ follows the remedy's 1/T_f. F^(t_e), the running mean of the measured force, is
    the F^_c0 the tension feedback engages with; every state is continuous (bumpless)."""
    x.tension_engaged = 1.0


# --- declaration (sim.declaration) -------------------------------------------------------------

def controller_parameters(point: OperatingPoint,
                          gains: ControllerGains) -> dict[str, float | bool]:
    """K_p, the drift remedy's rates, the feedforwards and delay compensation, the engagement
    phase's end t_e and the rope weight the set point believes (the tension gains over the
    cable length: :func:`sim.layout.tension_gains`)."""
    config = point.config
    return dict(
        kp=gains.kp,
        engagement_time_s=point.engagement_time_s,
        rope_weight_estimate_kg_m=rope_weight_estimate(config),
        force_reference_rate=gains.force_reference_rate,
        integral_leak_rate=gains.integral_leak_rate,
        spool_offset_m=0.0,
        velocity_feedforward_gain=gains.velocity_feedforward_gain,
        stretch_feedforward=config.controller.stretch_feedforward,
        prediction_horizon_s=(config.sensor.delay_s if config.controller.delay_compensation
                              else 0.0),
    )


def _force_scale(p: np.void) -> float:
    return max(p["static_cable_force_N"], 1.0)


def _force_estimate_start(point: OperatingPoint) -> float:
    """F^(0): with an engagement phase the running mean starts at the first sample F_c(0), the
    static force of the equilibrium (6.4); engaged from t = 0, the force the controller
    believes."""
    if point.engagement_time_s > 0.0:
        return static_cable_force(point.config)
    return controller_static_force(point.config)


CONTROLLER = Declaration(
    element="controller",
    parameters=(
        # controller (6.1, section 6.7)
        real("kp", "K_p [m/m]"),
        real("engagement_time_s", "t_e: the averaging of F^_c0 ends here, on a step (0 = "
                                  "engaged from t = 0)"),
        real("rope_weight_estimate_kg_m", "w^, the submerged rope weight per length the set "
                                          "point believes [kg/m]"),
        real("force_reference_rate", "1/T_f of the tracked static force (drift remedy), "
                                     "0 = none"),
        real("integral_leak_rate", "1/T_a of the force-error integral (drift remedy), 0 = none"),
        real("spool_offset_m", "added to the controller output (linearisation input), 0 in "
                               "runs"),
        # feedforward and delay compensation
        real("velocity_feedforward_gain", "K_v [m/(m/s)], 0 = off"),
        switch("stretch_feedforward", "sheave feedforward of the set point's payout stretch"),
        real("prediction_horizon_s", "delay compensation: z_meas predicted this far ahead, "
                                     "0 = off"),
    ),
    parameter_values=controller_parameters,
    states=(
        state("tension_integral_m", "integral term of the tension feedback, int K_I (F_c - "
                                    "F_set) dt with its leak [m]",
              scale=lambda p: p["half_stroke_m"]),  # a reference shift [m]
        state("force_estimate_N", "F^_c0, the static force the tension feedback tracks [N]",
              start=_force_estimate_start, scale=_force_scale),
        state("tension_engaged", "0 while the engagement phase averages F^_c0, 1 once engaged "
                                 "(a mode: constant between resets)",
              start=lambda point: 0.0 if point.engagement_time_s > 0.0 else 1.0,
              moves=lambda p: False),  # set by the engagement's reset only
    ),
    signals=(
        real("piston_reference_m", "x_d, the controller's piston reference"),
        real("cable_force_set_point_N", "F_set of the tension feedback"),
    ),
    channels=(
        ("piston_reference_m", "piston_reference_m"),
        ("cable_force_set_point_N", "cable_force_set_point_N"),
        ("static_force_estimate_N", "force_estimate_N"),
    ),
)
