"""The motion sensor and the reference path in the frequency domain (the MRU, feedforward and
delay compensation of the compensator, linear counterpart of :mod:`sim.components.sensor`).

The controller acts on the measured heave z_meas = e^{-s tau} H_hp(s) z_tip + n, with the
delay exactly in the frequency response and the MRU heave filter H_hp = s^2/(s^2 + sqrt(2) w_c
s + w_c^2) (w_c = 2 pi / T_c). Delay compensation predicts the measurement tau ahead with the
lead P(s) = 1 + s tau (the first-order Taylor series of e^{s tau}), velocity feedforward adds
K_v s x_d to the spool command. The spool command's dependence on the measurement is therefore

    x_v,cmd = -1/2 (K_p + K_v s) P(s) z_meas + (feedback terms),

which :func:`analysis.transmissibility.sensed_response` combines with the lift model.
The noise n is white, sampled every T_s and cubic-spline interpolated (as the plant's
:func:`sim.components.sensor.measurement_noise`), with the one-sided density of :func:`noise_density`.
"""

from __future__ import annotations

import math

import control as ct
import numpy as np
from scipy.integrate import simpson

from hcctrl.config import Config, SensorConfig
from hcctrl.controller import ControllerGains

NOISE_GRID_POINTS = 4001  # log grid of the noise integrals (resolves the cable-load resonance)


def highpass_tf(sensor: SensorConfig) -> ct.TransferFunction | None:
    """The MRU heave filter s^2/(s^2 + sqrt(2) w_c s + w_c^2), or None without a filter."""
    if sensor.highpass_period_s is None:
        return None
    w = 2.0 * math.pi / sensor.highpass_period_s
    return ct.tf([1.0, 0.0, 0.0], [1.0, math.sqrt(2.0) * w, w * w], inputs="z_tip",
                 outputs="z_meas", name="mru_highpass")


def sensor_response(sensor: SensorConfig, omega_rad_s: np.ndarray) -> np.ndarray:
    """z_meas/z_tip = e^{-j w tau} H_hp(j w) on a grid (delay exact) [-]."""
    w = np.asarray(omega_rad_s, dtype=float)
    response = np.exp(-1j * w * sensor.delay_s)
    hp = highpass_tf(sensor)
    if hp is not None:
        response = response * np.asarray(hp(1j * w), dtype=complex).ravel()
    return response


def prediction_horizon_s(config: Config) -> float:
    """How far ahead the delay compensation predicts the measurement [s] (0 = off)."""
    return config.sensor.delay_s if config.controller.delay_compensation else 0.0


def reference_response(config: Config, gains: ControllerGains,
                       omega_rad_s: np.ndarray) -> np.ndarray:
    """x_v,cmd / z_meas of the motion path, -1/2 (K_p + K_v j w) (1 + j w h) [m/m]."""
    w = np.asarray(omega_rad_s, dtype=float)
    return (-0.5 * (gains.kp + 1j * w * gains.velocity_feedforward_gain)
            * (1.0 + 1j * w * prediction_horizon_s(config)))


def is_ideal(config: Config, gains: ControllerGains) -> bool:
    """True for the thesis's sensing: no delay, noise, filter or feedforward (T is then the
    lift model's z_tip -> z_lo alone)."""
    s = config.sensor
    return (s.delay_s == 0.0 and s.noise_std_m == 0.0 and s.highpass_period_s is None
            and gains.velocity_feedforward_gain == 0.0)


def _unit_noise_density(sample_time_s: float, omega_rad_s: np.ndarray) -> np.ndarray:
    """Density of the spline-interpolated white noise of unit variance [s/rad]."""
    w = np.asarray(omega_rad_s, dtype=float)
    ts = sample_time_s
    shape = np.sinc(w * ts / (2.0 * math.pi)) ** 4 * 3.0 / (2.0 + np.cos(w * ts))
    return ts / math.pi * shape ** 2


def noise_density(sensor: SensorConfig, omega_rad_s: np.ndarray) -> np.ndarray:
    """One-sided density of the interpolated measurement noise [m^2 s/rad].

    White samples of variance sigma^2 every T_s, interpolated by the cubic spline (the
    cardinal spline: B-spline sinc^4 with the interpolation prefilter 3/(2 + cos w T_s)):
    S(w) = sigma^2 T_s / pi |sinc^4(w T_s / 2 pi) 3/(2 + cos w T_s)|^2.
    """
    return sensor.noise_std_m ** 2 * _unit_noise_density(sensor.sample_time_s, omega_rad_s)


def noise_grid(sensor: SensorConfig) -> np.ndarray:
    """Frequency grid for the noise integrals: 1e-3 rad/s to 4 pi/T_s (sinc^8 is < 1e-6 of its
    peak beyond) [rad/s]."""
    return np.logspace(-3.0, math.log10(4.0 * math.pi / sensor.sample_time_s),
                       NOISE_GRID_POINTS)


def noise_amplification(config: Config) -> float:
    """std of the predicted measurement noise over the std of the noise itself [-].

    sqrt(int |1 + j w h|^2 S_n dw / int S_n dw): the cost of the delay compensation in noise
    on the reference (1 without compensation), independent of the noise level.
    """
    sensor = config.sensor
    w = noise_grid(sensor)
    density = _unit_noise_density(sensor.sample_time_s, w)
    lead = np.abs(1.0 + 1j * w * prediction_horizon_s(config)) ** 2
    return math.sqrt(simpson(lead * density, x=w) / simpson(density, x=w))
