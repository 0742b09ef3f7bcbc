"""The engagement phase of the tension feedback in the nonlinear plant (issue 14 §2).

With ``controller.static_force_estimate = "measured"`` a run with tension feedback runs it from
t = 0 on the running mean of the measured cable force less the payout part of its set point,
and engages after ``controller.engagement_average_s`` with F^_c0 = that mean
(:mod:`sim.engagement`, :func:`sim.components.controller.engage`). Tested as physics: the
estimate is the cumulative mean; the tension feedback acts during the averaging (on a short
cable the averaging is stable where P control is not) and nothing jumps at t_e; the mean
measures the static force of t = 0 (6.4) during a payout, and a rope-weight error enters it as
the closed form says; both integrators engage alike; the slow transient after a static-force
error agrees with the linear drift peaks of :mod:`analysis.tension_search`.
"""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest

import analysis
import sim
from analysis.controller_resolution import recommended_tension_design, resolved_position_gain
from analysis.servo import linearize_servo
from analysis.tension_feedback import DriftLoading, tension_design_at
from hcctrl.app.runs import verification_run
from hcctrl.config import load_config
from hcctrl.controller import ControllerGains
from hcctrl.dimensioning import G, static_cable_force
from hcctrl.errors import ConfigError
from sim.engagement import quasi_static_load_path
from sim.metrics import compute_metrics

BASE = load_config(None, [])
CALM = {"sea.kind": "regular", "vessel.motion": "prescribed", "vessel.heave_amplitude_m": 0.0}
# the baseline's recommended design at 500 m (hcctrl design --json: K_I 1.005e-4, T_f 8 s,
# T_a 512 s), held here so that the runs need no design
K_I, T_F, T_A = 1.0054876870401295e-4, 8.0, 512.0
DESIGN = {"controller.tension_integral_gain": K_I, "controller.force_reference_time_s": T_F,
          "controller.integral_leak_time_s": T_A}
SHORT = {"sim.duration_s": 40.0, "sim.ramp_s": 5.0, "sim.transient_s": 5.0,
         "controller.engagement_average_s": 20.0}


@functools.lru_cache(maxsize=None)
def _run(items: tuple, integrator: str = "fixed") -> sim.SimulationResult:
    config = BASE.replace(**dict(items))
    return sim.run_simulation(config, analysis.resolve_controller(config), integrator=integrator)


def run(integrator: str = "fixed", **overrides) -> sim.SimulationResult:
    return _run(tuple(sorted(overrides.items())), integrator)


def test_the_averaging_is_the_cumulative_mean_of_the_cable_force_after_t_0():
    """F^' = (F_c - F^)/max(t, T_0), T_0 = min(T_f, t_e): from T_0 on, d(t F^)/dt = F_c, so
    t_e F^(t_e) - T_0 F^(T_0) = int_{T_0}^{t_e} F_c dt (the cumulative mean; trapezoid of the
    20 Hz output, to 1e-3 of the wave force's spread); before T_0 F^ starts at the first
    sample F_c(0), the static force of the equilibrium (6.4)."""
    t_f = 4.0
    r = run(**SHORT, **{**DESIGN, "controller.force_reference_time_s": t_f})
    s, t = r.series, r.time_s
    estimate, force = s["static_force_estimate_N"], s["cable_force_N"]
    assert estimate[0] == pytest.approx(static_cable_force(BASE), rel=1e-12)
    i_0 = int(np.searchsorted(t, t_f - 1e-9))
    i_e = int(np.searchsorted(t, r.engagement_time_s - 1e-9))
    integral = float(np.trapezoid(force[i_0:i_e + 1], t[i_0:i_e + 1]))
    identity = t[i_e] * estimate[i_e] - t[i_0] * estimate[i_0]
    spread = float(np.ptp(force[:i_e]))
    assert spread > 100.0  # the waves move the force: the identity is not trivially met
    assert identity == pytest.approx(integral, abs=1e-3 * spread * t[i_e])


def test_the_tension_feedback_acts_during_the_averaging_and_nothing_jumps_at_t_e():
    """The loop of the averaging is the damped one: the reference shift x_t = -I - K_P e acts
    before t_e (the run differs from the P-only one), and at t_e every state is continuous
    (bumpless): the shift's step over the output interval at t_e is no larger than its steps
    over the neighbouring intervals."""
    k_pt = 1.0e-6  # m/N
    r = run(**SHORT, **DESIGN, **{"controller.tension_proportional_gain": k_pt})
    p_only = run(**SHORT)
    s = r.series
    shift = s["piston_reference_m"] + 0.5 * s["tip_heave_m"]  # ideal sensor: x_d = -z/2 + x_t
    i_e = int(np.searchsorted(r.time_s, r.engagement_time_s - 1e-9))
    assert np.max(np.abs(shift[:i_e])) > 1e-3
    assert not np.allclose(s["load_position_m"][:i_e], p_only.series["load_position_m"][:i_e],
                           rtol=0, atol=1e-5)
    steps = np.abs(np.diff(shift[i_e - 20:i_e + 21]))
    assert steps[20] <= 1.5 * max(np.max(steps[:20]), np.max(steps[21:]))
    assert r.analysis_start_s == pytest.approx(r.engagement_time_s + SHORT["sim.transient_s"])


# the recommended design of the baseline at 10 m (hcctrl design --json --set cable.length_m=10)
SHORT_CABLE = {"cable.length_m": 10.0, "controller.tension_integral_gain": 2.1738465091288196e-05,
               "controller.tension_proportional_gain": 1.7686593562079934e-08,
               "controller.force_reference_time_s": 256.0,
               "controller.integral_leak_time_s": 128.0}


def test_on_a_short_cable_the_averaging_loop_is_stable_where_p_control_is_not():
    """Issue 14 (a): at 10 m the P loop alone leaves the cable-load mode growing (pole +1.25
    1/s, fig. 6.15); the averaging runs the tension feedback, so the load's motion over the
    averaging stays bounded (std below 3 % of the tip's) while the P-only run's grows to
    the end stops or non-physical."""
    averaged = compute_metrics(run(**SHORT, **SHORT_CABLE))
    assert averaged.stable and not averaged.end_stop_hit
    r = run(**SHORT, **SHORT_CABLE)
    before = r.time_s < r.engagement_time_s
    load, tip = r.series["load_position_m"][before], r.series["tip_heave_m"][before]
    assert np.std(load) < 0.03 * np.std(tip)
    p_only = compute_metrics(run(**SHORT, **{"cable.length_m": 10.0}))
    assert not p_only.stable or p_only.end_stop_hit or p_only.load_heave_std_m > 0.1 * np.std(tip)


ROPE = {"cable.mass_per_length_kg_m": 38.51, "cable.submerged_mass_per_length_kg_m": 33.59,
        "cable.ea_N": 4.055e8, "winch.speed_m_s": 0.5, **CALM}  # examples/steel_wire_rope.toml


def test_the_mean_measures_the_static_force_of_t_0_during_a_payout():
    """(6.4): the static force grows with the rope paid out (w g payout); the mean of the
    cable force less the set point's payout part over the engagement phase, taken while the
    winch starts and pays out, is F_c0 at t = 0: its error is < 2 % of what the plain mean of
    the cable force would be off (the rope paid out meanwhile and the inertia of the winch's
    start), the rest is the cable-load oscillation the start leaves."""
    r = run(**SHORT, **DESIGN, **ROPE)
    m = compute_metrics(r)
    before = r.time_s < r.engagement_time_s
    plain = float(np.mean(r.series["cable_force_N"][before])) - static_cable_force(r.config)
    assert abs(plain) > 1.5e3
    assert abs(m.static_force_estimate_error_N) < 0.02 * abs(plain)


def test_a_rope_weight_error_biases_the_mean_less_than_open_loop():
    """With the controller believing w^ != w (``controller.rope_weight_estimate_kg_m``), the
    set point's payout part is w^ g payout, so an open-loop mean of F_c less it would move by
    (w - w^) g mean(payout) over [0, t_e]. The tension feedback runs during the averaging and
    regulates the cable force toward the believed set point (through the load's drag and
    inertia during the payout), so the estimate moves the same way but by less."""
    believed = 1.05 * 33.59
    r = run(**SHORT, **DESIGN, **ROPE, **{"controller.rope_weight_estimate_kg_m": believed})
    exact = compute_metrics(run(**SHORT, **DESIGN, **ROPE)).static_force_estimate_error_N
    before = r.time_s < r.engagement_time_s
    open_loop = (33.59 - believed) * G * float(np.mean(r.series["winch_payout_m"][before]))
    shift = compute_metrics(r).static_force_estimate_error_N - exact
    assert 0.05 < shift / open_loop < 1.0


def test_both_integrators_engage_alike():
    """solve_ivp integrates [0, t_e] and [t_e, T] with the reset between: the estimate at t_e
    and the engaged motion agree with the fixed RK4 path (to its truncation error).

    A 5 s averaging and 10 s after it: the claim is the reset between the two solve_ivp
    spans, which any t_e exercises, and the engaged transient's moving average (over
    T_e = 5 s) has two averaging windows after t_e; the reference path at rtol 1e-10 costs
    in proportion to the run (4 s of CPU here against 9 s for 30 s with T_e = 10 s)."""
    t_e = 5.0
    short = {**SHORT, **DESIGN, **CALM, "winch.speed_m_s": 0.5, "sim.duration_s": 15.0,
             "controller.engagement_average_s": t_e}
    fixed, ref = run(**short), run("reference", **short)
    assert ref.engagement_time_s == fixed.engagement_time_s == pytest.approx(t_e)
    i_e = int(round(t_e * BASE.sim.output_rate_hz))
    estimate = fixed.series["static_force_estimate_N"]
    # 2 N (2e-6 of F_c0), far below the estimate's own error that the design tolerates (its
    # standard error of the mean, 1-20 N): the piston's Karnopp stick-slip (section 6.3)
    # chatters differently on the two paths and leaves up to ~1 N in the mean force, at any
    # step (measured: 0.4 N at dt_s = 2 ms, 0.5 N at 0.5 ms against solve_ivp at rtol 1e-10,
    # with T_e = 10 s; 0.07 N there at the default step, 2e-8 N in this shorter run)
    assert ref.series["static_force_estimate_N"][i_e] == pytest.approx(estimate[i_e], abs=2.0)
    assert estimate[i_e] != estimate[i_e - 1]  # the sample at t_e is the engaged one
    # the load to 0.1 mm; the piston's stick-slip (Karnopp friction, section 6.3) chatters
    # differently on the two paths at the 1 mm level (measured 3e-5 m on the load over 30 s,
    # 3e-6 m over this run), its slow transient agrees
    np.testing.assert_allclose(ref.series["load_position_m"], fixed.series["load_position_m"],
                               rtol=0, atol=1e-4)
    a, b = compute_metrics(fixed), compute_metrics(ref)
    # the transient's peaks to 1 % (the chatter: measured 0.1 % over 30 s) with a floor of
    # 0.1 mm, the load's tens of micrometres here (the bound it is judged against: 0.1 m)
    assert b.engagement_piston_peak_m == pytest.approx(a.engagement_piston_peak_m, rel=1e-2,
                                                       abs=1e-4)
    assert b.engagement_load_drift_m == pytest.approx(a.engagement_load_drift_m, rel=1e-2,
                                                      abs=1e-4)


def test_load_mass_runs_engage_at_t_0_and_keep_the_window():
    """"load-mass": today's controller, engaged from t = 0 on the believed load mass; the
    analysis window starts at sim.transient_s."""
    r = run(**SHORT, **DESIGN, **{"controller.static_force_estimate": "load-mass"})
    assert r.engagement_time_s == 0.0
    assert r.analysis_start_s == pytest.approx(SHORT["sim.transient_s"])
    shift = r.series["piston_reference_m"] + 0.5 * r.series["tip_heave_m"]
    assert np.max(np.abs(shift[r.time_s < 10.0])) > 1e-4  # the tension terms act from the start


def test_p_only_runs_have_no_engagement():
    """Nothing engages without tension feedback: the transient keys are NaN (null in JSON)."""
    m = compute_metrics(run(**SHORT))
    assert math.isnan(m.engagement_piston_peak_m) and math.isnan(m.engagement_load_drift_m)
    assert m.analysis_start_s == pytest.approx(5.0)


def test_a_run_too_short_for_the_engagement_is_refused_naming_the_keys():
    """Config validation: with tension feedback and the measured estimate the analysis window
    starts sim.transient_s after the engagement; a run shorter than that is refused."""
    with pytest.raises(ConfigError) as err:
        BASE.replace(**DESIGN, **{"sim.duration_s": 100.0})
    text = str(err.value)
    for key in ("sim.duration_s", "controller.engagement_average_s", "sim.transient_s"):
        assert key in text
    # the plant refuses it too when the gains come from the design, not the config
    gains = ControllerGains(kp=0.1, tension_integral_gain=K_I, force_reference_time_s=T_F,
                            integral_leak_time_s=T_A, static_force_estimate="measured")
    with pytest.raises(ConfigError, match="engagement_average_s"):
        sim.run_simulation(BASE.replace(**{"sim.duration_s": 100.0}), gains)


def test_simulate_json_reports_the_engagement_transient():
    """``hcctrl simulate --json``: engagement_piston_peak_m and engagement_load_drift_m (and
    the estimate) for a run with tension feedback."""
    payload = verification_run(BASE.replace(**SHORT, **DESIGN)).payload()
    for key in ("engagement_piston_peak_m", "engagement_load_drift_m", "engagement_time_s",
                "static_force_estimate_N", "static_force_estimate_error_N"):
        assert isinstance(payload[key], float) and math.isfinite(payload[key]), key
    assert payload["engagement_time_s"] == pytest.approx(20.0)


def test_quasi_static_load_path_is_the_payout_and_the_stretch_of_6_2():
    """-payout less the growth of F_c0(L) L / EA: at rest 0, and for the baseline rod (no
    rope weight) F_c0 dL / EA."""
    payout = np.array([0.0, 100.0])
    path = quasi_static_load_path(BASE, payout)
    assert path[0] == 0.0
    assert path[1] == pytest.approx(-100.0 - static_cable_force(BASE) * 100.0 / BASE.cable.ea_N)


@pytest.mark.parametrize("mass_error_kg", [2.0, 4.0])
def test_drift_after_a_static_force_error_agrees_with_the_linear_drift_peaks(mass_error_kg):
    """The slow excursion after a static-force error dF (here a believed load mass off by a
    few kg, engaged at t = 0 in calm water) against the linear design's drift peaks for the
    same dF (analysis.tension_search: sup_t dF |s(t)| of the step response dF_c0 -> x_p,
    z_lo): within 20 % (the nonlinear measure is a 60 s moving average, the linear one the
    instantaneous peak; friction and the drag are in the plant only)."""
    config = BASE.replace(**CALM, **DESIGN, **{
        "controller.static_force_estimate": "load-mass", "sim.duration_s": 400.0,
        "controller.load_mass_estimate_kg": BASE.load.mass_kg + mass_error_kg})
    m = compute_metrics(sim.run_simulation(config, analysis.resolve_controller(config)))
    loading = DriftLoading("load-mass", mass_error_kg * G, math.nan, 0.0, 0.0)
    sea = BASE.replace(**DESIGN)  # the drift responses do not depend on the sea
    point = tension_design_at(sea, linearize_servo(sea), resolved_position_gain(sea),
                              length_m=500.0, fixed={"k_i": K_I, "k_pt": 0.0, "t_f": T_F,
                                                     "t_a": T_A}, loading=loading)
    assert point.status == "ok"
    assert m.engagement_piston_peak_m == pytest.approx(point.drift_peak_m, rel=0.2)
    assert m.engagement_load_drift_m == pytest.approx(point.load_drift_peak_m, rel=0.2)


# --- issue 14 §3: the baseline and the 3-hour drift runs (slow) --------------------------------

BASELINE_ERROR = {"controller.load_mass_estimate_kg": 1.05 * BASE.load.mass_kg}  # belief 5 % off


@functools.lru_cache(maxsize=None)
def _baseline_run(length_m: float, duration_s: float):
    config = BASE.replace(**{"cable.length_m": length_m, "sim.duration_s": duration_s},
                          **BASELINE_ERROR)
    gains = analysis.resolve_controller(config, tension="recommended")
    point = recommended_tension_design(config)
    return point, compute_metrics(sim.run_simulation(config, gains))


@pytest.mark.slow
def test_baseline_engagement_stays_within_both_drift_bounds():
    """Issue 14 §3 baseline (500 m, measured estimate, the controller's load mass 5 % off):
    predicted irregular attenuation >= 99.5 %; in the 600 s run the engagement measures the
    static force (the belief does not matter) and its transient stays within the piston
    allowance and the load's 0.1 m (measured: error 2.0 N, piston 0.011 m of 0.89 m, load
    0.001 m)."""
    point, m = _baseline_run(500.0, 600.0)
    assert point.attenuation_recommended.attenuation >= 0.995
    assert abs(m.static_force_estimate_error_N) < point.drift.step_N
    assert m.engagement_piston_peak_m <= point.drift_allowance_m
    assert m.engagement_load_drift_m <= BASE.controller.load_drift_limit_m
    assert m.stable and not m.end_stop_hit


@pytest.mark.slow
def test_baseline_nonlinear_run_within_half_a_point_of_the_prediction():
    """Issue 14 §3: the nonlinear 600 s run within 0.5 point of the predicted attenuation,
    which counts the engagement's drift over the run's window (measured: 99.52 % against
    99.51 % predicted; the former objective, the wave band alone, recommended T_a = 512 s:
    99.70 % predicted, 98.75 % run)."""
    point, m = _baseline_run(500.0, 600.0)
    assert abs(m.attenuation - point.attenuation_recommended.attenuation) <= 0.005


@pytest.mark.slow
@pytest.mark.parametrize("length_m", [10.0, 100.0, 500.0, 3000.0])
def test_three_hour_runs_keep_the_mean_piston_within_10_percent_of_the_stroke(length_m):
    """Issue 14 §3: 3-hour runs with the recommended design at each length, measured estimate
    (the belief 5 % off): the mean piston within +-10 % of the stroke, no end stop."""
    _, m = _baseline_run(length_m, 10800.0)
    assert m.completed and not m.end_stop_hit
    assert abs(m.piston_mean_m) <= 0.1 * BASE.active.stroke_m
