"""Time plots of a nonlinear run, its load-velocity spectrum and the passive p-V path.

Every ``*_plot`` function follows :mod:`hcctrl.plotting`: it draws on the given matplotlib
``ax`` (a new figure when ``ax`` is None) and returns the Axes. :func:`save_run_figures`
writes the whole set into a folder with :func:`hcctrl.plotting.save_figure`.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Callable

import numpy as np
from matplotlib.axes import Axes

from hcctrl.dimensioning import cable_load_frequency
from hcctrl.plotting import axes_or_new, new_figure, save_figure
from hcctrl.units import PA_PER_BAR
from sim.spectra import Spectrum, cable_load_band, load_velocity_spectrum

if TYPE_CHECKING:
    from sim.result import SimulationResult

RUN_FIGURE_SIZE_IN = (8.0, 4.5)  # each run figure [in]


def _legend_beside(ax: Axes) -> None:
    """Legend to the right of the axes, off the data (the time series fill the axes)."""
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize="small", frameon=False)


def _mark_window(ax: Axes, result: SimulationResult) -> None:
    ax.axvspan(0.0, result.analysis_start_s, color="0.9", zorder=0,
               label="ramp-in transient (not analysed)")


def heave_plot(result: SimulationResult, ax: Axes | None = None) -> Axes:
    """Crane-tip heave, piston position and load position (detrended) against time."""
    ax = axes_or_new(ax, RUN_FIGURE_SIZE_IN)
    s = result.series
    _mark_window(ax, result)
    ax.plot(result.time_s, s["tip_heave_m"], label="crane tip z_tip")
    ax.plot(result.time_s, s["piston_position_m"], label="piston x_p")
    ax.plot(result.time_s, s["load_position_m"] + s["winch_payout_m"],
            label="load z_lo (winch payout removed)")
    ax.set(title="Heave compensation: tip, piston and load", xlabel="time [s]",
           ylabel="vertical position [m]")
    ax.grid(True)
    _legend_beside(ax)
    return ax


def cable_force_plot(result: SimulationResult, ax: Axes | None = None) -> Axes:
    """Cable force against time, with the static force and the slack / snap events marked."""
    ax = axes_or_new(ax, RUN_FIGURE_SIZE_IN)
    _mark_window(ax, result)
    ax.plot(result.time_s, result.series["cable_force_N"] / 1e3, label="cable force F_c")
    ax.axhline(result.static_cable_force_N / 1e3, color="k", ls="--", lw=0.8,
               label="static force F_c0")
    snaps = [e.time_s for e in result.events if e.kind in ("slack", "retension")]
    if snaps:
        ax.plot(snaps, np.zeros(len(snaps)), "rv", label="slack / snap event")
    ax.set(title="Cable force", xlabel="time [s]", ylabel="force [kN]")
    ax.grid(True)
    _legend_beside(ax)
    return ax


def pressures_plot(result: SimulationResult, ax: Axes | None = None) -> Axes:
    """Active chamber pressures (gauge) and passive cylinder pressures (absolute) [bar]."""
    ax = axes_or_new(ax, RUN_FIGURE_SIZE_IN)
    s = result.series
    _mark_window(ax, result)
    for key, label in (("p_a1_Pa", "active chamber 1 p_A1 (gauge)"),
                       ("p_a2_Pa", "active chamber 2 p_A2 (gauge)"),
                       ("p_p1_Pa", "passive gas side p_P1 (abs)"),
                       ("p_p2_Pa", "passive rod side p_P2 (abs)")):
        ax.plot(result.time_s, s[key] / PA_PER_BAR, label=label)
    ax.set(title="Cylinder pressures", xlabel="time [s]", ylabel="pressure [bar]")
    ax.grid(True)
    _legend_beside(ax)
    return ax


def supply_pressure_plot(result: SimulationResult, ax: Axes | None = None) -> Axes:
    """Supply pressure against time with its set point (fig. 6.30)."""
    ax = axes_or_new(ax, RUN_FIGURE_SIZE_IN)
    _mark_window(ax, result)
    ax.plot(result.time_s, result.series["supply_pressure_Pa"] / PA_PER_BAR, label="supply pressure p_s")
    ax.axhline(result.config.supply.pressure_bar, color="k", ls="--", lw=0.8,
               label="set point")
    ax.set(title="Supply pressure (swashplate loop)", xlabel="time [s]",
           ylabel="pressure [bar]")
    ax.grid(True)
    _legend_beside(ax)
    return ax


def spectrum_plot(spectrum: Spectrum, ax: Axes | None = None, *,
                  omega_c_rad_s: float | None = None, omega_max_rad_s: float | None = None,
                  unit: str = "(m/s)^2 s/rad") -> Axes:
    """A PSD against frequency, with the cable-load band marked (fig. 6.13 / 6.16).

    Parameters
    ----------
    spectrum : Spectrum
    ax : Axes, optional
    omega_c_rad_s : float, optional
        Cable-load natural frequency to mark [rad/s].
    omega_max_rad_s : float, optional
        Upper end of the plotted range [rad/s]; default 2 omega_c or the whole spectrum.
    unit : str
        Unit of the density, for the axis label.
    """
    ax = axes_or_new(ax, RUN_FIGURE_SIZE_IN)
    ax.plot(spectrum.omega_rad_s, spectrum.density, label=f"Welch PSD of {spectrum.channel}")
    if omega_c_rad_s is not None:
        lo, hi = cable_load_band(omega_c_rad_s)
        ax.axvspan(lo, hi, color="tab:red", alpha=0.15, label="cable-load band")
        ax.axvline(omega_c_rad_s, color="tab:red", lw=0.8,
                   label=f"omega_c = {omega_c_rad_s:.2f} rad/s")
    if omega_max_rad_s is None and omega_c_rad_s is not None:
        omega_max_rad_s = max(2.0 * omega_c_rad_s, 3.0)
    ax.set_xlim(0.0, omega_max_rad_s)
    ax.set(title="Load velocity frequency content", xlabel="frequency omega [rad/s]",
           ylabel=f"PSD [{unit}]")
    ax.grid(True)
    ax.legend(loc="upper right", fontsize="small")
    return ax


def load_velocity_spectrum_plot(result: SimulationResult, ax: Axes | None = None) -> Axes:
    """The run's load-velocity spectrum with omega_c marked (fig. 6.13 / 6.16)."""
    length = float(np.nanmean(result.series["cable_length_m"]))
    return spectrum_plot(load_velocity_spectrum(result), ax,
                         omega_c_rad_s=cable_load_frequency(result.config, length))


def passive_pv_plot(result: SimulationResult, ax: Axes | None = None) -> Axes:
    """Path of the passive cylinder's gas side in the p-V plane (fig. 6.3)."""
    ax = axes_or_new(ax, RUN_FIGURE_SIZE_IN)
    s = result.series
    ax.plot(s["gas_volume_m3"], s["p_p1_Pa"] / PA_PER_BAR, lw=0.8, label="gas side p_P1(V)")
    ax.plot(s["gas_volume_m3"][:1], s["p_p1_Pa"][:1] / PA_PER_BAR, "ko", label="start (static)")
    ax.set(title="Passive cylinder p-V path", xlabel="gas volume V [m^3]",
           ylabel="absolute pressure [bar]")
    ax.grid(True)
    ax.legend(loc="upper right", fontsize="small")
    return ax


RUN_FIGURES: dict[str, Callable[[SimulationResult, Axes], Axes]] = {
    "heave": heave_plot,
    "cable_force": cable_force_plot,
    "pressures": pressures_plot,
    "supply_pressure": supply_pressure_plot,
    "load_velocity_spectrum": load_velocity_spectrum_plot,
    "passive_pv": passive_pv_plot,
}


def save_run_figures(result: SimulationResult, directory: str | Path) -> dict[str, Path]:
    """Write every run figure as ``<directory>/<name>.png`` (:func:`~hcctrl.plotting.save_figure`).

    Parameters
    ----------
    result : SimulationResult
    directory : str or Path
        Existing, writable folder.

    Returns
    -------
    dict
        Figure name -> path of the written PNG, in :data:`RUN_FIGURES` order. The passive p-V
        path is left out when the passive cylinder is disabled.
    """
    directory = Path(directory)
    paths: dict[str, Path] = {}
    for name, plot in RUN_FIGURES.items():
        if name == "passive_pv" and not result.config.passive.enabled:
            continue
        fig = new_figure(*RUN_FIGURE_SIZE_IN)
        plot(result, fig.add_subplot())
        path = directory / f"{name}.png"
        save_figure(fig, path)
        paths[name] = path
    return paths
