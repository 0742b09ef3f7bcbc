"""Margins over the parameter uncertainty and the robust K_p (issue 10, part 2)."""

from __future__ import annotations

import json

import numpy as np
import pytest

import sim
from analysis.design import design
from analysis.loop import proportional_gain_for_margin
from analysis.robust import REQUIRED_GAIN_MARGIN_DB, UNCERTAIN_KEYS, robust_design
from analysis.servo import linearize_servo
from hcctrl.app.cli import main
from sim.metrics import compute_metrics

# a shorter length range than the baseline's 10-3000 m keeps the set small (32 x 3 points)
LENGTHS = {"uncertainty.cable_length_min_m": 100.0, "uncertainty.cable_length_max_m": 500.0}


@pytest.fixture(scope="module")
def config(baseline):
    return baseline.replace(**LENGTHS)


@pytest.fixture(scope="module")
def robust(config):
    return robust_design(config)


def _at(config, point, gains):
    """The nominal design evaluated at a point of the set, with the given gains."""
    return design(config.replace(**point.values, **{
        "controller.kp": gains.kp, "controller.tension_integral_gain": gains.tension_integral_gain,
        "controller.tension_proportional_gain": gains.tension_proportional_gain,
        "controller.force_reference_time_s": gains.force_reference_time_s,
        "controller.integral_leak_time_s": gains.integral_leak_time_s}))


def test_set_is_the_nominal_point_and_every_corner_at_every_grid_length(config, robust):
    assert len(robust.points) == 1 + 2 ** len(UNCERTAIN_KEYS) * 3
    assert not robust.points[0].corner
    lengths = sorted({p.values["cable.length_m"] for p in robust.points[1:]})
    assert lengths == [100.0, 200.0, 500.0]


@pytest.mark.parametrize("which", ["worst", "other"])
def test_robust_margins_at_a_corner_equal_the_nominal_design_there(config, robust, which):
    """The set's numbers at a corner are those of `hcctrl design` run with that corner's
    parameters and the same gains: margins, mode damping."""
    point = robust.worst if which == "worst" else robust.points[7]
    assert point.corner
    for gains, check in ((robust.nominal_gains, point.nominal), (robust.robust_gains,
                                                                  point.robust)):
        d = _at(config, point, gains)
        assert check.gain_margin_dB == pytest.approx(d.loop.gain_margin_dB, rel=1e-9)
        assert check.phase_margin_deg == pytest.approx(d.loop.phase_margin_deg, rel=1e-9)
        assert check.cable_mode_damping == pytest.approx(
            d.to_json_dict()["cable_mode_damping_ratio"], rel=1e-9)


def test_robust_k_p_is_at_most_nominal_and_keeps_6_db_everywhere(robust):
    """The robust K_p is the largest with GM >= 6 dB at every point: never above the nominal
    K_p, >= 6 dB at all points and exactly 6 dB at the binding one."""
    assert robust.robust_gains.kp <= robust.nominal_gains.kp
    margins = [p.robust.gain_margin_dB for p in robust.points]
    assert min(margins) >= REQUIRED_GAIN_MARGIN_DB - 1e-9
    assert min(margins) == pytest.approx(REQUIRED_GAIN_MARGIN_DB, abs=1e-6)
    assert all(p.robust.hydraulic_damping > 0.0 for p in robust.points)


def test_worst_margin_is_the_soft_heavy_lightly_damped_corner(config, robust):
    """GM = 2 zeta_h omega_h / K_v with omega_h^2 = 4 beta A_p^2 / (V_t m_t) ((6.35)-(6.36)):
    least at the lowest beta and zeta_h, the largest dead volume and moving mass."""
    u = config.uncertainty
    w = robust.worst.values
    assert w["supply.oil_bulk_modulus_Pa"] == u.oil_bulk_modulus_min_Pa
    assert w["active.damping_ratio"] == u.damping_ratio_min
    assert w["active.dead_volume_m3"] == u.dead_volume_max_m3
    assert w["active.moving_mass_kg"] == u.moving_mass_max_kg
    assert robust.worst.nominal.gain_margin_dB < REQUIRED_GAIN_MARGIN_DB


def test_design_robust_json_keys_and_worst_case_reproduced_by_set(capsys, config, robust):
    """`hcctrl design --robust --json`: the `robust` object, and its worst_case as --set values
    reproduces the worst nominal gain margin."""
    sets = [f"{k}={v}" for k, v in LENGTHS.items()]
    assert main(["design", "--robust", "--json", *sum((["--set", s] for s in sets), [])]) == 0
    r = json.loads(capsys.readouterr().out)["robust"]
    for key in ("K_p_robust", "gain_margin_dB_worst_nominal", "gain_margin_dB_worst_robust",
                "worst_case"):
        assert key in r
    assert r["K_p_robust"] == pytest.approx(robust.robust_gains.kp, rel=1e-12)
    worst = [f"{k}={v!r}" for k, v in r["worst_case"].items()]
    args = ["design", "--json", "--set", f"controller.kp={r['K_p_nominal']!r}"]
    assert main(args + sum((["--set", s] for s in worst), [])) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["gain_margin_dB"] == pytest.approx(r["gain_margin_dB_worst_nominal"], rel=1e-9)


def _high_frequency_spool_m(result) -> float:
    """Std of the sample-to-sample spool change after 10 s [m]: a hydraulic limit cycle
    (omega_h ~ 100 rad/s at 20 Hz output) shows here, the wave-frequency motion does not."""
    x_v = result.series["spool_position_m"][result.time_s > 10.0]
    return float(np.std(np.diff(x_v)))


def test_worst_case_in_the_nonlinear_plant_nominal_gain_limit_cycles_robust_does_not(
        config, robust):
    """The worst corner (0.3 GPa, zeta_h 0.05, ...) in the plant, irregular sea, with the
    assumptions of (6.33) (a sharp critically lapped valve, no Coulomb friction): the nominal
    K_p (GM < 0 dB there) drives the hydraulic mode into a limit cycle (bounded by the
    orifice flows); the robust K_p keeps it quiet. With the baseline's 1 bar laminar orifice band and
    20 kN friction the nominal run is quiet too (measured: the band gives the valve a K_c > 0
    at null, damping (6.33) does not have) -- the linear worst case is conservative there."""
    short = {"sim.duration_s": 40.0, "sim.ramp_s": 5.0, "sim.transient_s": 10.0}
    sharp = {"friction.coulomb_N": 0.0, "sim.orifice_transition_bar": 0.01}
    worst = config.replace(**robust.worst.values, **short, **sharp)
    assert proportional_gain_for_margin(linearize_servo(worst)) == pytest.approx(
        robust.worst.k_p_6db, rel=1e-12)
    nominal = sim.run_simulation(worst, robust.nominal_gains)
    robust_run = sim.run_simulation(worst, robust.robust_gains)
    limit_cycle = compute_metrics(nominal).spool_max_fraction
    assert limit_cycle > 0.5  # measured 0.69: bounded by the orifices, not the spool stroke
    assert _high_frequency_spool_m(nominal) > 1e-3  # measured 5 mm per 50 ms sample
    m = compute_metrics(robust_run)
    assert m.stable and m.spool_max_fraction < 0.5 * limit_cycle
    assert _high_frequency_spool_m(robust_run) < 1e-4  # measured 7e-6 m
    baseline_worst = config.replace(**robust.worst.values, **short)
    assert compute_metrics(sim.run_simulation(baseline_worst, robust.robust_gains)).stable
