"""Events a run reports: every kind, its code in the compiled loop, its text, and the
detector that finds the plant's events.

Adding an event kind is a change here (the kind, its code and its description, and for a plant
event its line in :func:`detect`), or in :mod:`sim.run` (the run ends early) or
:mod:`sim.judge` (judged after the run) for the others. The compiled detector reads the
plant's state and signals by name (:mod:`sim.layout`) and keeps its memory of the conditions
in a record of :data:`DETECTOR_FLAGS`, per kind (indexed by the ``IntEnum`` of the codes), and
records an event on a condition's rising edge; its parameters are declared in :data:`EVENTS`.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum
from typing import Callable

import numpy as np

from hcctrl.controller import ControllerGains
from hcctrl.dimensioning import static_cable_force
from hcctrl.units import PA_PER_BAR
from sim.compiled import jit_entry, jit_internal
from sim.declaration import Declaration, OperatingPoint
from sim.records import Layout, count, real, switch, table


class PlantEvent(IntEnum):
    """Plant events, detected inside the integrator loop (value = index into
    :data:`PLANT_EVENT_KINDS`)."""

    SLACK = 0
    RETENSION = 1
    END_STOP = 2
    CAVITATION = 3
    SPOOL_SATURATION = 4
    SUPPLY_LOSS = 5
    BALANCE_VALVE = 6
    RELIEF_VALVE = 7
    NON_FINITE = 8
    UNSTABLE = 9
    FALLBACK_PASSIVE = 10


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
if PLANT_EVENT_KINDS != tuple(code.name.lower() for code in PlantEvent):
    raise ImportError("sim.events: PlantEvent codes and their descriptions disagree")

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
        :class:`PlantEvent` code.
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


# --- the compiled detector -------------------------------------------------------------------

EVENT_CAPACITY = 10000  # events recorded per run (further ones are counted as suppressed)

# The detector's record: per plant-event kind (indexed by PlantEvent) the condition at this
# step and at the last one, the value and the time an event would quote; and the snap-load
# peak it tracks after a re-tensioning
_KINDS = len(PLANT_EVENT_KINDS)
DETECTOR_FLAGS = Layout("detector field", (
    table("now", "per kind: 1 while the condition holds at this step", "u1", _KINDS),
    table("before", "per kind: 1 while it held at the last step", "u1", _KINDS),
    table("value", "per kind: the number an event quotes", "f8", _KINDS),
    table("time_s", "per kind: the time an event would have [s]", "f8", _KINDS),
    switch("retension_pending", "tracking the snap-load peak after a re-tensioning"),
    real("retension_peak_N", "highest cable force since the re-tensioning"),
    real("retension_time_s", "when the peak occurred"),
))


EVENT_LOG = Layout("event log field", (
    count("count", "events recorded"),
    table("time_s", "when each event happened [s]", "f8", EVENT_CAPACITY),
    table("code", "its PlantEvent code", "i8", EVENT_CAPACITY),
    table("value", "the number its description quotes", "f8", EVENT_CAPACITY),
    table("suppressed", "per kind: events not recorded (rate limit or capacity)", "i8",
          len(PLANT_EVENT_KINDS)),
    table("last_s", "per kind: when the last one was recorded [s]", "f8", len(PLANT_EVENT_KINDS)),
))


def event_log() -> np.ndarray:
    """An empty log for one run: one :data:`EVENT_LOG` record (shape (1,))."""
    log = EVENT_LOG.zeros()
    log["last_s"] = -np.inf
    return log


def recorded(log: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(times, codes, values) of the recorded events (copies)."""
    n = int(log["count"][0])
    return log["time_s"][0, :n].copy(), log["code"][0, :n].copy(), log["value"][0, :n].copy()


def append(log: np.ndarray, t: float, code: PlantEvent, value: float = 0.0) -> None:
    """Record an event from Python, without the rate limit (replacing the last event when
    the log is full)."""
    n = min(int(log["count"][0]), EVENT_CAPACITY - 1)
    log["time_s"][0, n], log["code"][0, n], log["value"][0, n] = t, code, value
    log["count"] = n + 1


@jit_internal
def emit(log: np.record, t: float, code: int, value: float, interval_s: float) -> None:
    """Record an event unless rate-limited (``interval_s`` since the last of its kind) or the
    log is full; a dropped event is counted in ``log.suppressed``."""
    n = log.count
    if n >= log.time_s.size or t - log.last_s[code] < interval_s:
        log.suppressed[code] += 1
        return
    log.last_s[code] = t
    log.time_s[n] = t
    log.code[n] = code
    log.value[n] = value
    log.count = n + 1


@jit_internal
def detect(t: float, x: np.record, sig: np.record, p: np.record, flags: np.record,
           log: np.record) -> None:
    """The plant's events at time ``t``: every condition of :class:`PlantEvent` is evaluated,
    and one that holds now and did not at the last step is recorded (a rising edge)."""
    now, value, when = flags.now, flags.value, flags.time_s
    for code in range(now.size):
        now[code] = False
        when[code] = t
    f_c = sig.cable_force_N
    slack = f_c <= 0.0
    now[PlantEvent.SLACK] = slack
    value[PlantEvent.SLACK] = 0.0
    # the snap-load peak after a re-tensioning: reported (at the peak) once the force falls
    if flags.retension_pending:
        if f_c >= flags.retension_peak_N and not slack:
            flags.retension_peak_N = f_c
        else:
            now[PlantEvent.RETENSION] = True
            value[PlantEvent.RETENSION] = flags.retension_peak_N
            when[PlantEvent.RETENSION] = flags.retension_time_s
            flags.retension_pending = False
    if not slack and flags.before[PlantEvent.SLACK]:
        flags.retension_pending = True
        flags.retension_peak_N = f_c
        flags.retension_time_s = t
    now[PlantEvent.END_STOP] = sig.end_stop_contact > 0.0
    value[PlantEvent.END_STOP] = x.x_p
    if p.active_enabled:
        fallback = x.bypass_opening > 0.0  # the bypass opens and stays open
        now[PlantEvent.FALLBACK_PASSIVE] = fallback or flags.before[PlantEvent.FALLBACK_PASSIVE]
        value[PlantEvent.FALLBACK_PASSIVE] = x.p_s
        # once the fallback bypass is open, its make-up holds a chamber at tank pressure
        # (refilled from tank, not cavitating)
        chamber = 0.0
        if not fallback and x.p_a1 <= 0.0:
            chamber = 1.0
        elif not fallback and x.p_a2 <= 0.0:
            chamber = 2.0
        now[PlantEvent.CAVITATION] = chamber > 0.0
        value[PlantEvent.CAVITATION] = chamber
        now[PlantEvent.SPOOL_SATURATION] = sig.spool_saturated > 0.0
        value[PlantEvent.SPOOL_SATURATION] = sig.spool_position_m
        now[PlantEvent.SUPPLY_LOSS] = t >= p.loss_time_s
        value[PlantEvent.SUPPLY_LOSS] = x.p_s
        now[PlantEvent.BALANCE_VALVE] = sig.balance_valve_holding > 0.0
        value[PlantEvent.BALANCE_VALVE] = x.p_a1
        now[PlantEvent.RELIEF_VALVE] = sig.relief_flow_m3_s > 0.0
        value[PlantEvent.RELIEF_VALVE] = x.p_s
    now[PlantEvent.UNSTABLE] = f_c > p.unstable_force_N
    value[PlantEvent.UNSTABLE] = f_c
    interval = p.event_interval_s
    for code in range(now.size):
        if now[code] and not flags.before[code]:
            emit(log, when[code], code, value[code], interval)
        flags.before[code] = now[code]


@jit_entry
def detect_at(t: float, x: np.ndarray, sig: np.ndarray, p: np.ndarray, flags: np.ndarray,
              log: np.ndarray) -> None:
    """:func:`detect` called from Python, each record as an array of one (the dispatcher
    types those from a cached key; a record scalar costs microseconds per argument)."""
    detect(t, x[0], sig[0], p[0], flags[0], log[0])


# --- declaration (sim.declaration) -------------------------------------------------------------

def event_parameters(point: OperatingPoint, gains: ControllerGains) -> dict[str, float]:
    """The 'unstable' threshold and the events' rate limit."""
    sim = point.config.sim
    return dict(unstable_force_N=sim.unstable_force_ratio * static_cable_force(point.config),
                event_interval_s=sim.event_interval_s)


EVENTS = Declaration(
    element="event detector",
    parameters=(
        real("unstable_force_N", "'unstable' event above this cable force"),
        real("event_interval_s", "rate limit of the events of one kind"),
    ),
    parameter_values=event_parameters,
)
