"""Figures of a lowering against cable length: tension envelope, attenuation, piston stroke.

Each ``*_plot`` function follows :mod:`hcctrl.plotting`: it draws on the given matplotlib
``ax`` (a new figure when None) and returns it; the lengths where omega_c(L) of (6.3) lies in
the wave band are shaded. :func:`save_lowering_figures` writes the set as PNGs with
:func:`hcctrl.plotting.save_figure`.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Callable

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from hcctrl.plotting import axes_or_new, new_figure, save_figure

if TYPE_CHECKING:
    from hcctrl.app.lowering import LoweringRun

PLOT_SIZE_IN = (8.0, 4.5)  # a new figure of one plot [in]


def _payout(run: LoweringRun) -> list:
    return [w for w in run.windows if w.length_end_m > w.length_start_m]


def _mid(windows: list) -> np.ndarray:
    return np.array([0.5 * (w.length_start_m + w.length_end_m) for w in windows])


def _shade_resonance(ax: Axes, run: LoweringRun) -> None:
    low, high = run.resonance_band_m
    ax.axvspan(low, high, color="C3", alpha=0.12, zorder=0,
               label=f"omega_c(L) in the wave band {run.band_rad_s[0]:.2f}-"
                     f"{run.band_rad_s[1]:.2f} rad/s")
    for c in run.crossings:
        ax.axvline(c.length_m, color="C3", ls=":", lw=0.8)


def _limits(ax: Axes, run: LoweringRun) -> None:
    length = run.result.series["cable_length_m"]
    ax.set_xlim(float(np.min(length)), float(np.max(length)))
    ax.set_xlabel("cable length L [m]")


def tension_envelope_plot(run: LoweringRun, ax: Axes | None = None) -> Axes:
    """Cable force min / max per window and its static value F_c0(L) [kN] against L."""
    ax = axes_or_new(ax, PLOT_SIZE_IN)
    windows = _payout(run)
    mid = _mid(windows)
    lo = np.array([w.cable_force_min_N for w in windows]) / 1e3
    hi = np.array([w.cable_force_max_N for w in windows]) / 1e3
    ax.fill_between(mid, lo, hi, color="C0", alpha=0.35, step="mid",
                    label="cable force min-max per window")
    ax.plot(mid, [w.cable_force_static_N / 1e3 for w in windows], "k--", lw=1,
            label="static F_c0(L)")
    unstable = [w for w in windows if not w.stable]
    if unstable:
        ax.plot(_mid(unstable), [w.cable_force_max_N / 1e3 for w in unstable], "rx",
                label="window judged not stable")
    _shade_resonance(ax, run)
    _limits(ax, run)
    ax.set_ylabel("cable force [kN]")
    ax.set_title(f"Tension envelope, {run.gains_mode} gains")
    ax.legend(fontsize="small")
    return ax


def window_attenuation_plot(run: LoweringRun, ax: Axes | None = None) -> Axes:
    """Attenuation (std form, detrended) per window [%] against L."""
    ax = axes_or_new(ax, PLOT_SIZE_IN)
    windows = _payout(run)
    ax.step(_mid(windows), [100.0 * w.attenuation for w in windows], where="mid", color="C0",
            label="1 - sigma(z_lo) / sigma(z_tip) per window")
    _shade_resonance(ax, run)
    _limits(ax, run)
    ax.set_ylabel("attenuation [%]")
    ax.legend(fontsize="small")
    return ax


def stroke_plot(run: LoweringRun, ax: Axes | None = None) -> Axes:
    """Piston position x_p against L (whole run) with the stroke limits."""
    ax = axes_or_new(ax, PLOT_SIZE_IN)
    s = run.result.series
    ax.plot(s["cable_length_m"], s["piston_position_m"], color="C2", lw=0.4, label="x_p")
    half = 0.5 * run.result.config.active.stroke_m
    for y in (-half, half):
        ax.axhline(y, color="k", lw=0.8)
    _shade_resonance(ax, run)
    _limits(ax, run)
    ax.set_ylabel("piston position x_p [m]")
    ax.set_title(f"Piston stroke, {run.gains_mode} gains (lines: stroke limits)")
    ax.legend(fontsize="small", loc="lower right")
    return ax


def _tension_and_attenuation(run: LoweringRun, fig: Figure) -> None:
    top, bottom = fig.subplots(2, 1, sharex=True)
    tension_envelope_plot(run, top)
    top.set_xlabel("")
    window_attenuation_plot(run, bottom)


def _stroke(run: LoweringRun, fig: Figure) -> None:
    stroke_plot(run, fig.add_subplot())


LOWERING_FIGURES: dict[str, Callable[[LoweringRun, Figure], None]] = {
    "lowering_tension": _tension_and_attenuation,
    "lowering_stroke": _stroke,
}


def save_lowering_figures(run: LoweringRun, directory: str | Path) -> dict[str, Path]:
    """Write :data:`LOWERING_FIGURES` as ``<directory>/<name>.png``; name -> path."""
    paths: dict[str, Path] = {}
    for name, draw in LOWERING_FIGURES.items():
        fig = new_figure(8.0, 6.0 if name == "lowering_tension" else 4.5)
        draw(run, fig)
        path = Path(directory) / f"{name}.png"
        save_figure(fig, path)
        paths[name] = path
    return paths
