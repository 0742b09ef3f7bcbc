"""The linear design of the configured system in one data object (`hcctrl design`)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.integrate import simpson

from analysis.controller_resolution import recommended_tension_design, resolve_controller
from analysis.dimensioning_checks import DimensioningCheck, dimensioning_checks, tip_extremes
from analysis.lift import cable_load_mode, damping_ratio, lift_system
from analysis.loop import (
    ProportionalLoop,
    proportional_gain_for_margin,
    proportional_gain_for_margin_numeric,
    proportional_gain_limit,
    proportional_loop,
    stability_limit_from_poles,
)
from analysis.resonance import ResonanceMap, resonance_map
from analysis.sea_inputs import (
    modal_frequency,
    regular_tip_amplitude,
    tip_heave_spectrum,
    wave_spectrum,
)
from analysis.sensing import noise_amplification
from analysis.servo import (
    ServoLinearization,
    ServoTransferFunctions,
    linearize_servo,
    servo_transfer_functions,
    spool_tf,
)
from analysis.tension_feedback import TensionGainPoint
from analysis.transmissibility import (
    AttenuationPrediction,
    predict_irregular_attenuation,
    predict_regular_attenuation,
)
from hcctrl.config import Config
from hcctrl.controller import ControllerGains
from hcctrl.dimensioning import Dimensioning, dimension


@dataclass(frozen=True, eq=False)
class DesignReport:
    """Everything the linear design decides for one configuration.

    Attributes
    ----------
    config : Config
    dimensioning : Dimensioning
        (6.17)-(6.24) sizes.
    checks : tuple of DimensioningCheck
        Stroke, speed, flow and pressure against the sea state at the crane tip.
    servo : ServoLinearization
        K_q, K_c, K_ce, omega_h, zeta_h, omega_t at the documented operating point.
    servo_tfs : ServoTransferFunctions
        (6.33) from x_v and F_L to x_p.
    gains : ControllerGains
        The configured gains with ``kp = "6dB"`` resolved (the 6 dB gain of the loop with the
        spool dynamics when they are configured) and K_v = A_p/K_q with feedforward.
    K_p_6dB, K_p_limit, K_p_limit_from_poles : float
        (6.37), (6.36) and the limit found from the closed-loop poles of (6.30)-(6.32) [m/m].
    K_p_6dB_spool : float
        The gain for a 6 dB gain margin of the loop with the configured spool dynamics,
        from python-control's margins (equal to (6.37) to rounding without them) [m/m].
    loop : ProportionalLoop
        Margins, crossovers, poles and bandwidth at the configured K_p, spool included.
    noise_amplification : float
        std of the measurement noise on the reference with the delay compensation over
        without it (1 without compensation).
    regular : AttenuationPrediction
        Amplitude form at sea.period_s for the configured gains and length.
    irregular : AttenuationPrediction
        Std form for the crane-tip spectrum, configured gains and length.
    cable_mode_pole : complex
        Closed-loop pole of the cable-load mode with the configured gains [rad/s].
    tension : TensionGainPoint
        Tension-feedback limits, recommended (K_I, K_P) and their predicted attenuation at the
        configured length (:func:`analysis.controller_resolution.recommended_tension_design`).
    resonance : ResonanceMap
    tip_omega_rad_s, tip_density : ndarray
        The crane-tip spectrum used.
    """

    config: Config
    dimensioning: Dimensioning
    checks: tuple[DimensioningCheck, ...]
    servo: ServoLinearization
    servo_tfs: ServoTransferFunctions
    gains: ControllerGains
    K_p_6dB: float
    K_p_limit: float
    K_p_limit_from_poles: float
    K_p_6dB_spool: float
    loop: ProportionalLoop
    regular: AttenuationPrediction
    irregular: AttenuationPrediction
    cable_mode_pole: complex
    tension: TensionGainPoint
    resonance: ResonanceMap
    tip_omega_rad_s: np.ndarray
    tip_density: np.ndarray
    noise_amplification: float

    def to_json_dict(self) -> dict[str, Any]:
        """The ``hcctrl design --json`` keys (snake_case, units in the names)."""
        d, s, lp = self.dimensioning, self.servo, self.loop
        num, den = lp.loop.num[0][0], lp.loop.den[0][0]
        return {
            "piston_area_m2": d.piston_area_m2,
            "q_max_m3_s": d.q_max_m3_s,
            "valve_area_max_m2": d.valve_area_max_m2,
            "flow_area_coefficient_m": d.flow_area_coefficient_m,
            "dimensioning_checks": [{"name": c.name, "required": c.required,
                                     "available": c.available, "ok": c.ok} for c in self.checks],
            "operating_point": {"load_pressure_Pa": s.operating_point.load_pressure_Pa,
                                "spool_position_m": s.operating_point.spool_position_m,
                                "description": s.operating_point.description},
            "K_q_m2_s": s.K_q_m2_s,
            "K_c_m3_s_Pa": s.K_c_m3_s_Pa,
            "K_ce_m3_s_Pa": s.K_ce_m3_s_Pa,
            "omega_h_rad_s": s.omega_h_rad_s,
            "zeta_h": s.zeta_h,
            "omega_t_rad_s": s.omega_t_rad_s,
            "K_p": self.gains.kp,
            "K_p_6dB": self.K_p_6dB,
            "K_p_limit": self.K_p_limit,
            "K_p_limit_from_poles": self.K_p_limit_from_poles,
            "K_p_6dB_spool": self.K_p_6dB_spool,
            "velocity_feedforward_gain": self.gains.velocity_feedforward_gain,
            "sensor_noise_amplification": self.noise_amplification,
            "gain_margin_dB": lp.gain_margin_dB,
            "phase_margin_deg": lp.phase_margin_deg,
            "phase_crossover_rad_s": lp.phase_crossover_rad_s,
            "gain_crossover_rad_s": lp.gain_crossover_rad_s,
            "closed_loop_poles": [[float(p.real), float(p.imag)] for p in lp.closed_loop_poles],
            "closed_loop_bandwidth_rad_s": lp.bandwidth_rad_s,
            "loop_transfer_function": {"num": [float(x) for x in num],
                                       "den": [float(x) for x in den]},
            "cable_length_m": self.config.cable.length_m,
            "resonance_length_regular_m": self.resonance.resonance_length_regular_m,
            "resonance_length_modal_m": self.resonance.resonance_length_modal_m,
            "resonance_length_regular_with_cable_mass_m":
                self.resonance.resonance_length_regular_with_cable_mass_m,
            "resonance_length_modal_with_cable_mass_m":
                self.resonance.resonance_length_modal_with_cable_mass_m,
            "modal_frequency_rad_s": self.resonance.modal_omega_rad_s,
            "wave_band_rad_s": list(self.resonance.band_rad_s),
            "resonance_band_m": list(self.resonance.resonance_band_m),
            "predicted_attenuation_regular": self.regular.attenuation,
            "predicted_attenuation_regular_form": self.regular.form,
            "predicted_attenuation_irregular": self.irregular.attenuation,
            "predicted_attenuation_irregular_form": self.irregular.form,
            "cable_mode_pole": [self.cable_mode_pole.real, self.cable_mode_pole.imag],
            "cable_mode_damping_ratio": damping_ratio(self.cable_mode_pole),
            **{k: v for k, v in self.tension.to_json_dict().items()
               if k not in ("length_m", "predicted_attenuation_irregular_p_only")},
            "tension_integral_gain": self.gains.tension_integral_gain,
            "tension_proportional_gain": self.gains.tension_proportional_gain,
            "force_reference_time_s": self.gains.force_reference_time_s,
            "integral_leak_time_s": self.gains.integral_leak_time_s,
            "load_mass_uncertainty": self.config.controller.load_mass_uncertainty,
        }


def predicted_attenuations(config: Config, lin: ServoLinearization, gains: ControllerGains,
                           tip_spectrum: tuple[np.ndarray, np.ndarray]
                           ) -> tuple[AttenuationPrediction, AttenuationPrediction]:
    """The design's two attenuation predictions for the configured controller and sensor.

    Regular: amplitude form at ``sea.period_s`` with the regular tip amplitude; irregular: std
    form for the crane-tip spectrum ``tip_spectrum`` = (omega [rad/s], S_tip [m^2 s/rad]).
    """
    regular = predict_regular_attenuation(config, lin, gains, period_s=config.sea.period_s,
                                          tip_amplitude_m=regular_tip_amplitude(config))
    return regular, predict_irregular_attenuation(config, lin, gains, *tip_spectrum)


def design(config: Config) -> DesignReport:
    """Run the whole linear design for a configuration.

    Parameters
    ----------
    config : Config

    Returns
    -------
    DesignReport
    """
    dim = dimension(config)
    lin = linearize_servo(config)
    k_6db = proportional_gain_for_margin(lin)
    spool = spool_tf(config)
    gains = resolve_controller(config)
    w_tip, s_tip = tip_heave_spectrum(config)
    if config.sea.kind == "regular":
        amp = regular_tip_amplitude(config)
        z_max, v_max = amp, amp * 2.0 * math.pi / config.sea.period_s
    else:
        z_max, v_max = tip_extremes(config, simpson(s_tip, x=w_tip),
                                    simpson(w_tip ** 2 * s_tip, x=w_tip))
    checks = dimensioning_checks(config, dim, z_max, v_max,
                                 lin.operating_point.load_pressure_Pa)
    regular, irregular = predicted_attenuations(config, lin, gains, (w_tip, s_tip))
    mode = cable_load_mode(lift_system(config, lin, gains))
    tension = recommended_tension_design(config, k_p=gains.kp)
    return DesignReport(
        config=config, dimensioning=dim, checks=checks, servo=lin,
        servo_tfs=servo_transfer_functions(lin, spool), gains=gains, K_p_6dB=k_6db,
        K_p_limit=proportional_gain_limit(lin), K_p_limit_from_poles=stability_limit_from_poles(lin),
        K_p_6dB_spool=proportional_gain_for_margin_numeric(lin, spool),
        loop=proportional_loop(lin, gains.kp, spool), regular=regular, irregular=irregular,
        cable_mode_pole=mode, tension=tension,
        resonance=resonance_map(config, modal_frequency(config), *wave_spectrum(config)),
        tip_omega_rad_s=w_tip, tip_density=s_tip, noise_amplification=noise_amplification(config))

