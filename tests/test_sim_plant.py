"""Physics of the nonlinear plant (thesis 6.1-6.9): equilibrium, components, events, faults."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hcctrl.controller import ControllerGains
from hcctrl.dimensioning import G, dimension, static_cable_force
from hcctrl.tip_motion import TipMotion
from sim import CHANNELS, run_simulation
from sim.components.mechanics import karnopp_friction
from sim.equilibrium import static_equilibrium

KP = 0.082  # about the 6 dB gain of (6.37) on the baseline
GAINS = ControllerGains(kp=KP)


def _still() -> TipMotion:
    return TipMotion(omega_rad_s=np.array([1.0]), amplitude_m=np.array([0.0]),
                     phase_rad=np.array([0.0]))


def _regular(amplitude: float = 1.5, period: float = 6.0) -> TipMotion:
    return TipMotion(omega_rad_s=np.array([2 * np.pi / period]),
                     amplitude_m=np.array([amplitude]), phase_rad=np.array([0.0]))


@pytest.mark.parametrize("passive", [True, False])
def test_rest_is_exact_static_equilibrium_6_6(baseline, passive):
    """At rest the plant stays at its t = 0 equilibrium: drift < 1 mm over 600 s."""
    cfg = baseline.replace(**{"passive.enabled": passive, "sim.duration_s": 600.0})
    r = run_simulation(cfg, GAINS, _still())
    s = r.series
    assert r.completed
    assert np.ptp(s["piston_position_m"]) < 1e-3
    assert np.ptp(s["load_position_m"]) < 1e-3
    assert np.allclose(s["cable_force_N"], r.static_cable_force_N, rtol=1e-6)
    assert not [e for e in r.events if e.kind != "spool_saturation"]


def test_active_cylinder_carries_load_without_passive_6_27(baseline):
    """Without the passive cylinder (p_a1 - p_a2) A_p = 2 F_c0 + m_t g, and the valve feeds
    exactly the internal leakage C_im p_L (6.25-6.26 with zero derivatives)."""
    cfg = baseline.replace(**{"passive.enabled": False})
    eq = static_equilibrium(cfg, GAINS)
    dim = dimension(cfg)
    load = 2 * static_cable_force(cfg) + cfg.active.moving_mass_kg * G
    assert (eq.p_a1_Pa - eq.p_a2_Pa) * dim.piston_area_m2 == pytest.approx(load, rel=1e-9)
    # matched valve, symmetric edges: supply-to-1 and 2-to-tank see the same drop
    assert cfg.supply.pressure_Pa - eq.p_a1_Pa == pytest.approx(eq.p_a2_Pa, rel=1e-3)
    assert eq.spool_m > 0


def test_channels_complete_and_finite_when_components_absent(baseline):
    """Every contract channel exists, has the grid's length and is finite (passive absent)."""
    cfg = baseline.replace(**{"passive.enabled": False, "sim.duration_s": 70.0})
    r = run_simulation(cfg, GAINS, _regular())
    assert set(CHANNELS) <= set(r.series)
    n = round(cfg.sim.duration_s * cfg.sim.output_rate_hz) + 1
    assert r.time_s.shape == (n,)
    for name in CHANNELS:
        assert r.series[name].shape == r.time_s.shape
        assert np.all(np.isfinite(r.series[name])), name
    assert np.all(r.series["p_p1_Pa"] == 0.0) and np.all(r.series["gas_volume_m3"] == 0.0)


def test_passive_gas_follows_polytropic_law_6_13(baseline):
    """Passive alone: p V^kappa stays constant in both chambers (6.13) while the sheave moves."""
    cfg = baseline.replace(**{"active.enabled": False, "sim.duration_s": 70.0})
    r = run_simulation(cfg, GAINS, _regular())
    s = r.series
    kappa = cfg.passive.polytropic_index
    assert np.ptp(s["piston_position_m"]) > 0.1
    pv = s["p_p1_Pa"] * s["gas_volume_m3"] ** kappa
    assert np.ptp(pv) / pv[0] < 1e-6
    v2 = cfg.passive.rod_side_volume_m3 - cfg.passive.area_rod_side_m2 * s["piston_position_m"]
    pv2 = s["p_p2_Pa"] * v2 ** kappa
    assert np.ptp(pv2) / pv2[0] < 1e-6


def test_karnopp_friction_sticks_and_slips_section_6_3():
    """F_K of section 6.3: inside the band the friction cancels external forces below F_cou
    (plus a decay of the band velocity), above F_cou it breaks away, outside it is -F_cou sgn v."""
    f_cou, band, c = 2e4, 1e-3, 2.7e5
    assert karnopp_friction(0.0, 1.5e4, f_cou, band, c) == pytest.approx(-1.5e4)
    assert karnopp_friction(0.0, -3e4, f_cou, band, c) == pytest.approx(f_cou)
    assert karnopp_friction(5e-4, 0.0, f_cou, band, c) == pytest.approx(-c * 5e-4)
    assert karnopp_friction(0.2, 5e4, f_cou, band, c) == pytest.approx(-f_cou)
    assert karnopp_friction(-0.2, 5e4, f_cou, band, c) == pytest.approx(f_cou)


def test_large_coulomb_friction_locks_sheave_to_vessel(baseline):
    """Passive alone with F_cou far above the dynamic forces: the sheave sticks (x_p ~ 0), so
    the load follows the crane tip (no compensation)."""
    cfg = baseline.replace(**{"active.enabled": False, "friction.coulomb_N": 1e6,
                          "sim.duration_s": 70.0})
    r = run_simulation(cfg, GAINS, _regular(amplitude=0.5))
    s = r.series
    assert np.ptp(s["piston_position_m"]) < 1e-3
    w = r.time_s >= cfg.sim.transient_s
    assert np.std(s["load_position_m"][w]) > 0.9 * np.std(s["tip_heave_m"][w])


def test_slack_cable_reports_slack_and_snap_loads_6_2(baseline):
    """Tension-only cable (6.2): an uncompensated violent heave makes it slack; the run reports
    slack and re-tensioning with the snap-load peak, F_c never negative."""
    cfg = baseline.replace(**{"cable.length_m": 100.0, "sim.duration_s": 30.0,
                          "sim.transient_s": 10.0, "sim.ramp_s": 5.0})
    r = run_simulation(cfg, ControllerGains(kp=1e-4), _regular(amplitude=2.0, period=np.pi))
    kinds = [e.kind for e in r.events]
    assert "slack" in kinds and "retension" in kinds
    assert r.series["cable_force_N"].min() == 0.0
    snap = next(e for e in r.events if e.kind == "retension")
    assert "kN" in snap.detail
    assert r.series["cable_force_N"].max() > 2 * r.static_cable_force_N


def test_events_are_rate_limited(baseline):
    """A chattering condition produces at most one listed event per kind and interval."""
    cfg = baseline.replace(**{"cable.length_m": 100.0, "sim.duration_s": 30.0,
                          "sim.transient_s": 10.0, "sim.ramp_s": 5.0})
    r = run_simulation(cfg, ControllerGains(kp=1e-4), _regular(amplitude=2.0, period=np.pi))
    for kind in {e.kind for e in r.events}:
        times = [e.time_s for e in r.events if e.kind == kind and "further" not in e.detail]
        assert np.all(np.diff(times) >= cfg.sim.event_interval_s - 1e-9)
    assert len(r.events) < 3 * len({e.kind for e in r.events}) * cfg.sim.duration_s


def test_supply_pressure_held_by_swashplate_loop_fig_6_30(baseline):
    """Regular waves: the P swashplate loop keeps p_s within a few bar below 350 bar."""
    cfg = baseline.replace(**{"sim.duration_s": 90.0})
    r = run_simulation(cfg, GAINS, _regular())
    w = r.time_s >= cfg.sim.transient_s
    p_s = r.series["supply_pressure_Pa"][w] / 1e5
    assert p_s.max() <= 350.0 + 1e-6 and p_s.min() > 340.0
    assert np.ptp(p_s) > 0.1  # it does ripple with the flow demand
    assert 0.0 < r.series["swashplate_fraction"][w].max() < 1.0


def _loss(baseline, passive: bool, balance: bool, crack: float = 5.0):
    cfg = baseline.replace(**{"passive.enabled": passive, "balance_valve.enabled": balance,
                          "balance_valve.crack_ratio": crack, "supply.loss_time_s": 2.0,
                          "sim.duration_s": 12.0, "sim.transient_s": 1.0, "sim.ramp_s": 0.0})
    return cfg, run_simulation(cfg, GAINS, _still())


def test_loss_of_supply_without_balance_valve_runs_away_fig_6_26(baseline):
    """Active cylinder carrying the load, supply lost: the piston runs to its end stop."""
    cfg, r = _loss(baseline, passive=False, balance=False)
    kinds = [e.kind for e in r.events]
    assert "supply_loss" in kinds and "end_stop" in kinds and "cavitation" in kinds
    assert "fallback_passive" not in kinds  # no passive cylinder: no fallback is fitted
    x = r.series["piston_position_m"]
    assert x[-1] < -0.95 * cfg.active.stroke_m / 2
    assert x.min() > -cfg.active.stroke_m / 2 - 0.01  # the stop holds within 1 cm
    assert np.all(r.series["p_a1_Pa"] >= 0) and np.all(r.series["p_a2_Pa"] >= 0)


def test_loss_of_supply_with_balance_valve_locks_fig_6_26(baseline):
    """With a balance valve on the load-holding chamber the piston locks (leakage creep only)."""
    cfg, r = _loss(baseline, passive=False, balance=True)
    x = r.series["piston_position_m"]
    after = r.time_s >= 2.0
    assert np.ptp(x[after]) < 0.01
    kinds = [e.kind for e in r.events]
    assert "balance_valve" in kinds and "fallback_passive" not in kinds


def test_loss_of_supply_with_passive_falls_back_to_passive(baseline):
    """With the passive cylinder carrying the load, loss of supply leaves the sheave floating
    on the gas spring near mid-stroke instead of running away."""
    cfg, r = _loss(baseline, passive=True, balance=False)
    assert abs(r.series["piston_position_m"]).max() < 0.05
    assert "end_stop" not in [e.kind for e in r.events]


def test_supply_monitor_trips_centres_spool_and_drains_chambers_section_6_8_2(baseline):
    """Fault reaction with the passive cylinder present: the monitor trips when p_s falls below
    monitor_trip_ratio x 350 bar (the line drains with loss_drain_time_s, so p_s = p_ref
    exp(-t/tau) crosses 50 % after tau ln 2 = 35 ms), the spool goes to its centre as the
    bypass opens (time constant 0.1 s) and both chambers drain to tank through it."""
    cfg, r = _loss(baseline, passive=True, balance=False)
    fallback = [e for e in r.events if e.kind == "fallback_passive"]
    loss = next(e.time_s for e in r.events if e.kind == "supply_loss")
    assert len(fallback) == 1
    tau = cfg.supply.loss_drain_time_s
    trip = loss + tau * math.log(1.0 / cfg.supply.monitor_trip_ratio)
    assert fallback[0].time_s == pytest.approx(trip, abs=2 * cfg.sim.dt_s + 1e-3)
    settled = r.time_s >= fallback[0].time_s + 10 * cfg.supply.bypass_opening_time_s
    assert np.max(np.abs(r.series["spool_position_m"][settled])) < 1e-6 * cfg.valve.spool_max_m
    for chamber in ("p_a1_Pa", "p_a2_Pa"):
        assert np.max(r.series[chamber][settled]) < 0.5e5  # at tank (0 bar gauge)
    assert "cavitation" not in [e.kind for e in r.events]  # the bypass makes up the oil
    assert r.energy["bypass_valve"] > 0.0
    assert r.energy_balance_error < 1e-3


def test_without_active_cylinder_the_spool_channel_is_zero(baseline):
    """Contract: the channels of an absent component are constant 0: no valve, no spool."""
    from sim.metrics import compute_metrics

    cfg = baseline.replace(**{"active.enabled": False, "sim.duration_s": 70.0})
    r = run_simulation(cfg, GAINS, _regular())
    assert np.all(r.series["spool_position_m"] == 0.0)
    assert compute_metrics(r).spool_max_fraction == 0.0
    assert "spool_saturation" not in [e.kind for e in r.events]
    assert np.ptp(r.series["piston_position_m"]) > 0.1  # the passive sheave does move


def test_non_finite_state_is_reported_not_raised(baseline):
    """An unstable step size makes the state blow up: the run stops and says so."""
    cfg = baseline.replace(**{"sim.dt_s": 0.025, "sim.duration_s": 70.0})
    r = run_simulation(cfg, GAINS, _regular())
    assert not r.completed
    assert r.events[-1].kind == "non_finite" or "non_finite" in [e.kind for e in r.events]
    assert r.time_s.size == r.series["piston_position_m"].size
    assert math.isnan(r.energy_balance_error)


def test_every_plant_event_code_has_its_kind_and_text():
    """The compiled loop's PlantEvent codes index sim.events.PLANT_EVENT_KINDS one to one."""
    from sim import events

    assert [code.value for code in events.PlantEvent] == list(range(len(events.PLANT_EVENT_KINDS)))
    for code in events.PlantEvent:
        assert events.PLANT_EVENT_KINDS[code] == code.name.lower()
        event = events.plant_event(1.0, code, 2.0e5, 1.0e6)
        assert event.kind == code.name.lower() and event.detail
    assert len(set(events.EVENT_KINDS)) == len(events.EVENT_KINDS)
