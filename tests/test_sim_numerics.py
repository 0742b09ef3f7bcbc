"""Numerics of the plant: the fixed-step path against solve_ivp, step convergence, tip input."""

from __future__ import annotations

import numpy as np
import pytest

from hcctrl.controller import ControllerGains
from hcctrl.tip_motion import TipMotion
from sim import run_simulation
from sim.excitation import hermite_at, hermite_midpoint, ramp

GAINS = ControllerGains(kp=0.082)


def _regular() -> TipMotion:
    return TipMotion(omega_rad_s=np.array([2 * np.pi / 6]), amplitude_m=np.array([1.5]),
                     phase_rad=np.array([0.3]))


def _attenuation(r) -> float:
    w = r.time_s >= r.analysis_start_s
    s = r.series
    return 1 - np.std(s["load_position_m"][w] + s["winch_payout_m"][w]) / np.std(
        s["tip_heave_m"][w])


def test_fixed_step_agrees_with_solve_ivp_reference(baseline):
    """RK4 at the default 2 ms and DOP853 at rtol 1e-8 on the same right-hand side agree."""
    cfg = baseline.replace(**{"sim.duration_s": 30.0, "sim.transient_s": 20.0})
    fixed = run_simulation(cfg, GAINS, _regular())
    ref = run_simulation(cfg, GAINS, _regular(), integrator="reference")
    assert ref.completed and ref.integrator == "reference"
    for name, tol in (("piston_position_m", 1e-4), ("load_position_m", 1e-6),
                      ("cable_force_N", 1e-3), ("p_a1_Pa", 1e-2), ("supply_pressure_Pa", 1e-2)):
        a, b = fixed.series[name], ref.series[name]
        assert np.max(np.abs(a - b)) < tol * max(np.ptp(b), 1.0), name


@pytest.mark.parametrize("kind", ["regular", "irregular"])
def test_attenuation_converges_when_step_halved(baseline, kind):
    """Halving dt changes the attenuation by < 0.05 percentage points."""
    if kind == "regular":
        cfg, tip = baseline.replace(**{"sim.duration_s": 150.0}), _regular()
        gains = GAINS
    else:
        cfg = baseline.replace(**{"sim.duration_s": 150.0, "cable.length_m": 100.0})
        tip, gains = None, ControllerGains(kp=0.082, tension_integral_gain=2e-5)
    a1 = _attenuation(run_simulation(cfg, gains, tip))
    a2 = _attenuation(run_simulation(cfg.replace(**{"sim.dt_s": 0.001}), gains, tip))
    assert abs(a1 - a2) * 100 < 0.05


def test_tip_channel_matches_the_component_sum(baseline):
    """The phasor recurrence over 300 s reproduces the TipMotion's own heave (after the ramp)."""
    rng = np.random.default_rng(3)
    n = 200
    tip = TipMotion(omega_rad_s=rng.uniform(0.2, 5.0, n), amplitude_m=rng.uniform(0, 0.05, n),
                    phase_rad=rng.uniform(0, 2 * np.pi, n))
    cfg = baseline.replace(**{"sim.duration_s": 300.0})
    r = run_simulation(cfg, GAINS, tip)
    w = r.time_s >= cfg.sim.ramp_s
    assert np.max(np.abs(r.series["tip_heave_m"][w] - tip.heave(r.time_s[w]))) < 1e-9
    assert np.max(np.abs(r.series["tip_velocity_m_s"][w] - tip.velocity(r.time_s[w]))) < 1e-9


@pytest.mark.parametrize("s", [0.0, 0.13, 0.5, 0.77, 1.0])
def test_hermite_interpolant_exact_for_quintics(s):
    """The quintic Hermite interpolant of (z, z', z'') at both ends of a step reproduces a
    degree-5 polynomial and its first two derivatives anywhere in the step (the midpoint of
    the tip motion, the delay line between steps)."""
    c = np.array([0.3, -1.2, 0.7, 2.0, -0.4, 0.9])
    f = np.polynomial.Polynomial(c)
    h = 0.37
    ends = (f(0), f.deriv()(0), f.deriv(2)(0)), (f(h), f.deriv()(h), f.deriv(2)(h))
    exact = (f(s * h), f.deriv()(s * h), f.deriv(2)(s * h))
    assert hermite_at(h, s, *ends) == pytest.approx(exact, rel=1e-12, abs=1e-12)
    if s == 0.5:
        assert hermite_midpoint(h, *ends) == pytest.approx(exact, rel=1e-12)


def test_ramp_is_smooth_and_monotone():
    """The ramp-in goes 0 -> 1 with zero slope and curvature at both ends (C2)."""
    t_r = 20.0
    assert ramp(0.0, t_r) == (0.0, 0.0, 0.0)
    assert ramp(t_r, t_r) == (1.0, 0.0, 0.0)
    for t in (1e-9, t_r - 1e-9):
        r, dr, ddr = ramp(t, t_r)
        assert abs(dr) < 1e-9 and abs(ddr) < 1e-6
    values = [ramp(t, t_r)[0] for t in np.linspace(0, t_r, 101)]
    assert np.all(np.diff(values) >= 0)
