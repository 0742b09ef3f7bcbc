"""The one right-hand side of the nonlinear plant: the components of :mod:`sim.components`
connected as in fig. 6.1 / 6.2.

Every quantity is read and written by name in numba records laid out by :mod:`sim.layout`:
the parameters ``p``, the state ``x`` and its time derivative ``dx``, and the signals ``sig``
a right-hand-side evaluation reports (output channels, event detection). Each component block
reads its own states and parameters, writes its own state rates, energy flows and signals, and
returns what its neighbours need (bond-graph efforts and flows).

The crane-tip kinematics (z, z', z'') are an input (a flow source in bond-graph terms): the
caller evaluates the tip motion and passes it in, so the same :func:`evaluate` serves the
fixed-step loop, the solve_ivp reference path and the linearisation. So are the inputs of the
motion sensor: the tip kinematics at t - tau and the measurement noise (n, n', n''); the
controller acts on the measured heave, the cable on the true one.

:data:`PLANT` declares what the connection itself holds (gravity, the tip motion as signals
and channels, the vessel's work on the plant); :data:`STORED_ENERGIES` the stored energies of
the audit, which :func:`stored_energy` evaluates.
"""

from __future__ import annotations

import numpy as np

from hcctrl.controller import ControllerGains
from hcctrl.dimensioning import G
from sim.compiled import jit_entry, jit_internal
from sim.components.controller import control_law
from sim.components.gas import gas_energy, passive_cylinder
from sim.components.hydraulics import active_cylinder, oil_energy
from sim.components.mechanics import cable, end_stop_energy, load, sheave, winch_payout
from sim.components.sensor import measured_heave
from sim.components.supply import fault_reaction
from sim.components.valve import spool
from sim.declaration import Declaration, OperatingPoint
from sim.records import Layout, real

Kinematics = tuple[float, float, float]  # (z [m], z' [m/s], z'' [m/s^2])


def _gravity(point: OperatingPoint, gains: ControllerGains) -> dict[str, float]:
    return dict(g=G)


PLANT = Declaration(
    element="plant connection",
    parameters=(real("g", "gravity [m/s^2]"),),
    parameter_values=_gravity,
    signals=(
        real("tip_heave_m", "crane-tip heave z (ramp applied)"),
        real("tip_velocity_m_s", "crane-tip heave velocity"),
    ),
    channels=(("tip_heave_m", "tip_heave_m"), ("tip_velocity_m_s", "tip_velocity_m_s")),
    energy_supplied=("vessel_work",),
)

STORED_ENERGIES = Layout("stored energy", (
    real("kinetic", "sheave (earth frame) and load [J]"),
    real("potential", "sheave weight and the load's submerged weight [J]"),
    real("cable_strain", "1/2 K_c dL+^2 [J]"),
    real("gas", "passive gas [J]"),
    real("oil_compression", "both chambers and the supply line [J]"),
    real("end_stop_strain", "end-stop contact [J]"),
))


@jit_entry
def evaluate(t: float, x: np.record, p: np.record, tension: np.record, tip: Kinematics,
             delayed: Kinematics, noise: Kinematics, dx: np.record, sig: np.record) -> None:
    """Time derivative ``dx`` of the state ``x`` at time ``t`` [SI], and the signals ``sig``.

    Parameters
    ----------
    t : float
        Time [s].
    x : numpy.record
        State (:data:`sim.layout.STATES`).
    p : numpy.record
        Plant parameters (:data:`sim.layout.PARAMETERS`).
    tension : numpy.record
        The tension feedback's gains over the cable length (:data:`sim.layout.TENSION_GAINS`).
    tip : (float, float, float)
        Crane-tip heave [m], velocity [m/s], acceleration [m/s^2] (ramp applied).
    delayed : (float, float, float)
        The same at t - tau, the sensor delay (equal to ``tip`` when tau = 0).
    noise : (float, float, float)
        Measurement noise n [m] and its first two derivatives (zeros without noise).
    dx, sig : numpy.record
        Outputs (:data:`sim.layout.STATES`, :data:`sim.layout.SIGNALS`), filled in place.
    """
    sig.tip_heave_m, sig.tip_velocity_m_s = tip[0], tip[1]
    rope = cable(t, x, p, tip[0], dx, sig)  # (6.2)-(6.3), paid out by the winch
    measured = measured_heave(x, p, delayed, noise, dx)  # the motion sensor
    bypass = fault_reaction(x, p, dx)  # supply monitor and fallback bypass (section 6.8.2)
    command = control_law(t, x, p, tension, rope, measured, bypass, dx, sig)  # (6.1), 6.7
    x_v = spool(x, p, command, dx, sig)
    f_passive = passive_cylinder(x, p, dx, sig)  # (6.14)-(6.16)
    f_active = active_cylinder(t, x, p, x_v, bypass, dx, sig)  # (6.18), (6.25)-(6.27), 6.9
    f_cylinder = sheave(x, p, rope.force_N, f_passive, f_active, tip[2], dx, sig)  # (6.6)
    load(x, p, rope.force_N, rope.length_m, dx)  # (6.4)-(6.5)
    # forces on the moving cylinder base and the vessel-fixed cable sheaves times the tip speed
    dx.energy_vessel_work = (f_cylinder - rope.force_N) * tip[1]


@jit_entry
def stored_energy(t: float, x: np.record, p: np.record, z_tip: float, v_tip: float,
                  out: np.record) -> None:
    """Stored energies [J] (:data:`STORED_ENERGIES`), filled into ``out``.

    Kinetic: sheave (earth frame, v_p + z_tip') and load with the lumped cable mass;
    potential: sheave weight and the submerged weight of load and cable (buoyancy included);
    cable strain 1/2 K_c dL+^2; gas; oil compression in both chambers and the supply line;
    end-stop contact strain.
    """
    g = p.g
    m_t = p.sheave_mass_kg
    x_p, v_p, z_lo, v_lo = x.x_p, x.v_p, x.z_lo, x.v_lo
    payout, _, _ = winch_payout(t, p.winch_speed_m_s, p.payout_max_m, p.winch_ramp_s)
    length = p.length0_m + payout
    m_load = p.load_mass_kg + p.cable_mass_per_length_kg_m * length
    weight = (p.load_dry_mass_kg + p.cable_weight_per_length_kg_m * length) * g - p.buoyancy_N
    v_s = v_p + v_tip
    out.kinetic = 0.5 * m_t * v_s * v_s + 0.5 * m_load * v_lo * v_lo
    out.potential = m_t * g * (x_p + z_tip) + weight * z_lo
    elongation = (p.elongation0_m + z_tip + 2.0 * (x_p - p.piston0_m) - z_lo - payout)
    stretch = max(elongation, 0.0)
    out.cable_strain = 0.5 * p.ea_N / length * stretch * stretch
    out.gas = 0.0
    if p.passive_enabled:
        kappa = p.kappa
        out.gas = (gas_energy(x.p_p1, p.volume_p10_m3 + p.area_p1_m2 * x_p, kappa)
                   + gas_energy(x.p_p2, p.volume_p20_m3 - p.area_p2_m2 * x_p, kappa))
    out.oil_compression = 0.0
    if p.active_enabled:
        beta = p.beta_Pa
        out.oil_compression = (oil_energy(x.p_a1, p.volume_a10_m3 + p.area_a1_m2 * x_p, beta)
                               + oil_energy(x.p_a2, p.volume_a20_m3 - p.area_a2_m2 * x_p, beta)
                               + oil_energy(x.p_s, p.line_volume_m3, beta))
    out.end_stop_strain = end_stop_energy(x_p, p.half_stroke_m, p.end_stop_stiffness_N_m)


@jit_internal
def clamp_pressures(x: np.record) -> None:
    """Pressures never go negative: after a step the integrated pressures are held at 0
    (cavitation is reported by the event detector, not integrated through)."""
    x.p_a1 = max(x.p_a1, 0.0)
    x.p_a2 = max(x.p_a2, 0.0)
    x.p_s = max(x.p_s, 0.0)
    x.p_p1 = max(x.p_p1, 0.0)
    x.p_p2 = max(x.p_p2, 0.0)
