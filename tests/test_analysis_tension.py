"""Cable-tension feedback (section 6.7): sign, stability limits, recommended (K_I, K_P).

The thesis's statements are checked on its own assumption, an exact static force F_c0
(``EXACT_STATIC_FORCE``); the drift criterion of issue 10 in tests/test_tension_drift.py."""

import math

import numpy as np
import pytest
from conftest import EXACT_STATIC_FORCE

from analysis.controller_resolution import recommended_tension_design
from analysis.design import design
from analysis.lift import cable_load_mode, damping_ratio, lift_system
from analysis.loop import proportional_gain_for_margin
from analysis.sea_inputs import tip_heave_spectrum
from analysis.servo import linearize_servo
from analysis.tension_feedback import (
    GAIN_MARGIN_FACTOR,
    MIN_CABLE_MODE_DAMPING,
    MIN_PROPORTIONAL_BENEFIT,
    TensionSchedule,
    tension_design_at,
    tension_gain_limits,
)
from analysis.transmissibility import predict_irregular_attenuation
from hcctrl.config import load_config
from hcctrl.controller import ControllerGains
from hcctrl.errors import ConfigError

LENGTHS = (10.0, 100.0, 500.0)


@pytest.fixture(scope="module")
def setup():
    config = load_config(overrides=EXACT_STATIC_FORCE)
    lin = linearize_servo(config)
    return config, lin, proportional_gain_for_margin(lin)


@pytest.fixture(scope="module")
def spectrum(setup):
    return tip_heave_spectrum(setup[0])


@pytest.fixture(scope="module")
def points(setup, spectrum):
    config, lin, k_p = setup
    return {L: tension_design_at(config, lin, k_p, length_m=L, tip_spectrum=spectrum)
            for L in LENGTHS}


def remedy_gains(config, k_p, k_i, k_pt=0.0):
    """The thesis's controller (the configured T_f = T_a = 1e5 s) with these gains."""
    c = config.controller
    return ControllerGains(kp=k_p, tension_integral_gain=k_i, tension_proportional_gain=k_pt,
                           force_reference_time_s=c.force_reference_time_s,
                           integral_leak_time_s=c.integral_leak_time_s)


def _max_real(setup, length_m, k_i, k_pt=0.0):
    """Rightmost closed-loop pole of the zero-drag lift, the neutral pole s = 0 excluded."""
    config, lin, k_p = setup
    poles = lift_system(config, lin, remedy_gains(config, k_p, k_i, k_pt),
                        length_m=length_m).poles()
    return np.max(poles[np.abs(poles) > 1e-6].real)


def _mode_damping(setup, length_m, k_i, k_pt=0.0):
    config, lin, k_p = setup
    return damping_ratio(cable_load_mode(lift_system(config, lin,
                                                     remedy_gains(config, k_p, k_i, k_pt),
                                                     length_m=length_m)))


def _attenuation(setup, spectrum, length_m, k_i, k_pt=0.0):
    config, lin, k_p = setup
    return predict_irregular_attenuation(config, lin, remedy_gains(config, k_p, k_i, k_pt),
                                         *spectrum, length_m=length_m).attenuation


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


@pytest.mark.parametrize("length_m", LENGTHS)
def test_limits_are_where_closed_loop_poles_cross_the_axis(setup, points, length_m):
    """The reported K_I limits (at the recommended K_P) bracket stability of the lift poles."""
    p = points[length_m]
    k_pt, lo, hi = (p.proportional_gain_recommended, p.integral_gain_lower_limit,
                    p.integral_gain_upper_limit)
    assert _max_real(setup, length_m, 0.98 * hi, k_pt) < 0.0 < _max_real(setup, length_m,
                                                                         1.02 * hi, k_pt)
    if lo > 0.0:
        assert _max_real(setup, length_m, 1.02 * lo, k_pt) < 0.0 < _max_real(setup, length_m,
                                                                             0.98 * lo, k_pt)
    else:
        assert _max_real(setup, length_m, 0.0, k_pt) < 0.0


@pytest.mark.parametrize("length_m", LENGTHS)
def test_recommended_gains_keep_a_6db_margin_on_each_gain(setup, points, length_m):
    """The idea of (6.37) applied to the tension gains: doubling or halving K_I, or doubling
    K_P, keeps every closed-loop pole (s = 0 excepted) in the left half-plane."""
    p = points[length_m]
    k_i, k_pt = p.gains
    assert p.integral_gain_lower_limit * GAIN_MARGIN_FACTOR * (1 - 1e-9) <= k_i
    assert k_i <= p.integral_gain_upper_limit / GAIN_MARGIN_FACTOR * (1 + 1e-9)
    for scaled in ((k_i, k_pt), (0.99 * GAIN_MARGIN_FACTOR * k_i, k_pt),
                   (k_i / GAIN_MARGIN_FACTOR, k_pt), (k_i, GAIN_MARGIN_FACTOR * k_pt)):
        assert _max_real(setup, length_m, *scaled) < 0.0
    assert _mode_damping(setup, length_m, k_i, k_pt) >= MIN_CABLE_MODE_DAMPING


@pytest.mark.parametrize("length_m", LENGTHS)
def test_recommended_integral_gain_is_a_local_attenuation_optimum(setup, spectrum, points,
                                                                 length_m):
    """Std-form prediction (drag fixed point) at the recommended K_I is no worse than at the
    neighbouring admissible gains, and beats P control alone."""
    p = points[length_m]
    k_i, k_pt = p.gains
    best = _attenuation(setup, spectrum, length_m, k_i, k_pt)
    assert best == pytest.approx(p.attenuation_recommended.attenuation, abs=1e-9)  # drag rtol
    neighbours = [f * k_i for f in (0.8, 1.25)
                  if p.integral_gain_upper_limit / GAIN_MARGIN_FACTOR >= f * k_i
                  >= GAIN_MARGIN_FACTOR * p.integral_gain_lower_limit]
    assert neighbours  # at least one side is inside the admissible interval
    for k in neighbours:
        assert best >= _attenuation(setup, spectrum, length_m, k, k_pt) - 1e-6
    assert best > p.attenuation_p_only.attenuation + 0.01


def test_proportional_gain_recommended_at_10_m_raises_the_integral_limit(setup, spectrum,
                                                                         points):
    """Thesis 6.7: pure integral feedback is not enough at <= 10 m. At 10 m the design
    recommends K_P > 0: the phase lead of the PI zero K_I/K_P raises the upper stability limit
    of K_I (the stiff cable's spring 4 EA/L is comparable with the oil spring), so a larger
    K_I meets the 6 dB margins, and the design buys more attenuation than integral feedback
    alone (by at least MIN_PROPORTIONAL_BENEFIT)."""
    config, lin, k_p = setup
    p = points[10.0]
    k_i, k_pt = p.gains
    assert k_pt > 0.0
    remedy = p.remedy_s
    upper_integral_only = tension_gain_limits(config, lin, k_p, length_m=10.0,
                                              remedy_s=remedy)[1]
    upper = tension_gain_limits(config, lin, k_p, length_m=10.0, proportional_gain=k_pt,
                                remedy_s=remedy)[1]
    assert upper > upper_integral_only
    assert k_i > p.integral_gain_integral_only
    integral_only = _attenuation(setup, spectrum, 10.0, p.integral_gain_integral_only)
    assert p.attenuation_recommended.attenuation >= integral_only + MIN_PROPORTIONAL_BENEFIT


@pytest.mark.parametrize("length_m", (100.0, 500.0))
def test_long_cables_need_integral_feedback_only(points, length_m):
    """Thesis 6.7: at 100 and 500 m integral tension feedback alone reaches > 98 %."""
    p = points[length_m]
    assert p.proportional_gain_recommended == 0.0
    assert p.attenuation_recommended.attenuation > 0.98


def test_upper_limit_falls_for_shorter_cables(setup):
    """Stiffer cable, more loop gain 2 K_I K_c per unit K_I: the limit drops with L."""
    config, lin, k_p = setup
    his = [tension_gain_limits(config, lin, k_p, length_m=L)[1] for L in (50.0, 3000.0)]
    assert his[0] < his[1]


def test_schedule_lookup_returns_the_gains_of_each_length(points):
    schedule = TensionSchedule(proportional_gain=math.nan, target_damping=MIN_CABLE_MODE_DAMPING,
                               points=tuple(points[L] for L in LENGTHS))
    for L in LENGTHS:
        assert schedule.recommended_gains(L) == (points[L].integral_gain_recommended,
                                                 points[L].proportional_gain_recommended)
    with pytest.raises(ConfigError):
        schedule.recommended_gains(42.0)


def test_design_json_reports_the_recommended_design(setup):
    """`hcctrl design --json` adds K_P, the attenuation and the mode damping it predicts."""
    d = design(setup[0]).to_json_dict()
    assert d["tension_integral_gain_recommended"] <= d["tension_integral_gain_limit"] / 2
    assert d["tension_proportional_gain_recommended"] >= 0.0
    assert d["predicted_attenuation_irregular_recommended"] > d["predicted_attenuation_irregular"]
    assert d["cable_mode_damping_ratio_recommended"] >= MIN_CABLE_MODE_DAMPING


def test_public_limits_and_lookup_agree_with_the_design_point(setup, points):
    """tension_gain_limits (closed-loop poles) and recommended_tension_gains (any length) give
    the same numbers as the full design point at that length and K_P."""
    config, lin, k_p = setup
    point = points[100.0]
    lower, upper = tension_gain_limits(config, lin, k_p, length_m=100.0,
                                       proportional_gain=point.proportional_gain_recommended,
                                       remedy_s=point.remedy_s)
    assert lower == pytest.approx(point.integral_gain_lower_limit, rel=1e-5, abs=1e-12)
    assert upper == pytest.approx(point.integral_gain_upper_limit, rel=1e-5)
    assert recommended_tension_design(config, 100.0).gains == pytest.approx(point.gains,
                                                                           rel=1e-6)
