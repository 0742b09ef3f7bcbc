"""Load transmissibility T(jw) = z_lo/z_tip of the compensated lift and predicted attenuation.

Two attenuation forms, always named in results:

* regular (amplitude) form: 1 - |T(jw)| at the wave frequency, the steady forced response;
* irregular (std) form: 1 - sqrt(integral |T|^2 S_tip dw / integral S_tip dw), the
  standard-deviation ratio of load and crane-tip heave for the tip spectrum S_tip.

The quadratic drag (6.5) is linearised as d = k (1/2 rho C_d A_p) V: harmonic balance with
k = 8/(3 pi) and V the load-velocity amplitude for regular waves; Gaussian (stochastic)
linearisation with k = sqrt(8/pi) and V the load-velocity std for irregular seas. V depends on
d through T, so d is the fixed point d = g(d), solved by Brent's method. The forced response
is predicted even when the cable-load mode itself is unstable (P control on stiff cables,
:mod:`analysis.tension_feedback`); that mode's pole is reported separately.

Both include the configured motion sensor, feedforward and delay compensation
(:func:`sensed_response`); the measurement noise adds its load-heave variance
int |N(jw)|^2 S_n dw to the std form (and to the regular prediction, which then is the std
form of a sinusoid plus the noise response).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import control as ct
import numpy as np
from scipy.integrate import simpson
from scipy.optimize import brentq

from analysis import modal, sensing
from analysis.lift import FAMILY_INPUTS, LiftFamily
from analysis.quadrature import simpson_weights
from analysis.servo import ServoLinearization
from hcctrl.config import Config
from hcctrl.controller import ControllerGains

HARMONIC_DRAG_FACTOR = 8.0 / (3.0 * math.pi)  # equivalent linear damping of |v| v, sinusoid
GAUSSIAN_DRAG_FACTOR = math.sqrt(8.0 / math.pi)  # ... for a Gaussian velocity


@dataclass(frozen=True)
class AttenuationPrediction:
    """Predicted load attenuation of the linear model.

    Attributes
    ----------
    form : str
        ``"regular amplitude 1-|T(jw)|"`` or ``"irregular std 1-sigma(z_lo)/sigma(z_tip)"``.
    attenuation : float
        The predicted attenuation (1 = perfect).
    heave_ratio : float
        |T(jw)| (regular) or sigma(z_lo)/sigma(z_tip) (irregular).
    drag_N_s_m : float
        Linearised drag d [N s/m] at the fixed point.
    load_velocity_m_s : float
        Load-velocity amplitude (regular) or std (irregular) [m/s].
    length_m : float
        Cable length [m].
    """

    form: str
    attenuation: float
    heave_ratio: float
    drag_N_s_m: float
    load_velocity_m_s: float
    length_m: float


def _drag_constant(config: Config) -> float:
    load = config.load
    return 0.5 * load.water_density_kg_m3 * load.drag_coefficient * load.projected_area_m2  # (6.5)


def transmissibility(system: ct.StateSpace, omega_rad_s: np.ndarray) -> np.ndarray:
    """Complex T(jw) = z_lo/z_tip of a :func:`analysis.lift.lift_system` on a grid.

    Evaluated through the equivalent transfer function (agrees with
    :func:`control.frequency_response` to ~1e-12 and is ~20 times faster on long grids).
    """
    w = np.atleast_1d(np.asarray(omega_rad_s, dtype=float))
    return np.asarray(ct.tf(system[0, 0])(1j * w), dtype=complex).ravel()


_INPUT_U_V = 1  # lift_system inputs: z_tip, u_v
_FAMILY_Z_TIP, _FAMILY_U_V = FAMILY_INPUTS.index("z_tip"), FAMILY_INPUTS.index("u_v")


def _spool_input_response(system: ct.StateSpace, w: np.ndarray, output: int = 0) -> np.ndarray:
    """Output ``output`` (0: z_lo) per spool-command addition u_v at jw."""
    return np.asarray(ct.tf(system[output, _INPUT_U_V])(1j * w), dtype=complex).ravel()


def sensing_correction(config: Config, gains: ControllerGains, omega_rad_s: np.ndarray
                       ) -> np.ndarray | None:
    """u_v/z_tip of the configured motion sensor and reference path, R(jw) M(jw) + K_p/2
    (:func:`sensed_response`); None for the ideal sensor (no correction)."""
    if sensing.is_ideal(config, gains):
        return None
    w = np.asarray(omega_rad_s, dtype=float)
    return (sensing.reference_response(config, gains, w)
            * sensing.sensor_response(config.sensor, w) + 0.5 * gains.kp)


def sensed_response(config: Config, gains: ControllerGains, system: ct.StateSpace,
                    omega_rad_s: np.ndarray, output: int = 0) -> np.ndarray:
    """Output ``output`` of a lift system per crane-tip heave with the configured motion
    sensor, feedforward and compensation (output 0: T(jw) = z_lo/z_tip; 1: x_p/z_tip).

    The lift model's reference uses the true tip heave with K_p; the sensed controller's spool
    command differs from it by u_v = [R(jw) M(jw) + K_p/2] z_tip, M = z_meas/z_tip and R the
    motion path of :func:`analysis.sensing.reference_response`, so the response is the ideal
    one plus (y/u_v) u_v/z_tip; exactly the ideal one for the ideal sensor.
    """
    w = np.atleast_1d(np.asarray(omega_rad_s, dtype=float))
    ideal = np.asarray(ct.tf(system[output, 0])(1j * w), dtype=complex).ravel()
    correction = sensing_correction(config, gains, w)
    if correction is None:
        return ideal
    return ideal + _spool_input_response(system, w, output) * correction


def family_responses(family: LiftFamily, gains: ControllerGains, drag_N_s_m: float,
                     omega_rad_s: np.ndarray, output: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """(z_tip -> output, u_v -> output) of one member of a lift family on a grid.

    Modal sums (:mod:`analysis.modal`); a direct solve of (jw I - A) X = B where the
    eigenvectors are ill-conditioned.
    """
    w = np.atleast_1d(np.asarray(omega_rad_s, dtype=float))
    theta = family.gains_coordinates(gains, drag_N_s_m)
    a, b = family.a_matrix(theta), family.b_matrix(theta)
    inputs = [_FAMILY_Z_TIP, _FAMILY_U_V]
    m = modal.modes(a)
    if m.condition < modal.ILL_CONDITIONED:
        resolvent = modal.resolvent(m.poles, 1j * w)  # shared by both inputs
        return tuple(modal.modal_sum(resolvent, m.residues(b[:, i], family.c[output]),
                                     family.d[output, i]) for i in inputs)
    eye = np.eye(a.shape[0])
    x = np.linalg.solve(1j * w[:, None, None] * eye - a, np.broadcast_to(b[:, inputs],
                                                                       (len(w),) + b[:, inputs].shape))
    h = np.einsum("j,wji->wi", family.c[output], x) + family.d[output, inputs]
    return h[:, 0], h[:, 1]


def family_sensed_response(config: Config, family: LiftFamily, gains: ControllerGains,
                           drag_N_s_m: float, omega_rad_s: np.ndarray,
                           output: int = 0) -> np.ndarray:
    """:func:`sensed_response` of one member of a lift family."""
    ideal, spool = family_responses(family, gains, drag_N_s_m, omega_rad_s, output)
    correction = sensing_correction(config, gains, omega_rad_s)
    return ideal if correction is None else ideal + spool * correction


def noise_variances(config: Config, gains: ControllerGains, family: LiftFamily,
                    drag_N_s_m: float) -> tuple[float, float]:
    """Load heave [m^2] and load velocity [m^2/s^2] variance due to the measurement noise.

    int |N|^2 S_n dw and int w^2 |N|^2 S_n dw, N = (z_lo/u_v) R(jw) the noise-to-load
    response (the noise is added to the measured heave), S_n from
    :func:`analysis.sensing.noise_density`.
    """
    weighting = noise_weighting(config, gains)
    if weighting is None:
        return 0.0, 0.0
    _, spool = family_responses(family, gains, drag_N_s_m, weighting[0])
    return _noise_moments(weighting, spool)


def noise_weighting(config: Config, gains: ControllerGains
                    ) -> tuple[np.ndarray, np.ndarray] | None:
    """(noise grid w [rad/s], |R(jw)|^2 S_n(w) on it) of :func:`noise_variances`: the part of
    the noise integrals that does not depend on the lift; None without noise."""
    if config.sensor.noise_std_m == 0.0:
        return None
    w = sensing.noise_grid(config.sensor)
    return w, (np.abs(sensing.reference_response(config, gains, w)) ** 2
               * sensing.noise_density(config.sensor, w))


def _noise_moments(weighting: tuple[np.ndarray, np.ndarray],
                   spool: np.ndarray) -> tuple[float, float]:
    """:func:`noise_variances` from the :func:`noise_weighting` and u_v -> z_lo on its grid."""
    w, weight = weighting
    density = np.abs(spool) ** 2 * weight
    return float(simpson(density, x=w)), float(simpson(w ** 2 * density, x=w))


def _fixed_point_drag(velocity_for_drag: Callable[[float], float], factor: float) -> float:
    values: dict[float, float] = {}

    def g(d: float) -> float:
        """factor * velocity(d), each drag evaluated once (the bracket's ends are Brent's)."""
        if d not in values:
            values[d] = factor * velocity_for_drag(d)
        return values[d]

    d_max = g(0.0)
    if d_max <= 0.0 or not np.isfinite(d_max):
        return max(d_max, 0.0) if np.isfinite(d_max) else 0.0
    # d - g(d) < 0 at d = 0. g usually falls with d (more drag, less velocity), so d - g(d) > 0
    # at 2 g(0); when the cable-load mode is unstable (P control) more drag can first *raise*
    # the forced response (the pole moves toward the axis), so widen the bracket until it holds.
    # d - g(d) is nearly linear over the bracket (g changes little with d), so Brent's first
    # secant steps land on the root
    d_hi = 2.0 * d_max
    while d_hi - g(d_hi) <= 0.0:
        d_hi *= 4.0
    return brentq(lambda d: d - g(d), 0.0, d_hi, rtol=1e-6)


def _family(config: Config, lin: ServoLinearization, gains: ControllerGains,
            length_m: float | None, family: LiftFamily | None) -> LiftFamily:
    if family is not None:
        return family
    return LiftFamily(config, lin, gains.kp, length_m)


def predict_regular_attenuation(config: Config, lin: ServoLinearization, gains: ControllerGains,
                                *, period_s: float, tip_amplitude_m: float,
                                length_m: float | None = None,
                                family: LiftFamily | None = None) -> AttenuationPrediction:
    """Regular-wave attenuation 1 - |T(jw)| at w = 2 pi / T (amplitude form).

    Parameters
    ----------
    config : Config
    lin : ServoLinearization
    gains : ControllerGains
    period_s : float
        Wave (encounter) period [s].
    tip_amplitude_m : float
        Crane-tip heave amplitude [m] (sets the drag linearisation only).
    length_m : float, optional
        Cable length [m]; defaults to ``config.cable.length_m``.
    family : LiftFamily, optional
        The lift family of this length and K_p, when already built.
    """
    fam = _family(config, lin, gains, length_m, family)
    w = 2.0 * math.pi / period_s
    c = _drag_constant(config)

    def ratio(d: float) -> float:
        return float(abs(family_sensed_response(config, fam, gains, d, [w])[0]))

    drag = _fixed_point_drag(lambda d: c * w * tip_amplitude_m * ratio(d), HARMONIC_DRAG_FACTOR)
    r = ratio(drag)
    velocity = w * tip_amplitude_m * r
    form = "regular amplitude 1-|T(jw)|"
    if config.sensor.noise_std_m > 0.0:
        # the sinusoid's std ratio |T| with the noise response added in variance (the drag
        # linearisation stays the sinusoid's)
        noise_var, _ = noise_variances(config, gains, fam, drag)
        r = math.sqrt(r * r + noise_var / (0.5 * tip_amplitude_m ** 2))
        form = "regular std 1-sigma(z_lo)/sigma(z_tip), sensor noise included"
    return AttenuationPrediction(form=form, attenuation=1.0 - r, heave_ratio=r, drag_N_s_m=drag,
                                 load_velocity_m_s=velocity, length_m=fam.length_m)


def predict_irregular_attenuation(config: Config, lin: ServoLinearization, gains: ControllerGains,
                                  omega_rad_s: np.ndarray, tip_density: np.ndarray, *,
                                  length_m: float | None = None,
                                  family: LiftFamily | None = None) -> AttenuationPrediction:
    """Irregular-sea attenuation 1 - sqrt(int |T|^2 S_tip dw / int S_tip dw) (std form).

    Parameters
    ----------
    config : Config
    lin : ServoLinearization
    gains : ControllerGains
    omega_rad_s : ndarray
        Increasing frequency grid [rad/s].
    tip_density : ndarray
        Crane-tip heave spectrum S_tip on that grid [m^2 s/rad].
    length_m : float, optional
        Cable length [m]; defaults to ``config.cable.length_m``.
    family : LiftFamily, optional
        The lift family of this length and K_p, when already built.
    """
    fam = _family(config, lin, gains, length_m, family)
    w = np.asarray(omega_rad_s, dtype=float)
    s = np.asarray(tip_density, dtype=float)
    m0_tip = simpson(s, x=w)
    c = _drag_constant(config)

    # what does not depend on the drag, once for the fixed point's evaluations
    correction = sensing_correction(config, gains, w)
    weighting = noise_weighting(config, gains)

    # the wave and the noise grids in one modal evaluation per drag
    grid = w if weighting is None else np.concatenate([w, weighting[0]])
    heave_weights = simpson_weights(w) * s
    velocity_weights = w ** 2 * heave_weights

    def variances(d: float) -> tuple[float, float]:
        """Load heave and velocity variance: waves plus measurement noise."""
        ideal, spool = family_responses(fam, gains, d, grid)
        tip = ideal[:len(w)] if correction is None else ideal[:len(w)] + spool[:len(w)] * correction
        gain2 = np.abs(tip) ** 2
        noise_heave, noise_velocity = ((0.0, 0.0) if weighting is None
                                       else _noise_moments(weighting, spool[len(w):]))
        return (float(gain2 @ heave_weights) + noise_heave,
                float(gain2 @ velocity_weights) + noise_velocity)

    def velocity_std(d: float) -> float:
        return math.sqrt(variances(d)[1])

    drag = _fixed_point_drag(lambda d: c * velocity_std(d), GAUSSIAN_DRAG_FACTOR)
    r = math.sqrt(variances(drag)[0] / m0_tip)
    return AttenuationPrediction(form="irregular std 1-sigma(z_lo)/sigma(z_tip)",
                                 attenuation=1.0 - r, heave_ratio=r, drag_N_s_m=drag,
                                 load_velocity_m_s=velocity_std(drag), length_m=fam.length_m)
