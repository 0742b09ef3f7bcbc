"""Configuration: the schema, the embedded thesis baseline, TOML loading and validation.

One TOML file describes one system and one run. The embedded baseline
(``hcctrl/baseline.toml``, the thesis's parameter set) supplies every value; a user file
overrides any subset and ``--set section.key=value`` overrides single values. Everything is
validated here, once, into frozen dataclasses. Invalid input raises :class:`ConfigError`
naming the field, the value and what is allowed.

The schema *is* the dataclasses below: each field carries its unit, its meaning and its
allowed range in ``metadata``; :func:`schema` exposes them for validation and for the README's
generated config reference. Values keep the unit named in their key (``pressure_bar``);
SI conversions are properties on the section, so they happen in exactly one place.
"""

from __future__ import annotations

import dataclasses
import difflib
import math
import tomllib
import typing
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any, Iterable, Mapping

from hcctrl.errors import ConfigError
from hcctrl.textfile import read_text
from hcctrl.units import PA_PER_BAR

KP_6DB = "6dB"  # controller.kp keyword: the 6 dB gain of (6.37)
MIN_CABLE_LENGTH_M = 1.0  # shortest cable configured or hauled in to (K_c = EA/L grows without bound)
MIN_WINDOW_SAMPLES = 4  # output samples the analysis window needs (std, spectrum)
MAX_RUN_S = 86400.0  # longest simulated time of a run, a lowering's included: a day [s]
# the operability criteria of [criteria], judged by sim.judge (each a utilisation value / limit)
CRITERIA = ("min_tension", "max_tension", "stroke", "spool", "load_heave", "stable")


def key(
    unit: str,
    doc: str,
    *,
    gt: float | None = None,
    ge: float | None = None,
    lt: float | None = None,
    le: float | None = None,
    choices: tuple[str, ...] | None = None,
    optional: bool = False,
) -> Any:
    """Declare a config key: its unit, meaning and allowed range (a dataclass field)."""
    meta = dict(unit=unit, doc=doc, gt=gt, ge=ge, lt=lt, le=le, choices=choices, optional=optional)
    if optional:
        return field(default=None, metadata=meta)
    return field(metadata=meta)


# --------------------------------------------------------------------------------------------
# Sections
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True, kw_only=True)
class SeaConfig:
    """Sea state (thesis chapter 2)."""

    kind: str = key("", "regular waves (2.1) or a long-crested irregular sea (2.9-2.11)",
                    choices=("regular", "irregular"))
    spectrum: str = key("", "wave spectrum for irregular seas: mpm = Modified Pierson-Moskowitz "
                        "/ ISSC (2.6-2.7) in hs_m, t1_s; pm = Pierson-Moskowitz in hs_m, tp_s; "
                        "jonswap = DNV-RP-C205 in hs_m, tp_s, gamma; torsethaugen = double peak "
                        "in hs_m, tp_s", choices=("mpm", "pm", "jonswap", "torsethaugen"))
    hs_m: float = key("m", "significant wave height H_1/3", gt=0.0, le=30.0)
    # wave periods >= 1 s: below, a spectrum's energy lies beyond the frequencies the vessel
    # and the design integrate over (m0 = 0: the robust design divided by zero)
    t1_s: float = key("s", "mean wave period T1 = 2 pi m0/m1 (2.4), used by mpm", ge=1.0, le=40.0)
    tp_s: float | None = key("s", "peak period T_p, required by pm, jonswap and torsethaugen",
                             ge=1.0, le=40.0, optional=True)
    torsethaugen_variant: str = key("", "Torsethaugen model: 2004 = Torsethaugen & Haver "
                                    "simplified form of DNV-RP-C205 3.5.7; 1996 = Torsethaugen "
                                    "(1996), as in Perez and MSS", choices=("2004", "1996"))
    gamma: float | None = key("", "JONSWAP peak enhancement; absent = the DNV-RP-C205 rule",
                              ge=1.0, le=10.0, optional=True)
    period_s: float = key("s", "regular-wave period", ge=1.0, le=40.0)
    amplitude_m: float = key("m", "regular-wave amplitude", gt=0.0, le=20.0)
    heading_deg: float = key("deg", "wave propagation direction relative to the bow "
                             "(x axis), 180 = head seas", ge=-360.0, le=360.0)
    components: int = key("", "number of wave components N in (2.9)", ge=1, le=100000)
    seed: int = key("", "seed of the random phases and bin frequencies", ge=0)
    omega_min_rad_s: float = key("rad/s", "lower end of the realisation frequency range", gt=0.0)
    omega_max_rad_s: float = key("rad/s", "upper end of the realisation frequency range", gt=0.0)


@dataclass(frozen=True, kw_only=True)
class VesselConfig:
    """Vessel motion (thesis chapter 3)."""

    motion: str = key("", "rao: sea state through the vessel RAO; prescribed: regular heave of "
                      "heave_amplitude_m at sea.period_s; file: replay a measured motion log",
                      choices=("rao", "prescribed", "file"))
    rao: str = key("", "closed-form, or a path to an RAO table (CSV or WAMIT .4)")
    rao_interpolation: str = key("", "interpolation of an RAO table between its rows: "
                                 "amplitude-phase (amplitude and unwrapped phase, linear) or "
                                 "re-im (real and imaginary parts, linear; shortens the "
                                 "amplitude where the phase turns fast)",
                                 choices=("amplitude-phase", "re-im"))
    heave_amplitude_m: float = key("m", "prescribed regular heave amplitude", ge=0.0, le=20.0)
    file: str | None = key("", "motion log to replay (CSV: time_s, heave_m [, roll_rad, "
                           "pitch_rad]), required by motion = file", optional=True)
    length_m: float = key("m", "length between perpendiculars of the closed-form RAO vessel",
                          gt=0.0, le=500.0)
    beam_m: float = key("m", "beam of the closed-form RAO vessel", gt=0.0, le=100.0)
    draft_m: float = key("m", "draft of the closed-form RAO vessel", gt=0.0, le=40.0)
    block_coefficient: float = key("", "block coefficient C_b of the closed-form RAO vessel",
                                   gt=0.0, le=1.0)
    wamit_length_m: float = key("m", "WAMIT unit length ULEN of a .4 RAO file (rotations there "
                                "are given per A/ULEN)", gt=0.0)
    wamit_iperout: int = key("", "WAMIT IPEROUT of a .4 RAO file: what its first column holds, "
                             "1 = wave period [s] (WAMIT's default), 2 = angular frequency "
                             "[rad/s], 3 = frequency [Hz]", ge=1, le=3)


@dataclass(frozen=True, kw_only=True)
class CraneTipConfig:
    """Crane tip position in the vessel frame (x forward, y to port)."""

    x_m: float = key("m", "crane tip x, forward of the motion reference point", ge=-500.0, le=500.0)
    y_m: float = key("m", "crane tip y, to port of the motion reference point", ge=-100.0, le=100.0)


@dataclass(frozen=True, kw_only=True)
class LoadConfig:
    """Submerged load (6.4-6.5, table 6.2)."""

    # upper bounds far beyond any crane's lift (100 000 t) or rope (EA 1e12 N): physical
    # nonsense such as 1e300 kg ended the design in a singular-matrix traceback
    mass_kg: float = key("kg", "load mass M_lo", gt=0.0, le=1e8)
    volume_m3: float = key("m3", "displaced volume V_disp", ge=0.0)
    water_density_kg_m3: float = key("kg/m3", "sea water density rho", gt=900.0, lt=1100.0)
    drag_coefficient: float = key("", "drag coefficient C_d in (6.5)", ge=0.0, le=10.0)
    projected_area_m2: float = key("m2", "projected area A_p in (6.5)", ge=0.0)
    added_mass_kg: float = key("kg", "hydrodynamic added mass A_lo", ge=0.0, le=1e8)


@dataclass(frozen=True, kw_only=True)
class CableConfig:
    """Lifting wire (6.2-6.3)."""

    length_m: float = key("m", "unstretched cable length L at the start of the run",
                          ge=MIN_CABLE_LENGTH_M,
                          le=10000.0)
    ea_N: float = key("N", "axial stiffness E*A0", gt=0.0, le=1e12)
    mass_per_length_kg_m: float = key("kg/m", "cable mass per length (0 ignores cable mass, as "
                                      "the thesis does for resonance)", ge=0.0)
    submerged_mass_per_length_kg_m: float | None = key(
        "kg/m", "the rope's submerged weight per length, in kg/m as the makers' tables give it "
        "(its mass less the displaced water; negative for a rope lighter than water); absent = "
        "mass_per_length_kg_m (no buoyancy)", ge=-100.0, le=1000.0, optional=True)
    weight_uncertainty: float = key("", "relative error of the rope's submerged weight that the "
                                    "tension design tolerates: during payout the static-force "
                                    "estimate follows the configured weight, so the error "
                                    "grows as a ramp", ge=0.0, lt=1.0)

    @property
    def submerged_weight_kg_m(self) -> float:
        """Submerged weight per length [kg/m] (the static force's rope term)."""
        return (self.mass_per_length_kg_m if self.submerged_mass_per_length_kg_m is None
                else self.submerged_mass_per_length_kg_m)


@dataclass(frozen=True, kw_only=True)
class WinchConfig:
    """Winch (cable payout)."""

    speed_m_s: float = key("m/s", "payout speed, positive lowers the load", ge=-5.0, le=5.0)
    stop_length_m: float | None = key("m", "the winch stops when the cable reaches this length; "
                                      "absent = it runs to the end of the run",
                                      ge=MIN_CABLE_LENGTH_M,
                                      le=10000.0, optional=True)
    ramp_s: float = key("s", "the winch speed rises from rest to speed_m_s over this time "
                        "(raised cosine), and falls back to rest before stop_length_m "
                        "(0: a speed step)",
                        ge=0.0, le=600.0)


@dataclass(frozen=True, kw_only=True)
class SupplyConfig:
    """Hydraulic supply (section 6.9) and oil."""

    pressure_bar: float = key("bar", "supply pressure p_s (reference of the swashplate loop)",
                              gt=0.0, le=1000.0)
    tank_pressure_bar: float = key("bar", "return (tank) gauge pressure", ge=0.0, le=50.0)
    # >= 1 MPa: mineral oil is about 1.4e9 Pa, still above 1e8 Pa with much entrained air;
    # near zero the servo's pole search found no bracket (a ValueError traceback)
    oil_bulk_modulus_Pa: float = key("Pa", "oil bulk modulus beta", ge=1e6)
    oil_density_kg_m3: float = key("kg/m3", "oil density", gt=0.0, le=2000.0)
    loss_time_s: float | None = key("s", "time of a loss-of-supply-pressure event; absent = none",
                                    ge=0.0, optional=True)
    pump_flow_ratio: float = key("", "maximum pump flow (full swashplate) over the valve's Q_max "
                                 "of (6.21)", gt=1.0, le=10.0)
    swashplate_gain_per_bar: float = key("1/bar", "proportional swashplate controller: fraction "
                                         "of full displacement per bar below the reference "
                                         "(section 6.9)", gt=0.0, le=10.0)
    line_volume_m3: float = key("m3", "oil volume of the supply line between pump and valve",
                                gt=0.0)
    relief_pressure_bar: float = key("bar", "relief valve crack pressure", gt=0.0, le=1500.0)
    relief_overpressure_bar: float = key("bar", "overpressure above crack at which the relief "
                                         "valve passes the full pump flow", gt=0.0, le=200.0)
    loss_drain_time_s: float = key("s", "time constant of the supply-line collapse to tank after "
                                   "the loss of supply pressure", gt=0.0, le=60.0)
    monitor_trip_ratio: float = key("", "supply-pressure monitor: with the passive cylinder "
                                    "present, the fallback to passive compensation trips when "
                                    "p_s falls below this fraction of the reference",
                                    gt=0.0, lt=1.0)
    bypass_pressure_drop_bar: float = key("bar", "fallback bypass (float-centre) valve, fully "
                                          "open: pressure drop from an active chamber to tank "
                                          "at the design flow Q_max = A_p v_p,max of (6.21)",
                                          gt=0.0, le=350.0)
    bypass_opening_time_s: float = key("s", "time constant of the bypass opening (and the servo "
                                       "spool closing) after the monitor trips", gt=0.0,
                                       le=10.0)

    @property
    def pressure_Pa(self) -> float:
        """Supply pressure p_s [Pa]."""
        return self.pressure_bar * PA_PER_BAR

    @property
    def tank_pressure_Pa(self) -> float:
        """Tank gauge pressure [Pa]."""
        return self.tank_pressure_bar * PA_PER_BAR

    @property
    def swashplate_gain_per_Pa(self) -> float:
        """Swashplate controller gain [1/Pa]."""
        return self.swashplate_gain_per_bar / PA_PER_BAR

    @property
    def relief_pressure_Pa(self) -> float:
        """Relief valve crack pressure [Pa]."""
        return self.relief_pressure_bar * PA_PER_BAR

    @property
    def relief_overpressure_Pa(self) -> float:
        """Overpressure above crack at which the relief valve is fully open [Pa]."""
        return self.relief_overpressure_bar * PA_PER_BAR

    @property
    def bypass_pressure_drop_Pa(self) -> float:
        """Fallback bypass valve pressure drop at the design flow [Pa]."""
        return self.bypass_pressure_drop_bar * PA_PER_BAR


@dataclass(frozen=True, kw_only=True)
class ActiveConfig:
    """Active (servo-valve controlled) cylinder and its dimensioning requirements (6.17-6.24)."""

    enabled: bool = key("", "active cylinder present")
    max_force_N: float = key("N", "design force F_max in (6.17)", gt=0.0)
    efficiency: float = key("", "mechanical-hydraulic efficiency eta_mh in (6.17)", gt=0.0, le=1.0)
    load_pressure_ratio: float = key("", "design load pressure p_L / p_s (2/3 for maximum "
                                     "valve power, (6.20))", gt=0.0, lt=1.0)
    stroke_m: float = key("m", "total piston stroke (x_p in +-stroke/2)", gt=0.0, le=50.0)
    dead_volume_m3: float = key("m3", "oil volume per chamber at the stroke end", gt=0.0)
    moving_mass_kg: float = key("kg", "sheave and pistons m_t", gt=0.0)
    damping_ratio: float = key("", "hydraulic damping ratio zeta_h, sets B by (6.8)", gt=0.0,
                               le=2.0)
    piston_speed_max_m_s: float = key("m/s", "required piston speed v_p,max in (6.21)", gt=0.0,
                                      le=20.0)


@dataclass(frozen=True, kw_only=True)
class ValveConfig:
    """Four-way servo valve (6.18, 6.22-6.24) and cylinder leakage (6.25-6.26)."""

    spool_max_m: float = key("m", "maximum spool displacement x_v,max", gt=0.0, le=0.1)
    discharge_coefficient: float = key("", "orifice discharge coefficient C_d", gt=0.0, le=1.0)
    internal_leakage_m3_s_Pa: float = key("m3/(s Pa)", "internal leakage C_im", ge=0.0)
    external_leakage_m3_s_Pa: float = key("m3/(s Pa)", "external leakage C_em", ge=0.0)
    spool_frequency_hz: float | None = key("Hz", "natural frequency of the second-order spool "
                                           "dynamics x_v'' = w_s^2 (x_v,cmd - x_v) - 2 zeta_s "
                                           "w_s x_v'; absent = the spool follows its command "
                                           "instantly", ge=0.01, le=1000.0, optional=True)
    spool_damping_ratio: float = key("", "damping ratio zeta_s of the spool dynamics (used with "
                                     "spool_frequency_hz)", gt=0.0, le=5.0)


@dataclass(frozen=True, kw_only=True)
class PassiveConfig:
    """Passive pneumatic cylinder (6.14-6.16)."""

    enabled: bool = key("", "passive cylinder present")
    area_piston_side_m2: float = key("m2", "gas-side piston area A_P1", gt=0.0)
    area_rod_side_m2: float = key("m2", "rod-side annulus area A_P2", ge=0.0)
    gas_volume_m3: float = key("m3", "gas volume at mid-stroke; its pressure is set to balance "
                               "the static load", gt=0.0)
    rod_side_volume_m3: float = key("m3", "rod-side air volume at mid-stroke", gt=0.0)
    rod_side_pressure_bar: float = key("bar", "rod-side absolute air pressure at mid-stroke",
                                       gt=0.0)
    polytropic_index: float = key("", "polytropic exponent kappa", ge=1.0, le=1.67)
    air_bulk_modulus_Pa: float = key("Pa", "beta of air for the damping coefficient (6.8)", gt=0.0)

    @property
    def rod_side_pressure_Pa(self) -> float:
        """Rod-side absolute pressure [Pa]."""
        return self.rod_side_pressure_bar * PA_PER_BAR


@dataclass(frozen=True, kw_only=True)
class FrictionConfig:
    """Cylinder Coulomb friction (section 6.3)."""

    coulomb_N: float = key("N", "total Coulomb friction force F_cou", ge=0.0)
    stick_velocity_m_s: float = key("m/s", "Karnopp stick band: below this piston speed the "
                                    "friction holds the sheave if it can", gt=0.0, le=0.1)
    stick_time_constant_s: float = key("s", "decay time of the residual velocity inside the "
                                       "stick band", gt=0.0, le=1.0)


@dataclass(frozen=True, kw_only=True)
class BalanceValveConfig:
    """Counterbalance valve on the load-holding chamber (section 6.8.2)."""

    enabled: bool = key("", "balance valve fitted")
    crack_ratio: float = key("", "crack pressure as a multiple of the static load pressure "
                             "(1.3 Kjolle, 5 Brautaset)", gt=1.0, le=10.0)


@dataclass(frozen=True, kw_only=True)
class ControllerConfig:
    """Compensator control laws (sections 6.5.2 and 6.7)."""

    kp: float | str = key("m/m", "proportional gain K_p in x_v = K_p (x_d - x_p), or \"6dB\" for "
                          "a 6 dB gain margin: (6.37), or computed numerically when "
                          "valve.spool_frequency_hz is set", gt=0.0, choices=(KP_6DB,))
    tension_integral_gain: float = key("m/(N s)", "integral cable-tension feedback on x_d", ge=0.0)
    tension_proportional_gain: float = key("m/N", "proportional cable-tension feedback on x_d",
                                           ge=0.0)
    force_reference_time_s: float | None = key("s", "drift remedy of the tension feedback: time "
                                               "constant T_f of the low-pass that tracks the "
                                               "static cable force F_c0 the force error is "
                                               "taken from; absent = the tension design's "
                                               "recommended T_f", gt=0.0, le=1e5,
                                               optional=True)
    integral_leak_time_s: float | None = key("s", "drift remedy of the tension feedback: leak "
                                             "time constant T_a of the force-error integral "
                                             "(slow anchor of the mean piston to mid-stroke); "
                                             "absent = the tension design's recommended T_a",
                                             gt=0.0, le=1e5, optional=True)
    static_force_estimate: str = key("", "where the static force F^_c0 the tension feedback "
                                     "subtracts comes from: measured = the running mean of the "
                                     "measured cable force, on which the tension feedback runs "
                                     "from t = 0, until it engages after engagement_average_s "
                                     "(bumpless); load-mass = "
                                     "from load_mass_estimate_kg, with load_mass_uncertainty "
                                     "its tolerated error", choices=("measured", "load-mass"))
    engagement_average_s: float = key("s", "averaging time of the measured static force "
                                      "before the tension feedback engages", gt=0.0,
                                      le=3600.0)
    load_drift_limit_m: float = key("m", "largest slow excursion of the load after engagement "
                                    "or a static-force error that the tension design accepts "
                                    "(drift criterion; a landing tolerance)", gt=0.0, le=10.0)
    load_mass_uncertainty: float = key("", "relative load-mass error the recommended tension "
                                       "gains must tolerate with static_force_estimate = "
                                       "load-mass (drift criterion); 0 = an exact static "
                                       "force, as the thesis assumes", ge=0.0, lt=1.0)
    load_mass_estimate_kg: float | None = key("kg", "the load mass the controller believes "
                                              "(its initial static force F_c0); absent = the "
                                              "true load.mass_kg", gt=0.0, optional=True)
    rope_weight_estimate_kg_m: float | None = key(
        "kg/m", "the rope's submerged weight per length the controller believes (the rope "
        "term of its static force and of its set point during payout, F^_c0(L) = F^_c0 + w^ g "
        "payout); a value other than the true cable.submerged_mass_per_length_kg_m puts a "
        "rope-weight error into the plant (to verify cable.weight_uncertainty); absent = the "
        "true weight", ge=-100.0, le=1000.0, optional=True)
    velocity_feedforward: bool = key("", "add K_v x_d' to the spool command, K_v = A_p/K_q (the "
                                     "inverse of the servo's velocity gain (6.33)); x_d' is the "
                                     "velocity of the motion part -z_meas/2 of the reference")
    stretch_feedforward: bool = key("", "raise the sheave by half the cable's elastic stretch "
                                    "under the set point's drag and inertia along the winch's "
                                    "payout, x_ff = dF L / (2 EA): the load follows the payout "
                                    "path through the winch's start and stop instead of sinking "
                                    "(or rising) by dF L / EA")
    delay_compensation: bool = key("", "predict the measured heave sensor.delay_s ahead by its "
                                   "first-order Taylor series z_meas + tau z_meas' (the MRU's "
                                   "heave velocity); amplifies the sensor noise")


@dataclass(frozen=True, kw_only=True)
class UncertaintyConfig:
    """Parameter ranges of the robust design (``hcctrl design --robust``, issue 10)."""

    oil_bulk_modulus_min_Pa: float = key("Pa", "lowest effective oil bulk modulus (entrained "
                                         "air: 0.3 GPa or less, Merritt 1967 ch. 2)", gt=0.0)
    oil_bulk_modulus_max_Pa: float = key("Pa", "highest effective oil bulk modulus (air-free "
                                         "mineral oil ~1.4-1.6 GPa)", gt=0.0)
    load_mass_min_kg: float = key("kg", "lightest load mass", gt=0.0)
    load_mass_max_kg: float = key("kg", "heaviest load mass", gt=0.0)
    moving_mass_min_kg: float = key("kg", "lightest moving mass m_t", gt=0.0)
    moving_mass_max_kg: float = key("kg", "heaviest moving mass m_t", gt=0.0)
    dead_volume_min_m3: float = key("m3", "smallest dead volume per chamber", gt=0.0)
    dead_volume_max_m3: float = key("m3", "largest dead volume per chamber (hoses, manifold)",
                                    gt=0.0)
    damping_ratio_min: float = key("", "lowest hydraulic damping ratio zeta_h (typical "
                                   "0.05-0.2 for valve-controlled cylinders, Jelali & Kroll "
                                   "2003)", gt=0.0, le=1.0)
    damping_ratio_max: float = key("", "highest hydraulic damping ratio zeta_h", gt=0.0, le=1.0)
    cable_length_min_m: float = key("m", "shortest cable length of the operation",
                                    ge=MIN_CABLE_LENGTH_M,
                                    le=10000.0)
    cable_length_max_m: float = key("m", "longest cable length of the operation",
                                    ge=MIN_CABLE_LENGTH_M,
                                    le=10000.0)


@dataclass(frozen=True, kw_only=True)
class LoweringConfig:
    """A whole deployment of ``hcctrl lower``: payout from start to end length, then a hold."""

    start_length_m: float = key("m", "unstretched cable length at the start of the lowering",
                                ge=MIN_CABLE_LENGTH_M, le=10000.0)
    end_length_m: float = key("m", "cable length at which the winch stops (>= start_length_m)",
                              ge=MIN_CABLE_LENGTH_M, le=10000.0)
    speed_m_s: float = key("m/s", "winch payout speed during the lowering (0: hold only)",
                           ge=0.0, le=5.0)
    hold_s: float = key("s", "time held at end_length_m after the winch stops", ge=0.0,
                        le=MAX_RUN_S)
    window_m: float = key("m", "cable-length window of the per-window results", gt=0.0)
    fixed_length_m: float | None = key("m", "--gains fixed uses the scheduled tension gains of "
                                       "this length; absent = end_length_m",
                                       ge=MIN_CABLE_LENGTH_M,
                                       le=10000.0, optional=True)


@dataclass(frozen=True, kw_only=True)
class SensorConfig:
    """Motion reference unit (MRU) that measures the crane-tip heave for the controller.

    The controller sees z_meas(t) = H_hp[z_tip](t - tau) + n(t); attenuation is judged on the
    true motion.
    """

    delay_s: float = key("s", "delay tau of the heave measurement", ge=0.0, le=2.0)
    noise_std_m: float = key("m", "std of the white measurement noise n on the heave, sampled "
                             "every sample_time_s and cubic-spline interpolated", ge=0.0, le=10.0)
    highpass_period_s: float | None = key("s", "corner period T_c of the MRU heave filter, a "
                                          "second-order Butterworth high-pass s^2/(s^2 + sqrt(2) "
                                          "w_c s + w_c^2), w_c = 2 pi/T_c; absent = no filter",
                                          gt=0.0, le=10000.0, optional=True)
    sample_time_s: float = key("s", "MRU output interval (the noise sample time)", gt=0.0,
                               le=1.0)
    seed: int = key("", "seed of the measurement-noise realisation", ge=0)


@dataclass(frozen=True, kw_only=True)
class SimConfig:
    """Nonlinear verification run."""

    duration_s: float = key("s", "simulated time", gt=0.0, le=MAX_RUN_S)
    dt_s: float = key("s", "fixed integration step", gt=0.0, le=0.05)
    ramp_s: float = key("s", "ramp-in time of the wave motion", ge=0.0)
    transient_s: float = key("s", "start of the analysis window (after the ramp-in transient)",
                             ge=0.0)
    output_rate_hz: float = key("Hz", "rate of the stored time series", gt=0.0, le=1000.0)
    integrator: str = key("", "fixed: fast fixed-step path; reference: solve_ivp at tight "
                          "tolerance", choices=("fixed", "reference"))
    reference_rtol: float = key("", "relative tolerance of the solve_ivp reference path",
                                gt=0.0, le=1e-2)
    end_stop_stiffness_N_m: float = key("N/m", "contact stiffness of the piston end stops",
                                        gt=0.0)
    end_stop_damping_ratio: float = key("", "damping ratio of the end-stop contact with the "
                                        "sheave mass", ge=0.0, le=5.0)
    orifice_transition_bar: float = key("bar", "pressure drop below which the orifice law "
                                        "(6.18) turns laminar (numerical regularisation)",
                                        gt=0.0, le=50.0)
    unstable_force_ratio: float = key("", "cable force above this multiple of the static force "
                                      "is reported as an \"unstable\" event", gt=1.0)
    event_interval_s: float = key("s", "minimum time between two reported events of one kind",
                                  ge=0.0)

    @property
    def orifice_transition_Pa(self) -> float:
        """Pressure drop below which the orifice law is linearised [Pa]."""
        return self.orifice_transition_bar * PA_PER_BAR


@dataclass(frozen=True, kw_only=True)
class CriteriaConfig:
    """How a run is judged (:mod:`sim.judge`): its stability and the operability criteria that
    ``hcctrl sweep``, ``hcctrl simulate``, ``hcctrl lower`` and the report's verdict apply; a
    run is operable when every criterion holds."""

    min_tension_ratio: float = key("", "no slack: minimum cable force >= this fraction of the "
                                   "static force (0.1 = the DNV-RP-H103 (2011) 3.4.2 slack sling "
                                   "criterion, dynamic force drop <= 0.9 static)", ge=0.0, lt=1.0)
    safe_working_load_N: float | None = key("N", "safe working load SWL of the lifting "
                                            "system; absent = the static cable force of this lift",
                                            gt=0.0, optional=True)
    dynamic_amplification_factor: float = key("", "maximum cable force <= SWL times this factor "
                                              "(1.3 = the DNV offshore-lift DAF for static hook "
                                              "loads up to 100 t)", ge=1.0, le=5.0)
    stroke_margin: float = key("", "share of the piston stroke kept in reserve: stroke used "
                               "<= (1 - margin) of the stroke, and no end-stop hit", ge=0.0,
                               lt=1.0)
    spool_margin: float = key("", "share of the spool travel kept in reserve: max |x_v| <= "
                              "(1 - margin) x_v,max", ge=0.0, lt=1.0)
    load_heave_limit_m: float = key("m", "residual significant load heave 4 sigma(z_lo - trend) "
                                    "<= this (a project value: the landing or positioning "
                                    "tolerance of the lift)", gt=0.0, le=20.0)
    growth_limit: float = key("", "unstable when the cable-force oscillation about its set "
                              "point grows: sigma over the last third of a window above this "
                              "times sigma over the first third (fig. 6.15, 6.20; loose: the "
                              "variance of an irregular sea fluctuates between thirds, x1.6 "
                              "on a stable 500 m run over 120 s)", gt=1.0, le=100.0)
    mode_growth_limit: float = key("", "the same growth limit while the cable-load mode is "
                                   "excited (a resonance still building up); at most "
                                   "growth_limit", gt=1.0, le=100.0)
    growth_floor_ratio: float = key("", "without an excited cable-load mode, an oscillation "
                                    "whose sigma over the last third stays below this share of "
                                    "the static force F_c0 is not judged for growth (the ratio "
                                    "of two small standard deviations of an irregular sea is "
                                    "noise)", ge=0.0, lt=1.0)
    mode_share_limit: float = key("", "the cable-load mode is excited when the band "
                                  "omega_c/1.15 .. 1.15 omega_c (6.3) carries more than this "
                                  "share of the load-velocity variance ...", gt=0.0, lt=1.0)
    mode_velocity_ratio: float = key("", "... and its RMS load velocity exceeds this times the "
                                     "RMS crane-tip velocity (fig. 6.13, 6.15)", ge=0.0,
                                     le=10.0)
    spool_saturation_limit: float = key("", "unstable when the spool is at its limit for more "
                                        "than this share of a window: the valve no longer "
                                        "follows the loop (an unstable force loop settles into "
                                        "such a saturated limit cycle instead of growing)",
                                        ge=0.0, le=1.0)
    energy_error_limit: float = key("", "relative closure error of a run's energy audit above "
                                    "which its results are not trusted (a sound run closes to "
                                    "1e-6 or better)", gt=0.0, lt=1.0)
    binding_utilisation: float = key("", "the report lists a limit as binding when it is used "
                                     "to this share of what it allows: a dimensioning check's "
                                     "required / available, a criterion's utilisation",
                                     gt=0.0, le=1.0)


SECTIONS: dict[str, type] = {
    "sea": SeaConfig,
    "vessel": VesselConfig,
    "crane_tip": CraneTipConfig,
    "load": LoadConfig,
    "cable": CableConfig,
    "winch": WinchConfig,
    "supply": SupplyConfig,
    "active": ActiveConfig,
    "valve": ValveConfig,
    "passive": PassiveConfig,
    "friction": FrictionConfig,
    "balance_valve": BalanceValveConfig,
    "controller": ControllerConfig,
    "lowering": LoweringConfig,
    "uncertainty": UncertaintyConfig,
    "sensor": SensorConfig,
    "criteria": CriteriaConfig,
    "sim": SimConfig,
}


@dataclass(frozen=True, kw_only=True)
class Config:
    """A validated configuration: one system and one run."""

    sea: SeaConfig
    vessel: VesselConfig
    crane_tip: CraneTipConfig
    load: LoadConfig
    cable: CableConfig
    winch: WinchConfig
    supply: SupplyConfig
    active: ActiveConfig
    valve: ValveConfig
    passive: PassiveConfig
    friction: FrictionConfig
    balance_valve: BalanceValveConfig
    controller: ControllerConfig
    lowering: LoweringConfig
    uncertainty: UncertaintyConfig
    sensor: SensorConfig
    criteria: CriteriaConfig
    sim: SimConfig
    source: str = field(default="<embedded baseline>", compare=False)

    def to_dict(self) -> dict[str, dict[str, Any]]:
        """Nested plain dict ``{section: {key: value}}``; absent optional keys are omitted."""
        out: dict[str, dict[str, Any]] = {}
        for name in SECTIONS:
            sec = getattr(self, name)
            out[name] = {f.name: getattr(sec, f.name) for f in dataclasses.fields(sec)
                         if getattr(sec, f.name) is not None}
        return out

    def replace(self, **overrides: Any) -> "Config":
        """A new validated config with dotted overrides, e.g. ``replace(**{"cable.length_m": 100})``.

        Raises
        ------
        ConfigError
            If an override names no key of the schema, has a value the key does not allow, or
            breaks a rule across keys.
        """
        # Only the overridden values are checked (the others were when this config was
        # built), then the rules across keys: a replace costs the keys it sets, which matters
        # where a design or a sweep replaces a few keys at hundreds of points.
        changed: dict[str, dict[str, Any]] = {}
        for dotted, value in overrides.items():
            section, name = _split_dotted(dotted)
            if section not in SECTIONS:
                raise ConfigError(section, "<section>", "unknown section" + _suggest(section, SECTIONS))
            if name not in _SPECS[section]:
                raise ConfigError(dotted, value, "unknown key" + _suggest(name, _SPECS[section]))
            changed.setdefault(section, {})[name] = _check_value(_SPECS[section][name], value)
        config = dataclasses.replace(self, **{
            section: dataclasses.replace(getattr(self, section), **values)
            for section, values in changed.items()})
        _check_consistency(config)
        return config


# --------------------------------------------------------------------------------------------
# Schema access
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True, kw_only=True)
class KeySpec:
    """One config key as the schema declares it."""

    section: str
    name: str
    type: str  # "float", "int", "bool", "str", or "float|str"
    unit: str
    doc: str
    optional: bool
    gt: float | None
    ge: float | None
    lt: float | None
    le: float | None
    choices: tuple[str, ...] | None

    @property
    def dotted(self) -> str:
        return f"{self.section}.{self.name}"

    def allowed(self) -> str:
        """What this key accepts, in words."""
        parts = []
        if self.type in ("float", "int", "float|str"):
            kind = "an integer" if self.type == "int" else "a finite number"
            bounds = []
            for op, val in (("> ", self.gt), (">= ", self.ge), ("< ", self.lt), ("<= ", self.le)):
                if val is not None:
                    bounds.append(f"{op}{_fmt(val)}")
            parts.append(kind + (" " + " and ".join(bounds) if bounds else ""))
            if self.unit:
                parts[-1] += f" [{self.unit}]"
        if self.choices:
            parts.append("one of " + ", ".join(f'"{c}"' for c in self.choices))
        if self.type == "bool":
            parts.append("true or false")
        if self.type == "str" and not self.choices:
            parts.append("a string")
        return "expected " + " or ".join(parts)


def _fmt(v: float) -> str:
    return f"{v:g}"


def _type_name(annotation: Any) -> str:
    args = set(typing.get_args(annotation)) - {type(None)} or {annotation}
    if args == {float, str}:
        return "float|str"
    (only,) = args
    return {float: "float", int: "int", bool: "bool", str: "str"}[only]


def schema() -> list[KeySpec]:
    """Every config key with its type, unit, meaning and allowed range, in file order."""
    specs = []
    for section, cls in SECTIONS.items():
        hints = typing.get_type_hints(cls)
        for f in dataclasses.fields(cls):
            m = f.metadata
            specs.append(KeySpec(section=section, name=f.name, type=_type_name(hints[f.name]),
                                 unit=m["unit"], doc=m["doc"], optional=m["optional"],
                                 gt=m["gt"], ge=m["ge"], lt=m["lt"], le=m["le"],
                                 choices=m["choices"]))
    return specs


_SPECS: dict[str, dict[str, KeySpec]] = {}
for _spec in schema():
    _SPECS.setdefault(_spec.section, {})[_spec.name] = _spec


# --------------------------------------------------------------------------------------------
# Loading
# --------------------------------------------------------------------------------------------


def baseline_text() -> str:
    """The embedded thesis-baseline config as TOML text."""
    return resources.files("hcctrl").joinpath("baseline.toml").read_text(encoding="utf-8")


def load_config(path: str | Path | None = None, overrides: Iterable[str] = ()) -> Config:
    """Load and validate a configuration.

    Parameters
    ----------
    path : str or Path, optional
        A user TOML file; it overrides any subset of the embedded baseline. Relative file paths
        inside it (``vessel.file``, ``vessel.rao``) are taken relative to its folder.
    overrides : iterable of str
        ``"section.key=value"`` strings (the CLI's ``--set``), applied last. The value is read
        as a TOML value when it parses as one (``3``, ``true``, ``"x"``), else as a bare string.

    Returns
    -------
    Config

    Raises
    ------
    ConfigError
        Unknown section or key, wrong type, NaN/inf, value out of range, inconsistent
        combination, or an unreadable file.
    """
    data = tomllib.loads(baseline_text())
    source = "<embedded baseline>"
    base_dir: Path | None = None
    if path is not None:
        p = Path(path)
        text = read_text(p, "--config", "TOML file")
        try:
            user = tomllib.loads(text)
        except ValueError as exc:  # TOMLDecodeError, or an integer beyond Python's 4300 digits
            raise ConfigError("--config", str(path), f"expected valid TOML ({exc})") from None
        source = str(p)
        base_dir = p.resolve().parent
        _merge(data, user, base_dir)
    for item in overrides:
        section, name, value = _parse_override(item)
        _merge(data, {section: {name: value}}, Path.cwd())
    return _build(data, source)


def _split_dotted(dotted: str) -> tuple[str, str]:
    if dotted.count(".") != 1:
        raise ConfigError("--set", dotted, "expected section.key=value, e.g. cable.length_m=100")
    section, name = dotted.split(".")
    return section, name


def _parse_override(item: str) -> tuple[str, str, Any]:
    if "=" not in item:
        raise ConfigError("--set", item, "expected section.key=value, e.g. cable.length_m=100")
    dotted, raw = item.split("=", 1)
    section, name = _split_dotted(dotted.strip())
    raw = raw.strip()
    try:
        value = tomllib.loads(f"v = {raw}")["v"]
    except tomllib.TOMLDecodeError:
        value = raw
    except ValueError:  # an integer literal beyond Python's int-to-string limit (4300 digits)
        raise ConfigError(dotted.strip(), f"<an integer of {len(raw)} digits>",
                          "expected a number (an integer of at most 4300 digits)") from None
    if isinstance(value, str) and value.lower() in ("nan", "+nan", "-nan", "inf", "+inf", "-inf"):
        value = float(value)
    return section, name, value


_PATH_KEYS = {("vessel", "file"), ("vessel", "rao")}


def _merge(data: dict, user: Mapping, base_dir: Path) -> None:
    for section, table in user.items():
        if section not in SECTIONS:
            raise ConfigError(section, "<section>", "unknown section" + _suggest(section, SECTIONS))
        if not isinstance(table, Mapping):
            raise ConfigError(section, table, "expected a table [" + section + "]")
        for name, value in table.items():
            if name not in _SPECS[section]:
                raise ConfigError(f"{section}.{name}", value,
                                  "unknown key" + _suggest(name, _SPECS[section]))
            if (section, name) in _PATH_KEYS and isinstance(value, str) and value != "closed-form":
                value = str((base_dir / value)) if not Path(value).is_absolute() else value
            data.setdefault(section, {})[name] = value


def _suggest(name: str, valid: Iterable[str]) -> str:
    valid = list(valid)
    close = difflib.get_close_matches(name, valid, n=1)
    if close:
        return f"; did you mean {close[0]!r}?"
    return "; valid: " + ", ".join(valid)


def _check_value(spec: KeySpec, value: Any) -> Any:
    field_name = spec.dotted
    if spec.type == "bool":
        if not isinstance(value, bool):
            raise ConfigError(field_name, value, spec.allowed())
        return value
    if spec.type == "str":
        if spec.choices and isinstance(value, int) and str(value) in spec.choices:
            value = str(value)  # a choice that reads as a number: --set x=1996
        if not isinstance(value, str):
            raise ConfigError(field_name, value, spec.allowed())
        if spec.choices and value not in spec.choices:
            raise ConfigError(field_name, value, spec.allowed() + _suggest(value, spec.choices))
        return value
    if isinstance(value, str):
        if spec.type == "float|str" and spec.choices and value in spec.choices:
            return value
        raise ConfigError(field_name, value, spec.allowed())
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ConfigError(field_name, value, spec.allowed())
    if spec.type == "int":
        if not isinstance(value, int):
            raise ConfigError(field_name, value, spec.allowed())
    else:
        try:
            value = float(value)
        except OverflowError:  # an integer beyond the float range
            raise ConfigError(field_name, _shown(value), spec.allowed() + " (this integer does "
                              "not fit a float, |x| < 1.8e308)") from None
        if not math.isfinite(value):
            raise ConfigError(field_name, value, spec.allowed())
    ok = ((spec.gt is None or value > spec.gt) and (spec.ge is None or value >= spec.ge)
          and (spec.lt is None or value < spec.lt) and (spec.le is None or value <= spec.le))
    if not ok:
        raise ConfigError(field_name, _shown(value), spec.allowed())
    return value


def _shown(value: int | float) -> int | float | str:
    """The value for an error message: a huge integer by its size, not its 400 digits."""
    if isinstance(value, int) and value.bit_length() > 100:
        return f"<an integer of about {int((value.bit_length() - 1) * math.log10(2)) + 1} digits>"
    return value


def _build(data: Mapping, source: str) -> Config:
    sections = {}
    for section, cls in SECTIONS.items():
        table = data.get(section, {})
        values = {}
        for name, spec in _SPECS[section].items():
            if name not in table:
                if spec.optional:
                    continue
                raise ConfigError(spec.dotted, "<missing>", spec.allowed())
            values[name] = _check_value(spec, table[name])
        sections[section] = cls(**values)
    config = Config(**sections, source=source)
    _check_consistency(config)
    return config


def _check_consistency(c: Config) -> None:
    """Rules that involve more than one key."""
    if c.sea.kind == "irregular" and c.sea.spectrum in ("pm", "jonswap", "torsethaugen") \
            and c.sea.tp_s is None:
        raise ConfigError("sea.tp_s", "<missing>",
                          f'required when sea.spectrum = "{c.sea.spectrum}": a peak period > 0 [s]')
    if c.sea.omega_min_rad_s >= c.sea.omega_max_rad_s:
        raise ConfigError("sea.omega_max_rad_s", c.sea.omega_max_rad_s,
                          f"expected > sea.omega_min_rad_s = {c.sea.omega_min_rad_s:g} [rad/s]")
    if c.vessel.motion == "file":
        if c.vessel.file is None:
            raise ConfigError("vessel.file", "<missing>",
                              'required when vessel.motion = "file": a readable CSV motion log')
        _check_readable("vessel.file", c.vessel.file)
    if c.vessel.rao != "closed-form" and c.vessel.motion == "rao":
        _check_readable("vessel.rao", c.vessel.rao)
    if not (c.active.enabled or c.passive.enabled):
        raise ConfigError("active.enabled", False,
                          "at least one of active.enabled and passive.enabled must be true "
                          "(nothing would carry the load)")
    if c.balance_valve.enabled and not c.active.enabled:
        raise ConfigError("balance_valve.enabled", True,
                          "requires active.enabled = true (the valve sits on the active cylinder)")
    if c.supply.loss_time_s is not None and c.supply.loss_time_s >= c.sim.duration_s:
        raise ConfigError("supply.loss_time_s", c.supply.loss_time_s,
                          f"expected < sim.duration_s = {c.sim.duration_s:g} [s]")
    sub = c.cable.submerged_mass_per_length_kg_m
    if sub is not None and sub > c.cable.mass_per_length_kg_m:
        raise ConfigError("cable.submerged_mass_per_length_kg_m", sub,
                          f"expected <= cable.mass_per_length_kg_m = "
                          f"{c.cable.mass_per_length_kg_m:g} [kg/m] (buoyancy only reduces "
                          "the weight)")
    u = c.uncertainty
    for name in ("oil_bulk_modulus_%s_Pa", "load_mass_%s_kg", "moving_mass_%s_kg",
                 "dead_volume_%s_m3", "damping_ratio_%s", "cable_length_%s_m"):
        low, high = getattr(u, name % "min"), getattr(u, name % "max")
        if low > high:
            raise ConfigError("uncertainty." + name % "max", high,
                              f"expected >= uncertainty.{name % 'min'} = {low:g}")
    if c.criteria.mode_growth_limit > c.criteria.growth_limit:
        raise ConfigError("criteria.mode_growth_limit", c.criteria.mode_growth_limit,
                          f"expected <= criteria.growth_limit = {c.criteria.growth_limit:g} (the "
                          "limit while the cable-load mode is excited is the stricter one)")
    if c.sim.transient_s >= c.sim.duration_s:
        raise ConfigError("sim.transient_s", c.sim.transient_s,
                          f"expected < sim.duration_s = {c.sim.duration_s:g} [s]")
    if c.sim.ramp_s > c.sim.transient_s:
        raise ConfigError("sim.ramp_s", c.sim.ramp_s,
                          f"expected <= sim.transient_s = {c.sim.transient_s:g} [s] (the analysis "
                          "window starts after the ramp-in)")
    stop = c.winch.stop_length_m
    if stop is not None and (stop - c.cable.length_m) * c.winch.speed_m_s < 0.0:
        raise ConfigError("winch.stop_length_m", stop,
                          f"expected a length the winch moves toward from cable.length_m = "
                          f"{c.cable.length_m:g} m at winch.speed_m_s = "
                          f"{c.winch.speed_m_s:g} m/s")
    low = c.lowering
    if low.end_length_m < low.start_length_m:
        raise ConfigError("lowering.end_length_m", low.end_length_m,
                          f"expected >= lowering.start_length_m = {low.start_length_m:g} [m]")
    if (low.speed_m_s == 0.0 or low.end_length_m == low.start_length_m) and low.hold_s == 0.0:
        raise ConfigError("lowering.hold_s", low.hold_s,
                          "expected > 0 [s] when the winch does not move (lowering.speed_m_s = 0 "
                          "or end_length_m = start_length_m): nothing would run")
    _check_sensor_and_valve(c)
    ctl = c.controller
    if ctl.static_force_estimate == "measured" and (ctl.tension_integral_gain > 0.0
                                                    or ctl.tension_proportional_gain > 0.0):
        check_engagement_fits(c)
    if c.sim.dt_s > 1.0 / c.sim.output_rate_hz:
        raise ConfigError("sim.dt_s", c.sim.dt_s,
                          f"expected <= 1/sim.output_rate_hz = {1.0 / c.sim.output_rate_hz:g} [s]")
    # One interval more than the samples: the output grid need not start at transient_s.
    window_s = c.sim.duration_s - c.sim.transient_s
    if window_s * c.sim.output_rate_hz < MIN_WINDOW_SAMPLES + 1:
        raise ConfigError("sim.output_rate_hz", c.sim.output_rate_hz,
                          f"expected >= {(MIN_WINDOW_SAMPLES + 1) / window_s:.3g} [Hz]: at least "
                          f"{MIN_WINDOW_SAMPLES} output samples in the analysis window "
                          f"sim.transient_s - sim.duration_s ({c.sim.transient_s:g}-"
                          f"{c.sim.duration_s:g} s)")
    final_length = c.cable.length_m + c.winch.speed_m_s * c.sim.duration_s
    stops_in_time = stop is not None and stop >= MIN_CABLE_LENGTH_M
    if c.winch.speed_m_s < 0.0 and final_length < MIN_CABLE_LENGTH_M and not stops_in_time:
        raise ConfigError("winch.speed_m_s", c.winch.speed_m_s,
                          f"hauling in from cable.length_m = {c.cable.length_m:g} m for "
                          f"sim.duration_s = {c.sim.duration_s:g} s would shorten the cable to "
                          f"{final_length:g} m: expected it to stay >= {MIN_CABLE_LENGTH_M:g} m, "
                          f"i.e. winch.speed_m_s >= "
                          f"{(MIN_CABLE_LENGTH_M - c.cable.length_m) / c.sim.duration_s:.4g} "
                          "[m/s] (or a longer cable or a shorter run)")


def check_engagement_fits(c: Config) -> None:
    """A run whose tension feedback engages after an averaging phase (``controller.
    static_force_estimate = "measured"``) must hold an analysis window after it: the window
    starts ``sim.transient_s`` after the engagement at ``controller.engagement_average_s``.

    Raises
    ------
    ConfigError
        Fewer than ``MIN_WINDOW_SAMPLES`` output samples in that window (names
        ``sim.duration_s`` and the keys that move the window).
    """
    start = c.controller.engagement_average_s + c.sim.transient_s
    need = start + (MIN_WINDOW_SAMPLES + 1) / c.sim.output_rate_hz
    if c.sim.duration_s < need:
        raise ConfigError("sim.duration_s", c.sim.duration_s,
                          f"expected >= {need:g} [s] with tension feedback and "
                          "controller.static_force_estimate = \"measured\": it engages after "
                          f"controller.engagement_average_s = {c.controller.engagement_average_s:g}"
                          f" s of averaging and the analysis window starts sim.transient_s"
                          f" = {c.sim.transient_s:g} s later (or a shorter one of those, or "
                          "static_force_estimate = \"load-mass\")")


# explicit RK4 resolves the spool oscillator accurately only for w_s dt well below its
# stability limit (|lambda dt| < 2.8 on the imaginary axis)
SPOOL_STEP_LIMIT = 0.5


def _check_sensor_and_valve(c: Config) -> None:
    """Sensor, spool and controller keys that depend on each other or on the time step."""
    sample = max(c.sensor.sample_time_s, c.sim.dt_s)
    period = c.sensor.highpass_period_s
    if period is not None and period <= sample:
        raise ConfigError("sensor.highpass_period_s", period,
                          f"expected > the sample time max(sensor.sample_time_s, sim.dt_s) = "
                          f"{sample:g} [s]")
    if c.sensor.noise_std_m > 0.0 and c.sensor.sample_time_s < c.sim.dt_s:
        raise ConfigError("sensor.sample_time_s", c.sensor.sample_time_s,
                          f"expected >= sim.dt_s = {c.sim.dt_s:g} [s] with noise (a noise sample "
                          "finer than the integration step is not resolved)")
    f_s = c.valve.spool_frequency_hz
    if f_s is not None and 2.0 * math.pi * f_s * c.sim.dt_s > SPOOL_STEP_LIMIT:
        raise ConfigError("valve.spool_frequency_hz", f_s,
                          f"expected <= {SPOOL_STEP_LIMIT:g}/(2 pi sim.dt_s) = "
                          f"{SPOOL_STEP_LIMIT / (2.0 * math.pi * c.sim.dt_s):g} [Hz] (the "
                          "integration step must resolve the spool)")


def _check_readable(field_name: str, path: str) -> None:
    p = Path(path)
    if not p.exists():
        raise ConfigError(field_name, path, "expected a readable file (not found)")
    if not p.is_file():
        raise ConfigError(field_name, path, "expected a readable file (it is a folder, a device "
                          "or a pipe, not a regular file)")
    try:
        with p.open("rb") as fh:
            fh.read(1)
    except OSError as exc:
        raise ConfigError(field_name, path, f"expected a readable file ({exc.strerror})") from None
