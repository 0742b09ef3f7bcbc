"""One place that turns the config's controller into numbers, for every command (issue 14).

:func:`resolve_controller` resolves K_p (``"6dB"``: (6.37), or computed numerically with the
spool dynamics), K_v (velocity feedforward, A_p/K_q), the tension gains (configured, or the
design's recommended ones), the drift remedy's T_f and T_a (configured overrides, else the
tension design's recommended ones) and the static-force estimate. ``hcctrl simulate``,
``lower``, ``sweep``, ``report`` (its runs, the drift and robustness sections) and ``design
--robust`` all take their controller from here, so the tension design always sees the K_p the
runs use.
"""

from __future__ import annotations

import functools

from analysis.loop import proportional_gain_6db
from analysis.servo import linearize_servo
from analysis.tension_feedback import TensionGainPoint, tension_design_at, tension_gain_schedule
from hcctrl.config import Config
from hcctrl.controller import (
    ControllerGains,
    position_gain,
    resolve_gains,
    velocity_feedforward_gain,
)


def resolved_position_gain(config: Config) -> float:
    """K_p [m/m]: the configured number, or ``"6dB"`` resolved by :func:`proportional_gain_6db`."""
    return position_gain(config, proportional_gain_6db(config))


def recommended_tension_design(config: Config, length_m: float | None = None, *,
                               k_p: float | None = None,
                               fixed: dict[str, float] | None = None) -> TensionGainPoint:
    """The tension design at ``length_m`` (default ``cable.length_m``) with the resolved K_p
    and K_v (``k_p`` overrides K_p: the robust design's).

    The last few designs are kept (the design is a pure function of its arguments, and one
    command asks for the same one more than once: ``design --robust`` for the nominal
    design and the robust design's nominal point)."""
    k_p = resolved_position_gain(config) if k_p is None else k_p
    length_m = config.cable.length_m if length_m is None else length_m
    return _tension_design(config, float(length_m), float(k_p),
                           tuple(sorted((fixed or {}).items())))


@functools.lru_cache(maxsize=16)
def _tension_design(config: Config, length_m: float, k_p: float,
                    fixed: tuple[tuple[str, float], ...]) -> TensionGainPoint:
    lin = linearize_servo(config)
    k_v = velocity_feedforward_gain(config, lin.velocity_gain_1_s)
    return tension_design_at(config, lin, k_p, length_m=length_m, velocity_feedforward_gain=k_v,
                             fixed=dict(fixed) or None)


def lowering_tension_design(config: Config, length_m: float) -> TensionGainPoint:
    """The tension design a lowering of ``[lowering]`` runs at ``length_m``
    (:func:`analysis.tension_feedback.tension_gain_schedule` at that one length, with the
    resolved K_p and K_v)."""
    lin = linearize_servo(config)
    k_v = velocity_feedforward_gain(config, lin.velocity_gain_1_s)
    schedule = tension_gain_schedule(config, lin, resolved_position_gain(config), (length_m,),
                                     velocity_feedforward_gain=k_v)
    return schedule.point(length_m)


def resolve_controller(config: Config, *, tension: str = "configured",
                       length_m: float | None = None,
                       k_p: float | None = None) -> ControllerGains:
    """The controller of a run as numbers.

    Parameters
    ----------
    config : Config
    tension : str
        ``"configured"``: ``controller.tension_integral_gain`` / ``_proportional_gain``;
        ``"recommended"``: the tension design's at ``length_m``; ``"off"``: none.
    length_m : float, optional
        Length of the recommended design [m]; default ``cable.length_m``.
    k_p : float, optional
        Use this K_p [m/m] instead of the resolved one (the robust design's).

    Returns
    -------
    ControllerGains
        With the remedy's T_f, T_a: the configured ones, else (with tension feedback) the
        recommended ones (for configured gains: designed for those gains).
    """
    lin = linearize_servo(config)
    k_p = resolved_position_gain(config) if k_p is None else k_p
    c = config.controller
    gains = None
    remedy = None
    if tension == "recommended":
        point = recommended_tension_design(config, length_m, k_p=k_p)
        gains, remedy = point.gains, point.remedy_s
    elif tension == "off":
        gains = (0.0, 0.0)
    elif tension != "configured":
        raise ValueError(f"tension must be configured, recommended or off, not {tension!r}")
    k_i, k_pt = (c.tension_integral_gain, c.tension_proportional_gain) if gains is None else gains
    needs_remedy = (k_i > 0.0 or k_pt > 0.0) and (c.force_reference_time_s is None
                                                   or c.integral_leak_time_s is None)
    if needs_remedy and remedy is None:
        point = recommended_tension_design(config, length_m, k_p=k_p,
                                           fixed={"k_i": k_i, "k_pt": k_pt})
        alt = point.without_binding
        # the configured gains admit no remedy: the best one without the binding constraint
        remedy = (point.remedy_s if point.status == "ok" or alt is None
                  else (alt.force_reference_time_s, alt.integral_leak_time_s))
    return resolve_gains(config, k_p, lin.velocity_gain_1_s, tension_gains=(k_i, k_pt),
                         remedy_s=remedy)
