"""Compute the design report of one configuration: linear design, nonlinear runs, verdicts.

:func:`build_report` runs the steps (announced on a :class:`Progress`) into
:class:`~hcctrl.app.report.results.ReportResults`, and returns the
:class:`~hcctrl.app.report.document.Document` written from them
(:mod:`~hcctrl.app.report.sections`) with the ``summary.json`` dict
(:mod:`~hcctrl.app.report.summary`). The runs are planned in :mod:`~hcctrl.app.report.plan`,
judged in :mod:`~hcctrl.app.report.verdicts`.
"""

from __future__ import annotations

from pathlib import Path

from matplotlib.figure import Figure as MplFigure

from analysis.design import design as linear_design
from analysis.plots import FIGURES as DESIGN_FIGURES
from analysis.plots import plot_tension_schedule
from analysis.tension_feedback import tension_gain_schedule
from hcctrl.app.linearization_check import linearization_check, linearization_figure
from hcctrl.app.report.document import Document
from hcctrl.app.report.drift import drift_section
from hcctrl.app.report.figures import FIGURE_DPI, FigureFolder, new_figure
from hcctrl.app.report.lowering import lowering_section
from hcctrl.app.report.plan import (
    CONFIGURED_RUNS,
    RunRecord,
    run_spec,
    thesis_specs,
    verification_specs,
)
from hcctrl.app.report.progress import Progress
from hcctrl.app.report.results import ReportResults
from hcctrl.app.report.robustness import robustness_section
from hcctrl.app.report.sections import document
from hcctrl.app.report.sensing import sensing_section
from hcctrl.app.report.summary import summary_json
from hcctrl.app.report.sweep_section import sweep_section
from hcctrl.app.report.verdicts import comparisons, design_verdict, thesis_checks
from hcctrl.app.report.weather_section import weather_section
from hcctrl.app.sweep import SweepResult
from hcctrl.app.window import HindcastAnalysis
from hcctrl.config import Config, load_config
from hcctrl.sea_plots import plot_heave_spectra, plot_tip_heave
from hcctrl.sea_report import sea_report
from hcctrl.vessel import crane_tip_motion, tip_heave_spectrum

TIP_EXCERPT_S = 120.0  # the crane-tip heave figure shows the first this many seconds [s]


def _is_baseline(config: Config) -> bool:
    return config == load_config()


def step_count(config: Config) -> int:
    """Number of progress steps :func:`build_report` announces for ``config``."""
    lowering = 1  # hcctrl.app.report.lowering
    drift_and_robustness = 2  # hcctrl.app.report.drift, hcctrl.app.report.robustness
    sensing = 1  # hcctrl.app.report.sensing
    return (4 + lowering + drift_and_robustness + sensing
            + len(verification_specs(config, (0.0, 0.0))) + (1 if _is_baseline(config) else 0))


def build_report(config: Config, staging: Path, progress: Progress,
                 sweep: tuple[str, SweepResult] | None = None,
                 weather: HindcastAnalysis | None = None) -> tuple[Document, dict]:
    """Compute every section of the design report.

    Parameters
    ----------
    config : Config
        The configured system and run.
    staging : Path
        Folder to write ``figures/`` into.
    progress : Progress
        Step display; :func:`step_count` steps.
    sweep : (str, SweepResult), optional
        A sweep folder and its results: adds the operability section.
    weather : HindcastAnalysis, optional
        The sweep's weather windows at a hindcast's site: adds the weather-window section.

    Returns
    -------
    Document, dict
        The content to render, and the ``summary.json`` dict.
    """
    figs = FigureFolder(staging / "figures")
    baseline = _is_baseline(config)

    with progress.step("linear design"):
        design = linear_design(config)
        schedule = tension_gain_schedule(
            config, design.servo, design.gains.kp,
            velocity_feedforward_gain=design.gains.velocity_feedforward_gain)

    with progress.step("sea state and crane-tip motion"):
        sea = sea_report(config)
        sea_figs = []
        if config.vessel.motion != "prescribed":
            spectrum = tip_heave_spectrum(config)

            def draw_spectra() -> MplFigure:
                fig, ax = new_figure()
                plot_heave_spectra(spectrum, ax=ax)
                return fig

            sea_figs.append(figs.save("sea_spectra", draw_spectra,
                                      "Wave and crane-tip heave spectra (fig. 3.1)"))
        tip = crane_tip_motion(config)
        excerpt = min(TIP_EXCERPT_S, config.sim.duration_s)

        def draw_tip() -> MplFigure:
            fig, ax = new_figure(height=3.6)
            plot_tip_heave(tip, duration_s=excerpt, ax=ax)
            return fig

        sea_figs.append(figs.save("tip_heave", draw_tip,
                                  f"Crane-tip heave, first {excerpt:g} s (fig. 3.2)"))

    with progress.step("frequency-domain figures"):
        design_figs = {
            name: figs.save(f"design_{name}", lambda f=fn: f(design), caption)
            for name, fn, caption in (
                ("bode", DESIGN_FIGURES["bode"],
                 "Bode diagram: servo (6.33) and P loop with margins (fig. 6.8)"),
                ("nyquist", DESIGN_FIGURES["nyquist"], "Nyquist diagram of the P loop"),
                ("rlocus", DESIGN_FIGURES["rlocus"],
                 "Root locus over K_p with the 6 dB and limit gains"),
                ("resonance", DESIGN_FIGURES["resonance"],
                 "Cable–load resonance ω_c(L) against the wave band (6.3)"),
            )}
        design_figs["tension_schedule"] = figs.save(
            "design_tension_schedule", lambda: plot_tension_schedule(schedule),
            "Cable-tension feedback: stability limits and recommended K_I over cable length")

    with progress.step("nonlinear plant linearised at rest (fig. 6.7)"):
        lin_check = linearization_check(config)
        overlay = figs.save("linearization_bode", lambda: linearization_figure(lin_check),
                            "Servo (6.33) against the nonlinear plant linearised at rest "
                            "(fig. 6.7)")

    specs = verification_specs(config, design.tension.gains)
    records: dict[str, RunRecord] = {}
    for spec in specs:
        with progress.step(f"nonlinear run: {spec.title}"):
            records[spec.key] = run_spec(spec, config, figs)
    if baseline:
        with progress.step("thesis statement runs (2000 m, 3000 m, 100 m, 10 m; exact F_c0)"):
            for spec in thesis_specs(schedule, config):
                records[spec.key] = run_spec(spec, config)

    with progress.step("lowering, scheduled and fixed tension gains"):
        lowering, lowering_summary = lowering_section(config, figs.folder, schedule)
    with progress.step("tension feedback on a 5 % load-mass error"):
        drift, drift_summary = drift_section(config, figs.folder, FIGURE_DPI)
    with progress.step("robustness over the parameter uncertainty"):
        robustness, robustness_summary = robustness_section(config, figs.folder, FIGURE_DPI)
    with progress.step("sensing and valve: delay, feedforward, compensation, spool"):
        sensing, sensing_summary = sensing_section(config, figs.save)
    appended = [lowering, drift, robustness, sensing]
    sweep_summary = weather_summary = None
    if sweep is not None:
        section, sweep_summary = sweep_section(sweep[1], sweep[0], figs.save, config, records)
        appended.append(section)
    if weather is not None:
        section, weather_summary = weather_section(weather, figs.save)
        appended.append(section)

    designs = {key: linear_design(records[key].config) for key in CONFIGURED_RUNS}
    compared = comparisons(designs, records)
    thesis = thesis_checks(sea, design, records) if baseline else None
    results = ReportResults(
        config=config, design=design, schedule=schedule, sea=sea, linearization=lin_check,
        specs=tuple(specs), records=records, designs=designs, comparisons=tuple(compared),
        thesis=None if thesis is None else tuple(thesis),
        verdict=design_verdict(design, records, compared, thesis,
                               {mode: p["operable"] for mode, p in lowering_summary.items()}),
        sea_figures=tuple(sea_figs), design_figures=design_figs, linearization_figure=overlay,
        appended=tuple(appended),
        appended_summary={"lowering": lowering_summary, "tension_drift": drift_summary,
                          "robustness": robustness_summary,
                          "sensing_and_valve": sensing_summary, "sweep": sweep_summary,
                          "weather_window": weather_summary})
    doc = document(results)
    return doc, summary_json(results, doc)
