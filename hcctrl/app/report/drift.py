"""Report section: the tension feedback on a wrong static force, today's plain integral against
the drift remedy, in the nonlinear plant (issue 10).

:func:`drift_study` (a task of the report) makes the two runs and the figure;
:func:`drift_section` writes the section from the :class:`DriftStudy`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any, Mapping

from matplotlib.figure import Figure as MplFigure

from analysis.controller_resolution import recommended_tension_design, resolve_controller
from analysis.tension_feedback import TensionGainPoint
from hcctrl.app.report.document import Figure, Paragraph, Section
from hcctrl.app.report.figures import FigureFolder, new_figure
from hcctrl.config import Config
from hcctrl.controller import ControllerGains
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
    design : TensionGainPoint
        The tension design for a load-mass estimate with this error (its status and binding
        constraint are reported).
    remedy : ControllerGains
        Its tension gains and drift remedy (where the design has none admissible, those of the
        design without the binding constraint); the plain integral is the same without the
        remedy.
    metrics : mapping
        :data:`PLAIN`, :data:`REMEDY` -> metrics of the run.
    figure : Figure
        Piston position of both runs against the end stops.
    """

    config: Config
    design: TensionGainPoint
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
    """Two runs of the configured sea with a 5 % load-mass error: the tension gains the design
    gives for that estimate with a plain integral (F_c0 fixed at the estimate) and with the
    remedy.

    Parameters
    ----------
    config : Config
    figs : FigureFolder
        Where the figure is saved.
    """
    # the design for the load-mass estimate with this error: it meets the piston band but not
    # the load-drift bound (the reason for the measured estimate), so the design without that
    # bound is the remedy shown
    load_mass = config.replace(**{"controller.static_force_estimate": "load-mass",
                                  "controller.load_mass_uncertainty": abs(MASS_ERROR)})
    point = recommended_tension_design(load_mass)
    if point.status == "ok" or point.without_binding is None:
        gains, remedy_s = point.gains, point.remedy_s
    else:
        alt = point.without_binding
        gains = (alt.integral_gain, alt.proportional_gain)
        remedy_s = (alt.force_reference_time_s, alt.integral_leak_time_s)
    remedy = replace(resolve_controller(config, tension="off"), tension_integral_gain=gains[0],
                     tension_proportional_gain=gains[1], force_reference_time_s=remedy_s[0],
                     integral_leak_time_s=remedy_s[1])
    today = replace(remedy, force_reference_time_s=math.inf, integral_leak_time_s=math.inf)
    run_config = config.replace(**{  # engaged at t = 0 on the believed (wrong) load mass
        "sim.duration_s": DURATION_S, "sim.transient_s": min(config.sim.transient_s, 60.0),
        "controller.static_force_estimate": "load-mass",
        "controller.load_mass_estimate_kg": (1.0 + MASS_ERROR) * config.load.mass_kg})
    results = {PLAIN: run_simulation(run_config, today),
               REMEDY: run_simulation(run_config, remedy)}
    half = 0.5 * config.active.stroke_m

    def draw() -> MplFigure:
        fig, ax = new_figure(8.0, 3.6)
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
    return DriftStudy(config=config, design=point, remedy=remedy,
                      metrics={name: compute_metrics(r) for name, r in results.items()},
                      figure=figure)


def drift_section(study: DriftStudy) -> Section:
    """The section "Tension feedback on a wrong static force"."""
    config, remedy, point = study.config, study.remedy, study.design
    text = "; ".join(f"{name}: mean x_p {m.piston_mean_m:+.3f} m, end stop "
                     f"{'hit' if m.end_stop_hit else 'not reached'}, attenuation "
                     f"{100 * m.attenuation:.1f} %" for name, m in study.metrics.items()
                     if math.isfinite(m.piston_mean_m))
    return Section("Tension feedback on a wrong static force", [
        Paragraph(f"The controller believes a load {100 * -MASS_ERROR:g} % lighter than it is "
                  f"(controller.load_mass_estimate_kg), configured sea, {config.cable.length_m:g} "
                  f"m, the K_I = {remedy.tension_integral_gain:.3g} m/(N s), K_P = "
                  f"{remedy.tension_proportional_gain:.3g} m/N the design gives "
                  "for a 5 % load-mass estimate (controller.static_force_estimate = "
                  f"\"load-mass\": {point.status}"
                  + (f", {point.binding_constraint} binding; the design without it" if
                     point.status != "ok" else "") + "). With a "
                  "plain integral the static-force error is integrated into a piston drift "
                  "K_I·ΔF; with the remedy (F_c0 tracked with T_f = "
                  f"{remedy.force_reference_time_s:g} s, integral leak T_a = "
                  f"{remedy.integral_leak_time_s:g} s) it is a transient. {text}."),
        study.figure])
