"""Everything one design report computed, as typed results: what the document and
``summary.json`` are written from."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

from analysis.design import DesignReport
from analysis.tension_feedback import TensionSchedule
from hcctrl.app.linearization_check import LinearizationCheck
from hcctrl.app.report.document import Figure
from hcctrl.app.report.drift import DriftStudy
from hcctrl.app.report.lowering import LoweringStudy
from hcctrl.app.report.plan import RunRecord, RunSpec
from hcctrl.app.report.predictions import RunPrediction
from hcctrl.app.report.robustness import RobustnessStudy
from hcctrl.app.report.sensing import SensingStudy
from hcctrl.app.report.sweep_section import OperabilityStudy
from hcctrl.app.report.verdicts import Comparison, DesignVerdict, ThesisCheck
from hcctrl.app.report.weather_section import WeatherStudy
from hcctrl.config import Config
from hcctrl.sea_report import SeaReport


@dataclass(frozen=True, eq=False)
class ReportResults:
    """The computed content of one report.

    Attributes
    ----------
    config : Config
        The configured system and run.
    design : DesignReport
        Its linear design.
    schedule : TensionSchedule
        Tension-feedback gains over cable length.
    sea : SeaReport
        Sea-state statistics and crane-tip heave (``hcctrl sea``).
    linearization : LinearizationCheck
        The nonlinear plant linearised at rest against (6.33).
    specs : tuple of RunSpec
        The verification runs, in report order.
    records : mapping
        Every finished run by key (the verification runs and, for the baseline, the thesis
        runs).
    predictions : mapping
        Linear prediction of each configured run (the predictions compared).
    comparisons : tuple of Comparison
    thesis : tuple of ThesisCheck, optional
        The thesis statements (embedded baseline only).
    verdict : DesignVerdict
    sea_figures, design_figures, linearization_figure
        The figures of the sea, design and servo sections.
    lowering : LoweringStudy
        The lowering section (:mod:`~hcctrl.app.report.lowering`).
    drift : DriftStudy
        The tension drift section (:mod:`~hcctrl.app.report.drift`).
    robustness : RobustnessStudy
        The robustness section (:mod:`~hcctrl.app.report.robustness`).
    sensing : SensingStudy
        The sensing and valve section (:mod:`~hcctrl.app.report.sensing`).
    sweep : OperabilityStudy, optional
        With ``--sweep``: the operability section (:mod:`~hcctrl.app.report.sweep_section`).
    weather : WeatherStudy, optional
        With ``--hindcast``: the weather-window section
        (:mod:`~hcctrl.app.report.weather_section`).
    """

    config: Config
    design: DesignReport
    schedule: TensionSchedule
    sea: SeaReport
    linearization: LinearizationCheck
    specs: tuple[RunSpec, ...]
    records: Mapping[str, RunRecord]
    predictions: Mapping[str, RunPrediction]
    comparisons: tuple[Comparison, ...]
    thesis: tuple[ThesisCheck, ...] | None
    verdict: DesignVerdict
    sea_figures: tuple[Figure, ...]
    design_figures: Mapping[str, Figure]
    linearization_figure: Figure
    lowering: LoweringStudy
    drift: DriftStudy
    robustness: RobustnessStudy
    sensing: SensingStudy
    sweep: OperabilityStudy | None = None
    weather: WeatherStudy | None = None
