"""The winch's payout: how long a lowering takes (the core's view of ``[lowering]``) and the
path the load follows as the cable is paid out.

The payout profile itself (the raised-cosine start and stop of ``winch.ramp_s``) is the plant's
(:mod:`sim`); the duration is needed without it, by the lowering's run and by the weather
window's planned operation time T_POP. The load's quasi-static path is the trend the judge
takes out of a paying-out run's load motion and the reference of the engagement's load drift.
"""

from __future__ import annotations

import numpy as np

from hcctrl.config import Config
from hcctrl.dimensioning import G, static_cable_force


def lowering_duration(config: Config) -> float:
    """Payout time of ``config``'s lowering, the winch's start and stop ramps
    (``winch.ramp_s``) included, plus the hold [s]; with speed 0 the hold alone.

    Parameters
    ----------
    config : Config
        Its ``lowering`` (start and end length [m], speed [m/s], hold [s]) and ``winch.ramp_s``.

    Returns
    -------
    float
        The duration [s].
    """
    low = config.lowering
    if low.speed_m_s == 0.0:
        return low.hold_s
    cruise = (low.end_length_m - low.start_length_m) / low.speed_m_s
    return cruise + min(config.winch.ramp_s, cruise) + low.hold_s


def quasi_static_load_path(config: Config, payout_m: np.ndarray) -> np.ndarray:
    """The load's position along the payout without waves or force errors [m] (z up, 0 at
    t = 0): -payout less the growth of the static stretch F_c0(L) L / EA (6.2) from its value
    at t = 0, F_c0(L) the static force (6.4) with the rope's submerged weight at length L.

    Parameters
    ----------
    config : Config
        The run's system; ``cable.length_m`` is the length at zero payout.
    payout_m : ndarray
        Cable paid out since t = 0 [m].

    Returns
    -------
    ndarray
        The path [m], shaped as ``payout_m``.
    """
    length0 = config.cable.length_m
    length = length0 + payout_m

    def stretch(L: np.ndarray | float) -> np.ndarray | float:
        force = static_cable_force(config) + config.cable.submerged_weight_kg_m * G * (L - length0)
        return force * L / config.cable.ea_N

    return -payout_m - (stretch(length) - stretch(length0))
