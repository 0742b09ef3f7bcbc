"""Frequency content of simulated signals: the load-velocity spectrum of fig. 6.13 / 6.16.

The spectrum is estimated by Welch's method (:func:`scipy.signal.welch`) over the analysis
window of a run and expressed per rad/s, so that its integral over omega is the variance of the
signal. The cable-load natural frequency omega_c = sqrt(K_c / M) with K_c = EA / L (6.2) marks
where the thesis finds the second spectral peak (section 6.7).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from scipy.signal import welch

if TYPE_CHECKING:
    from sim.result import SimulationResult

SEGMENT_S = 60.0  # Welch segment length [s]: 0.105 rad/s resolution, separates 0.8 and 1.0 rad/s
MODE_BAND_RATIO = 1.15  # the cable-load band is [omega_c / r, omega_c * r]; 1.15 keeps the
# T = 6 s wave line (1.047 rad/s) outside the band of a 2000 m cable (omega_c = 0.84 rad/s)


@dataclass(frozen=True)
class Spectrum:
    """One-sided power spectral density of a signal, per rad/s.

    Attributes
    ----------
    omega_rad_s : ndarray
        Frequencies [rad/s], uniformly spaced from 0.
    density : ndarray
        PSD [unit^2 s/rad]; ``sum(density) * d_omega`` is the variance of the (mean-removed)
        signal.
    channel : str
        Name of the signal it was estimated from (a ``SimulationResult.series`` key).
    """

    omega_rad_s: np.ndarray
    density: np.ndarray
    channel: str

    @property
    def d_omega_rad_s(self) -> float:
        """Frequency resolution [rad/s]."""
        return float(self.omega_rad_s[1] - self.omega_rad_s[0]) if self.omega_rad_s.size > 1 \
            else math.inf

    @property
    def variance(self) -> float:
        """Variance of the signal [unit^2]: the integral of the density."""
        return float(np.sum(self.density) * self.d_omega_rad_s)

    def band_variance(self, omega_low_rad_s: float, omega_high_rad_s: float) -> float:
        """Variance carried by the bins with omega in [low, high] [unit^2]."""
        inside = (self.omega_rad_s >= omega_low_rad_s) & (self.omega_rad_s <= omega_high_rad_s)
        return float(np.sum(self.density[inside]) * self.d_omega_rad_s)

    def peak_frequency(self) -> float:
        """Frequency of the largest density, excluding the mean bin [rad/s]."""
        return float(self.omega_rad_s[1:][np.argmax(self.density[1:])])


def welch_spectrum(time_s: np.ndarray, values: np.ndarray, *, channel: str = "",
                   segment_s: float = SEGMENT_S) -> Spectrum:
    """Welch PSD of a uniformly sampled signal, converted to rad/s.

    Parameters
    ----------
    time_s : ndarray
        Uniform sample times [s].
    values : ndarray
        Samples of the signal, same length.
    channel : str
        Name recorded in the result.
    segment_s : float
        Welch segment length [s]; shortened to the record length if that is shorter.

    Returns
    -------
    Spectrum
    """
    if len(time_s) < 4:
        raise ValueError("a spectrum needs at least 4 samples")
    fs = 1.0 / float(time_s[1] - time_s[0])
    nperseg = int(min(len(values), round(segment_s * fs)))
    f_hz, psd_per_hz = welch(values, fs=fs, nperseg=nperseg, detrend="constant",
                             scaling="density")
    return Spectrum(omega_rad_s=2.0 * np.pi * f_hz, density=psd_per_hz / (2.0 * np.pi),
                    channel=channel)


def load_velocity_spectrum(result: SimulationResult,
                           samples: np.ndarray | slice | None = None, *,
                           segment_s: float = SEGMENT_S) -> Spectrum:
    """Spectrum of the load velocity over the run's analysis window (fig. 6.13 / 6.16).

    Parameters
    ----------
    result : SimulationResult
    samples : ndarray of bool or slice, optional
        The output samples to take (consecutive); default the analysis window.
    segment_s : float
        Welch segment length [s].

    Returns
    -------
    Spectrum
        Of ``load_velocity_m_s``, density in (m/s)^2 s/rad.
    """
    window = analysis_window(result) if samples is None else samples
    return welch_spectrum(result.time_s[window], result.series["load_velocity_m_s"][window],
                          channel="load_velocity_m_s", segment_s=segment_s)


def analysis_window(result: SimulationResult) -> np.ndarray:
    """Boolean mask of the output samples in [analysis_start_s, end] with a finite state.

    A run stopped on a non-finite state (``completed = False``) keeps only its finite samples.
    """
    t = result.time_s
    mask = t >= result.analysis_start_s
    for name in ("tip_heave_m", "load_position_m", "cable_force_N", "load_velocity_m_s"):
        mask &= np.isfinite(result.series[name])
    return mask


def cable_load_band(omega_c_rad_s: float) -> tuple[float, float]:
    """The band [omega_c / r, omega_c * r] attributed to the cable-load mode [rad/s]."""
    return omega_c_rad_s / MODE_BAND_RATIO, omega_c_rad_s * MODE_BAND_RATIO
