"""Orifices of the four-way servo valve (6.18) and the balance valve (section 6.8.2).

Per-port turbulent orifice q = C_d b x_v sqrt(2 dp / rho) (6.18, (6.22) per pass); below
``dp_tr`` the law is blended into a laminar one,

    q = C_d b x_v sqrt(2/rho) dp / (dp^2 + dp_tr^2)^(1/4),

which keeps dq/dp finite at dp = 0 (the pure square root makes the chamber equations
infinitely stiff there) and differs from (6.18) by less than 0.01 % above 10 dp_tr.

:func:`spool` (the spool position the flow sees) and :func:`port_flows` (the flows through the
metering edges, the balance valve and the fallback bypass) are the valve's blocks in
:func:`sim.plant.evaluate`; the valve's data is declared in :data:`VALVE`.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from hcctrl.config import Config
from hcctrl.controller import ControllerGains
from hcctrl.dimensioning import G, dimension, static_cable_force
from sim.compiled import jit_entry, jit_inline, jit_internal
from sim.declaration import Declaration, OperatingPoint, state
from sim.records import real, switch


class PortFlows(NamedTuple):
    """Flows through the valve's ports [m^3/s] and the power they dissipate [W]."""

    chamber1_m3_s: float  # into chamber 1: S->1 or 1->T edge and the bypass
    chamber2_m3_s: float  # into chamber 2
    from_supply_m3_s: float
    to_tank_m3_s: float  # returned to tank by the edges and the bypass
    throttling_W: float
    balance_valve_W: float
    bypass_W: float
    holding: bool  # the balance valve blocks an outflow the servo valve asks for


@jit_entry
def orifice_shape(dp: float, dp_tr: float) -> float:
    """Pressure dependence of the regularised orifice flow, ~ sign(dp) sqrt(|dp|) [sqrt(Pa)]."""
    return dp / math.sqrt(math.sqrt(dp * dp + dp_tr * dp_tr))


@jit_internal
def orifice_flow(gain_opening: float, dp: float, dp_tr: float) -> float:
    """Flow through one metering edge [m^3/s], positive in the direction of the drop ``dp``.

    Parameters
    ----------
    gain_opening : float
        C_d b sqrt(2/rho) |x_v| for the open edge, 0 for a closed one.
    dp : float
        Upstream minus downstream pressure [Pa].
    dp_tr : float
        Laminar-turbulent transition pressure [Pa].
    """
    if gain_opening == 0.0:  # a closed edge: no flow, and no square roots to take
        return 0.0
    return gain_opening * orifice_shape(dp, dp_tr)


@jit_internal
def chamber_port_flow(gain_opening: float, p_node: float, p_chamber: float, dp_tr: float,
                      balance: bool, crack_Pa: float) -> tuple[float, float, float]:
    """Flow from a valve node into a cylinder chamber, optionally through a balance valve.

    The balance valve (a pilot-less counterbalance: relief valve with a check valve, fig. 6.27)
    lets oil into the chamber freely and out of it only when the chamber exceeds the node by
    ``crack_Pa``; the idealised relief then drops exactly ``crack_Pa``.

    Returns
    -------
    q : float
        Flow into the chamber [m^3/s].
    throttling : float
        Power dissipated in the servo-valve edge [W].
    balance_loss : float
        Power dissipated in the balance valve [W].
    """
    dp = p_node - p_chamber
    if balance and dp < 0.0:
        dp_edge = min(dp + crack_Pa, 0.0)
    else:
        dp_edge = dp
    q = orifice_flow(gain_opening, dp_edge, dp_tr)
    return q, dp_edge * q, (dp - dp_edge) * q


@jit_internal
def balance_valve_holding(gain_opening: float, p_node: float, p_chamber: float,
                          crack_Pa: float) -> bool:
    """True when the balance valve blocks an outflow the servo valve asks for."""
    dp = p_node - p_chamber
    return gain_opening > 0.0 and dp < 0.0 and dp + crack_Pa > 0.0


@jit_internal
def spool_acceleration(omega_s: float, zeta_s: float, command_m: float, spool_m: float,
                       spool_velocity_m_s: float) -> float:
    """Second-order spool dynamics x_v'' = w_s^2 (x_v,cmd - x_v) - 2 zeta_s w_s x_v' [m/s^2].

    The servo valve's pilot stage and spool as a second-order lag of the command (a signal-
    level model: it moves no hydraulic power). The flow sees the position clipped to the
    stroke +-x_v,max.
    """
    return (omega_s * omega_s * (command_m - spool_m)
            - 2.0 * zeta_s * omega_s * spool_velocity_m_s)


@jit_inline
def spool(x: np.record, p: np.record, command_m: float, dx: np.record,
          sig: np.record) -> float:
    """The spool position x_v the flow sees [m]: the command itself, or with spool dynamics
    (w_s > 0) the spool state clipped to the stroke; 0 without an active cylinder. Writes the
    spool's state rates and the saturation signal."""
    x_v_max = p.spool_max_m
    x_v = command_m if p.active_enabled else 0.0
    omega_s = p.spool_omega_rad_s
    dv_spool = 0.0
    if omega_s > 0.0:  # dynamic spool: the flow sees its position, clipped to the stroke
        x_v = min(max(x.x_v, -x_v_max), x_v_max) if p.active_enabled else 0.0
        dv_spool = spool_acceleration(omega_s, p.spool_damping_ratio, command_m, x.x_v, x.v_v)
    dx.x_v = x.v_v if omega_s > 0.0 else 0.0
    dx.v_v = dv_spool
    sig.spool_position_m = x_v
    sig.spool_saturated = 1.0 if max(abs(x_v), abs(command_m)) >= x_v_max else 0.0
    return x_v


@jit_inline
def port_flows(p: np.record, x_v: float, bypass_opening: float, p_s: float, p_a1: float,
               p_a2: float) -> PortFlows:
    """The four-way servo valve (6.18): edges S->1, 2->T for x_v > 0, S->2, 1->T for x_v < 0,
    the balance valve on chamber 1 and the fallback bypass (float centre: both chambers to
    tank, which also makes up the oil an expanding chamber draws)."""
    p_t = p.tank_Pa
    k_or = p.orifice_gain
    dp_tr = p.orifice_transition_Pa
    g_pos = k_or * max(x_v, 0.0)
    g_neg = k_or * max(-x_v, 0.0)
    balance = p.balance_enabled
    crack = p.balance_crack_Pa
    q_s1, w_s1, b_s1 = chamber_port_flow(g_pos, p_s, p_a1, dp_tr, balance, crack)
    q_t1, w_t1, b_t1 = chamber_port_flow(g_neg, p_t, p_a1, dp_tr, balance, crack)
    q_s2 = orifice_flow(g_neg, p_s - p_a2, dp_tr)
    q_t2 = orifice_flow(g_pos, p_t - p_a2, dp_tr)
    holding = balance and (balance_valve_holding(g_pos, p_s, p_a1, crack)
                           or balance_valve_holding(g_neg, p_t, p_a1, crack))
    g_by = bypass_opening * p.bypass_gain
    q_b1 = orifice_flow(g_by, p_t - p_a1, dp_tr)
    q_b2 = orifice_flow(g_by, p_t - p_a2, dp_tr)
    return PortFlows(
        chamber1_m3_s=q_s1 + q_t1 + q_b1,
        chamber2_m3_s=q_s2 + q_t2 + q_b2,
        from_supply_m3_s=q_s1 + q_s2,
        to_tank_m3_s=-(q_t1 + q_t2 + q_b1 + q_b2),
        throttling_W=w_s1 + w_t1 + (p_s - p_a2) * q_s2 + (p_t - p_a2) * q_t2,
        balance_valve_W=b_s1 + b_t1,
        bypass_W=(p_t - p_a1) * q_b1 + (p_t - p_a2) * q_b2,
        holding=holding,
    )


# --- declaration (sim.declaration) -------------------------------------------------------------

def orifice_gain(config: Config) -> float:
    """C_d b sqrt(2/rho): per-port orifice q = C_d b x_v sqrt(2 dp / rho), (6.18) and (6.22)."""
    dim = dimension(config)
    return (config.valve.discharge_coefficient * dim.flow_area_coefficient_m
            * math.sqrt(2.0 / config.supply.oil_density_kg_m3))


def valve_parameters(point: OperatingPoint, gains: ControllerGains) -> dict[str, float | bool]:
    """The servo valve's orifices and spool, the balance valve and the bypass [SI]."""
    config, dim = point.config, point.dimensioning
    valve, sim = config.valve, config.sim
    # load-induced pressure in chamber 1, which the balance valve holds
    holding_pressure = ((2.0 * static_cable_force(config) + config.active.moving_mass_kg * G)
                        / dim.piston_area_m2)
    return dict(
        orifice_gain=orifice_gain(config),
        spool_max_m=valve.spool_max_m,
        orifice_transition_Pa=sim.orifice_transition_Pa,
        balance_enabled=config.balance_valve.enabled,
        balance_crack_Pa=config.balance_valve.crack_ratio * holding_pressure,
        bypass_gain=dim.q_max_m3_s / orifice_shape(config.supply.bypass_pressure_drop_Pa,
                                                   sim.orifice_transition_Pa),
        spool_omega_rad_s=(0.0 if valve.spool_frequency_hz is None
                           else 2.0 * math.pi * valve.spool_frequency_hz),
        spool_damping_ratio=valve.spool_damping_ratio,
    )


def _spool_scale(p: np.void) -> float:
    return p["spool_max_m"]


def _spool_moves(p: np.void) -> bool:
    return p["spool_omega_rad_s"] > 0.0


VALVE = Declaration(
    element="servo valve, balance valve and bypass",
    parameters=(
        # servo valve (6.18)
        real("orifice_gain", "C_d b sqrt(2/rho): q = gain x_v sqrt(dp) [m^2/s / sqrt(Pa) per m]"),
        real("spool_max_m", "x_v,max"),
        real("orifice_transition_Pa", "laminar-turbulent transition dp_tr of the orifices"),
        # balance valve (section 6.8.2)
        switch("balance_enabled", "balance valve fitted"),
        real("balance_crack_Pa", "crack pressure over the holding pressure"),
        # the fault reaction's bypass (section 6.8.2)
        real("bypass_gain", "fully open bypass: q = gain shape(dp), (6.18) form"),
        # spool dynamics
        real("spool_omega_rad_s", "w_s, 0 = instantaneous spool"),
        real("spool_damping_ratio", "zeta_s"),
    ),
    parameter_values=valve_parameters,
    states=(
        state("x_v", "position of the dynamic spool [m] (constant without spool dynamics)",
              start=lambda point: point.equilibrium.spool_m, scale=_spool_scale,
              moves=_spool_moves),
        state("v_v", "velocity of the dynamic spool [m/s]", scale=_spool_scale,
              moves=_spool_moves),
    ),
    signals=(
        real("spool_position_m", "x_v as the flow sees it (0 without an active cylinder)"),
        # for the event detector (sim.events)
        real("spool_saturated", "1 while the spool or its command is at x_v,max"),
    ),
    channels=(("spool_position_m", "spool_position_m"),),
)
