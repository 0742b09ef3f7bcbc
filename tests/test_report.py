"""`hcctrl report` on the embedded baseline: all four outputs, and every number in
summary.json equal to what `hcctrl sea/design/simulate --json` print for the same config."""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import pytest

from hcctrl.app.cli import main
from hcctrl.app.report.output import MARKER

VOLATILE = {"wall_time_s", "files"}  # timing and written paths differ between processes
README = Path(__file__).resolve().parents[1] / "README.md"
SUMMARY_KEYS = ("hcctrl_version", "config_source", "config", "sea", "design",
                "tension_gain_schedule", "linearization", "simulations",
                "prediction_vs_verification", "thesis_checks", "lowering", "tension_drift",
                "robustness", "sensing_and_valve", "sweep", "weather_window", "verdict",
                "figures", "wall_time_s")


def _normalise(value):
    """JSON as the report writes it: NaN/inf -> None, tuples -> lists."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: _normalise(v) for k, v in value.items() if k not in VOLATILE}
    if isinstance(value, (list, tuple)):
        return [_normalise(v) for v in value]
    return value


def _cli_json(capsys, argv):
    assert main(argv) == 0
    return _normalise(json.loads(capsys.readouterr().out))


@pytest.fixture()
def report(baseline_report):
    """The session's baseline report (tests/conftest.py), built with ``--sweep``."""
    return baseline_report


def test_the_report_carries_the_operability_map_of_the_sweep(report, baseline_sweep):
    summary = json.loads((report / "summary.json").read_text())
    swept = json.loads((baseline_sweep / "sweep.json").read_text())
    assert summary["sweep"]["allowable_hs"] == swept["allowable_hs"]
    assert summary["sweep"]["cells_finished"] == 4
    assert (report / "figures" / "operability_map.png").stat().st_size > 0
    html = (report / "report.html").read_text()
    assert "Operability" in html and "Allowable H_s" in html


def test_the_report_carries_the_limiting_hs_the_daf_and_the_weather_window(report,
                                                                             baseline_sweep):
    summary = json.loads((report / "summary.json").read_text())
    swept = json.loads((baseline_sweep / "sweep.json").read_text())
    assert summary["sweep"]["limiting_hs"] == swept["limiting_hs"]
    daf = summary["sweep"]["dynamic_amplification"]
    assert daf["reference_daf"] == pytest.approx(1.25)  # 0027/ND Table 5-1, 100 t offshore
    cases = {c["case"]: c["daf"] for c in daf["configured_sea"]}
    assert len(cases) == 3 and all(d is not None and d >= 1.0 for d in cases.values())
    passive = next(d for c, d in cases.items() if c.startswith("passive"))
    compensated = next(d for c, d in cases.items() if "tension" in c)
    assert passive > compensated  # the compensator takes out dynamic load
    weather = summary["weather_window"]
    assert [m["month"] for m in weather["months"]] == list(range(1, 13))
    march = weather["months"][2]
    assert 0.0 < march["window_probability"] < 1.0  # a 2-day storm in a calm month
    for name in ("limiting_hs", "dynamic_amplification", "weather_window"):
        assert (report / "figures" / f"{name}.png").stat().st_size > 0
    html = (report / "report.html").read_text()
    assert "Weather window" in html and "Limiting H_s" in html and "0027/ND" in html


def test_report_needs_a_worker_at_least(tmp_path, capsys):
    assert main(["report", "--workers", "0", "--out", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err
    assert "--workers" in err and ">= 1" in err and not (tmp_path / "r").exists()


def test_report_hindcast_needs_a_sweep(tmp_path, capsys):
    assert main(["report", "--hindcast", str(tmp_path / "h.csv"), "--out",
                 str(tmp_path / "r")]) == 2
    assert "--sweep" in capsys.readouterr().err and not (tmp_path / "r").exists()


def test_summary_keys_are_the_documented_ones(report):
    """summary.json's keys, in order, and the nested ones the README names, stay stable."""
    summary = json.loads((report / "summary.json").read_text())
    assert tuple(summary) == SUMMARY_KEYS
    text = README.read_text(encoding="utf-8")
    documented = text[text.index("**`summary.json`** (report):"):]
    documented = documented[:documented.index("\n\n")]
    nested = [*summary["simulations"]["regular"], *summary["lowering"],
              *(k for k in summary["sensing_and_valve"] if k != "cases"),
              *summary["sensing_and_valve"]["cases"][0], *summary["verdict"],
              *summary["verdict"]["checks"][0], *summary["sweep"],
              *summary["sweep"]["dynamic_amplification"]]
    missing = [k for k in (*SUMMARY_KEYS, *nested) if f"`{k}`" not in documented]
    assert not missing, f"summary.json keys missing from the README: {missing}"


def test_report_of_a_folder_without_a_sweep_fails_before_computing(tmp_path, capsys):
    assert main(["report", "--sweep", str(tmp_path), "--out", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err
    assert "--sweep" in err and "Traceback" not in err and not (tmp_path / "r").exists()


def test_all_four_outputs_exist(report):
    assert (report / "report.html").stat().st_size > 0
    assert (report / "report.pdf").read_bytes().startswith(b"%PDF")
    assert json.loads((report / "summary.json").read_text())["config_source"]
    assert len(list((report / "figures").glob("*.png"))) >= 10


def test_html_references_every_figure_and_needs_no_network(report):
    html = (report / "report.html").read_text()
    referenced = set(re.findall(r'data-file="figures/([^"]+)"', html))
    on_disk = {p.name for p in (report / "figures").glob("*.png")}
    assert referenced == on_disk
    assert html.count('src="data:image/png;base64,') == len(on_disk)
    assert not re.search(r'(src|href)="https?://', html)


def test_summary_design_equals_design_json(report, capsys):
    summary = json.loads((report / "summary.json").read_text())
    assert summary["design"] == _cli_json(capsys, ["design", "--json"])


def test_summary_sea_equals_sea_json(report, capsys):
    summary = json.loads((report / "summary.json").read_text())
    assert summary["sea"] == _cli_json(capsys, ["sea", "--json"])


def test_summary_runs_equal_simulate_json_with_their_overrides(report, capsys):
    summary = json.loads((report / "summary.json").read_text())
    runs = summary["simulations"]
    assert {"regular", "irregular_p", "irregular_tension", "fault"} <= set(runs)
    for key, run in runs.items():
        argv = ["simulate", "--json"]
        for item in run["set"]:
            argv += ["--set", item]
        assert _normalise(run["results"]) == _cli_json(capsys, argv), key


def test_baseline_report_carries_the_thesis_statements(report):
    summary = json.loads((report / "summary.json").read_text())
    statements = summary["thesis_checks"]
    assert len(statements) >= 10
    assert all(s["verdict"] in ("agrees", "differs") for s in statements)
    by_name = {s["statement"]: s for s in statements}
    assert by_name["ω_h ≈ 170 rad/s (6.35)"]["verdict"] == "agrees"
    assert summary["prediction_vs_verification"]
    html = (report / "report.html").read_text()
    assert "Prediction vs verification" in html and "Thesis statements" in html


def test_report_lowers_the_baseline_with_scheduled_and_fixed_gains(report):
    """The lowering section (hcctrl.app.report.lowering): the baseline lowered 50 -> 3000 m,
    stable on the scheduled tension gains and, under the drift criterion of the default design
    (K_I nearly the same at every length, below the short cables' limit), on the fixed 3000 m
    gains too (the thesis-assumption case, where the fixed gains fail, is in test_lowering);
    the payloads are `hcctrl lower --json`."""
    low = json.loads((report / "summary.json").read_text())["lowering"]
    assert set(low) == {"scheduled", "fixed"}
    for payload in low.values():
        assert payload["start_length_m"] == 50.0 and payload["reached_length_m"] == 3000.0
        assert {"windows", "resonance_crossings", "events", "energy_balance_error"} <= set(payload)
    assert low["scheduled"]["stable"] is True and low["fixed"]["stable"] is True
    html = (report / "report.html").read_text()
    assert "Lowering through the resonance lengths" in html


def test_unwritable_output_fails_before_computing(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    assert main(["report", "--out", str(blocker / "sub")]) == 2
    err = capsys.readouterr().err
    assert "--out" in err and "Traceback" not in err


def test_failed_report_keeps_the_previous_one(tmp_path, monkeypatch, capsys):
    out = tmp_path / "rep"
    out.mkdir()
    (out / MARKER).write_text("")
    (out / "report.html").write_text("previous")

    def boom(*args, **kwargs):
        raise RuntimeError("simulated failure")

    monkeypatch.setattr("hcctrl.app.report.assemble.build_report", boom)
    with pytest.raises(RuntimeError):
        main(["report", "--out", str(out), "--quiet"])
    assert (out / "report.html").read_text() == "previous"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["rep"]


def test_report_leads_with_the_verdict_and_ends_with_the_configuration(report):
    html = (report / "report.html").read_text()
    summary, verdict = html.index('id="summary"'), html.index('class="verdict')
    first_section, config = html.index('id="s1"'), html.index("Resolved configuration (")
    assert summary < verdict < first_section < config
    assert html.index('id="appendix-a"') < config
    assert (report / ".hcctrl-report").is_file()


def test_summary_verdict_is_the_conjunction_of_its_checks(report):
    verdict = json.loads((report / "summary.json").read_text())["verdict"]
    assert verdict["passed"] == all(c["passed"] for c in verdict["checks"])
    assert verdict["headline"].startswith("PASS" if verdict["passed"] else "FAIL")
    names = " ".join(c["name"] for c in verdict["checks"])
    assert "gain margin" in names and names.count("nonlinear run:") == 2  # regular and irregular sea
    assert verdict["findings"]


def test_dimensioning_checks_are_shown_with_labels_and_reader_units(report):
    html = (report / "report.html").read_text()
    assert "static_load_pressure_Pa" not in html and "piston_speed_m_s" not in html
    assert "static load pressure of the active cylinder" in html
    assert "233.3 bar available" in html  # ⅔ of the 350 bar supply (6.20)


def test_summary_robustness_equals_design_robust_json(report, capsys):
    """The robustness section (issue 10) carries `hcctrl design --robust --json`'s `robust`
    object and the nonlinear runs at its worst point."""
    robustness = json.loads((report / "summary.json").read_text())["robustness"]
    runs = robustness.pop("worst_case_runs")
    assert robustness == _cli_json(capsys, ["design", "--robust", "--json"])["robust"]
    assert set(runs) == {"nominal", "robust"} and runs["robust"]["stable"]
    assert "Robustness over the parameter uncertainty" in (report / "report.html").read_text()


def test_report_shows_the_drift_of_a_5_percent_mass_error(report):
    """Issue 10, shown on the plant: with a 5 % load-mass error the plain integral reaches an end
    stop, the drift remedy keeps the mean piston within +-10 % of the stroke."""
    drift = json.loads((report / "summary.json").read_text())["tension_drift"]
    today, remedy = drift["plain integral (today)"], drift["with the drift remedy"]
    assert today["end_stop_hit"] and not remedy["end_stop_hit"]
    assert abs(remedy["piston_mean_m"]) < 0.3 < abs(today["piston_mean_m"])
