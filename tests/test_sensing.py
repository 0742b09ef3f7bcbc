"""Motion sensor, spool dynamics, velocity feedforward and delay compensation (issue 9).

Linear design (:mod:`analysis.sensing`, the spool in :mod:`analysis.servo` / :mod:`analysis.loop`)
against the nonlinear plant (:mod:`sim`), each element alone on the baseline: regular waves
1.5 m / 6 s on 500 m (section 6.6) and the irregular baseline sea. Closed forms where they exist
(Butterworth magnitude, the (6.37) gain as the spool becomes infinitely fast, the pure delay of
the measured reference), the physical direction of every element, and the bad-value errors.
"""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest
from scipy import signal
from scipy.integrate import simpson
from scipy.interpolate import PPoly

import analysis
import sim
from analysis.design import predicted_attenuations
from analysis.loop import proportional_gain_for_margin_numeric, proportional_loop
from analysis.sea_inputs import tip_heave_spectrum
from analysis.sensing import noise_amplification, noise_density, noise_grid, sensor_response
from analysis.servo import spool_tf
from hcctrl.app.cli import main
from hcctrl.config import load_config
from sim.components.sensor import measurement_noise
from sim.metrics import compute_metrics

BASE = load_config(None, [])
SHORT = {"sim.duration_s": 180.0, "sim.ramp_s": 20.0, "sim.transient_s": 60.0}
REGULAR = {"sea.kind": "regular", "vessel.motion": "prescribed",
           "vessel.heave_amplitude_m": 1.5, "sea.period_s": 6.0}  # section 6.6
SEAS = {"regular": REGULAR, "irregular": {}}
DELAY = {"sensor.delay_s": 0.1}
COMPENSATED = {**DELAY, "controller.delay_compensation": True}
FEEDFORWARD = {"controller.velocity_feedforward": True}
HIGHPASS = {"sensor.highpass_period_s": 20.0}
K_P_637 = analysis.proportional_gain_6db(BASE)  # (6.37), the thesis baseline's K_p
SPOOL = {"valve.spool_frequency_hz": 5.0, "controller.kp": K_P_637}  # same K_p, slower valve


@functools.lru_cache(maxsize=None)
def _attenuations(items: tuple) -> tuple[float, float]:
    """(linear prediction, nonlinear run) of the std-form attenuation for the overrides."""
    config = BASE.replace(**dict(items))
    gains = analysis.resolve_controller(config)
    regular, irregular = predicted_attenuations(config, analysis.linearize_servo(config), gains,
                                                tip_heave_spectrum(config))
    pred = regular if config.sea.kind == "regular" else irregular
    run = compute_metrics(sim.run_simulation(config, gains))
    return pred.attenuation, run.attenuation


def attenuations(sea: str, **overrides) -> tuple[float, float]:
    return _attenuations(tuple(sorted({**SHORT, **SEAS[sea], **overrides}.items())))


@functools.lru_cache(maxsize=None)
def _recommended_tension_gains() -> tuple[float, float]:
    design = analysis.design(BASE)
    return design.tension.integral_gain_recommended, design.tension.proportional_gain_recommended


def with_tension_feedback() -> dict:
    """The analysis's recommended tension gains at 500 m: they damp the cable-load mode, which
    P control alone leaves marginally unstable (so that broadband noise would excite it)."""
    k_i, k_pt = _recommended_tension_gains()
    return {"controller.tension_integral_gain": k_i, "controller.tension_proportional_gain": k_pt}


# --- bad values -----------------------------------------------------------------------------

@pytest.mark.parametrize("setting, field", [
    ("sensor.delay_s=-0.1", "sensor.delay_s"),
    ("valve.spool_frequency_hz=0", "valve.spool_frequency_hz"),
    ("sensor.highpass_period_s=0.005", "sensor.highpass_period_s"),  # below the 0.01 s sample
    ("sensor.noise_std_m=-1", "sensor.noise_std_m"),
    ("valve.spool_frequency_hz=100", "valve.spool_frequency_hz"),  # not resolved by dt = 2 ms
])
def test_bad_values_exit_2_naming_the_field(capsys, setting, field):
    assert main(["config", "--set", setting]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and field in err


# --- the linear sensor model ----------------------------------------------------------------

def test_sensor_response_is_a_pure_delay_times_a_butterworth_highpass():
    """|H_hp|^2 = w^4/(w^4 + w_c^4) (second-order Butterworth) and arg = -w tau + arg H_hp."""
    config = BASE.replace(**{"sensor.delay_s": 0.2, "sensor.highpass_period_s": 30.0})
    w = np.logspace(-2, 1, 50)
    w_c = 2.0 * math.pi / 30.0
    m = sensor_response(config.sensor, w)
    np.testing.assert_allclose(np.abs(m) ** 2, w ** 4 / (w ** 4 + w_c ** 4), rtol=1e-12)
    _, h = signal.freqs(*signal.butter(2, w_c, "highpass", analog=True), worN=w)
    np.testing.assert_allclose(m * np.exp(1j * w * 0.2), h, rtol=1e-10)


def test_noise_density_is_that_of_the_simulated_realisation():
    """The analysis's spline-noise density integrates to the variance of the plant's seeded
    realisation (independent: closed-form spectrum vs a sampled scipy CubicSpline)."""
    config = BASE.replace(**{"sensor.noise_std_m": 0.3})
    noise = measurement_noise(config.sensor, 2000.0)
    spline = PPoly(noise.coefficients, noise.breaks_s)
    t = np.arange(10.0, 1990.0, 0.001)
    w = noise_grid(config.sensor)
    variance = simpson(noise_density(config.sensor, w), x=w)
    assert spline(t).var() == pytest.approx(variance, rel=0.02)
    assert spline(t, 1).var() == pytest.approx(simpson(w ** 2 * noise_density(config.sensor, w),
                                                       x=w), rel=0.03)
    # the delay compensation's noise cost: var(n + tau n') = var(n) + tau^2 var(n') (stationary
    # noise: n and n' are uncorrelated)
    tau = 0.1
    compensated = config.replace(**{"sensor.delay_s": tau, "controller.delay_compensation": True})
    expected = math.sqrt(1.0 + tau ** 2 * spline(t, 1).var() / spline(t).var())
    assert noise_amplification(compensated) == pytest.approx(expected, rel=0.02)
    assert noise_amplification(config) == pytest.approx(1.0, rel=1e-9)


def test_noise_realisation_is_seeded_and_interpolates_its_samples():
    sensor = BASE.replace(**{"sensor.noise_std_m": 0.1, "sensor.seed": 7}).sensor
    a, b = measurement_noise(sensor, 50.0), measurement_noise(sensor, 50.0)
    np.testing.assert_array_equal(a.coefficients, b.coefficients)
    other = measurement_noise(BASE.replace(**{"sensor.noise_std_m": 0.1}).sensor, 50.0)
    assert not np.array_equal(a.coefficients, other.coefficients)
    assert measurement_noise(BASE.sensor, 50.0).breaks_s.size == 0  # no noise: no realisation


# --- spool dynamics in the loop (6.36-6.37) --------------------------------------------------

def test_numeric_6db_gain_reproduces_6_37_without_spool():
    lin = analysis.linearize_servo(BASE)
    assert proportional_gain_for_margin_numeric(lin, None) == pytest.approx(
        analysis.proportional_gain_for_margin(lin), rel=1e-9)


def test_numeric_6db_gain_tends_to_6_37_as_the_spool_gets_fast():
    lin = analysis.linearize_servo(BASE)
    k_637 = analysis.proportional_gain_for_margin(lin)
    fast = spool_tf(BASE.replace(**{"valve.spool_frequency_hz": 1000.0, "sim.dt_s": 1e-5}))
    slow = spool_tf(BASE.replace(**{"valve.spool_frequency_hz": 5.0}))
    assert proportional_gain_for_margin_numeric(lin, fast) == pytest.approx(k_637, rel=0.01)
    assert abs(proportional_gain_for_margin_numeric(lin, slow) / k_637 - 1.0) > 0.1


def test_numeric_6db_gain_gives_a_6db_margin_with_the_spool():
    config = BASE.replace(**{"valve.spool_frequency_hz": 5.0})
    lin, spool = analysis.linearize_servo(config), spool_tf(config)
    loop = proportional_loop(lin, analysis.proportional_gain_6db(config), spool)
    assert loop.gain_margin == pytest.approx(2.0, rel=1e-9) and loop.stable
    assert proportional_loop(lin, 2.01 * analysis.proportional_gain_6db(config),
                             spool).stable is False


def test_design_reports_the_spool_gain_beside_6_37():
    d = analysis.design(BASE.replace(**{"valve.spool_frequency_hz": 5.0}))
    out = d.to_json_dict()
    assert out["K_p_6dB"] == pytest.approx(analysis.proportional_gain_for_margin(d.servo))
    assert out["K_p"] == out["K_p_6dB_spool"] != out["K_p_6dB"]
    assert out["gain_margin_dB"] == pytest.approx(20.0 * math.log10(2.0), abs=1e-6)


# --- the nonlinear plant's sensor -----------------------------------------------------------

def test_sim_reference_is_the_delayed_tip_heave():
    """x_d(t) = -z_tip(t - tau)/2 with P control and no filter: tau = 0.1 s is two output
    samples at 20 Hz, so the recorded channels are compared sample by sample."""
    config = BASE.replace(**{**SHORT, **REGULAR, **DELAY})
    r = sim.run_simulation(config, analysis.resolve_controller(config))
    z, x_d = r.series["tip_heave_m"], r.series["piston_reference_m"]
    np.testing.assert_allclose(x_d[2:], -0.5 * z[:-2], atol=1e-12)


@pytest.mark.parametrize("sea", ["regular", "irregular"])
def test_sim_reference_between_steps_is_the_delayed_tip_heave(sea):
    """A delay of no whole number of steps (0.1037 s at dt = 2 ms): the delay line's quintic
    Hermite reading between steps against the TipMotion evaluated at t - tau, within its
    O(h^6 z^(6)) interpolation error (ramp-in included)."""
    from hcctrl.vessel import crane_tip_motion

    tau = 0.1037
    config = BASE.replace(**{**SHORT, **SEAS[sea], "sensor.delay_s": tau})
    r = sim.run_simulation(config, analysis.resolve_controller(config))
    tip = crane_tip_motion(config)
    t = r.time_s[r.time_s > tau]
    ramp = config.sim.ramp_s
    s = np.clip((t - tau) / ramp, 0.0, 1.0)
    late = tip.heave(t - tau) * s ** 3 * (10.0 - 15.0 * s + 6.0 * s * s)  # ramp at t - tau
    x_d = r.series["piston_reference_m"][r.time_s > tau]
    np.testing.assert_allclose(x_d, -0.5 * late, atol=1e-9)


def test_sim_reference_is_the_highpass_filtered_tip_heave():
    """The plant's MRU filter against scipy's Butterworth high-pass on the recorded tip heave
    (lsim at the 20 Hz output rate, linear interpolation: error O(h^2))."""
    config = BASE.replace(**{**SHORT, **HIGHPASS, "sim.output_rate_hz": 100.0})
    r = sim.run_simulation(config, analysis.resolve_controller(config))
    hp = signal.butter(2, 2.0 * math.pi / 20.0, "highpass", analog=True)
    _, y, _ = signal.lsim(hp, r.series["tip_heave_m"], r.time_s)
    np.testing.assert_allclose(r.series["piston_reference_m"], -0.5 * y, atol=2e-4)


def test_noisy_run_converges_with_the_step():
    """The noise is a function of time, not of the step: halving dt changes the load motion of
    a noisy, delayed, filtered run only by the integration error, 1e-4 of the tip amplitude
    (larger than without noise, ~1e-7 m: the noise makes the sheave reverse often, and the
    Karnopp stick-slip switching is resolved only to the step).
    """
    config = BASE.replace(**{**SHORT, **REGULAR, **DELAY, "sensor.noise_std_m": 0.05,
                             "sensor.highpass_period_s": 60.0})
    gains = analysis.resolve_controller(config)
    coarse = sim.run_simulation(config, gains).series["load_position_m"]
    fine = sim.run_simulation(config.replace(**{"sim.dt_s": 0.001}), gains)
    np.testing.assert_allclose(fine.series["load_position_m"], coarse, atol=1.5e-4)


def test_energy_audit_closes_with_the_spool_and_the_sensor():
    config = BASE.replace(**{**SHORT, **REGULAR, **COMPENSATED, **FEEDFORWARD,
                             "valve.spool_frequency_hz": 5.0, "sensor.noise_std_m": 0.02,
                             "sensor.highpass_period_s": 60.0})
    r = sim.run_simulation(config, analysis.resolve_controller(config))
    assert r.completed and r.energy_balance_error < 1e-3


# --- each element alone: linear prediction vs the nonlinear run ------------------------------

ELEMENTS = {"delay": DELAY, "delay compensated": COMPENSATED, "feedforward": FEEDFORWARD,
            "highpass": HIGHPASS, "spool": SPOOL}


@pytest.mark.parametrize("sea", SEAS)
@pytest.mark.parametrize("element", ELEMENTS)
def test_prediction_agrees_with_the_run_within_3_points(sea, element):
    predicted, measured = attenuations(sea, **ELEMENTS[element])
    assert abs(predicted - measured) < 0.03


@pytest.mark.parametrize("sea", SEAS)
def test_noise_prediction_agrees_with_the_run_within_3_points(sea):
    noisy = {**with_tension_feedback(), "sensor.noise_std_m": 0.1}
    predicted, measured = attenuations(sea, **noisy)
    clean_pred, clean_run = attenuations(sea, **with_tension_feedback())
    assert abs(predicted - measured) < 0.03
    assert predicted < clean_pred and measured < clean_run  # noise costs attenuation


@pytest.mark.parametrize("sea", SEAS)
def test_each_element_moves_the_attenuation_the_physical_way(sea):
    """Delay lowers it, feedforward raises it, compensation recovers most (> 80 %) of what the
    delay took, and the heave filter's phase lead at the wave frequencies lowers it; in the
    linear prediction and in the nonlinear run alike. (The spool's lag has no fixed sign on the
    attenuation: it changes the loop's phase at the waves and the cable-load mode's damping.)"""
    for k in (0, 1):  # 0: prediction, 1: run
        p_only = attenuations(sea)[k]
        delayed = attenuations(sea, **DELAY)[k]
        compensated = attenuations(sea, **COMPENSATED)[k]
        assert delayed < p_only - 0.05
        assert attenuations(sea, **FEEDFORWARD)[k] > p_only + 0.04
        assert (compensated - delayed) > 0.8 * (p_only - delayed)
        assert attenuations(sea, **HIGHPASS)[k] < p_only
