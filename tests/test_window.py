"""Weather-restricted operations (issue 17): metocean files, weather-window statistics on series
whose windows are counted by hand, forecasts, alpha tables, the DAF reference, and
``hcctrl window`` end to end."""

from __future__ import annotations

import gzip
import json
import math
from datetime import datetime, timezone
from pathlib import Path

import numpy as np
import pytest

from hcctrl.app.cli import main
from hcctrl.dynamic_amplification import dynamic_amplification_factor, offshore_in_air_daf
from hcctrl.errors import ConfigError
from hcctrl.metocean import MetoceanSeries, read_metocean
from hcctrl.weather_restricted import read_alpha_table, reference_period
from hcctrl.weather_window import (
    GAP,
    OUTSIDE_TP_RANGE,
    LimitCurve,
    check_forecast,
    window_statistics,
)

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
H = 3600.0
FLAT_2M = LimitCurve((4.0, 16.0), (2.0, 2.0), ("max_tension", "max_tension"))


def _series(start: tuple[int, ...], hs, step_s: float = H, tp: float = 8.0,
            drop: tuple[int, ...] = ()) -> MetoceanSeries:
    """A regular series from ``start`` (UTC) with records ``drop`` left out."""
    t0 = int(datetime(*start, tzinfo=timezone.utc).timestamp())
    t = t0 + (step_s * np.arange(len(hs))).astype(np.int64)
    keep = np.ones(len(hs), bool)
    keep[list(drop)] = False
    return MetoceanSeries("hand-made", "csv", t[keep], np.asarray(hs, float)[keep],
                          np.full(int(keep.sum()), tp), float(step_s), len(drop))


# --- weather windows counted by hand -----------------------------------------------------------


def test_a_one_day_storm_in_a_calm_month():
    """April (30 days, hourly), H_s 1 m but 5 m on day 10 (steps 216-239); limit 2 m, T_R =
    12 h (12 steps). Start steps 0-708 (709); workable windows start at 0-204 and 240-708."""
    hs = np.ones(720)
    hs[216:240] = 5.0
    april = window_statistics(_series((2021, 4, 1), hs), FLAT_2M, 12 * H).months[3]
    assert april.hours_of_data == 720.0
    assert april.window_probability == pytest.approx((205 + 469) / 709, rel=1e-12)
    assert april.share_workable == pytest.approx(696 / 720, rel=1e-12)
    # waiting: the starts 205-239 wait 35 ... 1 h for the window at 240, the rest 0
    assert april.mean_wait_h == pytest.approx(sum(range(1, 36)) / 709, rel=1e-12)
    assert april.p90_wait_h == 0.0  # 674 of 709 starts (95 %) wait nothing
    assert april.censored_h == 0.0


def test_a_window_belongs_to_the_month_it_starts_in():
    """Jan 31 00:00 to Feb 1 23:00 hourly, storm at Feb 1 06:00 and 07:00 (steps 30, 31),
    T_R = 12 h: a window starting on Jan 31 after 18:00 runs into the storm and fails, counted
    for January. Start steps 0-36; workable windows start at 0-18 and 32-36."""
    hs = np.ones(48)
    hs[30:32] = 5.0
    st = window_statistics(_series((2021, 1, 31), hs), FLAT_2M, 12 * H)
    jan, feb = st.months[0], st.months[1]
    assert (jan.hours_of_data, feb.hours_of_data) == (24.0, 24.0)
    assert jan.window_probability == pytest.approx(19 / 24)  # starts 0-23
    assert feb.window_probability == pytest.approx(5 / 13)  # starts 24-36
    # January: starts 19-23 wait 13 ... 9 h for step 32; P90: 19 zeros, then 9, 10, 11 ...:
    # 22 of 24 starts (91.7 %) wait at most 11 h
    assert jan.mean_wait_h == pytest.approx((9 + 10 + 11 + 12 + 13) / 24)
    assert jan.p90_wait_h == 11.0
    assert feb.mean_wait_h == pytest.approx(sum(range(1, 9)) / 13)  # 24-31 wait 8 ... 1 h
    assert feb.p90_wait_h == 7.0  # (5 + 7) / 13 = 92 % wait at most 7 h
    assert st.months[2].window_probability is None and st.months[2].hours_of_data == 0.0
    assert st.whole.window_probability == pytest.approx(24 / 37)


def test_a_gap_in_the_records_is_not_workable():
    """48 calm hours with the records at 20, 21, 22 h missing: three gap steps; T_R = 12 h:
    workable windows start at 0-8 and 23-36 of 0-36."""
    st = window_statistics(_series((2021, 4, 1), np.ones(48), drop=(20, 21, 22)), FLAT_2M, 12 * H)
    assert st.months[3].window_probability == pytest.approx(23 / 37)
    assert st.months[3].share_workable == pytest.approx(45 / 48)
    assert st.months[3].hours_of_data == 48.0  # the gap is part of the month's time


def test_a_late_record_keeps_its_step():
    series = _series((2021, 4, 1), np.ones(24))
    jittered = MetoceanSeries(series.path, "csv", series.time_s + np.where(
        np.arange(24) >= 10, 600, 0), series.hs_m, series.tp_s, H, 0)  # 10 min late from 10 h
    st = window_statistics(jittered, FLAT_2M, 12 * H)
    assert st.months[3].window_probability == 1.0 and st.months[3].share_workable == 1.0


def test_periods_outside_the_limit_curve_are_not_workable():
    series = _series((2021, 4, 1), np.ones(24), tp=3.0)  # the limit starts at 4 s
    st = window_statistics(series, FLAT_2M, 2 * H)
    assert st.months[3].window_probability == 0.0 and st.outside_tp_range == 24
    assert st.months[3].mean_wait_h is None  # no window ever follows: every start censored
    assert st.months[3].censored_h == pytest.approx(23.0)  # start steps 0-22


def test_a_series_shorter_than_the_reference_period_has_no_window():
    with pytest.raises(ValueError, match="T_R"):
        window_statistics(_series((2021, 4, 1), np.ones(10)), FLAT_2M, 12 * H)


def test_window_probability_equals_a_brute_force_count_of_hourly_starts():
    """A brute-force count of the hourly start steps whose next N records are all workable,
    per month of the start."""
    rng = np.random.default_rng(3)
    hs = np.exp(0.6 * rng.standard_normal(24 * 80)) * 1.2  # 80 days from 1 Jan
    series = _series((2022, 1, 1), hs)
    ok = hs <= 2.0
    for n in (1, 5, 24):
        st = window_statistics(series, FLAT_2M, n * H)
        starts = np.arange(len(hs) - n + 1)
        good = np.array([ok[k:k + n].all() for k in starts])
        month = ((series.time_s[starts].astype("datetime64[s]").astype("datetime64[M]")
                  .astype(int)) % 12) + 1
        for m in (1, 2, 3):
            assert st.months[m - 1].window_probability == pytest.approx(
                good[month == m].mean(), rel=1e-12), (n, m)


def test_a_longer_reference_period_never_gives_a_higher_probability():
    """Property: S(T_R) shrinks by at least what the start times lose (module docstring)."""
    rng = np.random.default_rng(11)
    for trial in range(5):
        x = np.zeros(24 * 120)
        for k in range(1, x.size):  # AR(1), correlation time ~ 20 h: storms of a day
            x[k] = 0.95 * x[k - 1] + 0.31 * rng.standard_normal()
        series = _series((2021, 11, 1), 1.4 * np.exp(0.5 * x), drop=tuple(
            rng.choice(x.size, size=40, replace=False)))
        previous = None
        for t_r in (1, 3, 6.5, 12, 24, 36, 72):
            st = window_statistics(series, FLAT_2M, t_r * H)
            probs = [m.window_probability for m in (*st.months, st.whole)]
            if previous is not None:
                for p, q in zip(probs, previous):
                    if p is not None and q is not None:
                        assert p <= q + 1e-12, (trial, t_r)
            previous = probs


# --- forecasts ----------------------------------------------------------------------------------


def test_a_calm_forecast_is_go_and_a_storm_inside_t_r_is_no_go_at_its_first_step():
    hs = np.array([1.0, 1.2, 1.5, 2.5, 3.0, 1.0, 1.0, 1.0])  # 3-hourly
    series = _series((2024, 3, 4), hs, step_s=3 * H)
    go = check_forecast(series, FLAT_2M, 9 * H)  # records at 0, 3, 6 h: all below 2 m
    assert go.go and go.first_failure_s is None and go.binding_criterion == "max_tension"
    no = check_forecast(series, FLAT_2M, 12 * H)  # the 9 h record is 2.5 m
    assert not no.go and no.first_failure_s == series.time_s[3]
    assert no.binding_criterion == "max_tension"


def test_a_gap_or_an_unknown_period_in_the_forecast_window_is_no_go():
    gap = check_forecast(_series((2024, 3, 4), np.ones(16), drop=(2,)), FLAT_2M, 12 * H)
    assert not gap.go and gap.binding_criterion == GAP
    assert gap.first_failure_s == _series((2024, 3, 4), np.ones(16)).time_s[2]
    outside = check_forecast(_series((2024, 3, 4), np.ones(8), tp=20.0), FLAT_2M, 3 * H)
    assert not outside.go and outside.binding_criterion == OUTSIDE_TP_RANGE


def test_a_forecast_shorter_than_t_r_is_refused():
    with pytest.raises(ValueError, match="covers 8 h"):
        check_forecast(_series((2024, 3, 4), np.ones(8)), FLAT_2M, 12 * H)


def test_the_limit_is_linear_in_tp_and_names_the_lower_neighbour():
    curve = LimitCurve((6.0, 8.0, 10.0), (3.0, 1.0, 2.0), ("stroke", "min_tension", "spool"))
    assert curve.hs_at(7.0) == pytest.approx(2.0)
    assert curve.hs_at(9.5) == pytest.approx(1.75)
    assert curve.hs_at(5.9) == -math.inf and curve.hs_at(10.1) == -math.inf
    assert curve.criterion_at(7.0) == "min_tension" and curve.criterion_at(9.0) == "min_tension"
    assert curve.criterion_at(6.0) == "stroke" and curve.criterion_at(11.0) == OUTSIDE_TP_RANGE


# --- metocean files -----------------------------------------------------------------------------

REALTIME = """#YY  MM DD hh mm WDIR WSPD GST  WVHT   DPD   APD MWD   PRES  ATMP  WTMP  DEWP  VIS PTDY  TIDE
#yr  mo dy hr mn degT m/s  m/s     m   sec   sec degT   hPa  degC  degC  degC  nmi  hPa    ft
2024 03 04 03 50 170  6.0  7.0   1.5     9   6.1 165 1017.6  14.1  15.3   9.6   MM   MM    MM
2024 03 04 02 50 170  6.0  7.0    MM    MM    MM  MM 1017.6  14.1  15.3   9.6   MM   MM    MM
2024 03 04 01 50 160  5.0  6.0   1.4     8   6.0 160 1017.2  14.0  15.2   9.5   MM   MM    MM
2024 03 04 00 50 160  5.0  6.0   1.3     8   5.9 160 1017.0  14.0  15.2   9.5   MM   MM    MM
"""
HISTORICAL_1998 = """YY MM DD hh WD   WSPD GST  WVHT  DPD   APD  MWD  BAR    ATMP  WTMP  DEWP  VIS
98 01 01 00 220  8.1  9.8  2.10 10.00  6.50 999 1012.3  12.1  13.0 999.0 99.0
98 01 01 01 220  8.3  9.9 99.00 99.00 99.00 999 1012.1  12.1  13.0 999.0 99.0
98 01 01 02 230  8.0  9.5  2.30 11.00  6.80 999 1011.9  12.0  13.0 999.0 99.0
"""


def test_an_ndbc_realtime_file_is_read_oldest_first_without_its_missing_records(tmp_path):
    path = tmp_path / "46042.txt"
    path.write_text(REALTIME)
    s = read_metocean(path)
    assert s.kind == "ndbc" and s.missing == 1
    assert list(s.hs_m) == [1.3, 1.4, 1.5] and list(s.tp_s) == [8.0, 8.0, 9.0]
    assert s.time_s[0] == datetime(2024, 3, 4, 0, 50, tzinfo=timezone.utc).timestamp()
    assert s.step_s == H  # the most common spacing of the kept records


def test_an_old_ndbc_file_with_two_digit_years_and_99_sentinels(tmp_path):
    path = tmp_path / "old.txt.gz"
    path.write_bytes(gzip.compress(HISTORICAL_1998.encode()))
    s = read_metocean(path)
    assert s.missing == 1 and list(s.hs_m) == [2.1, 2.3]
    assert s.time_s[0] == datetime(1998, 1, 1, tzinfo=timezone.utc).timestamp()


def test_a_csv_in_any_column_order_with_zones_converted_to_utc(tmp_path):
    path = tmp_path / "f.csv"
    path.write_bytes("\ufeff# source: made up\ntp_s, dir_deg, hs_m, time\n7, 180, 1.0, "
                     "2024-03-04T01:00+01:00\n7, 180, nan, 2024-03-04T01:30+01:00\n"
                     "8, 190, 1.2, 2024-03-04T01:00Z\n".encode())
    s = read_metocean(path)
    assert s.kind == "csv" and s.missing == 1 and list(s.hs_m) == [1.0, 1.2]
    assert s.time_s[1] - s.time_s[0] == 3600


@pytest.mark.parametrize("content, line, words", [
    ("time,hs_m,tp_s\n2024-01-01T00:00,1,7\n2024-01-01T00:00,1,7\n".encode(), 3, "once"),
    ("time,hs_m,tp_s\n2024-01-01T01:00,1,7\n2024-01-01T00:00,1,7\n".encode(), 3, "increasing"),
    ("time,hs_m,tp_s\n2024-01-01T00:00,1,7\n2024-01-01T01:00Z,1,7\n".encode(), 3, "zone"),
    ("time,hs_m,tp_s\n2024-01-01T00:00,1,7\n2024-01-01T01:00,inf,7\n".encode(), 3, "finite"),
    ("time,hs_m,tp_s\n2024-01-01T00:00,-1,7\n".encode(), 2, ">= 0"),
    ("time,hs_m,tp_s\n01/02/2024 10:00,1,7\n".encode(), 2, "ISO 8601"),
    ("time,hs_m,tp_s\n2024-01-01T00:00,1\n".encode(), 2, "3 cells"),
    ("time,Hs,Tp\n2024-01-01T00:00,1,7\n".encode(), 1, "hs_m"),
    ("# \u00b0C\ntime,hs_m,tp_s\n".encode("latin-1"), 1, "UTF-8"),
    ("time,hs_m,tp_s\n2024-01-01T00:00,1,7\n".encode("utf-16"), 1, "UTF-16"),
])
def test_a_bad_metocean_file_is_one_error_naming_the_file_and_line(tmp_path, content, line,
                                                                    words):
    path = tmp_path / "bad.csv"
    path.write_bytes(content)
    with pytest.raises(ConfigError, match=words) as err:
        read_metocean(path, "--forecast")
    assert err.value.field == "--forecast" and err.value.value == f"{path}:{line}"


def test_a_file_left_with_one_record_is_refused(tmp_path):
    path = tmp_path / "one.csv"
    path.write_text("time,hs_m,tp_s\n2024-01-01T00:00,1,7\n2024-01-01T01:00,,7\n")
    with pytest.raises(ConfigError, match="at least two records"):
        read_metocean(path)


# --- alpha factors, reference period, DAF -------------------------------------------------------


def test_the_example_alpha_table_gives_the_quoted_dnv_values():
    table = read_alpha_table(EXAMPLES / "alpha_dnv_rules_examples.csv")
    t_r = reference_period(1.64).t_r_h  # T_C = T_POP: T_R = 3.28 h
    assert [table.factor(t_r, hs) for hs in (0.5, 1.5, 2.0, 3.0, 4.0, 6.0)] == \
        [0.68, 0.68, 0.68, 0.76, 0.76, 0.80]  # a shared class bound takes the lower class
    with pytest.raises(ConfigError, match="T_R = 13 h"):
        table.row(13.0)


def test_an_alpha_table_of_points_interpolates_linearly(tmp_path):
    path = tmp_path / "a.csv"
    path.write_text("t_pop_h/hs_m, 1, 2, 4\n12, 0.60, 0.70, 0.80\n24, 0.50, 0.60, 0.70\n")
    table = read_alpha_table(path)
    times = reference_period(6.0, 0.0)
    assert table.factor(table.period_of(times), 3.0) == pytest.approx(0.75)
    assert table.factor(table.period_of(reference_period(20.0)), 0.5) == 0.50  # T_POP row 24


@pytest.mark.parametrize("text, line, words", [
    ("t_r_h/hs_m, 1-2, 2-4\n12, 0.68,\n", 2, "no empty cell"),
    ("t_r_h/hs_m, 1-2, 2-4\n12, 0.68\n", 2, "no empty cell"),
    ("t_r_h/hs_m, 1-2, 2-4\n12, 0.68, 1.2\n", 2, "in \\(0, 1\\]"),
    ("t_r_h/hs_m, 1-2, 2-4\n24, 0.6, 0.7\n12, 0.7, 0.8\n", 3, "increasing"),
    ("t_r_h/hs_m, 1, 2-4\n12, 0.6, 0.7\n", 1, "all numbers or all classes"),
    ("t_r_h/hs_m, 1-2, 3-4\n12, 0.6, 0.7\n", 1, "follow each other"),
    ("hours, 1, 2\n12, 0.6, 0.7\n", 1, "t_r_h/hs_m"),
])
def test_a_bad_alpha_table_is_one_error_naming_the_line(tmp_path, text, line, words):
    path = tmp_path / "alpha.csv"
    path.write_text(text)
    with pytest.raises(ConfigError, match=words) as err:
        read_alpha_table(path)
    assert err.value.value == f"{path}:{line}"


def test_the_reference_period_doubles_an_unknown_contingency_and_72_h_ends_the_restriction():
    assert reference_period(10.0).t_r_h == 20.0
    assert reference_period(10.0, 2.0).t_r_h == 12.0
    assert reference_period(36.0).weather_restricted  # T_R = 72 h: still restricted
    assert not reference_period(36.5).weather_restricted
    with pytest.raises(ConfigError, match="--t-c-h"):
        reference_period(1.0, -1.0)


def test_the_0027nd_offshore_in_air_daf_of_table_5_1():
    """GL Noble Denton 0027/ND Rev 11 Table 5-1, offshore column."""
    assert offshore_in_air_daf(100e3) == pytest.approx(1.25)  # 1 + 0.25 sqrt(100/100)
    assert offshore_in_air_daf(50e3) == pytest.approx(1 + 0.25 * math.sqrt(2))
    assert offshore_in_air_daf(50e3, static_hook_load_kg=60e3) == pytest.approx(
        1 + 0.25 * math.sqrt(100 / 60))
    assert [offshore_in_air_daf(w * 1e3) for w in (100.001, 300, 300.5, 1000, 2500, 2600)] == \
        [1.25, 1.25, 1.20, 1.20, 1.15, 1.10]
    assert offshore_in_air_daf(1e3) == offshore_in_air_daf(3e3)  # note 1: below 3 t, 3 t
    assert dynamic_amplification_factor(1.3e6, 1.0e6) == pytest.approx(1.3)
    assert dynamic_amplification_factor(None, 1.0e6) is None
    assert dynamic_amplification_factor(1.0, 0.0) is None


# --- hcctrl window end to end -------------------------------------------------------------------


def _calm_csv(path: Path, hours: int = 72, hs: float = 0.5, tp: float = 7.0) -> Path:
    rows = [f"2024-03-{4 + k // 24:02d}T{k % 24:02d}:00Z,{hs},{tp}" for k in range(hours)]
    path.write_text("time,hs_m,tp_s\n" + "\n".join(rows) + "\n")
    return path


def test_window_hindcast_json_has_the_fixed_keys(baseline_sweep, tmp_path, capsys):
    hindcast = _calm_csv(tmp_path / "h.csv")
    out = tmp_path / "w"
    assert main(["window", "--sweep", str(baseline_sweep), "--hindcast", str(hindcast),
                 "--t-pop-h", "2", "--json", "--out", str(out)]) == 0
    result = json.loads(capsys.readouterr().out)
    for key in ("reference_period_h", "t_pop_h", "t_c_h", "alpha", "limit", "months"):
        assert key in result
    assert (result["t_pop_h"], result["t_c_h"], result["reference_period_h"]) == (2.0, 2.0, 4.0)
    assert [m["month"] for m in result["months"]] == list(range(1, 13))
    assert set(result["months"][2]) >= {"month", "window_probability", "mean_wait_h",
                                        "p90_wait_h", "share_workable"}
    assert all(a["alpha"] == 1.0 for a in result["alpha"])
    assert any("alpha = 1" in n for n in result["notes"])
    assert {"tp_s", "hs_m"} <= set(result["limit"][0])
    assert sorted(p.name for p in out.iterdir()) == ["window.json", "window.png"]


def test_window_forecast_decides_and_names_the_failure(baseline_sweep, tmp_path, capsys):
    forecast = tmp_path / "f.csv"
    forecast.write_text("time,hs_m,tp_s\n2024-03-04T00:00Z,0.5,7\n2024-03-04T03:00Z,0.5,7\n"
                        "2024-03-04T06:00Z,9.0,7\n2024-03-04T09:00Z,0.5,7\n")
    assert main(["window", "--sweep", str(baseline_sweep), "--forecast", str(forecast),
                 "--t-pop-h", "2", "--json"]) == 0
    go = json.loads(capsys.readouterr().out)
    assert go["decision"] == "GO" and go["first_failure_time"] is None
    assert main(["window", "--sweep", str(baseline_sweep), "--forecast", str(forecast),
                 "--t-pop-h", "4", "--json"]) == 0  # T_R = 8 h reaches the 9 m record
    no = json.loads(capsys.readouterr().out)
    assert no["decision"] == "NO-GO" and no["first_failure_time"] == "2024-03-04T06:00:00Z"
    assert no["binding_criterion"]


@pytest.mark.parametrize("extra, field", [
    (["--hindcast", "{short}"], "--hindcast"),  # 3 h of data, T_R = 3.28 h
    (["--hindcast", "{latin}"], "--hindcast"),
    (["--hindcast", "{calm}", "--alpha", "{bad_alpha}"], "--alpha"),
    (["--hindcast", "{calm}", "--t-pop-h", "-1"], "--t-pop-h"),
    (["--hindcast", "{calm}", "--out", "{users}"], "--out"),
    (["--hindcast", "{calm}", "--config", "{calm}"], "--config"),
])
def test_bad_window_input_exits_2_with_one_line(baseline_sweep, tmp_path, capsys, extra, field):
    files = {"short": _calm_csv(tmp_path / "short.csv", hours=3),
             "calm": _calm_csv(tmp_path / "calm.csv"),
             "latin": tmp_path / "latin.csv", "bad_alpha": tmp_path / "alpha.csv",
             "users": tmp_path / "mine"}
    files["latin"].write_bytes("time,hs_m,tp_s\n2024-01-01T00:00,1,7 # \u00e9t\u00e9\n"
                               .encode("latin-1"))
    files["bad_alpha"].write_text("t_r_h/hs_m, 1-2, 2-4\n12, 0.68,\n")
    files["users"].mkdir()
    (files["users"] / "notes.txt").write_text("mine")
    argv = [a.format(**files) for a in extra]
    assert main(["window", "--sweep", str(baseline_sweep), *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and field in err and "Traceback" not in err
    assert sorted(p.name for p in files["users"].iterdir()) == ["notes.txt"]


def test_window_reads_the_sweep_without_the_plant_or_the_design_stack(baseline_sweep,
                                                                      baseline_hindcast):
    """Issue 15 (each command imports what it needs): `hcctrl window` judges a stored sweep's
    limit against a hindcast; it runs no plant and designs nothing, so neither numba, the
    plant (sim), the linear design (analysis) nor python-control is imported."""
    import subprocess
    import sys

    heavy = ("numba", "control", "sim", "analysis")
    probe = ("import sys\nfrom hcctrl.app.cli import main\n"
             f"code = main(['window', '--sweep', {str(baseline_sweep)!r}, '--hindcast', "
             f"{str(baseline_hindcast)!r}, '--json'])\n"
             f"print(code, sorted(m for m in {heavy!r} if m in sys.modules), file=sys.stderr)")
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                          timeout=120)
    assert done.stderr.strip().splitlines()[-1] == "0 []", done.stderr


def test_window_out_that_cannot_be_made_exits_2_before_computing(baseline_sweep,
                                                                 baseline_hindcast, tmp_path,
                                                                 capsys):
    """An --out under a file (it cannot be created) is a one-line error naming --out, checked
    before the windows are computed (it was a traceback after them)."""
    blocker = tmp_path / "file"
    blocker.write_text("mine")
    assert main(["window", "--sweep", str(baseline_sweep), "--hindcast",
                 str(baseline_hindcast), "--out", str(blocker / "sub")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "--out" in err and "Traceback" not in err
    assert blocker.read_text() == "mine"
