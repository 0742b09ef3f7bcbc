"""Compute the design report of one configuration: linear design, nonlinear runs, verdicts.

:func:`report_tasks` lists the report's computations as :class:`~hcctrl.app.report.execution.Task`
s with what each needs, every one computed once and shared: one linear design, one tension
schedule (the design figures, the thesis runs and the lowering take it), one robust design (its
worst-case runs and figure take it), each nonlinear run once (a sensing cell whose config is a
verification run's takes that run). :func:`build_report` runs them
(:func:`~hcctrl.app.report.execution.execute`, in parallel on a worker pool) and collects their
outputs into :class:`~hcctrl.app.report.results.ReportResults`, from which the document
(:mod:`~hcctrl.app.report.sections`) and ``summary.json`` (:mod:`~hcctrl.app.report.summary`)
are written. The runs are planned in :mod:`~hcctrl.app.report.plan`, judged in
:mod:`~hcctrl.app.report.verdicts`.

A new section adds its tasks here (:func:`report_tasks`), its typed result to
:class:`~hcctrl.app.report.results.ReportResults` (collected in :func:`build_report`), its
writer to :func:`~hcctrl.app.report.sections.document` and its entry to
:func:`~hcctrl.app.report.summary.summary_json`.
"""

from __future__ import annotations

from typing import Any, Mapping

from matplotlib.figure import Figure as MplFigure

from analysis.controller_resolution import resolved_position_gain
from analysis.design import DesignReport
from analysis.design import design as linear_design
from analysis.plots import FIGURES as DESIGN_FIGURES
from analysis.plots import tension_schedule_plot
from analysis.robust import robust_design
from analysis.servo import linearize_servo
from analysis.tension_feedback import SCHEDULE_LENGTHS_M, TensionSchedule, tension_gain_schedule
from hcctrl.app.linearization_check import (
    LinearizationCheck,
    linearization_check,
    linearization_figure,
)
from hcctrl.app.lowering import lowering_run
from hcctrl.app.report.document import Figure
from hcctrl.app.report.drift import drift_study
from hcctrl.app.report.execution import Task, WorkerPool, execute
from hcctrl.app.report.figures import FigureFolder, new_figure
from hcctrl.app.report.lowering import FIGURES as LOWERING_FIGURES
from hcctrl.app.report.lowering import MODES as LOWERING_MODES
from hcctrl.app.report.lowering import LoweringStudy, lowering_figure
from hcctrl.app.report.plan import (
    THESIS_SCHEDULED_LENGTHS_M,
    THESIS_TENSION_LENGTHS_M,
    RunRecord,
    exact_tension_run,
    recommended_tension_run,
    run_spec,
    scheduled_tension_run,
    takes_recommended_gains,
    thesis_exact_schedule,
    thesis_specs,
    verification_specs,
)
from hcctrl.app.report.predictions import configured_run_predictions
from hcctrl.app.report.progress import Progress
from hcctrl.app.report.results import ReportResults
from hcctrl.app.report.robustness import (
    DESIGNS as ROBUST_DESIGNS,
)
from hcctrl.app.report.robustness import (
    RobustnessStudy,
    robust_figure,
    worst_case_run,
)
from hcctrl.app.report.sensing import SensingStudy, sensing_cell, sensing_cells, spool_loop
from hcctrl.app.report.sweep_section import OperabilityStudy, operability_study
from hcctrl.app.report.verdicts import comparisons, design_verdict, thesis_checks
from hcctrl.app.report.weather_section import weather_study
from hcctrl.app.runs import warm_up
from hcctrl.app.sweep import SweepResult
from hcctrl.app.window import HindcastAnalysis
from hcctrl.config import Config, load_config
from hcctrl.controller import velocity_feedforward_gain
from hcctrl.sea_plots import heave_spectra_plot, tip_heave_plot
from hcctrl.sea_report import SeaReport, sea_report
from hcctrl.vessel import crane_tip_motion, tip_heave_spectrum

TIP_EXCERPT_S = 120.0  # the crane-tip heave figure shows the first this many seconds [s]
PLANT, DESIGN, SCHEDULE, PREDICTIONS, EXACT_SCHEDULE = ("plant", "design", "schedule",
                                                        "predictions", "exact_schedule")
SEA, LINEARIZATION, ROBUST, DRIFT, SPOOL = "sea", "linearization", "robust", "drift", "spool"
SWEEP, WEATHER = "sweep", "weather"
# Steps (progress lines) of the tasks; a verification run is a step of its own
STEP_PLANT = "nonlinear plant compiled (first run) or loaded from the cache"
STEP_DESIGN = "linear design"
STEP_SEA = "sea state and crane-tip motion"
STEP_FIGURES = "frequency-domain figures"
STEP_LINEARIZATION = "nonlinear plant linearised at rest (fig. 6.7)"
STEP_THESIS = "thesis statement runs (2000 m, 3000 m, 100 m, 10 m; exact F_c0)"
STEP_LOWERING = "lowering, scheduled and fixed tension gains"
STEP_DRIFT = "tension feedback on a 5 % load-mass error"
STEP_ROBUST = "robustness over the parameter uncertainty"
STEP_SENSING = "sensing and valve: delay, feedforward, compensation, spool"
STEP_SWEEP = "operability map of the sweep"
STEP_WEATHER = "weather windows at the hindcast's site"
# Relative compute times, for the order of the work: CPU time over that of a 600 s verification
# run with its figures (3.6 s), measured task by task on the baseline (one process, warm cache)
COST_PLANT, COST_DESIGN, COST_PREDICTIONS, COST_SCHEDULE = 0.15, 0.2, 0.05, 0.5
COST_SEA, COST_LINEARIZATION, COST_DRIFT, COST_SPOOL = 0.25, 0.45, 0.5, 0.8
COST_ROBUST, COST_LOWERING, COST_BARE_RUN, COST_SHARED_RUN = 1.0, 1.2, 0.13, 0.05
COST_FIGURE = 0.2  # a figure of one axes (the lowering's, the robust margins')
DESIGN_FIGURE_COSTS = {"bode": 0.6, "nyquist": 0.15, "rlocus": 0.2, "resonance": 0.25,
                       "tension_schedule": 0.4}  # the Bode plots' log axes cost most

DESIGN_FIGURE_CAPTIONS = {
    "bode": "Bode diagram: servo (6.33) and P loop with margins (fig. 6.8)",
    "nyquist": "Nyquist diagram of the P loop",
    "rlocus": "Root locus over K_p with the 6 dB and limit gains",
    "resonance": "Cable–load resonance ω_c(L) against the wave band (6.3)",
}


def _is_baseline(config: Config) -> bool:
    return config == load_config()


# --------------------------------------------------------------------------------------------
# Task functions of the core sections (the other sections' are in their modules)
# --------------------------------------------------------------------------------------------


def configured_schedule(config: Config) -> TensionSchedule:
    """The tension-gain schedule over :data:`analysis.tension_feedback.SCHEDULE_LENGTHS_M` at
    the configured K_p and K_v (as the design resolves them)."""
    lin = linearize_servo(config)
    return tension_gain_schedule(config, lin, resolved_position_gain(config),
                                 velocity_feedforward_gain=velocity_feedforward_gain(
                                     config, lin.velocity_gain_1_s))


def sea_study(config: Config, figs: FigureFolder) -> tuple[SeaReport, tuple[Figure, ...]]:
    """``hcctrl sea``'s report and the figures of the sea section."""
    figures = []
    if config.vessel.motion != "prescribed":
        spectrum = tip_heave_spectrum(config)

        def draw_spectra() -> MplFigure:
            fig, ax = new_figure()
            heave_spectra_plot(spectrum, ax=ax)
            return fig

        figures.append(figs.save("sea_spectra", draw_spectra,
                                 "Wave and crane-tip heave spectra (fig. 3.1)"))
    tip = crane_tip_motion(config)
    excerpt = min(TIP_EXCERPT_S, config.sim.duration_s)

    def draw_tip() -> MplFigure:
        fig, ax = new_figure(height=3.6)
        tip_heave_plot(tip, duration_s=excerpt, ax=ax)
        return fig

    figures.append(figs.save("tip_heave", draw_tip,
                             f"Crane-tip heave, first {excerpt:g} s (fig. 3.2)"))
    return sea_report(config), tuple(figures)


def design_figure(figs: FigureFolder, name: str, design: DesignReport) -> Figure:
    """Figure ``name`` of :data:`analysis.plots.FIGURES` (``design_<name>.png``)."""
    return figs.save(f"design_{name}", lambda: DESIGN_FIGURES[name](design),
                     DESIGN_FIGURE_CAPTIONS[name])


def schedule_figure(figs: FigureFolder, schedule: TensionSchedule) -> Figure:
    """The tension schedule's limits and recommended K_I over cable length."""
    return figs.save("design_tension_schedule", lambda: tension_schedule_plot(schedule).figure,
                     "Cable-tension feedback: stability limits and recommended K_I over cable "
                     "length")


def sweep_study(result: SweepResult, folder: str, figs: FigureFolder, config: Config,
                irregular_p: RunRecord, irregular_tension: RunRecord) -> OperabilityStudy:
    """:func:`~hcctrl.app.report.sweep_section.operability_study` on the report's two
    irregular-sea runs."""
    return operability_study(result, folder, figs.save, config,
                             {"irregular_p": irregular_p, "irregular_tension": irregular_tension})


def linearization_study(config: Config, figs: FigureFolder
                        ) -> tuple[LinearizationCheck, Figure]:
    """The plant linearised at rest against (6.33), and its Bode overlay."""
    check = linearization_check(config)
    return check, figs.save("linearization_bode", lambda: linearization_figure(check),
                            "Servo (6.33) against the nonlinear plant linearised at rest "
                            "(fig. 6.7)")


# --------------------------------------------------------------------------------------------
# The report's tasks and their results
# --------------------------------------------------------------------------------------------


def report_tasks(config: Config, figs: FigureFolder,
                 sweep: tuple[str, SweepResult] | None = None,
                 weather: HindcastAnalysis | None = None) -> list[Task]:
    """Every computation of the report of ``config``, in document order.

    Parameters
    ----------
    config : Config
    figs : FigureFolder
        Where the figures are saved.
    sweep : (str, SweepResult), optional
        A sweep folder and its results: the operability section.
    weather : HindcastAnalysis, optional
        The sweep's weather windows at a hindcast's site: the weather-window section.
    """
    tasks = [
        Task(PLANT, STEP_PLANT, warm_up, cost=COST_PLANT),
        Task(DESIGN, STEP_DESIGN, linear_design, (config,), cost=COST_DESIGN),
        Task(SCHEDULE, STEP_DESIGN, configured_schedule, (config,), cost=COST_SCHEDULE),
        Task(PREDICTIONS, STEP_DESIGN, configured_run_predictions, (config,), (DESIGN,),
             cost=COST_PREDICTIONS),
        Task(SEA, STEP_SEA, sea_study, (config, figs), cost=COST_SEA),
        *[Task(f"figure:{name}", STEP_FIGURES, design_figure, (figs, name), (DESIGN,),
               cost=DESIGN_FIGURE_COSTS[name]) for name in DESIGN_FIGURE_CAPTIONS],
        Task("figure:tension_schedule", STEP_FIGURES, schedule_figure, (figs,), (SCHEDULE,),
             cost=DESIGN_FIGURE_COSTS["tension_schedule"]),
        Task(LINEARIZATION, STEP_LINEARIZATION, linearization_study, (config, figs),
             after=(PLANT,), cost=COST_LINEARIZATION),
    ]
    # the verification runs; which of them a sensing cell can take instead of a run of its own
    runs_of: dict[Config, str] = {}
    for spec in verification_specs(config, (0.0, 0.0)):
        key = f"run:{spec.key}"
        step = f"nonlinear run: {spec.title}"
        if spec.key == "irregular_tension" and takes_recommended_gains(config):
            tasks.append(Task(key, step, recommended_tension_run, (config, figs), (DESIGN,),
                              after=(PLANT,)))
            continue
        tasks.append(Task(key, step, run_spec, (spec, config, figs), after=(PLANT,)))
        runs_of.setdefault(config.replace(**spec.overrides), key)
    if _is_baseline(config):
        tasks += [Task(f"run:{spec.key}", STEP_THESIS, run_spec, (spec, config), after=(PLANT,),
                       cost=COST_BARE_RUN) for spec in thesis_specs()]
        tasks += [Task(f"run:thesis_irregular_tension_{int(length)}m", STEP_THESIS,
                       scheduled_tension_run, (config, length), (SCHEDULE,), after=(PLANT,),
                       cost=COST_BARE_RUN) for length in THESIS_SCHEDULED_LENGTHS_M]
        tasks.append(Task(EXACT_SCHEDULE, STEP_THESIS, thesis_exact_schedule, (config,),
                          cost=COST_SCHEDULE * len(THESIS_TENSION_LENGTHS_M)
                          / len(SCHEDULE_LENGTHS_M)))
        tasks += [Task(f"run:thesis_exact_tension_{int(length)}m", STEP_THESIS,
                       exact_tension_run, (config, length), (EXACT_SCHEDULE,), after=(PLANT,),
                       cost=COST_BARE_RUN) for length in THESIS_TENSION_LENGTHS_M]
    lowering = [f"lowering:{mode}" for mode in LOWERING_MODES]
    tasks += [Task(key, STEP_LOWERING, lowering_run, (config, mode), (SCHEDULE,), after=(PLANT,),
                   cost=COST_LOWERING) for key, mode in zip(lowering, LOWERING_MODES)]
    tasks += [Task(f"figure:{name}", STEP_LOWERING, lowering_figure, (figs, name),
                   tuple(lowering), cost=COST_FIGURE) for name in LOWERING_FIGURES]
    tasks.append(Task(DRIFT, STEP_DRIFT, drift_study, (config, figs), after=(PLANT,),
                      cost=COST_DRIFT))
    tasks.append(Task(ROBUST, STEP_ROBUST, robust_design, (config,), cost=COST_ROBUST))
    tasks += [Task(f"robust_run:{name}", STEP_ROBUST, worst_case_run, (config, name), (ROBUST,),
                   after=(PLANT,), cost=COST_BARE_RUN) for name in ROBUST_DESIGNS]
    tasks.append(Task("figure:robust_margins", STEP_ROBUST, robust_figure, (figs,), (ROBUST,),
                      cost=COST_FIGURE))
    for i, cell in enumerate(sensing_cells(config)):
        same = runs_of.get(cell.config)
        tasks.append(Task(f"sensing:{i}", STEP_SENSING, sensing_cell, (cell.config,),
                          () if same is None else (same,), after=(PLANT,) if same is None else (),
                          cost=COST_BARE_RUN if same is None else COST_SHARED_RUN))
    tasks.append(Task(SPOOL, STEP_SENSING, spool_loop, (config, figs), cost=COST_SPOOL))
    if sweep is not None:  # with a run of its own (the passive system alone)
        tasks.append(Task(SWEEP, STEP_SWEEP, sweep_study, (sweep[1], sweep[0], figs, config),
                          ("run:irregular_p", "run:irregular_tension"), after=(PLANT,),
                          cost=4 * COST_FIGURE + COST_BARE_RUN))
    if weather is not None:
        tasks.append(Task(WEATHER, STEP_WEATHER, weather_study, (weather, figs.save),
                          cost=COST_FIGURE))
    return tasks


def step_count(tasks: list[Task]) -> int:
    """Number of progress steps of these tasks."""
    return len({t.step for t in tasks})


def _collect(config: Config, out: Mapping[str, Any]) -> ReportResults:
    """The typed results from the tasks' outputs; the verdicts judged."""
    design = out[DESIGN]
    baseline = _is_baseline(config)
    specs = verification_specs(config, design.tension.gains)
    records = {key[len("run:"):]: value for key, value in out.items()  # in plan order
               if key.startswith("run:")}
    sea, sea_figures = out[SEA]
    lin_check, lin_figure = out[LINEARIZATION]
    lowering = LoweringStudy(config=config,
                             runs={mode: out[f"lowering:{mode}"] for mode in LOWERING_MODES},
                             figures=tuple(out[f"figure:{name}"] for name in LOWERING_FIGURES))
    robustness = RobustnessStudy(
        design=out[ROBUST], figure=out["figure:robust_margins"],
        worst_case_runs={name: out[f"robust_run:{name}"] for name in ROBUST_DESIGNS})
    cells = tuple(sensing_cells(config))
    sensing = SensingStudy(config=config, cells=cells, spool=out[SPOOL],
                           attenuations=tuple(out[f"sensing:{i}"] for i in range(len(cells))))
    predictions = out[PREDICTIONS]
    compared = comparisons(predictions, records)
    thesis = thesis_checks(sea, design, records) if baseline else None
    return ReportResults(
        config=config, design=design, schedule=out[SCHEDULE], sea=sea,
        linearization=lin_check, specs=tuple(specs),
        records=records,
        predictions=predictions, comparisons=tuple(compared),
        thesis=None if thesis is None else tuple(thesis),
        verdict=design_verdict(design, records, compared, thesis, lowering.operable),
        sea_figures=sea_figures,
        design_figures={name: out[f"figure:{name}"]
                        for name in (*DESIGN_FIGURE_CAPTIONS, "tension_schedule")},
        linearization_figure=lin_figure, lowering=lowering, drift=out[DRIFT],
        robustness=robustness, sensing=sensing, sweep=out.get(SWEEP), weather=out.get(WEATHER))


def build_report(config: Config, tasks: list[Task], progress: Progress,
                 pool: WorkerPool | None = None) -> ReportResults:
    """Compute every section of the design report.

    Parameters
    ----------
    config : Config
        The configured system and run.
    tasks : list of Task
        :func:`report_tasks` of ``config``.
    progress : Progress
        Step display (:func:`step_count` steps).
    pool : WorkerPool, optional
        Compute on these worker processes; without one, here, one task after the other.

    Returns
    -------
    ReportResults
    """
    return _collect(config, execute(tasks, progress, pool))
