"""Predicted piston stroke: perfect compensation x_p = -z_tip/2 (6.1) sets its scale."""

from __future__ import annotations

import math

import numpy as np
import pytest

import analysis
from analysis.stroke import predict_stroke_irregular, predict_stroke_regular
from hcctrl.config import load_config


@pytest.fixture(scope="module")
def report():
    return analysis.design(load_config())


def test_regular_stroke_tends_to_the_tip_amplitude_at_low_frequency_6_1(report):
    # x_p = -z_tip/2 gives ptp(x_p) = 2 * A/2 = A when the servo tracks perfectly.
    stroke = predict_stroke_regular(report.config, report.servo, report.gains,
                                    period_s=60.0, tip_amplitude_m=1.5)
    assert stroke == pytest.approx(1.5, rel=1e-3)


def test_regular_stroke_scales_linearly_with_amplitude(report):
    one = predict_stroke_regular(report.config, report.servo, report.gains, period_s=6.0,
                                 tip_amplitude_m=1.0)
    three = predict_stroke_regular(report.config, report.servo, report.gains, period_s=6.0,
                                   tip_amplitude_m=3.0)
    assert three == pytest.approx(3.0 * one, rel=1e-12)


def test_irregular_stroke_is_the_rayleigh_estimate_of_half_the_tip_heave(report):
    w, s = report.tip_omega_rad_s, report.tip_density
    window = 540.0
    stroke = predict_stroke_irregular(report.config, report.servo, report.gains, w, s,
                                      window_s=window)
    m0, m2 = np.trapezoid(s, w), np.trapezoid(w ** 2 * s, w)
    crossings = window / (2 * math.pi * math.sqrt(m0 / m2))
    expected = 2 * (0.5 * math.sqrt(m0)) * math.sqrt(2 * math.log(crossings))
    assert stroke == pytest.approx(expected, rel=0.03)
