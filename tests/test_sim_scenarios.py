"""The thesis's nonlinear verification scenarios on the baseline (issue #4, "Must show").

Each test runs the plant (``sim.run_simulation``) for the shortest honest duration (180 s,
20 s ramp-in, analysis window 60-180 s) and judges it with ``sim.metrics``. Gains come from the
linear analysis: K_p at 6 dB (6.37) and the recommended integral tension gain of
``analysis.tension_feedback`` for the run's cable length, never a number tuned here.

Where the plant does not (yet) reproduce a thesis statement, the test states the thesis claim
and is marked ``xfail(strict=True)`` with the measured number: the finding stays visible, and
the marker must be removed once the physics delivers it.
"""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest

import analysis
import sim
from analysis.tension_feedback import tension_design_at
from hcctrl.app.report.plan import THESIS_STATIC_FORCE
from hcctrl.config import load_config
from hcctrl.dimensioning import cable_load_frequency
from sim.metrics import Metrics, compute_metrics
from sim.result import SimulationResult

BASE = load_config(None, [])
SHORT = {"sim.duration_s": 180.0, "sim.ramp_s": 20.0, "sim.transient_s": 60.0}
REGULAR = {"sea.kind": "regular", "vessel.motion": "prescribed",
           "vessel.heave_amplitude_m": 1.5, "sea.period_s": 6.0}  # section 6.6
AT_REST = {"vessel.motion": "prescribed", "vessel.heave_amplitude_m": 0.0}


@functools.lru_cache(maxsize=None)
def _run(items: tuple) -> tuple[SimulationResult, Metrics]:
    config = BASE.replace(**dict(items))
    gains = analysis.resolve_controller(config)
    result = sim.run_simulation(config, gains)
    return result, compute_metrics(result)


def run(**overrides) -> tuple[SimulationResult, Metrics]:
    """Run the baseline with SHORT and the given dotted overrides (cached per override set)."""
    return _run(tuple(sorted({**SHORT, **overrides}.items())))


def tension_feedback(length_m: float, *, exact_static_force: bool = False) -> dict:
    """The analysis's recommended tension gains (K_I, K_P) for this cable length (section 6.7);
    ``exact_static_force``: the thesis's design, F_c0 known exactly and no drift remedy."""
    exact = dict(THESIS_STATIC_FORCE) if exact_static_force else {}
    config = BASE.replace(**{"cable.length_m": length_m, **exact})
    k_p = analysis.proportional_gain_6db(config)
    point = tension_design_at(config, analysis.linearize_servo(config), k_p, length_m=length_m)
    return {"cable.length_m": length_m,
            "controller.force_reference_time_s": point.force_reference_time_s,
            "controller.integral_leak_time_s": point.integral_leak_time_s, **exact,
            "controller.tension_integral_gain": point.integral_gain_recommended,
            "controller.tension_proportional_gain": point.proportional_gain_recommended}


def after(result: SimulationResult, t_s: float) -> np.ndarray:
    return result.time_s >= t_s


# -- at rest ----------------------------------------------------------------------------------


def test_at_rest_the_plant_holds_its_static_equilibrium_within_1_mm_over_600_s():
    """No waves: t = 0 is static equilibrium (passive precharge, cable stretch F_c0/K_c), so
    neither the piston nor the load may drift more than 1 mm in 600 s."""
    result, m = run(**AT_REST, **{"sim.duration_s": 600.0})
    s = result.series
    assert result.time_s[-1] == pytest.approx(600.0)
    assert np.max(np.abs(s["piston_position_m"] - s["piston_position_m"][0])) < 1e-3
    assert np.max(np.abs(s["load_position_m"] - s["load_position_m"][0])) < 1e-3
    assert m.stable and not m.end_stop_hit


# -- regular waves, P control at 6 dB (section 6.6, fig. 6.9-6.12 and 6.20) ---------------------


@pytest.mark.parametrize("length_m", [500.0, 2000.0, 3000.0])
def test_regular_waves_p_control_attenuates_86_to_97_percent(length_m):
    """Section 6.6: 1.5 m heave, T = 6 s, K_p of (6.37): attenuation between 86 % and 97 %.

    The thesis does not say which form; the std form is held to 86-97 %. The amplitude form
    is only held to >= 80 %: at 2000 m it measures 81.7 % because the ramp-in leaves the
    lightly damped cable-load mode (0.84 rad/s) beating with the wave in the 120 s window."""
    _, m = run(**REGULAR, **{"cable.length_m": length_m})
    assert 0.86 <= m.attenuation <= 0.97, m.attenuation
    assert 0.80 <= m.attenuation_amplitude <= 0.97, m.attenuation_amplitude
    assert m.stable and m.completed and not m.end_stop_hit


def test_regular_waves_resonate_at_1289_m():
    """Section 6.8.1 / fig. 6.20: at L = 1289 m omega_c = sqrt(EA/(L M)) equals the 6 s wave
    frequency; the load motion exceeds the tip motion, the run reports the excited
    cable-load mode and judges itself unstable (the oscillation is still growing)."""
    _, m = run(**REGULAR, **{"cable.length_m": 1289.0})
    _, ok = run(**REGULAR, **{"cable.length_m": 500.0})
    assert m.cable_load_frequency_rad_s == pytest.approx(2.0 * math.pi / 6.0, rel=2e-3)
    assert m.attenuation < 0.0 < ok.attenuation
    assert m.cable_force_max_N - m.cable_force_min_N > 10.0 * (ok.cable_force_max_N
                                                                - ok.cable_force_min_N)
    assert m.has_event("cable_load_mode") and m.cable_load_mode_share > 0.9
    assert not m.stable and m.completed


# -- irregular seas (section 6.7, fig. 6.13-6.19) -----------------------------------------------


def test_irregular_p_only_on_100_m_excites_the_cable_load_mode():
    """Fig. 6.13 / 6.15: P control alone on a 100 m cable: the load-velocity spectrum peaks at
    omega_c = sqrt(K_c/M) = 3.76 rad/s, the mode grows until the cable goes slack and snaps
    taut again (300 s run), and the run reports all of it without crashing."""
    result, m = run(**{"cable.length_m": 100.0, "sim.duration_s": 300.0})
    omega_c = cable_load_frequency(BASE, 100.0)
    assert result.completed
    assert m.has_event("cable_load_mode")
    assert m.load_velocity_peak_rad_s == pytest.approx(omega_c, rel=0.05)
    assert m.has_event("slack") and m.has_event("retension")
    assert m.snap_load_max_N > 1.5 * m.cable_force_static_N
    assert not m.stable


@pytest.mark.parametrize("length_m", [500.0, 100.0, 10.0])
def test_irregular_tension_feedback_damps_the_cable_load_mode(length_m):
    """Section 6.7, fig. 6.16: with the recommended integral tension gain the cable-load mode
    is no longer excited, the run is stable and the attenuation is no worse than P alone.

    On 10 m the P loop alone is unstable (its cable-load pole at +1.25 1/s: the mode grows
    e-fold in 0.8 s); the measured estimate's averaging runs the tension feedback, so it
    measures the static force there too."""
    _, fb = run(**tension_feedback(length_m))
    _, p_only = run(**{"cable.length_m": length_m})
    assert fb.stable and not fb.has_event("cable_load_mode")
    assert fb.cable_load_mode_share < 0.2
    assert fb.attenuation >= p_only.attenuation - 1e-3


@pytest.mark.parametrize("length_m", [500.0, 100.0, 10.0])
def test_irregular_tension_feedback_attenuates_above_98_percent(length_m):
    """Section 6.7 (fig. 6.17-6.19): attenuation above 98 % with cable-tension feedback, K_P at
    10 m as the analysis recommends it there (measured 99.9 / 99.7 / 98.8 % at 500 / 100 / 10 m
    with the attenuation-optimal K_I of analysis.tension_feedback). The thesis knows F_c0
    exactly: the design without the drift criterion and remedy of issue 10 (with them the
    recommended K_I is ~50 times smaller and the attenuation ~96 %, tests/test_tension_drift.py)."""
    _, m = run(**tension_feedback(length_m, exact_static_force=True))
    assert m.attenuation > 0.98, m.attenuation


# -- passive system alone (section 6.4, fig. 6.4-6.5) -------------------------------------------


def test_passive_alone_attenuates_better_for_the_heavier_load():
    """Fig. 6.4-6.5: the heavier the load, the more of the vessel motion the gas spring
    absorbs: 100 t is attenuated better than 10 t; both are attenuated (0 < a < 1)."""
    _, light = run(**REGULAR, **{"active.enabled": False, "load.mass_kg": 1.0e4})
    _, heavy = run(**REGULAR, **{"active.enabled": False})
    assert 0.0 < light.attenuation < heavy.attenuation < 1.0
    assert light.stable and heavy.stable and not heavy.end_stop_hit


@pytest.mark.xfail(strict=True, reason=(
    "finding: the passive system alone attenuates a 10 t load (2 m3 displaced, 500 m, 1.5 m "
    "heave at 6 s) by 27 %, not the thesis's ~50 % (fig. 6.4); 0.2 m3 displaced gives 26 %. "
    "Cause: the sheave's Coulomb friction (friction.coulomb_N = 20 kN) against the light "
    "load's small dynamic forces (gas-spring stiffness ~6 kN/m at 18 bar precharge): 10 t "
    "gives 70 % at 0 N, 66 % at 5 kN, 56 % at 10 kN, 42 % at 15 kN, 27 % at 20 kN, while "
    "100 t gives 82 % at 0 N and 79 % at 20 kN; no modelling error found, the baseline "
    "friction is kept"))
def test_passive_alone_attenuates_a_10_t_load_by_about_half():
    """Fig. 6.4: about 50 % reduction for a 10 t load on a 500 m cable (here: 35-65 %)."""
    _, m = run(**REGULAR, **{"active.enabled": False, "load.mass_kg": 1.0e4})
    assert 0.35 <= m.attenuation <= 0.65, m.attenuation


# -- loss of supply pressure (section 6.8.2, fig. 6.26) -----------------------------------------

LOSS_AT_REST = {**AT_REST, "passive.enabled": False, "supply.loss_time_s": 30.0,
                "sim.duration_s": 120.0}


def test_supply_loss_without_balance_valve_lets_the_piston_run_away():
    """Fig. 6.26 left: the active cylinder carries 2 F_c + m_t g; when the supply is lost the
    load pulls the piston down to its end stop within seconds."""
    result, m = run(**LOSS_AT_REST)
    x_p = result.series["piston_position_m"]
    assert m.has_event("supply_loss") and m.end_stop_hit
    assert np.min(x_p[after(result, 30.0)]) < -0.95 * BASE.active.stroke_m / 2.0
    stop = next(e.time_s for e in m.events if e.kind == "end_stop")
    assert stop - 30.0 < 10.0


def test_supply_loss_with_balance_valve_locks_the_piston():
    """Fig. 6.26 right: the balance valve closes and holds the load: the piston moves less than
    5 cm in the 90 s after the loss, and never reaches an end stop."""
    result, m = run(**LOSS_AT_REST, **{"balance_valve.enabled": True})
    x_p = result.series["piston_position_m"]
    assert m.has_event("supply_loss") and not m.end_stop_hit
    assert np.max(np.abs(x_p[after(result, 30.0)] - x_p[result.time_s < 30.0][-1])) < 0.05


def test_supply_loss_with_passive_cylinder_falls_back_to_passive_compensation():
    """Section 6.8.2: with the passive system present the compensator falls back to passive
    compensation. Loss at 25 s in 1.5 m / 6 s waves: the supply monitor trips, the spool is
    centred and the bypass floats the active piston; over 60-180 s the gas spring compensates
    and the piston stays inside its stroke.

    The fallback attenuation lies below the passive system alone (79 %) because the active
    cylinder stays coupled to the sheave and keeps dissipating: its viscous friction B_ahc of
    (6.8) (92 kN s/m at zeta_h = 0.1, vs 0.3 kN s/m passive) and the 10 bar (at Q_max) bypass
    throttling. Measured: 52.6 % (-56 % before the fallback existed); the next test shows the
    gap closes when those two losses are removed. Bounds: clearly compensating (> 40 %), never
    better than the passive system alone, and the extra dissipation is booked in the audit."""
    result, m = run(**REGULAR, **{"supply.loss_time_s": 25.0})
    _, passive = run(**REGULAR, **{"active.enabled": False})
    kinds = [e.kind for e in m.events]
    assert "supply_loss" in kinds and "fallback_passive" in kinds and not m.end_stop_hit
    assert 0.40 < m.attenuation < passive.attenuation
    spool = result.series["spool_position_m"][after(result, 30.0)]
    assert np.max(np.abs(spool)) < 1e-9 * BASE.valve.spool_max_m  # centred (bypass open)
    assert result.energy["bypass_valve"] > 0.0
    assert m.energy_balance_error < 1e-3


def test_supply_loss_fallback_approaches_passive_alone_without_the_active_losses():
    """The fallback really is passive compensation: with the active cylinder's own losses
    made small (zeta_h = 0.001 -> B_ahc ~ 0.9 kN s/m; 2 bar bypass, resolved with a 0.5 ms step
    because its oil time constant V / (beta dq/dp) is ~ 0.5 ms) and the supply lost from the
    start, the attenuation over 60-180 s is within 4 points of the passive system alone
    (measured 77.6 % vs 79.3 %; the residual is the 2 bar bypass, 1 bar gives 78.2 %)."""
    _, m = run(**REGULAR, **{"supply.loss_time_s": 0.0, "active.damping_ratio": 1e-3,
                             "supply.bypass_pressure_drop_bar": 2.0, "sim.dt_s": 5e-4})
    _, passive = run(**REGULAR, **{"active.enabled": False})
    assert m.has_event("fallback_passive") and not m.end_stop_hit
    assert m.attenuation == pytest.approx(passive.attenuation, abs=0.04)
    assert m.attenuation < passive.attenuation


# -- supply pressure (section 6.9, fig. 6.30) ---------------------------------------------------


def test_swashplate_loop_holds_supply_pressure_near_350_bar_in_regular_waves():
    """Fig. 6.30: the proportional swashplate loop keeps p_s close to 350 bar (here within
    3 %) while the valve draws a flow that varies with the wave frequency."""
    result, m = run(**REGULAR)
    assert 0.97 * 350.0 <= m.supply_pressure_min_bar <= m.supply_pressure_max_bar <= 1.01 * 350.0
    p_s = result.series["supply_pressure_Pa"][after(result, 60.0)]
    assert np.ptp(p_s) > 0.0  # it is regulated, not clamped
    assert m.spool_max_fraction > 0.1  # while the valve really draws flow


# -- long variants (pytest -m slow) --------------------------------------------------------------


@pytest.mark.slow
@pytest.mark.parametrize("length_m", [500.0, 100.0, 10.0])
def test_600_s_irregular_with_tension_feedback_stays_stable(length_m):
    """The full 600 s baseline sea with the recommended K_I: stable, no excited cable-load mode,
    no slack, energy audit closed."""
    _, m = run(**tension_feedback(length_m), **{"sim.duration_s": 600.0})
    assert m.stable and not m.has_event("cable_load_mode") and m.slack_fraction == 0.0
    assert m.energy_balance_error < 1e-3


@pytest.mark.slow
def test_3_hour_sea_state_p_only_builds_up_the_500_m_mode_tension_feedback_does_not():
    """A 3-hour sea state is practical, and long enough to see what 120 s hides: P control
    leaves the 500 m cable-load mode slightly negatively damped (analysis: zeta ~ -7e-4), so
    over 3 h it builds up and the run reports it (measured: growth x17.5, 100 % of the
    load-velocity variance at omega_c); with the recommended K_I it stays stable."""
    three_hours = {"sim.duration_s": 10800.0}
    result, p_only = run(**three_hours)
    _, fb = run(**tension_feedback(500.0), **three_hours)
    assert result.completed and result.time_s[-1] == pytest.approx(10800.0)
    assert p_only.has_event("cable_load_mode") and not p_only.stable
    assert fb.stable and not fb.has_event("cable_load_mode") and fb.attenuation > 0.9
