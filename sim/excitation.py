"""Crane-tip kinematics for the compiled integrators, from a :class:`hcctrl.tip_motion.TipMotion`.

Two representations, both with the ramp-in applied here (a C2 quintic smoothstep over
``sim.ramp_s``, so the acceleration starts continuously from rest):

* harmonic: z = sum a_n cos(w_n t + phi_n), evaluated by rotating the phasors step by step in
  the fixed-step loop (exact trigonometric values are restored periodically) or directly at
  any t for the reference path;
* sampled (replayed log): the TipMotion's cubic spline, as piecewise-polynomial coefficients on
  its breakpoints.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from hcctrl.tip_motion import TipMotion

Kinematics = tuple[float, float, float]  # (z [m], z' [m/s], z'' [m/s^2])
RESYNC_STEPS = 4096  # phasor recurrence re-anchored to exact cos/sin this often



@dataclass(frozen=True, eq=False)
class Excitation:
    """Arrays describing the tip motion to the compiled code (:meth:`compiled`).

    Attributes
    ----------
    harmonic : bool
        A sum of harmonic components (else a sampled record and its spline).
    omega_rad_s, amplitude_m, phase_rad : ndarray
        Components (empty for sampled).
    breaks_s : ndarray
        Spline breakpoints (empty for harmonic).
    coefficients : ndarray
        Spline coefficients, shape (4, len(breaks) - 1) (scipy PPoly layout).
    ramp_s : float
        Ramp-in duration [s].
    """

    harmonic: bool
    omega_rad_s: np.ndarray
    amplitude_m: np.ndarray
    phase_rad: np.ndarray
    breaks_s: np.ndarray
    coefficients: np.ndarray
    ramp_s: float

    def compiled(self) -> tuple:
        """The fields in order as a plain tuple, the form compiled functions take: its numba
        type names no Python class, so numba's cache index of a function stays loadable
        whatever becomes of this class."""
        return (self.harmonic, self.omega_rad_s, self.amplitude_m, self.phase_rad,
                self.breaks_s, self.coefficients, self.ramp_s)


def excitation(tip: TipMotion, ramp_s: float) -> Excitation:
    """Compile-ready form of ``tip`` with a ramp-in of ``ramp_s`` seconds."""
    empty = np.zeros(0)
    if tip.is_sampled:
        spline = tip._spline  # noqa: SLF001 - the TipMotion's own interpolant, reused as is
        return Excitation(False, empty, empty, empty, np.ascontiguousarray(spline.x),
                          np.ascontiguousarray(spline.c), float(ramp_s))
    return Excitation(True, np.ascontiguousarray(tip.omega_rad_s, dtype=float),
                      np.ascontiguousarray(tip.amplitude_m, dtype=float),
                      np.ascontiguousarray(tip.phase_rad, dtype=float), empty,
                      np.zeros((4, 0)), float(ramp_s))


@njit(cache=True)
def ramp(t: float, ramp_s: float) -> tuple[float, float, float]:
    """Quintic smoothstep r(t) = 10 s^3 - 15 s^4 + 6 s^5, s = t / T_r, and r', r''."""
    if ramp_s <= 0.0 or t >= ramp_s:
        return 1.0, 0.0, 0.0
    if t <= 0.0:
        return 0.0, 0.0, 0.0
    s = t / ramp_s
    r = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s)
    dr = 30.0 * s * s * (1.0 - s) * (1.0 - s) / ramp_s
    ddr = 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s) / (ramp_s * ramp_s)
    return r, dr, ddr


@njit(cache=True)
def apply_ramp(t: float, ramp_s: float, motion: Kinematics) -> Kinematics:
    """Ramped kinematics of r(t) z(t): (r z, r v + r' z, r a + 2 r' v + r'' z)."""
    z, v, a = motion
    r, dr, ddr = ramp(t, ramp_s)
    return r * z, r * v + dr * z, r * a + 2.0 * dr * v + ddr * z


@njit(cache=True)
def harmonic_at(t: float, omega: np.ndarray, amp: np.ndarray,
                phase: np.ndarray) -> tuple[float, float, float]:
    """Unramped z, z', z'' of the component sum at ``t`` (direct evaluation)."""
    z = 0.0
    v = 0.0
    a = 0.0
    for n in range(omega.size):
        c = math.cos(omega[n] * t + phase[n])
        s = math.sin(omega[n] * t + phase[n])
        z += amp[n] * c
        v -= amp[n] * omega[n] * s
        a -= amp[n] * omega[n] * omega[n] * c
    return z, v, a


@njit(cache=True)
def phasor_sum(amp: np.ndarray, aw: np.ndarray, aw2: np.ndarray, cos_phase: np.ndarray,
               sin_phase: np.ndarray) -> tuple[float, float, float]:
    """z, z', z'' of the component sum from the components' current cos/sin of phase.

    ``aw`` = a_n w_n and ``aw2`` = a_n w_n^2 are precomputed by the caller (the fixed-step
    loop advances the phasors by rotation and calls this every step).
    """
    z = 0.0
    v = 0.0
    a = 0.0
    for j in range(amp.size):
        z += amp[j] * cos_phase[j]
        v -= aw[j] * sin_phase[j]
        a -= aw2[j] * cos_phase[j]
    return z, v, a


@njit(cache=True)
def delayed_phasor_sum(amp: np.ndarray, aw: np.ndarray, aw2: np.ndarray,
                       cos_phase: np.ndarray, sin_phase: np.ndarray, cos_delay: np.ndarray,
                       sin_delay: np.ndarray) -> tuple[float, float, float]:
    """z, z', z'' of the component sum a delay tau earlier, from the current phasors.

    Each phasor is rotated back by w_n tau (``cos_delay``, ``sin_delay`` = cos, sin of
    w_n tau): cos(phi - w tau) = cos phi cos w tau + sin phi sin w tau, and likewise sin.
    """
    z = 0.0
    v = 0.0
    a = 0.0
    for j in range(amp.size):
        c = cos_phase[j] * cos_delay[j] + sin_phase[j] * sin_delay[j]
        s = sin_phase[j] * cos_delay[j] - cos_phase[j] * sin_delay[j]
        z += amp[j] * c
        v -= aw[j] * s
        a -= aw2[j] * c
    return z, v, a


@njit(cache=True)
def sampled_at(t: float, breaks: np.ndarray, coef: np.ndarray) -> tuple[float, float, float]:
    """Unramped z, z', z'' of the cubic spline at ``t`` (held at the end values outside)."""
    n = breaks.size - 1
    if t <= breaks[0]:
        i = 0
        t = breaks[0]
    elif t >= breaks[n]:
        i = n - 1
        t = breaks[n]
    else:  # bisection: breaks[i] <= t < breaks[i + 1]
        i, upper = 0, n
        while upper - i > 1:
            middle = (i + upper) // 2
            if breaks[middle] <= t:
                i = middle
            else:
                upper = middle
    d = t - breaks[i]
    c0, c1, c2, c3 = coef[0, i], coef[1, i], coef[2, i], coef[3, i]
    z = ((c0 * d + c1) * d + c2) * d + c3
    v = (3.0 * c0 * d + 2.0 * c1) * d + c2
    a = 6.0 * c0 * d + 2.0 * c1
    return z, v, a


@njit(cache=True)
def tip_at(t: float, source: tuple) -> Kinematics:
    """Ramped crane-tip heave [m], velocity [m/s] and acceleration [m/s^2] at ``t`` of the
    tip motion ``source`` (:meth:`Excitation.compiled`)."""
    harmonic, omega, amp, phase, breaks, coef, ramp_s = source
    if harmonic:
        motion = harmonic_at(t, omega, amp, phase)
    else:
        motion = sampled_at(t, breaks, coef)
    return apply_ramp(t, ramp_s, motion)


@njit(cache=True)
def hermite_midpoint(h: float, start: Kinematics, end: Kinematics) -> Kinematics:
    """z, z', z'' at the midpoint of a step of length ``h`` from the quintic Hermite
    interpolant of (z, z', z'') at both ends; error O(h^6 z^(6)), O(h^4 z^(6)) for z''."""
    z0, v0, a0 = start
    z1, v1, a1 = end
    z = 0.5 * (z0 + z1) + 5.0 / 32.0 * h * (v0 - v1) + h * h / 64.0 * (a0 + a1)
    v = 15.0 / (8.0 * h) * (z1 - z0) - 7.0 / 16.0 * (v0 + v1) + h / 32.0 * (a1 - a0)
    a = 1.5 / h * (v1 - v0) - 0.25 * (a0 + a1)
    return z, v, a


@njit(cache=True)
def resync_due(step: int) -> bool:
    """Whether step number ``step`` takes exact phasors (:func:`resync_phasors`) instead of a
    rotation: every :data:`RESYNC_STEPS` steps, so that the recurrence's rounding does not
    accumulate."""
    return step % RESYNC_STEPS == 0


@njit(cache=True)
def rotate_phasors(cos_phase: np.ndarray, sin_phase: np.ndarray, cos_step: np.ndarray,
                   sin_step: np.ndarray) -> None:
    """Advance the components' phasors (cos, sin of w_n t + phi_n, in place) by one step:
    a rotation by (``cos_step``, ``sin_step``) = (cos, sin) of w_n dt."""
    for j in range(cos_phase.size):
        c = cos_phase[j] * cos_step[j] - sin_phase[j] * sin_step[j]
        sin_phase[j] = sin_phase[j] * cos_step[j] + cos_phase[j] * sin_step[j]
        cos_phase[j] = c


@njit(cache=True)
def resync_phasors(t: float, cos_phase: np.ndarray, sin_phase: np.ndarray, omega: np.ndarray,
                   phase: np.ndarray) -> None:
    """The components' phasors at ``t`` from the exact cos and sin (in place)."""
    for j in range(cos_phase.size):
        arg = omega[j] * t + phase[j]
        cos_phase[j] = math.cos(arg)
        sin_phase[j] = math.sin(arg)
