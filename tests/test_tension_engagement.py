"""The engagement's equivalent static-force step and the loop of its averaging (issue 14).

analysis.tension_engagement gives dF_eq = (F^(T) - F_c0) - J(T)/(K_I T_f) for a force
fluctuation e^{jwt} in closed form; checked against a direct integration of the estimator's
ODEs (F^' = (F_c - F^)/max(t, T_0), J' = K_I (1 - T_f/max(t, T_0)) (F_c - F^)), and in its
limits. The averaging loop of analysis.tension_search (constraint "engagement loop") is the
family frozen at the running mean's rates.
"""

from __future__ import annotations

import numpy as np
import pytest

from analysis.controller_resolution import resolved_position_gain
from analysis.lift import LiftFamily
from analysis.servo import linearize_servo
from analysis.tension_engagement import equivalent_step_kernel, equivalent_step_response
from analysis.tension_search import (
    ENGAGEMENT_SAMPLES,
    MIN_CABLE_MODE_DAMPING,
    DriftLoad,
    TensionSearch,
)
from hcctrl.config import load_config


def _integrated(omega: float, averaging_s: float, t_f: float, steps: int) -> complex:
    """dF_eq by the midpoint rule on the estimator's ODEs (F^ - F_c0 starts at the first
    sample, 1 for e^{jwt})."""
    t_0 = min(t_f, averaging_s)
    dt = averaging_s / steps
    eps, j = 1.0 + 0j, 0j
    for i in range(steps):
        t = (i + 0.5) * dt
        rate = 1.0 / max(t, t_0)
        half = eps + 0.5 * dt * rate * (np.exp(1j * omega * t) - eps)  # midpoint state
        e = np.exp(1j * omega * t) - half
        eps += dt * rate * e
        j += dt * (1.0 - t_f * rate) * e
    return eps - j / t_f


@pytest.mark.parametrize("omega, averaging_s, t_f", [(0.6, 60.0, 8.0), (0.3, 60.0, 256.0),
                                                     (1.5, 20.0, 4.0)])
def test_closed_form_equals_the_integrated_estimator(omega, averaging_s, t_f):
    """Both phases (exponential to T_0, cumulative mean after) and the J bookkeeping: the
    closed form with E1 agrees with a direct integration to 1e-4 of |G|."""
    closed = complex(equivalent_step_response(np.array([omega]), averaging_s, t_f)[0])
    direct = _integrated(omega, averaging_s, t_f, steps=12_000)
    assert abs(closed - direct) < 1e-4 * max(abs(closed), 1e-2)


def test_a_constant_force_error_is_the_static_error():
    """w -> 0: a constant force offset is wholly in the estimate and the integral collects
    nothing (e = 0), so dF_eq -> 1; no remedy (T_f = inf): dF_eq is the estimate's error."""
    g = equivalent_step_response(np.array([1e-6]), 60.0, 8.0)[0]
    assert abs(g - 1.0) < 1e-4
    no_remedy = equivalent_step_response(np.array([1e-6, 0.6]), 60.0, np.inf)
    assert abs(no_remedy[0] - 1.0) < 1e-4
    # the exponential mean over T of e^{jwt} from the first sample (T_0 = T without remedy)
    t = 60.0
    eps = np.exp(-1.0) + (np.exp(0.6j * t) - np.exp(-1.0)) / (1.0 + 0.6j * t)
    assert no_remedy[1] == pytest.approx(eps, rel=1e-12)


def test_the_kernel_is_the_cell_mean_of_the_squared_response():
    """The quadrature kernel averages |G|^2 over each node's cell: on a smooth density the
    weighted sum equals a fine-grid integral of |G|^2 to 1 %."""
    nodes = np.linspace(0.2, 2.0, 41)
    kernel = equivalent_step_kernel(nodes, 60.0, 8.0)
    fine = np.linspace(nodes[0] - 0.0225, nodes[-1] + 0.0225, 40_001)
    g2 = np.abs(equivalent_step_response(fine, 60.0, 8.0)) ** 2
    density = np.exp(-((fine - 0.8) / 0.3) ** 2)
    reference = np.trapezoid(g2 * density, fine)
    h = nodes[1] - nodes[0]
    assert np.sum(kernel * np.exp(-((nodes - 0.8) / 0.3) ** 2) * h) == pytest.approx(
        reference, rel=0.01)


def test_the_averaging_loop_is_the_family_frozen_at_the_running_means_rates():
    """Constraint "engagement loop": the rates run from 1/T to 1/T_0, T_0 = min(T_f, T), in
    ENGAGEMENT_SAMPLES steps; the least damping is that of the frozen members computed
    directly; P control alone at 10 m (the rates' feedback off) is unstable, the design's
    averaging loop is damped >= the floor."""
    config = load_config()
    lin = linearize_servo(config)
    family = LiftFamily(config, lin, resolved_position_gain(config), 10.0)
    w = np.linspace(0.2, 2.0, 41)
    search = TensionSearch(family, 0.0, w, np.ones_like(w), None, None, 1e-3,
                           DriftLoad(0.0, 0.0, 1.0, 1.0, averaging_s=60.0))
    q = search.q_of([2.17e-5, 2.17e-5], [1.77e-8, 1.77e-8], [8.0, 256.0], [128.0, 128.0])
    rates = search.engagement_rates(q)
    assert rates.shape == (2, ENGAGEMENT_SAMPLES)
    assert rates[0] == pytest.approx(np.geomspace(1 / 60.0, 1 / 8.0, ENGAGEMENT_SAMPLES))
    assert rates[1] == pytest.approx(np.full(ENGAGEMENT_SAMPLES, 1 / 60.0))
    (candidate, _) = search.evaluate(q)
    direct = []
    for r in rates[0]:
        poles, right = np.linalg.eig(family.a_matrix(np.array([2.17e-5, 1.77e-8, r, 1 / 128,
                                                               0.0])))
        weight = np.abs(right * np.linalg.inv(right).T)[family.load_states].sum(axis=0)
        weight[poles.imag < 0.0] = -np.inf
        mode = poles[np.argmax(weight)]
        direct.append(-mode.real / abs(mode) if np.all(poles.real < 0.0) else -np.inf)
    assert candidate.engagement_damping == pytest.approx(min(direct), rel=1e-9)
    assert candidate.engagement_damping >= MIN_CABLE_MODE_DAMPING
    p_only = np.linalg.eigvals(family.a_matrix(np.array([0.0, 0.0, 1.0, 0.5, 0.0])))
    assert np.max(p_only.real) > 1.0  # +1.25 1/s


def test_the_window_std_of_the_drift_is_the_sampled_one():
    """The objective's drift term: the closed-form std over the analysis window of the
    unit-step response dF_c0 -> z_lo (modal sums, only the modes alive in the window) equals
    the std of the response sampled densely (analysis.modal.step_response), to 0.2 %."""
    from analysis import modal
    from analysis.tension_search import _DF, _Z_LO

    config = load_config()
    family = LiftFamily(config, linearize_servo(config), resolved_position_gain(config), 500.0)
    w = np.linspace(0.2, 2.0, 41)
    search = TensionSearch(family, 0.0, w, np.ones_like(w), None, None, 1e-3,
                           DriftLoad(0.0, 0.0, 1.0, 1.0, window_s=(60.0, 540.0)))
    q = search.q_of([1e-4, 6.5e-5, 1e-5], 0.0, [8.0, 140.0, 2.0], [512.0, 8.0, 2.0])
    theta = np.concatenate([q, np.zeros((3, 1))], axis=1)
    _, _, m = search._modes(theta)
    b = family.b_matrix(theta)
    closed = search._window_std(m, b, np.ones(3))
    t = np.linspace(60.0, 540.0, 20_001)
    sampled = modal.step_response(m.poles, m.residues(b[..., _DF], family.c[_Z_LO]), 0.0, t)
    assert closed == pytest.approx(sampled.std(axis=1), rel=2e-3)
