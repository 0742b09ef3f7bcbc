"""The winch's payout: how long a lowering takes (the core's view of ``[lowering]``).

The payout profile itself (the raised-cosine start and stop of ``winch.ramp_s``) is the plant's
(:mod:`sim`); the duration is needed without it, by the lowering's run and by the weather
window's planned operation time T_POP.
"""

from __future__ import annotations

from hcctrl.config import Config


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
