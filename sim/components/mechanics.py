"""Mechanical components: cable (6.2-6.3) with the winch, load (6.4-6.5), sheave with
friction and end stops (6.6).

Forces are positive up (z up). The sheave equation is written in the vessel frame,
m_t (x_p'' + z_tip'') = sum of forces, (6.6) with the cylinder base moving with the vessel.
The laws are scalar functions; :func:`cable`, :func:`sheave` and :func:`load` are the blocks
:func:`sim.plant.evaluate` connects: they read their states and parameters by name
(:mod:`sim.layout`) and write their state rates, energy flows and signals, all declared in
:data:`MECHANICS`.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from hcctrl.controller import ControllerGains
from hcctrl.dimensioning import G, cable_stiffness, static_cable_force
from sim.compiled import jit_entry, jit_inline, jit_internal
from sim.declaration import Declaration, OperatingPoint, state
from sim.records import real, switch


class Cable(NamedTuple):
    """The cable and winch at one instant, as :func:`cable` computes them."""

    payout_m: float
    payout_speed_m_s: float
    payout_acceleration_m_s2: float
    length_m: float
    elongation_m: float
    force_N: float


@jit_internal
def cable_force(stiffness_N_m: float, elongation_m: float) -> float:
    """Tension-only cable F_c = K_c max(dL, 0), (6.2) [N]; slack gives 0."""
    return stiffness_N_m * max(elongation_m, 0.0)


@jit_internal
def _ramp(speed: float, ramp: float, t: float) -> tuple[float, float, float]:
    """Distance, speed and acceleration t after rest on a raised-cosine speed ramp."""
    arg = math.pi * t / ramp
    return (0.5 * speed * (t - ramp / math.pi * math.sin(arg)), 0.5 * speed * (1.0 - math.cos(arg)),
            0.5 * speed * math.pi / ramp * math.sin(arg))


@jit_entry
def winch_payout(t_s: float, speed_m_s: float, payout_max_m: float,
                 ramp_s: float) -> tuple[float, float, float]:
    """(payout [m], payout speed [m/s], payout acceleration [m/s^2]) at time ``t_s``.

    From rest at t = 0 the speed rises to ``speed_m_s`` over ``ramp_s`` along a raised cosine
    (continuous acceleration: a step in the winch's acceleration would excite the cable-load
    mode and step the tension set point); when |payout| is limited to ``payout_max_m`` (inf:
    never) it falls back to rest along the mirror image, so that the winch stops exactly
    there (a shorter ramp when the distance is too short for full speed). ``ramp_s = 0`` is a
    speed step.
    """
    if speed_m_s == 0.0:
        return 0.0, 0.0, 0.0
    speed = abs(speed_m_s)
    sign = math.copysign(1.0, speed_m_s)
    if ramp_s <= 0.0:
        payout = speed * t_s
        if payout >= payout_max_m:
            return sign * payout_max_m, 0.0, 0.0
        return sign * payout, speed_m_s, 0.0
    ramp = min(ramp_s, payout_max_m / speed)
    t_stop = payout_max_m / speed + ramp  # inf without a limit
    if t_s >= t_stop:
        return sign * payout_max_m, 0.0, 0.0
    if t_s > t_stop - ramp:  # stopping: the start ramp run backwards from the stop
        s, v, a = _ramp(speed, ramp, t_stop - t_s)
        return sign * (payout_max_m - s), sign * v, -sign * a
    if t_s < ramp:  # starting
        s, v, a = _ramp(speed, ramp, t_s)
        return sign * s, sign * v, sign * a
    return sign * speed * (t_s - 0.5 * ramp), speed_m_s, 0.0


@jit_internal
def morison_drag(half_rho_cd_a: float, velocity_m_s: float) -> float:
    """Quadratic drag D = 1/2 rho C_d A_p |v| v, (6.5) [N] (opposes the motion when subtracted)."""
    return half_rho_cd_a * abs(velocity_m_s) * velocity_m_s


@jit_internal
def end_stop_force(x_m: float, v_m_s: float, half_stroke_m: float, k_N_m: float,
                   c_N_s_m: float) -> tuple[float, float]:
    """Stiff damped contact at the stroke limits +-half_stroke (push only).

    Returns
    -------
    force : float
        Contact force on the sheave [N] (0 inside the stroke).
    spring_power : float
        d/dt of the contact's strain energy 1/2 k delta^2 [W].
    """
    over = x_m - half_stroke_m
    if over > 0.0:
        return min(0.0, -k_N_m * over - c_N_s_m * v_m_s), k_N_m * over * v_m_s
    under = -half_stroke_m - x_m
    if under > 0.0:
        return max(0.0, k_N_m * under - c_N_s_m * v_m_s), -k_N_m * under * v_m_s
    return 0.0, 0.0


@jit_internal
def end_stop_energy(x_m: float, half_stroke_m: float, k_N_m: float) -> float:
    """Strain energy stored in an end-stop contact [J]."""
    over = max(x_m - half_stroke_m, 0.0) + max(-half_stroke_m - x_m, 0.0)
    return 0.5 * k_N_m * over * over


@jit_entry
def karnopp_friction(v_m_s: float, other_forces_N: float, coulomb_N: float, band_m_s: float,
                     stick_damping_N_s_m: float) -> float:
    """Coulomb friction on the sheave with Karnopp stick-slip (section 6.3) [N].

    Outside the band |v| < ``band_m_s`` the friction is -F_cou sign(v). Inside, it cancels the
    other forces up to F_cou (the thesis's F_K, so the sheave sticks) and additionally removes
    the residual band velocity with the damping ``stick_damping`` (so it comes to rest instead
    of creeping at a speed below the band).

    Parameters
    ----------
    v_m_s : float
        Piston velocity relative to the cylinder [m/s].
    other_forces_N : float
        Sum of all other forces on the sheave in the vessel frame, F_ext of section 6.3 [N].
    """
    if abs(v_m_s) >= band_m_s:
        return -coulomb_N * math.copysign(1.0, v_m_s)
    hold = other_forces_N + stick_damping_N_s_m * v_m_s
    return -min(max(hold, -coulomb_N), coulomb_N)


@jit_inline
def cable(t: float, x: np.record, p: np.record, z_tip: float, dx: np.record,
          sig: np.record) -> Cable:
    """The cable (6.2)-(6.3) between the crane tip and the load, paid out by the winch.

    Writes the winch's power into ``dx``: payout against the tension, plus the explicit time
    variation of the stored energies as L grows (K_c = EA/L, the lumped cable mass).
    """
    payout, v_w, a_w = winch_payout(t, p.winch_speed_m_s, p.payout_max_m, p.winch_ramp_s)
    length = p.length0_m + payout
    k_c = p.ea_N / length
    elongation = (p.elongation0_m + z_tip + 2.0 * (x.x_p - p.piston0_m) - x.z_lo - payout)
    f_c = cable_force(k_c, elongation)
    mu = p.cable_mass_per_length_kg_m
    k_rate = -p.ea_N * v_w / (length * length)
    stretch = max(elongation, 0.0)
    dx.energy_winch_work = (-f_c * v_w + 0.5 * k_rate * stretch * stretch
                            + 0.5 * mu * v_w * x.v_lo * x.v_lo
                            + p.cable_weight_per_length_kg_m * v_w * p.g * x.z_lo)
    sig.winch_payout_m = payout
    sig.cable_length_m = length
    sig.cable_force_N = f_c
    return Cable(payout, v_w, a_w, length, elongation, f_c)


@jit_inline
def sheave(x: np.record, p: np.record, f_c: float, f_passive: float, f_active: float,
           a_tip: float, dx: np.record, sig: np.record) -> float:
    """The sheave (6.6) in the vessel frame, with Karnopp friction and end stops.

    ``f_passive`` and ``f_active`` are the forces of the two cylinders on the piston [N].
    Returns the total force of the cylinder on the sheave (friction and contacts included)
    [N], the force the vessel works against.
    """
    x_p, v_p = x.x_p, x.v_p
    m_t = p.sheave_mass_kg
    viscous = p.viscous_N_s_m * v_p
    f_stop, stop_spring_power = end_stop_force(x_p, v_p, p.half_stroke_m,
                                               p.end_stop_stiffness_N_m,
                                               p.end_stop_damping_N_s_m)
    f_c_sheave = p.static_cable_force_N if p.cable_held else f_c
    others = (-m_t * p.g - 2.0 * f_c_sheave + f_passive + f_active - viscous + f_stop
              - m_t * a_tip + p.sheave_force_N)
    f_friction = karnopp_friction(v_p, others, p.coulomb_N, p.stick_velocity_m_s,
                                  p.stick_damping_N_s_m)
    dx.x_p = v_p
    dx.v_p = (others + f_friction) / m_t
    dx.energy_friction_viscous = viscous * v_p
    dx.energy_friction_coulomb = -f_friction * v_p
    dx.energy_end_stop = -f_stop * v_p - stop_spring_power
    sig.end_stop_contact = 1.0 if abs(x_p) > p.half_stroke_m else 0.0
    return f_passive + f_active - viscous + f_friction + f_stop


@jit_inline
def load(x: np.record, p: np.record, f_c: float, length_m: float, dx: np.record) -> None:
    """The load (6.4)-(6.5): cable force, submerged weight and Morison drag; the cable lumped
    with the load, proportional to L: its mass in the inertia, its submerged weight in the
    weight."""
    v_lo = x.v_lo
    m_load = p.load_mass_kg + p.cable_mass_per_length_kg_m * length_m
    weight = (p.load_dry_mass_kg + p.cable_weight_per_length_kg_m * length_m) * p.g \
        - p.buoyancy_N
    drag = morison_drag(p.drag_half_rho_cd_a, v_lo)
    dx.z_lo = v_lo
    dx.v_lo = (f_c - weight - drag) / m_load
    dx.energy_drag = drag * v_lo


# --- declaration (sim.declaration): the sheave, the cable with the winch, the load ----------

def mechanics_parameters(point: OperatingPoint, gains: ControllerGains) -> dict[str, float]:
    """The sheave's, the cable's, the winch's and the load's coefficients [SI]."""
    config, dim = point.config, point.dimensioning
    act, fr, sim, load, cable = config.active, config.friction, config.sim, config.load, \
        config.cable
    f_c0 = static_cable_force(config)
    m_t = act.moving_mass_kg
    k_es = sim.end_stop_stiffness_N_m
    return dict(
        sheave_mass_kg=m_t,
        viscous_N_s_m=dim.damping_passive_N_s_m + (dim.damping_active_N_s_m if act.enabled
                                                   else 0.0),
        coulomb_N=fr.coulomb_N,
        stick_velocity_m_s=fr.stick_velocity_m_s,
        stick_damping_N_s_m=m_t / fr.stick_time_constant_s,
        half_stroke_m=act.stroke_m / 2.0,
        end_stop_stiffness_N_m=k_es,
        end_stop_damping_N_s_m=2.0 * sim.end_stop_damping_ratio * math.sqrt(k_es * m_t),
        sheave_force_N=0.0,
        cable_held=False,
        load_mass_kg=load.mass_kg + load.added_mass_kg,
        load_dry_mass_kg=load.mass_kg,
        buoyancy_N=load.water_density_kg_m3 * load.volume_m3 * G,
        drag_half_rho_cd_a=0.5 * load.water_density_kg_m3 * load.drag_coefficient
        * load.projected_area_m2,
        cable_mass_per_length_kg_m=cable.mass_per_length_kg_m,
        cable_weight_per_length_kg_m=cable.submerged_weight_kg_m,
        ea_N=cable.ea_N,
        length0_m=cable.length_m,
        winch_speed_m_s=config.winch.speed_m_s,
        elongation0_m=f_c0 / cable_stiffness(config),
        piston0_m=point.equilibrium.piston_m,
        static_cable_force_N=f_c0,
        payout_max_m=(math.inf if config.winch.stop_length_m is None
                      else abs(config.winch.stop_length_m - cable.length_m)),
        winch_ramp_s=config.winch.ramp_s,
    )


MECHANICS = Declaration(
    element="sheave, cable, winch and load",
    parameters=(
        # sheave (6.6)
        real("sheave_mass_kg", "m_t"),
        real("viscous_N_s_m", "B = B_phc + B_ahc (6.7-6.8)"),
        real("coulomb_N", "F_cou (section 6.3)"),
        real("stick_velocity_m_s", "Karnopp band"),
        real("stick_damping_N_s_m", "decay of the residual velocity in the Karnopp band"),
        real("half_stroke_m", "end stops at +-stroke/2"),
        real("end_stop_stiffness_N_m", "end-stop contact stiffness"),
        real("end_stop_damping_N_s_m", "end-stop contact damping"),
        real("sheave_force_N", "external force on the sheave, up + (linearisation input)"),
        switch("cable_held", "the sheave sees the static cable force (linearisation)"),
        # load (6.4-6.5) and cable (6.2-6.3)
        real("load_mass_kg", "M_lo + A_lo (inertia without cable)"),
        real("load_dry_mass_kg", "M_lo (weight)"),
        real("buoyancy_N", "rho V_disp g"),
        real("drag_half_rho_cd_a", "1/2 rho C_d A_p (6.5) [kg/m]"),
        real("cable_mass_per_length_kg_m", "mu, lumped with the load (inertia)"),
        real("cable_weight_per_length_kg_m", "w, the rope's true submerged weight per length "
                                             "[kg/m]"),
        real("ea_N", "EA"),
        real("length0_m", "L(0)"),
        real("winch_speed_m_s", "payout speed after the ramp"),
        real("elongation0_m", "F_c0 / K_c(0)"),
        real("piston0_m", "x_p(0), the reference of the cable geometry"),
        real("static_cable_force_N", "F_c0"),
        # winch stop (a lowering)
        real("payout_max_m", "|payout| at which the winch stops (inf = never)"),
        real("winch_ramp_s", "speed ramp at the start and the stop"),
    ),
    parameter_values=mechanics_parameters,
    states=(
        state("x_p", "piston position relative to the vessel [m]",
              start=lambda point: point.equilibrium.piston_m),
        state("v_p", "piston velocity [m/s]"),
        state("z_lo", "load position relative to its static position at t = 0 [m]"),
        state("v_lo", "load velocity [m/s]"),
    ),
    signals=(
        real("winch_payout_m", "cable paid out since t = 0"),
        real("cable_length_m", "L(t)"),
        real("cable_force_N", "F_c"),
        real("end_stop_contact", "1 while the piston is beyond a stroke limit"),
    ),
    channels=(
        ("piston_position_m", "x_p"),
        ("piston_velocity_m_s", "v_p"),
        ("load_position_m", "z_lo"),
        ("load_velocity_m_s", "v_lo"),
        ("winch_payout_m", "winch_payout_m"),
        ("cable_length_m", "cable_length_m"),
        ("cable_force_N", "cable_force_N"),
    ),
    energy_supplied=("winch_work",),
    energy_leaving=("friction_viscous", "friction_coulomb", "end_stop", "drag"),
)
