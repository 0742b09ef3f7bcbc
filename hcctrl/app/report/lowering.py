"""The report's lowering section: the configured deployment (``[lowering]``, the baseline
50 -> 3000 m at 0.5 m/s), scheduled tension gains against the fixed gains of the end depth.

Two runs of :func:`hcctrl.app.lowering.lowering_run` (``hcctrl lower --gains scheduled`` and
``--gains fixed``) on the report's tension schedule (its lengths are the knots, so no design
is repeated), each a task of its own; for the baseline two 5910 s runs of the fixed-step plant,
about ten times a 600 s verification run each. Three figures, each with both runs, drawn by
:func:`lowering_figure`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Mapping

from matplotlib.figure import Figure as MplFigure

from hcctrl.app.lowering import LoweringRun
from hcctrl.app.lowering_plots import stroke_plot, tension_envelope_plot, window_attenuation_plot
from hcctrl.app.report.document import Figure, Paragraph, Section, Table
from hcctrl.app.report.figures import FigureFolder
from hcctrl.config import Config
from hcctrl.plotting import new_figure

MODES = ("scheduled", "fixed")
# name -> (plot of one run on an axes, caption, height per run [in])
FIGURES: dict[str, tuple[Callable[..., Any], str, float]] = {
    "lowering_tension": (tension_envelope_plot,
                         "Cable-force envelope per window against cable length, resonance band "
                         "shaded (top: scheduled, bottom: fixed gains)", 3.4),
    "lowering_attenuation": (window_attenuation_plot,
                             "Attenuation per window against cable length (std form, detrended)",
                             2.6),
    "lowering_stroke": (stroke_plot,
                        "Piston position against cable length with the stroke limits", 2.6),
}


@dataclass(frozen=True, eq=False)
class LoweringStudy:
    """The lowering of the configured deployment, per tension-gains mode.

    Attributes
    ----------
    config : Config
        The report's config (its ``[lowering]`` was run).
    runs : mapping
        :data:`MODES` -> :class:`~hcctrl.app.lowering.LoweringRun`.
    figures : tuple of Figure
        The :data:`FIGURES`, in that order.
    """

    config: Config
    runs: Mapping[str, LoweringRun]
    figures: tuple[Figure, ...]

    @property
    def operable(self) -> dict[str, bool]:
        """Gains mode -> every window of the lowering operable (:func:`sim.judge.judge_window`)."""
        return {mode: run.operable for mode, run in self.runs.items()}

    def to_json_dict(self) -> dict[str, Any]:
        """``summary.json`` ``lowering``: ``hcctrl lower --json`` per gains mode."""
        return {mode: run.payload() for mode, run in self.runs.items()}


def lowering_figure(figs: FigureFolder, name: str, *runs: LoweringRun) -> Figure:
    """Draw figure ``name`` of :data:`FIGURES` with one row per run (in :data:`MODES` order)."""
    plot, caption, height = FIGURES[name]

    def draw() -> MplFigure:
        fig = new_figure(8.0, height * len(runs))
        panels = fig.subplots(len(runs), 1, sharex=True, squeeze=False)[:, 0]
        for ax, run in zip(panels, runs):
            plot(run, ax)
        for ax in panels[:-1]:  # the shared length axis is labelled under the last panel only
            ax.set_xlabel("")
        return fig

    return figs.save(name, draw, caption)


def _summary_row(run: LoweringRun) -> list[str]:
    unstable = [w for w in run.windows if not w.stable]
    worst = min(run.windows, key=lambda w: w.attenuation)
    spread = max(w.cable_force_max_N - w.cable_force_min_N for w in run.windows)
    return [run.gains_mode, "stable" if run.stable else "unstable",
            (f"{unstable[0].length_start_m:.0f}-{unstable[-1].length_end_m:.0f} m "
             f"({len(unstable)} of {len(run.windows)})") if unstable else "none",
            f"{100 * worst.attenuation:.2f} % at {worst.length_start_m:.0f} m",
            f"{spread / 1e3:.0f} kN",
            f"{max(w.spool_saturation_fraction for w in run.windows) * 100:.0f} %",
            f"{run.result.energy_balance_error:.1e}"]


def lowering_section(study: LoweringStudy) -> Section:
    """The section "Lowering through the resonance lengths"."""
    config, runs = study.config, study.runs
    low = config.lowering
    sched = runs["scheduled"]
    fixed_length = low.end_length_m if low.fixed_length_m is None else low.fixed_length_m
    crossings = "; ".join(f"omega_c = {c.omega_rad_s:.3f} rad/s ({c.what}) at {c.length_m:.0f} m, "
                          f"t = {c.time_s:.0f} s" for c in sched.crossings) or "none"
    blocks = [
        Paragraph(
            f"The load lowered from {low.start_length_m:g} m to {low.end_length_m:g} m at "
            f"{low.speed_m_s:g} m/s (winch ramps of {config.winch.ramp_s:g} s, hold "
            f"{low.hold_s:g} s) in one nonlinear run, K_c = EA/L(t), through the lengths where "
            f"the cable-load frequency (6.3) lies in the wave band "
            f"{sched.band_rad_s[0]:.3f}-{sched.band_rad_s[1]:.3f} rad/s "
            f"({sched.resonance_band_m[0]:.0f}-{sched.resonance_band_m[1]:.0f} m). Crossings: "
            f"{crossings}. Scheduled: the recommended tension gains of the schedule "
            "interpolated in L(t) (integral gain on the rate of the integral term, bumpless); "
            f"fixed: the recommended gains of {fixed_length:g} m throughout. Judged per "
            f"{low.window_m:g} m window of cable (hcctrl lower; windows.csv with --out)."),
        Table(["gains", "verdict", "windows not stable", "lowest attenuation",
               "largest force swing", "spool saturated (max)", "energy error"],
              [_summary_row(r) for r in runs.values()],
              "Lowering, scheduled against fixed tension gains", verdict_column=1),
        *study.figures,
    ]
    return Section("Lowering through the resonance lengths", blocks)
