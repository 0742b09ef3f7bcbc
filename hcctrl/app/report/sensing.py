"""The design report's "Sensing and valve" section: what the motion sensor's delay, the
velocity feedforward, the delay compensation and the spool dynamics do to the configured
system (issue 9).

A table of attenuations (std form) for P, P + feedforward, each with and without the sensor
delay and its compensation, predicted by the linear design (the ``predicted_attenuation_*`` of
:func:`analysis.design`, from :func:`analysis.design.predicted_attenuations`) and verified by
nonlinear runs (:func:`hcctrl.app.runs.verification_run`), in regular waves and in the
configured irregular sea; and the Bode diagram of the P loop with the spool dynamics beside the
instantaneous spool of (6.33). The other sensor settings (noise, heave filter) and the spool
stay as configured. Where the config has no delay or no spool dynamics, documented example
values are shown.

The report's tasks: one :func:`sensing_cell` per case and sea (:func:`sensing_cells` plans
them; a cell whose config is that of a verification run takes that run instead of repeating
it) and :func:`spool_loop`; :func:`sensing_section` writes the section from the
:class:`SensingStudy`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from analysis.controller_resolution import resolve_controller
from analysis.design import predicted_attenuations
from analysis.loop import (
    proportional_gain_for_margin,
    proportional_gain_for_margin_numeric,
    proportional_loop,
)
from analysis.plots import loop_bode_plot
from analysis.sea_inputs import tip_heave_spectrum
from analysis.sensing import noise_amplification
from analysis.servo import linearize_servo, spool_tf
from hcctrl.app.report.document import Figure, Paragraph, Section, Table
from hcctrl.app.report.figures import FigureFolder
from hcctrl.app.report.plan import RunRecord
from hcctrl.app.runs import set_arguments, verification_run
from hcctrl.config import Config

EXAMPLE_DELAY_S = 0.1  # MRU heave delay shown when sensor.delay_s = 0 [s]
EXAMPLE_SPOOL_HZ = 5.0  # spool bandwidth shown when valve.spool_frequency_hz is absent [Hz]
TOLERANCE = 0.03  # predicted vs verified attenuation that still "agrees" [fraction]


def shown_delay(config: Config) -> float:
    """The sensor delay the section shows: the configured one, else the example [s]."""
    return config.sensor.delay_s if config.sensor.delay_s > 0.0 else EXAMPLE_DELAY_S


def _seas(config: Config) -> dict[str, dict[str, Any]]:
    """Sea name -> its overrides (a prescribed motion has no irregular sea)."""
    seas: dict[str, dict[str, Any]] = {
        "regular": {"sea.kind": "regular", "vessel.motion": "prescribed"},
        "irregular": {"sea.kind": "irregular"}}
    if config.vessel.motion == "prescribed":
        seas.pop("irregular")
    return seas


def _cases(delay_s: float) -> list[tuple[str, dict[str, Any]]]:
    """(label, overrides) of the table rows."""
    rows = []
    for ff, ff_label in ((False, "P"), (True, "P + feedforward")):
        for tau, comp, sense_label in ((0.0, False, "no delay"),
                                       (delay_s, False, f"delay {delay_s:g} s"),
                                       (delay_s, True, f"delay {delay_s:g} s, compensated")):
            rows.append((f"{ff_label}, {sense_label}",
                         {"controller.velocity_feedforward": ff, "sensor.delay_s": tau,
                          "controller.delay_compensation": comp}))
    return rows


@dataclass(frozen=True)
class SensingCell:
    """One cell of the table: a case in one sea.

    Attributes
    ----------
    case : str
        The row's label.
    overrides : dict
        The case's ``section.key`` overrides (the sea's not included).
    sea : str
        ``"regular"`` or ``"irregular"``.
    config : Config
        The configured system with both.
    """

    case: str
    overrides: dict[str, Any]
    sea: str
    config: Config


def sensing_cells(config: Config) -> list[SensingCell]:
    """The cells of the table, row by row."""
    seas = _seas(config)
    return [SensingCell(label, overrides, sea, config.replace(**overrides, **sea_overrides))
            for label, overrides in _cases(shown_delay(config))
            for sea, sea_overrides in seas.items()]


def sensing_cell(config: Config, record: RunRecord | None = None) -> tuple[float, float]:
    """(predicted, verified) attenuation of a cell's config: the design's prediction for its
    sea kind, and a nonlinear run (``record``'s when given: the same config's run)."""
    regular, irregular = predicted_attenuations(config, linearize_servo(config),
                                                resolve_controller(config),
                                                tip_heave_spectrum(config))
    predicted = regular if config.sea.kind == "regular" else irregular
    run = record.run if record is not None else verification_run(config)
    return predicted.attenuation, run.metrics.attenuation


@dataclass(frozen=True)
class SpoolLoop:
    """The P loop with the spool dynamics, and the noise cost of the delay compensation.

    Attributes
    ----------
    spool_frequency_hz : float
        The spool bandwidth shown (configured, else :data:`EXAMPLE_SPOOL_HZ`) [Hz].
    k_p_6db, k_p_6db_spool : float
        The 6 dB gain of (6.37) and that of the loop with the spool [m/m].
    noise_amplification : float
        Measurement noise on the reference with the delay compensation over without.
    figure : Figure
        Bode diagram of the three loops.
    """

    spool_frequency_hz: float
    k_p_6db: float
    k_p_6db_spool: float
    noise_amplification: float
    figure: Figure


def spool_loop(config: Config, figs: FigureFolder) -> SpoolLoop:
    """:class:`SpoolLoop` of the configured system (the shown delay compensated)."""
    f_s = config.valve.spool_frequency_hz or EXAMPLE_SPOOL_HZ
    with_spool = config.replace(**{"valve.spool_frequency_hz": f_s})
    lin, spool = linearize_servo(config), spool_tf(with_spool)
    k_637 = proportional_gain_for_margin(lin)
    k_spool = proportional_gain_for_margin_numeric(lin, spool)
    loops = {"instantaneous spool, $K_p$ (6.37)": proportional_loop(lin, k_637),
             f"spool {f_s:g} Hz, same $K_p$": proportional_loop(lin, k_637, spool),
             f"spool {f_s:g} Hz, $K_p$ for 6 dB": proportional_loop(lin, k_spool, spool)}
    bode = figs.save("sensing_spool_bode", lambda: loop_bode_plot(loops, lin.omega_h_rad_s)[0, 0].figure,
                     f"P loop with a {f_s:g} Hz spool (ζ = "
                     f"{config.valve.spool_damping_ratio:g}) beside the instantaneous spool "
                     "of (6.33), margins marked")
    amplification = noise_amplification(config.replace(
        **{"sensor.delay_s": shown_delay(config), "controller.delay_compensation": True}))
    return SpoolLoop(spool_frequency_hz=f_s, k_p_6db=k_637, k_p_6db_spool=k_spool,
                     noise_amplification=amplification, figure=bode)


@dataclass(frozen=True, eq=False)
class SensingStudy:
    """The section's results.

    Attributes
    ----------
    config : Config
        The report's config.
    cells : tuple of SensingCell
        In table order.
    attenuations : tuple of (float, float)
        (predicted, verified) attenuation (std form) of each cell.
    spool : SpoolLoop
    """

    config: Config
    cells: tuple[SensingCell, ...]
    attenuations: tuple[tuple[float, float], ...]
    spool: SpoolLoop

    @property
    def seas(self) -> list[str]:
        return list(dict.fromkeys(c.sea for c in self.cells))

    def rows(self) -> list[tuple[str, dict[str, Any], dict[str, tuple[float, float]]]]:
        """(case, overrides, sea -> (predicted, verified)) per table row."""
        rows: dict[str, tuple[str, dict[str, Any], dict[str, tuple[float, float]]]] = {}
        for cell, attenuations in zip(self.cells, self.attenuations):
            rows.setdefault(cell.case, (cell.case, cell.overrides, {}))[2][cell.sea] = attenuations
        return list(rows.values())

    def to_json_dict(self) -> dict[str, Any]:
        """``summary.json`` ``sensing_and_valve`` (README)."""
        cases = []
        for case, overrides, by_sea in self.rows():
            row: dict[str, Any] = {"case": case, "overrides": overrides,
                                   "set": set_arguments(overrides)}
            for sea, (predicted, verified) in by_sea.items():
                row[f"predicted_attenuation_{sea}"] = predicted
                row[f"verified_attenuation_{sea}"] = verified
            cases.append(row)
        s = self.spool
        return {"delay_s": shown_delay(self.config), "spool_frequency_hz": s.spool_frequency_hz,
                "spool_damping_ratio": self.config.valve.spool_damping_ratio,
                "K_p_6dB": s.k_p_6db, "K_p_6dB_spool": s.k_p_6db_spool,
                "sensor_noise_amplification": s.noise_amplification, "cases": cases}


def _pct(value: float) -> str:
    return f"{100.0 * value:.2f} %" if math.isfinite(value) else "–"


def sensing_section(study: SensingStudy) -> Section:
    """The section "Sensing and valve"."""
    config, s = study.config, study.spool
    seas = study.seas
    header = ["case"]
    for sea in seas:
        header += [f"{sea}: predicted", f"{sea}: verified", "verdict"]
    table_rows = []
    for case, _, by_sea in study.rows():
        cells = [case]
        for sea in seas:
            p, m = by_sea[sea]
            cells += [_pct(p), _pct(m), "agrees" if abs(p - m) <= TOLERANCE else "differs"]
        table_rows.append(cells)
    delay = shown_delay(config)
    return Section("Sensing and valve", [
        Paragraph(
            "The controller acts on the crane-tip heave as a motion reference unit measures it: "
            "delayed by τ, through the MRU heave filter, with measurement noise "
            f"(configured: τ = {config.sensor.delay_s:g} s, noise std "
            f"{config.sensor.noise_std_m:g} m, heave filter "
            + ("none" if config.sensor.highpass_period_s is None
               else f"T_c = {config.sensor.highpass_period_s:g} s")
            + "). Velocity feedforward adds K_v x_d' to the spool command, K_v = A_p/K_q; the "
            "delay compensation predicts the measurement τ ahead, z + τ z', which amplifies the "
            f"measurement noise on the reference by {s.noise_amplification:.3g} for "
            f"τ = {delay:g} s at the MRU's {config.sensor.sample_time_s:g} s output interval. "
            "Attenuation in the std form, judged on the true load motion; predicted by the "
            f"linear design, verified by nonlinear runs; they agree within "
            f"{100 * TOLERANCE:g} percentage points."),
        Table(header, table_rows, "Attenuation with sensor delay, feedforward and delay "
              "compensation", verdict_column=3),
        Paragraph(
            f"Spool dynamics: with a {s.spool_frequency_hz:g} Hz spool the 6 dB gain is no "
            f"longer (6.37) = {s.k_p_6db:.4g} but {s.k_p_6db_spool:.4g}, computed from the "
            "loop's gain margin (python-control)."),
        s.figure])
