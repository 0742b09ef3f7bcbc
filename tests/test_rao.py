"""RAO tables, their import conventions, and the closed-form RAO of Jensen, Mansour & Olsen
(2004)."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from hcctrl.config import load_config
from hcctrl.dimensioning import G
from hcctrl.errors import ConfigError
from hcctrl.rao import PHASE_STEP_WARN_DEG, RAOPhaseStepWarning, RAOTable
from hcctrl.rao_closed_form import JensenMansourOlsenRAO
from hcctrl.rao_io import CSV_SETTINGS, read_rao_csv, read_rao_file, read_wamit_4, write_rao_csv
from hcctrl.vessel import rao_from_config

OMEGA = np.linspace(0.2, 2.0, 7)
HEADINGS = np.arange(0.0, 360.0, 45.0)


def _table() -> RAOTable:
    """A table with distinct, non-trivial complex values everywhere."""
    rng = np.random.default_rng(5)
    shape = (OMEGA.size, HEADINGS.size)
    values = {d: scale * rng.uniform(0.1, 1.0, shape) * np.exp(1j * rng.uniform(-3, 3, shape))
              for d, scale in (("heave", 1.0), ("roll", 0.05), ("pitch", 0.02))}
    return RAOTable(omega_rad_s=OMEGA, heading_deg=HEADINGS, source="test", **values)


def _assert_same(a: RAOTable, b: RAOTable) -> None:
    np.testing.assert_allclose(a.omega_rad_s, b.omega_rad_s, rtol=1e-12)
    np.testing.assert_allclose(a.heading_deg, b.heading_deg, atol=1e-9)
    for dof in ("heave", "roll", "pitch"):
        np.testing.assert_allclose(getattr(a, dof), getattr(b, dof), rtol=1e-10, atol=1e-14)


CONVENTIONS = [dict(zip(CSV_SETTINGS, combo))
               for combo in itertools.product(*CSV_SETTINGS.values())]


@pytest.mark.parametrize("conventions", CONVENTIONS,
                         ids=lambda c: "-".join(v.replace("/", "") for v in c.values()))
def test_csv_round_trip_in_every_convention(tmp_path, conventions):
    table = _table()
    path = tmp_path / "rao.csv"
    write_rao_csv(table, path, **conventions)
    _assert_same(read_rao_csv(path), table)


def _write_csv(path, rows, **settings):
    header = {"frequency_unit": "rad/s", "phase_unit": "deg", "phase_convention": "lead",
              "heading_convention": "to", **settings}
    lines = [f"# {k} = {v}" for k, v in header.items()]
    lines.append("frequency,heading_deg,heave_amp,heave_phase,roll_amp,roll_phase,pitch_amp,"
                 "pitch_phase")
    lines += [",".join(str(x) for x in r) for r in rows]
    path.write_text("\n".join(lines) + "\n")


def test_conventions_convert_to_the_internal_one(tmp_path):
    """Lag -> lead flips the phase; Hz -> rad/s; 'from' 0 deg is head seas (180 'to');
    z-down heave and pitch change sign (hcctrl.rao's axes); deg/m -> rad/m."""
    path = tmp_path / "r.csv"
    rows = [(f, h, 1.0, 30.0, 1.0, 30.0, 2.0, 30.0) for f in (0.1, 0.2) for h in (0.0, 90.0)]
    _write_csv(path, rows, frequency_unit="Hz", phase_convention="lag",
               heading_convention="from", axes="z-down", rotation_unit="deg/m")
    t = read_rao_csv(path)
    np.testing.assert_allclose(t.omega_rad_s, [0.2 * math.pi, 0.4 * math.pi])
    # from 0 -> to 180; from 90 (starboard side in z-down) -> to 270 -> z-up heading -270 = 90
    np.testing.assert_allclose(t.heading_deg, [90.0, 180.0])
    lag30 = np.exp(-1j * math.radians(30.0))
    np.testing.assert_allclose(t.heave, -lag30)
    np.testing.assert_allclose(t.roll, math.radians(1.0) * lag30)
    np.testing.assert_allclose(t.pitch, -math.radians(2.0) * lag30)


def _write_wamit(path, table: RAOTable, ulen: float) -> None:
    """WAMIT .4 rows PER BETA I MOD PHA RE IM written independently of the reader."""
    lines = ["  -1.000000E+00   0.000000E+00     3   1.0E+00   0.0E+00   1.0E+00   0.0E+00"]
    modes = {1: None, 3: "heave", 4: "roll", 5: "pitch"}
    for i, w in enumerate(table.omega_rad_s):
        for j, beta in enumerate(table.heading_deg):
            for mode, dof in modes.items():
                h = 0.3 + 0.1j if dof is None else getattr(table, dof)[i, j]
                if dof in ("roll", "pitch"):
                    h = h * ulen
                lines.append(f"{2 * math.pi / w:14.6E} {beta:14.6E} {mode:5d} {abs(h):13.6E} "
                             f"{math.degrees(np.angle(h)):13.6E} {h.real:13.6E} {h.imag:13.6E}")
    path.write_text("\n".join(lines) + "\n")


def test_wamit_4_round_trip(tmp_path):
    table = _table()
    path = tmp_path / "vessel.4"
    _write_wamit(path, table, ulen=10.0)
    read = read_wamit_4(path, wamit_length_m=10.0)
    np.testing.assert_allclose(read.omega_rad_s, table.omega_rad_s, rtol=1e-6)
    for dof in ("heave", "roll", "pitch"):
        np.testing.assert_allclose(getattr(read, dof), getattr(table, dof), rtol=1e-5, atol=1e-7)
    assert isinstance(read_rao_file(path, 10.0), RAOTable)


def test_interpolation_is_linear_in_frequency_and_wraps_heading():
    w = np.array([0.5, 1.5])
    h = np.array([0.0, 330.0])
    heave = np.array([[1.0, 3.0], [2.0, 4.0]], dtype=complex)
    zero = np.zeros((2, 2), complex)
    t = RAOTable(omega_rad_s=w, heading_deg=h, heave=heave, roll=zero, pitch=zero)
    assert t.evaluate(1.0, 0.0).heave[0] == pytest.approx(1.5)
    # 345 deg lies between 330 (value 3.5 at w = 1) and 360 = 0 (1.5): halfway
    assert t.evaluate(1.0, 345.0).heave[0] == pytest.approx(2.5)
    assert t.evaluate(1.0, -15.0).heave[0] == pytest.approx(2.5)


def test_out_of_range_frequency_and_heading_name_the_field():
    t = _table()
    with pytest.raises(ConfigError) as err:
        t.evaluate([0.1, 1.0], 180.0)
    assert err.value.field == "vessel.rao" and "0.2-2 rad/s" in str(err.value)
    single = RAOTable(omega_rad_s=OMEGA, heading_deg=[180.0], heave=t.heave[:, :1],
                      roll=t.roll[:, :1], pitch=t.pitch[:, :1])
    with pytest.raises(ConfigError) as err:
        single.evaluate(1.0, 150.0)
    assert err.value.field == "vessel.rao" and "sea.heading_deg" in str(err.value)


@pytest.mark.parametrize("content, fragment", [
    ("# phase_unit = deg\n# phase_convention = lead\n# heading_convention = to\n"
     "frequency,heading_deg\n", "frequency_unit"),
    ("# frequency_unit = rpm\n", "frequency_unit = one of"),
    ("# frequency_unit = rad/s\n# phase_unit = deg\n# phase_convention = lead\n"
     "# heading_convention = to\nfrequency,heading_deg,heave_amp\n1,180,1\n", "missing column"),
])
def test_bad_csv_header_names_the_field(tmp_path, content, fragment):
    path = tmp_path / "bad.csv"
    path.write_text(content)
    with pytest.raises(ConfigError) as err:
        read_rao_csv(path)
    assert err.value.field == "vessel.rao" and fragment in str(err.value)


def test_incomplete_grid_is_rejected(tmp_path):
    path = tmp_path / "r.csv"
    _write_csv(path, [(0.2, 180, 1, 0, 0, 0, 0, 0), (0.4, 180, 1, 0, 0, 0, 0, 0),
                      (0.2, 90, 1, 0, 0, 0, 0, 0)])
    with pytest.raises(ConfigError) as err:
        read_rao_csv(path)
    assert err.value.field == "vessel.rao" and "missing 0.4 rad/s at heading 90" in str(err.value)


def test_unknown_extension_names_the_field(tmp_path):
    with pytest.raises(ConfigError) as err:
        read_rao_file(tmp_path / "rao.txt")
    assert err.value.field == "vessel.rao"


# --- closed form (Jensen, Mansour & Olsen 2004) -------------------------------------------

JMO = JensenMansourOlsenRAO(length_m=80.0, beam_m=18.0, draft_m=6.0, block_coefficient=0.7)


def test_jmo_long_waves_heave_follows_the_surface_and_pitch_the_slope():
    """w -> 0: H3 -> 1, H5 -> j k cos(chi) (the wave slope, theta positive bow down)."""
    w = np.array([0.02, 0.05])
    k = w**2 / G
    head = JMO.evaluate(w, 180.0)
    np.testing.assert_allclose(head.heave, 1.0, atol=5e-3)
    np.testing.assert_allclose(head.pitch, -1j * k, rtol=0.02)
    following = JMO.evaluate(w, 0.0)
    np.testing.assert_allclose(following.pitch, 1j * k, rtol=0.02)


def test_jmo_falls_off_at_high_frequency_and_has_no_pitch_or_roll_in_beam_seas():
    assert np.all(np.abs(JMO.evaluate(np.linspace(1.2, 3.0, 10), 180.0).heave) < 0.1)
    beam = JMO.evaluate(np.linspace(0.2, 2.0, 10), 90.0)
    np.testing.assert_allclose(beam.pitch, 0.0, atol=1e-15)
    np.testing.assert_allclose(beam.roll, 0.0)


def test_jmo_resonance_phase_lag_is_a_quarter_period_at_sqrt_g_over_2t():
    """R = 1/(1 - 2kT + j...) has arg -90 deg at w_n = sqrt(g/(2T)) (heave/pitch natural freq.)."""
    wn = JMO.natural_frequency_rad_s
    assert wn == pytest.approx(math.sqrt(G / 12.0))
    beam = JMO.evaluate(wn, 90.0)  # beam seas: sin(s)/s = 1, no sign changes of the excitation
    assert np.angle(beam.heave[0]) == pytest.approx(-math.pi / 2, abs=1e-9)


@pytest.mark.filterwarnings("ignore::hcctrl.rao.RAOPhaseStepWarning")  # random phases
def test_rao_from_config_reads_a_table(tmp_path):
    path = tmp_path / "t.csv"
    write_rao_csv(_table(), path)
    c = load_config().replace(**{"vessel.rao": str(path)})
    _assert_same(rao_from_config(c), _table())
    assert isinstance(rao_from_config(load_config()), JensenMansourOlsenRAO)


# --- interpolation between coarse rows: amplitude and unwrapped phase (issue 11, section 5) ----

DELAY_S = 2.0  # H = exp(-j w tau): |H| = 1, phase -w tau, a pure delay (linear phase)


def _delay_table(step_rad_s: float, interpolation: str = "amplitude-phase") -> RAOTable:
    w = np.arange(0.2, 4.0 + 1e-9, step_rad_s)
    h = np.exp(-1j * w * DELAY_S)[:, None]
    return RAOTable(omega_rad_s=w, heading_deg=[180.0], heave=h, roll=0 * h, pitch=0 * h,
                    source="delay", interpolation=interpolation)


def test_coarse_rows_keep_the_amplitude_with_amplitude_phase_interpolation():
    """Rows (2 pi / 3) / tau = 1.05 rad/s apart turn the delay's phase by 120 deg: midway,
    Re/Im interpolation gives |H| = cos(60 deg) = 0.5 instead of 1; amplitude/phase
    interpolation is exact for a linear phase and a constant amplitude."""
    step = (2.0 * math.pi / 3.0) / DELAY_S  # 120 deg of phase per row
    exact = _delay_table(step)
    mid = exact.omega_rad_s[:-1] + step / 2
    ap = exact.evaluate(mid, 180.0).heave
    np.testing.assert_allclose(np.abs(ap), 1.0, rtol=1e-12)
    np.testing.assert_allclose(ap, np.exp(-1j * mid * DELAY_S), atol=1e-12)
    reim = _delay_table(step, "re-im").evaluate(mid, 180.0).heave
    np.testing.assert_allclose(np.abs(reim), math.cos(math.radians(60.0)), rtol=1e-9)


def test_the_two_interpolations_agree_on_a_fine_table():
    """10 deg per row: the Re/Im chord is shorter by at most 1 - cos(5 deg) = 0.4 %."""
    step = math.radians(10.0) / DELAY_S
    w = np.linspace(0.3, 1.9, 101)
    a = _delay_table(step).evaluate(w, 180.0).heave
    b = _delay_table(step, "re-im").evaluate(w, 180.0).heave
    np.testing.assert_allclose(np.abs(b), np.abs(a), rtol=1 - math.cos(math.radians(5.0)) + 1e-9)


def test_heading_blend_takes_the_shorter_phase_arc():
    """Phases +170 and -170 deg at two headings: halfway is 180 deg at the full amplitude (not
    0 deg, the mean of the two numbers; the Re/Im mean would be shortened to cos 10 deg)."""
    w = np.array([0.5, 1.5])
    h = np.exp(1j * np.radians([[170.0, -170.0], [170.0, -170.0]]))
    t = RAOTable(omega_rad_s=w, heading_deg=[150.0, 180.0], heave=h, roll=0 * h, pitch=0 * h)
    value = t.evaluate(1.0, 165.0).heave[0]
    assert value == pytest.approx(-1.0, abs=1e-12)


def test_a_table_turning_the_phase_fast_is_warned_about(tmp_path):
    coarse = _delay_table((2.0 * math.pi / 3.0) / DELAY_S)  # 120 deg per row
    with pytest.warns(RAOPhaseStepWarning, match="heave phase turns by 120 deg"):
        coarse.warn_coarse_phase()
    fine = _delay_table(math.radians(PHASE_STEP_WARN_DEG - 5.0) / DELAY_S)
    assert fine.phase_steps() == []
    path = tmp_path / "coarse.csv"  # and through the config, as a run reads it
    write_rao_csv(coarse, path)
    config = load_config().replace(**{"vessel.rao": str(path), "sea.omega_min_rad_s": 0.3,
                                      "sea.omega_max_rad_s": 1.8})
    with pytest.warns(RAOPhaseStepWarning):
        table = rao_from_config(config)
    assert table.interpolation == "amplitude-phase"
    with pytest.warns(RAOPhaseStepWarning):
        reim = rao_from_config(config.replace(**{"vessel.rao_interpolation": "re-im"}))
    assert reim.interpolation == "re-im"


def test_phase_of_a_vanishing_response_is_not_warned_about():
    """Roll of a head-sea table is ~0: its phase is noise and says nothing about coarseness."""
    w = np.linspace(0.2, 2.0, 10)
    rng = np.random.default_rng(3)
    heave = np.exp(-0.1j * w)[:, None]
    roll = 1e-9 * np.exp(1j * rng.uniform(-3, 3, (10, 1)))
    t = RAOTable(omega_rad_s=w, heading_deg=[180.0], heave=heave, roll=roll, pitch=0 * heave)
    assert [s[0] for s in t.phase_steps()] == ["roll"]  # relative to its own largest value
    t2 = RAOTable(omega_rad_s=w, heading_deg=[180.0], heave=heave, roll=roll * 0.0,
                  pitch=0 * heave)
    assert t2.phase_steps() == []


def test_cli_shows_the_phase_warning_in_one_line(tmp_path, capsys):
    from hcctrl.app.cli import main

    path = tmp_path / "coarse.csv"
    write_rao_csv(_delay_table((2.0 * math.pi / 3.0) / DELAY_S), path)
    assert main(["sea", "--json", "--set", f"vessel.rao={path}", "--set",
                 "sea.omega_min_rad_s=0.3", "--set", "sea.omega_max_rad_s=1.8"]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    assert err and all(line.startswith("hcctrl: warning: vessel.rao") for line in err)
