"""Frequency-domain figures of a :class:`analysis.design.DesignReport` and of P loops.

Each ``*_plot`` function follows :mod:`hcctrl.plotting`: it draws on the given ``ax`` (``axes``
for the two panels of a Bode diagram), a new pyplot figure when None, and returns the Axes (a
2 x 1 array of Axes for a Bode diagram, as ``control.bode_plot``). The Bode and Nyquist plots
are ``control.bode_plot`` / ``control.nyquist_plot`` with the margins marked as python-control
marks them, the root locus ``control.root_locus_plot`` with the design's gains marked.
:data:`FIGURES` draws each design figure on a figure of its own, to save::

    fig = FIGURES["bode"](design(config)); save_figure(fig, "bode.png")

This module never selects a backend; the CLI entry points use Agg.
"""

from __future__ import annotations

from functools import partial
from typing import Any, Callable

import control as ct
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from analysis.design import DesignReport
from analysis.loop import ProportionalLoop
from analysis.tension_feedback import GAIN_MARGIN_FACTOR, TensionSchedule
from hcctrl.plotting import axes_or_new, new_figure, panels_or_new

BODE_SIZE_IN = (7.5, 7.0)  # a new Bode diagram's figure [in]
PLOT_SIZE_IN = (7.5, 3.8)  # a new one-panel figure [in]
NYQUIST_SIZE_IN = (7.5, 5.0)  # equal axes: higher than the others [in]


def _bode_grid(omega_h_rad_s: float) -> np.ndarray:
    """Four decades around omega_h, the frequency grid of the Bode diagrams [rad/s]."""
    return np.geomspace(1e-1, 1e3, 2000) * (omega_h_rad_s / 170.0)


def _loop_bode(loops: dict[str, ProportionalLoop], omega_rad_s: np.ndarray, axes: np.ndarray,
               title: str) -> np.ndarray:
    """``control.bode_plot`` of the loops on ``axes`` with their margins (python-control's
    margin lines, and one line per loop under ``title``: GM and PM with their frequencies).
    The margin lines name a loop by its system name ("P loop", or "loop k" of several; a
    system name takes no '.'), the legend by its label."""
    axes[0, 0].set_title(title)
    names = ["P loop"] if len(loops) == 1 else [f"loop {k}" for k in range(1, len(loops) + 1)]
    labels = list(loops) if len(loops) == 1 else [f"{n}: {lb}" for n, lb in zip(names, loops)]
    ct.bode_plot([loop.loop.copy(name=n) for n, loop in zip(names, loops.values())],
                 omega_rad_s, ax=axes, dB=True, label=labels, display_margins=True, title=False)
    axes[0, 0].axhline(0.0, color="k", lw=0.6)
    axes[1, 0].axhline(-180.0, color="k", lw=0.6)
    for ax in axes[:, 0]:
        ax.legend(fontsize=8)
    return axes


def bode_plot(report: DesignReport, axes: Any = None) -> np.ndarray:
    """Bode diagram of the servo x_p/x_v of (6.33) and the P loop K_p G_v, the loop's gain and
    phase margin marked (fig. 6.8).

    Parameters
    ----------
    report : DesignReport
    axes : array of 2 Axes, optional
        Magnitude and phase axes; a new figure when None.

    Returns
    -------
    ndarray
        The 2 x 1 array of Axes drawn on (magnitude, phase).
    """
    axes = panels_or_new(axes, (2, 1), BODE_SIZE_IN, sharex=True)
    w = _bode_grid(report.servo.omega_h_rad_s)
    # the servo alone has no margins of interest (its gain is the loop's over K_p): no markers
    ct.bode_plot(report.servo_tfs.spool_to_piston, w, ax=axes, dB=True,
                 label="servo $x_p/x_v$ (6.33)", title=False)
    loop = report.loop
    return _loop_bode({f"P loop $K_p G_v$, $K_p$ = {loop.K_p:.4g}": loop}, w, axes,
                      "Servo (6.33) and proportional position loop")


def nyquist_plot(report: DesignReport, ax: Axes | None = None) -> Axes:
    """``control.nyquist_plot`` of the P loop: the critical point -1, the integrator indented,
    the part beyond |L| = 2.5 scaled onto that circle; the phase crossover marked.

    Parameters
    ----------
    report : DesignReport
    ax : Axes, optional

    Returns
    -------
    Axes
    """
    ax = axes_or_new(ax, NYQUIST_SIZE_IN)
    loop = report.loop
    resp = ct.nyquist_response(loop.loop, warn_nyquist=False)
    ct.nyquist_plot(resp, ax=ax, label=f"$L(j\\omega)$, $K_p$ = {loop.K_p:.4g}",
                    max_curve_magnitude=2.5, title=False)
    if np.isfinite(loop.gain_margin):
        ax.plot([-1.0 / loop.gain_margin], [0.0], "o", color="C3",
                label=f"phase crossover, GM = {loop.gain_margin_dB:.2f} dB")
    ax.set_aspect("equal")
    ax.set_xlabel("Re L [-]")
    ax.set_ylabel("Im L [-]")
    ax.set_title(f"Nyquist, P loop ({resp.count} encirclements of -1)")
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    return ax


def root_locus_plot(report: DesignReport, ax: Axes | None = None) -> Axes:
    """``control.root_locus_plot`` of the servo loop over K_p (its loci and open-loop poles),
    with the closed-loop poles at the (6.37) and (6.36) gains marked.

    Parameters
    ----------
    report : DesignReport
    ax : Axes, optional

    Returns
    -------
    Axes
    """
    ax = axes_or_new(ax, PLOT_SIZE_IN)
    g_v = report.servo_tfs.spool_to_piston
    gains = np.geomspace(1e-3, 3.0, 600) * report.K_p_limit
    poles, zeros, loci = ct.root_locus_plot(g_v, gains=gains, ax=ax, color="C0", title=False,
                                            legend_loc=False).lines[0]
    for line in poles:
        line.set(color="k", markeredgecolor="k", markersize=9, label="open-loop poles")
    for line in zeros:
        line.set(color="k", markeredgecolor="k", label="open-loop zeros")
    for k, line in enumerate(loci):
        line.set(lw=1, label="closed-loop poles over $K_p$" if k == 0 else "_nolegend_")
    for k, name, color in ((report.K_p_6dB, "6 dB gain (6.37)", "C2"),
                           (report.K_p_limit, "stability limit (6.36)", "C3")):
        p = ct.feedback(k * g_v, 1).poles()
        ax.plot(p.real, p.imag, "o", color=color, label=f"{name}: $K_p$ = {k:.4g}")
    ax.axvline(0.0, color="k", lw=0.6)
    w = report.servo.omega_h_rad_s
    ax.set_xlim(-1.2 * w, 0.5 * w)
    ax.set_ylim(-1.5 * w, 1.5 * w)
    ax.set_xlabel("Re s [rad/s]")
    ax.set_ylabel("Im s [rad/s]")
    ax.set_title("Root locus of the proportional servo loop")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="lower left")
    return ax


def resonance_plot(report: DesignReport, ax: Axes | None = None) -> Axes:
    """w_c(L) (6.3) against the wave band, with the resonance lengths marked.

    Parameters
    ----------
    report : DesignReport
    ax : Axes, optional

    Returns
    -------
    Axes
    """
    ax = axes_or_new(ax, PLOT_SIZE_IN)
    m = report.resonance
    ax.loglog(m.lengths_m, m.omega_c_rad_s, color="C0", label=r"$\omega_c(L)$, cable mass ignored")
    if report.config.cable.mass_per_length_kg_m > 0.0:
        ax.loglog(m.lengths_m, m.omega_c_with_cable_mass_rad_s, color="C1",
                  label=r"$\omega_c(L)$ with cable mass")
    ax.axhspan(*m.band_rad_s, color="C2", alpha=0.2,
               label=f"half-power band of the wave spectrum {m.band_rad_s[0]:.2f}-"
                     f"{m.band_rad_s[1]:.2f} rad/s")
    ax.axhline(m.regular_omega_rad_s, color="C3", ls="--",
               label=f"regular T = {report.config.sea.period_s:g} s: L = "
                     f"{m.resonance_length_regular_m:.0f} m")
    ax.axhline(m.modal_omega_rad_s, color="C4", ls=":",
               label=f"modal (2.8) {m.modal_omega_rad_s:.3f} rad/s: L = "
                     f"{m.resonance_length_modal_m:.0f} m")
    for length, color in ((m.resonance_length_regular_m, "C3"), (m.resonance_length_modal_m, "C4")):
        ax.axvline(length, color=color, lw=0.8)
    ax.axvline(report.config.cable.length_m, color="k", lw=1.2,
               label=f"configured L = {report.config.cable.length_m:g} m")
    ax.set_xlabel("cable length L [m]")
    ax.set_ylabel(r"frequency [rad/s]")
    ax.set_title("Cable-load resonance map (6.3)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    return ax


def _design_figure(plot: Callable[..., Any], report: DesignReport) -> Figure:
    """``plot`` of ``report`` on a figure of its own (no pyplot state), to save."""
    if plot is bode_plot:
        fig = new_figure(*BODE_SIZE_IN)
        bode_plot(report, fig.subplots(2, 1, sharex=True, squeeze=False))
    else:
        fig = new_figure(*(NYQUIST_SIZE_IN if plot is nyquist_plot else PLOT_SIZE_IN))
        plot(report, fig.add_subplot())
    return fig


# the figures of ``hcctrl bode|nyquist|rlocus|resonance`` and the report's design figures:
# name -> design report -> Figure
FIGURES: dict[str, Callable[[DesignReport], Figure]] = {
    name: partial(_design_figure, plot) for name, plot in (
        ("bode", bode_plot), ("nyquist", nyquist_plot), ("rlocus", root_locus_plot),
        ("resonance", resonance_plot))}


def tension_schedule_plot(schedule: TensionSchedule, ax: Axes | None = None) -> Axes:
    """Tension-gain schedule over cable length: K_I stability limits, the recommended K_I
    (maximum predicted attenuation inside 6 dB margins) and, where recommended, K_P.

    Parameters
    ----------
    schedule : TensionSchedule
    ax : Axes, optional

    Returns
    -------
    Axes
    """
    ax = axes_or_new(ax, PLOT_SIZE_IN)
    lengths = np.array([p.length_m for p in schedule.points])
    lower = np.array([p.integral_gain_lower_limit for p in schedule.points])
    upper = np.array([p.integral_gain_upper_limit for p in schedule.points])
    rec = np.array([p.integral_gain_recommended for p in schedule.points])
    k_pt = np.array([p.proportional_gain_recommended for p in schedule.points])
    floor = 0.1 * (lower[lower > 0].min() if np.any(lower > 0) else rec.min())
    ax.fill_between(lengths, np.where(lower > 0, lower, floor), upper, color="C2", alpha=0.15,
                    label="stable $K_I$ (closed-loop poles)")
    ax.loglog(lengths, upper, "C3-", label="upper stability limit")
    if np.any(lower > 0):
        ax.loglog(lengths, np.where(lower > 0, lower, np.nan), "C1-",
                  label="lower stability limit (P alone unstable)")
    ax.loglog(lengths, rec, "C0o-",
              label=f"recommended: max. predicted attenuation, ≤ limit/{GAIN_MARGIN_FACTOR:g}")
    for length, k_i, kp in zip(lengths, rec, k_pt):
        if kp > 0:
            ax.annotate(f"$K_P$ = {kp:.3g} m/N", (length, k_i), textcoords="offset points",
                        xytext=(8, -14), fontsize=8, color="C0")
    ax.set_xlabel("cable length L [m]")
    ax.set_ylabel("$K_I$ [m/(N s)]")
    ax.set_title("Cable-tension feedback schedule (6.7)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    return ax


def loop_bode_plot(loops: dict[str, ProportionalLoop], omega_h_rad_s: float,
                   axes: Any = None) -> np.ndarray:
    """``control.bode_plot`` of several P loops (e.g. with and without spool dynamics), each
    with its gain and phase margin marked as python-control marks them.

    Parameters
    ----------
    loops : dict of label -> ProportionalLoop
    omega_h_rad_s : float
        Hydraulic natural frequency, centres the frequency grid [rad/s].
    axes : array of 2 Axes, optional
        Magnitude and phase axes; a new figure when None.

    Returns
    -------
    ndarray
        The 2 x 1 array of Axes drawn on (magnitude, phase).
    """
    axes = panels_or_new(axes, (2, 1), BODE_SIZE_IN, sharex=True)
    return _loop_bode(loops, _bode_grid(omega_h_rad_s), axes,
                      "P loop $K_p S(s) G_v(s)$ with the spool dynamics S")
