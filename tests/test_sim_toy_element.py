"""Scratch: a toy element (a load cell's first-order lag) added through the layout alone."""

import math

import numpy as np

from analysis import resolve_controller
from hcctrl.config import load_config
from sim import CHANNELS, run_simulation


def test_load_cell_lag_is_a_first_order_filter_of_the_cable_force():
    """F_m' = (F_c - F_m)/T_l: with T_l = 0.5 s the measured force lags F_c; the discrete
    filter of the recorded F_c reproduces it within the sampling error."""
    cfg = load_config(None).replace(**{"sensor.force_lag_s": 0.5, "sim.duration_s": 40.0,
                                        "sim.transient_s": 20.0, "sim.output_rate_hz": 200.0})
    r = run_simulation(cfg, resolve_controller(cfg))
    assert "cable_force_measured_N" in CHANNELS
    f_c, f_m = r.series["cable_force_N"], r.series["cable_force_measured_N"]
    h, tl = 1.0 / cfg.sim.output_rate_hz, 0.5
    y = np.empty_like(f_c)
    y[0] = f_m[0]
    a = math.exp(-h / tl)
    for k in range(1, f_c.size):  # F_c held at its sample-interval mean
        y[k] = a * y[k - 1] + (1 - a) * 0.5 * (f_c[k] + f_c[k - 1])
    np.testing.assert_allclose(f_m[200:], y[200:], rtol=2e-3)
