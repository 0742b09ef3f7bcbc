"""Metrics, spectra, plots and files of a run, checked on synthetic results with known answers.

The runs here are built from closed-form signals (no plant), so each expected value follows
from the definitions (sim.metrics' module docstring) and the thesis, not from the implementation.
"""

from __future__ import annotations

import dataclasses
import json
import math

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

from hcctrl.config import MIN_WINDOW_SAMPLES, load_config
from hcctrl.controller import ControllerGains
from hcctrl.dimensioning import cable_load_frequency, static_cable_force
from hcctrl.output_directory import prepare_output_directory
from hcctrl.payout import quasi_static_load_path
from sim.events import Event
from sim.metrics import compute_metrics
from sim.output import write_run_outputs, write_timeseries_csv
from sim.plots import RUN_FIGURES, save_run_figures
from sim.result import CHANNELS, SimulationResult
from sim.spectra import load_velocity_spectrum, welch_spectrum

BASE = load_config(None, [])
GROWTH_LIMIT = BASE.criteria.growth_limit
MODE_GROWTH_LIMIT = BASE.criteria.mode_growth_limit
ENERGY_ERROR_LIMIT = BASE.criteria.energy_error_limit
W_WAVE = 2.0 * math.pi / 6.0  # T = 6 s
FS = 20.0


def synthetic(duration_s: float = 300.0, *, config=BASE, events=(), completed=True,
              **channels) -> SimulationResult:
    """A run of constant channels at the static operating point, overridden by ``channels``
    (each a function of t)."""
    t = np.arange(0.0, duration_s + 1e-9, 1.0 / FS)
    f_c0 = static_cable_force(config)
    series = {name: np.zeros_like(t) for name in CHANNELS}
    series["cable_force_N"] += f_c0
    series["cable_length_m"] += config.cable.length_m
    series["supply_pressure_Pa"] += config.supply.pressure_Pa
    for name, fn in channels.items():
        series[name] = np.asarray(fn(t), dtype=float) * np.ones_like(t)
    return SimulationResult(time_s=t, series=series, events=tuple(events),
                            energy={"pump": 1.0, "valve_throttling": 0.5},
                            energy_balance_error=1e-6, steps=t.size * 25, wall_time_s=0.01,
                            completed=completed, static_cable_force_N=f_c0, config=config,
                            gains=ControllerGains(kp=0.08), analysis_start_s=60.0)


def regular(amplitude=1.5, attenuation=0.9, payout_speed=0.0, **more) -> SimulationResult:
    a_lo = (1.0 - attenuation) * amplitude
    channels = dict(
        tip_heave_m=lambda t: amplitude * np.sin(W_WAVE * t),
        tip_velocity_m_s=lambda t: amplitude * W_WAVE * np.cos(W_WAVE * t),
        load_position_m=lambda t: (a_lo * np.sin(W_WAVE * t + 0.3)
                                   + quasi_static_load_path(BASE, payout_speed * t)),
        load_velocity_m_s=lambda t: a_lo * W_WAVE * np.cos(W_WAVE * t + 0.3) - payout_speed,
        winch_payout_m=lambda t: payout_speed * t)
    channels.update(more.pop("channels", {}))
    return synthetic(**channels, **more)


def test_attenuation_of_a_scaled_sine_is_the_scale_both_forms():
    """1 - sigma(z_lo)/sigma(z_tip) and 1 - ptp(z_lo)/ptp(z_tip) for z_lo = 0.1 z_tip shifted."""
    m = compute_metrics(regular(attenuation=0.9))
    assert m.attenuation == pytest.approx(0.9, abs=1e-3)
    assert m.attenuation_amplitude == pytest.approx(0.9, abs=2e-3)
    assert m.tip_heave_std_m == pytest.approx(1.5 / math.sqrt(2.0), rel=1e-3)
    assert m.load_heave_std_m == pytest.approx(0.15 / math.sqrt(2.0), rel=1e-2)


def test_attenuation_removes_the_winch_payout_trend():
    """The load's expected position is its quasi-static path, -payout less the growth of the
    static stretch F_c0(L) L / EA (6.2) (1.02 m after 150 m of payout here); lowering must
    not count as motion."""
    still = compute_metrics(regular(attenuation=0.95))
    lowering = compute_metrics(regular(attenuation=0.95, payout_speed=0.5))
    assert lowering.attenuation == pytest.approx(still.attenuation, abs=1e-9)


def test_statistics_use_only_the_analysis_window():
    """A large transient before analysis_start_s (the ramp-in) must not enter the statistics."""
    f_c0 = static_cable_force(BASE)
    r = regular(cable_force_N=lambda t: np.where(t < 50.0, 3.0 * f_c0, f_c0),
                spool_position_m=lambda t: np.where(t < 50.0, 0.01, 0.005),
                supply_pressure_Pa=lambda t: np.where(t < 50.0, 1.0e5, 340.0e5))
    m = compute_metrics(r)
    assert m.cable_force_max_N == pytest.approx(f_c0)
    assert m.spool_max_fraction == pytest.approx(0.5)
    assert m.supply_pressure_min_bar == pytest.approx(340.0)
    assert m.stable


def test_cable_load_frequency_resonates_with_6_s_waves_at_1289_m():
    """Section 6.8.1: omega_c = sqrt(EA/(L M)) equals 2 pi / 6 s at L ~ 1289 m (100 t)."""
    assert cable_load_frequency(BASE, 1289.0) == pytest.approx(W_WAVE, rel=1e-3)


def test_cable_load_frequency_lumps_the_cable_mass_with_the_load_6_3():
    """(6.3): a cable of mass mu L lowers omega_c by sqrt(M / (M + mu L)); 10 kg/m x 1289 m on
    100 t is a 12.9 % heavier mode; the section 6.8.1 estimate (cable mass ignored) stays."""
    heavy = BASE.replace(**{"cable.mass_per_length_kg_m": 10.0})
    ratio = cable_load_frequency(heavy, 1289.0) / cable_load_frequency(BASE, 1289.0)
    assert ratio == pytest.approx(1.0 / math.sqrt(1.0 + 12890.0 / 1.0e5), rel=1e-12)
    assert cable_load_frequency(heavy, 1289.0, include_cable_mass=False) == pytest.approx(
        W_WAVE, rel=1e-3)


def test_welch_spectrum_integrates_to_the_variance_and_peaks_at_the_tone():
    """Parseval: the integral of the one-sided PSD per rad/s is A^2/2 for A sin(w t)."""
    t = np.arange(0.0, 600.0, 1.0 / FS)
    x = 0.3 * np.sin(1.7 * t)
    spec = welch_spectrum(t, x, channel="x")
    assert spec.variance == pytest.approx(0.3 ** 2 / 2.0, rel=0.02)
    assert spec.peak_frequency() == pytest.approx(1.7, abs=spec.d_omega_rad_s)
    assert spec.band_variance(1.4, 2.0) == pytest.approx(spec.variance, rel=0.02)


def test_excited_cable_load_mode_is_reported_with_its_frequency():
    """Fig. 6.13 / 6.15: load velocity dominated by omega_c gives a cable_load_mode warning."""
    omega_c = cable_load_frequency(BASE, BASE.cable.length_m)
    base = regular(attenuation=0.95)
    quiet = compute_metrics(base)
    noisy = compute_metrics(regular(attenuation=0.95, channels=dict(
        load_velocity_m_s=lambda t: 0.075 * W_WAVE * np.cos(W_WAVE * t)
        + 0.4 * np.cos(omega_c * t))))
    assert not quiet.has_event("cable_load_mode")
    assert noisy.has_event("cable_load_mode")
    assert noisy.cable_load_mode_share > 0.9
    assert noisy.load_velocity_peak_rad_s == pytest.approx(omega_c, abs=0.11)
    detail = next(e.detail for e in noisy.events if e.kind == "cable_load_mode")
    assert f"{omega_c:.3f}" in detail
    spectrum = load_velocity_spectrum(base)
    assert spectrum.peak_frequency() == pytest.approx(W_WAVE, abs=spectrum.d_omega_rad_s)


def test_growing_cable_force_oscillation_is_unstable():
    """Fig. 6.20: an oscillation whose envelope grows linearly from 60 to 300 s (x2.5 between
    the first and last third) exceeds the growth limit; a steady one does not."""
    f_c0 = static_cable_force(BASE)
    growing = compute_metrics(regular(
        cable_force_N=lambda t: f_c0 + 1e3 * t * np.sin(W_WAVE * t)))
    steady = compute_metrics(regular(
        cable_force_N=lambda t: f_c0 + 2e5 * np.sin(W_WAVE * t)))
    assert growing.cable_force_growth_ratio > GROWTH_LIMIT and not growing.stable
    assert growing.has_event("oscillation_growth")
    assert steady.cable_force_growth_ratio == pytest.approx(1.0, abs=0.02) and steady.stable


def test_moderate_growth_is_unstable_only_while_the_cable_load_mode_is_excited():
    """An envelope growing x1.6 between the thirds (between the two growth limits) judges a
    run unstable when the load velocity is dominated by omega_c (a resonance building up,
    fig. 6.20), stable otherwise (the spread of an irregular sea)."""
    f_c0 = static_cable_force(BASE)
    omega_c = cable_load_frequency(BASE, BASE.cable.length_m)
    force = dict(cable_force_N=lambda t: f_c0 + 2e3 * (t + 70.0) * np.sin(W_WAVE * t))
    mode = dict(load_velocity_m_s=lambda t: 0.4 * np.cos(omega_c * t))
    plain = compute_metrics(regular(channels=force))
    resonant = compute_metrics(regular(channels={**force, **mode}))
    assert MODE_GROWTH_LIMIT < plain.cable_force_growth_ratio < GROWTH_LIMIT
    assert plain.stable
    assert resonant.has_event("cable_load_mode") and not resonant.stable


def test_slack_fraction_and_snap_load_of_a_clipped_force():
    """F_c = max(F0 (1 + 1.5 sin wt), 0): slack while sin < -2/3, i.e. a share
    (pi - 2 asin(2/3)) / (2 pi) of the time, and the peak after re-tensioning is 2.5 F0."""
    f_c0 = static_cable_force(BASE)
    m = compute_metrics(regular(
        cable_force_N=lambda t: np.maximum(f_c0 * (1.0 + 1.5 * np.sin(W_WAVE * t)), 0.0)))
    expected = (math.pi - 2.0 * math.asin(2.0 / 3.0)) / (2.0 * math.pi)
    assert m.slack_fraction == pytest.approx(expected, abs=0.01)
    assert m.snap_load_max_N == pytest.approx(2.5 * f_c0, rel=1e-3)
    assert m.cable_force_min_N == 0.0
    assert not m.stable and any("slack" in r for r in m.instability_reasons)


def test_taut_cable_has_no_snap_load():
    m = compute_metrics(regular())
    assert m.slack_fraction == 0.0 and m.snap_load_max_N == 0.0


def test_events_end_stop_and_plant_instability_are_judged():
    events = (Event(100.0, "end_stop", "upper stop"), Event(150.0, "unstable", "diverging"))
    m = compute_metrics(regular(events=events))
    assert m.end_stop_hit and not m.stable
    assert [e.kind for e in m.events][:2] == ["end_stop", "unstable"]


def test_non_finite_run_is_judged_on_its_finite_part_and_serialises():
    """A run stopped on NaN: metrics from the finite samples, stable = False, valid JSON."""
    r = regular(events=(Event(200.0, "non_finite", "state not finite"),), completed=False,
                channels=dict(
                    cable_force_N=lambda t: np.where(t < 200.0, static_cable_force(BASE),
                                                     np.nan),
                    load_position_m=lambda t: np.where(t < 200.0, 0.15 * np.sin(W_WAVE * t),
                                                       np.nan)))
    m = compute_metrics(r)
    assert not m.stable and not m.completed
    assert m.attenuation == pytest.approx(0.9, abs=0.01)
    text = json.dumps(m.to_json_dict(), allow_nan=False)
    assert json.loads(text)["events"][0] == {"time_s": 200.0, "kind": "non_finite",
                                             "detail": "state not finite"}


def test_json_dict_carries_the_issue_keys_in_plain_types():
    keys = {"attenuation", "attenuation_amplitude", "tip_heave_std_m", "load_heave_std_m",
            "cable_force_min_N", "cable_force_max_N", "cable_force_static_N", "slack_fraction",
            "snap_load_max_N", "stroke_used_m", "end_stop_hit", "spool_max_fraction",
            "piston_speed_max_m_s", "supply_pressure_min_bar", "supply_pressure_max_bar",
            "energy_balance_error", "stable", "events", "duration_s", "steps", "wall_time_s",
            "energy_J"}
    d = compute_metrics(regular()).to_json_dict()
    assert keys <= d.keys()
    assert isinstance(d["stable"], bool) and isinstance(d["steps"], int)
    json.dumps(d, allow_nan=False)


def test_timeseries_csv_round_trips_with_unit_named_header(tmp_path):
    r = regular()
    path = write_timeseries_csv(r, tmp_path / "ts.csv")
    header = path.read_text().splitlines()[0].split(",")
    assert header == ["time_s", *r.series]
    data = np.loadtxt(path, delimiter=",", skiprows=1)
    np.testing.assert_allclose(data[:, header.index("tip_heave_m")], r.series["tip_heave_m"],
                               rtol=1e-8, atol=1e-12)


def test_run_outputs_write_csv_metrics_and_every_figure(tmp_path):
    r = regular()
    out = write_run_outputs(r, compute_metrics(r), tmp_path / "new" / "dir")
    assert set(out.figures) == set(RUN_FIGURES)
    for p in out.all_paths():
        assert p.is_file() and p.stat().st_size > 0
    assert json.loads(out.metrics_json.read_text())["attenuation"] == pytest.approx(0.9, abs=1e-3)


def test_passive_pv_figure_is_left_out_without_the_passive_cylinder(tmp_path):
    cfg = BASE.replace(**{"passive.enabled": False})
    paths = save_run_figures(synthetic(config=cfg), tmp_path)
    assert "passive_pv" not in paths and "cable_force" in paths


def test_output_directory_that_cannot_be_created_is_a_config_error(tmp_path):
    from hcctrl.errors import ConfigError

    blocker = tmp_path / "file"
    blocker.write_text("x")
    with pytest.raises(ConfigError, match="--out"):
        prepare_output_directory(blocker / "sub")


def test_every_plot_takes_an_axis_and_labels_it():
    from matplotlib.figure import Figure

    r = regular()
    for name, plot in RUN_FIGURES.items():
        ax = Figure().add_subplot()
        assert plot(r, ax) is ax
        assert ax.get_xlabel() and ax.get_ylabel() and ax.get_title(), name


# --- judgements that flag an untrustworthy or empty run (issue 11) ------------------------------

@pytest.mark.parametrize("error, flagged", [(1e-6, False), (0.9 * ENERGY_ERROR_LIMIT, False),
                                            (1.1 * ENERGY_ERROR_LIMIT, True), (0.63, True)])
def test_an_energy_audit_that_does_not_close_is_flagged(error, flagged):
    """Energy conservation is the run's own check: above the limit the run is not stable,
    with a reason and an "energy_audit" event; below it nothing changes."""
    r = dataclasses.replace(regular(), energy_balance_error=error)
    m = compute_metrics(r)
    assert m.stable is not flagged
    assert m.has_event("energy_audit") is flagged
    assert any("energy audit" in reason for reason in m.instability_reasons) is flagged


@pytest.mark.parametrize("samples_after", [0, MIN_WINDOW_SAMPLES - 1])
def test_a_window_too_short_to_judge_is_flagged(samples_after):
    """Fewer than MIN_WINDOW_SAMPLES samples after the transient: the run is not shown stable
    and an "analysis_window" event says why; an empty window's attenuation is NaN (null in
    JSON), not a number."""
    r = regular()
    start = float(r.time_s[-1]) - (samples_after - 0.5) / FS
    m = compute_metrics(dataclasses.replace(r, analysis_start_s=start))
    assert not m.stable and m.has_event("analysis_window")
    if samples_after == 0:
        assert math.isnan(m.attenuation)
        assert json.loads(json.dumps(m.to_json_dict()))["attenuation"] is None


def test_a_window_just_long_enough_is_judged():
    r = regular()
    start = float(r.time_s[-1]) - (MIN_WINDOW_SAMPLES - 0.5) / FS
    m = compute_metrics(dataclasses.replace(r, analysis_start_s=start))
    assert not m.has_event("analysis_window")


# --- the judge (issue 16): one rule set for runs, lowering windows, sweep cells, the report -------

def test_the_growth_floor_spares_a_small_oscillation_unless_the_cable_load_mode_resonates():
    """The same x2.5 envelope growth (60 -> 300 s, fig. 6.20) is unstable when its last third
    reaches 2 % of F_c0 and stable when it stays below criteria.growth_floor_ratio = 1 % --
    unless the load velocity is dominated by omega_c: a resonance building up counts at any
    size."""
    f_c0 = static_cable_force(BASE)
    omega_c = cable_load_frequency(BASE, BASE.cable.length_m)
    mode = dict(load_velocity_m_s=lambda t: 0.4 * np.cos(omega_c * t))

    def grows(peak, **more):  # envelope grows linearly to `peak` x F_c0 at 300 s
        return compute_metrics(regular(channels=dict(cable_force_N=lambda t: f_c0 * (
            1.0 + peak * t / 300.0 * np.sin(W_WAVE * t)), **more)))

    small, large = grows(0.01), grows(0.04)  # sigma of the last third ~0.6 % and ~2.5 % F_c0
    assert small.cable_force_growth_ratio == pytest.approx(large.cable_force_growth_ratio)
    assert small.cable_force_growth_ratio > GROWTH_LIMIT
    assert small.stable and not large.stable
    resonating = grows(0.01, **mode)
    assert resonating.has_event("cable_load_mode") and not resonating.stable


def test_growth_is_judged_about_the_set_point():
    """A cable force that follows its set point (the static force of the cable paid out, a
    ramp of +1 % F_c0 per 100 s) with a steady oscillation is not a growing oscillation; the
    same oscillation growing x2.5 about it is."""
    f_c0 = static_cable_force(BASE)
    set_point = dict(cable_force_set_point_N=lambda t: f_c0 * (1.0 + 1e-4 * t))
    steady = compute_metrics(regular(channels=dict(
        **set_point, cable_force_N=lambda t: f_c0 * (1.0 + 1e-4 * t + 0.03 * np.sin(W_WAVE * t)))))
    growing = compute_metrics(regular(channels=dict(
        **set_point,
        cable_force_N=lambda t: f_c0 * (1.0 + 1e-4 * t + 0.03 * t / 300 * np.sin(W_WAVE * t)))))
    assert steady.cable_force_growth_ratio == pytest.approx(1.0, abs=0.02) and steady.stable
    assert growing.cable_force_growth_ratio > GROWTH_LIMIT and not growing.stable


def test_a_spool_at_its_limit_longer_than_the_limit_share_is_unstable():
    """criteria.spool_saturation_limit (1 %): a spool clipped at x_v,max 0.5 % of the window
    is a limit hit and fails the spool criterion only; clipped 5 % of it, the loop is open:
    unstable."""
    x_max = BASE.valve.spool_max_m

    def clipped(share):  # at the limit for `share` of every 10 s, at half of it otherwise
        return compute_metrics(regular(spool_position_m=lambda t: x_max * np.where(
            np.round(t * FS) % (10 * FS) < share * 10 * FS, 1.0, 0.5)))

    brief, long_ = clipped(0.005), clipped(0.05)
    assert brief.spool_saturation_fraction == pytest.approx(0.005, abs=5e-4)  # 25 of 4801
    assert brief.stable and not brief.operable and brief.limiting == "spool"
    assert long_.spool_saturation_fraction == pytest.approx(0.05, abs=5e-4)
    assert not long_.stable and any("spool" in r for r in long_.instability_reasons)


def test_the_thresholds_come_from_the_criteria_section():
    """A run judged unstable by its growth is stable with a looser criteria.growth_limit, and
    an operable run fails a tighter criteria.load_heave_limit_m."""
    f_c0 = static_cable_force(BASE)
    force = dict(cable_force_N=lambda t: f_c0 + 1e3 * t * np.sin(W_WAVE * t))
    loose = BASE.replace(**{"criteria.growth_limit": 5.0})
    assert not compute_metrics(regular(**force)).stable
    assert compute_metrics(regular(config=loose, **force)).stable
    m = compute_metrics(regular(attenuation=0.9))  # 4 sigma(z_lo) = 4 x 0.106 = 0.42 m
    assert m.operable and m.utilisation["load_heave"] == pytest.approx(
        4 * m.load_heave_std_m / BASE.criteria.load_heave_limit_m)
    tight = BASE.replace(**{"criteria.load_heave_limit_m": 0.4})
    strict = compute_metrics(regular(attenuation=0.9, config=tight))
    assert not strict.operable and strict.limiting == "load_heave"


def test_the_load_sinking_as_paid_out_cable_stretches_is_detrended_only_in_a_payout_run():
    """The trend of the load is -payout (sim.judge); in a run whose cable length changes the
    load also sinks quasi-statically (F_c0 L / EA) and that linear part is not wave motion. In a
    run at one length the same drift is load motion and counts."""
    sinking = dict(load_position_m=lambda t: 0.15 * np.sin(W_WAVE * t) - 1e-3 * t)
    payout = dict(cable_length_m=lambda t: BASE.cable.length_m + 0.5 * t)
    still = compute_metrics(regular(channels=sinking))
    paid = compute_metrics(regular(channels={**sinking, **payout}))
    assert paid.attenuation == pytest.approx(0.9, abs=2e-3)
    assert still.attenuation < paid.attenuation - 0.01


def test_every_event_of_a_lowering_belongs_to_exactly_one_window():
    """The windows of a lowering share the run's events without gap or overlap: the first
    takes the ramp-in's, each the ones after its predecessor's last sample (also between two
    samples), the last those after the run's last sample."""
    from sim.windows import length_windows

    times = (5.0, 60.0, 100.025, 150.0, 299.99, 300.5)
    events = tuple(Event(t, "retension", "") for t in times)
    r = regular(events=events, channels=dict(
        cable_length_m=lambda t: BASE.cable.length_m + 0.5 * t))
    windows = length_windows(r, 25.0)
    assert len(windows) == 5  # 150 m paid out in 300 s; the first 25 m before the transient
    listed = [e.time_s for w in windows for e in w.events if e.kind == "retension"]
    assert listed == list(times)


def test_a_lowering_window_detects_the_excited_cable_load_mode_at_its_length():
    """The judge of a window looks for the cable-load mode at omega_c of the window's mean
    length (6.3): a load velocity dominated by omega_c(L) in the second half of a lowering
    flags the windows there, not the ones before."""
    from sim.windows import length_windows

    length = lambda t: 400.0 + 1.0 * t  # noqa: E731
    omega = lambda t: cable_load_frequency(BASE, 400.0 + 1.0 * t)  # noqa: E731
    phase = lambda t: np.cumsum(omega(t)) / FS  # noqa: E731
    r = regular(channels=dict(
        cable_length_m=length,
        load_velocity_m_s=lambda t: 0.075 * W_WAVE * np.cos(W_WAVE * t)
        + np.where(t > 180.0, 0.4 * np.cos(phase(t)), 0.0)), duration_s=300.0)
    windows = length_windows(r, 60.0)
    flagged = [w.has_event("cable_load_mode") for w in windows]
    assert flagged == [False, False, True, True]
