"""Crane-tip heave as a time function: the data object the nonlinear plant consumes.

Built by :func:`hcctrl.vessel.crane_tip_motion` from the sea state and vessel (RAO,
prescribed heave, or a replayed log). Two representations:

* a sum of components z(t) = sum a_n cos(w_n t + phi_n), the convention of :mod:`hcctrl.rao` (3.11), with
  analytic velocity and acceleration;
* a sampled series (a replayed log) on a uniform grid, interpolated by a cubic spline.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicSpline


@dataclass(frozen=True, eq=False)
class TipMotion:
    """Vertical motion of the crane tip, z up, earth-fixed [m].

    Attributes
    ----------
    omega_rad_s, amplitude_m, phase_rad : ndarray or None
        Component frequencies [rad/s], amplitudes [m] and phases [rad] of
        z(t) = sum a_n cos(w_n t + phi_n).
    time_s, heave_m : ndarray or None
        A sampled series instead (uniform time grid), for replayed logs.
    description : str
        What produced it, for reports.
    """

    omega_rad_s: np.ndarray | None = None
    amplitude_m: np.ndarray | None = None
    phase_rad: np.ndarray | None = None
    time_s: np.ndarray | None = None
    heave_m: np.ndarray | None = None
    description: str = ""

    def __post_init__(self) -> None:
        components = self.omega_rad_s is not None
        sampled = self.time_s is not None
        if components == sampled:
            raise ValueError("TipMotion needs either components or a sampled series, not both")
        if sampled:
            object.__setattr__(self, "_spline", CubicSpline(self.time_s, self.heave_m))

    @property
    def is_sampled(self) -> bool:
        """True for a replayed series, False for a component sum."""
        return self.time_s is not None

    def _derivative(self, t: np.ndarray | float, order: int) -> np.ndarray:
        t = np.asarray(t, dtype=float)
        if self.is_sampled:
            return self._spline(t, order)
        phase = np.multiply.outer(t, self.omega_rad_s) + self.phase_rad
        w = self.omega_rad_s ** order
        if order % 2 == 0:
            terms = np.cos(phase) * (w * self.amplitude_m * (-1) ** (order // 2))
        else:
            terms = np.sin(phase) * (w * self.amplitude_m * (-1) ** ((order + 1) // 2))
        return terms.sum(axis=-1)

    def heave(self, t: np.ndarray | float) -> np.ndarray:
        """Heave z_tip(t) [m]."""
        return self._derivative(t, 0)

    def velocity(self, t: np.ndarray | float) -> np.ndarray:
        """Heave velocity [m/s]."""
        return self._derivative(t, 1)

    def acceleration(self, t: np.ndarray | float) -> np.ndarray:
        """Heave acceleration [m/s^2]."""
        return self._derivative(t, 2)
