"""Hostile input at the edge (issue 11, section 4): every reader, every output path.

Each class of input that used to end in a traceback is here as a one-line ``ConfigError``
(exit status 2 from the CLI), or as a correct result.
"""

from __future__ import annotations

import functools
import importlib
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

from hcctrl.app.cli import main
from hcctrl.config import load_config
from hcctrl.errors import ConfigError
from hcctrl.motion_log import read_motion_log
from hcctrl.rao import RAOTable
from hcctrl.rao_io import read_rao_file, read_wamit_4, write_rao_csv
from hcctrl.vessel import crane_tip_motion

BASE = load_config()
HUGE = "9" * 400  # an integer no float can hold


def _one_line_exit_2(argv, capsys) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err
    return err


# --- a motion log exactly as long as the run --------------------------------------------------


@pytest.mark.parametrize("step", [0.01, 0.02, 0.05, 0.2])
@pytest.mark.parametrize("start", [0.0, 1000.1])
def test_log_exactly_as_long_as_the_run_is_accepted(tmp_path, step, start):
    """A 600 s log for a 600 s run: the resampled grid keeps the last sample (it ended at
    599.99 s when stepping by the median), and a linear heave is resampled exactly."""
    n = int(round(600.0 / step))
    t = start + step * np.arange(n + 1)
    path = tmp_path / "log.csv"
    path.write_text("time_s,heave_m\n" + "\n".join(f"{a:.10g},{0.01 * (a - start):.10g}"
                                                   for a in t))
    log = read_motion_log(path)
    assert log.time_s[0] == 0.0 and log.time_s[-1] == pytest.approx(600.0, rel=1e-12)
    np.testing.assert_allclose(np.diff(log.time_s), step, rtol=1e-9)
    np.testing.assert_allclose(log.heave_m, 0.01 * log.time_s, atol=1e-9)
    config = BASE.replace(**{"vessel.motion": "file", "vessel.file": str(path),
                             "sim.duration_s": 600.0})
    assert crane_tip_motion(config).is_sampled


def test_a_log_shorter_than_the_run_is_still_refused(tmp_path):
    path = tmp_path / "log.csv"
    path.write_text("time_s,heave_m\n" + "\n".join(f"{0.01 * k:.10g},0" for k in range(59999)))
    config = BASE.replace(**{"vessel.motion": "file", "vessel.file": str(path),
                             "sim.duration_s": 600.0})
    with pytest.raises(ConfigError, match="at least sim.duration_s"):
        crane_tip_motion(config)


# --- text files that are not UTF-8, and UTF-8 with a byte-order mark ----------------------------

def _rao_table() -> RAOTable:
    omega = np.linspace(0.2, 2.0, 4)
    heave = np.outer(1.0 / (1.0 + omega ** 2), [1.0, 1.0]) * np.exp(-0.5j)
    return RAOTable(omega_rad_s=omega, heading_deg=np.array([0.0, 180.0]), heave=heave,
                    roll=0.01 * heave, pitch=0.02 * heave)


def _wamit_text(table: RAOTable) -> str:
    rows = []
    for i, w in enumerate(table.omega_rad_s):
        for j, beta in enumerate(table.heading_deg):
            for mode, dof in ((3, "heave"), (4, "roll"), (5, "pitch")):
                h = getattr(table, dof)[i, j]
                rows.append(f"{2 * math.pi / w:.8E} {beta:.6E} {mode} {abs(h):.8E} "
                            f"{math.degrees(np.angle(h)):.8E} {h.real:.8E} {h.imag:.8E}")
    return "\n".join(rows) + "\n"


def _valid_text(kind: str, tmp_path) -> str:
    """A valid file of each reader's kind, as text."""
    if kind == "config":
        return "# a lift\n[cable]\nlength_m = 120.0\n"
    if kind == "csv":
        write_rao_csv(_rao_table(), tmp_path / "t.csv")
        return (tmp_path / "t.csv").read_text()
    if kind == "wamit":
        return _wamit_text(_rao_table())
    return "time_s,heave_m\n" + "\n".join(f"{0.5 * k},{math.sin(0.5 * k)}" for k in range(20))


def _read(kind: str, path):
    if kind == "config":
        return load_config(path)
    if kind in ("csv", "wamit"):
        return read_rao_file(path)
    return read_motion_log(path)


SUFFIX = {"config": ".toml", "csv": ".csv", "wamit": ".4", "log": ".csv"}
FIELD = {"config": "--config", "csv": "vessel.rao", "wamit": "vessel.rao", "log": "vessel.file"}
KINDS = list(SUFFIX)


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("content", [
    bytes(range(256)) * 4,  # binary
    "# Bølgehøyde målt på dekk\n".encode("latin-1"),  # Latin-1 text
], ids=["binary", "latin-1"])
def test_a_file_that_is_not_utf8_is_one_config_error(tmp_path, kind, content):
    path = tmp_path / f"bad{SUFFIX[kind]}"
    path.write_bytes(content + _valid_text(kind, tmp_path).encode())
    with pytest.raises(ConfigError) as err:
        _read(kind, path)
    assert err.value.field == FIELD[kind] and "UTF-8" in str(err.value)
    assert "\n" not in str(err.value)


@pytest.mark.parametrize("kind", KINDS)
def test_a_utf8_byte_order_mark_is_accepted(tmp_path, kind):
    """The same file with and without a BOM reads the same."""
    text = _valid_text(kind, tmp_path)
    plain, bom = tmp_path / f"plain{SUFFIX[kind]}", tmp_path / f"bom{SUFFIX[kind]}"
    plain.write_text(text, encoding="utf-8")
    bom.write_text(text, encoding="utf-8-sig")
    assert bom.read_bytes().startswith(b"\xef\xbb\xbf")
    a, b = _read(kind, plain), _read(kind, bom)
    if kind == "config":
        assert a.to_dict() == b.to_dict()
    elif kind == "log":
        np.testing.assert_array_equal(a.heave_m, b.heave_m)
    else:
        np.testing.assert_array_equal(a.heave, b.heave)


def test_cli_refuses_a_binary_config_in_one_line(tmp_path, capsys):
    path = tmp_path / "x.toml"
    path.write_bytes(b"\x89PNG\r\n\x1a\n\x00\xff")
    assert "--config" in _one_line_exit_2(["config", "--config", str(path)], capsys)


# --- integers too large for a float --------------------------------------------------------------

@pytest.mark.parametrize("digits", [400, 5000])  # 5000 is past Python's int-string limit too
def test_a_huge_integer_is_a_config_error_from_set(digits, capsys):
    err = _one_line_exit_2(["config", "--set", f"load.mass_kg={'9' * digits}"], capsys)
    assert "load.mass_kg" in err and len(err) < 300


def test_a_huge_integer_is_a_config_error_from_a_file_and_the_api(tmp_path):
    path = tmp_path / "huge.toml"
    path.write_text(f"[load]\nmass_kg = {HUGE}\n")
    with pytest.raises(ConfigError) as err:
        load_config(path)
    assert err.value.field == "load.mass_kg" and "400 digits" in str(err.value)
    with pytest.raises(ConfigError) as err:
        BASE.replace(**{"load.mass_kg": int(HUGE)})
    assert err.value.field == "load.mass_kg"
    with pytest.raises(ConfigError) as err:  # an integer key: refused by its range, briefly
        BASE.replace(**{"sea.components": int(HUGE)})
    assert "400 digits" in str(err.value)


# --- WAMIT .4: non-finite rows, coinciding headings, the first column --------------------------

@pytest.mark.parametrize("bad", ["NaN", "inf", "-Infinity"])
def test_wamit_rows_with_nan_or_inf_are_refused(tmp_path, bad):
    lines = _wamit_text(_rao_table()).splitlines()
    cells = lines[4].split()
    cells[5] = bad
    lines[4] = " ".join(cells)
    path = tmp_path / "v.4"
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(ConfigError, match="finite numbers .line 5"):
        read_wamit_4(path)


@pytest.mark.parametrize("kind", ["csv", "wamit"])
def test_headings_equal_modulo_360_are_one_clear_error(tmp_path, kind):
    """0 and 359.9999999999 deg are the same heading: a duplicate, named, not a ValueError."""
    table = _rao_table()
    moved = RAOTable(omega_rad_s=table.omega_rad_s, heading_deg=np.array([0.0, 180.0]),
                     heave=table.heave, roll=table.roll, pitch=table.pitch)
    path = tmp_path / f"v{SUFFIX[kind]}"
    if kind == "csv":
        write_rao_csv(moved, path)
        text = path.read_text().replace(",180.0,", ",359.9999999999,")
    else:
        text = _wamit_text(moved).replace("1.800000E+02", "3.599999999999E+02")
    path.write_text(text)
    with pytest.raises(ConfigError) as err:
        read_rao_file(path)
    assert err.value.field == "vessel.rao" and "modulo 360" in str(err.value)
    assert "359.9999999999" in str(err.value)


def _wamit_first_column(table: RAOTable, unit: str) -> str:
    """The .4 text with its first column as WAMIT IPEROUT = 2 (rad/s) or 3 (Hz) writes it."""
    lines = []
    for line in _wamit_text(table).splitlines():
        cells = line.split()
        w = 2 * math.pi / float(cells[0])
        cells[0] = f"{w if unit == 'rad/s' else w / (2 * math.pi):.10E}"
        lines.append(" ".join(cells))
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize("iperout, unit", [(2, "rad/s"), (3, "Hz")])
def test_wamit_frequency_columns_read_as_stated(tmp_path, iperout, unit):
    table = _rao_table()
    path = tmp_path / "v.4"
    path.write_text(_wamit_first_column(table, unit))
    read = read_wamit_4(path, iperout=iperout)
    np.testing.assert_allclose(read.omega_rad_s, table.omega_rad_s, rtol=1e-7)
    np.testing.assert_allclose(read.heave, table.heave, rtol=1e-7)


def _vessel_like_table() -> RAOTable:
    """Heave -> 1 in long waves, -> 0 in short ones, as every floating vessel's."""
    omega = np.linspace(0.2, 3.0, 8)
    heave = np.outer(1.0 / (1.0 + (omega / 0.8) ** 4), [1.0, 1.0]) + 0j
    return RAOTable(omega_rad_s=omega, heading_deg=np.array([0.0, 180.0]), heave=heave,
                    roll=0.0 * heave, pitch=0.0 * heave)


def test_a_frequency_column_read_as_periods_is_refused(tmp_path):
    """IPEROUT = 2 output read with the default IPEROUT = 1: the heave RAO would follow short
    waves and ignore long ones; refused, naming vessel.wamit_iperout."""
    path = tmp_path / "v.4"
    path.write_text(_wamit_first_column(_vessel_like_table(), "rad/s"))
    assert read_wamit_4(path, iperout=2).heave[0, 0] == pytest.approx(1.0, abs=0.01)
    with pytest.raises(ConfigError, match="vessel.wamit_iperout"):
        read_wamit_4(path)
    with pytest.raises(ConfigError, match="vessel.wamit_iperout"):
        read_wamit_4(path, iperout=4)


def test_wamit_special_periods(tmp_path):
    """WAMIT's PER = 0 is the infinite period (omega = 0, heave follows the surface: 1) and joins
    the table; PER = -1 is the zero period (omega = infinity) and is skipped; other negative
    values are refused."""
    table = _vessel_like_table()
    text = _wamit_text(table)
    limits = "".join(f"{per} {beta:.1f} 3 1.0 0.0 1.0 0.0\n{per} {beta:.1f} 4 0 0 0 0\n"
                     f"{per} {beta:.1f} 5 0 0 0 0\n"
                     for per in ("0.0", "-1.0") for beta in (0.0, 180.0))
    path = tmp_path / "v.4"
    path.write_text(limits + text)
    read = read_wamit_4(path)
    assert read.omega_rad_s[0] == 0.0 and read.omega_rad_s.size == table.omega_rad_s.size + 1
    np.testing.assert_allclose(read.evaluate(0.0, 180.0).heave, 1.0)
    np.testing.assert_allclose(read.heave[1:], table.heave, rtol=1e-7)
    path.write_text("-2.0 0.0 3 1.0 0.0 1.0 0.0\n" + text)
    with pytest.raises(ConfigError, match="WAMIT's 0"):
        read_wamit_4(path)


# --- the design's pole-based stability limit: no endless bracket --------------------------------

@pytest.mark.parametrize("key", ["cable.length_m", "lowering.start_length_m",
                                 "uncertainty.cable_length_min_m"])
def test_a_cable_shorter_than_a_metre_is_refused(capsys, key):
    """K_c = EA/L overflowed to inf at L = 1e-300 m and the design ended in a LinAlgError
    traceback; every cable length is >= :data:`hcctrl.config.MIN_CABLE_LENGTH_M`, as the
    lengths a run hauls in to."""
    err = _one_line_exit_2(["design", "--set", f"{key}=1e-300"], capsys)
    assert key in err and ">= 1 " in err


@pytest.mark.parametrize("item, key", [("load.mass_kg=1e300", "load.mass_kg"),
                                       ("load.added_mass_kg=1e300", "load.added_mass_kg"),
                                       ("cable.ea_N=1e300", "cable.ea_N")])
def test_a_load_or_rope_beyond_any_crane_is_refused(capsys, item, key):
    """A 1e300 kg load ended the design in a singular-matrix traceback."""
    err = _one_line_exit_2(["design", "--set", item], capsys)
    assert key in err and "<= 1e+" in err


@pytest.mark.parametrize("item, key, fragment", [
    ("supply.oil_bulk_modulus_Pa=1e-12", "supply.oil_bulk_modulus_Pa", ">= 1e+06"),
    ("valve.spool_frequency_hz=1e-12", "valve.spool_frequency_hz", ">= 0.01")])
def test_a_servo_without_stiffness_or_bandwidth_is_refused(capsys, item, key, fragment):
    """Found by setting every numeric key to its bounds: an oil bulk modulus or a spool
    frequency of 1e-12 ended the design in a root-bracketing ValueError traceback."""
    err = _one_line_exit_2(["design", "--set", item], capsys)
    assert key in err and fragment in err


@pytest.mark.parametrize("item, key", [("sea.t1_s=0.1", "sea.t1_s"),
                                       ("sea.tp_s=0.1", "sea.tp_s"),
                                       ("sea.period_s=0.1", "sea.period_s")])
def test_a_wave_period_below_a_second_is_refused(capsys, item, key):
    """A 0.1 s sea put all its energy above the frequencies integrated over (m0 = 0) and
    ``design --robust`` ended in a ZeroDivisionError traceback."""
    err = _one_line_exit_2(["design", "--robust", "--set", "sea.spectrum=jonswap", "--set", item],
                           capsys)
    assert key in err and ">= 1 " in err


def test_absurd_leakage_ends_the_pole_search_with_a_clear_error(capsys):
    err = _one_line_exit_2(["design", "--set", "valve.external_leakage_m3_s_Pa=1e8"], capsys)
    assert "valve.external_leakage_m3_s_Pa" in err and "zeta_h" in err


# --- figure and file outputs -----------------------------------------------------------------

PLOTS = ["bode", "nyquist", "rlocus", "resonance"]


# the plot commands' linear design (seconds of CPU each), computed once per config (the
# module: the package `analysis` exports the function under the same name)
_DESIGN_MODULE = importlib.import_module("analysis.design")
_design_once = functools.cache(_DESIGN_MODULE.design)


@pytest.fixture
def design_once(monkeypatch):
    """The output-path tests below claim where the figure goes, not what the design is (the
    plot commands' own tests in test_analysis_cli compute it afresh): they share one design."""
    monkeypatch.setattr(_DESIGN_MODULE, "design", _design_once)


@pytest.fixture
def no_design(monkeypatch):
    """Fail the test if the plot command computes its design."""
    def forbidden(*args, **kwargs):
        pytest.fail("the design was computed before --out was checked")

    monkeypatch.setattr(_DESIGN_MODULE, "design", forbidden)


@pytest.mark.parametrize("command", PLOTS)
@pytest.mark.parametrize("out, fragment", [
    ("missing/fig.png", "existing folder"),
    ("fig.bogus", "ending in one of"),
    # nobody, not even root, creates files in /proc (for root os.access says it could: the
    # refusal used to come after the design and the drawing)
    ("/proc/fig.png", "writable"),
])
def test_bad_figure_paths_are_one_line_before_computing(tmp_path, monkeypatch, capsys, no_design,
                                                        command, out, fragment):
    monkeypatch.chdir(tmp_path)
    if out.startswith("/proc") and not os.path.isdir("/proc"):
        pytest.skip("no /proc on this system")
    assert fragment in _one_line_exit_2([command, "--out", out], capsys)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.skipif(not os.path.isdir("/proc/self/fdinfo"), reason="needs Linux's /proc")
def test_a_folder_that_takes_no_new_files_is_found_by_creating_one(tmp_path):
    """An output folder is checked by creating a file in it (and removing it), not by
    ``os.access``, which says "writable" to root for /proc too."""
    from hcctrl.output_directory import creation_error, prepare_output_directory

    assert creation_error(tmp_path) is None and list(tmp_path.iterdir()) == []
    assert isinstance(creation_error("/proc/self/fdinfo"), OSError)
    with pytest.raises(ConfigError, match="expected a writable directory"):
        prepare_output_directory("/proc/self/fdinfo")


@pytest.mark.parametrize("out, written", [
    (".", "bode.png"), ("figs", "figs/bode.png"), ("mybode", "mybode.png"),
    ("b.svg", "b.svg"),
])
def test_figure_path_reported_is_the_file_written(tmp_path, monkeypatch, capsys, design_once, out,
                                                 written):
    """A folder gets the default name inside it, a bare name the default extension; the path
    printed is the file that exists afterwards (no silent DIR.png)."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "figs").mkdir()
    assert main(["bode", "--out", out, "--json"]) == 0
    reported = json.loads(capsys.readouterr().out)["figure"]
    assert os.path.normpath(reported) == os.path.normpath(written)
    assert (tmp_path / written).is_file()
    assert not (tmp_path / "figs.png").exists()


def test_spectrum_csv_path_is_checked_before_computing(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert "existing folder" in _one_line_exit_2(["sea", "--spectrum-csv", "no/S.csv"], capsys)
    (tmp_path / "out").mkdir()
    assert main(["sea", "--spectrum-csv", "out"]) == 0
    assert (tmp_path / "out" / "spectrum.csv").is_file()


# --- a closed pipe --------------------------------------------------------------------------------

@pytest.mark.parametrize("argv", [
    ["config", "--json"],
    # slow: the same handler in cli.main (both outputs fit the stdout buffer, so both fail
    # at its flush), after 3-4 s of importing the numerical stack in a fresh process
    pytest.param(["sea", "--json"], marks=pytest.mark.slow)])
def test_a_closed_stdout_pipe_ends_quietly(argv):
    """`hcctrl ... | head`: the reader is gone before hcctrl writes; no BrokenPipeError
    traceback (the Python recipe: stdout to devnull, exit status 1)."""
    read_end, write_end = os.pipe()
    os.close(read_end)  # the reader has gone away
    proc = subprocess.run([sys.executable, "-m", "hcctrl", *argv], stdout=write_end,
                          stderr=subprocess.PIPE, text=True)
    os.close(write_end)
    assert "Traceback" not in proc.stderr and "BrokenPipeError" not in proc.stderr
    assert proc.returncode == 1


# --- output folders: nothing of the user's is overwritten (issue 15) --------------------------

SHORT_RUN = ["--set", "sim.duration_s=12", "--set", "sim.transient_s=6", "--set", "sim.ramp_s=3"]


@pytest.mark.parametrize("command, users_file", [("simulate", "timeseries.csv"),
                                                 ("lower", "windows.csv")])
def test_a_folder_holding_the_users_files_is_refused_before_computing(tmp_path, capsys, command,
                                                                     users_file):
    mine = tmp_path / users_file
    mine.write_text("my own data\n")
    err = _one_line_exit_2([command, "--out", str(tmp_path)], capsys)
    assert users_file in err and "--out" in err
    assert mine.read_text() == "my own data\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == [users_file]


def test_an_earlier_output_of_the_same_command_is_written_again(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["simulate", *SHORT_RUN, "--out", str(out)]) == 0
    first = sorted(p.name for p in out.iterdir())
    assert "timeseries.csv" in first and ".hcctrl-output.json" in first
    assert main(["simulate", *SHORT_RUN, "--out", str(out)]) == 0
    assert sorted(p.name for p in out.iterdir()) == first
    capsys.readouterr()
    # the same folder is not another command's: `lower` did not write it
    assert "earlier `hcctrl lower --out` folder" in _one_line_exit_2(
        ["lower", "--out", str(out)], capsys)


@pytest.mark.parametrize("settings, fragment", [
    (["lowering.window_m=1e-6"], "at most 10000 windows"),
    (["lowering.window_m=0.01", "lowering.end_length_m=100"], "4 output samples per window"),
])
def test_a_window_count_that_grows_as_one_over_the_width_is_bounded(capsys, settings, fragment):
    argv = ["lower"] + [a for s in settings for a in ("--set", s)]
    assert fragment in _one_line_exit_2(argv, capsys)


@pytest.mark.parametrize("settings", [["lowering.speed_m_s=1e-4"], ["lowering.hold_s=86000"]])
def test_a_lowering_longer_than_a_run_may_be_is_refused_naming_its_own_keys(capsys, settings):
    """A slow payout (or a long hold) makes the lowering's derived run longer than
    :data:`hcctrl.config.MAX_RUN_S`: refused on the lowering's keys, which the user set,
    not on the derived sim.duration_s, which they did not."""
    argv = ["lower"] + [a for s in settings for a in ("--set", s)]
    err = _one_line_exit_2(argv, capsys)
    assert "lowering.speed_m_s" in err and "at most 86400 s" in err and "sim.duration_s" not in err


def test_a_noise_sample_finer_than_the_step_is_refused(capsys):
    err = _one_line_exit_2(["simulate", "--set", "sensor.noise_std_m=0.01",
                            "--set", "sensor.sample_time_s=1e-9"], capsys)
    assert "sensor.sample_time_s" in err


# --- a file without end ------------------------------------------------------------------------


@pytest.fixture
def small_file_limit(monkeypatch):
    """The largest file hcctrl reads, 64 KiB for the test instead of 1 GiB."""
    import hcctrl.textfile

    monkeypatch.setattr(hcctrl.textfile, "MAX_FILE_BYTES", 1 << 16)


@pytest.mark.skipif(not os.path.exists("/dev/zero"), reason="needs /dev/zero")
@pytest.mark.parametrize("argv", [["config", "--config", "/dev/zero"],
                                  ["sweep", "--scatter", "/dev/zero", "--out", "s"]])
def test_a_file_without_end_is_refused_after_the_limit(tmp_path, monkeypatch, capsys,
                                                      small_file_limit, argv):
    """/dev/zero (or a multi-gigabyte mistake) given as a config or a scatter table: refused
    in one line once :data:`hcctrl.textfile.MAX_FILE_BYTES` are read, instead of reading until
    the memory is full (the process was killed)."""
    monkeypatch.chdir(tmp_path)
    assert "of at most 0.0625 MiB" in _one_line_exit_2(argv, capsys)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.skipif(not os.path.exists("/dev/zero"), reason="needs /dev/zero")
def test_a_motion_log_that_is_no_regular_file_is_named_so(capsys):
    """A device (or folder) as the motion log is refused as what it is, not as "not found"."""
    err = _one_line_exit_2(["simulate", "--set", "vessel.motion=file",
                            "--set", "vessel.file=/dev/zero"], capsys)
    assert "vessel.file" in err and "not a regular file" in err


def test_a_gzip_hindcast_that_unpacks_beyond_the_limit_is_refused(tmp_path, small_file_limit):
    """A small gzip file that unpacks to more than the limit (a "zip bomb"): refused once the
    limit is unpacked."""
    import gzip

    from hcctrl.metocean import read_metocean

    bomb = tmp_path / "hindcast.csv.gz"
    bomb.write_bytes(gzip.compress(b"0" * (1 << 20)))
    with pytest.raises(ConfigError, match="unpacked"):
        read_metocean(bomb, "--hindcast")
