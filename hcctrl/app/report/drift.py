"""Report section: the tension feedback on a wrong static force, today's plain integral against
the drift remedy, in the nonlinear plant (issue 10).

:func:`drift_study` (a task of the report) makes the two runs and the figure;
:func:`drift_section` writes the section from the :class:`DriftStudy`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping

from matplotlib.figure import Figure as MplFigure

from analysis.loop import proportional_gain_6db
from analysis.tension_feedback import recommended_tension_gains
from hcctrl.app.report.document import Figure, Paragraph, Section
from hcctrl.app.report.figures import FigureFolder
from hcctrl.config import Config
from hcctrl.controller import ControllerGains, resolve_gains
from sim import run_simulation
from sim.metrics import Metrics, compute_metrics

MASS_ERROR = -0.05  # the controller believes a 5 % lighter load
DURATION_S = 120.0
FIGURE_NAME = "tension_drift"
PLAIN, REMEDY = "plain integral (today)", "with the drift remedy"


@dataclass(frozen=True)
class DriftStudy:
    """The configured sea with a 5 % load-mass error, plain integral against the remedy.

    Attributes
    ----------
    config : Config
        The report's config.
    remedy : ControllerGains
        The recommended tension gains with the configured drift remedy; the plain integral
        is the same without it.
    metrics : mapping
        :data:`PLAIN`, :data:`REMEDY` -> metrics of the run.
    figure : Figure
        Piston position of both runs against the end stops.
    """

    config: Config
    remedy: ControllerGains
    metrics: Mapping[str, Metrics]
    figure: Figure

    def to_json_dict(self) -> dict[str, Any]:
        """``summary.json`` ``tension_drift``: per run the mean, least and largest piston
        position, the end-stop hit and the attenuation."""
        return {name: {"piston_mean_m": m.piston_mean_m, "piston_min_m": m.piston_min_m,
                       "piston_max_m": m.piston_max_m, "end_stop_hit": m.end_stop_hit,
                       "attenuation": m.attenuation} for name, m in self.metrics.items()}


def drift_study(config: Config, figs: FigureFolder) -> DriftStudy:
    """Two runs of the configured sea with a 5 % load-mass error: the recommended tension gains
    with a plain integral (F_c0 fixed at the estimate) and with the remedy.

    Parameters
    ----------
    config : Config
    figs : FigureFolder
        Where the figure is saved.
    """
    remedy = resolve_gains(config, proportional_gain_6db(config))
    k_i, k_pt = recommended_tension_gains(config)
    remedy = ControllerGains(kp=remedy.kp, tension_integral_gain=k_i,
                             tension_proportional_gain=k_pt,
                             force_reference_time_s=remedy.force_reference_time_s,
                             integral_leak_time_s=remedy.integral_leak_time_s)
    today = ControllerGains(kp=remedy.kp, tension_integral_gain=k_i,
                            tension_proportional_gain=k_pt)
    run_config = config.replace(**{
        "sim.duration_s": DURATION_S, "sim.transient_s": min(config.sim.transient_s, 60.0),
        "controller.load_mass_estimate_kg": (1.0 + MASS_ERROR) * config.load.mass_kg})
    results = {PLAIN: run_simulation(run_config, today),
               REMEDY: run_simulation(run_config, remedy)}
    half = 0.5 * config.active.stroke_m

    def draw() -> MplFigure:
        fig = MplFigure(figsize=(8.0, 3.6), layout="constrained")
        ax = fig.add_subplot()
        for name, r in results.items():
            ax.plot(r.time_s, r.series["piston_position_m"], lw=0.8, label=name)
        for y in (-half, half):
            ax.axhline(y, color="k", ls="--", lw=0.8)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("piston x_p [m] (0 = mid-stroke)")
        ax.legend(fontsize=8)
        return fig

    figure = figs.save(FIGURE_NAME, draw, "Piston position with a 5 % load-mass error: plain "
                                          "integral against the drift remedy (dashed: end stops)")
    return DriftStudy(config=config, remedy=remedy,
                      metrics={name: compute_metrics(r) for name, r in results.items()},
                      figure=figure)


def drift_section(study: DriftStudy) -> Section:
    """The section "Tension feedback on a wrong static force"."""
    config, remedy = study.config, study.remedy
    text = "; ".join(f"{name}: mean x_p {m.piston_mean_m:+.3f} m, end stop "
                     f"{'hit' if m.end_stop_hit else 'not reached'}, attenuation "
                     f"{100 * m.attenuation:.1f} %" for name, m in study.metrics.items()
                     if math.isfinite(m.piston_mean_m))
    return Section("Tension feedback on a wrong static force", [
        Paragraph(f"The controller believes a load {100 * -MASS_ERROR:g} % lighter than it is "
                  f"(controller.load_mass_estimate_kg), configured sea, {config.cable.length_m:g} "
                  f"m, the recommended K_I = {remedy.tension_integral_gain:.3g} m/(N s), K_P = "
                  f"{remedy.tension_proportional_gain:.3g} m/N. With a "
                  "plain integral the static-force error is integrated into a piston drift "
                  "K_I·ΔF; with the remedy (F_c0 tracked with T_f = "
                  f"{remedy.force_reference_time_s:g} s, integral leak T_a = "
                  f"{remedy.integral_leak_time_s:g} s) it is a transient. {text}."),
        study.figure])
