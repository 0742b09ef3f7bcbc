"""Checks that the chosen hardware meets the motion it must compensate (thesis 6.17-6.24).

The sizes come from :func:`hcctrl.dimensioning.dimension`; here they are compared with the
requirements of the sea state at the crane tip. Perfect compensation x_p = -z_tip/2 (6.1):
the piston travels +-z_max/2, so the stroke must cover z_max, and moves at z_tip'/2.
For an irregular sea the extremes are the expected maxima sigma sqrt(2 ln N) over
N = duration / T_z zero up-crossings of the tip heave and velocity (Rayleigh peaks).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from hcctrl.config import Config
from hcctrl.dimensioning import Dimensioning


@dataclass(frozen=True)
class DimensioningCheck:
    """One requirement against what the hardware offers.

    Attributes
    ----------
    name : str
        What is checked, e.g. ``"stroke_m"``.
    required : float
        What the sea state demands (same unit as ``available``).
    available : float
        What the chosen hardware offers.
    ok : bool
        ``required <= available``.
    """

    name: str
    required: float
    available: float
    ok: bool


def tip_extremes(config: Config, m0: float, m2: float) -> tuple[float, float]:
    """Expected maximum crane-tip heave [m] and heave velocity [m/s] over ``sim.duration_s``.

    Parameters
    ----------
    config : Config
    m0, m2 : float
        Moments of the crane-tip heave spectrum [m^2], [m^2/s^2].
    """
    t_z = 2.0 * math.pi * math.sqrt(m0 / m2)
    peaks = max(config.sim.duration_s / t_z, math.e)
    factor = math.sqrt(2.0 * math.log(peaks))
    return factor * math.sqrt(m0), factor * math.sqrt(m2)


def dimensioning_checks(config: Config, dim: Dimensioning, tip_heave_max_m: float,
                        tip_velocity_max_m_s: float, load_pressure_Pa: float
                        ) -> tuple[DimensioningCheck, ...]:
    """Stroke, piston speed and load-pressure checks.

    Parameters
    ----------
    config : Config
    dim : Dimensioning
    tip_heave_max_m : float
        Largest crane-tip heave excursion to compensate [m].
    tip_velocity_max_m_s : float
        Largest crane-tip heave velocity [m/s].
    load_pressure_Pa : float
        Static load pressure of the active cylinder [Pa].
    """
    limit_pressure = 2.0 / 3.0 * config.supply.pressure_Pa  # (6.20)
    items = (
        ("stroke_m", tip_heave_max_m, config.active.stroke_m),
        ("piston_speed_m_s", 0.5 * tip_velocity_max_m_s, config.active.piston_speed_max_m_s),
        ("valve_flow_m3_s", 0.5 * tip_velocity_max_m_s * dim.piston_area_m2, dim.q_max_m3_s),
        ("static_load_pressure_Pa", abs(load_pressure_Pa), limit_pressure),
    )
    return tuple(DimensioningCheck(name=n, required=float(r), available=float(a), ok=bool(r <= a))
                 for n, r, a in items)
