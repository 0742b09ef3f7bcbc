"""The parallel report equals the serial one: the same summary.json (to the last digit: the
same code on the same machine, only the process and the order differ) and the same figures,
byte for byte. Only the wall times differ."""

from __future__ import annotations

import json

import pytest

from hcctrl import load_config
from hcctrl.app.cli import main
from hcctrl.app.report.assemble import report_tasks
from hcctrl.app.report.execution import execute
from hcctrl.app.report.figures import FigureFolder
from hcctrl.app.report.progress import Progress
from hcctrl.jsonout import json_value

# tasks of every kind that reach summary.json: the linear design, a verification run with its
# figures, a sensing cell that takes that run, a thesis run on a schedule of its own, the robust
# design and one of its worst-case runs (and the plant's compilation, which the runs wait for)
SUBSET = ("plant", "design", "run:regular", "sensing:0", "exact_schedule",
          "run:thesis_exact_tension_10m", "robust", "robust_run:nominal")


def _without_wall_times(value):
    if isinstance(value, dict):
        return {k: _without_wall_times(v) for k, v in value.items() if k != "wall_time_s"}
    if isinstance(value, list):
        return [_without_wall_times(v) for v in value]
    return value


def _summary(folder) -> dict:
    return _without_wall_times(json.loads((folder / "summary.json").read_text()))


def test_tasks_run_here_give_what_the_workers_gave(baseline_report, tmp_path):
    """Some of the baseline report's tasks, run in this process one after the other, against
    the session's report (its tasks run on worker processes, in another order)."""
    tasks = {t.key: t for t in report_tasks(load_config(), FigureFolder(tmp_path / "figures"))}
    out = execute([tasks[k] for k in SUBSET], Progress(len(SUBSET), quiet=True))
    summary = _summary(baseline_report)
    assert json_value(out["design"].to_json_dict()) == summary["design"]
    for key in ("regular", "thesis_exact_tension_10m"):
        record = out[f"run:{key}"]
        assert _without_wall_times(json_value(record.run.payload())) == \
            summary["simulations"][key]["results"], key
        assert record.spec.set_args() == summary["simulations"][key]["set"]
    for figure in out["run:regular"].figures:
        assert figure.path.read_bytes() == \
            (baseline_report / "figures" / figure.path.name).read_bytes(), figure.path.name
    case = summary["sensing_and_valve"]["cases"][0]
    assert list(out["sensing:0"]) == [case["predicted_attenuation_regular"],
                                      case["verified_attenuation_regular"]]
    robust = dict(summary["robustness"])
    runs = robust.pop("worst_case_runs")
    assert json_value(out["robust"].to_json_dict()) == robust
    nominal = out["robust_run:nominal"]
    assert runs["nominal"] == json_value({"attenuation": nominal.attenuation,
                                          "stable": nominal.stable,
                                          "spool_max_fraction": nominal.spool_max_fraction,
                                          "end_stop_hit": nominal.end_stop_hit})


@pytest.mark.slow
def test_the_parallel_baseline_report_equals_the_serial_one(tmp_path, baseline_report,
                                                            baseline_sweep, baseline_hindcast):
    """The whole baseline report, built in this process one task after the other, against the
    session's (worker processes): summary.json and every figure."""
    serial = tmp_path / "serial"
    assert main(["report", "--sweep", str(baseline_sweep), "--hindcast", str(baseline_hindcast),
                 "--out", str(serial), "--workers", "1", "--quiet"]) == 0
    assert _summary(serial) == _summary(baseline_report)
    names = sorted(p.name for p in (serial / "figures").iterdir())
    assert names == sorted(p.name for p in (baseline_report / "figures").iterdir())
    for name in names:
        assert (serial / "figures" / name).read_bytes() == \
            (baseline_report / "figures" / name).read_bytes(), name
