"""Numerical linearisation of the plant against the (6.33) transfer function (fig. 6.7)."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest

from analysis import linearize_servo, servo_spool_to_piston_tf
from hcctrl.config import load_config
from sim.linearize import linearize_plant


@pytest.mark.parametrize("length", [500.0, 10.0, 3000.0])
def test_linearised_plant_matches_6_33(length):
    """omega_h within 2 % of (6.35), |x_p/x_v| within 1 dB of (6.33) over 0.1-1000 rad/s."""
    cfg = load_config(None).replace(**{"cable.length_m": length})
    lp = linearize_plant(cfg)
    lin = linearize_servo(cfg)
    assert lp.omega_h_rad_s == pytest.approx(lin.omega_h_rad_s, rel=0.02)
    assert lp.zeta_h == pytest.approx(lin.zeta_h, rel=0.05)
    w = np.logspace(-1, 3, 300)
    ours = ct.frequency_response(lp.spool_to_piston(), w).complex.ravel()
    theirs = ct.frequency_response(servo_spool_to_piston_tf(lin), w).complex.ravel()
    assert np.max(np.abs(20 * np.log10(np.abs(ours / theirs)))) < 1.0


def test_coupled_load_adds_cable_load_mode_6_3():
    """With the cable and load coupled, an eigenvalue pair sits at omega_c = sqrt(K_c/M) (6.3)."""
    cfg = load_config(None)
    lp = linearize_plant(cfg, with_load=True)
    omega_c = np.sqrt(cfg.cable.ea_N / cfg.cable.length_m / cfg.load.mass_kg)
    moduli = np.abs(lp.eigenvalues[np.abs(lp.eigenvalues.imag) > 1e-9])
    assert np.min(np.abs(moduli - omega_c)) / omega_c < 0.02
    assert lp.state_space().ninputs == 2
