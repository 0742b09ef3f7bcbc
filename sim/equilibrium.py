"""The plant's static operating point at t = 0 (no waves, cable at F_c0), thesis section 6.9.

Passive precharge from :func:`hcctrl.dimensioning.passive_precharge_pressure`, active chamber
pressures from the force balance (6.27) and zero net flow in (6.25)-(6.26) (the valve opened
just enough to feed the leakage), the supply pressure from the droop of the swashplate loop;
:mod:`sim.layout` stretches the cable by F_c0 / K_c. A run at rest stays here (tested in
``tests/test_sim_plant.py``).
"""

from __future__ import annotations

from dataclasses import dataclass

from scipy.optimize import brentq

from hcctrl.config import Config
from hcctrl.controller import ControllerGains
from hcctrl.dimensioning import G, dimension, passive_precharge_pressure, static_cable_force
from hcctrl.errors import ConfigError
from sim.components.valve import orifice_gain, orifice_shape


@dataclass(frozen=True)
class Equilibrium:
    """The static operating point at t = 0.

    Attributes
    ----------
    piston_m : x_p(0) [m] (nonzero only when the active cylinder feeds leakage at rest).
    p_a1_Pa, p_a2_Pa : active chamber gauge pressures [Pa].
    p_p1_Pa, p_p2_Pa : passive absolute pressures [Pa].
    supply_Pa : supply-line pressure [Pa].
    spool_m : x_v(0) [m].
    """

    piston_m: float
    p_a1_Pa: float
    p_a2_Pa: float
    p_p1_Pa: float
    p_p2_Pa: float
    supply_Pa: float
    spool_m: float


def rope_weight_estimate(config: Config) -> float:
    """The rope's submerged weight per length the controller believes [kg/m]:
    ``controller.rope_weight_estimate_kg_m``, absent = the true
    ``cable.submerged_weight_kg_m``."""
    estimate = config.controller.rope_weight_estimate_kg_m
    return config.cable.submerged_weight_kg_m if estimate is None else estimate


def controller_static_force(config: Config) -> float:
    """The static cable force the controller starts from [N]: (6.4) at rest with the load mass
    and the rope weight it believes, ``controller.load_mass_estimate_kg`` and
    ``controller.rope_weight_estimate_kg_m`` (absent = the true ones). With
    ``controller.static_force_estimate = "measured"`` the engagement replaces it by the
    measured mean before the tension feedback acts on it."""
    estimate = config.controller.load_mass_estimate_kg
    load_error = 0.0 if estimate is None else estimate - config.load.mass_kg
    rope_error = rope_weight_estimate(config) - config.cable.submerged_weight_kg_m
    return static_cable_force(config) + (load_error + rope_error * config.cable.length_m) * G


def static_equilibrium(config: Config, gains: ControllerGains) -> Equilibrium:
    """The model's static operating point at t = 0 (no waves, cable at F_c0).

    With the passive cylinder balancing 2 F_c0 + m_t g the active cylinder carries nothing:
    the valve sits at its null and both chambers at (p_s + p_t)/2. Otherwise the active
    cylinder carries the load difference: p_a1 - p_a2 = F / A_p, and the valve opens
    (x_v = -K_p x_p) just enough that the supply-to-chamber-1 and chamber-2-to-tank orifice
    flows feed the leakage, (6.25)-(6.26) with zero derivatives. The pump then delivers that
    flow, which sets the supply pressure's droop under the proportional swashplate loop.
    """
    dim = dimension(config)
    sup, pas, act, valve = config.supply, config.passive, config.active, config.valve
    f_c0 = static_cable_force(config)
    p_t = sup.tank_pressure_Pa
    if pas.enabled:
        p_p1 = passive_precharge_pressure(config)
        p_p2 = pas.rod_side_pressure_Pa
        f_passive = p_p1 * pas.area_piston_side_m2 - p_p2 * pas.area_rod_side_m2
    else:
        p_p1 = p_p2 = 0.0
        f_passive = 0.0
    if not act.enabled:
        return Equilibrium(piston_m=0.0, p_a1_Pa=0.0, p_a2_Pa=0.0, p_p1_Pa=p_p1, p_p2_Pa=p_p2,
                           supply_Pa=0.0, spool_m=0.0)
    area = dim.piston_area_m2
    p_load = (2.0 * f_c0 + act.moving_mass_kg * G - f_passive) / area  # p_a1 - p_a2
    c_im, c_em = valve.internal_leakage_m3_s_Pa, valve.external_leakage_m3_s_Pa
    gain_sw = sup.swashplate_gain_per_Pa
    pump_max = sup.pump_flow_ratio * dim.q_max_m3_s
    dp_tr = config.sim.orifice_transition_Pa
    magnitude = abs(p_load)
    p_s = sup.pressure_Pa
    p_low, q_in, spool = 0.5 * (p_s + p_t), 0.0, 0.0
    if magnitude > 0.0 or c_em > 0.0:
        for _ in range(50):  # fixed point in the supply droop; converges in a few passes
            if p_s - p_t <= magnitude:
                raise ConfigError("active.max_force_N", act.max_force_N,
                                  "a cylinder whose supply pressure can carry the static load")

            def imbalance(p_lo: float, p_s: float = p_s) -> float:
                """Ratio of the two port flows minus the ratio the leakage demands."""
                p_hi = p_lo + magnitude
                need_in = c_im * magnitude + c_em * p_hi  # into the loaded chamber
                need_out = c_im * magnitude - c_em * p_lo  # out of the other one
                return (orifice_shape(p_s - p_hi, dp_tr) * need_out
                        - orifice_shape(p_lo - p_t, dp_tr) * need_in)

            p_low = brentq(imbalance, p_t, p_s - magnitude, xtol=1e-9, rtol=1e-15)
            q_in = c_im * magnitude + c_em * (p_low + magnitude)
            p_s_new = sup.pressure_Pa - q_in / (pump_max * gain_sw)
            converged = abs(p_s_new - p_s) < 1e-9 * sup.pressure_Pa
            p_s = p_s_new
            if converged:
                break
        spool = q_in / (orifice_gain(config) * orifice_shape(p_s - p_low - magnitude, dp_tr))
    sign = 1.0 if p_load >= 0.0 else -1.0
    x_v = sign * spool
    p_high = p_low + magnitude
    p_a1, p_a2 = (p_high, p_low) if sign > 0 else (p_low, p_high)
    return Equilibrium(piston_m=-x_v / gains.kp, p_a1_Pa=p_a1, p_a2_Pa=p_a2, p_p1_Pa=p_p1,
                       p_p2_Pa=p_p2, supply_Pa=p_s, spool_m=x_v)
