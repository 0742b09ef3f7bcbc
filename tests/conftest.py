"""Shared fixtures: the embedded thesis baseline and what is derived from it once per session."""

from __future__ import annotations

import signal

import pytest

from hcctrl.config import Config, load_config
from hcctrl.controller import THESIS_STATIC_FORCE


@pytest.fixture(scope="session")
def baseline() -> Config:
    """The embedded thesis baseline config (hcctrl/baseline.toml), validated."""
    return load_config()


# The thesis's tension feedback: an exact static force F_c0 (no drift criterion) and in effect
# no drift remedy (T_f = T_a = 1e5 s, a plain integral over any run) -- issue 10
EXACT_STATIC_FORCE = tuple(f"{key}={value}" for key, value in THESIS_STATIC_FORCE.items())


# --- the design report of the embedded baseline, built once per session -------------------
# (~40 s on 2 idle cores, on worker processes of its own). Under pytest-xdist a session
# fixture is built once per xdist worker: every test that needs the report is sent to one
# worker (xdist_group "baseline_report", with --dist loadgroup), or the report is built twice.
REPORT_GROUP = "baseline_report"


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """Put every test that uses :func:`baseline_report` (directly or through a fixture of its
    own) in the report's xdist group; the group is the largest work unit, so it starts first
    and the other worker runs the rest meanwhile."""
    for item in items:
        if "baseline_report" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.xdist_group(REPORT_GROUP))


@pytest.fixture()
def sigint_as_at_a_terminal():
    """Child processes started in the test get Ctrl-C (SIGINT) at its default, as a command
    typed at a terminal does: an exec resets a handler but keeps an ignore, and a test run
    started with SIGINT ignored (``nohup``, or ``&`` in a shell without job control) would
    hand that ignore to the command under test, which then (rightly) keeps ignoring it."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, previous)


@pytest.fixture(scope="session")
def baseline_sweep(tmp_path_factory):
    """A tiny finished sweep (2 H_s x 2 T_p, 12 s runs) for ``report --sweep``."""
    from hcctrl.app.cli import main

    out = tmp_path_factory.mktemp("sweep") / "sweep"
    assert main(["sweep", "--hs", "1,3", "--tp", "6,8", "--workers", "1", "--gains", "configured",
                 "--set",
                 "sim.duration_s=12", "--set", "sim.transient_s=6", "--set", "sim.ramp_s=3",
                 "--out", str(out)]) == 0
    return out


@pytest.fixture(scope="session")
def baseline_hindcast(tmp_path_factory):
    """A small hand-made hindcast CSV: 60 days hourly from 1 March, H_s 0.5 m with a 2-day
    6 m storm from 10 March (T_p 7 s)."""
    path = tmp_path_factory.mktemp("hindcast") / "hindcast.csv"
    rows = ["time,hs_m,tp_s"]
    for k in range(60 * 24):
        day, hour = divmod(k, 24)
        month, dom = (3, day + 1) if day < 31 else (4, day - 30)
        rows.append(f"2023-{month:02d}-{dom:02d}T{hour:02d}:00,{6.0 if 9 <= day < 11 else 0.5},7")
    path.write_text("\n".join(rows) + "\n")
    return path


@pytest.fixture(scope="session")
def baseline_report(tmp_path_factory, baseline_sweep, baseline_hindcast):
    """Folder of `hcctrl report --sweep --hindcast` run on the embedded baseline (report.html,
    report.pdf, summary.json, figures/), with the operability map of :func:`baseline_sweep`
    and the weather windows of :func:`baseline_hindcast`."""
    from hcctrl.app.cli import main

    out = tmp_path_factory.mktemp("baseline-report") / "hcctrl-report"
    assert main(["report", "--sweep", str(baseline_sweep), "--hindcast", str(baseline_hindcast),
                 "--out", str(out), "--quiet"]) == 0
    return out
