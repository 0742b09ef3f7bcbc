"""Plots of the sea state and the crane-tip motion (thesis figs. 3.1 and 3.2).

Compute lives in :mod:`hcctrl.vessel`; these ``*_plot`` functions only draw, each on an
optional ``ax``, and return it (:mod:`hcctrl.plotting`).
"""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes

from hcctrl.plotting import axes_or_new
from hcctrl.tip_motion import TipMotion
from hcctrl.vessel import TipHeaveSpectrum

PLOT_SIZE_IN = (8.0, 4.0)  # a new figure [in]


def heave_spectra_plot(spectrum: TipHeaveSpectrum, ax: Axes | None = None) -> Axes:
    """Wave spectrum S(w) and crane-tip heave spectrum S_tip(w) = |H_tip|^2 S(w) (fig. 3.1).

    Parameters
    ----------
    spectrum : TipHeaveSpectrum
        From :func:`hcctrl.vessel.tip_heave_spectrum`.
    ax : Axes, optional
    """
    ax = axes_or_new(ax, PLOT_SIZE_IN)
    if spectrum.wave_m2s_per_rad is not None:
        ax.plot(spectrum.omega_rad_s, spectrum.wave_m2s_per_rad, label="wave elevation S(ω)")
    ax.plot(spectrum.omega_rad_s, spectrum.tip_m2s_per_rad,
            label=f"crane-tip heave S_tip(ω), σ = {spectrum.std_m:.3f} m")
    ax.set_xlabel("ω [rad/s]")
    ax.set_ylabel("spectral density [m² s/rad]")
    ax.set_title("Wave and crane-tip heave spectra (3.10)", wrap=True)
    ax.grid(True, alpha=0.3)
    ax.legend()
    return ax


def tip_heave_plot(tip: TipMotion, duration_s: float = 120.0, ax: Axes | None = None,
                   samples: int = 2400) -> Axes:
    """Excerpt of the crane-tip heave time series (3.11) (fig. 3.2).

    Parameters
    ----------
    tip : TipMotion
    duration_s : float
        Length of the excerpt from t = 0 [s].
    ax : Axes, optional
    samples : int
        Points drawn.
    """
    ax = axes_or_new(ax, PLOT_SIZE_IN)
    t = np.linspace(0.0, duration_s, samples)
    if tip.is_sampled:
        t = t[t <= tip.time_s[-1]]
    ax.plot(t, tip.heave(t), lw=1.0)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("crane-tip heave z_tip [m]")
    # wrap: the description (sea, RAO, tip position) is longer than a figure is wide
    ax.set_title(f"Crane-tip heave: {tip.description}" if tip.description else "Crane-tip heave",
                 wrap=True)
    ax.grid(True, alpha=0.3)
    return ax
