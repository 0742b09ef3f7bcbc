"""Crane-tip motion (3.10)-(3.11) and z = xi3 + y phi - x theta (hcctrl.rao's axes)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hcctrl.config import load_config
from hcctrl.errors import ConfigError
from hcctrl.rao import RAOTable
from hcctrl.rao_io import write_rao_csv
from hcctrl.spectra import spectrum_from_config
from hcctrl.tip_motion import TipMotion
from hcctrl.vessel import crane_tip_motion, tip_heave_spectrum, tip_transfer_function

BASE = load_config()


def _table(heave=0.0, roll=0.0, pitch=0.0) -> RAOTable:
    """A frequency-flat table over 0.1-6 rad/s, all headings every 90 deg."""
    w = np.array([0.1, 6.0])
    h = np.array([0.0, 90.0, 180.0, 270.0])
    full = lambda v: np.full((w.size, h.size), v, dtype=complex)  # noqa: E731
    return RAOTable(omega_rad_s=w, heading_deg=h, heave=full(heave), roll=full(roll),
                    pitch=full(pitch), source="test")


def _with_table(tmp_path, table, **overrides):
    path = tmp_path / "rao.csv"
    write_rao_csv(table, path)
    return BASE.replace(**{"vessel.rao": str(path), **overrides})


def test_prescribed_is_one_component_at_sea_period_with_phase_zero():
    c = BASE.replace(**{"vessel.motion": "prescribed", "vessel.heave_amplitude_m": 1.5,
                        "sea.period_s": 6.0})
    tip = crane_tip_motion(c)
    assert isinstance(tip, TipMotion) and not tip.is_sampled
    np.testing.assert_allclose(tip.omega_rad_s, [2 * math.pi / 6.0])
    np.testing.assert_allclose(tip.amplitude_m, [1.5])
    np.testing.assert_allclose(tip.phase_rad, [0.0])
    assert tip.heave(0.0) == pytest.approx(1.5)


def test_regular_wave_through_rao_is_re_h_a_exp_jwt():
    """(3.11) with one component: z(t) = Re{H_tip a exp(j w t)}, arg H a phase lead."""
    c = BASE.replace(**{"sea.kind": "regular", "sea.period_s": 8.0, "sea.amplitude_m": 1.2,
                        "crane_tip.x_m": -25.0})
    w = 2 * math.pi / 8.0
    h = complex(tip_transfer_function(c, w)[0])
    t = np.linspace(0.0, 16.0, 50)
    np.testing.assert_allclose(crane_tip_motion(c).heave(t), (h * 1.2 * np.exp(1j * w * t)).real,
                               atol=1e-12)


def test_pure_pitch_gives_minus_x_theta(tmp_path):
    """Issue check: the tip heave of a pure-pitch motion equals -x theta."""
    theta = 0.01 * np.exp(-0.3j)  # rad per m of wave
    c = _with_table(tmp_path, _table(pitch=theta), **{"sea.kind": "regular",
                                                      "crane_tip.x_m": 30.0,
                                                      "crane_tip.y_m": 5.0})
    tip = crane_tip_motion(c)
    w = 2 * math.pi / c.sea.period_s
    t = np.linspace(0.0, 12.0, 40)
    pitch_t = (theta * c.sea.amplitude_m * np.exp(1j * w * t)).real
    np.testing.assert_allclose(tip.heave(t), -30.0 * pitch_t, atol=1e-12)


def test_pure_roll_gives_plus_y_phi(tmp_path):
    c = _with_table(tmp_path, _table(roll=0.02), **{"sea.kind": "regular",
                                                    "crane_tip.x_m": 30.0, "crane_tip.y_m": -8.0})
    tip = crane_tip_motion(c)
    assert tip.heave(0.0) == pytest.approx(-8.0 * 0.02 * c.sea.amplitude_m)


def test_irregular_tip_variance_matches_spectrum_integral():
    """Sum of a_n^2 / 2 of the tip realisation (3.11) ~ the integral of S_tip (3.10) over the band.

    One realisation scatters by ~2 % (random w* per bin on a peaky S_tip); the mean over 20
    seeds must agree within 1.5 % (about 3 standard errors)."""
    tip = crane_tip_motion(BASE)
    assert tip.omega_rad_s.size == BASE.sea.components
    assert np.all((tip.omega_rad_s >= BASE.sea.omega_min_rad_s)
                  & (tip.omega_rad_s <= BASE.sea.omega_max_rad_s))
    realised = [0.5 * np.sum(crane_tip_motion(BASE.replace(**{"sea.seed": s})).amplitude_m ** 2)
                for s in range(20)]
    assert np.mean(realised) == pytest.approx(tip_heave_spectrum(BASE).variance_m2, rel=0.015)


def test_tip_spectrum_is_rao_squared_times_wave_spectrum():
    """(3.10), with a flat unit heave RAO the tip spectrum is the wave spectrum."""
    spec = tip_heave_spectrum(BASE, np.array([0.5, 0.8, 1.2]))
    h = tip_transfer_function(BASE, spec.omega_rad_s)
    np.testing.assert_allclose(spec.tip_m2s_per_rad, np.abs(h) ** 2 * spec.wave_m2s_per_rad)
    np.testing.assert_allclose(spec.wave_m2s_per_rad,
                               spectrum_from_config(BASE.sea).density(spec.omega_rad_s))


def test_unit_heave_table_gives_wave_variance(tmp_path):
    c = _with_table(tmp_path, _table(heave=1.0))
    spec = tip_heave_spectrum(c)
    np.testing.assert_allclose(spec.tip_m2s_per_rad, spec.wave_m2s_per_rad)


def test_same_seed_same_motion_different_seed_differs():
    t = np.linspace(0, 100, 101)
    a = crane_tip_motion(BASE).heave(t)
    np.testing.assert_array_equal(a, crane_tip_motion(BASE).heave(t))
    assert not np.allclose(a, crane_tip_motion(BASE.replace(**{"sea.seed": 2})).heave(t))


def test_prescribed_has_no_spectrum_and_says_which_field():
    with pytest.raises(ConfigError) as err:
        tip_heave_spectrum(BASE.replace(**{"vessel.motion": "prescribed"}))
    assert err.value.field == "vessel.motion"


def test_rao_table_range_error_names_the_field(tmp_path):
    table = _table(heave=1.0)
    narrow = RAOTable(omega_rad_s=np.array([0.3, 2.0]), heading_deg=table.heading_deg,
                      heave=table.heave, roll=table.roll, pitch=table.pitch, source="narrow")
    c = _with_table(tmp_path, narrow)  # baseline band 0.2-5 rad/s exceeds the table
    with pytest.raises(ConfigError) as err:
        crane_tip_motion(c)
    assert err.value.field == "vessel.rao"
    assert "sea.omega_max_rad_s" in str(err.value) and "0.3-2 rad/s" in str(err.value)


# --- replayed motion logs (vessel.motion = "file") -----------------------------------------


def _log(tmp_path, text: str, name: str = "log.csv") -> str:
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def _file_config(path: str, **overrides):
    return BASE.replace(**{"vessel.motion": "file", "vessel.file": path, "sim.duration_s": 100.0,
                           "sim.transient_s": 30.0, "sim.ramp_s": 10.0, **overrides})


def _uniform_log(tmp_path, step=0.5, duration=120.0) -> tuple[str, np.ndarray]:
    t = np.arange(0.0, duration + step / 2, step)
    heave, roll, pitch = np.sin(0.7 * t), 0.01 * np.cos(0.5 * t), 0.02 * np.sin(0.9 * t)
    rows = "\n".join(f"{a},{b},{c},{d}" for a, b, c, d in zip(t + 1000.0, heave, roll, pitch))
    return _log(tmp_path, "# a test log\ntime_s,heave_m,roll_rad,pitch_rad\n" + rows), t


def test_file_motion_is_heave_plus_y_roll_minus_x_pitch(tmp_path):
    path, t = _uniform_log(tmp_path)
    tip = crane_tip_motion(_file_config(path, **{"crane_tip.x_m": 20.0, "crane_tip.y_m": -6.0}))
    assert tip.is_sampled
    np.testing.assert_allclose(tip.time_s, t)  # shifted to start at 0
    expected = np.sin(0.7 * t) - 6.0 * 0.01 * np.cos(0.5 * t) - 20.0 * 0.02 * np.sin(0.9 * t)
    np.testing.assert_allclose(tip.heave_m, expected, atol=1e-12)


def test_uneven_log_is_resampled_to_its_median_step(tmp_path):
    t = np.cumsum(np.r_[0.0, np.tile([0.4, 0.6], 150)])  # median step 0.5 (0.4/0.6 alternate)
    rows = "\n".join(f"{a},{2.0 * a}" for a in t)
    tip = crane_tip_motion(_file_config(_log(tmp_path, "time_s,heave_m\n" + rows)))
    np.testing.assert_allclose(np.diff(tip.time_s), 0.5)
    np.testing.assert_allclose(tip.heave_m, 2.0 * tip.time_s, atol=1e-9)  # linear is exact


@pytest.mark.parametrize("text, fragment", [
    ("time_s,roll_rad\n0,0\n1,0\n2,0\n3,0\n", "missing column(s) heave_m"),
    ("time_s,heave_m\n0,0\n1,0\n1,0\n2,0\n3,0\n", "strictly increasing"),
    ("time_s,heave_m\n0,0\n1,0\n2,0\n10,0\n11,0\n", "no gaps"),
    ("time_s,heave_m\n0,0\n1,x\n2,0\n3,0\n", "expected numbers"),
    ("time_s,heave_m\n0,0\n1,0\n2,0\n3,0\n", "at least sim.duration_s"),
])
def test_bad_log_errors_name_the_field(tmp_path, text, fragment):
    path = _log(tmp_path, text)
    with pytest.raises(ConfigError) as err:
        crane_tip_motion(_file_config(path))
    assert err.value.field == "vessel.file"
    assert fragment in str(err.value)


def test_log_spectrum_by_welch_keeps_the_variance(tmp_path):
    """Parseval: the integral of the Welch estimate ~ the log's variance."""
    path, _ = _uniform_log(tmp_path, step=0.25, duration=2000.0)
    c = _file_config(path, **{"crane_tip.x_m": 10.0})
    spec = tip_heave_spectrum(c)
    assert spec.wave_m2s_per_rad is None
    assert spec.variance_m2 == pytest.approx(np.var(crane_tip_motion(c).heave_m), rel=0.05)
