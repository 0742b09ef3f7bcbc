"""Margins and damping over the parameter uncertainty, and a robust K_p (issue 10, part 2).

The uncertainty set is a box (``[uncertainty]`` of the config): effective oil bulk modulus beta,
load mass M_lo, moving mass m_t, dead volume per chamber, hydraulic damping ratio zeta_h and
the cable length of the operation. It is checked on **its corners (2^5) times a grid of cable
lengths** (the tension schedule's lengths inside the range plus its ends), every point a
validated config (``section.key`` values, so ``--set`` reproduces it):

* the P loop of (6.33) depends on beta, V_t(dead volume), m_t and zeta_h only, through
  K_v = K_q K_p / A_p and the hydraulic resonance; its gain margin
  GM = 2 zeta_h omega_h / K_v ((6.36)-(6.37)) is monotone in each of them (omega_h^2 =
  4 beta A_p^2 / (V_t m_t)), so the worst margin lies on a corner and the corners find it
  exactly;
* the cable-load mode and the attenuation depend on the load mass and, not monotonically, on
  the cable length (resonance, fig. 6.15 / (6.3)), hence the length grid rather than its two
  ends.

At every point: gain and phase margin and the closed-loop damping of the hydraulic mode
(:func:`analysis.loop.proportional_loop`), the cable-load mode damping and the predicted
irregular attenuation (std form, zero drag: conservative, the drag adds < 1e-4) of the lift
with the tension gains (:mod:`analysis.lift`). Both for the nominal design and the robust one.

Robust K_p: the smallest of the (6.37) gains of all points, i.e. the largest K_p with a 6 dB
gain margin at every point of the set (GM is inversely proportional to K_p); never above the
nominal K_p, because the nominal point is one of the points checked. The robust tension gains
are the tension design (:func:`analysis.tension_feedback.tension_design_at`) redone at the
configured length with the robust K_p. The worst point is the one of least gain margin with
the nominal gains, ties (the margin does not depend on M_lo and L) broken by the least
cable-load mode damping.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from analysis import modal
from analysis.controller_resolution import resolve_controller, resolved_position_gain
from analysis.lift import FAMILY_INPUTS, FAMILY_OUTPUTS, LiftFamily, damping_ratio
from analysis.loop import loop_margins, proportional_gain_for_margin
from analysis.quadrature import simpson_weights
from analysis.sea_inputs import tip_heave_spectrum
from analysis.servo import linearize_servo, spool_tf
from analysis.tension_feedback import SCHEDULE_LENGTHS_M
from hcctrl.config import Config
from hcctrl.controller import ControllerGains

#: config key of each uncertain parameter -> its (min, max) keys in [uncertainty]
UNCERTAIN_KEYS: dict[str, tuple[str, str]] = {
    "supply.oil_bulk_modulus_Pa": ("oil_bulk_modulus_min_Pa", "oil_bulk_modulus_max_Pa"),
    "load.mass_kg": ("load_mass_min_kg", "load_mass_max_kg"),
    "active.moving_mass_kg": ("moving_mass_min_kg", "moving_mass_max_kg"),
    "active.dead_volume_m3": ("dead_volume_min_m3", "dead_volume_max_m3"),
    "active.damping_ratio": ("damping_ratio_min", "damping_ratio_max"),
}
LENGTH_KEY = "cable.length_m"
REQUIRED_GAIN_MARGIN_DB = 20.0 * math.log10(2.0)  # (6.37): 6 dB


@dataclass(frozen=True)
class LoopCheck:
    """One design (gains) at one point of the set.

    Attributes
    ----------
    gain_margin_dB, phase_margin_deg : float
        P-loop margins of (6.33) [dB], [deg].
    hydraulic_damping : float
        Damping ratio of the least-damped complex closed-loop pole of the P loop (the
        hydraulic mode).
    cable_mode_damping : float
        Damping ratio of the cable-load mode of the lift with the tension gains.
    attenuation : float
        Predicted irregular attenuation (std form, zero drag).
    """

    gain_margin_dB: float
    phase_margin_deg: float
    hydraulic_damping: float
    cable_mode_damping: float
    attenuation: float


@dataclass(frozen=True)
class RobustPoint:
    """A point of the uncertainty set.

    Attributes
    ----------
    values : dict
        ``section.key`` -> value of the uncertain parameters (``--set`` reproduces it).
    corner : bool
        All five non-length parameters at an end of their range.
    k_p_6db : float
        The (6.37) gain of this point [m/m].
    nominal, robust : LoopCheck
        The nominal and the robust design evaluated here.
    """

    values: dict[str, float]
    corner: bool
    k_p_6db: float
    nominal: LoopCheck
    robust: LoopCheck


@dataclass(frozen=True, eq=False)
class RobustDesign:
    """Margins over the uncertainty set, and the robust gains.

    Attributes
    ----------
    method : str
        How the set was checked (module docstring).
    nominal_gains, robust_gains : ControllerGains
    points : tuple of RobustPoint
        The nominal point first, then corners x lengths.
    worst : RobustPoint
        Least nominal gain margin, then least cable-load mode damping.
    """

    method: str
    nominal_gains: ControllerGains
    robust_gains: ControllerGains
    points: tuple[RobustPoint, ...]
    worst: RobustPoint

    def worst_of(self, design: str, field: str) -> float:
        """The smallest ``field`` of :class:`LoopCheck` over the set for ``"nominal"`` or
        ``"robust"``."""
        return min(getattr(getattr(p, design), field) for p in self.points)

    def to_json_dict(self) -> dict[str, Any]:
        """The ``robust`` object of ``hcctrl design --robust --json``."""
        w = self.worst
        return {
            "method": self.method,
            "points_checked": len(self.points),
            "K_p_nominal": self.nominal_gains.kp,
            "K_p_robust": self.robust_gains.kp,
            "tension_integral_gain_nominal": self.nominal_gains.tension_integral_gain,
            "tension_proportional_gain_nominal": self.nominal_gains.tension_proportional_gain,
            "tension_integral_gain_robust": self.robust_gains.tension_integral_gain,
            "tension_proportional_gain_robust": self.robust_gains.tension_proportional_gain,
            "gain_margin_dB_worst_nominal": w.nominal.gain_margin_dB,
            "gain_margin_dB_worst_robust": w.robust.gain_margin_dB,
            "gain_margin_dB_min_robust": self.worst_of("robust", "gain_margin_dB"),
            "phase_margin_deg_worst_nominal": w.nominal.phase_margin_deg,
            "phase_margin_deg_worst_robust": w.robust.phase_margin_deg,
            "hydraulic_damping_worst_nominal": w.nominal.hydraulic_damping,
            "hydraulic_damping_worst_robust": w.robust.hydraulic_damping,
            "hydraulic_damping_min_robust": self.worst_of("robust", "hydraulic_damping"),
            "cable_mode_damping_worst_nominal": w.nominal.cable_mode_damping,
            "cable_mode_damping_worst_robust": w.robust.cable_mode_damping,
            "cable_mode_damping_min_nominal": self.worst_of("nominal", "cable_mode_damping"),
            "cable_mode_damping_min_robust": self.worst_of("robust", "cable_mode_damping"),
            "attenuation_worst_nominal": w.nominal.attenuation,
            "attenuation_worst_robust": w.robust.attenuation,
            "attenuation_min_nominal": self.worst_of("nominal", "attenuation"),
            "attenuation_min_robust": self.worst_of("robust", "attenuation"),
            "worst_case": dict(w.values),
        }


def _lengths(config: Config) -> tuple[float, ...]:
    u = config.uncertainty
    inside = [L for L in SCHEDULE_LENGTHS_M if u.cable_length_min_m < L < u.cable_length_max_m]
    return tuple(sorted({u.cable_length_min_m, *inside, u.cable_length_max_m}))


def uncertainty_points(config: Config) -> list[tuple[dict[str, float], bool]]:
    """The points checked: the nominal one, then every corner at every grid length."""
    u = config.uncertainty
    nominal = {key: float(config.to_dict()[key.split(".")[0]][key.split(".")[1]])
               for key in (*UNCERTAIN_KEYS, LENGTH_KEY)}
    points = [(nominal, False)]
    ranges = [(getattr(u, lo), getattr(u, hi)) for lo, hi in UNCERTAIN_KEYS.values()]
    for corner in itertools.product(*ranges):
        for length in _lengths(config):
            points.append(({**dict(zip(UNCERTAIN_KEYS, corner)), LENGTH_KEY: length}, True))
    return points


def _hydraulic_damping(poles: np.ndarray) -> float:
    complex_poles = poles[np.abs(poles.imag) > 0.0]
    return min((damping_ratio(complex(p)) for p in complex_poles), default=math.nan)


class _PointModel:
    """The linear models of one point, shared by the nominal and robust checks."""

    def __init__(self, config: Config, values: dict[str, float], spectrum):
        self.config = config.replace(**values)
        self.lin = linearize_servo(self.config)
        self.spool = spool_tf(self.config)
        self.w, self.s = spectrum
        self.weights = simpson_weights(self.w) * self.s
        self.m0 = float(np.sum(self.weights))

    def check(self, gains: ControllerGains, margins: dict) -> LoopCheck:
        """The P loop's margins (``margins``: a cache shared by the points; the loop depends on
        the servo, not on the load mass or the cable length) and the lift's cable-load mode
        and attenuation (zero drag, the lift family's modal responses) with ``gains``."""
        key = (self.lin, gains.kp, self.config.valve.spool_frequency_hz,
               self.config.valve.spool_damping_ratio)
        if key not in margins:
            margins[key] = loop_margins(self.lin, gains.kp, self.spool)
        gm_db, pm, poles = margins[key]
        family = LiftFamily(self.config, self.lin, gains.kp)
        theta = family.gains_coordinates(gains)
        m = modal.modes(family.a_matrix(theta))
        b = family.b_matrix(theta)
        z_tip, z_lo = FAMILY_INPUTS.index("z_tip"), FAMILY_OUTPUTS.index("z_lo")
        t = modal.frequency_response(m.poles, m.residues(b[:, z_tip], family.c[z_lo]),
                                     family.d[z_lo, z_tip], self.w)
        weight = np.where(m.poles.imag < 0.0, -np.inf, m.participation(family.load_states))
        mode = complex(m.poles[int(np.argmax(weight))])
        return LoopCheck(
            gain_margin_dB=gm_db, phase_margin_deg=pm, hydraulic_damping=_hydraulic_damping(poles),
            cable_mode_damping=damping_ratio(mode),
            attenuation=1.0 - math.sqrt(float(np.abs(t) ** 2 @ self.weights) / self.m0))


def _with_tension(config: Config, k_p: float) -> ControllerGains:
    """The resolved controller at K_p: the configured tension gains, or the tension design at
    K_p when none are set."""
    c = config.controller
    configured = c.tension_integral_gain > 0.0 or c.tension_proportional_gain > 0.0
    return resolve_controller(config, tension="configured" if configured else "recommended",
                              k_p=k_p)


def robust_design(config: Config) -> RobustDesign:
    """Check the nominal design over the uncertainty set and recommend a robust one.

    Parameters
    ----------
    config : Config
        The system; ``[uncertainty]`` sets the ranges.

    Returns
    -------
    RobustDesign
    """
    k_nominal = resolved_position_gain(config)
    nominal_gains = _with_tension(config, k_nominal)
    spectrum = tip_heave_spectrum(config)
    models = [(values, corner, _PointModel(config, values, spectrum))
              for values, corner in uncertainty_points(config)]
    k_6db = {id(m): proportional_gain_for_margin(m.lin) for _, _, m in models}
    k_robust = min(min(k_6db.values()), k_nominal)
    robust_gains = _with_tension(config, k_robust)
    margins: dict = {}
    points = tuple(RobustPoint(values=values, corner=corner, k_p_6db=k_6db[id(m)],
                               nominal=m.check(nominal_gains, margins),
                               robust=m.check(robust_gains, margins))
                   for values, corner, m in models)
    worst = min(points, key=lambda p: (round(p.nominal.gain_margin_dB, 9),
                                       p.nominal.cable_mode_damping))
    method = (f"corners of {len(UNCERTAIN_KEYS)} parameters x {len(_lengths(config))} cable "
              "lengths (margin monotone in each servo parameter; cable-load mode gridded in L)")
    return RobustDesign(method=method, nominal_gains=nominal_gains, robust_gains=robust_gains,
                        points=points, worst=worst)
