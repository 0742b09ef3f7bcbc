"""Motion reference unit (MRU): the crane-tip heave as the controller measures it.

z_meas(t) = H_hp[z_tip](t - tau) + n(t): the true heave a transport delay tau late, through the
MRU's heave filter, plus the measurement noise.

* **Delay**: the integrators evaluate the tip motion at t - tau (:mod:`sim.integrate`) and pass
  it in.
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
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit
from scipy.interpolate import CubicSpline

from hcctrl.config import SensorConfig
from sim.excitation import sampled_at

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


@njit(cache=True)
def noise_at(t: float, breaks: np.ndarray, coef: np.ndarray) -> tuple[float, float, float]:
    """Measurement noise n, n', n'' at ``t`` from its spline (:meth:`MeasurementNoise.compiled`;
    zeros without a noise realisation)."""
    if breaks.size == 0:
        return 0.0, 0.0, 0.0
    return sampled_at(t, breaks, coef)


@njit(cache=True)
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


@njit(cache=True, inline="always")
def measured_heave(x: np.record, p: np.record, delayed: tuple[float, float, float],
                   noise: tuple[float, float, float],
                   dx: np.record) -> tuple[float, float, float]:
    """The MRU's heave z_meas and its first two derivatives from the delayed tip motion and
    the noise (n, n', n''); writes the heave filter's state rates."""
    z, v, a = delayed
    omega_c = p.highpass_omega_rad_s
    if omega_c > 0.0:
        z, v, a = highpass_heave(omega_c, x.w_hp, x.w_hp_dot, z, v, a)
        dx.w_hp = x.w_hp_dot
        dx.w_hp_dot = z
    else:
        dx.w_hp = 0.0
        dx.w_hp_dot = 0.0
    return z + noise[0], v + noise[1], a + noise[2]
