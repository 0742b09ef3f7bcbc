"""Motion reference unit (MRU): the crane-tip heave as the controller measures it.

z_meas(t) = H_hp[z_tip](t - tau) + n(t): the true heave a transport delay tau late, through the
MRU's heave filter, plus the measurement noise.

* **Delay**: a transport delay of the tip motion. The fixed-step loop keeps the (unramped) tip
  motion of the last steps in a delay line (:func:`delay_line`, :func:`push`) and reads it tau
  late at each step's end (:func:`delayed`: the stored motion when tau is a whole number of
  steps, else the quintic Hermite interpolant of the two steps around t - tau); the midpoints
  are the Hermite midpoints of the delayed step ends, as for the undelayed tip. The reference
  path evaluates the tip motion at t - tau directly.
* **Heave filter**: the second-order Butterworth high-pass H_hp = s^2/(s^2 + sqrt(2) w_c s +
  w_c^2) that suppresses the drift of the MRU's double integration of the acceleration. It is
  realised with the states (w, w') of w = u/(s^2 + a1 s + a0), u the delayed heave, so that
  y = w'' = u - a1 w' - a0 w and its derivatives follow from the delayed tip velocity and
  acceleration, without differencing (:func:`highpass_heave`, :func:`measured_heave`).
* **Noise**: white noise of std ``sensor.noise_std_m`` drawn once from ``sensor.seed`` at the
  MRU's output interval ``sensor.sample_time_s`` and interpolated by a cubic spline (scipy's
  ``CubicSpline``, not-a-knot ends, :func:`measurement_noise`). The realisation is a function of
  time only, so a run sees the same noise at any integration step, and the controller gets a
  noise with continuous first and second derivatives (the MRU's velocity is the derivative of
  its heave). Its spectrum is that of the interpolating cubic spline of white samples,
  :func:`analysis.sensing.noise_density` (the linear design's counterpart).

The sensor's data is declared in :data:`SENSOR`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np
from scipy.interpolate import CubicSpline

from hcctrl.config import SensorConfig
from hcctrl.controller import ControllerGains
from sim.compiled import jit_inline, jit_internal
from sim.declaration import Declaration, OperatingPoint, state
from sim.excitation import (
    Kinematics,
    hermite_at,
    motion_at,
    next_piece_index,
    piece_index,
    spline_piece,
)
from sim.records import real

WHOLE_STEP_TOLERANCE = 1e-9  # a delay within this many steps of a whole number is one
SQRT2 = math.sqrt(2.0)


@dataclass(frozen=True, eq=False)
class MeasurementNoise:
    """Noise n(t) [m] as piecewise cubics (empty arrays: no noise).

    Attributes
    ----------
    breaks_s : ndarray
        Sample times [s].
    coefficients : ndarray, shape (4, len(breaks) - 1)
        scipy PPoly coefficients.
    """

    breaks_s: np.ndarray
    coefficients: np.ndarray

    def compiled(self) -> tuple[np.ndarray, np.ndarray]:
        """(breaks, coefficients), the form compiled functions take (a plain tuple, see
        :meth:`sim.excitation.Excitation.compiled`)."""
        return self.breaks_s, self.coefficients


def measurement_noise(sensor: SensorConfig, duration_s: float) -> MeasurementNoise:
    """The seeded noise realisation covering [0, duration_s] (plus one sample each side).

    Parameters
    ----------
    sensor : SensorConfig
    duration_s : float
        Run length [s].
    """
    if sensor.noise_std_m == 0.0:
        return MeasurementNoise(np.zeros(0), np.zeros((4, 0)))
    ts = sensor.sample_time_s
    n = int(np.ceil(duration_s / ts)) + 3
    times = (np.arange(n) - 1) * ts
    samples = sensor.noise_std_m * np.random.default_rng(sensor.seed).standard_normal(n)
    spline = CubicSpline(times, samples)
    return MeasurementNoise(np.ascontiguousarray(spline.x), np.ascontiguousarray(spline.c))


@jit_internal
def noise_at(t: float, breaks: np.ndarray, coef: np.ndarray) -> Kinematics:
    """Measurement noise n, n', n'' at ``t`` from its spline (:meth:`MeasurementNoise.compiled`;
    zeros without a noise realisation)."""
    if breaks.size == 0:
        return 0.0, 0.0, 0.0
    return spline_piece(t, breaks, coef, piece_index(t, breaks))


@jit_internal
def noise_along(t: float, breaks: np.ndarray, coef: np.ndarray,
                piece: int) -> tuple[Kinematics, int]:
    """:func:`noise_at` along a run: ``t`` at or after the time that gave ``piece`` (0 to
    start); returns the noise and the spline piece holding ``t``, to pass back."""
    if breaks.size == 0:
        return (0.0, 0.0, 0.0), 0
    piece = next_piece_index(t, breaks, piece)
    return spline_piece(t, breaks, coef, piece), piece


def delay_steps(delay_s: float, dt: float) -> tuple[int, float]:
    """The delay in steps, ``delay_s`` = (k + phi) dt with k whole and 0 <= phi < 1 (phi = 0
    within :data:`WHOLE_STEP_TOLERANCE` of a whole number of steps)."""
    lag = delay_s / dt
    k = math.floor(lag + WHOLE_STEP_TOLERANCE)
    phi = lag - k
    return int(k), (0.0 if phi < WHOLE_STEP_TOLERANCE else phi)


def delay_line(source: tuple, dt: float, delay_s: float) -> np.ndarray:
    """The delay line of the tip motion ``source`` (:meth:`sim.excitation.Excitation.compiled`)
    for steps of ``dt`` and a delay ``delay_s``: a ring of (z, z', z'') at the steps (a power of
    two of them, indexed by the step's low bits), filled with the unramped motion at the steps
    t <= 0 (before the run: the ramp-in multiplies it by 0, yet the delayed reading needs it
    finite)."""
    size = 4
    while size < delay_s / dt + 3.0:
        size *= 2
    ring = np.empty((size, 3))
    for step in range(1 - size, 1):
        ring[step & (size - 1)] = motion_at(step * dt, source)
    return ring


@jit_internal
def push(ring: np.ndarray, step: int, motion: Kinematics) -> None:
    """Store the unramped tip motion at step number ``step``."""
    k = step & (ring.shape[0] - 1)
    ring[k, 0], ring[k, 1], ring[k, 2] = motion


@jit_internal
def delayed(ring: np.ndarray, step: int, lag_steps: int, lag_fraction: float,
            dt: float) -> Kinematics:
    """The unramped tip motion at (``step`` - ``lag_steps`` - ``lag_fraction``) dt from the
    delay line (:func:`delay_steps`; the steps up to ``step`` pushed): the stored motion at a
    whole-step delay, else the quintic Hermite interpolant of the two steps around it."""
    mask = ring.shape[0] - 1
    node = step - lag_steps
    if lag_fraction == 0.0:
        k = node & mask
        return ring[k, 0], ring[k, 1], ring[k, 2]
    k0, k1 = (node - 1) & mask, node & mask
    return hermite_at(dt, 1.0 - lag_fraction, (ring[k0, 0], ring[k0, 1], ring[k0, 2]),
                      (ring[k1, 0], ring[k1, 1], ring[k1, 2]))


@jit_internal
def highpass_heave(omega_c: float, w: float, w_dot: float, u: float, u_dot: float,
                   u_ddot: float) -> tuple[float, float, float]:
    """Filtered heave y, y', y'' [m, m/s, m/s^2] from the filter states and the input u.

    Parameters
    ----------
    omega_c : float
        Corner frequency w_c = 2 pi / T_c [rad/s].
    w, w_dot : float
        Filter states [m s^2, m s]; their derivatives are (w_dot, y).
    u, u_dot, u_ddot : float
        Delayed true heave and its first two derivatives.
    """
    a1 = SQRT2 * omega_c
    a0 = omega_c * omega_c
    y = u - a1 * w_dot - a0 * w
    y_dot = u_dot - a1 * y - a0 * w_dot
    y_ddot = u_ddot - a1 * y_dot - a0 * y
    return y, y_dot, y_ddot


@jit_inline
def measured_heave(x: np.record, p: np.record, late: Kinematics, noise: Kinematics,
                   dx: np.record) -> Kinematics:
    """The MRU's heave z_meas and its first two derivatives from the tip motion tau late
    (``late``) and the noise (n, n', n''); writes the heave filter's state rates."""
    z, v, a = late
    omega_c = p.highpass_omega_rad_s
    if omega_c > 0.0:
        z, v, a = highpass_heave(omega_c, x.w_hp, x.w_hp_dot, z, v, a)
        dx.w_hp = x.w_hp_dot
        dx.w_hp_dot = z
    else:
        dx.w_hp = 0.0
        dx.w_hp_dot = 0.0
    return z + noise[0], v + noise[1], a + noise[2]


# --- declaration (sim.declaration) -------------------------------------------------------------

def sensor_parameters(point: OperatingPoint, gains: ControllerGains) -> dict[str, float]:
    """The MRU's delay and heave-filter corner [SI]."""
    sensor = point.config.sensor
    return dict(sensor_delay_s=sensor.delay_s,
                highpass_omega_rad_s=(0.0 if sensor.highpass_period_s is None
                                      else 2.0 * math.pi / sensor.highpass_period_s))


def _filter_moves(p: np.void) -> bool:
    return p["highpass_omega_rad_s"] > 0.0


def _filter_scale(power: int) -> Callable[[np.void], float]:
    """w ~ z / w_c^2 and w' ~ z / w_c for a 1 m heave (1 without the filter)."""
    def scale(p: np.void) -> float:
        omega_c = p["highpass_omega_rad_s"]
        return 1.0 / omega_c ** power if omega_c > 0.0 else 1.0
    return scale


SENSOR = Declaration(
    element="motion sensor",
    parameters=(
        real("sensor_delay_s", "tau of the motion sensor"),
        real("highpass_omega_rad_s", "heave-filter corner w_c, 0 = no filter"),
    ),
    parameter_values=sensor_parameters,
    states=(
        state("w_hp", "heave-filter state w [m s^2] (constant 0 without the filter)",
              scale=_filter_scale(2), moves=_filter_moves),
        state("w_hp_dot", "heave-filter state w' [m s] (constant 0 without the filter)",
              scale=_filter_scale(1), moves=_filter_moves),
    ),
)
