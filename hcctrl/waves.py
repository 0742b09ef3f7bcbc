"""Realisations of the sea surface elevation: regular waves (2.1), long-crested irregular seas
(2.9)-(2.11).

The convention of :mod:`hcctrl.rao`: zeta(t) = sum a_n cos(w_n t + eps_n) at the motion reference point
(the origin), a_n = sqrt(2 S(w*) dw) (2.10). The thesis writes (2.1) with a sine; a cosine
with phase 0 is the same wave shifted by a quarter period.

Irregular realisation (2.11): the band [omega_min, omega_max] is cut into N equal bins of
width dw = (omega_max - omega_min)/N with centres w_n; each component's frequency w* is drawn
uniformly inside its bin, [w_n - dw/2, w_n + dw/2] (so the sum does not repeat itself with
period 2 pi/dw), and its phase eps_n uniformly in [0, 2 pi). Draw order with
``numpy.random.default_rng(seed)``: first the N frequency offsets, then the N phases.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hcctrl.spectra import WaveSpectrum


@dataclass(frozen=True, eq=False)
class WaveComponents:
    """A sum of harmonic components zeta(t) = sum a_n cos(w_n t + eps_n).

    Attributes
    ----------
    omega_rad_s : ndarray
        Component frequencies w_n [rad/s].
    amplitude_m : ndarray
        Amplitudes a_n [m].
    phase_rad : ndarray
        Phases eps_n [rad].
    bin_width_rad_s : float
        dw of (2.10) [rad/s]; 0 for a regular wave.
    """

    omega_rad_s: np.ndarray
    amplitude_m: np.ndarray
    phase_rad: np.ndarray
    bin_width_rad_s: float = 0.0

    def elevation(self, t: np.ndarray | float) -> np.ndarray:
        """Surface elevation zeta(t) at the origin [m] (2.9), vectorised over t [s]."""
        phase = np.multiply.outer(np.asarray(t, dtype=float), self.omega_rad_s) + self.phase_rad
        return (np.cos(phase) * self.amplitude_m).sum(axis=-1)

    @property
    def variance_m2(self) -> float:
        """Time-average variance of the sum, sum a_n^2 / 2 [m^2]."""
        return float(0.5 * np.sum(self.amplitude_m**2))


def regular_wave(amplitude_m: float, period_s: float, phase_rad: float = 0.0) -> WaveComponents:
    """A regular wave zeta(t) = a cos(2 pi t / T + eps) (2.1).

    Parameters
    ----------
    amplitude_m : float
        Wave amplitude a [m].
    period_s : float
        Wave period T [s].
    phase_rad : float
        Phase eps [rad].

    Returns
    -------
    WaveComponents
    """
    return WaveComponents(np.array([2.0 * math.pi / period_s]), np.array([float(amplitude_m)]),
                          np.array([float(phase_rad)]))


def irregular_wave(spectrum: WaveSpectrum, omega_min_rad_s: float, omega_max_rad_s: float,
                   components: int, seed: int) -> WaveComponents:
    """A long-crested irregular sea by (2.11), w* drawn inside each bin.

    Parameters
    ----------
    spectrum : WaveSpectrum
        The wave spectrum S(w).
    omega_min_rad_s, omega_max_rad_s : float
        Frequency band of the realisation [rad/s]; energy outside it is left out.
    components : int
        Number of components N.
    seed : int
        Seed of ``numpy.random.default_rng`` (same seed, same realisation).

    Returns
    -------
    WaveComponents
        With a_n = sqrt(2 S(w*) dw) (2.10).
    """
    rng = np.random.default_rng(seed)
    dw = (omega_max_rad_s - omega_min_rad_s) / components
    centres = omega_min_rad_s + (np.arange(components) + 0.5) * dw
    omega = centres + rng.uniform(-0.5, 0.5, components) * dw
    phase = rng.uniform(0.0, 2.0 * math.pi, components)
    amplitude = np.sqrt(2.0 * spectrum.density(omega) * dw)  # (2.10)
    return WaveComponents(omega, amplitude, phase, dw)
