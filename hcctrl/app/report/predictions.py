"""The linear design's predictions of the report's verification runs (prediction vs
verification).

Each run of the intact system (:data:`~hcctrl.app.report.plan.CONFIGURED_RUNS`) is the
configured system with a few keys overridden; its prediction is what :func:`analysis.design`
predicts for that config: the attenuations, the cable-load mode and what the stroke
predictions need. A run whose config is the configured one takes the report's design as it is.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

import numpy as np

from analysis import resolve_controller
from analysis.design import DesignReport, predicted_attenuations
from analysis.lift import cable_load_mode, lift_system
from analysis.sea_inputs import tip_heave_spectrum
from analysis.servo import ServoLinearization, linearize_servo
from analysis.transmissibility import AttenuationPrediction
from hcctrl.app.report.plan import CONFIGURED_RUNS, verification_specs
from hcctrl.config import Config
from hcctrl.controller import ControllerGains


@dataclass(frozen=True, eq=False)
class RunPrediction:
    """The linear prediction of one run (the fields of :class:`analysis.design.DesignReport`
    that prediction vs verification compares).

    Attributes
    ----------
    config : Config
        The run's config.
    servo : ServoLinearization
    gains : ControllerGains
    regular : AttenuationPrediction
        Amplitude form at ``sea.period_s``.
    irregular : AttenuationPrediction
        Std form for the crane-tip spectrum.
    cable_mode_pole : complex
        Closed-loop pole of the cable-load mode [rad/s].
    tip_omega_rad_s, tip_density : ndarray
        The crane-tip spectrum.
    """

    config: Config
    servo: ServoLinearization
    gains: ControllerGains
    regular: AttenuationPrediction
    irregular: AttenuationPrediction
    cable_mode_pole: complex
    tip_omega_rad_s: np.ndarray
    tip_density: np.ndarray

    @classmethod
    def of_design(cls, design: DesignReport) -> RunPrediction:
        """The prediction a finished design holds for its own config."""
        return cls(config=design.config, servo=design.servo, gains=design.gains,
                   regular=design.regular, irregular=design.irregular,
                   cable_mode_pole=design.cable_mode_pole,
                   tip_omega_rad_s=design.tip_omega_rad_s, tip_density=design.tip_density)


def predict_run(config: Config) -> RunPrediction:
    """The linear prediction of a run of ``config`` (as :func:`analysis.design` makes it)."""
    lin, gains = linearize_servo(config), resolve_controller(config)
    w_tip, s_tip = tip_heave_spectrum(config)
    regular, irregular = predicted_attenuations(config, lin, gains, (w_tip, s_tip))
    return RunPrediction(config=config, servo=lin, gains=gains, regular=regular,
                         irregular=irregular,
                         cable_mode_pole=cable_load_mode(lift_system(config, lin, gains)),
                         tip_omega_rad_s=w_tip, tip_density=s_tip)


def configured_run_predictions(config: Config, design: DesignReport
                               ) -> Mapping[str, RunPrediction]:
    """The predictions of the :data:`~hcctrl.app.report.plan.CONFIGURED_RUNS`, by key.

    Parameters
    ----------
    config : Config
        The report's config.
    design : DesignReport
        Its linear design (the recommended tension gains, and the prediction of a run whose
        config is the configured one).
    """
    specs = {s.key: s for s in verification_specs(config, design.tension.gains)}
    out = {}
    for key in CONFIGURED_RUNS:
        run_config = config.replace(**specs[key].overrides)
        out[key] = (RunPrediction.of_design(design) if run_config == design.config
                    else predict_run(run_config))
    return out
