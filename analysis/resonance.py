"""Cable-load resonance (thesis 6.3, section 6.8.1).

w_c(L) = sqrt(K_c / M), K_c = EA/L, M = M_lo + A_lo (+ M_c(L) = mu L, (6.3)). Resonance
lengths solve w_c(L) = w: without cable mass L = EA/(M w^2); with it the positive root of
mu w^2 L^2 + M w^2 L - EA = 0. The energetic band of the sea is the half-power band of the
wave spectrum, S_tip(w) >= S_max/2; the lengths whose w_c lies in it form the resonance band.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hcctrl.config import Config
from hcctrl.dimensioning import cable_load_frequency

HALF_POWER = 0.5


def cable_natural_frequency(config: Config, length_m: np.ndarray | float, *,
                            include_cable_mass: bool = True) -> np.ndarray:
    """w_c = sqrt(EA / (L (M_lo + A_lo + mu L))), (6.3) [rad/s], on an array of lengths."""
    return np.asarray(cable_load_frequency(config, np.asarray(length_m, dtype=float),
                                           include_cable_mass=include_cable_mass))


def resonance_length(config: Config, omega_rad_s: float, *, include_cable_mass: bool = True) -> float:
    """Cable length L [m] at which w_c(L) = omega, (6.3) solved for L."""
    mass = config.load.mass_kg + config.load.added_mass_kg
    mu = config.cable.mass_per_length_kg_m if include_cable_mass else 0.0
    w2 = omega_rad_s ** 2
    if mu == 0.0:
        return config.cable.ea_N / (mass * w2)
    return (-mass * w2 + math.sqrt((mass * w2) ** 2 + 4.0 * mu * w2 * config.cable.ea_N)) \
        / (2.0 * mu * w2)


def energetic_band(omega_rad_s: np.ndarray, density: np.ndarray) -> tuple[float, float]:
    """Half-power band (lowest, highest w with S >= S_max/2) of a spectrum [rad/s]."""
    w = np.asarray(omega_rad_s)
    inside = w[np.asarray(density) >= HALF_POWER * np.max(density)]
    return float(inside[0]), float(inside[-1])


@dataclass(frozen=True, eq=False)
class ResonanceMap:
    """w_c(L) against the wave band, with the resonance lengths.

    Attributes
    ----------
    lengths_m : ndarray
        Cable lengths [m].
    omega_c_rad_s, omega_c_with_cable_mass_rad_s : ndarray
        w_c(L) without and with the cable mass [rad/s].
    regular_omega_rad_s : float
        2 pi / sea.period_s [rad/s].
    modal_omega_rad_s : float
        Modal frequency of the spectrum (2.8) [rad/s].
    band_rad_s : tuple of float
        Half-power band of the wave spectrum [rad/s].
    resonance_length_regular_m, resonance_length_modal_m : float
        L at w_c = regular and modal frequency, cable mass ignored as in the thesis [m].
    resonance_length_regular_with_cable_mass_m, resonance_length_modal_with_cable_mass_m : float
        The same with the cable mass [m].
    resonance_band_m : tuple of float
        Shortest and longest L with w_c in the band, cable mass ignored [m].
    """

    lengths_m: np.ndarray
    omega_c_rad_s: np.ndarray
    omega_c_with_cable_mass_rad_s: np.ndarray
    regular_omega_rad_s: float
    modal_omega_rad_s: float
    band_rad_s: tuple[float, float]
    resonance_length_regular_m: float
    resonance_length_modal_m: float
    resonance_length_regular_with_cable_mass_m: float
    resonance_length_modal_with_cable_mass_m: float
    resonance_band_m: tuple[float, float]


def resonance_map(config: Config, modal_omega_rad_s: float, wave_omega_rad_s: np.ndarray,
                  wave_density: np.ndarray, lengths_m: np.ndarray | None = None) -> ResonanceMap:
    """Resonance lengths and the band of lengths where w_c meets the energetic waves.

    Parameters
    ----------
    config : Config
    modal_omega_rad_s : float
        Modal frequency of the wave spectrum (2.8) [rad/s].
    wave_omega_rad_s, wave_density : ndarray
        Wave spectrum [rad/s], [m^2 s/rad].
    lengths_m : ndarray, optional
        Lengths for the w_c(L) curves; default 10 to 5000 m, log-spaced.
    """
    lengths = np.geomspace(10.0, 5000.0, 400) if lengths_m is None else np.asarray(lengths_m)
    w_reg = 2.0 * math.pi / config.sea.period_s
    band = energetic_band(wave_omega_rad_s, wave_density)
    return ResonanceMap(
        lengths_m=lengths,
        omega_c_rad_s=cable_natural_frequency(config, lengths, include_cable_mass=False),
        omega_c_with_cable_mass_rad_s=cable_natural_frequency(config, lengths),
        regular_omega_rad_s=w_reg, modal_omega_rad_s=modal_omega_rad_s, band_rad_s=band,
        resonance_length_regular_m=resonance_length(config, w_reg, include_cable_mass=False),
        resonance_length_modal_m=resonance_length(config, modal_omega_rad_s,
                                                  include_cable_mass=False),
        resonance_length_regular_with_cable_mass_m=resonance_length(config, w_reg),
        resonance_length_modal_with_cable_mass_m=resonance_length(config, modal_omega_rad_s),
        resonance_band_m=(resonance_length(config, band[1], include_cable_mass=False),
                          resonance_length(config, band[0], include_cable_mass=False)))
