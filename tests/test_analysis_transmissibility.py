"""Load transmissibility z_lo/z_tip of the compensated lift and predicted attenuation."""

import math

import numpy as np
import pytest
from scipy.integrate import simpson

from analysis.lift import LiftFamily, cable_load_mass, cable_stiffness, lift_system
from analysis.loop import proportional_gain_for_margin
from analysis.sea_inputs import tip_heave_spectrum
from analysis.servo import linearize_servo
from analysis.transmissibility import (
    noise_variances,
    predict_irregular_attenuation,
    predict_regular_attenuation,
    sensed_response,
    transmissibility,
)
from hcctrl.config import load_config
from hcctrl.controller import ControllerGains


@pytest.fixture(scope="module")
def setup():
    config = load_config()
    lin = linearize_servo(config)
    return config, lin, ControllerGains(kp=proportional_gain_for_margin(lin))


def test_regular_attenuation_500m_6s_6dB_in_thesis_range(setup):
    """Section 6.6: 86-97 % at 500 m, T = 6 s, K_p of (6.37)."""
    config, lin, gains = setup
    pred = predict_regular_attenuation(config, lin, gains, period_s=6.0, tip_amplitude_m=1.5,
                                       length_m=500.0)
    assert 0.86 <= pred.attenuation <= 0.97
    assert pred.drag_N_s_m > 0.0


def test_low_frequency_transmissibility_is_servo_tracking_error(setup):
    """Well below w_c the cable is rigid: z_lo = z_tip + 2 x_p = z_tip (1 - H), H = x_p/x_d."""
    config, lin, gains = setup
    w = np.array([0.005, 0.01, 0.02])
    t = transmissibility(lift_system(config, lin, gains, length_m=500.0), w)
    k = gains.kp * lin.velocity_gain_1_s
    tracking_error = np.abs(1j * w / (1j * w + k))  # 1 - H of the first-order P loop
    assert np.allclose(np.abs(t), tracking_error, rtol=2e-3)


def test_transmissibility_peaks_at_cable_load_resonance(setup):
    """|T| peaks at w_c = sqrt(K_c/M) (6.3), lightly damped by drag."""
    config, lin, gains = setup
    length = 2000.0
    w_c = math.sqrt(cable_stiffness(config, length) / cable_load_mass(config, length))
    w = np.linspace(0.5 * w_c, 1.5 * w_c, 4001)
    t = np.abs(transmissibility(lift_system(config, lin, gains, length_m=length,
                                            drag_N_s_m=2000.0), w))
    assert w[np.argmax(t)] == pytest.approx(w_c, rel=0.01)
    assert t.max() > 10.0 * np.abs(transmissibility(lift_system(config, lin, gains, length_m=length),
                                                    [0.3 * w_c]))[0]


def test_drag_linearisation_is_a_fixed_point(setup):
    """d = 8/(3 pi) * 1/2 rho C_d A * w a |T| at the returned d (harmonic balance of (6.5))."""
    config, lin, gains = setup
    pred = predict_regular_attenuation(config, lin, gains, period_s=6.0, tip_amplitude_m=1.5)
    half = 0.5 * config.load.water_density_kg_m3 * config.load.drag_coefficient \
        * config.load.projected_area_m2
    assert pred.drag_N_s_m == pytest.approx(8 / (3 * math.pi) * half * pred.load_velocity_m_s,
                                            rel=1e-5)


@pytest.mark.parametrize("length_m", [50.0, 500.0, 3000.0])
def test_irregular_drag_linearisation_is_a_fixed_point(setup, length_m):
    """d = sqrt(8/pi) * 1/2 rho C_d A * sigma_v at the returned d (the Gaussian equivalent
    linearisation of the drag of (6.5)), sigma_v recomputed independently from the
    python-control lift at that d (sensed response plus sensor noise), and the attenuation the
    std form 1 - sigma(z_lo)/sigma(z_tip) of the same responses."""
    config, lin, gains = setup
    w, s = tip_heave_spectrum(config)
    pred = predict_irregular_attenuation(config, lin, gains, w, s, length_m=length_m)
    d = pred.drag_N_s_m
    t = sensed_response(config, gains, lift_system(config, lin, gains, length_m=length_m,
                                                   drag_N_s_m=d), w)
    noise_heave, noise_velocity = noise_variances(config, gains,
                                                  LiftFamily(config, lin, gains.kp, length_m), d)
    sigma_v = math.sqrt(simpson(w ** 2 * np.abs(t) ** 2 * s, x=w) + noise_velocity)
    half = 0.5 * config.load.water_density_kg_m3 * config.load.drag_coefficient \
        * config.load.projected_area_m2
    assert d > 0.0
    assert d == pytest.approx(math.sqrt(8.0 / math.pi) * half * sigma_v, rel=1e-5)
    ratio = math.sqrt((simpson(np.abs(t) ** 2 * s, x=w) + noise_heave) / simpson(s, x=w))
    assert pred.attenuation == pytest.approx(1.0 - ratio, abs=1e-8)
