"""Report section: margins over the parameter uncertainty, the robust gains, and the worst case
in the nonlinear plant (issue 10).

:func:`robustness_section` returns the :class:`~hcctrl.app.report.document.Section` and its
``summary.json`` payload (``hcctrl design --robust --json``'s ``robust`` object plus the two
worst-case runs).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from analysis.robust import robust_design
from analysis.robust_plots import robust_margins_plot
from hcctrl.app.report.document import Figure, Paragraph, Section, Table
from hcctrl.config import Config
from hcctrl.controller import ControllerGains
from hcctrl.plotting import save_figure
from sim import run_simulation
from sim.metrics import compute_metrics

FIGURE_NAME = "robust_margins"


def _fmt(value: float, digits: int = 4) -> str:
    return f"{value:.{digits}g}"


def _worst_run(config: Config, gains: ControllerGains) -> dict[str, Any]:
    m = compute_metrics(run_simulation(config, gains))
    return {"attenuation": m.attenuation, "stable": m.stable,
            "spool_max_fraction": m.spool_max_fraction, "end_stop_hit": m.end_stop_hit}


def robustness_section(config: Config, figures_folder: Path) -> tuple[Section, dict[str, Any]]:
    """The robustness section of the design report and its summary payload.

    Parameters
    ----------
    config : Config
        The configured system; ``[uncertainty]`` sets the ranges.
    figures_folder : Path
        Where the figure PNG is written.
    """
    import matplotlib.pyplot as plt

    robust = robust_design(config)
    r = robust.to_json_dict()
    fig = robust_margins_plot(robust)[0, 0].figure
    path = figures_folder / f"{FIGURE_NAME}.png"
    save_figure(fig, path)
    plt.close(fig)
    worst_config = config.replace(**robust.worst.values)
    runs = {name: _worst_run(worst_config, gains)
            for name, gains in (("nominal", robust.nominal_gains),
                                ("robust", robust.robust_gains))}
    rows = [[label, _fmt(r[f"{key}_nominal"]), _fmt(r[f"{key}_robust"])] for label, key in (
        ("K_p [m/m]", "K_p"), ("K_I [m/(N s)]", "tension_integral_gain"),
        ("gain margin at the worst point [dB]", "gain_margin_dB_worst"),
        ("phase margin at the worst point [deg]", "phase_margin_deg_worst"),
        ("hydraulic-mode damping at the worst point", "hydraulic_damping_worst"),
        ("cable-load mode damping, least over the set", "cable_mode_damping_min"),
        ("predicted attenuation, least over the set (std form)", "attenuation_min"))]
    rows.append(["nonlinear run at the worst point: attenuation / stable / spool max",
                 *(f"{_fmt(runs[n]['attenuation'], 3)} / {'yes' if runs[n]['stable'] else 'no'}"
                   f" / {_fmt(runs[n]['spool_max_fraction'], 2)}" for n in ("nominal", "robust"))])
    worst = " ".join(f"--set {k}={v:g}" for k, v in r["worst_case"].items())
    blocks = [
        Paragraph(f"The design is checked over the uncertainty set of the config ({r['method']}; "
                  f"{r['points_checked']} points). The worst point, least gain margin with the "
                  f"nominal gains: {worst}. The robust K_p is the largest with a 6 dB gain "
                  "margin at every point, the tension design is redone with it. The linear model "
                  "(6.33) has no flow-pressure coefficient at the valve null; the nonlinear "
                  "plant's laminar orifice band and Coulomb friction add damping, so the linear "
                  "worst case is the conservative one."),
        Table(["quantity", "nominal", "robust"], rows, "Worst case over the uncertainty set"),
        Figure(path, "Gain margin over the bulk modulus at every point of the set, and the "
                     "least cable-load mode damping over the cable length"),
    ]
    return (Section("Robustness over the parameter uncertainty", blocks),
            {**r, "worst_case_runs": runs})
