"""The tension-design search (issue 14): the model it evaluates, the optimum it finds, and the
properties a design must have (a smaller uncertainty never gives a worse design)."""

from __future__ import annotations

import math

import control as ct
import numpy as np
import pytest

from analysis import modal
from analysis.lift import LiftFamily, lift_system
from analysis.loop import proportional_gain_for_margin
from analysis.quadrature import simpson_weights
from analysis.sea_inputs import tip_heave_spectrum
from analysis.servo import linearize_servo
from analysis.tension_feedback import tension_design_at
from analysis.tension_search import CONSTRAINTS, TensionSearch, margin_factors
from hcctrl.config import load_config
from hcctrl.controller import ControllerGains

GAINS = ControllerGains(kp=0.08, tension_integral_gain=1e-5, tension_proportional_gain=3e-7,
                        force_reference_time_s=5.0, integral_leak_time_s=7.0)


@pytest.mark.parametrize("spool", [None, 20.0])
def test_family_member_is_the_lift_system(spool):
    """The affine family (one interconnection, K_I, K_P, 1/T_f, 1/T_a, d entering as rank-one
    terms) has the transfer functions of :func:`lift_system` at any member, spool or not."""
    config = load_config(overrides=[] if spool is None else [f"valve.spool_frequency_hz={spool}"])
    lin = linearize_servo(config)
    family = LiftFamily(config, lin, 0.08, 100.0)
    w = np.logspace(-2, 3, 40)
    for gains, drag in ((GAINS, 3e3), (ControllerGains(kp=0.08), 0.0)):
        ref = lift_system(config, lin, gains, length_m=100.0, drag_N_s_m=drag,
                          force_error_input=True)(1j * w)
        got = family.system(gains, drag)(1j * w)
        assert np.max(np.abs(got - ref)) <= 1e-12 * np.max(np.abs(ref))


def test_family_is_affine_in_each_coordinate():
    """A(theta) at the midpoint of two members is the mean of theirs (exact, no products)."""
    config = load_config()
    family = LiftFamily(config, linearize_servo(config), 0.08, 500.0)
    a = family.coordinates(1e-5, 2e-7, 0.1, 0.3, 100.0)
    b = family.coordinates(3e-5, 0.0, 0.02, 0.05, 5000.0)
    mid = family.a_matrix(0.5 * (a + b))
    assert mid == pytest.approx(0.5 * (family.a_matrix(a) + family.a_matrix(b)), rel=1e-12,
                                abs=1e-12)


def test_modal_step_and_ramp_responses_match_python_control():
    """Closed-form sums sum r_i (e^{l t} - 1)/l and its integral against forced_response."""
    config = load_config()
    family = LiftFamily(config, linearize_servo(config), 0.0821, 500.0)
    theta = family.gains_coordinates(GAINS)
    a, b = family.a_matrix(theta), family.b_matrix(theta)
    m = modal.modes(a)
    r = m.residues(b[:, 1], family.c[1])
    t = np.linspace(0.0, 60.0, 601)
    sys = ct.ss(a, b[:, 1:2], family.c[1:2], family.d[1:2, 1:2])
    step = np.asarray(ct.step_response(sys, t).outputs, dtype=float).ravel()
    ramp = np.asarray(ct.forced_response(sys, t, t).outputs, dtype=float).ravel()
    assert modal.step_response(m.poles, r, 0.0, t) == pytest.approx(step, abs=1e-9 * np.max(
        np.abs(step)))
    assert modal.ramp_response(m.poles, r, 0.0, t) == pytest.approx(ramp, abs=1e-9 * np.max(
        np.abs(ramp)))


def test_simpson_weights_are_scipys_rule():
    """The search's quadrature is scipy's Simpson rule, uniform (closed form) or not."""
    from scipy.integrate import simpson

    for x in (np.linspace(0.2, 5.0, 41), np.sort(np.random.default_rng(2).uniform(0, 3, 24))):
        y = np.sin(3.0 * x) * np.exp(-x)
        assert simpson_weights(x) @ y == pytest.approx(simpson(y, x=x), rel=1e-12)


@pytest.fixture(scope="module")
def baseline_500():
    config = load_config()
    lin = linearize_servo(config)
    k_p = proportional_gain_for_margin(lin)
    return config, lin, k_p, tension_design_at(config, lin, k_p, length_m=500.0)


def _search_like(config, lin, k_p, point) -> TensionSearch:
    """A search with the design's model (same drag, loading, allowance, analysis window) to
    evaluate points."""
    from analysis.tension_feedback import _drift_load, _k_i_upper_limit, drift_loading

    w, s = tip_heave_spectrum(config)
    family = LiftFamily(config, lin, k_p, point.length_m)
    loading = drift_loading(config, config.winch.speed_m_s)
    return TensionSearch(family, point.attenuation_p_only.drag_N_s_m, w, s, None, None,
                         _k_i_upper_limit(family),
                         _drift_load(config, loading, point.drift_allowance_m))


def test_recommended_design_meets_every_constraint_exactly(baseline_500):
    """The margins hold on the whole segments [g/2, 2 g] (checked on a 4x finer sampling than
    the search's), the cable mode is damped, both drift bounds hold."""
    config, lin, k_p, point = baseline_500
    search = _search_like(config, lin, k_p, point)
    q = search.q_of(*point.gains, *point.remedy_s)
    fine = GAIN_FACTORS = 2.0 ** np.linspace(-1.0, 1.0, 33)
    assert len(GAIN_FACTORS) > len(margin_factors())
    for f in fine:
        scaled = q.copy()
        scaled[0] *= f
        assert np.max(np.linalg.eigvals(search.family.a_matrix(np.append(scaled, 0.0))).real) < 0
    assert point.integral_gain_lower_limit * 2.0 <= point.integral_gain_recommended
    assert point.integral_gain_recommended <= point.integral_gain_upper_limit / 2.0
    (c,) = search.evaluate(q[None])
    assert c.admissible
    assert point.mode_damping_recommended >= 0.3


def test_recommended_design_beats_an_independent_exhaustive_grid(baseline_500):
    """Issue 14: the recommended design is at least as good as the best admissible point of an
    exhaustive grid over (K_I, K_P, T_f, T_a), evaluated with the same model, within 0.2 point.
    The test grid is offset from the search grid (K_I by 2^(1/8), T by 2^(1/3))."""
    config, lin, k_p, point = baseline_500
    search = _search_like(config, lin, k_p, point)
    ref = point.integral_gain_upper_limit
    k_i = ref * 2.0 ** (-np.arange(1.125, 12.0, 0.5))
    t = 3.0 * 2.0 ** (np.arange(0.0, 7.5, 0.75))
    k_pt = np.array([0.0, 3e-9, 3e-8, 3e-7])
    grid = np.meshgrid(k_i, k_pt, t, t, indexing="ij")
    q = search.q_of(*(g.ravel() for g in grid))
    q = q[search.margins(q)]
    att = search.attenuation(q)
    order = np.argsort(-att)
    best = None
    for start in range(0, len(order), 64):
        for c in search.evaluate(q[order[start:start + 64]]):
            if c.admissible:
                best = c if best is None or c.attenuation > best.attenuation else best
        if best is not None:
            break
    assert best is not None
    recommended = search.evaluate(search.q_of(*point.gains, *point.remedy_s)[None])[0]
    assert recommended.attenuation >= best.attenuation - 2e-3


def test_smaller_load_mass_uncertainty_never_gives_a_worse_design():
    """Issue 14 with the load-mass estimate: u = 0.1 ... 0 designs no worse as u shrinks, and
    u = 0 (with the thesis's fixed, slow remedy) reproduces the exact-F_c0 design, 99.92 % at
    500 m."""
    base = load_config(overrides=["controller.static_force_estimate=load-mass"])
    lin = linearize_servo(base)
    k_p = proportional_gain_for_margin(lin)
    spectrum = tip_heave_spectrum(base)
    attenuation = []
    for u in (0.1, 0.05, 0.02, 0.01, 0.005, 0.001, 0.0):
        config = base.replace(**{"controller.load_mass_uncertainty": u})
        point = tension_design_at(config, lin, k_p, length_m=500.0, tip_spectrum=spectrum)
        attenuation.append(point.attenuation_recommended.attenuation)
        if point.status == "infeasible":
            assert point.binding_constraint in CONSTRAINTS
    assert all(b >= a - 1e-9 for a, b in zip(attenuation, attenuation[1:]))
    thesis = base.replace(**{"controller.load_mass_uncertainty": 0.0,
                             "controller.force_reference_time_s": 1e5,
                             "controller.integral_leak_time_s": 1e5})
    exact = tension_design_at(thesis, lin, k_p, length_m=500.0, tip_spectrum=spectrum)
    assert exact.attenuation_recommended.attenuation == pytest.approx(0.9992, abs=2e-4)


def test_infeasible_design_names_the_binding_constraint():
    """A 5 % load-mass error cannot meet a 0.1 m load-drift bound: the design says so, gives
    no tension feedback (no NaN) and the best design without that constraint."""
    config = load_config(overrides=["controller.static_force_estimate=load-mass"])
    lin = linearize_servo(config)
    point = tension_design_at(config, lin, proportional_gain_for_margin(lin), length_m=500.0)
    assert point.status == "infeasible"
    assert point.binding_constraint == "load drift"
    assert point.gains == (0.0, 0.0)
    assert point.without_binding is not None
    assert point.without_binding.attenuation > point.attenuation_p_only.attenuation
    row = point.to_json_dict()
    assert row["tension_design_status"] == "infeasible"
    assert math.isfinite(row["tension_integral_gain_recommended"])
