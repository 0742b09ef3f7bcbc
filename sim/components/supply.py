"""Supply: variable-displacement pump with a proportional swashplate loop, relief valve and the
loss-of-supply drain (section 6.9, 6.8.2)."""

from __future__ import annotations

from numba import njit


@njit(cache=True)
def swashplate_fraction(p_supply_Pa: float, p_reference_Pa: float, gain_per_Pa: float,
                        lost: bool) -> float:
    """Displacement fraction 0..1 from the P controller on supply pressure (swashplate and
    motor dynamics neglected, as in section 6.9); 0 once the supply is lost."""
    if lost:
        return 0.0
    return min(max(gain_per_Pa * (p_reference_Pa - p_supply_Pa), 0.0), 1.0)


@njit(cache=True)
def relief_flow(p_Pa: float, crack_Pa: float, gain_m3_s_Pa: float) -> float:
    """Relief valve flow to tank, linear above the crack pressure [m^3/s]."""
    return gain_m3_s_Pa * max(p_Pa - crack_Pa, 0.0)
