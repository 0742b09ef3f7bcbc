"""Crane-tip kinematics for the compiled integrators, from a :class:`hcctrl.tip_motion.TipMotion`.

Two representations, both with the ramp-in applied here (a C2 quintic smoothstep over
``sim.ramp_s``, so the acceleration starts continuously from rest):

* harmonic: z = sum a_n cos(w_n t + phi_n) = Re sum a_n e^{i(w_n t + phi_n)}, evaluated in
  the fixed-step loop by rotating the phasors step by step and summing them in one vectorised
  pass (:func:`rotate_phasors`; exact values every :data:`RESYNC_STEPS` steps), the step's
  midpoint from the quintic Hermite interpolant of its ends; directly at any t for the
  reference path (:func:`tip_at`);
* sampled (replayed log): the TipMotion's cubic spline, as piecewise-polynomial coefficients on
  its breakpoints (the fixed-step loop walks the pieces forward, :func:`next_piece_index`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hcctrl.tip_motion import TipMotion
from sim.compiled import jit_entry, jit_inline, jit_internal, jit_vectorised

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


@jit_entry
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


@jit_internal
def apply_ramp(t: float, ramp_s: float, motion: Kinematics) -> Kinematics:
    """Ramped kinematics of r(t) z(t): (r z, r v + r' z, r a + 2 r' v + r'' z)."""
    z, v, a = motion
    r, dr, ddr = ramp(t, ramp_s)
    return r * z, r * v + dr * z, r * a + 2.0 * dr * v + ddr * z


@jit_internal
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


@jit_vectorised
def phasor_sum(re: np.ndarray, im: np.ndarray, omega: np.ndarray,
               omega2: np.ndarray) -> Kinematics:
    """z, z', z'' of the component sum from the components' phasors a_n e^{i(w_n t + phi_n)}
    (``re``, ``im``), ``omega2`` = w_n^2: z = sum re, z' = -sum w im, z'' = -sum w^2 re. The
    sum may be reassociated (vectorised): its rounding then depends on the vector width, at
    the 1e-16 relative level."""
    z = 0.0
    v = 0.0
    a = 0.0
    for j in range(re.size):
        z += re[j]
        v -= omega[j] * im[j]
        a -= omega2[j] * re[j]
    return z, v, a


@jit_internal
def spline_piece(t: float, breaks: np.ndarray, coef: np.ndarray, i: int) -> Kinematics:
    """Unramped z, z', z'' of piece ``i`` of the cubic spline at ``t``, ``t`` held to the
    spline's span (the end values outside)."""
    t = min(max(t, breaks[0]), breaks[breaks.size - 1])
    d = t - breaks[i]
    c0, c1, c2, c3 = coef[0, i], coef[1, i], coef[2, i], coef[3, i]
    z = ((c0 * d + c1) * d + c2) * d + c3
    v = (3.0 * c0 * d + 2.0 * c1) * d + c2
    a = 6.0 * c0 * d + 2.0 * c1
    return z, v, a


@jit_internal
def piece_index(t: float, breaks: np.ndarray) -> int:
    """The spline piece i holding ``t``, breaks[i] <= t < breaks[i + 1] (the first or the last
    piece outside the span), by bisection."""
    i, upper = 0, breaks.size - 2
    if t >= breaks[upper]:
        return upper
    while upper - i > 1:
        middle = (i + upper) // 2
        if breaks[middle] <= t:
            i = middle
        else:
            upper = middle
    return i


@jit_internal
def next_piece_index(t: float, breaks: np.ndarray, i: int) -> int:
    """:func:`piece_index` for a time ``t`` at or after the one that gave piece ``i``: a walk
    forward, amortised O(1) along a run."""
    last = breaks.size - 2
    while i < last and breaks[i + 1] <= t:
        i += 1
    return i


@jit_internal
def sampled_at(t: float, breaks: np.ndarray, coef: np.ndarray) -> Kinematics:
    """Unramped z, z', z'' of the cubic spline at ``t`` (held at the end values outside)."""
    return spline_piece(t, breaks, coef, piece_index(t, breaks))


@jit_entry
def motion_at(t: float, source: tuple) -> Kinematics:
    """Unramped crane-tip heave [m], velocity [m/s] and acceleration [m/s^2] at ``t`` of the
    tip motion ``source`` (:meth:`Excitation.compiled`), evaluated directly."""
    harmonic, omega, amp, phase, breaks, coef, _ = source
    if harmonic:
        return harmonic_at(t, omega, amp, phase)
    return sampled_at(t, breaks, coef)


@jit_entry
def tip_at(t: float, source: tuple) -> Kinematics:
    """The crane-tip motion of :func:`motion_at` with the ramp-in applied."""
    return apply_ramp(t, source[6], motion_at(t, source))


@jit_inline
def hermite_at(h: float, s: float, start: Kinematics, end: Kinematics) -> Kinematics:
    """z, z', z'' at the fraction ``s`` (0..1) of a step of length ``h`` from the quintic
    Hermite interpolant of (z, z', z'') at both ends; error O(h^6 z^(6)) in z, O(h^4 z^(6))
    in z''. Inlined where it is used, so that a constant ``s`` folds the basis."""
    z0, v0, a0 = start
    z1, v1, a1 = end
    s2 = s * s
    s3 = s2 * s
    # the basis of (z0, h v0, h^2 a0, h^2 a1, h v1, z1), its first and second derivative in s
    w0, w1, w2, w3, w4, w5 = z0, h * v0, h * h * a0, h * h * a1, h * v1, z1
    z = (w0 + s * (w1 + s * 0.5 * w2)
         + s3 * ((-10.0 + s * (15.0 - 6.0 * s)) * w0 + (-6.0 + s * (8.0 - 3.0 * s)) * w1
                 + (-1.5 + s * (1.5 - 0.5 * s)) * w2 + (0.5 + s * (-1.0 + 0.5 * s)) * w3
                 + (-4.0 + s * (7.0 - 3.0 * s)) * w4 + (10.0 + s * (-15.0 + 6.0 * s)) * w5))
    v = (w1 + s * w2
         + s2 * ((-30.0 + s * (60.0 - 30.0 * s)) * w0 + (-18.0 + s * (32.0 - 15.0 * s)) * w1
                 + (-4.5 + s * (6.0 - 2.5 * s)) * w2 + (1.5 + s * (-4.0 + 2.5 * s)) * w3
                 + (-12.0 + s * (28.0 - 15.0 * s)) * w4 + (30.0 + s * (-60.0 + 30.0 * s)) * w5))
    a = (w2 + s * ((-60.0 + s * (180.0 - 120.0 * s)) * w0 + (-36.0 + s * (96.0 - 60.0 * s)) * w1
                   + (-9.0 + s * (18.0 - 10.0 * s)) * w2 + (3.0 + s * (-12.0 + 10.0 * s)) * w3
                   + (-24.0 + s * (84.0 - 60.0 * s)) * w4 + (60.0 + s * (-180.0 + 120.0 * s)) * w5))
    return z, v / h, a / (h * h)


@jit_inline
def hermite_midpoint(h: float, start: Kinematics, end: Kinematics) -> Kinematics:
    """:func:`hermite_at` at the midpoint of the step."""
    return hermite_at(h, 0.5, start, end)


@jit_internal
def resync_due(step: int) -> bool:
    """Whether step number ``step`` takes exact phasors (:func:`exact_phasors`) instead of a
    rotation: every :data:`RESYNC_STEPS` steps, so that the recurrence's rounding does not
    accumulate."""
    return step % RESYNC_STEPS == 0


def wave_phasors(source: Excitation, dt: float) -> tuple[np.ndarray, ...]:
    """What the fixed-step loop advances of the harmonic components for steps of ``dt``:
    the phasors a_n e^{i phi_n} at t = 0 (real, imaginary part), their rotation per step
    e^{i w_n dt} (cos, sin) and w_n^2 (computed here, not in compiled code: array expressions
    are slow to compile)."""
    omega, amp, phase = source.omega_rad_s, source.amplitude_m, source.phase_rad
    return (amp * np.cos(phase), amp * np.sin(phase), np.cos(omega * dt), np.sin(omega * dt),
            omega * omega)


@jit_vectorised
def rotate_phasors(re: np.ndarray, im: np.ndarray, cos_step: np.ndarray, sin_step: np.ndarray,
                   omega: np.ndarray, omega2: np.ndarray) -> Kinematics:
    """Advance the phasors (in place) by one step, a rotation by e^{i w_n dt} (``cos_step``,
    ``sin_step``), and return their sum as :func:`phasor_sum` (one pass over the components,
    vectorised)."""
    z = 0.0
    v = 0.0
    a = 0.0
    for j in range(re.size):
        c = re[j] * cos_step[j] - im[j] * sin_step[j]
        s = im[j] * cos_step[j] + re[j] * sin_step[j]
        re[j] = c
        im[j] = s
        z += c
        v -= omega[j] * s
        a -= omega2[j] * c
    return z, v, a


@jit_internal
def exact_phasors(t: float, re: np.ndarray, im: np.ndarray, amp: np.ndarray, omega: np.ndarray,
                  phase: np.ndarray) -> None:
    """The phasors at ``t`` from the exact cos and sin (in place)."""
    for j in range(re.size):
        arg = omega[j] * t + phase[j]
        re[j] = amp[j] * math.cos(arg)
        im[j] = amp[j] * math.sin(arg)
