"""Runs that cannot be computed, or go non-physical, end cleanly (issue 11, section 4).

Refused before any work: hauling the cable in below its minimum length, more RK4 steps than
``MAX_STEPS``, time series beyond ``MAX_SERIES_BYTES``, too few output samples for the analysis
window. A config built around the validation still cannot crash the plant: the run ends where
the closed-form cable length L(t) = L0 + v_w t reaches the minimum, with an event.
"""

from __future__ import annotations

import dataclasses
import math
import tracemalloc

import numpy as np
import pytest

from analysis.controller_resolution import resolve_controller
from hcctrl.app.cli import main
from hcctrl.config import MIN_CABLE_LENGTH_M, load_config
from hcctrl.errors import ConfigError
from sim.components.mechanics import winch_payout
from sim.integrate import output_grid
from sim.metrics import compute_metrics
from sim.run import (
    MAX_SERIES_BYTES,
    MAX_STEPS,
    check_run_size,
    run_simulation,
    series_bytes,
    time_to_min_length,
)

SHORT = ["sea.kind=regular", "vessel.motion=prescribed", "sim.duration_s=60",
         "sim.transient_s=20", "sim.ramp_s=10"]


def _config(*more: str):
    return load_config(None, SHORT + list(more))


def _gains(config):
    return resolve_controller(config)


# --- hauling in ------------------------------------------------------------------------------------

def test_hauling_in_below_the_minimum_length_is_refused_naming_the_three_keys():
    with pytest.raises(ConfigError) as err:
        _config("cable.length_m=20", "winch.speed_m_s=-0.5")  # 20 - 0.5 * 60 = -10 m
    text = str(err.value)
    assert err.value.field == "winch.speed_m_s"
    assert "cable.length_m" in text and "sim.duration_s" in text and "-10 m" in text
    # the limit it states is the speed that ends the run exactly at the minimum length
    limit = (MIN_CABLE_LENGTH_M - 20.0) / 60.0
    assert f"{limit:.4g}" in text
    _config("cable.length_m=20", f"winch.speed_m_s={limit * 0.999}")  # just inside: accepted


def test_cli_refuses_the_haul_in_in_one_line(capsys):
    assert main(["simulate", "--set", "winch.speed_m_s=-1"]) == 2  # 500 m - 600 m
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "winch.speed_m_s" in err


def test_a_haul_in_past_validation_ends_the_run_with_an_event():
    """Safety net: a config that skipped validation hauls 20 m in at 0.5 m/s; past the winch's
    raised-cosine start ramp (winch.ramp_s) the payout is v_w (t - ramp/2), so the run ends at
    t = (20 - L_min) / 0.5 + ramp/2 with a "cable_min_length" event, and the length channel
    follows the payout profile down to the minimum and never below (it used to go negative,
    with a cable force of -2.3e12 N, or divide by zero)."""
    base = _config("cable.length_m=20")
    config = dataclasses.replace(base, winch=dataclasses.replace(base.winch, speed_m_s=-0.5))
    result = run_simulation(config, _gains(base))
    t_end = (20.0 - MIN_CABLE_LENGTH_M) / 0.5 + 0.5 * config.winch.ramp_s
    assert not result.completed and result.time_s[-1] <= t_end
    assert result.time_s[-1] > t_end - 1.0 / config.sim.output_rate_hz
    payout = [winch_payout(t, -0.5, math.inf, config.winch.ramp_s)[0] for t in result.time_s]
    np.testing.assert_allclose(result.series["cable_length_m"], 20.0 + np.array(payout),
                               rtol=1e-12)
    assert result.series["cable_length_m"].min() >= MIN_CABLE_LENGTH_M
    (event,) = [e for e in result.events if e.kind == "cable_min_length"]
    assert event.time_s == pytest.approx(t_end)
    assert np.all(np.isfinite(result.series["cable_force_N"]))
    m = compute_metrics(result)
    assert not m.stable and any("minimum length" in r for r in m.instability_reasons)


def test_a_haul_in_that_stops_above_the_minimum_is_accepted():
    """winch.stop_length_m >= the minimum length: the winch stops in time, nothing to refuse."""
    config = _config("cable.length_m=20", "winch.speed_m_s=-1", "winch.stop_length_m=5")
    assert time_to_min_length(config) == math.inf


# --- runs too long or too large ------------------------------------------------------------------

def test_a_step_that_would_run_for_hours_is_refused_before_the_run(capsys):
    config = _config("sim.dt_s=1e-9")  # 6e10 steps
    with pytest.raises(ConfigError) as err:
        run_simulation(config, _gains(config))
    assert err.value.field == "sim.dt_s" and f"{MAX_STEPS:.0e}" in str(err.value)
    assert main(["simulate", "--set", "sim.dt_s=1e-9"]) == 2
    assert "sim.dt_s" in capsys.readouterr().err


def test_the_report_refuses_a_run_too_long_before_computing(tmp_path, capsys):
    out = tmp_path / "rep"
    assert main(["report", "--set", "sim.dt_s=1e-9", "--out", str(out), "--quiet"]) == 2
    assert "sim.dt_s" in capsys.readouterr().err and not out.exists()
    assert list(tmp_path.iterdir()) == []  # no staging folder left either


def test_the_reference_integrator_is_not_bound_by_the_step_count():
    check_run_size(_config("sim.dt_s=1e-9"), "reference")  # solve_ivp picks its own steps


def test_a_day_at_1_khz_is_refused_for_memory(capsys):
    """24 h at 1 kHz output: 8.64e7 samples x 18 channels tried to allocate 11.6 GiB."""
    argv = ["simulate", "--set", "sim.duration_s=86400", "--set", "sim.output_rate_hz=1000",
            "--set", "sim.dt_s=0.001"]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert "sim.output_rate_hz" in err and "GiB" in err and "sim.duration_s" in err


def test_a_day_at_20_hz_is_within_both_bounds():
    check_run_size(load_config(None, ["sim.duration_s=86400"]))
    assert series_bytes(load_config(None, ["sim.duration_s=86400"])) < MAX_SERIES_BYTES


def test_the_memory_estimate_matches_what_a_run_allocates():
    """tracemalloc's peak during a run (numpy arrays it allocates in Python) is within 30 % of
    the estimate; run for 600 s at 50 Hz so that the time series dominate."""
    config = _config("sim.duration_s=600", "sim.output_rate_hz=50")
    gains = _gains(config)
    run_simulation(config, gains)  # compile and warm caches outside the measurement
    tracemalloc.start()
    run_simulation(config, gains)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert peak == pytest.approx(series_bytes(config), rel=0.3)


# --- the output grid -------------------------------------------------------------------------------

def test_a_slow_output_rate_no_longer_lengthens_the_run(capsys):
    """90 s at 0.001 Hz became a 1000 s run; now refused: the window needs samples."""
    assert main(["simulate", "--set", "sim.duration_s=90", "--set",
                 "sim.output_rate_hz=0.001"]) == 2
    assert "sim.output_rate_hz" in capsys.readouterr().err


@pytest.mark.parametrize("duration, rate", [(90.0, 0.7), (100.0, 0.375), (600.0, 20.0),
                                            (100.0, 3.0), (7.0, 0.3)])
def test_the_run_ends_at_the_last_output_sample_not_after_the_duration(duration, rate):
    n_out, stride, dt = output_grid(duration, rate, 0.002)
    t_end = n_out * stride * dt
    assert t_end <= duration * (1 + 1e-12)
    assert t_end > duration - 1.0 / rate
    if math.isclose(duration * rate, round(duration * rate)):
        assert t_end == pytest.approx(duration)  # 90 s at 0.7 Hz: 63 intervals, not 62
