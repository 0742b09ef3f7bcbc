"""Cable-tension feedback (section 6.7): sign, limits, recommended gain."""

import numpy as np
import pytest

from analysis.lift import cable_load_mode, damping_ratio, lift_system
from analysis.loop import proportional_gain_for_margin
from analysis.servo import linearize_servo
from analysis.tension_feedback import TARGET_CABLE_MODE_DAMPING, tension_design_at
from hcctrl.config import load_config
from hcctrl.controller import ControllerGains


@pytest.fixture(scope="module")
def setup():
    config = load_config()
    lin = linearize_servo(config)
    return config, lin, proportional_gain_for_margin(lin)


def test_p_control_alone_leaves_short_cable_mode_unstable(setup):
    """Fig. 6.15: on a 100 m cable the cable-load pole of the P loop is in the right half-plane."""
    config, lin, k_p = setup
    pole = cable_load_mode(lift_system(config, lin, ControllerGains(kp=k_p), length_m=100.0))
    assert pole.real > 0.0
    assert abs(pole.imag) == pytest.approx(np.sqrt(config.cable.ea_N / 100.0 / 1e5), rel=0.05)


def test_tension_feedback_sign_pay_out_damps_opposite_sign_destabilises(setup):
    """x_d -= K_I int(F_c - F_c0): damps; the opposite sign (negative K_I here) grows."""
    config, lin, k_p = setup
    k_i = 2e-6
    good = lift_system(config, lin, ControllerGains(kp=k_p, tension_integral_gain=k_i),
                       length_m=500.0)
    bad = lift_system(config, lin, ControllerGains(kp=k_p, tension_integral_gain=-k_i),
                      length_m=500.0)
    assert damping_ratio(cable_load_mode(good)) > 0.2
    assert np.max(bad.poles().real) > 0.1


def test_limits_bracket_stability_and_recommended_gain_damps(setup):
    config, lin, k_p = setup
    point = tension_design_at(config, lin, k_p, length_m=500.0)
    lo, hi, rec = (point.integral_gain_lower_limit, point.integral_gain_upper_limit,
                   point.integral_gain_recommended)
    assert lo < rec <= 0.5 * hi

    def max_real(k):
        poles = lift_system(config, lin, ControllerGains(kp=k_p, tension_integral_gain=k),
                            length_m=500.0).poles()
        return np.max(poles[np.abs(poles) > 1e-6].real)

    assert max_real(0.98 * hi) < 0.0 < max_real(1.02 * hi)
    assert point.mode_damping_p_only < 0.0
    assert point.mode_damping_recommended == pytest.approx(TARGET_CABLE_MODE_DAMPING, abs=1e-3)


def test_upper_limit_falls_for_shorter_cables(setup):
    """Stiffer cable, more loop gain 2 K_I K_c per unit K_I: the limit drops with L."""
    config, lin, k_p = setup
    his = [tension_design_at(config, lin, k_p, length_m=L).integral_gain_upper_limit
           for L in (50.0, 500.0, 3000.0)]
    assert his[0] < his[1] < his[2]
