"""The plant's layout: every parameter, state, signal and output channel by name, and their
values from a Config.

This module is the one declaration of the nonlinear plant's data. Compiled code reads the
fields by name from numba records (:mod:`sim.records`): ``p.kp``, ``x.p_a1``, ``dx.p_a1 = ...``,
``sig.cable_force_N = ...``; every offset, the CSV column order and the energy audit's
bookkeeping are derived from the tables below. Adding an element to the plant is an edit here
(its parameters with their values from the config, its states with their start values and
scales, its signals or channels) and in the component that computes it.

* :data:`PARAMETERS` -- coefficients of the model, SI units (:func:`plant_parameters` makes them
  from a Config, the single place where config values become model coefficients);
* :data:`STATES` -- what the integrators integrate (:func:`initial_state`: the static
  equilibrium of :mod:`sim.equilibrium`), ending with one integrator per energy flow of the
  audit (:data:`ENERGY_FLOWS`);
* :data:`SIGNALS` -- algebraic quantities a right-hand-side evaluation reports (for the output
  channels and the event detector);
* :data:`CHANNELS` -- the time series of a run, in CSV order, each a state or a signal;
* :data:`STORED_ENERGIES` -- the stored energies of the audit.
"""

from __future__ import annotations

import math

import numpy as np

from hcctrl.config import Config
from hcctrl.controller import ControllerGains, TensionGainTable
from hcctrl.dimensioning import G, cable_stiffness, dimension, static_cable_force
from hcctrl.units import PA_PER_BAR
from sim.components.valve import orifice_shape
from sim.equilibrium import (
    Equilibrium,
    controller_static_force,
    orifice_gain,
    rope_weight_estimate,
)
from sim.records import Layout, compiled_sources_fingerprint, count, real, switch, table

PARAMETERS = Layout("plant parameter", (
    real("g", "gravity [m/s^2]"),
    # sheave (6.6)
    real("sheave_mass_kg", "m_t"),
    real("viscous_N_s_m", "B = B_phc + B_ahc (6.7-6.8)"),
    real("coulomb_N", "F_cou (section 6.3)"),
    real("stick_velocity_m_s", "Karnopp band"),
    real("stick_damping_N_s_m", "decay of the residual velocity in the Karnopp band"),
    real("half_stroke_m", "end stops at +-stroke/2"),
    real("end_stop_stiffness_N_m", "end-stop contact stiffness"),
    real("end_stop_damping_N_s_m", "end-stop contact damping"),
    # load (6.4-6.5) and cable (6.2-6.3)
    real("load_mass_kg", "M_lo + A_lo (inertia without cable)"),
    real("load_dry_mass_kg", "M_lo (weight)"),
    real("buoyancy_N", "rho V_disp g"),
    real("drag_half_rho_cd_a", "1/2 rho C_d A_p (6.5) [kg/m]"),
    real("cable_mass_per_length_kg_m", "mu, lumped with the load (inertia)"),
    real("cable_weight_per_length_kg_m", "w, the rope's true submerged weight per length [kg/m]"),
    real("ea_N", "EA"),
    real("length0_m", "L(0)"),
    real("winch_speed_m_s", "payout speed after the ramp"),
    real("elongation0_m", "F_c0 / K_c(0)"),
    real("piston0_m", "x_p(0), the reference of the cable geometry"),
    real("static_cable_force_N", "F_c0"),
    # passive gas cylinder (6.14-6.16)
    switch("passive_enabled", "passive cylinder fitted"),
    real("area_p1_m2", "A_P1, gas side"),
    real("area_p2_m2", "A_P2, rod side"),
    real("volume_p10_m3", "V_P1(0)"),
    real("volume_p20_m3", "V_P2(0)"),
    real("kappa", "polytropic index"),
    # active cylinder (6.25-6.27) and servo valve (6.18)
    switch("active_enabled", "active cylinder and servo valve fitted"),
    real("area_a1_m2", "A_1"),
    real("area_a2_m2", "A_2"),
    real("volume_a10_m3", "V_1(0)"),
    real("volume_a20_m3", "V_2(0)"),
    real("beta_Pa", "oil bulk modulus"),
    real("internal_leakage_m3_s_Pa", "C_im"),
    real("external_leakage_m3_s_Pa", "C_em"),
    real("orifice_gain", "C_d b sqrt(2/rho): q = gain x_v sqrt(dp) [m^2/s / sqrt(Pa) per m]"),
    real("spool_max_m", "x_v,max"),
    real("orifice_transition_Pa", "laminar-turbulent transition dp_tr of the orifices"),
    real("tank_Pa", "p_t"),
    # balance valve (section 6.8.2)
    switch("balance_enabled", "balance valve fitted"),
    real("balance_crack_Pa", "crack pressure over the holding pressure"),
    # supply (section 6.9)
    real("supply_reference_Pa", "p_s reference of the swashplate loop"),
    real("pump_flow_max_m3_s", "full-displacement pump flow"),
    real("swashplate_gain_per_Pa", "P gain of the swashplate loop"),
    real("line_volume_m3", "supply-line volume"),
    real("relief_Pa", "relief crack pressure"),
    real("relief_gain_m3_s_Pa", "relief flow per overpressure"),
    real("loss_time_s", "supply lost at this time [s] (inf = never)"),
    real("drain_gain_m3_s_Pa", "drain of the line after a loss"),
    # fault reaction: supply monitor and fallback bypass (section 6.8.2)
    switch("fallback_fitted", "fallback to passive fitted (with the passive cylinder)"),
    real("monitor_trip_Pa", "the supply monitor trips below this p_s"),
    real("bypass_gain", "fully open bypass: q = gain shape(dp), (6.18) form"),
    real("bypass_opening_time_s", "first-order opening time of the bypass"),
    # controller (6.1, section 6.7)
    real("kp", "K_p [m/m]"),
    real("engagement_time_s", "t_e: the averaging of F^_c0 ends here, on a step (0 = engaged "
                              "from t = 0)"),
    real("rope_weight_estimate_kg_m", "w^, the submerged rope weight per length the set point "
                                      "believes [kg/m]"),
    real("force_reference_rate", "1/T_f of the tracked static force (drift remedy), 0 = none"),
    real("integral_leak_rate", "1/T_a of the force-error integral (drift remedy), 0 = none"),
    real("spool_offset_m", "added to the controller output (linearisation input), 0 in runs"),
    real("sheave_force_N", "external force on the sheave, up + (linearisation input)"),
    switch("cable_held", "the sheave sees the static cable force (linearisation)"),
    # run reporting
    real("unstable_force_N", "'unstable' event above this cable force"),
    real("event_interval_s", "rate limit of the events of one kind"),
    # winch stop (a lowering)
    real("payout_max_m", "|payout| at which the winch stops (inf = never)"),
    real("winch_ramp_s", "speed ramp at the start and the stop"),
    # motion sensing, spool dynamics, feedforward and delay compensation
    real("velocity_feedforward_gain", "K_v [m/(m/s)], 0 = off"),
    real("prediction_horizon_s", "delay compensation: z_meas predicted this far ahead, 0 = off"),
    real("sensor_delay_s", "tau of the motion sensor"),
    real("highpass_omega_rad_s", "heave-filter corner w_c, 0 = no filter"),
    real("spool_omega_rad_s", "w_s, 0 = instantaneous spool"),
    real("spool_damping_ratio", "zeta_s"),
), fingerprint=compiled_sources_fingerprint())

# power flows of the energy audit (sim.energy): the first N_SUPPLIED bring energy in
ENERGY_FLOWS: tuple[str, ...] = (
    "pump", "vessel_work", "winch_work", "oil_compressibility_model",  # supplied
    "valve_throttling", "balance_valve", "bypass_valve", "leakage", "friction_viscous",
    "friction_coulomb", "end_stop", "drag", "relief", "supply_drain", "tank_return",  # leaving
)
N_SUPPLIED = 4

STATES = Layout("state", (
    real("x_p", "piston position relative to the vessel [m]"),
    real("v_p", "piston velocity [m/s]"),
    real("z_lo", "load position relative to its static position at t = 0 [m]"),
    real("v_lo", "load velocity [m/s]"),
    real("p_a1", "active chamber 1 (piston side) gauge pressure [Pa]"),
    real("p_a2", "active chamber 2 (rod side) gauge pressure [Pa]"),
    real("p_p1", "passive gas-side absolute pressure [Pa]"),
    real("p_p2", "passive rod-side absolute pressure [Pa]"),
    real("p_s", "supply-line gauge pressure [Pa]"),
    real("tension_integral_m", "integral term of the tension feedback, int K_I (F_c - F_set) "
                               "dt with its leak [m]"),
    real("bypass_opening", "opening of the fallback bypass valve, 0..1"),
    real("force_estimate_N", "F^_c0, the static force the tension feedback tracks [N]"),
    real("tension_engaged", "0 while the engagement phase averages F^_c0, 1 once engaged (a "
                            "mode: constant between resets)"),
    real("w_hp", "heave-filter state w [m s^2] (constant 0 without the filter)"),
    real("w_hp_dot", "heave-filter state w' [m s] (constant 0 without the filter)"),
    real("x_v", "position of the dynamic spool [m] (constant without spool dynamics)"),
    real("v_v", "velocity of the dynamic spool [m/s]"),
    *(real(f"energy_{flow}", f"integrated power flow '{flow}' of the audit [J]")
      for flow in ENERGY_FLOWS),
))

SIGNALS = Layout("signal", (
    real("tip_heave_m", "crane-tip heave z (ramp applied)"),
    real("tip_velocity_m_s", "crane-tip heave velocity"),
    real("piston_reference_m", "x_d, the controller's piston reference"),
    real("winch_payout_m", "cable paid out since t = 0"),
    real("cable_length_m", "L(t)"),
    real("cable_force_N", "F_c"),
    real("spool_position_m", "x_v as the flow sees it (0 without an active cylinder)"),
    real("gas_volume_m3", "passive gas volume V_P1 (0 without the passive cylinder)"),
    real("swashplate_fraction", "pump displacement 0..1"),
    real("cable_force_set_point_N", "F_set of the tension feedback"),
    # for the event detector (sim.events)
    real("relief_flow_m3_s", "relief-valve flow"),
    real("balance_valve_holding", "1 while the balance valve blocks an outflow"),
    real("spool_saturated", "1 while the spool or its command is at x_v,max"),
    real("end_stop_contact", "1 while the piston is beyond a stroke limit"),
))

# The time series of every run, in CSV order (SI units, names say the unit): channel name,
# the state or signal it records
CHANNEL_SOURCES: tuple[tuple[str, str], ...] = (
    ("tip_heave_m", "tip_heave_m"),
    ("tip_velocity_m_s", "tip_velocity_m_s"),
    ("piston_position_m", "x_p"),
    ("piston_velocity_m_s", "v_p"),
    ("piston_reference_m", "piston_reference_m"),
    ("load_position_m", "z_lo"),
    ("load_velocity_m_s", "v_lo"),
    ("winch_payout_m", "winch_payout_m"),
    ("cable_length_m", "cable_length_m"),
    ("cable_force_N", "cable_force_N"),
    ("spool_position_m", "spool_position_m"),
    ("p_a1_Pa", "p_a1"),
    ("p_a2_Pa", "p_a2"),
    ("p_p1_Pa", "p_p1"),
    ("p_p2_Pa", "p_p2"),
    ("gas_volume_m3", "gas_volume_m3"),
    ("supply_pressure_Pa", "p_s"),
    ("swashplate_fraction", "swashplate_fraction"),
    ("cable_force_set_point_N", "cable_force_set_point_N"),
    ("static_force_estimate_N", "force_estimate_N"),
)
CHANNELS: tuple[str, ...] = tuple(name for name, _ in CHANNEL_SOURCES)
# where each channel comes from in the vector [state floats, signal floats]
CHANNEL_SOURCE_INDEX = np.array(
    [STATES.index(source) if source in STATES else len(STATES) + SIGNALS.index(source)
     for _, source in CHANNEL_SOURCES], dtype=np.int64)

STORED_ENERGIES = Layout("stored energy", (
    real("kinetic", "sheave (earth frame) and load [J]"),
    real("potential", "sheave weight and the load's submerged weight [J]"),
    real("cable_strain", "1/2 K_c dL+^2 [J]"),
    real("gas", "passive gas [J]"),
    real("oil_compression", "both chambers and the supply line [J]"),
    real("end_stop_strain", "end-stop contact [J]"),
))


# The tension feedback's gains K_I [m/(N s)] and K_P [m/N] as functions of the cable length:
# knots (lengths increasing) interpolated linearly, constant beyond the ends; one knot for
# gains that do not change (sim.components.controller.gains_at)
MAX_TENSION_KNOTS = 128
TENSION_GAINS = Layout("tension-gain field", (
    count("knots", "knots in use, >= 1"),
    table("lengths_m", "knot lengths, increasing [m]", "f8", MAX_TENSION_KNOTS),
    table("integral_gains", "K_I at the knots [m/(N s)]", "f8", MAX_TENSION_KNOTS),
    table("proportional_gains", "K_P at the knots [m/N]", "f8", MAX_TENSION_KNOTS),
))


def tension_gains(gains: ControllerGains, table: TensionGainTable | None) -> np.ndarray:
    """One :data:`TENSION_GAINS` record (shape (1,)): the knots of a
    :class:`hcctrl.controller.TensionGainTable`, or without one the constant K_I, K_P of
    ``gains`` (one knot).

    Raises
    ------
    ValueError
        A table of more than :data:`MAX_TENSION_KNOTS` knots.
    """
    if table is None:
        lengths, k_i, k_p = (0.0,), (gains.tension_integral_gain,), \
            (gains.tension_proportional_gain,)
    else:
        lengths, k_i, k_p = table.lengths_m, table.integral_gains, table.proportional_gains
    n = len(lengths)
    if n > MAX_TENSION_KNOTS:
        raise ValueError(f"a tension gain table of {n} knots: the plant takes at most "
                         f"{MAX_TENSION_KNOTS}")
    record = TENSION_GAINS.zeros()
    record["knots"] = n
    record["lengths_m"][0, :n] = lengths
    record["integral_gains"][0, :n] = k_i
    record["proportional_gains"][0, :n] = k_p
    return record


def plant_parameters(config: Config, gains: ControllerGains, equilibrium: Equilibrium,
                     engagement_time_s: float = 0.0) -> np.ndarray:
    """Model coefficients for ``config`` with the numeric controller ``gains``.

    Parameters
    ----------
    config : Config
    gains : ControllerGains
        K_p and the drift remedy's rates (the tension gains: :func:`tension_gains`).
    equilibrium : Equilibrium
        ``sim.equilibrium.static_equilibrium(config, gains)`` (the cable geometry's reference).
    engagement_time_s : float
        t_e, when the tension feedback engages after its P-only engagement phase
        (:func:`sim.engagement.engagement_time`); 0 = engaged from t = 0.

    Returns
    -------
    ndarray
        One :data:`PARAMETERS` record, shape (1,) (``params[0]["kp"]``).
    """
    dim = dimension(config)
    act, pas, sup, fr, sim = config.active, config.passive, config.supply, config.friction, \
        config.sim
    load, cable, sensor = config.load, config.cable, config.sensor
    f_c0 = static_cable_force(config)
    k_c0 = cable_stiffness(config)
    viscous = dim.damping_passive_N_s_m + (dim.damping_active_N_s_m if act.enabled else 0.0)
    m_t = act.moving_mass_kg
    k_es = sim.end_stop_stiffness_N_m
    area = dim.piston_area_m2
    holding_pressure = (2.0 * f_c0 + m_t * G) / area  # load-induced pressure in chamber 1
    pump_max = sup.pump_flow_ratio * dim.q_max_m3_s
    line_beta_over_v = sup.oil_bulk_modulus_Pa / sup.line_volume_m3
    return PARAMETERS.pack(dict(
        g=G,
        sheave_mass_kg=m_t,
        viscous_N_s_m=viscous,
        coulomb_N=fr.coulomb_N,
        stick_velocity_m_s=fr.stick_velocity_m_s,
        stick_damping_N_s_m=m_t / fr.stick_time_constant_s,
        half_stroke_m=act.stroke_m / 2.0,
        end_stop_stiffness_N_m=k_es,
        end_stop_damping_N_s_m=2.0 * sim.end_stop_damping_ratio * math.sqrt(k_es * m_t),
        load_mass_kg=load.mass_kg + load.added_mass_kg,
        load_dry_mass_kg=load.mass_kg,
        buoyancy_N=load.water_density_kg_m3 * load.volume_m3 * G,
        drag_half_rho_cd_a=0.5 * load.water_density_kg_m3 * load.drag_coefficient
        * load.projected_area_m2,
        cable_mass_per_length_kg_m=cable.mass_per_length_kg_m,
        cable_weight_per_length_kg_m=cable.submerged_weight_kg_m,
        ea_N=cable.ea_N,
        length0_m=cable.length_m,
        winch_speed_m_s=config.winch.speed_m_s,
        elongation0_m=f_c0 / k_c0,
        piston0_m=equilibrium.piston_m,
        static_cable_force_N=f_c0,
        passive_enabled=pas.enabled,
        area_p1_m2=pas.area_piston_side_m2,
        area_p2_m2=pas.area_rod_side_m2,
        volume_p10_m3=pas.gas_volume_m3,
        volume_p20_m3=pas.rod_side_volume_m3,
        kappa=pas.polytropic_index,
        active_enabled=act.enabled,
        area_a1_m2=area,
        area_a2_m2=area,
        volume_a10_m3=dim.chamber_volume_m3,
        volume_a20_m3=dim.chamber_volume_m3,
        beta_Pa=sup.oil_bulk_modulus_Pa,
        internal_leakage_m3_s_Pa=config.valve.internal_leakage_m3_s_Pa,
        external_leakage_m3_s_Pa=config.valve.external_leakage_m3_s_Pa,
        orifice_gain=orifice_gain(config),
        spool_max_m=config.valve.spool_max_m,
        orifice_transition_Pa=sim.orifice_transition_Pa,
        tank_Pa=sup.tank_pressure_Pa,
        balance_enabled=config.balance_valve.enabled,
        balance_crack_Pa=config.balance_valve.crack_ratio * holding_pressure,
        supply_reference_Pa=sup.pressure_Pa,
        pump_flow_max_m3_s=pump_max,
        swashplate_gain_per_Pa=sup.swashplate_gain_per_Pa,
        line_volume_m3=sup.line_volume_m3,
        relief_Pa=sup.relief_pressure_Pa,
        relief_gain_m3_s_Pa=pump_max / sup.relief_overpressure_Pa,
        loss_time_s=math.inf if sup.loss_time_s is None else sup.loss_time_s,
        drain_gain_m3_s_Pa=1.0 / (line_beta_over_v * sup.loss_drain_time_s),
        fallback_fitted=pas.enabled,
        monitor_trip_Pa=sup.monitor_trip_ratio * sup.pressure_Pa,
        bypass_gain=dim.q_max_m3_s / orifice_shape(sup.bypass_pressure_drop_Pa,
                                                   sim.orifice_transition_Pa),
        bypass_opening_time_s=sup.bypass_opening_time_s,
        kp=gains.kp,
        engagement_time_s=engagement_time_s,
        rope_weight_estimate_kg_m=rope_weight_estimate(config),
        force_reference_rate=gains.force_reference_rate,
        integral_leak_rate=gains.integral_leak_rate,
        spool_offset_m=0.0,
        sheave_force_N=0.0,
        cable_held=False,
        unstable_force_N=sim.unstable_force_ratio * f_c0,
        event_interval_s=sim.event_interval_s,
        payout_max_m=(math.inf if config.winch.stop_length_m is None
                      else abs(config.winch.stop_length_m - cable.length_m)),
        winch_ramp_s=config.winch.ramp_s,
        velocity_feedforward_gain=gains.velocity_feedforward_gain,
        prediction_horizon_s=sensor.delay_s if config.controller.delay_compensation else 0.0,
        sensor_delay_s=sensor.delay_s,
        highpass_omega_rad_s=(0.0 if sensor.highpass_period_s is None
                              else 2.0 * math.pi / sensor.highpass_period_s),
        spool_omega_rad_s=(0.0 if config.valve.spool_frequency_hz is None
                           else 2.0 * math.pi * config.valve.spool_frequency_hz),
        spool_damping_ratio=config.valve.spool_damping_ratio,
    ))


def replaced(params: np.ndarray, **changes: float | bool) -> np.ndarray:
    """A copy of a parameter record (shape (1,)) with some fields changed (names checked)."""
    unknown = [name for name in changes if name not in PARAMETERS]
    if unknown:
        raise ValueError(f"no plant parameter named {unknown}")
    copy = params.copy()
    for name, value in changes.items():
        copy[name] = value
    return copy


def initial_state(config: Config, equilibrium: Equilibrium,
                  engagement_time_s: float = 0.0) -> np.ndarray:
    """The static equilibrium as one :data:`STATES` record (shape (1,)): energy integrators at
    0, the dynamic spool at its equilibrium opening; the tension feedback engaged unless an
    engagement phase (``engagement_time_s`` > 0) comes first, whose running mean starts at the
    first sample F_c(0) (the static force of the equilibrium); engaged from t = 0, the tracked
    static force starts at the value the controller believes."""
    x0 = STATES.zeros()
    averaging = engagement_time_s > 0.0
    x0["tension_engaged"] = 0.0 if averaging else 1.0
    x0["x_p"] = equilibrium.piston_m
    x0["p_a1"], x0["p_a2"] = equilibrium.p_a1_Pa, equilibrium.p_a2_Pa
    x0["p_p1"], x0["p_p2"] = equilibrium.p_p1_Pa, equilibrium.p_p2_Pa
    x0["p_s"] = equilibrium.supply_Pa
    x0["force_estimate_N"] = (static_cable_force(config) if averaging
                              else controller_static_force(config))
    x0["x_v"] = equilibrium.spool_m
    return x0


def state_scales(params: np.ndarray) -> np.ndarray:
    """Typical magnitude of every state (float vector in :data:`STATES` order), for the
    reference path's absolute tolerances."""
    p = params[0]
    scale = STATES.zeros()
    scale[0] = tuple(1.0 for _ in STATES.names)
    pressure = max(p["supply_reference_Pa"], PA_PER_BAR)  # at least 1 bar
    for name in ("p_a1", "p_a2", "p_s", "p_p1", "p_p2"):
        scale[name] = pressure
    scale["tension_integral_m"] = p["half_stroke_m"]  # a reference shift [m]
    scale["force_estimate_N"] = max(p["static_cable_force_N"], 1.0)
    scale["x_v"] = scale["v_v"] = p["spool_max_m"]
    omega_c = p["highpass_omega_rad_s"]
    if omega_c > 0.0:  # w ~ z / w_c^2 and w' ~ z / w_c for a 1 m heave
        scale["w_hp"], scale["w_hp_dot"] = 1.0 / omega_c ** 2, 1.0 / omega_c
    for flow in ENERGY_FLOWS:
        scale[f"energy_{flow}"] = 1e6
    return STATES.floats(scale).copy()


def present_states(params: np.ndarray) -> np.ndarray:
    """Which states can move (bool vector in :data:`STATES` order): those of an absent heave
    filter or spool dynamics stay constant, and the reference path leaves them out of the
    integration so that they do not dilute solve_ivp's RMS error norm; so does the
    engagement's mode (changed only by its reset)."""
    p = params[0]
    present = np.ones(len(STATES), dtype=bool)
    present[[STATES.index("w_hp"), STATES.index("w_hp_dot")]] = p["highpass_omega_rad_s"] > 0.0
    present[[STATES.index("x_v"), STATES.index("v_v")]] = p["spool_omega_rad_s"] > 0.0
    present[STATES.index("tension_engaged")] = False  # a mode, set by the engagement's reset
    return present
