"""Numerical linearisation of the nonlinear plant at its static equilibrium (fig. 6.7).

The same compiled right-hand side as the runs, opened at the valve: the position controller is
disconnected (K_p = 0) and the spool position x_v becomes an input, as does an external force
on the sheave (so that F_L = 2 F_c of (6.27) can be perturbed: a sheave force dF acts like
dF_L = -dF). Coulomb friction is left out: at rest it sticks, which has no linearisation,
and (6.33) has none. The Jacobians are central differences.

By default the sheave sees the static cable force (``with_load=False``): F_L is then an input,
exactly as in (6.33), and the x_v -> x_p response is the servo's (fig. 6.7; the passive gas
spring stays in). ``with_load=True`` keeps the cable and load coupled, which adds the lightly
damped cable-load mode at omega_c to the response (drag vanishes at rest).
"""

from __future__ import annotations

from dataclasses import dataclass

import control as ct
import numpy as np

from hcctrl.config import Config
from hcctrl.controller import ControllerGains
from sim.equilibrium import static_equilibrium
from sim.layout import (
    SIGNALS,
    STATES,
    initial_state,
    plant_parameters,
    replaced,
    state_scales,
    tension_gains,
)
from sim.plant import evaluate

# the physical states (sim.layout.STATES); the controller's, the sensor's and the energy
# integrators are left out
STATE_NAMES: tuple[str, ...] = ("x_p", "v_p", "z_lo", "v_lo", "p_a1", "p_a2", "p_p1", "p_p2",
                                "p_s")
INPUT_NAMES: tuple[str, ...] = ("x_v", "F_L")
OUTPUT_NAMES: tuple[str, ...] = ("x_p",)
_INDEX = np.array([STATES.index(name) for name in STATE_NAMES])


@dataclass(frozen=True)
class LinearizedPlant:
    """x' = A x + B u, y = C x + D u about the static equilibrium.

    Attributes
    ----------
    A, B, C, D : ndarray
        States :data:`STATE_NAMES` (SI, deviations), inputs (x_v [m], F_L [N], the load force
        of (6.27), positive down on the sheave), output x_p [m].
    omega_h_rad_s : float
        Hydraulic natural frequency: modulus of the fastest oscillatory eigenvalue pair.
    zeta_h : float
        Its damping ratio.
    eigenvalues : ndarray
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    omega_h_rad_s: float
    zeta_h: float
    eigenvalues: np.ndarray

    def state_space(self) -> ct.StateSpace:
        """The model as a python-control StateSpace (inputs x_v, F_L; output x_p)."""
        return ct.ss(self.A, self.B, self.C, self.D, states=list(STATE_NAMES),
                     inputs=list(INPUT_NAMES), outputs=list(OUTPUT_NAMES))

    def spool_to_piston(self) -> ct.StateSpace:
        """The x_v -> x_p channel (compare with (6.33))."""
        return ct.ss(self.A, self.B[:, :1], self.C, self.D[:, :1])


def linearize_plant(config: Config, *, with_load: bool = False,
                    relative_step: float = 1e-6) -> LinearizedPlant:
    """Linearise the plant numerically at the static equilibrium of ``config``.

    Parameters
    ----------
    config : Config
        The system; ``active.enabled`` must be true (x_v is an input).
    with_load : bool
        Keep the cable and load coupled to the sheave (default: static cable force, F_L input).
    relative_step : float
        Central-difference step relative to each state's typical magnitude.

    Returns
    -------
    LinearizedPlant
    """
    gains = ControllerGains(kp=1.0)  # only to locate the equilibrium's spool opening
    eq = static_equilibrium(config, gains)
    base = plant_parameters(config, gains, eq)
    # x_v is the input: the spool's own dynamics (if configured) are outside this model
    plant = replaced(base, kp=0.0, coulomb_N=0.0, spool_offset_m=eq.spool_m,
                     cable_held=not with_load, spool_omega_rad_s=0.0)
    x0 = initial_state(config, eq)
    tension = tension_gains(gains, None)
    rest = (0.0, 0.0, 0.0)
    n = len(STATE_NAMES)
    dx = STATES.zeros()
    signals = SIGNALS.zeros()

    def f(states: np.ndarray, spool: float, force: float) -> np.ndarray:
        x = x0.copy()
        STATES.floats(x)[_INDEX] = states
        p = replaced(plant, spool_offset_m=eq.spool_m + spool, sheave_force_N=-force)
        evaluate(0.0, x[0], p[0], tension[0], rest, rest, rest, dx[0], signals[0])
        return STATES.floats(dx)[_INDEX]

    scales = state_scales(plant)[_INDEX]
    start = STATES.floats(x0)[_INDEX]
    a = np.zeros((n, n))
    for j in range(n):
        h = relative_step * scales[j]
        xp, xm = start.copy(), start.copy()
        xp[j] += h
        xm[j] -= h
        a[:, j] = (f(xp, 0.0, 0.0) - f(xm, 0.0, 0.0)) / (2.0 * h)
    h_xv = relative_step * config.valve.spool_max_m
    h_f = relative_step * max(float(base[0]["static_cable_force_N"]), 1.0)
    b = np.column_stack([(f(start, h_xv, 0.0) - f(start, -h_xv, 0.0)) / (2.0 * h_xv),
                         (f(start, 0.0, h_f) - f(start, 0.0, -h_f)) / (2.0 * h_f)])
    c = np.zeros((1, n))
    c[0, STATE_NAMES.index("x_p")] = 1.0
    d = np.zeros((1, 2))
    eig = np.linalg.eigvals(a)
    oscillatory = eig[np.abs(eig.imag) > 1e-9]
    fastest = oscillatory[np.argmax(np.abs(oscillatory))] if oscillatory.size else np.nan
    omega = float(np.abs(fastest))
    zeta = float(-fastest.real / omega) if oscillatory.size else float("nan")
    return LinearizedPlant(A=a, B=b, C=c, D=d, omega_h_rad_s=omega, zeta_h=zeta,
                           eigenvalues=eig)
