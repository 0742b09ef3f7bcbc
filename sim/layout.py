"""The plant's layout: every parameter, state, signal and output channel by name, assembled
from the declarations of the plant's elements, and their values from a Config.

Each module that computes part of the plant declares its own data next to its maths, one
:class:`sim.declaration.Declaration`: its parameters with the function that makes their values
from the config, its states with their start values (the static equilibrium of
:mod:`sim.equilibrium`) and scales, its signals, its output channels and its energy flows.
This module joins them, in the fixed order of :data:`ELEMENTS`, into the records compiled code
reads by name (:mod:`sim.records`): ``p.kp``, ``x.p_a1``, ``dx.p_a1 = ...``,
``sig.cable_force_N = ...``. Every offset, the CSV column order and the energy audit's
bookkeeping are derived from them. Adding an element to the plant is an edit in its module
(its declaration and its maths); a name declared twice is refused on import.

* :data:`ELEMENTS` -- the connection (:mod:`sim.plant`), the sheave, cable, winch and load
  (:mod:`sim.components.mechanics`), the passive gas cylinder (:mod:`~sim.components.gas`),
  the active cylinder and supply line (:mod:`~sim.components.hydraulics`), the servo valve
  (:mod:`~sim.components.valve`), the supply and fault reaction
  (:mod:`~sim.components.supply`), the motion sensor (:mod:`~sim.components.sensor`), the
  controller (:mod:`~sim.components.controller`) and the event detector (:mod:`sim.events`);
  each layout lists the elements' fields in this order, and each element's in its own;
* :data:`PARAMETERS` -- coefficients of the model, SI units (:func:`plant_parameters` makes them
  from a Config: the elements' parameter functions are the only places where config values
  become model coefficients);
* :data:`STATES` -- what the integrators integrate (:func:`initial_state`,
  :func:`state_scales`, :func:`present_states`), ending with one integrator per energy flow
  of the audit (:data:`ENERGY_FLOWS`: the elements' supplied flows, then their leaving ones);
* :data:`SIGNALS` -- algebraic quantities a right-hand-side evaluation reports (for the output
  channels and the event detector);
* :data:`CHANNELS` -- the time series of a run, in CSV order, each a state or a signal;
* :data:`TENSION_GAINS` -- the tension feedback's gains over the cable length.
"""

from __future__ import annotations

import numpy as np

from hcctrl.config import Config
from hcctrl.controller import ControllerGains, TensionGainTable
from sim.components.controller import CONTROLLER
from sim.components.gas import GAS
from sim.components.hydraulics import HYDRAULICS
from sim.components.mechanics import MECHANICS
from sim.components.sensor import SENSOR
from sim.components.supply import SUPPLY
from sim.components.valve import VALVE
from sim.declaration import Declaration, OperatingPoint, state
from sim.equilibrium import Equilibrium
from sim.events import EVENTS
from sim.plant import PLANT
from sim.records import Layout, compiled_sources_fingerprint, count, table, unique_names

ELEMENTS: tuple[Declaration, ...] = (PLANT, MECHANICS, GAS, HYDRAULICS, VALVE, SUPPLY, SENSOR,
                                     CONTROLLER, EVENTS)

PARAMETERS = Layout("plant parameter",
                    (quantity for element in ELEMENTS for quantity in element.parameters),
                    fingerprint=compiled_sources_fingerprint())

# power flows of the energy audit (sim.energy): the first N_SUPPLIED bring energy in
ENERGY_FLOWS: tuple[str, ...] = (
    *(flow for element in ELEMENTS for flow in element.energy_supplied),
    *(flow for element in ELEMENTS for flow in element.energy_leaving),
)
N_SUPPLIED = sum(len(element.energy_supplied) for element in ELEMENTS)


def _energy_scale(p: np.void) -> float:
    return 1e6  # [J]


_STATES = (
    *(state_ for element in ELEMENTS for state_ in element.states),
    *(state(f"energy_{flow}", f"integrated power flow '{flow}' of the audit [J]",
            scale=_energy_scale) for flow in ENERGY_FLOWS),
)
STATES = Layout("state", (state_.quantity for state_ in _STATES))

SIGNALS = Layout("signal", (quantity for element in ELEMENTS for quantity in element.signals))

# The time series of every run, in CSV order (SI units, names say the unit): channel name,
# the state or signal it records
CHANNEL_SOURCES: tuple[tuple[str, str], ...] = tuple(
    channel for element in ELEMENTS for channel in element.channels)
CHANNELS: tuple[str, ...] = unique_names("channel", (name for name, _ in CHANNEL_SOURCES))
# where each channel comes from in the vector [state floats, signal floats]
CHANNEL_SOURCE_INDEX = np.array(
    [STATES.index(source) if source in STATES else len(STATES) + SIGNALS.index(source)
     for _, source in CHANNEL_SOURCES], dtype=np.int64)


# The tension feedback's gains K_I [m/(N s)] and K_P [m/N] as functions of the cable length:
# knots (lengths increasing) interpolated linearly, constant beyond the ends; one knot for
# gains that do not change (sim.components.controller.gains_at)
MAX_TENSION_KNOTS = 128
TENSION_GAINS = Layout("tension-gain field", (
    count("knots", "knots in use, >= 1"),
    table("lengths_m", "knot lengths, increasing [m]", "f8", MAX_TENSION_KNOTS),
    table("integral_gains", "K_I at the knots [m/(N s)]", "f8", MAX_TENSION_KNOTS),
    table("proportional_gains", "K_P at the knots [m/N]", "f8", MAX_TENSION_KNOTS),
))


def tension_gains(gains: ControllerGains, table: TensionGainTable | None) -> np.ndarray:
    """One :data:`TENSION_GAINS` record (shape (1,)): the knots of a
    :class:`hcctrl.controller.TensionGainTable`, or without one the constant K_I, K_P of
    ``gains`` (one knot).

    Raises
    ------
    ValueError
        A table of more than :data:`MAX_TENSION_KNOTS` knots.
    """
    if table is None:
        lengths, k_i, k_p = (0.0,), (gains.tension_integral_gain,), \
            (gains.tension_proportional_gain,)
    else:
        lengths, k_i, k_p = table.lengths_m, table.integral_gains, table.proportional_gains
    n = len(lengths)
    if n > MAX_TENSION_KNOTS:
        raise ValueError(f"a tension gain table of {n} knots: the plant takes at most "
                         f"{MAX_TENSION_KNOTS}")
    record = TENSION_GAINS.zeros()
    record["knots"] = n
    record["lengths_m"][0, :n] = lengths
    record["integral_gains"][0, :n] = k_i
    record["proportional_gains"][0, :n] = k_p
    return record


def plant_parameters(config: Config, gains: ControllerGains, equilibrium: Equilibrium,
                     engagement_time_s: float = 0.0) -> np.ndarray:
    """Model coefficients for ``config`` with the numeric controller ``gains``: every
    element's parameter function (:data:`ELEMENTS`).

    Parameters
    ----------
    config : Config
    gains : ControllerGains
        K_p and the drift remedy's rates (the tension gains: :func:`tension_gains`).
    equilibrium : Equilibrium
        ``sim.equilibrium.static_equilibrium(config, gains)`` (the cable geometry's reference).
    engagement_time_s : float
        t_e, when the tension feedback engages after its averaging phase
        (:func:`sim.engagement.engagement_time`); 0 = engaged from t = 0.

    Returns
    -------
    ndarray
        One :data:`PARAMETERS` record, shape (1,) (``params[0]["kp"]``).

    Raises
    ------
    ValueError
        An element's function does not give exactly the parameters it declares.
    """
    point = OperatingPoint(config, equilibrium, engagement_time_s)
    values: dict[str, float | bool] = {}
    for element in ELEMENTS:
        given = element.parameter_values(point, gains)
        declared = [quantity.name for quantity in element.parameters]
        if set(given) != set(declared):
            raise ValueError(f"the {element.element}'s parameter values do not match its "
                             f"declaration: missing {[n for n in declared if n not in given]}, "
                             f"undeclared {[n for n in given if n not in declared]}")
        values.update(given)
    return PARAMETERS.pack(values)


def replaced(params: np.ndarray, **changes: float | bool) -> np.ndarray:
    """A copy of a parameter record (shape (1,)) with some fields changed (names checked)."""
    unknown = [name for name in changes if name not in PARAMETERS]
    if unknown:
        raise ValueError(f"no plant parameter named {unknown}")
    copy = params.copy()
    for name, value in changes.items():
        copy[name] = value
    return copy


def initial_state(config: Config, equilibrium: Equilibrium,
                  engagement_time_s: float = 0.0) -> np.ndarray:
    """The static equilibrium as one :data:`STATES` record (shape (1,)): each state's declared
    start value (energy integrators at 0, the controller's tracked static force at the value it
    believes, the dynamic spool at its equilibrium opening; the tension feedback engaged unless
    an engagement phase, ``engagement_time_s`` > 0, comes first)."""
    point = OperatingPoint(config, equilibrium, engagement_time_s)
    x0 = STATES.zeros()
    for state_ in _STATES:
        x0[state_.quantity.name] = state_.start(point)
    return x0


def state_scales(params: np.ndarray) -> np.ndarray:
    """Typical magnitude of every state (float vector in :data:`STATES` order), for the
    reference path's absolute tolerances: each state's declared scale."""
    p = params[0]
    return np.array([state_.scale(p) for state_ in _STATES], dtype=np.float64)


def present_states(params: np.ndarray) -> np.ndarray:
    """Which states can move (bool vector in :data:`STATES` order): those of an absent heave
    filter or spool dynamics stay constant, and the reference path leaves them out of the
    integration so that they do not dilute solve_ivp's RMS error norm; so does the
    engagement's mode (changed only by its reset) (each state's declared ``moves``)."""
    p = params[0]
    return np.array([bool(state_.moves(p)) for state_ in _STATES], dtype=bool)
