"""Sea-state inputs of the linear analysis: the modal wave frequency and the crane-tip spectrum.

TEMPORARY: the sea-state engineer's ``hcctrl.spectra`` / ``hcctrl.vessel`` have not landed
yet. Until they do, this module computes the MPM modal frequency (2.8) from the config and
uses the wave-elevation spectrum (2.6)-(2.7) as the crane-tip heave spectrum (RAO = 1). Every
caller goes through these three functions, so switching to the core modules happens here only.
"""

from __future__ import annotations

import numpy as np

from hcctrl.config import Config


def _mpm_coefficients(config: Config) -> tuple[float, float]:
    """A and B of (2.7) (TEMPORARY, see the module docstring)."""
    t1 = config.sea.t1_s
    return 172.53 * config.sea.hs_m ** 2 / t1 ** 4, 689.97 / t1 ** 4


def modal_frequency(config: Config) -> float:
    """Modal frequency of the configured wave spectrum, w0 = (4B/5)^(1/4) (2.8) [rad/s]."""
    _, b = _mpm_coefficients(config)
    return (4.0 * b / 5.0) ** 0.25


def tip_heave_spectrum(config: Config) -> tuple[np.ndarray, np.ndarray]:
    """Crane-tip heave spectrum on [sea.omega_min_rad_s, sea.omega_max_rad_s].

    Returns
    -------
    omega_rad_s : ndarray
        Uniform frequency grid [rad/s].
    density : ndarray
        S_tip(w) [m^2 s/rad].
    """
    a, b = _mpm_coefficients(config)
    w = np.linspace(config.sea.omega_min_rad_s, config.sea.omega_max_rad_s, 2001)
    return w, a * w ** -5 * np.exp(-b * w ** -4)  # (2.6)


def regular_tip_amplitude(config: Config) -> float:
    """Crane-tip heave amplitude in regular waves of period ``sea.period_s`` [m]."""
    if config.vessel.motion == "prescribed":
        return config.vessel.heave_amplitude_m
    return config.sea.amplitude_m
