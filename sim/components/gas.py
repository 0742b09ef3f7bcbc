"""Passive pneumatic cylinder: polytropic gas in both chambers, (6.14)-(6.16); its data
declared in :data:`GAS`."""

from __future__ import annotations

import math

import numpy as np

from hcctrl.controller import ControllerGains
from sim.compiled import jit_entry, jit_inline
from sim.components.hydraulics import pressure_scale
from sim.declaration import Declaration, OperatingPoint, state
from sim.records import real, switch


@jit_entry
def gas_pressure_rate(p_Pa: float, volume_m3: float, volume_rate_m3_s: float,
                      kappa: float) -> float:
    """dp/dt = -kappa p V'/V, (6.15)/(6.16) [Pa/s]."""
    return -kappa * p_Pa * volume_rate_m3_s / volume_m3


@jit_entry
def gas_energy(p_Pa: float, volume_m3: float, kappa: float) -> float:
    """Energy stored in the gas [J], a state function of the polytropic model.

    Internal energy p V / (kappa - 1) for kappa > 1 (d/dt = -p V'); for the isothermal limit
    kappa = 1 the Helmholtz energy p V ln(p) (same derivative, p V constant).
    """
    if kappa - 1.0 > 1e-9:
        return p_Pa * volume_m3 / (kappa - 1.0)
    return p_Pa * volume_m3 * math.log(p_Pa)


@jit_inline
def passive_cylinder(x: np.record, p: np.record, dx: np.record, sig: np.record) -> float:
    """The passive cylinder's force on the piston, F = p_P1 A_P1 - p_P2 A_P2 (6.14) [N] (0
    when not fitted); writes the gas pressure rates (6.15)-(6.16) and the gas volume."""
    x_p = x.x_p
    v_g1 = p.volume_p10_m3 + p.area_p1_m2 * x_p
    if not p.passive_enabled:
        dx.p_p1 = 0.0
        dx.p_p2 = 0.0
        sig.gas_volume_m3 = 0.0
        return 0.0
    p_p1, p_p2 = x.p_p1, x.p_p2
    a_p1, a_p2 = p.area_p1_m2, p.area_p2_m2
    v_g2 = p.volume_p20_m3 - a_p2 * x_p
    dx.p_p1 = gas_pressure_rate(p_p1, v_g1, a_p1 * x.v_p, p.kappa)
    dx.p_p2 = gas_pressure_rate(p_p2, v_g2, -a_p2 * x.v_p, p.kappa)
    sig.gas_volume_m3 = v_g1
    return p_p1 * a_p1 - p_p2 * a_p2


# --- declaration (sim.declaration) -------------------------------------------------------------

def gas_parameters(point: OperatingPoint, gains: ControllerGains) -> dict[str, float | bool]:
    """The passive cylinder's areas, volumes and polytropic index [SI]."""
    pas = point.config.passive
    return dict(passive_enabled=pas.enabled, area_p1_m2=pas.area_piston_side_m2,
                area_p2_m2=pas.area_rod_side_m2, volume_p10_m3=pas.gas_volume_m3,
                volume_p20_m3=pas.rod_side_volume_m3, kappa=pas.polytropic_index)


GAS = Declaration(
    element="passive gas cylinder",
    parameters=(
        switch("passive_enabled", "passive cylinder fitted"),
        real("area_p1_m2", "A_P1, gas side"),
        real("area_p2_m2", "A_P2, rod side"),
        real("volume_p10_m3", "V_P1(0)"),
        real("volume_p20_m3", "V_P2(0)"),
        real("kappa", "polytropic index"),
    ),
    parameter_values=gas_parameters,
    states=(
        state("p_p1", "passive gas-side absolute pressure [Pa]",
              start=lambda point: point.equilibrium.p_p1_Pa, scale=pressure_scale),
        state("p_p2", "passive rod-side absolute pressure [Pa]",
              start=lambda point: point.equilibrium.p_p2_Pa, scale=pressure_scale),
    ),
    signals=(real("gas_volume_m3", "passive gas volume V_P1 (0 without the passive cylinder)"),),
    channels=(("p_p1_Pa", "p_p1"), ("p_p2_Pa", "p_p2"), ("gas_volume_m3", "gas_volume_m3")),
)
