"""Lowering through the cable lengths (``hcctrl lower``): winch profile, gain schedule, windows.

Physics checked: the winch's payout profile integrates (speed = d payout/dt, stop exactly at the
end length); a lowering at zero speed is the constant-length run of ``hcctrl simulate``; the
energy audit closes with the winch's work; the resonance crossings sit where omega_c(L) of
(6.3) meets the wave band, at the time the payout profile reaches them; the scheduled tension
gains stay inside the linear stability limits of section 6.7 at every length where the fixed
gains of the target depth leave them, and the nonlinear run shows the difference.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from conftest import EXACT_STATIC_FORCE

import analysis
from analysis.loop import proportional_gain_for_margin
from analysis.resonance import resonance_length
from analysis.servo import linearize_servo
from analysis.tension_feedback import tension_gain_limits
from hcctrl.app.cli import main
from hcctrl.app.lowering import gain_table, lowering_config, lowering_gains, lowering_run
from hcctrl.app.runs import verification_run
from hcctrl.config import load_config
from hcctrl.controller import TensionGainTable
from hcctrl.dimensioning import G
from sim import run_simulation
from sim.components.mechanics import winch_payout
from sim.windows import length_windows

# a short lowering through the short, stiff cables where the 3000 m gains fail (the default
# suite); the full 50 -> 3000 m deployment is the slow test at the end
SHORT = {"lowering.end_length_m": 400.0, "lowering.speed_m_s": 2.0, "sim.transient_s": 20.0}


def _short(baseline, **more):
    return baseline.replace(**{**SHORT, **more})


def _schedule(config):
    """The tension schedule at the lowering's knots (the end length among them), computed once
    for a test's gain modes and runs (lowering's ``schedule`` argument, as the report shares
    its own), and the run's config it belongs to."""
    run_config = lowering_config(config)
    return run_config, gain_table(run_config,
                                  analysis.resolve_controller(run_config, tension="off"))[1]


def test_winch_profile_integrates_and_stops_at_the_end_length():
    """Raised-cosine start and stop: payout' = speed, speed' = acceleration (finite
    differences), full speed in between, and the winch at rest exactly D after D/v + T."""
    speed, distance, ramp = 0.5, 100.0, 10.0
    t = np.linspace(0.0, distance / speed + ramp + 5.0, 40001)
    s, v, a = np.array([winch_payout(ti, speed, distance, ramp) for ti in t]).T
    dt = t[1] - t[0]
    np.testing.assert_allclose(np.gradient(s, dt), v, atol=2e-5)
    np.testing.assert_allclose(np.gradient(v, dt), a, atol=2e-4)
    assert np.max(v) == pytest.approx(speed) and np.max(a) == pytest.approx(
        speed * math.pi / (2.0 * ramp))
    stop = distance / speed + ramp
    assert np.all(s[t >= stop] == distance) and np.all(v[t >= stop] == 0.0)
    cruise = (t > ramp) & (t < stop - ramp)
    np.testing.assert_allclose(s[cruise], speed * (t[cruise] - ramp / 2.0))  # v (t - T/2)


def test_zero_speed_lowering_equals_simulate_at_the_start_length(baseline):
    """With lowering.speed_m_s = 0 and a hold, the lowering is the constant-length run of
    ``hcctrl simulate`` (same composition, same gains), to the last digit."""
    config = baseline.replace(**{"lowering.start_length_m": 200.0, "lowering.end_length_m": 200.0,
                                 "lowering.speed_m_s": 0.0, "lowering.hold_s": 150.0,
                                 "cable.mass_per_length_kg_m": 3.6})
    low = lowering_run(config, "scheduled")
    k_i, k_pt = low.gain_table.integral_gains[0], low.gain_table.proportional_gains[0]
    assert low.gain_table.lengths_m[0] == 200.0 and k_i > 0.0
    single = verification_run(config.replace(**{
        "cable.length_m": 200.0, "sim.duration_s": 150.0,
        "controller.tension_integral_gain": k_i, "controller.tension_proportional_gain": k_pt,
        "controller.force_reference_time_s": low.gains.force_reference_time_s,
        "controller.integral_leak_time_s": low.gains.integral_leak_time_s}))
    a, b = low.result, single.result
    assert np.array_equal(a.time_s, b.time_s)
    for name in a.series:
        assert np.array_equal(a.series[name], b.series[name]), name
    assert a.energy == b.energy
    assert [w.phase for w in low.windows] == ["hold"]


def test_energy_audit_closes_with_the_winch_work(baseline):
    """Lowering 50 -> 400 m with cable mass: the audit closes, and the winch's work is the
    payout against the tension, -int F_c dL, up to the strain and cable-mass terms (< 1 %)."""
    low = lowering_run(_short(baseline, **{"cable.mass_per_length_kg_m": 3.6}), "scheduled")
    r = low.result
    assert r.completed and r.energy_balance_error < 1e-4
    payout_work = -np.trapezoid(r.series["cable_force_N"], r.series["winch_payout_m"])
    assert r.energy["winch_work"] == pytest.approx(payout_work, rel=1e-2)
    assert payout_work < -3.3e8  # ~ -F_c0 * 350 m


def test_set_point_follows_the_submerged_cable_weight(baseline):
    """(6.4), with the drift remedy's tracking off (``EXACT_STATIC_FORCE``: the set point is the
    payout model alone): F_c0(L) = (M_lo + mu L - rho V) g. The tension feedback's set point grows by mu g
    per metre paid out and, at cruise speed v, sits below F_c0(L) by the drag (6.5) of a load
    sinking at v, 1/2 rho C_d A_p v^2; the measured cable force follows it: its mean over each
    50 m window at cruise is within 0.1 % of the set point, with no drift of the piston
    toward its stops."""
    mu, speed = 3.6, SHORT["lowering.speed_m_s"]
    exact = load_config(overrides=EXACT_STATIC_FORCE)
    low = lowering_run(_short(exact, **{"cable.mass_per_length_kg_m": mu}), "scheduled")
    s, t = low.result.series, low.result.time_s
    ramp = baseline.winch.ramp_s
    cruise = (t > ramp) & (t < t[-1] - ramp)
    slope = np.polyfit(s["cable_length_m"][cruise], s["cable_force_set_point_N"][cruise], 1)[0]
    # (the drag at the load's quasi-static speed, which includes the new cable's stretch
    # rate, adds -2 h v^2 (2 mu g / EA) = -1.2e-3 N/m)
    assert slope == pytest.approx(mu * G, rel=1e-4)
    load = baseline.load
    drag = 0.5 * load.water_density_kg_m3 * load.drag_coefficient * load.projected_area_m2 \
        * speed ** 2
    at_cruise = [w for w in low.windows if w.time_end_s < t[-1] - ramp]
    assert len(at_cruise) >= 4
    for w in at_cruise:
        inside = (t >= w.time_start_s) & (t <= w.time_end_s)
        static = (load.mass_kg + mu * s["cable_length_m"][inside]
                  - load.water_density_kg_m3 * load.volume_m3) * G
        set_point = s["cable_force_set_point_N"][inside]
        np.testing.assert_allclose(set_point, static - drag, atol=0.02 * drag)
        assert np.mean(s["cable_force_N"][inside]) == pytest.approx(np.mean(set_point),
                                                                    rel=1e-3)
    assert max(max(abs(w.piston_min_m), abs(w.piston_max_m)) for w in low.windows) < 0.6


def test_resonance_crossing_is_where_omega_c_meets_the_band_edge(baseline):
    """A lowering 1100 -> 1300 m crosses the upper edge of the half-power band at
    L = EA / (M w^2) (6.3) and reaches it at t = (L - L0)/v + T/2 on the payout profile."""
    config = baseline.replace(**{"lowering.start_length_m": 1100.0,
                                 "lowering.end_length_m": 1300.0, "lowering.speed_m_s": 2.0,
                                 "sim.transient_s": 20.0})
    low = lowering_run(config, "p-only")
    (crossing,) = low.crossings
    assert crossing.what == "band_upper"
    omega = low.band_rad_s[1]
    mass = baseline.load.mass_kg + baseline.load.added_mass_kg
    assert crossing.length_m == pytest.approx(baseline.cable.ea_N / (mass * omega ** 2))
    assert crossing.length_m == pytest.approx(resonance_length(baseline, omega))
    expected_t = (crossing.length_m - 1100.0) / 2.0 + baseline.winch.ramp_s / 2.0
    assert crossing.time_s == pytest.approx(expected_t, abs=0.06)  # output interval 0.05 s


def test_scheduled_gains_stable_where_fixed_end_depth_gains_fail():
    """Section 6.7, on the thesis's assumption of an exact static force (no drift criterion,
    ``EXACT_STATIC_FORCE``): the integral tension gain recommended for the end depth (400 m in
    this short lowering, :data:`SHORT`; 3000 m in the thesis) lies above the upper stability
    limit of the short cables (K_I,upper ~ L), so lowered from 50 m on the end depth's gains
    the force loop is unstable; the nonlinear plant shows it as a spool-saturated
    limit cycle with +-20 % cable-force swings, while the scheduled gains keep every window
    stable and the force within 5 % of static."""
    config = _short(load_config(overrides=EXACT_STATIC_FORCE))
    lin = linearize_servo(config)
    kp = proportional_gain_for_margin(lin)
    run_config, schedule = _schedule(config)
    fixed_gains, _ = lowering_gains(run_config, "fixed", schedule)
    k_i_end = fixed_gains.tension_integral_gain
    assert tension_gain_limits(config, lin, kp, length_m=100.0)[1] < k_i_end

    scheduled = lowering_run(config, "scheduled", schedule)
    fixed = lowering_run(config, "fixed", schedule)
    assert scheduled.stable and all(w.stable for w in scheduled.windows)
    for w in scheduled.windows:
        assert abs(w.cable_force_max_N / w.cable_force_static_N - 1.0) < 0.05
        assert w.spool_saturation_fraction == 0.0
    short = [w for w in fixed.windows if w.length_end_m <= 200.0]
    assert short and not any(w.stable for w in short)
    assert all(w.spool_saturation_fraction > 0.5 for w in short)
    assert all(w.cable_force_max_N > 1.15 * w.cable_force_static_N for w in short)


def test_drift_limited_gains_are_admissible_at_every_depth(baseline):
    """With the drift criterion of issue 10 and the remedy designed at the start length and
    held, the recommended K_I beyond the start is nearly the same at every length (within
    10 %: the drift and the remedy, not the cable, set it) and, like the start's, below the
    short cables' upper stability limit, so the end length's gains are stable at 50 m too, and
    both gain modes keep every window of a lowering stable."""
    config = _short(baseline)
    lin = linearize_servo(config)
    kp = proportional_gain_for_margin(lin)
    upper_50 = tension_gain_limits(config, lin, kp, length_m=50.0)[1]
    run_config, schedule = _schedule(config)
    fixed_gains, _ = lowering_gains(run_config, "fixed", schedule)
    assert fixed_gains.tension_integral_gain < upper_50
    _, table = lowering_gains(run_config, "scheduled", schedule)
    k_i = np.array(table.integral_gains)
    beyond = k_i[np.array(table.lengths_m) > run_config.lowering.start_length_m]
    assert beyond.max() / beyond.min() < 1.1
    assert k_i.max() < upper_50
    for mode in ("scheduled", "fixed"):
        run = lowering_run(config, mode, schedule)
        assert run.stable and all(w.stable for w in run.windows), mode


def test_a_gain_change_does_not_kick_the_piston(baseline):
    """Bumpless scheduling: K_I quadrupled between two knots 2 m apart, crossed in 1 s at
    2 m/s; K_I enters the rate of the integral term, so the piston reference moves no faster
    across the switch than in the 20 s before it."""
    config = lowering_config(_short(baseline))
    gains, _ = lowering_gains(config, "p-only")
    k_i = 2e-5  # 4 k_i stays below half the upper stability limit at 100 m (1.7e-4)
    table = TensionGainTable(lengths_m=(99.0, 101.0), integral_gains=(k_i, 4.0 * k_i),
                             proportional_gains=(0.0, 0.0))
    r = run_simulation(config, gains, gain_table=table)
    x_d, length, t = (r.series["piston_reference_m"], r.series["cable_length_m"], r.time_s)
    t_switch = t[np.searchsorted(length, 100.0)]
    step = np.abs(np.diff(x_d))
    across = step[(t[1:] > t_switch - 1.0) & (t[1:] < t_switch + 1.0)]
    before = step[(t[1:] > t_switch - 21.0) & (t[1:] < t_switch - 1.0)]
    assert np.max(across) <= 1.5 * np.max(before)


def test_windows_cut_the_run_by_cable_length(baseline):
    """Windows of lowering.window_m from the start length (the last one shorter), each
    judged only on samples after the transient, plus the hold at the end length."""
    config = _short(baseline, **{"lowering.end_length_m": 330.0, "lowering.hold_s": 30.0,
                                 "lowering.window_m": 100.0})
    low = lowering_run(config, "p-only")
    spans = [(w.phase, w.length_start_m, w.length_end_m) for w in low.windows]
    assert spans == [("payout", 50.0, 150.0), ("payout", 150.0, 250.0),
                     ("payout", 250.0, 330.0), ("hold", 330.0, 330.0)]
    assert low.windows[0].time_start_s >= 20.0
    hold = low.windows[-1]
    assert hold.time_end_s == pytest.approx(low.result.time_s[-1])
    assert hold.time_end_s - hold.time_start_s == pytest.approx(30.0, abs=0.1)
    again = length_windows(low.result, 100.0)
    assert again == low.windows


def test_lower_json_has_the_issue_keys(baseline, capsys, tmp_path):
    argv = ["lower", "--set", "lowering.end_length_m=250", "--set", "lowering.speed_m_s=2",
            "--set", "sim.transient_s=20", "--gains", "p-only", "--json", "--out",
            str(tmp_path)]
    assert main(argv) == 0
    data = json.loads(capsys.readouterr().out)
    assert {"windows", "resonance_crossings", "events", "energy_balance_error"} <= data.keys()
    for w in data["windows"]:
        assert {"length_start_m", "length_end_m", "attenuation", "cable_force_min_N",
                "cable_force_max_N", "slack_fraction", "stable"} <= w.keys()
        assert w["dynamic_amplification_factor"] == pytest.approx(  # issue 17 §4: F_max/F_static
            w["cable_force_max_N"] / w["cable_force_static_N"], rel=1e-12)
    csv = (tmp_path / "windows.csv").read_text().splitlines()
    assert "dynamic_amplification_factor" in csv[0].split(",")
    assert len(csv) == len(data["windows"]) + 1 and csv[0].startswith("phase,length_start_m")
    for name in ("lowering_tension", "lowering_stroke"):
        assert (tmp_path / f"{name}.png").stat().st_size > 0


@pytest.mark.parametrize("argv, field", [
    (["--set", "lowering.end_length_m=20"], "lowering.end_length_m"),
    (["--set", "lowering.speed_m_s=0"], "lowering.hold_s"),
    (["--set", "lowering.speed_m_s=-1"], "lowering.speed_m_s"),
    (["--gains", "pid"], "--gains"),
])
def test_bad_lowering_input_exits_2_with_one_line(argv, field, capsys):
    assert main(["lower", *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and field in err


@pytest.mark.slow
def test_full_lowering_scheduled_stable_through_the_resonance_band():
    """On the thesis's assumption of an exact static force (``EXACT_STATIC_FORCE``: the
    attenuation-optimal gains, no drift criterion), the baseline lowered 50 -> 3000 m at
    0.5 m/s (5910 s): the scheduled gains keep every
    window stable through the resonance band of (6.3) (1148-3383 m: the upper band edge at
    1148 m and the modal frequency at 2166 m are crossed), where the fixed 3000 m gains leave
    the cables up to ~1500 m in a spool-saturated limit cycle (measured at bb9405a: spool at
    its limit > 98 % of each window up to 1000 m, cable force 631-1291 kN at 50-100 m)."""
    baseline = load_config(overrides=EXACT_STATIC_FORCE)
    scheduled = lowering_run(baseline, "scheduled")
    assert scheduled.stable and scheduled.result.energy_balance_error < 1e-4
    assert [c.what for c in scheduled.crossings] == ["band_upper", "modal"]
    assert min(w.attenuation for w in scheduled.windows) > 0.98
    fixed = lowering_run(baseline, "fixed")
    short = [w for w in fixed.windows if w.length_end_m <= 1000.0]
    assert short and not any(w.stable for w in short)
