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

from dataclasses import dataclass
from typing import Any

from hcctrl.config import Config


@dataclass(frozen=True)
class TensionGains:
    """The tension feedback a sweep runs at one cable length.

    Attributes
    ----------
    length_m : float
        Cable length [m].
    integral_gain : float
        K_I [m/(N s)].
    proportional_gain : float
        K_P [m/N].
    force_reference_time_s, integral_leak_time_s : float or None
        The drift remedy's T_f, T_a [s] (None: the configured ones, or none without feedback).
    status : str
        The design's ``tension_design_status`` at this length (``"infeasible"``: no tension
        feedback, the gains are 0).
    """

    length_m: float
    integral_gain: float
    proportional_gain: float
    force_reference_time_s: float | None = None
    integral_leak_time_s: float | None = None
    status: str = "ok"

    def overrides(self) -> dict[str, Any]:
        """The config overrides that select this controller (also the cell's ``set`` entries)."""
        out: dict[str, Any] = {"controller.tension_integral_gain": self.integral_gain,
                               "controller.tension_proportional_gain": self.proportional_gain}
        if self.force_reference_time_s is not None:
            out["controller.force_reference_time_s"] = self.force_reference_time_s
        if self.integral_leak_time_s is not None:
            out["controller.integral_leak_time_s"] = self.integral_leak_time_s
        return out

    def to_json_dict(self) -> dict[str, Any]:
        return {"length_m": self.length_m, "tension_integral_gain": self.integral_gain,
                "tension_proportional_gain": self.proportional_gain,
                "force_reference_time_s": self.force_reference_time_s,
                "integral_leak_time_s": self.integral_leak_time_s,
                "tension_design_status": self.status}

    @staticmethod
    def from_json_dict(row: dict[str, Any]) -> "TensionGains":
        """The inverse of :meth:`to_json_dict` (manifests written before the remedy was
        designed hold the gains only)."""
        return TensionGains(row["length_m"], row["tension_integral_gain"],
                            row["tension_proportional_gain"], row.get("force_reference_time_s"),
                            row.get("integral_leak_time_s"),
                            row.get("tension_design_status", "ok"))


def design_tension_gains(config: Config, length_m: float) -> TensionGains:
    """The tension feedback the design recommends for ``config`` at ``length_m``, as the
    lowering schedules it (:func:`analysis.tension_feedback.tension_gain_schedule`: K_I, K_P
    designed at the length, the remedy of the engagement at ``lowering.start_length_m``).

    The one place a sweep asks the tension design for its controller.
    """
    # the design stack (python-control) only when gains are designed, not when a stored
    # sweep's gains are read back
    from analysis.controller_resolution import lowering_tension_design

    point = lowering_tension_design(config, length_m)
    if point.status != "ok":
        return TensionGains(length_m=float(length_m), integral_gain=0.0, proportional_gain=0.0,
                            status=point.status)
    c = config.controller
    return TensionGains(
        length_m=float(length_m), integral_gain=float(point.integral_gain_recommended),
        proportional_gain=float(point.proportional_gain_recommended),
        force_reference_time_s=(None if c.force_reference_time_s is not None
                                else point.force_reference_time_s),
        integral_leak_time_s=(None if c.integral_leak_time_s is not None
                              else point.integral_leak_time_s))
