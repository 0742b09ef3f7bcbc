"""Nonlinear verification of the heave compensator (thesis sections 6.1-6.9).

``run_simulation(config, gains, tip=None) -> SimulationResult`` is the entry point; the plant
is built from bond-graph components (:mod:`sim.components`) composed in one compiled
right-hand side (:mod:`sim.plant`) with a fixed-step and a solve_ivp integrator
(:mod:`sim.integrate`); its parameters, states, signals and channels are declared by name in
:mod:`sim.layout`.
"""

from sim.events import EVENT_KINDS, Event
from sim.layout import CHANNELS
from sim.result import SimulationResult
from sim.run import run_simulation

__all__ = ["CHANNELS", "EVENT_KINDS", "Event", "SimulationResult", "run_simulation"]
