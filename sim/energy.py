"""Energy audit of a run: the bond-graph power bookkeeping (thesis chapter 5).

Every power flow of the plant is integrated as a state (:data:`sim.layout.ENERGY_FLOWS`, the
states ``energy_<flow>``): supplied - ``pump`` (p_s q_pump), ``vessel_work`` (forces on the
moving cylinder base and the vessel-fixed cable sheaves times the tip velocity),
``winch_work`` (payout against the tension plus the explicit time variation of the stored
energies as L grows: K_c = EA/L, lumped cable mass), ``oil_compressibility_model`` (below);
dissipated or leaving - servo-valve throttling, balance valve, the fallback bypass valve
(after a supply-monitor trip), leakage, viscous and Coulomb friction, end-stop contact
damping, drag, relief valve, the loss-of-supply drain and the power carried back to a
pressurised tank. The stored energies (:func:`sim.plant.stored_energy`,
:data:`sim.plant.STORED_ENERGIES`) are evaluated at the start and the end. The closure residual

    residual = dE_stored - (supplied - dissipated)

then measures the integration error and the consistency of the bookkeeping. One supplied term
is a property of the model, not of a component: the constant-bulk-modulus chamber equations
(6.25)-(6.26) are not energy-conserving for a moving piston (the oil compression energy
V p^2 / 2 beta changes by p^2 V' / 2 beta more than the boundary work the oil does on the
piston); it is booked in closed form as ``oil_compressibility_model`` (order p / 2 beta, ~1-4 %,
of the active cylinder's mechanical power, and mostly reactive) so that it is visible instead
of hidden in the residual. The relative error is |residual| / max(sum of |integrated flows|,
1 J).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

import numpy as np

from sim.layout import ENERGY_FLOWS, N_SUPPLIED
from sim.plant import STORED_ENERGIES, stored_energy

SCALE_FLOOR_J = 1.0  # a run at rest moves no energy: its residual is judged against 1 J


@dataclass(frozen=True)
class EnergyAudit:
    """Where the energy went [J].

    Attributes
    ----------
    flows : Mapping[str, float]
        Integrated power flows, positive = supplied (first four) or dissipated (the rest).
    stored_change : Mapping[str, float]
        Final minus initial stored energies.
    residual_J : float
    relative_error : float
    """

    flows: Mapping[str, float]
    stored_change: Mapping[str, float]
    residual_J: float
    relative_error: float

    def as_dict(self) -> dict[str, float]:
        """Flows and stored changes in one mapping (the SimulationResult's ``energy``)."""
        return {**self.flows, **self.stored_change}


def stored_energies(t: float, x: np.ndarray, params: np.ndarray, z_tip: float,
                    v_tip: float) -> np.ndarray:
    """Stored energies at one instant [J], in :data:`sim.plant.STORED_ENERGIES` order.

    ``x`` and ``params`` are one state and one parameter record (shape (1,)).
    """
    out = np.zeros(1, STORED_ENERGIES.dtype)
    stored_energy(t, np.asarray(x)[0], np.asarray(params)[0], z_tip, v_tip, out[0])
    return STORED_ENERGIES.floats(out).copy()


def energy_audit(params: np.ndarray, t0: float, x0: np.ndarray, tip0: tuple[float, float],
                 t1: float, x1: np.ndarray, tip1: tuple[float, float]) -> EnergyAudit:
    """Audit between two instants from the energy integrators and the stored energies.

    Parameters
    ----------
    params : ndarray
        One plant parameter record (shape (1,)).
    t0, t1 : float
        Start and end time [s].
    x0, x1 : ndarray
        State records (shape (1,)) at t0 and t1, energy integrators included.
    tip0, tip1 : (float, float)
        Crane-tip heave [m] and velocity [m/s] at t0 and t1.
    """
    integrated = np.array([float(np.asarray(x1)[f"energy_{flow}"][0])
                           - float(np.asarray(x0)[f"energy_{flow}"][0]) for flow in ENERGY_FLOWS])
    flows = {name: float(v) for name, v in zip(ENERGY_FLOWS, integrated)}
    e0 = stored_energies(t0, x0, params, *tip0)
    e1 = stored_energies(t1, x1, params, *tip1)
    stored = {name: float(v) for name, v in zip(STORED_ENERGIES.names, e1 - e0)}
    supplied = float(np.sum(integrated[:N_SUPPLIED]))
    dissipated = float(np.sum(integrated[N_SUPPLIED:]))
    residual = float(np.sum(e1 - e0)) - (supplied - dissipated)
    scale = max(float(np.sum(np.abs(integrated))), SCALE_FLOOR_J)
    relative = abs(residual) / scale
    return EnergyAudit(flows=flows, stored_change=stored, residual_J=residual,
                       relative_error=relative)
