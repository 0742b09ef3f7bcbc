"""Oil volumes: active cylinder chambers (6.25)-(6.26) and the supply line (section 6.9)."""

from __future__ import annotations

from numba import njit


@njit(cache=True)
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


@njit(cache=True)
def oil_energy(p_Pa: float, volume_m3: float, beta_Pa: float) -> float:
    """Compression energy V p^2 / (2 beta) of an oil volume [J] (gauge pressure, p >= 0)."""
    p = max(p_Pa, 0.0)
    return volume_m3 * p * p / (2.0 * beta_Pa)
