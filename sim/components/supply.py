"""Supply: variable-displacement pump with a proportional swashplate loop, relief valve, the
loss-of-supply drain and the fault reaction to it (section 6.9, 6.8.2).

Fault reaction: a supply-pressure monitor trips when p_s falls below a fraction of the
reference. With the passive cylinder present (it holds the static load), the trip centres the
servo spool and opens a float-centre bypass that connects both active chambers to tank (with
anti-cavitation make-up), so that the active piston follows the passive cylinder freely: the
compensator falls back to passive compensation. The bypass opening s (0..1) is a plant state;
it rises with a first-order opening time once tripped and never closes again, which latches
the trip. Without a passive cylinder no fallback is fitted: the active cylinder carries the
load, and only a balance valve can hold it (fig. 6.26).

:func:`supply` and :func:`fault_reaction` are the supply's blocks in :func:`sim.plant.evaluate`;
their data is declared in :data:`SUPPLY`.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from hcctrl.controller import ControllerGains
from sim.compiled import jit_inline, jit_internal
from sim.declaration import Declaration, OperatingPoint, state
from sim.records import real, switch


class SupplyFlows(NamedTuple):
    """The supply's flows at one instant."""

    displacement: float  # swashplate fraction 0..1
    pump_m3_s: float
    relief_m3_s: float
    drain_m3_s: float  # the line's drain after a loss of supply


@jit_internal
def swashplate_fraction(p_supply_Pa: float, p_reference_Pa: float, gain_per_Pa: float,
                        lost: bool) -> float:
    """Displacement fraction 0..1 from the P controller on supply pressure (swashplate and
    motor dynamics neglected, as in section 6.9); 0 once the supply is lost."""
    if lost:
        return 0.0
    return min(max(gain_per_Pa * (p_reference_Pa - p_supply_Pa), 0.0), 1.0)


@jit_internal
def relief_flow(p_Pa: float, crack_Pa: float, gain_m3_s_Pa: float) -> float:
    """Relief valve flow to tank, linear above the crack pressure [m^3/s]."""
    return gain_m3_s_Pa * max(p_Pa - crack_Pa, 0.0)


@jit_internal
def monitor_tripped(fitted: bool, p_supply_Pa: float, trip_Pa: float, opening: float) -> bool:
    """Supply-pressure monitor: True once p_s < ``trip_Pa``, latched while the bypass is open
    (``opening`` > 0); never True when no fallback is fitted."""
    return fitted and (opening > 0.0 or p_supply_Pa < trip_Pa)


@jit_internal
def bypass_opening_rate(tripped: bool, opening: float, opening_time_s: float) -> float:
    """ds/dt of the bypass opening s: (1 - s) / tau after the trip, 0 before [1/s]."""
    if tripped:
        return (1.0 - opening) / opening_time_s
    return 0.0


@jit_inline
def supply(t: float, p: np.record, p_s: float) -> SupplyFlows:
    """Pump, relief valve and the loss-of-supply drain at supply pressure ``p_s`` [Pa]."""
    lost = t >= p.loss_time_s
    alpha = swashplate_fraction(p_s, p.supply_reference_Pa, p.swashplate_gain_per_Pa, lost)
    q_relief = relief_flow(p_s, p.relief_Pa, p.relief_gain_m3_s_Pa)
    q_drain = p.drain_gain_m3_s_Pa * (p_s - p.tank_Pa) if lost else 0.0
    return SupplyFlows(alpha, alpha * p.pump_flow_max_m3_s, q_relief, q_drain)


@jit_inline
def fault_reaction(x: np.record, p: np.record, dx: np.record) -> float:
    """The bypass opening s (0..1) after the supply monitor (module docstring); writes ds/dt."""
    bypass = min(max(x.bypass_opening, 0.0), 1.0)
    tripped = p.active_enabled and monitor_tripped(p.fallback_fitted, max(x.p_s, 0.0),
                                                   p.monitor_trip_Pa, bypass)
    dx.bypass_opening = bypass_opening_rate(tripped, bypass, p.bypass_opening_time_s)
    return bypass


# --- declaration (sim.declaration) -------------------------------------------------------------

def supply_parameters(point: OperatingPoint, gains: ControllerGains) -> dict[str, float | bool]:
    """The pump's swashplate loop, the relief valve, the loss of supply and the fault
    reaction [SI]."""
    config = point.config
    sup = config.supply
    pump_max = sup.pump_flow_ratio * point.dimensioning.q_max_m3_s
    line_beta_over_v = sup.oil_bulk_modulus_Pa / sup.line_volume_m3
    return dict(
        supply_reference_Pa=sup.pressure_Pa,
        pump_flow_max_m3_s=pump_max,
        swashplate_gain_per_Pa=sup.swashplate_gain_per_Pa,
        relief_Pa=sup.relief_pressure_Pa,
        relief_gain_m3_s_Pa=pump_max / sup.relief_overpressure_Pa,
        loss_time_s=math.inf if sup.loss_time_s is None else sup.loss_time_s,
        drain_gain_m3_s_Pa=1.0 / (line_beta_over_v * sup.loss_drain_time_s),
        fallback_fitted=config.passive.enabled,
        monitor_trip_Pa=sup.monitor_trip_ratio * sup.pressure_Pa,
        bypass_opening_time_s=sup.bypass_opening_time_s,
    )


SUPPLY = Declaration(
    element="supply and fault reaction",
    parameters=(
        # supply (section 6.9)
        real("supply_reference_Pa", "p_s reference of the swashplate loop"),
        real("pump_flow_max_m3_s", "full-displacement pump flow"),
        real("swashplate_gain_per_Pa", "P gain of the swashplate loop"),
        real("relief_Pa", "relief crack pressure"),
        real("relief_gain_m3_s_Pa", "relief flow per overpressure"),
        real("loss_time_s", "supply lost at this time [s] (inf = never)"),
        real("drain_gain_m3_s_Pa", "drain of the line after a loss"),
        # fault reaction: supply monitor and fallback bypass (section 6.8.2)
        switch("fallback_fitted", "fallback to passive fitted (with the passive cylinder)"),
        real("monitor_trip_Pa", "the supply monitor trips below this p_s"),
        real("bypass_opening_time_s", "first-order opening time of the bypass"),
    ),
    parameter_values=supply_parameters,
    states=(state("bypass_opening", "opening of the fallback bypass valve, 0..1"),),
)
