"""Linearised servo valve and active cylinder (thesis 6.18, 6.25-6.35).

The valve law (6.18) is linearised at an operating point (p_L, x_v) into the flow gain K_q and
the flow-pressure coefficient K_c (6.29). With the symmetric cylinder (6.28) and the sheave's
equation of motion (6.31) this gives two equivalent linear models of x_p:

* :func:`servo_state_space` -- the linear model (6.30)-(6.32) itself, states (x_p, v_p, p_L),
  inputs (x_v, F_L), output x_p; used wherever the servo is interconnected with other parts
  (its matrices alone, :func:`servo_matrices`, where a model is assembled directly);
* :func:`servo_transfer_functions` -- its closed form (6.33), x_p/x_v and x_p/F_L, which drops
  the term B_p K_ce / A_p^2 << 1 from the static gain, as the thesis does.

Operating point: with the passive cylinder carrying the static load (its precharge balances
2 F_c + m_t g, :func:`hcctrl.dimensioning.passive_precharge_pressure`) the active cylinder
works about p_L = 0, x_v = 0. Without it the active cylinder carries the whole static load,
p_L = (2 F_c + m_t g) / A_p. Any other point can be given explicitly.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import control as ct
import numpy as np

from hcctrl.config import Config
from hcctrl.dimensioning import G, dimension, static_cable_force
from hcctrl.errors import ConfigError
from hcctrl.units import PA_PER_BAR


@dataclass(frozen=True)
class OperatingPoint:
    """Point at which the valve law (6.18) is linearised.

    Attributes
    ----------
    load_pressure_Pa : float
        p_L = p_1 - p_2 [Pa], positive when the active cylinder pushes the sheave up.
    spool_position_m : float
        x_v [m], positive extends the piston.
    description : str
        Where the point comes from, for reports.
    """

    load_pressure_Pa: float
    spool_position_m: float
    description: str = ""


def default_operating_point(config: Config) -> OperatingPoint:
    """The static operating point of the configured system (spool centred, x_v = 0).

    Parameters
    ----------
    config : Config

    Returns
    -------
    OperatingPoint
        p_L = 0 when the passive cylinder carries the static load, else
        p_L = (2 F_c + m_t g) / A_p, (6.27) at rest [Pa].
    """
    if config.passive.enabled:
        return OperatingPoint(0.0, 0.0, "static, passive cylinder carries the load: p_L = 0, x_v = 0")
    area = dimension(config).piston_area_m2
    p_l = (2.0 * static_cable_force(config) + config.active.moving_mass_kg * G) / area
    return OperatingPoint(p_l, 0.0, "static, active cylinder carries 2 F_c + m_t g: "
                          f"p_L = {p_l / PA_PER_BAR:.1f} bar, x_v = 0")


def valve_load_flow(config: Config, spool_position_m: float, load_pressure_Pa: float) -> float:
    """Load flow of the matched symmetric four-way valve, (6.18) [m^3/s].

    q_L = C_d b x_v sqrt((p_s - sgn(x_v) p_L) / rho).

    Parameters
    ----------
    config : Config
    spool_position_m : float
        x_v [m].
    load_pressure_Pa : float
        p_L [Pa]; must satisfy |p_L| < p_s.
    """
    p_s = config.supply.pressure_Pa
    rho = config.supply.oil_density_kg_m3
    b = dimension(config).flow_area_coefficient_m
    c_d = config.valve.discharge_coefficient
    return c_d * b * spool_position_m * math.sqrt(
        (p_s - np.sign(spool_position_m) * load_pressure_Pa) / rho)


@dataclass(frozen=True)
class ServoLinearization:
    """Coefficients of the linear servo model (6.29)-(6.35) at one operating point.

    Attributes
    ----------
    operating_point : OperatingPoint
    K_q_m2_s : float
        Flow gain K_q = dq_L/dx_v [m^2/s] (6.29).
    K_c_m3_s_Pa : float
        Flow-pressure coefficient K_c = -dq_L/dp_L [m^3/(s Pa)] (6.29).
    C_tp_m3_s_Pa : float
        Total leakage C_tp = C_im + C_em / 2 [m^3/(s Pa)] (6.28).
    K_ce_m3_s_Pa : float
        K_ce = K_c + C_tp [m^3/(s Pa)] (6.34).
    piston_area_m2, total_volume_m3, moving_mass_kg, damping_N_s_m, bulk_modulus_Pa : float
        A_p, V_t, m_t, B_p, beta of the model.
    omega_h_rad_s : float
        Hydraulic natural frequency sqrt(4 beta A_p^2 / (V_t m_t)) [rad/s] (6.35).
    zeta_h : float
        Hydraulic damping ratio (6.35) plus the valve/leakage term
        K_ce/A_p sqrt(beta m_t / V_t), which vanishes without leakage at the null point.
    omega_t_rad_s : float
        Break frequency of the load path 4 beta K_ce / V_t [rad/s] (6.35).
    """

    operating_point: OperatingPoint
    K_q_m2_s: float
    K_c_m3_s_Pa: float
    C_tp_m3_s_Pa: float
    K_ce_m3_s_Pa: float
    piston_area_m2: float
    total_volume_m3: float
    moving_mass_kg: float
    damping_N_s_m: float
    bulk_modulus_Pa: float
    omega_h_rad_s: float
    zeta_h: float
    omega_t_rad_s: float

    @property
    def velocity_gain_1_s(self) -> float:
        """K_q / A_p [1/s]: piston speed per spool displacement at low frequency (6.33)."""
        return self.K_q_m2_s / self.piston_area_m2


def flow_coefficients(config: Config, point: OperatingPoint) -> tuple[float, float]:
    """Analytic K_q [m^2/s] and K_c [m^3/(s Pa)] of (6.18) at an operating point (6.29).

    K_q = C_d b sqrt((p_s - sgn(x_v) p_L)/rho),
    K_c = C_d b |x_v| / (2 sqrt(rho (p_s - sgn(x_v) p_L))).
    At x_v = 0 with p_L != 0 the law has different one-sided slopes; sgn(0) = 0 gives the
    null-point value K_q = C_d b sqrt(p_s/rho) between them.

    Raises
    ------
    ConfigError
        If the operating point leaves no pressure drop across the valve (|p_L| >= p_s).
    """
    p_s = config.supply.pressure_Pa
    p_l, x_v = point.load_pressure_Pa, point.spool_position_m
    drop = p_s - np.sign(x_v) * p_l
    if abs(p_l) >= p_s or drop <= 0.0:
        raise ConfigError("operating_point.load_pressure_Pa", p_l,
                          f"expected |p_L| < p_s = {p_s:g} Pa (a pressure drop across the valve)")
    rho = config.supply.oil_density_kg_m3
    cdb = config.valve.discharge_coefficient * dimension(config).flow_area_coefficient_m
    k_q = cdb * math.sqrt(drop / rho)
    k_c = cdb * abs(x_v) / (2.0 * math.sqrt(rho * drop))
    return k_q, k_c


def linearize_servo(config: Config, point: OperatingPoint | None = None) -> ServoLinearization:
    """Linearise the servo valve and active cylinder at an operating point (6.29)-(6.35).

    Parameters
    ----------
    config : Config
    point : OperatingPoint, optional
        Defaults to :func:`default_operating_point`.

    Returns
    -------
    ServoLinearization
        B_p is the total viscous coefficient B = B_phc + B_ahc of (6.7), which the sheave
        feels; without the passive cylinder it is B_ahc, which gives zeta_h = active.damping_ratio.
    """
    point = default_operating_point(config) if point is None else point
    dim = dimension(config)
    k_q, k_c = flow_coefficients(config, point)
    c_tp = config.valve.internal_leakage_m3_s_Pa + 0.5 * config.valve.external_leakage_m3_s_Pa
    k_ce = k_c + c_tp  # (6.34)
    beta = config.supply.oil_bulk_modulus_Pa
    a_p, v_t, m_t = dim.piston_area_m2, dim.total_volume_m3, config.active.moving_mass_kg
    b_p = dim.damping_total_N_s_m
    omega_h = math.sqrt(4.0 * beta * a_p ** 2 / (v_t * m_t))  # (6.35)
    zeta_h = (b_p / (4.0 * a_p) * math.sqrt(v_t / (beta * m_t))  # (6.35)
              + k_ce / a_p * math.sqrt(beta * m_t / v_t))
    omega_t = 4.0 * beta * k_ce / v_t  # (6.35)
    return ServoLinearization(
        operating_point=point, K_q_m2_s=k_q, K_c_m3_s_Pa=k_c, C_tp_m3_s_Pa=c_tp,
        K_ce_m3_s_Pa=k_ce, piston_area_m2=a_p, total_volume_m3=v_t, moving_mass_kg=m_t,
        damping_N_s_m=b_p, bulk_modulus_Pa=beta, omega_h_rad_s=omega_h, zeta_h=zeta_h,
        omega_t_rad_s=omega_t)


def spool_tf(config: Config) -> ct.TransferFunction | None:
    """The spool dynamics x_v/x_v,cmd = w_s^2/(s^2 + 2 zeta_s w_s s + w_s^2), or None.

    None when ``valve.spool_frequency_hz`` is absent (the spool follows its command instantly,
    as in (6.33)).

    Parameters
    ----------
    config : Config
    """
    f_s = config.valve.spool_frequency_hz
    if f_s is None:
        return None
    w = 2.0 * math.pi * f_s
    return ct.tf([w * w], [1.0, 2.0 * config.valve.spool_damping_ratio * w, w * w],
                 inputs="x_v_cmd", outputs="x_v", name="spool")


def command_to_piston_tf(lin: ServoLinearization,
                         spool: ct.TransferFunction | None) -> ct.TransferFunction:
    """x_p/x_v,cmd: the spool dynamics (if any) in series with x_p/x_v of (6.33) [m/m].

    Parameters
    ----------
    lin : ServoLinearization
    spool : control.TransferFunction or None
        :func:`spool_tf`; None = instantaneous spool (then exactly (6.33)).
    """
    servo = servo_spool_to_piston_tf(lin)
    return servo if spool is None else ct.series(spool, servo)


@dataclass(frozen=True, eq=False)
class ServoTransferFunctions:
    """The two transfer functions of (6.33).

    Attributes
    ----------
    spool_to_piston : control.TransferFunction
        x_p/x_v = (K_q/A_p) / (s (1 + 2 zeta_h s/omega_h + s^2/omega_h^2)) [m/m]; with spool
        dynamics, x_p/x_v,cmd = that times the spool's x_v/x_v,cmd.
    load_to_piston : control.TransferFunction
        x_p/F_L = -(K_ce/A_p^2)(1 + s/omega_t) / (s (1 + 2 zeta_h s/omega_h + s^2/omega_h^2))
        [m/N], sign included: a larger load force pushes the piston down.
    """

    spool_to_piston: ct.TransferFunction
    load_to_piston: ct.TransferFunction


def _hydraulic_denominator(lin: ServoLinearization) -> list[float]:
    w = lin.omega_h_rad_s
    return [1.0 / w ** 2, 2.0 * lin.zeta_h / w, 1.0, 0.0]  # s (1 + 2 zeta s/w + s^2/w^2)


def servo_spool_to_piston_tf(lin: ServoLinearization) -> ct.TransferFunction:
    """x_p(s)/x_v(s) of (6.33) as a python-control TransferFunction [m/m].

    Parameters
    ----------
    lin : ServoLinearization
    """
    return ct.tf([lin.velocity_gain_1_s], _hydraulic_denominator(lin),
                 inputs="x_v", outputs="x_p", name="servo_xv_to_xp")


def servo_transfer_functions(lin: ServoLinearization,
                             spool: ct.TransferFunction | None = None) -> ServoTransferFunctions:
    """Both transfer functions of (6.33): from x_v and from F_L to x_p.

    Parameters
    ----------
    lin : ServoLinearization
    spool : control.TransferFunction, optional
        Spool dynamics (:func:`spool_tf`), in series with x_p/x_v; None = instantaneous.
    """
    a2 = lin.piston_area_m2 ** 2
    # K_ce/A_p^2 (1 + s/omega_t) = s V_t/(4 beta A_p^2) + K_ce/A_p^2, finite also for K_ce = 0
    num = [lin.total_volume_m3 / (4.0 * lin.bulk_modulus_Pa * a2), lin.K_ce_m3_s_Pa / a2]
    load = ct.tf([-n for n in num], _hydraulic_denominator(lin),
                 inputs="F_L", outputs="x_p", name="servo_FL_to_xp")
    return ServoTransferFunctions(spool_to_piston=command_to_piston_tf(lin, spool),
                                  load_to_piston=load)


def servo_matrices(lin: ServoLinearization) -> tuple[np.ndarray, np.ndarray]:
    """A and B of the linear servo model (6.30)-(6.32) (:func:`servo_state_space`), as
    arrays: what assembling a larger model needs, without a python-control system.

    Parameters
    ----------
    lin : ServoLinearization

    Returns
    -------
    a : ndarray (3, 3)
        States (x_p [m], v_p [m/s], p_L [MPa]).
    b : ndarray (3, 2)
        Inputs (x_v [m], F_L [N]).
    """
    mpa = 1.0e6
    a_p, m_t, b_p = lin.piston_area_m2, lin.moving_mass_kg, lin.damping_N_s_m
    c_p = 4.0 * lin.bulk_modulus_Pa / lin.total_volume_m3  # 4 beta / V_t
    a = np.array([
        [0.0, 1.0, 0.0],
        [0.0, -b_p / m_t, a_p * mpa / m_t],  # (6.31)
        [0.0, -c_p * a_p / mpa, -c_p * lin.K_ce_m3_s_Pa],  # (6.30) with (6.32)
    ])
    b = np.array([[0.0, 0.0], [0.0, -1.0 / m_t], [c_p * lin.K_q_m2_s / mpa, 0.0]])
    return a, b


def servo_state_space(lin: ServoLinearization) -> ct.StateSpace:
    """The linear servo model (6.30)-(6.32) as a state-space system.

    States (x_p [m], v_p [m/s], p_L [MPa]), inputs (x_v [m], F_L [N]), output x_p [m]. The
    pressure state is in MPa only to keep the matrix well scaled.

    Parameters
    ----------
    lin : ServoLinearization
    """
    a, b = servo_matrices(lin)
    return ct.ss(a, b, np.array([[1.0, 0.0, 0.0]]), np.zeros((1, 2)),
                 states=["x_p", "v_p", "p_L_MPa"], inputs=["x_v", "F_L"], outputs=["x_p"],
                 name="servo_linear_model")
