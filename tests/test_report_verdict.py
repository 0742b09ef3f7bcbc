"""The verdict that heads the report: it fails on a failed check and names it, and the limits
that bind are listed."""

from __future__ import annotations

import json

import pytest

from analysis.design import design
from hcctrl import load_config
from hcctrl.app.cli import main
from hcctrl.app.report.formatting import dimensioning_quantity
from hcctrl.app.report.plan import RunRecord, RunSpec, judged_runs, run_spec, verification_specs
from hcctrl.app.report.verdicts import (
    LIMIT_EVENTS,
    Check,
    DesignVerdict,
    design_verdict,
    run_check,
)
from hcctrl.app.runs import verification_run as verification_run_of
from sim import judge
from sim.events import EVENT_KINDS


def test_verdict_passes_only_when_every_check_passes():
    ok, bad = Check("a", "", True), Check("stroke", "", False)
    assert DesignVerdict((ok, ok), (), ()).passed
    failed = DesignVerdict((ok, bad), (), ())
    assert not failed.passed
    assert failed.headline == "FAIL: 1 of 2 checks fail: stroke."
    assert failed.to_json_dict()["passed"] is False


def test_pressure_check_is_shown_in_bar_with_a_label():
    q = dimensioning_quantity("static_load_pressure_Pa")
    assert q.unit == "bar" and "pressure" in q.label
    assert q.value(2.3333e7) == "233.3 bar"


@pytest.fixture(scope="module")
def short_stroke():
    """A 0.3 m stroke against the 1.5 m regular heave (piston travel ±0.75 m, (6.1)) and the
    irregular sea's expected largest tip heave (~0.39 m over 90 s): the dimensioning and the
    regular run must fail."""
    config = load_config(overrides=["active.stroke_m=0.3", "sim.duration_s=90"])
    d = design(config)
    records = {s.key: run_spec(s, config)  # the verdict judges only these two
               for s in verification_specs(config, (0.0, 0.0)) if s.key in judged_runs(config)}
    return d, records


def test_a_stroke_too_short_fails_the_verdict_and_binds(short_stroke):
    d, records = short_stroke
    verdict = design_verdict(d, records, [], None)
    failed = [c.name for c in verdict.checks if not c.passed]
    assert not verdict.passed and verdict.headline.startswith("FAIL")
    assert any("cylinder stroke" in name for name in failed)
    assert "nonlinear run: Regular waves, P control" in failed
    assert records["regular"].run.metrics.end_stop_hit
    assert any(b.startswith("stroke") and "end stop" in b for b in verdict.binding_limits)


def test_verdict_judges_the_runs_with_the_configured_controller():
    assert judged_runs(load_config()) == ("regular", "irregular_p")  # baseline: P only
    tension = load_config(overrides=["controller.tension_integral_gain=3e-4"])
    assert judged_runs(tension) == ("regular", "irregular_tension")


def test_limit_events_are_event_kinds_of_the_plant():
    assert set(LIMIT_EVENTS) == set(judge.LIMIT_EVENTS) <= set(EVENT_KINDS)


# --- one judge (issue 16): a cell the sweep calls operable passes the report's check -------------

SHORT = ("sim.duration_s=12", "sim.transient_s=6", "sim.ramp_s=3")


def test_a_sweep_cell_passes_the_report_check_exactly_when_the_sweep_calls_it_operable(
        tmp_path, capsys):
    """Each cell's ``set`` list, run as a run of the report's plan (``run_spec``) and judged by
    the verdict's run check, passes exactly when the sweep called the cell operable, and the
    limiting criterion is the same. A 5 % stroke allowance (``criteria.stroke_margin = 0.95``)
    lets the calm cell pass and the rough one fail, so both directions are shown."""
    base = (*SHORT, "criteria.stroke_margin=0.95")
    assert main(["sweep", "--hs", "1,8", "--tp", "8", "--length", "500", "--gains", "configured",
                 *[a for s in base for a in ("--set", s)], "--workers", "1", "--json",
                 "--out", str(tmp_path / "s")]) == 0
    cells = json.loads(capsys.readouterr().out)["cells"]
    assert [(c["operable"], c["limiting"]) for c in cells] == [(True, "max_tension"),
                                                              (False, "stroke")]
    config = load_config(overrides=base)
    for cell in cells:
        overrides = {k: json.loads(v) for k, v in (s.split("=", 1) for s in cell["set"])}
        record = run_spec(RunSpec("cell", "sweep cell", overrides), config)
        check = run_check(record)
        assert check.passed is cell["operable"]
        assert record.run.metrics.limiting == cell["limiting"]
        assert ("(stroke)" in check.detail) is not cell["operable"]  # the failed criterion named


def test_every_judge_says_a_run_that_stopped_on_a_non_finite_state_is_not_ok():
    """Issue 16: the run's metrics, the lowering's windows, the sweep's criteria and the
    report's check all take a run stopped early (``"non_finite"``, ``completed = False``) as not
    OK, also when the statistics of its finite part look fine."""
    import dataclasses

    import numpy as np

    from hcctrl.app.runs import VerificationRun
    from sim.events import Event
    from sim.judge import judge_window
    from sim.metrics import compute_metrics
    from sim.spectra import analysis_window
    from sim.windows import length_windows

    config = load_config(overrides=SHORT)
    run = verification_run_of(config)
    good = run.result
    stop = float(good.time_s[-1]) - 1.0
    keep = good.time_s <= stop
    stopped = dataclasses.replace(
        good, time_s=good.time_s[keep], series={k: v[keep] for k, v in good.series.items()},
        completed=False, energy_balance_error=float("nan"),
        events=good.events + (Event(stop + 0.001, "non_finite", "state became NaN/inf"),))
    assert compute_metrics(good).operable  # the same samples, run to the end: OK
    metrics = compute_metrics(stopped)
    assert not metrics.stable and not metrics.operable and metrics.limiting == "stable"
    assert any("stopped early" in r for r in metrics.instability_reasons)
    window = judge_window(stopped, analysis_window(stopped))
    assert not window.stable
    # a lowering cut into windows: the stop (after the last sample) is the last window's
    lowering = dataclasses.replace(stopped, series={
        **stopped.series, "cable_length_m": np.linspace(500.0, 505.0, stopped.time_s.size)})
    windows = length_windows(lowering, 2.0)
    assert windows[0].stable and not windows[-1].stable
    record = RunRecord(RunSpec("stopped", "stopped run", {}), config,
                       VerificationRun(run.gains, stopped, metrics), ())
    assert not run_check(record).passed
