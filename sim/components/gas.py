"""Passive pneumatic cylinder: polytropic gas in both chambers, (6.14)-(6.16)."""

from __future__ import annotations

import math

from numba import njit


@njit(cache=True)
def gas_pressure_rate(p_Pa: float, volume_m3: float, volume_rate_m3_s: float,
                      kappa: float) -> float:
    """dp/dt = -kappa p V'/V, (6.15)/(6.16) [Pa/s]."""
    return -kappa * p_Pa * volume_rate_m3_s / volume_m3


@njit(cache=True)
def gas_energy(p_Pa: float, volume_m3: float, kappa: float) -> float:
    """Energy stored in the gas [J], a state function of the polytropic model.

    Internal energy p V / (kappa - 1) for kappa > 1 (d/dt = -p V'); for the isothermal limit
    kappa = 1 the Helmholtz energy p V ln(p) (same derivative, p V constant).
    """
    if kappa - 1.0 > 1e-9:
        return p_Pa * volume_m3 / (kappa - 1.0)
    return p_Pa * volume_m3 * math.log(p_Pa)
