"""What one element of the plant declares about its data (:mod:`sim.layout` assembles them).

Every module that computes part of the plant's right-hand side (the components of
:mod:`sim.components`, the connection :mod:`sim.plant`, the event detector :mod:`sim.events`)
declares, next to its maths, one :class:`Declaration`:

* its **parameters** (named fields, :mod:`sim.records`) and the function that makes their
  values from an :class:`OperatingPoint` and the numeric controller gains, the one place
  where config values become that element's model coefficients;
* its **states**, each with its start value (from the static equilibrium), its typical
  magnitude (the reference path's absolute tolerance) and whether it moves at all;
* its **signals** (algebraic quantities a right-hand-side evaluation reports);
* its **channels** (the time series of a run: channel name, the state or signal it records);
* its **energy flows** of the audit (:mod:`sim.energy`), the supplied and the leaving ones.

A quantity is declared by the module that writes it (a state's rate, a signal) or, for a
parameter, by the element it describes.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING, Callable, Mapping, Union

import numpy as np

from hcctrl.config import Config
from hcctrl.controller import ControllerGains
from hcctrl.dimensioning import Dimensioning, dimension
from sim.records import Quantity, real

if TYPE_CHECKING:  # sim.equilibrium imports a component, which imports this module
    from sim.equilibrium import Equilibrium


@dataclass(frozen=True)
class OperatingPoint:
    """What a run's parameters and start state are made from.

    Attributes
    ----------
    config : Config
    equilibrium : Equilibrium
        ``sim.equilibrium.static_equilibrium(config, gains)``, the state at t = 0.
    engagement_time_s : float
        t_e, when the tension feedback engages after its P-only engagement phase
        (:func:`sim.engagement.engagement_time`); 0 = engaged from t = 0.
    """

    config: Config
    equilibrium: Equilibrium
    engagement_time_s: float = 0.0

    @cached_property
    def dimensioning(self) -> Dimensioning:
        """The sized active cylinder and servo valve (:func:`hcctrl.dimensioning.dimension`),
        computed once for all elements."""
        return dimension(self.config)


ParameterValues = Callable[[OperatingPoint, ControllerGains], Mapping[str, Union[float, bool]]]
RecordValue = Callable[[np.void], float]  # of the parameter record (params[0])


def _zero(point: OperatingPoint) -> float:
    return 0.0


def _one(p: np.void) -> float:
    return 1.0


def _always(p: np.void) -> bool:
    return True


@dataclass(frozen=True)
class State:
    """One state of the plant with what the integrators need to know of it.

    Attributes
    ----------
    quantity : Quantity
        Its field (a float64 scalar).
    start : callable
        Its value at t = 0 from the :class:`OperatingPoint` [unit of the state].
    scale : callable
        Its typical magnitude from the parameter record (``params[0]``), for the reference
        path's absolute tolerances and the linearisation's steps.
    moves : callable
        False (from the parameter record) for a state that stays constant in a run: the
        reference path leaves it out of the integration so that it does not dilute
        solve_ivp's RMS error norm.
    """

    quantity: Quantity
    start: Callable[[OperatingPoint], float] = _zero
    scale: RecordValue = _one
    moves: Callable[[np.void], bool] = _always


def state(name: str, description: str, *,
          start: Callable[[OperatingPoint], float] = _zero, scale: RecordValue = _one,
          moves: Callable[[np.void], bool] = _always) -> State:
    """A state: starts at 0, typical magnitude 1, always moving, unless told otherwise."""
    return State(real(name, description), start, scale, moves)


def _no_parameters(point: OperatingPoint, gains: ControllerGains) -> Mapping[str, float]:
    return {}


@dataclass(frozen=True)
class Declaration:
    """One element's share of the plant's layout (module docstring).

    Attributes
    ----------
    element : str
        What the element is, for messages.
    parameters : tuple of Quantity
    parameter_values : callable
        ``(point, gains) -> {name: value}``, a value for exactly each of ``parameters``.
    states : tuple of State
    signals : tuple of Quantity
    channels : tuple of (str, str)
        (channel name, the state or signal it records), in CSV order.
    energy_supplied, energy_leaving : tuple of str
        Power flows of the energy audit this element writes (``dx.energy_<flow>``): those that
        bring energy into the plant and those that take it out.
    """

    element: str
    parameters: tuple[Quantity, ...] = ()
    parameter_values: ParameterValues = _no_parameters
    states: tuple[State, ...] = ()
    signals: tuple[Quantity, ...] = ()
    channels: tuple[tuple[str, str], ...] = ()
    energy_supplied: tuple[str, ...] = ()
    energy_leaving: tuple[str, ...] = ()
