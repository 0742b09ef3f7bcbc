"""Figure of a :class:`analysis.robust.RobustDesign`: margin over beta, damping over L.

Follows :mod:`hcctrl.plotting` (an optional pair of axes, returns them); never selects a
backend.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from analysis.robust import REQUIRED_GAIN_MARGIN_DB, RobustDesign
from hcctrl.plotting import panels_or_new


def robust_margins_plot(robust: RobustDesign, axes: Any = None) -> np.ndarray:
    """Left: P-loop gain margin over the bulk modulus at every point (nominal and robust K_p),
    the 6 dB requirement marked. Right: cable-load mode damping over the cable length for the
    lightest and heaviest load (least over the other parameters).

    Parameters
    ----------
    robust : RobustDesign
    axes : array of 2 Axes, optional
        Left and right panel; a new figure when None.

    Returns
    -------
    ndarray
        The 1 x 2 array of Axes drawn on.
    """
    axes = panels_or_new(axes, (1, 2), (9.0, 3.8))
    ax_gm, ax_z = axes[0]
    beta = np.array([p.values["supply.oil_bulk_modulus_Pa"] for p in robust.points]) / 1e9
    for design, marker, label in (("nominal", "o", f"nominal K_p = {robust.nominal_gains.kp:.3g}"),
                                  ("robust", "s", f"robust K_p = {robust.robust_gains.kp:.3g}")):
        gm = [getattr(p, design).gain_margin_dB for p in robust.points]
        ax_gm.scatter(beta, gm, marker=marker, s=14, alpha=0.6, label=label)
    ax_gm.axhline(REQUIRED_GAIN_MARGIN_DB, color="k", ls="--", lw=0.8, label="6 dB")
    ax_gm.axhline(0.0, color="r", lw=0.6)
    ax_gm.set_xlabel("effective bulk modulus β [GPa]")
    ax_gm.set_ylabel("gain margin [dB]")
    ax_gm.legend(fontsize=7)
    masses = sorted({p.values["load.mass_kg"] for p in robust.points})
    lengths = sorted({p.values["cable.length_m"] for p in robust.points if p.corner})
    for mass in (masses[0], masses[-1]):
        for design, ls in (("nominal", "-"), ("robust", "--")):
            least = [min(getattr(p, design).cable_mode_damping for p in robust.points
                         if p.corner and p.values["load.mass_kg"] == mass
                         and p.values["cable.length_m"] == length) for length in lengths]
            ax_z.semilogx(lengths, least, ls=ls, marker=".",
                          label=f"{design}, {mass / 1e3:g} t")
    ax_z.set_xlabel("cable length L [m]")
    ax_z.set_ylabel("cable-load mode damping (least)")
    ax_z.legend(fontsize=7)
    return axes
