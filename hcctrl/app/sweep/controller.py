"""The controller of a sweep's cells (``--gains``): the configured one, or the one the design
recommends at each cell's cable length.

``recommended`` runs the cable-tension feedback of the tension schedule at the cell's length --
the gains :mod:`hcctrl.app.lowering` gives its plant at that length (the knots of its
``scheduled`` table are those designs) -- with the configured position gain and drift remedy.
The gains are designed once per length, before any cell runs, for the configured sea state
(the controller is set for the lift, not re-tuned for each sea state), stored in the sweep's
manifest and written into each cell's ``set`` list, so that ``hcctrl simulate`` with that list
runs the same controller. ``configured`` runs the config's controller unchanged.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from analysis.tension_feedback import recommended_tension_gains
from hcctrl.config import Config
from hcctrl.errors import ConfigError


@dataclass(frozen=True)
class TensionGains:
    """The tension-feedback gains a sweep runs at one cable length.

    Attributes
    ----------
    length_m : float
        Cable length [m].
    integral_gain : float
        K_I [m/(N s)].
    proportional_gain : float
        K_P [m/N].
    """

    length_m: float
    integral_gain: float
    proportional_gain: float

    def overrides(self) -> dict[str, Any]:
        """The config overrides that select these gains (also the cell's ``set`` entries)."""
        return {"controller.tension_integral_gain": self.integral_gain,
                "controller.tension_proportional_gain": self.proportional_gain}

    def to_json_dict(self) -> dict[str, float]:
        return {"length_m": self.length_m, "tension_integral_gain": self.integral_gain,
                "tension_proportional_gain": self.proportional_gain}


def design_tension_gains(config: Config, length_m: float) -> TensionGains:
    """The tension gains the design recommends for ``config`` at ``length_m``.

    The one place a sweep asks the tension design for its controller.

    Raises
    ------
    ConfigError
        The design finds no admissible gains at that length.
    """
    k_i, k_p = recommended_tension_gains(config, length_m)
    if not math.isfinite(k_i):
        raise ConfigError("--gains", "recommended", f"a length where the tension design finds "
                          f"admissible gains (none at {length_m:g} m; --gains configured runs "
                          "the configured controller)")
    return TensionGains(length_m=float(length_m), integral_gain=float(k_i),
                        proportional_gain=float(k_p))
