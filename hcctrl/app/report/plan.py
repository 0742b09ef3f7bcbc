"""The report's run plan: which nonlinear runs verify the design, and running them.

Every run is the configured system with a few keys overridden; the overrides double as the
``hcctrl simulate --set`` arguments that reproduce the run.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import partial
from typing import Any, Callable

from matplotlib.figure import Figure as MplFigure

from analysis.controller_resolution import resolved_position_gain
from analysis.design import DesignReport
from analysis.servo import linearize_servo
from analysis.tension_feedback import TensionSchedule, tension_gain_schedule
from hcctrl.app.report.document import Figure
from hcctrl.app.report.figures import FigureFolder, new_figure
from hcctrl.app.runs import VerificationRun, set_arguments, verification_run
from hcctrl.config import Config
from hcctrl.controller import THESIS_STATIC_FORCE
from sim.plots import RUN_FIGURES, heave_plot
from sim.result import SimulationResult

FAULT_TIME_FRACTION = 0.5  # loss of supply at this fraction of the run when none is configured
FAULT_SETTLE_S = 30.0  # the fault runs' analysis window starts this long after the loss
EXCERPT_S = 60.0  # length of the heave excerpt shown beside each whole-run plot [s]
RUN_FIGURE_SIZE_IN = (8.0, 4.5)  # a run's figures, the size hcctrl simulate --out draws [in]
CONFIGURED_RUNS = ("regular", "irregular_p", "irregular_tension")
"""The runs of the intact system (no fault), whose linear predictions are compared."""
THESIS_SCHEDULED_LENGTHS_M = (100.0, 10.0)
"""Cable lengths of the thesis runs on the schedule's recommended tension gains [m]."""
THESIS_TENSION_LENGTHS_M = (500.0, 100.0, 10.0)
"""Cable lengths of the thesis runs on the exact static force of the thesis [m]."""


def judged_runs(config: Config) -> tuple[str, str]:
    """The runs with the configured controller, which the design verdict judges: regular
    waves, and the irregular sea with tension feedback when the config has it (K_I > 0), else
    with P control only. The third intact run is a comparison (P only, or the recommended
    tension feedback)."""
    tension = config.controller.tension_integral_gain > 0
    return ("regular", "irregular_tension" if tension else "irregular_p")


@dataclass(frozen=True)
class RunSpec:
    """A verification run: the configured system with a few keys overridden."""

    key: str
    title: str
    overrides: dict[str, Any]

    def set_args(self) -> list[str]:
        """``--set`` strings reproducing the overrides on the command line."""
        return set_arguments(self.overrides)


@dataclass(frozen=True, eq=False)
class RunRecord:
    """A finished run of the plan with its resolved config and figures."""

    spec: RunSpec
    config: Config
    run: VerificationRun
    figures: tuple[Figure, ...]


def takes_recommended_gains(config: Config) -> bool:
    """The ``irregular_tension`` run takes the linear design's recommended tension gains: the
    config has no K_I of its own."""
    return config.controller.tension_integral_gain <= 0


def verification_specs(config: Config, recommended: tuple[float, float]) -> list[RunSpec]:
    """The runs of the report's verification section for the configured system.

    * ``regular``: regular waves, prescribed heave (the thesis's regular-wave study).
    * ``irregular_p``: the configured irregular sea, P control only.
    * ``irregular_tension``: the same with cable-tension feedback (the configured K_I and K_P,
      or the linear design's recommended ``(K_I, K_P)`` when the config has no K_I).
    * ``fault``: loss of supply pressure in regular waves (the configured time, else half-way),
      judged over a window that starts :data:`FAULT_SETTLE_S` after the loss.
    * ``fault_active_only`` / ``fault_active_only_balance_valve``: the same with the active
      cylinder carrying the load, without and with a balance valve (fig. 6.26).
    """
    c = config.controller
    irregular = {"sea.kind": "irregular"}
    if config.vessel.motion == "prescribed":
        irregular["vessel.motion"] = "rao"
    regular = {"sea.kind": "regular", "vessel.motion": "prescribed"}
    k_i, k_pt = (recommended if takes_recommended_gains(config)
                 else (c.tension_integral_gain, c.tension_proportional_gain))
    loss = config.supply.loss_time_s
    if loss is None:
        loss = round(FAULT_TIME_FRACTION * config.sim.duration_s, 3)
    # The fault runs are judged on the faulted state: their analysis window starts
    # FAULT_SETTLE_S after the loss (or as configured, if later).
    window_start = max(config.sim.transient_s,
                       min(loss + FAULT_SETTLE_S, 0.5 * (loss + config.sim.duration_s)))
    fault = {**regular, "supply.loss_time_s": loss, "sim.transient_s": round(window_start, 3)}
    return [
        RunSpec("regular", "Regular waves, P control", regular),
        RunSpec("irregular_p", "Irregular sea, P control only",
                {**irregular, "controller.tension_integral_gain": 0.0,
                 "controller.tension_proportional_gain": 0.0}),
        RunSpec("irregular_tension", "Irregular sea, with cable-tension feedback",
                {**irregular, "controller.tension_integral_gain": k_i,
                 "controller.tension_proportional_gain": k_pt}),
        RunSpec("fault", f"Loss of supply pressure at {loss:g} s (configured system)", fault),
        RunSpec("fault_active_only", "Loss of supply, active cylinder alone, no balance valve",
                {**fault, "passive.enabled": False, "balance_valve.enabled": False}),
        RunSpec("fault_active_only_balance_valve",
                "Loss of supply, active cylinder alone, with balance valve",
                {**fault, "passive.enabled": False, "balance_valve.enabled": True}),
    ]


def thesis_specs() -> list[RunSpec]:
    """The thesis-statement runs (baseline only) that take the configured gains: regular waves
    at 2000 and 3000 m, the irregular sea on 100 m with P control only."""
    regular = {"sea.kind": "regular", "vessel.motion": "prescribed"}
    specs = [RunSpec(f"thesis_regular_{int(length)}m", f"Regular waves, P control, {length:g} m",
                     {**regular, "cable.length_m": length}) for length in (2000.0, 3000.0)]
    specs.append(RunSpec("thesis_irregular_p_100m", "Irregular sea, P control only, 100 m",
                         {"sea.kind": "irregular", "cable.length_m": 100.0,
                          "controller.tension_integral_gain": 0.0}))
    return specs


def thesis_tension_spec(schedule: TensionSchedule, length_m: float) -> RunSpec:
    """The thesis run with tension feedback at ``length_m`` on the schedule's recommended gains
    (``thesis_irregular_tension_*``)."""
    k_i, k_pt = schedule.recommended_gains(length_m)
    return RunSpec(f"thesis_irregular_tension_{int(length_m)}m",
                   f"Irregular sea, tension feedback, {length_m:g} m",
                   {"sea.kind": "irregular", "cable.length_m": length_m,
                    "controller.tension_integral_gain": k_i,
                    "controller.tension_proportional_gain": k_pt})


def thesis_exact_schedule(config: Config) -> TensionSchedule:
    """The tension schedule at :data:`THESIS_TENSION_LENGTHS_M` on the thesis's own assumption
    of an exact static force (:data:`~hcctrl.controller.THESIS_STATIC_FORCE`)."""
    exact = config.replace(**THESIS_STATIC_FORCE)
    return tension_gain_schedule(exact, linearize_servo(exact), resolved_position_gain(exact),
                                 THESIS_TENSION_LENGTHS_M)


def thesis_exact_tension_spec(exact_schedule: TensionSchedule, length_m: float) -> RunSpec:
    """The thesis run with tension feedback at ``length_m`` on the exact static force, with the
    gains the design recommends under it (``thesis_exact_tension_*``; ``exact_schedule``:
    :func:`thesis_exact_schedule`)."""
    k_i, k_pt = exact_schedule.recommended_gains(length_m)
    return RunSpec(f"thesis_exact_tension_{int(length_m)}m",
                   f"Irregular sea, tension feedback, exact F_c0 (thesis), {length_m:g} m",
                   {**THESIS_STATIC_FORCE, "sea.kind": "irregular", "cable.length_m": length_m,
                    "controller.tension_integral_gain": k_i,
                    "controller.tension_proportional_gain": k_pt})


def _heave_excerpt(result: SimulationResult) -> MplFigure:
    fig, ax = new_figure(height=3.6)
    heave_plot(result, ax=ax)
    end = float(result.time_s[-1])
    ax.set_xlim(max(end - EXCERPT_S, 0.0), end)
    return fig


def _run_figure(plot: Callable[[SimulationResult, Any], Any], result: SimulationResult
                ) -> MplFigure:
    fig, ax = new_figure(*RUN_FIGURE_SIZE_IN)
    plot(result, ax)
    return fig


def run_spec(spec: RunSpec, base: Config, figs: FigureFolder | None = None) -> RunRecord:
    """Run one planned run; with its figures (:data:`sim.plots.RUN_FIGURES`, as ``hcctrl
    simulate --out`` draws them, and a heave excerpt) saved in ``figs`` if given."""
    cfg = base.replace(**spec.overrides)
    run = verification_run(cfg)
    figures: list[Figure] = []
    for name, plot in RUN_FIGURES.items() if figs is not None else ():
        if name == "passive_pv" and not cfg.passive.enabled:
            continue  # no p-V path without the passive cylinder
        figures.append(figs.save(f"{spec.key}_{name}", partial(_run_figure, plot, run.result),
                                 f"{spec.title}: {name.replace('_', ' ')}"))
        if name == "heave":  # a whole run is too dense to read the waves: add the last ones
            figures.append(figs.save(f"{spec.key}_heave_excerpt",
                                     partial(_heave_excerpt, run.result),
                                     f"{spec.title}: heave, last {EXCERPT_S:g} s"))
    return RunRecord(spec, cfg, run, tuple(figures))


# --------------------------------------------------------------------------------------------
# The runs whose plan needs a result first (task functions of the report)
# --------------------------------------------------------------------------------------------


def recommended_tension_run(config: Config, figs: FigureFolder, design: DesignReport
                            ) -> RunRecord:
    """The ``irregular_tension`` verification run on the design's recommended gains."""
    spec = next(s for s in verification_specs(config, design.tension.gains)
                if s.key == "irregular_tension")
    return run_spec(spec, config, figs)


def scheduled_tension_run(config: Config, length_m: float, schedule: TensionSchedule
                          ) -> RunRecord:
    """The ``thesis_irregular_tension_*`` run at ``length_m``."""
    return run_spec(thesis_tension_spec(schedule, length_m), config)


def exact_tension_run(config: Config, length_m: float, exact_schedule: TensionSchedule
                      ) -> RunRecord:
    """The ``thesis_exact_tension_*`` run at ``length_m``."""
    return run_spec(thesis_exact_tension_spec(exact_schedule, length_m), config)
