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
"""

from __future__ import annotations

import json
import math
from typing import Any, Callable

from matplotlib.figure import Figure as MplFigure

from analysis.controller_resolution import resolve_controller
from analysis.design import predicted_attenuations
from analysis.loop import (
    proportional_gain_for_margin,
    proportional_gain_for_margin_numeric,
    proportional_loop,
)
from analysis.plots import plot_loop_bode
from analysis.sea_inputs import tip_heave_spectrum
from analysis.sensing import noise_amplification
from analysis.servo import linearize_servo, spool_tf
from hcctrl.app.report.document import Figure, Paragraph, Section, Table
from hcctrl.app.runs import verification_run
from hcctrl.config import Config

EXAMPLE_DELAY_S = 0.1  # MRU heave delay shown when sensor.delay_s = 0 [s]
EXAMPLE_SPOOL_HZ = 5.0  # spool bandwidth shown when valve.spool_frequency_hz is absent [Hz]
TOLERANCE = 0.03  # predicted vs verified attenuation that still "agrees" [fraction]
SaveFigure = Callable[[str, Callable[[], MplFigure], str], Figure]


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


def _pct(value: float) -> str:
    return f"{100.0 * value:.2f} %" if math.isfinite(value) else "–"


def _attenuations(config: Config) -> tuple[float, float]:
    """Predicted (the design's prediction for the config's sea kind) and verified attenuation."""
    regular, irregular = predicted_attenuations(config, linearize_servo(config),
                                                resolve_controller(config),
                                                tip_heave_spectrum(config))
    predicted = regular if config.sea.kind == "regular" else irregular
    return predicted.attenuation, verification_run(config).metrics.attenuation


def sensing_section(config: Config, save_figure: SaveFigure) -> tuple[Section, dict[str, Any]]:
    """The section and its ``summary.json`` payload (key ``sensing_and_valve``).

    Parameters
    ----------
    config : Config
        The configured system.
    save_figure : callable
        ``save_figure(name, draw, caption) -> Figure`` (the report's figure saver).
    """
    delay = config.sensor.delay_s if config.sensor.delay_s > 0.0 else EXAMPLE_DELAY_S
    seas = {"regular": {"sea.kind": "regular", "vessel.motion": "prescribed"},
            "irregular": {"sea.kind": "irregular"}}
    if config.vessel.motion == "prescribed":  # a prescribed motion has no irregular sea
        seas.pop("irregular")
    cases = []
    for label, overrides in _cases(delay):
        row: dict[str, Any] = {"case": label, "overrides": overrides,
                               "set": [f"{k}={json.dumps(v)}" for k, v in overrides.items()]}
        for sea, sea_overrides in seas.items():
            pred, verified = _attenuations(config.replace(**overrides, **sea_overrides))
            row[f"predicted_attenuation_{sea}"] = pred
            row[f"verified_attenuation_{sea}"] = verified
        cases.append(row)

    header = ["case"]
    for sea in seas:
        header += [f"{sea}: predicted", f"{sea}: verified", "verdict"]
    table_rows = []
    for row in cases:
        cells = [row["case"]]
        for sea in seas:
            p, m = row[f"predicted_attenuation_{sea}"], row[f"verified_attenuation_{sea}"]
            cells += [_pct(p), _pct(m), "agrees" if abs(p - m) <= TOLERANCE else "differs"]
        table_rows.append(cells)

    f_s = config.valve.spool_frequency_hz or EXAMPLE_SPOOL_HZ
    with_spool = config.replace(**{"valve.spool_frequency_hz": f_s})
    lin, spool = linearize_servo(config), spool_tf(with_spool)
    k_637 = proportional_gain_for_margin(lin)
    k_spool = proportional_gain_for_margin_numeric(lin, spool)
    loops = {"instantaneous spool, $K_p$ (6.37)": proportional_loop(lin, k_637),
             f"spool {f_s:g} Hz, same $K_p$": proportional_loop(lin, k_637, spool),
             f"spool {f_s:g} Hz, $K_p$ for 6 dB": proportional_loop(lin, k_spool, spool)}
    bode = save_figure("sensing_spool_bode", lambda: plot_loop_bode(loops, lin.omega_h_rad_s),
                       f"P loop with a {f_s:g} Hz spool (ζ = "
                       f"{config.valve.spool_damping_ratio:g}) beside the instantaneous spool "
                       "of (6.33), margins marked")
    amplification = noise_amplification(
        config.replace(**{"sensor.delay_s": delay, "controller.delay_compensation": True}))
    section = Section("Sensing and valve", [
        Paragraph(
            "The controller acts on the crane-tip heave as a motion reference unit measures it: "
            "delayed by τ, through the MRU heave filter, with measurement noise "
            f"(configured: τ = {config.sensor.delay_s:g} s, noise std "
            f"{config.sensor.noise_std_m:g} m, heave filter "
            + ("none" if config.sensor.highpass_period_s is None
               else f"T_c = {config.sensor.highpass_period_s:g} s")
            + "). Velocity feedforward adds K_v x_d' to the spool command, K_v = A_p/K_q; the "
            "delay compensation predicts the measurement τ ahead, z + τ z', which amplifies the "
            f"measurement noise on the reference by {amplification:.3g} for "
            f"τ = {delay:g} s at the MRU's {config.sensor.sample_time_s:g} s output interval. "
            "Attenuation in the std form, judged on the true load motion; predicted by the "
            f"linear design, verified by nonlinear runs; they agree within "
            f"{100 * TOLERANCE:g} percentage points."),
        Table(header, table_rows, "Attenuation with sensor delay, feedforward and delay "
              "compensation", verdict_column=3),
        Paragraph(
            f"Spool dynamics: with a {f_s:g} Hz spool the 6 dB gain is no longer (6.37) = "
            f"{k_637:.4g} but {k_spool:.4g}, computed from the loop's gain margin "
            "(python-control)."),
        bode])
    payload = {"delay_s": delay, "spool_frequency_hz": f_s,
               "spool_damping_ratio": config.valve.spool_damping_ratio,
               "K_p_6dB": k_637, "K_p_6dB_spool": k_spool,
               "sensor_noise_amplification": amplification, "cases": cases}
    return section, payload
