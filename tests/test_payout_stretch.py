"""The winch's start and stop without load motion: the sheave feedforward of the cable's
stretch (issue 14 §3; ``controller.stretch_feedforward``,
:func:`sim.components.controller.stretch_feedforward`).

Physics checked, on the steel wire rope example (examples/steel_wire_rope.toml): while the winch
accelerates the payout, the set point (6.4) along the payout adds the inertia
-(M + mu L) a (1 + c) of the load and the lumped cable (and the drag (6.5) of the load's
quasi-static speed), which stretches the cable (6.2) by dF L / EA; the compensator's sheave
lengthens the cable's path by 2 x (fig. 6.1), so x_ff = dF L / (2 EA) is the closed form the
piston reference must carry, and with it the load follows its quasi-static path through the
start and the stop, where without it the load sinks (or rises) by the stretch and rings the
cable-load mode (6.3). The lowering's stop window is then within 2 points of its neighbours.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from hcctrl.app.lowering import lowering_config, lowering_gains, lowering_run
from hcctrl.config import load_config
from hcctrl.dimensioning import G, static_cable_force
from hcctrl.payout import quasi_static_load_path
from sim import run_simulation
from sim.components.mechanics import winch_payout

STEEL = "examples/steel_wire_rope.toml"
CALM = {"sea.kind": "regular", "vessel.motion": "prescribed", "vessel.heave_amplitude_m": 0.0}


def _payout(start_m: float, speed: float, ramp_s: float, **more):
    """A 100 m payout from ``start_m`` of the steel rope, stopping over ``ramp_s``, then 30 s
    at rest."""
    return load_config(STEEL).replace(**{
        "lowering.start_length_m": start_m, "lowering.end_length_m": start_m + 100.0,
        "lowering.speed_m_s": speed, "winch.ramp_s": ramp_s, "lowering.hold_s": 30.0,
        "sim.transient_s": 20.0, **more})


def _stretch_closed_form(config, t: np.ndarray):
    """(x_ff = dF L / (2 EA) [m], the inertia part of dF [N]) along the payout profile.

    dF = -1/2 rho C_d A_p v_lo^2 - (M + mu L) a_lo: the drag (6.5) that holds up the load
    sinking at its quasi-static speed v_lo = v (1 + c) (the cable carries less) and the
    inertia at a_lo = a (1 + c), with
    c = (F_c0(L) + w g L) / EA the slope of the static stretch F_c0(L) L / EA (6.2) in L.
    """
    w = config.winch
    distance = abs(w.stop_length_m - config.cable.length_m)
    s, v, a = np.array([winch_payout(ti, w.speed_m_s, distance, w.ramp_s) for ti in t]).T
    cable, load = config.cable, config.load
    length = cable.length_m + s
    c = (np.array([static_cable_force(config, L) for L in length])
         + cable.submerged_weight_kg_m * G * length) / cable.ea_N
    drag = 0.5 * load.water_density_kg_m3 * load.drag_coefficient * load.projected_area_m2 \
        * (v * (1.0 + c)) ** 2
    inertia = -(load.mass_kg + load.added_mass_kg + cable.mass_per_length_kg_m * length) \
        * a * (1.0 + c)
    return (inertia - drag) * length / (2.0 * cable.ea_N), inertia


def test_feedforward_is_the_elastic_stretch_of_the_set_points_inertia_6_2():
    """P control in calm water (x_d = x_ff - z_meas / 2 with z_meas = 0): the piston reference
    is x_ff = dF L / (2 EA) of the closed form at every output sample (500 -> 600 m at 1 m/s,
    5 s ramps); in the stop's steepest deceleration the inertia is 99.8 % of dF (the drag at
    0.5 m/s, 75 N, the rest) and x_ff is (M + mu L) (v pi / 2T) L / (2 EA), 2.9 cm here;
    switched off, the reference stays 0."""
    config = lowering_config(_payout(500.0, 1.0, 5.0, **CALM))
    gains, _ = lowering_gains(config, "p-only")
    r = run_simulation(config, gains)
    t, x_d = r.time_s, r.series["piston_reference_m"]
    expected, inertia = _stretch_closed_form(config, t)
    assert r.completed
    np.testing.assert_allclose(x_d, expected, rtol=1e-9, atol=1e-12)
    t_stop = 100.0 + 5.0  # distance / speed + ramp
    i = int(np.searchsorted(t, t_stop - 2.5))  # mid-ramp: the largest deceleration
    cable, load = config.cable, config.load
    length = r.series["cable_length_m"][i]
    peak = ((load.mass_kg + cable.mass_per_length_kg_m * length) * math.pi / (2.0 * 5.0)
            * length / (2.0 * cable.ea_N))
    assert x_d[i] == pytest.approx(peak, rel=0.01)  # (1 + c) = 1.004 and the drag inside 1 %
    assert inertia[i] * length / (2.0 * cable.ea_N) == pytest.approx(x_d[i], rel=3e-3)
    assert 0.027 < x_d[i] < 0.030
    off = run_simulation(config.replace(**{"controller.stretch_feedforward": False}), gains)
    assert np.all(off.series["piston_reference_m"] == 0.0)


@pytest.mark.parametrize("speed", [0.5, 1.0])
def test_load_follows_its_quasi_static_path_through_the_start_and_the_stop(speed):
    """The lowering's controller (scheduled tension gains designed for the irregular sea, the
    measured static-force estimate: the winch starts in the P-only engagement phase and stops
    with the tension feedback engaged), 2900 -> 3000 m in calm water: the load keeps within
    5 % of the stop's peak stretch dF L / EA (12.5 cm at 0.5 m/s, 25 cm at 1 m/s) of its
    quasi-static path through the start, the cruise, the stop and the hold (measured: 3.7 %,
    largest after the start, where the P-only phase's lightly damped mode keeps what the
    servo's lag at the ramp's jerk steps gives it; 2.4 % in the stop). Without the
    feedforward it leaves the path by more than half that stretch at the start and at the
    stop (measured 1.5 and 1.3 times): the load sinks below the payout as the cable
    stretches and rings the cable-load mode."""
    design = _payout(2900.0, speed, 10.0)
    gains, table = lowering_gains(lowering_config(design), "scheduled")
    assert max(table.integral_gains) > 0.0
    peaks = []
    for feedforward in (True, False):
        config = lowering_config(design.replace(
            **CALM, **{"controller.stretch_feedforward": feedforward}))
        r = run_simulation(config, gains, gain_table=table)
        assert r.completed
        t, s = r.time_s, r.series
        off_path = np.abs(s["load_position_m"]
                          - quasi_static_load_path(config, s["winch_payout_m"]))
        t_stop = 100.0 / speed + 10.0
        start, stop = t < 20.0, t > t_stop - 10.0
        peaks.append((off_path.max(), off_path[start].max(), off_path[stop].max()))
    x_ff, _ = _stretch_closed_form(lowering_config(design), np.array([t_stop - 5.0]))
    stretch = 2.0 * float(x_ff[0])  # dF L / EA at the stop's peak deceleration
    assert stretch == pytest.approx(0.125 * speed / 0.5, rel=0.03)
    (with_ff, _, _), (_, start_off, stop_off) = peaks
    assert with_ff < 0.05 * stretch
    assert start_off > 0.5 * stretch and stop_off > 0.5 * stretch


def _within_neighbours(attenuations: list[float]) -> list[float]:
    """Points [%] by which each window lies below the better of its neighbours."""
    a = np.asarray(attenuations)
    best = np.maximum(np.r_[a[1:2], a[:-1]], np.r_[a[1:], a[-2:-1]])
    return list(100.0 * (best - a))


@pytest.mark.slow
@pytest.mark.parametrize("speed", [0.5, 1.0])
def test_stop_window_within_2_points_of_its_neighbours_on_the_steel_rope(speed):
    """Issue 14 §3: `hcctrl lower` of the steel rope example, 50 -> 3000 m: every window after
    the first (the engagement phase's, judged by its own tests) stable and >= 97 %, none more
    than 2 points below a neighbour, the stop window 2950-3000 m included (before the
    feedforward it read 89.96 % at 0.5 m/s and 68.44 % at 1 m/s); at 0.5 m/s without the
    feedforward the stop window falls below the bound (the test can fail)."""
    config = load_config(STEEL).replace(**{"lowering.speed_m_s": speed})
    windows = lowering_run(config, "scheduled").windows[1:]
    assert windows[-1].length_end_m == 3000.0 and windows[-1].phase == "payout"
    assert all(w.stable for w in windows)
    attenuations = [w.attenuation for w in windows]
    assert min(attenuations) >= 0.97
    assert max(_within_neighbours(attenuations)) <= 2.0
    if speed == 0.5:
        off = lowering_run(config.replace(**{"controller.stretch_feedforward": False}),
                           "scheduled").windows[1:]
        assert _within_neighbours([w.attenuation for w in off])[-1] > 2.0
