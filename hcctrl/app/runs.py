"""One nonlinear verification run, composed: gains from the linear design, plant, metrics.

The composition layer shared by ``hcctrl simulate`` and ``hcctrl report``, so both print the
same numbers for the same config.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any

import analysis
import sim
from hcctrl.config import Config, load_config
from hcctrl.controller import ControllerGains
from sim.metrics import Metrics, compute_metrics


@dataclass(frozen=True, eq=False)
class VerificationRun:
    """A finished run with its judgement.

    Attributes
    ----------
    gains : ControllerGains
        The controller used (:func:`analysis.resolve_controller`).
    result : sim.SimulationResult
    metrics : sim.metrics.Metrics
    """

    gains: ControllerGains
    result: sim.SimulationResult
    metrics: Metrics

    def payload(self) -> dict[str, Any]:
        """The ``hcctrl simulate --json`` dict (without the written-files entry)."""
        out = self.metrics.to_json_dict()
        out.update(kp=self.gains.kp, tension_integral_gain=self.gains.tension_integral_gain,
                   tension_proportional_gain=self.gains.tension_proportional_gain,
                   velocity_feedforward_gain=self.gains.velocity_feedforward_gain)
        return out


def verification_run(config: Config) -> VerificationRun:
    """Resolve the gains, run the nonlinear plant and judge the run.

    Parameters
    ----------
    config : Config

    Returns
    -------
    VerificationRun
    """
    gains = analysis.resolve_controller(config)
    result = sim.run_simulation(config, gains)
    return VerificationRun(gains=gains, result=result, metrics=compute_metrics(result))


def set_arguments(overrides: dict[str, Any]) -> list[str]:
    """``--set`` strings that reproduce dotted config ``overrides`` on the command line.

    Parameters
    ----------
    overrides : dict
        ``{"section.key": value}`` with scalar values.

    Returns
    -------
    list of str
        ``section.key=value`` with the value as JSON, which is also valid TOML for scalars.
    """
    return [f"{k}={json.dumps(v)}" for k, v in overrides.items()]


def warm_up() -> None:
    """Compile (or load from numba's cache) the plant in this process with one short run.

    The embedded baseline is used, whatever the config at hand: the compiled code depends only
    on the argument types, which every config shares, and the baseline is always valid.
    """
    verification_run(load_config().replace(**{"sim.duration_s": 2.0, "sim.transient_s": 1.0,
                                              "sim.ramp_s": 0.5}))
