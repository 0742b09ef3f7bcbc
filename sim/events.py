"""Events a run reports: every kind, its integer code in the compiled loop, and its text.

Adding an event kind is a change here (the kind, its code and its description) plus the line
of :mod:`sim.integrate` (plant events), :mod:`sim.run` (the run ends early) or
:mod:`sim.judge` (judged after the run) that detects it. The plant's codes are plain
module-level integers so that the numba-compiled loop reads them as constants.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from hcctrl.units import PA_PER_BAR

# Plant events, detected inside the integrator loop (code = index into PLANT_EVENT_KINDS).
EV_SLACK = 0
EV_RETENSION = 1
EV_END_STOP = 2
EV_CAVITATION = 3
EV_SPOOL_SATURATION = 4
EV_SUPPLY_LOSS = 5
EV_BALANCE_VALVE = 6
EV_RELIEF_VALVE = 7
EV_NON_FINITE = 8
EV_UNSTABLE = 9
EV_FALLBACK_PASSIVE = 10

_CHAMBERS = {1.0: "active chamber 1 (piston side)", 2.0: "active chamber 2 (rod side)"}

# kind -> description of the event's value (value: the number the loop records; f_c0: the
# static cable force [N]), in code order.
_PLANT_DESCRIPTIONS: dict[str, Callable[[float, float], str]] = {
    "slack": lambda v, f_c0: "cable force reached 0 (slack)",
    "retension": lambda v, f_c0: (f"re-tensioned, snap-load peak {v / 1e3:.1f} kN "
                                  f"({v / f_c0:.2f} x static)"),
    "end_stop": lambda v, f_c0: f"piston at x_p = {v:+.3f} m (stroke limit)",
    "cavitation": lambda v, f_c0: f"{_CHAMBERS.get(v, 'chamber')} pressure clamped at 0",
    "spool_saturation": lambda v, f_c0: f"spool at its limit x_v = {v * 1e3:+.2f} mm",
    "supply_loss": lambda v, f_c0: (f"pump stopped, supply line drains to tank "
                                    f"(p_s = {v / PA_PER_BAR:.1f} bar)"),
    "balance_valve": lambda v, f_c0: f"balance valve holds the load (p_a1 = {v / PA_PER_BAR:.1f} bar)",
    "relief_valve": lambda v, f_c0: f"relief valve opened (p_s = {v / PA_PER_BAR:.1f} bar)",
    "non_finite": lambda v, f_c0: "state became NaN/inf; the run stopped here",
    "unstable": lambda v, f_c0: f"cable force {v / 1e3:.1f} kN exceeds {v / f_c0:.2f} x static",
    "fallback_passive": lambda v, f_c0: (f"supply monitor tripped at p_s = {v / PA_PER_BAR:.1f} bar: "
                                         "servo valve to centre, bypass opens the active chambers "
                                         "to tank, passive compensation"),
}
PLANT_EVENT_KINDS: tuple[str, ...] = tuple(_PLANT_DESCRIPTIONS)

# Events of the run composition (sim.run): the run ends early, by a closed-form rule.
CABLE_MIN_LENGTH = "cable_min_length"  # hauled in to the shortest cable allowed
RUN_EVENT_KINDS: tuple[str, ...] = (CABLE_MIN_LENGTH,)

# Events judged from the time series after the run (sim.judge).
OSCILLATION_GROWTH = "oscillation_growth"
CABLE_LOAD_MODE = "cable_load_mode"
ENERGY_AUDIT = "energy_audit"  # the energy balance does not close: results not trustworthy
ANALYSIS_WINDOW = "analysis_window"  # too few samples after the transient to judge the run
JUDGED_EVENT_KINDS: tuple[str, ...] = (OSCILLATION_GROWTH, CABLE_LOAD_MODE, ENERGY_AUDIT,
                                       ANALYSIS_WINDOW)

EVENT_KINDS: tuple[str, ...] = PLANT_EVENT_KINDS + RUN_EVENT_KINDS + JUDGED_EVENT_KINDS


@dataclass(frozen=True)
class Event:
    """Something noteworthy that happened during a run.

    Attributes
    ----------
    time_s : float
        When it happened [s].
    kind : str
        One of :data:`EVENT_KINDS`.
    detail : str
        Human-readable specifics (peak force, chamber, ...).
    """

    time_s: float
    kind: str
    detail: str


def plant_event(time_s: float, code: int, value: float, static_cable_force_N: float) -> Event:
    """The :class:`Event` of a plant event recorded by the compiled loop.

    Parameters
    ----------
    time_s : float
        Time of the event [s].
    code : int
        ``EV_*`` code.
    value : float
        The value the loop recorded with it (force [N], position [m], pressure [Pa], ...).
    static_cable_force_N : float
        F_c0 [N], to state forces as multiples of static.
    """
    kind = PLANT_EVENT_KINDS[code]
    return Event(time_s=time_s, kind=kind,
                 detail=_PLANT_DESCRIPTIONS[kind](value, static_cable_force_N))


def suppressed_events(time_s: float, code: int, count: int) -> Event:
    """The summary event for ``count`` events of one kind dropped by the rate limit."""
    kind = PLANT_EVENT_KINDS[code]
    return Event(time_s=time_s, kind=kind,
                 detail=f"{count} further '{kind}' events not listed (rate limit)")
