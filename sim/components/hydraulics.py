"""Oil volumes: active cylinder chambers (6.25)-(6.26) and the supply line (section 6.9).

:func:`active_cylinder` is the block of :func:`sim.plant.evaluate` that connects the supply
(:mod:`sim.components.supply`), the servo valve's ports (:mod:`sim.components.valve`) and the
two chambers, and books their power flows; its data is declared in :data:`HYDRAULICS`.
"""

from __future__ import annotations

import numpy as np

from hcctrl.controller import ControllerGains
from hcctrl.units import PA_PER_BAR
from sim.compiled import jit_inline, jit_internal
from sim.components.supply import supply
from sim.components.valve import port_flows
from sim.declaration import Declaration, OperatingPoint, state
from sim.records import real, switch


@jit_internal
def oil_pressure_rate(p_Pa: float, volume_m3: float, net_inflow_m3_s: float,
                      beta_Pa: float) -> float:
    """dp/dt = beta / V (q_in - V'), (6.25)/(6.26) [Pa/s], with ``net_inflow`` = q_in - V'.

    Pressures never go negative: at p <= 0 a falling pressure is held (the chamber cavitates;
    the plant reports it) instead of being integrated through.
    """
    rate = beta_Pa / volume_m3 * net_inflow_m3_s
    if p_Pa <= 0.0 and rate < 0.0:
        return 0.0
    return rate


@jit_internal
def oil_energy(p_Pa: float, volume_m3: float, beta_Pa: float) -> float:
    """Compression energy V p^2 / (2 beta) of an oil volume [J] (gauge pressure, p >= 0)."""
    p = max(p_Pa, 0.0)
    return volume_m3 * p * p / (2.0 * beta_Pa)


@jit_inline
def active_cylinder(t: float, x: np.record, p: np.record, x_v: float, bypass_opening: float,
                    dx: np.record, sig: np.record) -> float:
    """The active cylinder's force on the piston, F = p_1 A_1 - p_2 A_2 (6.27) [N] (0 when not
    fitted), with the spool at ``x_v`` [m] and the fallback bypass at ``bypass_opening``.

    Writes the chamber and supply-line pressure rates, their energy flows, the pump's
    displacement and the relief and balance-valve signals.
    """
    if not p.active_enabled:
        dx.p_a1 = dx.p_a2 = dx.p_s = 0.0
        dx.energy_pump = dx.energy_oil_compressibility_model = 0.0
        dx.energy_valve_throttling = dx.energy_balance_valve = dx.energy_bypass_valve = 0.0
        dx.energy_leakage = dx.energy_relief = dx.energy_supply_drain = 0.0
        dx.energy_tank_return = 0.0
        sig.swashplate_fraction = sig.relief_flow_m3_s = sig.balance_valve_holding = 0.0
        return 0.0
    p_a1, p_a2 = max(x.p_a1, 0.0), max(x.p_a2, 0.0)
    p_s = max(x.p_s, 0.0)
    p_t = p.tank_Pa
    flows = supply(t, p, p_s)
    ports = port_flows(p, x_v, bypass_opening, p_s, p_a1, p_a2)

    # chambers (6.25-6.26)
    x_p, v_p = x.x_p, x.v_p
    a_1, a_2 = p.area_a1_m2, p.area_a2_m2
    c_im, c_em = p.internal_leakage_m3_s_Pa, p.external_leakage_m3_s_Pa
    q_int = c_im * (p_a1 - p_a2)
    beta = p.beta_Pa
    v_1 = p.volume_a10_m3 + a_1 * x_p
    v_2 = p.volume_a20_m3 - a_2 * x_p
    dx.p_a1 = oil_pressure_rate(x.p_a1, v_1,
                                ports.chamber1_m3_s - q_int - c_em * p_a1 - a_1 * v_p, beta)
    dx.p_a2 = oil_pressure_rate(x.p_a2, v_2,
                                ports.chamber2_m3_s + q_int - c_em * p_a2 + a_2 * v_p, beta)
    # supply line
    dx.p_s = oil_pressure_rate(x.p_s, p.line_volume_m3,
                               flows.pump_m3_s - ports.from_supply_m3_s - flows.relief_m3_s
                               - flows.drain_m3_s, beta)

    dx.energy_pump = p_s * flows.pump_m3_s
    # (6.25)-(6.26) with constant beta store V p^2/2beta but exchange only -p V' with the
    # piston: the model itself creates p^2 V'/2beta (order p/2beta of the piston power)
    dx.energy_oil_compressibility_model = ((p_a1 * p_a1 * a_1 - p_a2 * p_a2 * a_2) * v_p
                                           / (2.0 * beta))
    dx.energy_valve_throttling = ports.throttling_W
    dx.energy_balance_valve = ports.balance_valve_W
    dx.energy_bypass_valve = ports.bypass_W
    dx.energy_leakage = q_int * (p_a1 - p_a2) + c_em * (p_a1 * p_a1 + p_a2 * p_a2)
    dx.energy_relief = (p_s - p_t) * flows.relief_m3_s
    dx.energy_supply_drain = (p_s - p_t) * flows.drain_m3_s
    dx.energy_tank_return = p_t * (ports.to_tank_m3_s + flows.relief_m3_s + flows.drain_m3_s)
    sig.swashplate_fraction = flows.displacement
    sig.relief_flow_m3_s = flows.relief_m3_s
    sig.balance_valve_holding = 1.0 if ports.holding else 0.0
    return p_a1 * a_1 - p_a2 * a_2


# --- declaration (sim.declaration) -------------------------------------------------------------

def hydraulics_parameters(point: OperatingPoint,
                          gains: ControllerGains) -> dict[str, float | bool]:
    """The active cylinder's areas and volumes, the oil, the leakage and the supply line [SI]."""
    config, dim = point.config, point.dimensioning
    sup = config.supply
    return dict(
        active_enabled=config.active.enabled,
        area_a1_m2=dim.piston_area_m2,
        area_a2_m2=dim.piston_area_m2,
        volume_a10_m3=dim.chamber_volume_m3,
        volume_a20_m3=dim.chamber_volume_m3,
        beta_Pa=sup.oil_bulk_modulus_Pa,
        internal_leakage_m3_s_Pa=config.valve.internal_leakage_m3_s_Pa,
        external_leakage_m3_s_Pa=config.valve.external_leakage_m3_s_Pa,
        line_volume_m3=sup.line_volume_m3,
        tank_Pa=sup.tank_pressure_Pa,
    )


def pressure_scale(p: np.void) -> float:
    """Typical magnitude of a pressure state [Pa]: the supply pressure, at least 1 bar."""
    return max(p["supply_reference_Pa"], PA_PER_BAR)


HYDRAULICS = Declaration(
    element="active cylinder and supply line",
    parameters=(
        # active cylinder (6.25-6.27)
        switch("active_enabled", "active cylinder and servo valve fitted"),
        real("area_a1_m2", "A_1"),
        real("area_a2_m2", "A_2"),
        real("volume_a10_m3", "V_1(0)"),
        real("volume_a20_m3", "V_2(0)"),
        real("beta_Pa", "oil bulk modulus"),
        real("internal_leakage_m3_s_Pa", "C_im"),
        real("external_leakage_m3_s_Pa", "C_em"),
        real("line_volume_m3", "supply-line volume"),
        real("tank_Pa", "p_t"),
    ),
    parameter_values=hydraulics_parameters,
    states=(
        state("p_a1", "active chamber 1 (piston side) gauge pressure [Pa]",
              start=lambda point: point.equilibrium.p_a1_Pa, scale=pressure_scale),
        state("p_a2", "active chamber 2 (rod side) gauge pressure [Pa]",
              start=lambda point: point.equilibrium.p_a2_Pa, scale=pressure_scale),
        state("p_s", "supply-line gauge pressure [Pa]",
              start=lambda point: point.equilibrium.supply_Pa, scale=pressure_scale),
    ),
    signals=(
        real("swashplate_fraction", "pump displacement 0..1"),
        # for the event detector (sim.events)
        real("relief_flow_m3_s", "relief-valve flow"),
        real("balance_valve_holding", "1 while the balance valve blocks an outflow"),
    ),
    channels=(("p_a1_Pa", "p_a1"), ("p_a2_Pa", "p_a2"), ("supply_pressure_Pa", "p_s"),
              ("swashplate_fraction", "swashplate_fraction")),
    energy_supplied=("pump", "oil_compressibility_model"),
    energy_leaving=("valve_throttling", "balance_valve", "bypass_valve", "leakage", "relief",
                    "supply_drain", "tank_return"),
)
