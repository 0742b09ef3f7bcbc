"""Report section: margins over the parameter uncertainty, the robust gains, and the worst case
in the nonlinear plant (issue 10).

The report's tasks: the robust design (:func:`analysis.robust.robust_design`), then, each on
its own, :func:`worst_case_run` with the nominal and with the robust gains and
:func:`robust_figure`. :func:`robustness_section` writes the section from the
:class:`RobustnessStudy`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

from analysis.robust import RobustDesign
from analysis.robust_plots import robust_margins_plot
from hcctrl.app.report.document import Figure, Paragraph, Section, Table
from hcctrl.app.report.figures import FigureFolder
from hcctrl.config import Config
from sim import run_simulation
from sim.metrics import Metrics, compute_metrics

FIGURE_NAME = "robust_margins"
DESIGNS = ("nominal", "robust")


def _fmt(value: float, digits: int = 4) -> str:
    return f"{value:.{digits}g}"


@dataclass(frozen=True, eq=False)
class RobustnessStudy:
    """The robust design and its worst point in the nonlinear plant.

    Attributes
    ----------
    design : RobustDesign
    worst_case_runs : mapping
        :data:`DESIGNS` -> metrics of the run at the worst point with those gains.
    figure : Figure
        The margins over the set.
    """

    design: RobustDesign
    worst_case_runs: Mapping[str, Metrics]
    figure: Figure

    def to_json_dict(self) -> dict[str, Any]:
        """``summary.json`` ``robustness``: ``hcctrl design --robust --json``'s ``robust``
        object and ``worst_case_runs`` (attenuation, stable, spool_max_fraction, end_stop_hit
        per design)."""
        return {**self.design.to_json_dict(), "worst_case_runs": {
            name: {"attenuation": m.attenuation, "stable": m.stable,
                   "spool_max_fraction": m.spool_max_fraction, "end_stop_hit": m.end_stop_hit}
            for name, m in self.worst_case_runs.items()}}


def worst_case_run(config: Config, design: str, robust: RobustDesign) -> Metrics:
    """The configured run at the worst point of the set, with the ``design``'s gains
    (``"nominal"`` or ``"robust"``)."""
    gains = robust.nominal_gains if design == "nominal" else robust.robust_gains
    return compute_metrics(run_simulation(config.replace(**robust.worst.values), gains))


def robust_figure(figs: FigureFolder, robust: RobustDesign) -> Figure:
    """The gain margin over the bulk modulus and the least cable-load mode damping."""
    return figs.save(FIGURE_NAME, lambda: robust_margins_plot(robust)[0, 0].figure,
                     "Gain margin over the bulk modulus at every point of the set, and the "
                     "least cable-load mode damping over the cable length")


def robustness_section(study: RobustnessStudy) -> Section:
    """The section "Robustness over the parameter uncertainty"."""
    robust, runs = study.design, study.worst_case_runs
    nominal, worst = robust.nominal_gains, robust.worst
    rows = [
        ["K_p [m/m]", _fmt(nominal.kp), _fmt(robust.robust_gains.kp)],
        ["K_I [m/(N s)]", _fmt(nominal.tension_integral_gain),
         _fmt(robust.robust_gains.tension_integral_gain)],
        *[[label, _fmt(getattr(worst.nominal, field)), _fmt(getattr(worst.robust, field))]
          for label, field in (("gain margin at the worst point [dB]", "gain_margin_dB"),
                               ("phase margin at the worst point [deg]", "phase_margin_deg"),
                               ("hydraulic-mode damping at the worst point",
                                "hydraulic_damping"))],
        *[[label, _fmt(robust.worst_of("nominal", field)), _fmt(robust.worst_of("robust", field))]
          for label, field in (("cable-load mode damping, least over the set",
                                "cable_mode_damping"),
                               ("predicted attenuation, least over the set (std form)",
                                "attenuation"))],
        ["nonlinear run at the worst point: attenuation / stable / spool max",
         *(f"{_fmt(runs[n].attenuation, 3)} / {'yes' if runs[n].stable else 'no'}"
           f" / {_fmt(runs[n].spool_max_fraction, 2)}" for n in DESIGNS)],
    ]
    point = " ".join(f"--set {k}={v:g}" for k, v in worst.values.items())
    return Section("Robustness over the parameter uncertainty", [
        Paragraph(f"The design is checked over the uncertainty set of the config "
                  f"({robust.method}; {len(robust.points)} points). The worst point, least gain "
                  f"margin with the nominal gains: {point}. The robust K_p is the largest with "
                  "a 6 dB gain margin at every point, the tension design is redone with it. The "
                  "linear model (6.33) has no flow-pressure coefficient at the valve null; the "
                  "nonlinear plant's laminar orifice band and Coulomb friction add damping, so "
                  "the linear worst case is the conservative one."),
        Table(["quantity", "nominal", "robust"], rows, "Worst case over the uncertainty set"),
        study.figure,
    ])
