"""Sea-state inputs of the linear analysis, taken from the core sea-state and vessel modules.

* the modal frequency w0 (2.8): the maximum of the configured wave spectrum on its grid
  (:func:`hcctrl.sea_state.peak_frequency`), 0.808 rad/s for the baseline MPM sea;
* the crane-tip heave spectrum S_tip = |H_tip|^2 S (3.10) from
  :func:`hcctrl.vessel.tip_heave_spectrum`; with ``vessel.motion = "prescribed"`` (no RAO)
  the wave spectrum itself is used (RAO = 1);
* the regular-wave tip amplitude: the prescribed heave, or sea.amplitude_m |H_tip(2 pi/T)|.
"""

from __future__ import annotations

import math

import numpy as np

from hcctrl.config import Config
from hcctrl.sea_state import integration_grid, peak_frequency
from hcctrl.spectra import spectrum_from_config
from hcctrl.vessel import tip_heave_spectrum as vessel_tip_heave_spectrum
from hcctrl.vessel import tip_transfer_function


def modal_frequency(config: Config) -> float:
    """Modal frequency of the configured wave spectrum (2.8) [rad/s]."""
    spectrum = spectrum_from_config(config.sea)
    grid = integration_grid(spectrum)
    return peak_frequency(grid, spectrum.density(grid))


def tip_heave_spectrum(config: Config) -> tuple[np.ndarray, np.ndarray]:
    """Crane-tip heave spectrum (3.10) over the realisation band.

    Returns
    -------
    omega_rad_s : ndarray
        Frequency grid [rad/s].
    density : ndarray
        S_tip(w) [m^2 s/rad].
    """
    if config.vessel.motion == "prescribed":
        return wave_spectrum(config)
    spec = vessel_tip_heave_spectrum(config)
    return spec.omega_rad_s, spec.tip_m2s_per_rad


def regular_tip_amplitude(config: Config) -> float:
    """Crane-tip heave amplitude in regular waves of period ``sea.period_s`` [m]."""
    if config.vessel.motion == "prescribed":
        return config.vessel.heave_amplitude_m
    w = 2.0 * math.pi / config.sea.period_s
    return config.sea.amplitude_m * float(np.abs(np.ravel(tip_transfer_function(config, [w]))[0]))


def wave_spectrum(config: Config) -> tuple[np.ndarray, np.ndarray]:
    """Wave-elevation spectrum S(w) of the configured sea over the realisation band.

    Returns
    -------
    omega_rad_s : ndarray
        Frequency grid [rad/s].
    density : ndarray
        S(w) [m^2 s/rad].
    """
    w = np.linspace(config.sea.omega_min_rad_s, config.sea.omega_max_rad_s, 2001)
    return w, spectrum_from_config(config.sea).density(w)
