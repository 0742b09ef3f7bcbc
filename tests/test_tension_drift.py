"""Drift of the cable-tension feedback on a wrong static force, and its remedy (issue 10).

The controller subtracts a static force F^_c0 from the measured cable force; at rest the cable
force is the submerged weight whatever the piston does, so a plain integral (the thesis's
section 6.7 law) turns an error dF = F_c0 - F^_c0 into a piston drift K_I dF. The remedy of
:mod:`hcctrl.controller` (F^_c0 tracked by a low-pass, a leaky integral) bounds it; the linear
design (analysis.tension_feedback) limits K_I by the peak of that transient.
"""

from __future__ import annotations

import math

import control as ct
import numpy as np
import pytest
from scipy.integrate import simpson

import analysis
import sim
from analysis.controller_resolution import resolve_controller
from analysis.lift import LiftFamily, lift_system, tension_block
from analysis.sea_inputs import tip_heave_spectrum
from analysis.servo import linearize_servo
from analysis.tension_feedback import DRIFT_BAND_FRACTION, drift_rate, tension_design_at
from analysis.tension_search import DriftLoad, TensionSearch
from hcctrl.controller import ControllerGains
from hcctrl.dimensioning import G
from sim.metrics import compute_metrics

AT_REST = {"vessel.motion": "prescribed", "vessel.heave_amplitude_m": 0.0, "sim.ramp_s": 0.0,
           "sim.transient_s": 0.0}


def _estimate(config, error: float) -> dict:
    """Overrides for a controller that believes the load mass (1 + error) M_lo and engages on
    it at t = 0 (the load-mass estimate: the measured one's engagement phase would measure the
    static force instead, tests/test_engagement.py)."""
    return {"controller.load_mass_estimate_kg": (1.0 + error) * config.load.mass_kg,
            "controller.static_force_estimate": "load-mass"}


# These runs test the load-mass estimate (engaged at t = 0 on the believed load mass) and issue
# 10's criterion, the piston band only (a 5 % mass error moves the load by metres within any
# admissible design: issue 14's load bound is infeasible)
LOAD_MASS = {"controller.static_force_estimate": "load-mass",
             "controller.load_drift_limit_m": 10.0}


def _recommended(config, length_m: float) -> ControllerGains:
    """The resolved controller with the recommended design at ``length_m`` (:data:`LOAD_MASS`)."""
    config = config.replace(**{"cable.length_m": length_m}, **LOAD_MASS)
    return resolve_controller(config, tension="recommended")


def test_tension_block_is_the_closed_form_band_pass(baseline):
    """x_t/F_c = -K_I s T_f T_a / ((1 + s T_f)(1 + s T_a)) - K_P s T_f / (1 + s T_f): a plain
    integral K_I/s inside the band, zero at DC (no static authority, so no drift)."""
    k_i, k_pt, t_f, t_a = 8e-6, 1e-6, 5.0, 7.0
    block = tension_block(ControllerGains(kp=0.08, tension_integral_gain=k_i,
                                          tension_proportional_gain=k_pt,
                                          force_reference_time_s=t_f, integral_leak_time_s=t_a))
    s = 1j * np.array([1e-3, 0.05, 0.7, 5.0])
    expected = (-k_i * s * t_f * t_a / ((1 + s * t_f) * (1 + s * t_a))
                - k_pt * s * t_f / (1 + s * t_f))
    got = np.array([ct.tf(block[0, 0])(x) for x in s]).ravel()
    assert got == pytest.approx(expected, rel=1e-9)
    assert ct.tf(block[0, 1])(0.0) == pytest.approx(0.0, abs=1e-15)  # dF_c0 -> x_t at DC


def test_plain_integral_drifts_at_k_i_dF_in_the_plant_and_the_linear_model(baseline):
    """Today's controller (no remedy) at rest with a 5 % load-mass under-estimate: the piston
    drifts at K_I dF, dF = 0.05 M_lo g, in the nonlinear plant and in the linear model."""
    config = baseline.replace(**AT_REST, **_estimate(baseline, -0.05), **{"sim.duration_s": 12.0})
    gains = ControllerGains(kp=analysis.proportional_gain_6db(config), tension_integral_gain=1e-6)
    d_f = 0.05 * config.load.mass_kg * G
    expected = drift_rate(gains, d_f)
    assert expected == pytest.approx(-1e-6 * d_f)
    result = sim.run_simulation(config, gains)
    t, x_p = result.time_s, result.series["piston_position_m"]
    late = t >= 4.0
    measured = np.polyfit(t[late], x_p[late], 1)[0]
    assert measured == pytest.approx(expected, rel=0.03)
    lin = linearize_servo(config)
    step = lift_system(config, lin, gains, force_error_input=True)[1, 1]
    response = ct.step_response(step, np.linspace(0.0, 12.0, 2401))
    late = response.time >= 4.0
    slope = np.polyfit(response.time[late], response.outputs[late], 1)[0] * d_f
    assert slope == pytest.approx(expected, rel=0.02)  # about it: the cable-load oscillation


def test_remedy_transient_of_the_plant_matches_the_linear_peak(baseline):
    """At rest with a 0.5 % mass error and the gains recommended for it at 500 m with a
    T_f = T_a = 5 s remedy: the plant's largest piston excursion equals the linear design's
    drift peak (within 10 %), and the transient decays within 16 T."""
    error = -0.005  # a load-mass error the remedy tolerates with the load within 0.1 m
    fast_remedy = {"controller.force_reference_time_s": 5.0,
                   "controller.integral_leak_time_s": 5.0}  # decays within the 80 s run
    gains = _recommended(baseline.replace(**{"controller.load_mass_uncertainty": 0.005},
                                          **fast_remedy), 500.0)
    config = baseline.replace(**AT_REST, **_estimate(baseline, error), **fast_remedy,
                              **{"sim.duration_s": 80.0})
    family = LiftFamily(config, linearize_servo(config), gains.kp, 500.0)
    d_f = abs(error) * config.load.mass_kg * G
    w = np.linspace(0.2, 5.0, 11)
    search = TensionSearch(family, 0.0, w, np.ones_like(w), None, None, 1e-3,
                           DriftLoad(d_f, 0.0, 1.0, 1.0))
    q = search.q_of(gains.tension_integral_gain, gains.tension_proportional_gain,
                    gains.force_reference_time_s, gains.integral_leak_time_s)[None]
    (candidate,) = search.evaluate(q)
    linear_peak = candidate.piston_peak_m
    result = sim.run_simulation(config, gains)
    x_p = result.series["piston_position_m"] - result.series["piston_position_m"][0]
    assert np.max(np.abs(x_p)) == pytest.approx(linear_peak, rel=0.1)
    assert abs(x_p[-1]) < 0.05 * linear_peak  # decayed after 16 T


def test_measured_estimate_design_counts_the_engagement_drift_in_its_prediction(baseline):
    """Issue 14 (b): with the measured estimate the design's error is its own loop's
    equivalent step (analysis.tension_engagement; the tension feedback runs during the
    averaging, so a few N where the P-only mean was off by ~16 N), the drift bounds hold at
    3 standard deviations, and the prediction is what the run's std form measures: the wave
    band and the drift over the analysis window, sigma^2 = sigma_wave^2 + sigma_drift^2."""
    lin = linearize_servo(baseline)
    k_p = analysis.proportional_gain_6db(baseline)
    point = tension_design_at(baseline, lin, k_p, length_m=500.0)
    assert point.status == "ok"
    assert 0.0 < point.drift.standard_error_N < 5.0
    assert point.drift.step_N == pytest.approx(3.0 * point.drift.standard_error_N)
    assert point.load_drift_peak_m <= point.load_drift_limit_m
    assert point.drift_peak_m <= point.drift_allowance_m
    assert point.drift_rate_without_remedy_m_s == pytest.approx(
        -point.integral_gain_recommended * point.drift.step_N)
    stroke = baseline.active.stroke_m
    assert point.drift_allowance_m <= (0.5 - DRIFT_BAND_FRACTION) * stroke
    w, density = tip_heave_spectrum(baseline)
    tip_variance = simpson(density, x=w)
    assert point.drift_std_m > 0.0
    assert (1.0 - point.attenuation_recommended.attenuation) ** 2 == pytest.approx(
        (1.0 - point.attenuation_wave_band) ** 2 + point.drift_std_m ** 2 / tip_variance,
        rel=1e-9)
    # the remedy costs attenuation at low frequency, and is stated
    assert point.attenuation_without_remedy >= point.attenuation_wave_band - 1e-3
    assert point.attenuation_recommended.attenuation >= 0.995  # issue 14, section 3


def _irregular_with_mass_error(baseline, length_m: float, error: float, duration_s: float,
                               gains: ControllerGains):
    config = baseline.replace(**{"cable.length_m": length_m, "sim.duration_s": duration_s},
                              **_estimate(baseline, error))
    return compute_metrics(sim.run_simulation(config, gains))


def test_nonlinear_5_percent_mass_error_today_hits_the_end_stop_the_remedy_does_not(baseline):
    """Shown on the plant (500 m, irregular sea, the controller believes 95 t): the plain
    integral with the recommended K_I drifts into an end stop within the run; with the remedy
    the mean piston stays within +-10 % of the stroke and no end stop is touched."""
    remedy = _recommended(baseline, 500.0)
    today = ControllerGains(kp=remedy.kp, tension_integral_gain=remedy.tension_integral_gain,
                            tension_proportional_gain=remedy.tension_proportional_gain)
    m_today = _irregular_with_mass_error(baseline, 500.0, -0.05, 120.0, today)
    m_remedy = _irregular_with_mass_error(baseline, 500.0, -0.05, 120.0, remedy)
    assert m_today.end_stop_hit
    assert not m_remedy.end_stop_hit
    band = DRIFT_BAND_FRACTION * baseline.active.stroke_m
    assert abs(m_remedy.piston_mean_m) < band < abs(m_today.piston_mean_m)


def test_remedy_keeps_the_mean_piston_in_band_over_600_s(baseline):
    """The drift criterion on a 600 s irregular run at 500 m with a +5 % mass error (the
    3-hour runs at 10-3000 m and both signs are the slow tests below)."""
    m = _irregular_with_mass_error(baseline, 500.0, 0.05, 600.0, _recommended(baseline, 500.0))
    assert abs(m.piston_mean_m) <= DRIFT_BAND_FRACTION * baseline.active.stroke_m
    assert not m.end_stop_hit and m.stable
    assert -0.5 * baseline.active.stroke_m < m.piston_min_m < m.piston_max_m \
        < 0.5 * baseline.active.stroke_m


@pytest.mark.slow
@pytest.mark.parametrize("error", [-0.05, 0.05])
@pytest.mark.parametrize("length_m", [10.0, 100.0, 500.0, 3000.0])
def test_3_hour_drift_criterion(baseline, length_m, error):
    """Issue 10's criterion: +-5 % load-mass error, a 3-hour irregular run, the recommended
    gains: mean piston within +-10 % of the stroke from mid-stroke, no end-stop contact."""
    m = _irregular_with_mass_error(baseline, length_m, error, 10800.0,
                                   _recommended(baseline, length_m))
    assert m.completed and math.isclose(m.duration_s, 10800.0)
    assert abs(m.piston_mean_m) <= DRIFT_BAND_FRACTION * baseline.active.stroke_m
    assert not m.end_stop_hit


def test_a_ramp_of_the_static_force_leaves_a_bounded_offset_with_the_remedy(baseline):
    """Paying out cable changes its submerged weight at a constant rate r: the plain integral
    turns the ramp into an accelerating drift (x_p ~ -K_I r t^2/2), the remedy into a constant
    offset -K_I r T_f T_a (the final-value theorem on the band-pass of hcctrl.controller)."""
    lin = linearize_servo(baseline)
    k_p = analysis.proportional_gain_6db(baseline)
    k_i, rate = 8e-6, 20.0  # [m/(N s)], [N/s] (3.6 kg/m of wire at 0.57 m/s)
    t = np.linspace(0.0, 600.0, 6001)
    offsets = {}
    for name, time_constant in (("plain", math.inf), ("remedy", 5.0)):
        gains = ControllerGains(kp=k_p, tension_integral_gain=k_i,
                                force_reference_time_s=time_constant,
                                integral_leak_time_s=time_constant)
        step = lift_system(baseline, lin, gains, force_error_input=True)[1, 1]
        offsets[name] = ct.forced_response(step, t, rate * t).outputs
    assert offsets["remedy"][-1] == pytest.approx(-k_i * rate * 5.0 * 5.0, rel=0.02)
    assert np.max(np.abs(offsets["remedy"][t > 300.0] - offsets["remedy"][-1])) < 1e-3
    assert offsets["plain"][-1] == pytest.approx(-0.5 * k_i * rate * t[-1] ** 2, rel=0.05)
