"""Sea-state statistics from a spectrum: moments (2.3), H_1/3 (2.5), T1 (2.4), T_z, T_p, w0 (2.8).

Everything here is computed by integrating the spectrum on a grid (never echoed from the
parameters the spectrum was built from), so it also checks the spectral formulas.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import simpson

from hcctrl.spectra import WaveSpectrum

GRID_POINTS = 20001      # points of the default integration grid
GRID_TOP_FACTOR = 100.0  # the default grid spans 0 <= w <= 100 w_p


def integration_grid(spectrum: WaveSpectrum) -> np.ndarray:
    """The default grid for spectral integrals: uniform on 0 <= w <= 100 w_p [rad/s].

    ``GRID_POINTS`` points (step 0.005 w_p); w_p is the spectrum's highest peak frequency. The
    truncated tail costs < 1e-5 of m0 and < 1e-3 of m1 for the w^-5 tails (MPM, PM, JONSWAP);
    the w^-4 tail of Torsethaugen loses about 1 % of m2 (0.5 % of T_z).

    Parameters
    ----------
    spectrum : WaveSpectrum

    Returns
    -------
    ndarray
        Angular frequencies [rad/s].
    """
    return np.linspace(0.0, GRID_TOP_FACTOR * spectrum.peak_frequency_rad_s, GRID_POINTS)


def spectral_moments(omega_rad_s: np.ndarray, density: np.ndarray,
                     orders: tuple[int, ...] = (0, 1, 2)) -> tuple[float, ...]:
    """Spectral moments m_n = integral of w^n S(w) dw (2.3), by Simpson's rule on the grid.

    Parameters
    ----------
    omega_rad_s : ndarray
        Increasing angular frequencies [rad/s].
    density : ndarray
        S(w) on that grid [m^2 s/rad].
    orders : tuple of int
        The n of each moment wanted.

    Returns
    -------
    tuple of float
        m_n in the order asked [m^2 (rad/s)^n].
    """
    w = np.asarray(omega_rad_s, dtype=float)
    s = np.asarray(density, dtype=float)
    return tuple(float(simpson(w**n * s, x=w)) for n in orders)


def peak_frequency(omega_rad_s: np.ndarray, density: np.ndarray) -> float:
    """Frequency of the spectrum's global maximum [rad/s] (the modal frequency w0 of (2.8)).

    The grid maximum refined by a parabola through it and its two neighbours.
    """
    w = np.asarray(omega_rad_s, dtype=float)
    s = np.asarray(density, dtype=float)
    i = int(np.argmax(s))
    if i == 0 or i == len(s) - 1:
        return float(w[i])
    s0, s1, s2 = s[i - 1], s[i], s[i + 1]
    curvature = s0 - 2.0 * s1 + s2
    shift = 0.5 * (s0 - s2) / curvature if curvature != 0.0 else 0.0
    return float(w[i] + shift * (w[i + 1] - w[i]))


@dataclass(frozen=True)
class SeaStateSummary:
    """Statistics of a wave spectrum obtained by integrating it (keys of ``hcctrl sea``).

    Attributes
    ----------
    spectrum : str
        Spectrum name (``mpm``, ``pm``, ``jonswap``, ``torsethaugen``).
    m0, m1, m2 : float
        Spectral moments (2.3) [m^2, m^2 rad/s, m^2 (rad/s)^2].
    hs_m : float
        H_1/3 = 4 sqrt(m0) (2.5) [m].
    t1_s : float
        Mean period T1 = 2 pi m0/m1 (2.4) [s].
    tz_s : float
        Mean zero-crossing period T_z = 2 pi sqrt(m0/m2) [s].
    omega_modal_rad_s : float
        Modal (peak) frequency w0 (2.8) [rad/s].
    tp_s : float
        Peak period T_p = 2 pi / w0 [s].
    """

    spectrum: str
    m0: float
    m1: float
    m2: float
    hs_m: float
    t1_s: float
    tz_s: float
    omega_modal_rad_s: float
    tp_s: float


def summarize_spectrum(spectrum: WaveSpectrum,
                       omega_rad_s: np.ndarray | None = None) -> SeaStateSummary:
    """Integrate a spectrum into its sea-state statistics.

    Parameters
    ----------
    spectrum : WaveSpectrum
    omega_rad_s : ndarray, optional
        Integration grid [rad/s]; default :func:`integration_grid`.

    Returns
    -------
    SeaStateSummary
    """
    w = integration_grid(spectrum) if omega_rad_s is None else np.asarray(omega_rad_s, float)
    s = spectrum.density(w)
    m0, m1, m2 = spectral_moments(w, s, (0, 1, 2))
    w0 = peak_frequency(w, s)
    return SeaStateSummary(
        spectrum=spectrum.name, m0=m0, m1=m1, m2=m2,
        hs_m=4.0 * math.sqrt(m0),                    # (2.5)
        t1_s=2.0 * math.pi * m0 / m1,                # (2.4)
        tz_s=2.0 * math.pi * math.sqrt(m0 / m2),
        omega_modal_rad_s=w0,                        # (2.8)
        tp_s=2.0 * math.pi / w0,
    )
