"""Vessel motion RAOs: complex response per unit wave amplitude of heave, roll and pitch.

Internal convention, which every source is converted to once, when it is read:

* axes x forward, y to port, z up; heave xi3 up [m/m], roll phi about x [rad/m], pitch theta
  about y [rad/m] (positive pitch = bow down), so a point (x, y) moves z = xi3 + y phi - x theta;
* a response xi(t) = |H| a cos(w t + eps + arg H) to the wave a cos(w t + eps) at the origin:
  arg H is a phase lead;
* heading = direction the waves propagate to, measured from the bow (x) towards port (y),
  in degrees: 180 = head seas, 0 = following seas, 90 = waves travelling to port (beam seas
  from starboard);
* angular frequency [rad/s].

An RAO is anything with ``evaluate(omega_rad_s, heading_deg) -> MotionRAO``: a tabulated
:class:`RAOTable` (CSV or WAMIT import, :mod:`hcctrl.rao_io`) or the closed form of
:mod:`hcctrl.rao_closed_form`; :func:`hcctrl.vessel.rao_from_config` picks the configured one.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from hcctrl.errors import ConfigError

DOFS = ("heave", "roll", "pitch")
FIELD = "vessel.rao"
INTERPOLATIONS = ("amplitude-phase", "re-im")  # vessel.rao_interpolation
PHASE_STEP_WARN_DEG = 60.0  # a larger phase turn between neighbouring rows is warned about
PHASE_CHECK_AMPLITUDE = 0.01  # ... where both amplitudes exceed this share of the DOF's largest


class RAOPhaseStepWarning(UserWarning):
    """An RAO table too coarse for interpolation: the phase turns a lot between two rows."""


@dataclass(frozen=True, eq=False)
class MotionRAO:
    """Complex heave, roll and pitch responses at a set of frequencies.

    Attributes
    ----------
    heave : ndarray of complex
        xi3 per wave amplitude [m/m].
    roll, pitch : ndarray of complex
        phi, theta per wave amplitude [rad/m].
    """

    heave: np.ndarray
    roll: np.ndarray
    pitch: np.ndarray

    def at_point(self, x_m: float, y_m: float) -> np.ndarray:
        """Vertical response of the vessel point (x, y): H3 + y H4 - x H5 [m/m] (small angles)."""
        return self.heave + y_m * self.roll - x_m * self.pitch


class RAO(Protocol):
    """What the vessel-motion code needs of an RAO."""

    def evaluate(self, omega_rad_s: np.ndarray | float, heading_deg: float) -> MotionRAO:
        """Responses at angular frequencies omega [rad/s] for waves of one heading [deg]."""
        ...


def _wrap_pi(angle_rad: np.ndarray) -> np.ndarray:
    """Angle in [-pi, pi) [rad]."""
    return np.mod(angle_rad + np.pi, 2.0 * np.pi) - np.pi


def _wrap_heading(heading_deg: np.ndarray | float) -> np.ndarray:
    """Heading in [0, 360) [deg]."""
    return np.mod(np.asarray(heading_deg, dtype=float), 360.0)


@dataclass(frozen=True, eq=False)
class RAOTable:
    """A tabulated RAO: frequency x heading -> complex response per DOF (internal convention).

    Interpolation is linear in frequency and in heading, either on the amplitude and the
    unwrapped phase (``"amplitude-phase"``, the default) or on the real and imaginary parts
    (``"re-im"``). Where the phase turns by dphi between two rows, the Re/Im chord shortens the
    amplitude midway by cos(dphi/2) (13 % at 60 deg, 50 % at 120 deg); amplitude and phase
    follow a response whose amplitude and phase vary smoothly, as an RAO's do. Headings are
    blended the same way, the phase along the shorter arc. Queries outside the tabulated
    frequencies or headings raise :class:`ConfigError` (field ``vessel.rao``): nothing is
    extrapolated.

    Attributes
    ----------
    omega_rad_s : ndarray, shape (n,)
        Increasing angular frequencies [rad/s].
    heading_deg : ndarray, shape (m,)
        Increasing headings in [0, 360) [deg].
    heave, roll, pitch : ndarray of complex, shape (n, m)
        Responses [m/m, rad/m, rad/m].
    source : str
        Where the table came from (for messages).
    interpolation : str
        One of :data:`INTERPOLATIONS`.
    """

    omega_rad_s: np.ndarray
    heading_deg: np.ndarray
    heave: np.ndarray
    roll: np.ndarray
    pitch: np.ndarray
    source: str = "<table>"
    interpolation: str = "amplitude-phase"

    def __post_init__(self) -> None:
        w = np.asarray(self.omega_rad_s, dtype=float)
        h = _wrap_heading(self.heading_deg)
        order = np.argsort(h)
        object.__setattr__(self, "omega_rad_s", w)
        object.__setattr__(self, "heading_deg", h[order])
        for dof in DOFS:
            values = np.asarray(getattr(self, dof), dtype=complex)
            if values.shape != (w.size, h.size):
                raise ValueError(f"{dof} has shape {values.shape}, expected {(w.size, h.size)}")
            object.__setattr__(self, dof, values[:, order])
        if w.size < 2 or np.any(np.diff(w) <= 0.0):
            raise ValueError("RAO frequencies must be at least two, strictly increasing")
        if np.any(np.diff(self.heading_deg) <= 0.0):
            raise ValueError("RAO headings must be distinct")
        if self.interpolation not in INTERPOLATIONS:
            raise ValueError(f"interpolation must be one of {INTERPOLATIONS}")

    def evaluate(self, omega_rad_s: np.ndarray | float, heading_deg: float) -> MotionRAO:
        """Interpolated responses at frequencies omega [rad/s] for one heading [deg].

        Parameters
        ----------
        omega_rad_s : ndarray or float
            Angular frequencies [rad/s].
        heading_deg : float
            Wave heading [deg], internal convention.

        Raises
        ------
        ConfigError
            (field ``vessel.rao``) a frequency outside the table's range, or a heading it does
            not cover; the message names the sea keys that asked for it.
        """
        w = np.atleast_1d(np.asarray(omega_rad_s, dtype=float))
        lo, hi = self.omega_rad_s[0], self.omega_rad_s[-1]
        if w.min() < lo or w.max() > hi:
            bad = w.min() if w.min() < lo else w.max()
            raise ConfigError(FIELD, self.source,
                              f"expected a table covering the requested frequencies: {bad:g} rad/s "
                              f"is outside its range {lo:g}-{hi:g} rad/s (nothing is "
                              "extrapolated; keep sea.omega_min_rad_s, sea.omega_max_rad_s and "
                              "sea.period_s inside it)")
        columns, weights = self._heading_weights(heading_deg)
        out = {}
        for dof in DOFS:
            table = getattr(self, dof)
            if self.interpolation == "re-im":
                out[dof] = sum(weight * (np.interp(w, self.omega_rad_s, table[:, j].real)
                                         + 1j * np.interp(w, self.omega_rad_s, table[:, j].imag))
                               for j, weight in zip(columns, weights))
                continue
            amp = sum(weight * np.interp(w, self.omega_rad_s, np.abs(table[:, j]))
                      for j, weight in zip(columns, weights))
            phases = [np.interp(w, self.omega_rad_s, np.unwrap(np.angle(table[:, j])))
                      for j in columns]
            phase = phases[0]
            if len(phases) == 2:  # towards the second heading along the shorter arc
                phase = phase + weights[1] * _wrap_pi(phases[1] - phases[0])
            out[dof] = amp * np.exp(1j * phase)
        return MotionRAO(**out)

    def phase_steps(self) -> list[tuple[str, float, float, float, float]]:
        """Neighbouring rows whose phase turns by more than :data:`PHASE_STEP_WARN_DEG`.

        Only pairs where both amplitudes exceed :data:`PHASE_CHECK_AMPLITUDE` times the DOF's
        largest (a phase of a vanishing response means nothing).

        Returns
        -------
        list of (dof, heading [deg], omega_a, omega_b [rad/s], turn [deg])
            The largest turn per DOF and heading.
        """
        found = []
        for dof in DOFS:
            table = getattr(self, dof)
            amp = np.abs(table)
            if amp.max() == 0.0:
                continue
            big = amp > PHASE_CHECK_AMPLITUDE * amp.max()
            turn = np.degrees(np.abs(np.diff(np.unwrap(np.angle(table), axis=0), axis=0)))
            turn = np.where(big[1:] & big[:-1], turn, 0.0)
            for j, heading in enumerate(self.heading_deg):
                i = int(np.argmax(turn[:, j]))
                if turn[i, j] > PHASE_STEP_WARN_DEG:
                    found.append((dof, float(heading), float(self.omega_rad_s[i]),
                                  float(self.omega_rad_s[i + 1]), float(turn[i, j])))
        return found

    def warn_coarse_phase(self) -> None:
        """Warn (:class:`RAOPhaseStepWarning`) about each DOF whose phase turns too fast."""
        by_dof: dict[str, tuple[str, float, float, float, float]] = {}
        for step in self.phase_steps():
            if step[0] not in by_dof or step[4] > by_dof[step[0]][4]:
                by_dof[step[0]] = step
        for dof, heading, w_a, w_b, turn in by_dof.values():
            warnings.warn(f"{FIELD} = {self.source}: the {dof} phase turns by {turn:.0f} deg "
                          f"between {w_a:g} and {w_b:g} rad/s (heading {heading:g} deg), more "
                          f"than {PHASE_STEP_WARN_DEG:g} deg; a finer table interpolates "
                          "better", RAOPhaseStepWarning, stacklevel=2)

    def _heading_weights(self, heading_deg: float) -> tuple[list[int], list[float]]:
        h = float(_wrap_heading(heading_deg))
        table = self.heading_deg
        exact = np.flatnonzero(np.isclose(table, h, atol=1e-6))
        if exact.size:
            return [int(exact[0])], [1.0]
        # Neighbours on the circle: the table may wrap through 0/360 (e.g. 330, 0, 30).
        n = table.size
        for j in range(n):
            a, b = table[j], table[(j + 1) % n]
            span = (b - a) % 360.0
            if n > 1 and 0.0 < span <= 180.0 and (h - a) % 360.0 < span:
                t = ((h - a) % 360.0) / span
                return [j, (j + 1) % n], [1.0 - t, t]
        raise ConfigError(FIELD, self.source,
                          f"expected a table covering sea.heading_deg = {heading_deg:g} deg: it "
                          f"has {', '.join(f'{x:g}' for x in table)} deg (interpolated between "
                          "neighbours at most 180 deg apart)")
