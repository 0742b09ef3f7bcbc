"""The parallel report equals the serial one: the same summary.json (to the last digit: the
same code on the same machine, only the process and the order differ) and the same figures,
byte for byte. Only the wall times differ."""

from __future__ import annotations

import json

import pytest

from hcctrl.app.cli import main

# a short report of a non-baseline config: every task kind but the thesis runs (baseline
# only, covered by the slow test), the sensing cells that take a verification run included
SHORT = ["--set", "sim.duration_s=40", "--set", "sim.transient_s=15", "--set", "sim.ramp_s=8",
         "--set", "lowering.end_length_m=120", "--set", "lowering.speed_m_s=2"]


def _without_wall_times(value):
    if isinstance(value, dict):
        return {k: _without_wall_times(v) for k, v in value.items() if k != "wall_time_s"}
    if isinstance(value, list):
        return [_without_wall_times(v) for v in value]
    return value


def _report(folder, workers: int, extra: list[str]) -> dict:
    assert main(["report", "--out", str(folder), "--workers", str(workers), "--quiet",
                 *extra]) == 0
    return _without_wall_times(json.loads((folder / "summary.json").read_text()))


def _assert_same_report(a, b) -> None:
    assert _without_wall_times(json.loads((a / "summary.json").read_text())) == \
        _without_wall_times(json.loads((b / "summary.json").read_text()))
    figures_a = sorted(p.name for p in (a / "figures").iterdir())
    assert figures_a == sorted(p.name for p in (b / "figures").iterdir())
    for name in figures_a:
        assert (a / "figures" / name).read_bytes() == (b / "figures" / name).read_bytes(), name


def test_the_parallel_report_equals_the_serial_one(tmp_path):
    _report(tmp_path / "serial", 1, SHORT)
    _report(tmp_path / "parallel", 2, SHORT)
    _assert_same_report(tmp_path / "serial", tmp_path / "parallel")


@pytest.mark.slow
def test_the_parallel_baseline_report_equals_the_serial_one(tmp_path, baseline_report,
                                                            baseline_sweep):
    """The whole baseline report (thesis runs, 5910 s lowerings, the sweep section)."""
    _report(tmp_path / "serial", 1, ["--sweep", str(baseline_sweep)])
    _assert_same_report(tmp_path / "serial", baseline_report)
