"""``hcctrl sweep``: grid parsing, the operability criteria, cells equal to single runs, resume,
failures, parallel and Dask execution equal to serial, and the weather window."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from hcctrl.app.cli import main
from hcctrl.app.commands import sweep as sweep_command
from hcctrl.app.sweep import executor
from hcctrl.app.sweep.cell import METRIC_KEYS
from hcctrl.app.sweep.grid import SweepGrid, parse_list
from hcctrl.app.sweep.results import GridPoint, allowable_hs
from hcctrl.app.sweep.scatter import ScatterTable, operable_share, peak_period
from hcctrl.errors import ConfigError
from sim.judge import operability

# 12 s runs: shorter than a measured engagement phase, so the recommended tension feedback
# engages at t = 0 on the believed load mass
SHORT = ["--set", "sim.duration_s=12", "--set", "sim.transient_s=6", "--set", "sim.ramp_s=3",
         "--set", "controller.static_force_estimate=load-mass"]
GRID = ["--hs", "1,3", "--tp", "6:8:2", "--length", "500", "--gains", "configured", *SHORT]


def _sweep(out: Path, *extra: str) -> int:
    return main(["sweep", *GRID, "--out", str(out), *extra])


@pytest.fixture
def drawn_figures():
    """Requested by a test that checks the sweep's PNG files: they are drawn for it."""


@pytest.fixture(autouse=True)
def _figures_not_drawn(request, monkeypatch):
    """The sweep's three figures take 1.8 s of a 2 s sweep (matplotlib's layout); this
    module's claims are the cells, the store and the resume, so its in-process sweeps write
    placeholder bytes under the figures' names, except for a test that asks for
    :func:`drawn_figures`. The figures themselves are tested in test_plotting, and drawn for
    real by the sweep the report tests read (conftest's baseline_sweep) and by this module's
    serial sweep (a module fixture, set up before this)."""
    if "drawn_figures" in request.fixturenames:
        return
    monkeypatch.setattr(sweep_command, "sweep_figures",
                        lambda result, config: dict.fromkeys(sweep_command.FIGURES, b"not drawn"))


@pytest.fixture(scope="module")
def serial_sweep(tmp_path_factory) -> Path:
    """The folder of the :data:`GRID` sweep run serially (``--workers 1``), computed once for
    the tests that compare with it or read it (they must not change it)."""
    out = tmp_path_factory.mktemp("serial-sweep") / "sweep"
    assert _sweep(out, "--workers", "1") == 0
    return out


# --- grid arguments -----------------------------------------------------------------------


def test_list_ranges_include_the_stop_and_lists_keep_their_values():
    assert parse_list("--hs", "0.5:2:0.5", "m") == (0.5, 1.0, 1.5, 2.0)
    assert parse_list("--hs", "0.1:0.3:0.1", "m") == (0.1, 0.2, 0.3)  # float steps reach 0.3
    assert parse_list("--tp", "4:5:0.3", "s") == (4.0, 4.3, 4.6, 4.9)  # stop not on a step
    assert parse_list("--length", "100,500,1500", "m") == (100.0, 500.0, 1500.0)


@pytest.mark.parametrize("argv, argument", [
    (["--hs", "5:1", "--tp", "6"], "--hs"),
    (["--hs", "1", "--tp", "0:3:1"], "--tp"),
    (["--hs", "1,x", "--tp", "6"], "--hs"),
    (["--hs", "2,1", "--tp", "6"], "--hs"),
    (["--hs", "40", "--tp", "6"], "--hs"),  # above the schema's sea.hs_m <= 30
    (["--hs", "1", "--tp", "6", "--length", "0:10:5"], "--length"),
    (["--hs", "1", "--tp", "6", "--seeds", "0"], "--seeds"),
    (["--hs", "1", "--tp", "6", "--scatter", "/nonexistent/scatter.csv"], "--scatter"),
])
def test_bad_grid_arguments_exit_2_with_one_line_naming_the_argument(argv, argument, tmp_path,
                                                                     capsys):
    out = tmp_path / "s"
    assert main(["sweep", *argv, "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and argument in err and "Traceback" not in err
    assert not out.exists()  # refused before anything was written


def test_a_scatter_file_in_another_format_exits_2(tmp_path, capsys):
    bad = tmp_path / "scatter.csv"
    bad.write_text("hs_m,tp_s\n1,2,3\n")
    assert main(["sweep", "--hs", "1", "--tp", "6", "--scatter", str(bad),
                 "--out", str(tmp_path / "s")]) == 2
    assert "--scatter" in capsys.readouterr().err


def test_a_folder_with_foreign_files_is_never_written_to(tmp_path, capsys):
    (tmp_path / "notes.txt").write_text("mine")
    assert main(["sweep", "--hs", "1", "--tp", "6", "--out", str(tmp_path)]) == 2
    assert "notes.txt" in capsys.readouterr().err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["notes.txt"]


# --- criteria on hand-made metric values ------------------------------------------------------


def _inputs(**kw) -> dict:
    base = dict(cable_force_min_N=0.8e6, cable_force_max_N=1.1e6, cable_force_static_N=1.0e6,
                stroke_used_fraction=0.45, end_stop_hit=False, spool_max_fraction=0.45,
                load_heave_std_m=0.05, stable=True)
    return {**base, **kw}


def test_criteria_utilisations_are_value_over_limit(baseline):
    c = baseline.criteria  # 10 % slack, DAF 1.3 on F_c0, 10 % margins, 0.5 m heave
    v = operability(c, **_inputs())
    assert v.utilisation["min_tension"] == pytest.approx(0.2e6 / 0.9e6)  # drop / 0.9 F_c0
    assert v.utilisation["max_tension"] == pytest.approx(1.1 / 1.3)
    assert v.utilisation["stroke"] == pytest.approx(0.5)
    assert v.utilisation["spool"] == pytest.approx(0.5)
    assert v.utilisation["load_heave"] == pytest.approx(4 * 0.05 / 0.5)
    assert v.utilisation["stable"] == 0.0
    assert v.operable and v.limiting == "max_tension"


def test_criteria_boundaries_pass_and_beyond_fails(baseline):
    c = baseline.criteria
    # exactly 10 % of static left (DNV-RP-H103 slack sling limit): passes, utilisation 1
    at = operability(c, **_inputs(cable_force_min_N=0.1e6))
    assert at.operable and at.limiting == "min_tension"
    assert at.limiting_utilisation == pytest.approx(1.0)
    below = operability(c, **_inputs(cable_force_min_N=0.05e6))
    assert not below.operable and below.limiting == "min_tension"
    assert not operability(c, **_inputs(cable_force_max_N=1.31e6)).operable
    hit = operability(c, **_inputs(end_stop_hit=True))  # an end-stop hit uses the stroke
    assert not hit.operable and hit.limiting == "stroke"
    assert hit.utilisation["stroke"] == pytest.approx(1 / 0.9)
    heave = operability(c, **_inputs(load_heave_std_m=0.13))  # 4 x 0.13 = 0.52 > 0.5 m
    assert not heave.operable and heave.limiting == "load_heave"


def test_a_given_safe_working_load_replaces_the_static_force(baseline):
    c = baseline.replace(**{"criteria.safe_working_load_N": 2.0e6}).criteria
    v = operability(c, **_inputs(cable_force_max_N=1.5e6))
    assert v.utilisation["max_tension"] == pytest.approx(1.5 / 2.6)


def test_an_unstable_run_is_limited_by_stability_and_nan_fails(baseline):
    c = baseline.criteria
    v = operability(c, **_inputs(stable=False, load_heave_std_m=10.0))
    assert not v.operable and v.limiting == "stable"
    nan = operability(c, **_inputs(spool_max_fraction=math.nan))
    assert not nan.operable and nan.limiting == "spool"


def test_criteria_config_is_validated(baseline):
    with pytest.raises(ConfigError, match="criteria.min_tension_ratio"):
        baseline.replace(**{"criteria.min_tension_ratio": 1.0})


# --- a cell is the single run ----------------------------------------------------------------


def test_a_sweep_cell_equals_hcctrl_simulate_of_the_same_cell(tmp_path, capsys):
    assert main(["sweep", "--hs", "2", "--tp", "7", "--length", "300", "--seeds", "2", *SHORT,
                 "--workers", "1", "--json", "--out", str(tmp_path / "s")]) == 0
    cells = json.loads(capsys.readouterr().out)["cells"]
    assert [c["seed"] for c in cells] == [1, 2]
    for cell in cells:
        sets = [a for s in cell["set"] for a in ("--set", s)]
        assert f"sea.seed={cell['seed']}" in cell["set"]
        assert main(["simulate", "--json", *SHORT, *sets]) == 0
        single = json.loads(capsys.readouterr().out)
        for key in (*METRIC_KEYS, "operable", "limiting", "dynamic_amplification_factor"):
            assert cell[key] == single[key], key  # to the last digit: the run's own judgement
        for criterion, u in single["utilisation"].items():
            assert cell[f"utilisation_{criterion}"] == u
        assert cell["status"] == "ok"
    assert cells[0]["attenuation"] != cells[1]["attenuation"]  # two seeds, two realisations


# --- resume, failures ------------------------------------------------------------------------


def test_resume_after_an_interruption_gives_the_same_results(tmp_path, monkeypatch, capsys,
                                                             serial_sweep):
    real = executor.run_cell
    calls = []

    def interrupted(*args):
        calls.append(args)
        if len(calls) == 3:
            raise KeyboardInterrupt
        return real(*args)

    monkeypatch.setattr(executor, "run_cell", interrupted)
    part = tmp_path / "part"
    assert _sweep(part, "--workers", "1") == 130
    assert len((part / "cells.jsonl").read_text().splitlines()) == 2
    assert not (part / "sweep.json").exists()
    with (part / "cells.jsonl").open("a") as fh:  # a crash in the middle of writing a line
        fh.write('{"hs_m": 3.0, "tp_s"')
    calls.clear()
    assert main(["sweep", "--resume", "--workers", "1", "--out", str(part)]) == 0
    assert len(calls) == 2  # only the two unfinished cells ran
    for name in ("sweep.json", "cells.csv"):
        assert (part / name).read_bytes() == (serial_sweep / name).read_bytes()
    assert _sweep(part, "--workers", "1") == 0 and len(calls) == 2  # nothing left to run
    capsys.readouterr()
    assert main(["sweep", "--hs", "1,2", "--tp", "6", "--out", str(part)]) == 2  # another grid
    assert "another grid" in capsys.readouterr().err


@pytest.mark.slow
def test_a_killed_sweep_process_resumes_to_the_same_results(tmp_path):
    """SIGKILL of a real `hcctrl sweep` process (no cleanup at all), then the same command."""
    import os
    import signal
    import subprocess
    import sys
    import time

    # 120 s runs: shorter than a measured engagement phase and its transient after it, so the
    # tension feedback engages at t = 0 on the believed load mass (as in SHORT)
    argv = ["sweep", "--hs", "1:4:1", "--tp", "6,8", "--length", "500", "--workers", "1",
            "--set", "sim.duration_s=120", "--set", "sim.transient_s=60",
            "--set", "controller.static_force_estimate=load-mass"]
    assert main([*argv, "--out", str(tmp_path / "whole")]) == 0
    part = tmp_path / "part"
    root = Path(__file__).resolve().parent.parent
    proc = subprocess.Popen([sys.executable, "-m", "hcctrl", *argv, "--out", str(part)],
                            cwd=root, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    store = part / "cells.jsonl"
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline and proc.poll() is None:
        if store.is_file() and len(store.read_text().splitlines()) >= 2:
            os.kill(proc.pid, signal.SIGKILL)
            break
        time.sleep(0.02)
    proc.wait()
    assert proc.returncode == -signal.SIGKILL, "the sweep finished before it could be killed"
    assert len(store.read_text().splitlines()) < 8
    assert main([*argv, "--out", str(part)]) == 0
    for name in ("sweep.json", "cells.csv"):
        assert (part / name).read_bytes() == (tmp_path / "whole" / name).read_bytes()


def test_a_store_written_before_the_daf_was_kept_is_read_and_resumed(tmp_path, capsys,
                                                                     serial_sweep):
    """A resumed sweep reads the cells.jsonl of an older version (no
    ``dynamic_amplification_factor``: derived from the forces, in its column) into the same
    results; a complete line that is no cell record is refused naming the file and line."""
    store = serial_sweep / "cells.jsonl"
    lines = [json.loads(line) for line in store.read_text().splitlines()]
    for rec in lines:
        del rec["dynamic_amplification_factor"]
    old = tmp_path / "old"
    old.mkdir()
    for name in ("manifest.json", "config.toml"):
        (old / name).write_bytes((serial_sweep / name).read_bytes())
    (old / "cells.jsonl").write_text("".join(json.dumps(r) + "\n" for r in lines))
    assert main(["sweep", "--resume", "--workers", "1", "--out", str(old)]) == 0
    for name in ("sweep.json", "cells.csv"):
        assert (old / name).read_bytes() == (serial_sweep / name).read_bytes()
    with (old / "cells.jsonl").open("a") as fh:
        fh.write('{"hs_m": 3.0}\n')
    capsys.readouterr()
    assert main(["sweep", "--resume", "--workers", "1", "--out", str(old)]) == 2
    err = capsys.readouterr().err
    assert "cells.jsonl:5" in err and "cell record" in err and "Traceback" not in err


def test_a_cell_that_raises_is_recorded_failed_and_the_sweep_goes_on(tmp_path, monkeypatch):
    from hcctrl.app import runs as runs_module  # run_cell takes verification_run from here

    real = runs_module.verification_run

    def fragile(config):
        if config.sea.hs_m == 3.0 and config.sea.tp_s == 8.0:
            raise RuntimeError("solver exploded")
        return real(config)

    monkeypatch.setattr(runs_module, "verification_run", fragile)
    assert _sweep(tmp_path, "--workers", "1") == 0
    result = json.loads((tmp_path / "sweep.json").read_text())
    failed = [c for c in result["cells"] if c["status"] == "failed"]
    assert [(c["hs_m"], c["tp_s"]) for c in failed] == [(3.0, 8.0)]
    assert failed[0]["error"] == "RuntimeError: solver exploded" and not failed[0]["operable"]
    assert sum(c["status"] == "ok" for c in result["cells"]) == 3
    point = next(p for p in result["points"] if p["hs_m"] == 3.0 and p["tp_s"] == 8.0)
    assert point["limiting"] == "failed" and point["seeds_failed"] == 1


# --- parallel and distributed execution ----------------------------------------------------


def test_two_local_workers_give_the_serial_results(tmp_path, serial_sweep):
    assert _sweep(tmp_path / "pool", "--workers", "2") == 0
    assert (tmp_path / "pool" / "sweep.json").read_bytes() == (serial_sweep / "sweep.json").read_bytes()


def test_a_dask_scheduler_in_this_process_gives_the_serial_results(tmp_path, serial_sweep):
    """The sweep through a Dask scheduler (``--scheduler``) in the default suite: a cluster of
    one threaded worker inside the test's process (the stack is imported and the plant loaded
    already, so it starts in about a second); the cells travel through the scheduler as with
    remote workers and the results equal the serial sweep's."""
    distributed = pytest.importorskip(
        "distributed", reason='the Dask extra is not installed (pip install -e ".[distributed]")')
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster:
        assert _sweep(tmp_path / "dask", "--scheduler", cluster.scheduler_address) == 0
    assert (tmp_path / "dask" / "sweep.json").read_bytes() == (serial_sweep / "sweep.json").read_bytes()


@pytest.mark.slow
def test_the_dask_sweep_equals_the_local_sweep(tmp_path, serial_sweep):
    """Slow: a local Dask cluster starts two worker processes that each import the numerical
    stack and load the plant (about 15 s on 2 cores, whatever the grid); the local pool's test
    above covers the parallel path in the default suite."""
    distributed = pytest.importorskip(
        "distributed", reason='the Dask extra is not installed (pip install -e ".[distributed]")')
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  host="127.0.0.1", dashboard_address=None) as cluster:
        assert len(cluster.workers) == 2
        assert _sweep(tmp_path / "dask", "--scheduler", cluster.scheduler_address) == 0
    assert (tmp_path / "dask" / "sweep.json").read_bytes() == (serial_sweep / "sweep.json").read_bytes()


# --- operability map and weather window ------------------------------------------------------


def _grid(**kw) -> SweepGrid:
    return SweepGrid(**{**dict(hs_m=(1.0, 2.0, 3.0), tp_s=(6.0, 8.0), length_m=(500.0,),
                               seeds=(1,), spectrum="jonswap"), **kw})


def _points(grid: SweepGrid, operable: dict[tuple, bool]) -> list[GridPoint]:
    return [GridPoint(hs, tp, L, operable[(hs, tp)], "stroke", 0.5, 0)
            for L in grid.length_m for tp in grid.tp_s for hs in grid.hs_m]


def test_allowable_hs_stops_at_the_first_non_operable_height():
    grid = _grid()
    ops = {(1.0, 6.0): True, (2.0, 6.0): False, (3.0, 6.0): True,  # 3 m above a failure
           (1.0, 8.0): True, (2.0, 8.0): True, (3.0, 8.0): True}
    assert allowable_hs(grid, _points(grid, ops)) == {500.0: [1.0, 3.0]}
    ops[(1.0, 8.0)] = False
    assert allowable_hs(grid, _points(grid, ops)) == {500.0: [1.0, None]}


def test_share_of_time_operable_sums_the_operable_classes(baseline):
    grid = _grid()
    allowable = {500.0: [1.0, 3.0]}
    # periods 6 (grid), 7 (between: the lower neighbour, 1 m, applies), 8 (grid), 10 (outside)
    probability = np.array([[0.10, 0.05, 0.05, 0.05],    # H_s 1 m
                            [0.10, 0.10, 0.10, 0.05],    # H_s 2 m
                            [0.05, 0.05, 0.10, 0.05],    # H_s 3 m
                            [0.00, 0.00, 0.05, 0.00]])   # H_s 4 m: above the grid
    table = ScatterTable(path="t", period="tp", hs_m=np.array([1.0, 2.0, 3.0, 4.0]),
                         period_s=np.array([6.0, 7.0, 8.0, 10.0]), probability=probability)
    share = operable_share(baseline, grid, table, allowable)
    assert share[500.0] == pytest.approx(0.10 + 0.05 + 0.05 + 0.10 + 0.10)


def test_zero_crossing_period_converts_to_the_pierson_moskowitz_peak_period(baseline):
    # PM (DNV-RP-C205 3.5.5): T_z = 0.7104 T_p, whatever H_s
    grid = _grid(spectrum="pm")
    for hs, tz in ((1.0, 5.0), (4.0, 8.0)):
        assert peak_period(baseline, grid, hs, tz) == pytest.approx(tz / 0.7104, rel=3e-3)


def test_the_example_scatter_table_gives_a_share_per_length(tmp_path, capsys, drawn_figures):
    example = Path(__file__).resolve().parent.parent / "examples" / "scatter_synthetic_tz.csv"
    assert _sweep(tmp_path, "--workers", "1", "--scatter", str(example), "--json") == 0
    result = json.loads(capsys.readouterr().out)
    (entry,) = result["operability"]
    assert entry["length_m"] == 500.0 and 0.0 <= entry["share"] <= 1.0
    assert (tmp_path / "operability_map.png").stat().st_size > 0


def test_the_progress_line_counts_done_and_failed_cells_and_the_time_left():
    import io

    from hcctrl.app.sweep.progress import SweepProgress

    stream = io.StringIO()  # not a terminal: a line every 1/20 of the cells
    progress = SweepProgress(total=10, done=4, stream=stream)
    assert "time left: -" in progress.line()
    progress.update(failed=True)
    progress.update(failed=False)
    line = stream.getvalue().splitlines()[-1]
    assert "6/10 cells, 1 failed" in line and "left" in line and "time left: -" not in line


# --- --gains, the limiting H_s (issue 17 §1, §5) ----------------------------------------------


def test_recommended_gains_are_designed_once_and_kept_in_the_manifest(tmp_path, monkeypatch,
                                                                      capsys):
    from hcctrl.app.sweep import grid as grid_module
    from hcctrl.app.sweep.controller import TensionGains

    designed = []

    def design(config, length):  # stands in for the tension design (seconds per length)
        designed.append(length)
        return TensionGains(length, 7.5e-6, 0.0, 20.0, 300.0)

    monkeypatch.setattr(grid_module, "design_tension_gains", design)
    argv = ["sweep", "--hs", "1", "--tp", "6", "--length", "500", *SHORT, "--workers", "1",
            "--json", "--out", str(tmp_path)]
    assert main(argv) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["gains"] == "recommended" and designed == [500.0]
    assert result["tension_gains"] == [{"length_m": 500.0, "tension_integral_gain": 7.5e-6,
                                        "tension_proportional_gain": 0.0,
                                        "force_reference_time_s": 20.0,
                                        "integral_leak_time_s": 300.0,
                                        "tension_design_status": "ok"}]
    cell = result["cells"][0]["set"]
    assert "controller.tension_integral_gain=7.5e-06" in cell
    assert {"controller.force_reference_time_s=20.0", "controller.integral_leak_time_s=300.0"} \
        <= set(cell)  # the remedy the design gives with the gains
    assert main(argv) == 0 and designed == [500.0]  # reopened: not designed again
    capsys.readouterr()
    assert main([*argv[:-3], "--gains", "configured", "--out", str(tmp_path)]) == 2
    assert "--gains" in capsys.readouterr().err


def test_a_sweep_from_before_gains_resumes_as_configured(tmp_path):
    argv = ["sweep", "--hs", "1", "--tp", "6", "--gains", "configured", *SHORT, "--workers", "1",
            "--out", str(tmp_path)]
    assert main(argv) == 0
    manifest = json.loads((tmp_path / "manifest.json").read_text())
    del manifest["gains"], manifest["tension_gains"]
    (tmp_path / "manifest.json").write_text(json.dumps(manifest))
    assert main(argv) == 0  # the same command: --gains configured, nothing to run
    assert json.loads((tmp_path / "sweep.json").read_text())["gains"] == "configured"


def test_a_sweep_from_before_a_config_key_existed_resumes_with_the_same_command(tmp_path,
                                                                               monkeypatch):
    """A sweep written before issue 16's [criteria] keys: its manifest and config.toml lack
    them; the same command reopens it (the keys at their defaults) and runs nothing."""
    import tomllib

    import tomli_w

    argv = ["sweep", "--hs", "1", "--tp", "6", "--gains", "configured", *SHORT, "--workers", "1",
            "--out", str(tmp_path)]
    assert main(argv) == 0
    new_keys = ("growth_limit", "mode_growth_limit", "growth_floor_ratio", "mode_share_limit",
                "mode_velocity_ratio", "spool_saturation_limit", "energy_error_limit",
                "binding_utilisation")
    manifest = json.loads((tmp_path / "manifest.json").read_text())
    config = tomllib.loads((tmp_path / "config.toml").read_text())
    for table in (manifest["config"]["criteria"], config["criteria"]):
        for key in new_keys:
            del table[key]
    (tmp_path / "manifest.json").write_text(json.dumps(manifest))
    (tmp_path / "config.toml").write_text(tomli_w.dumps(config))
    monkeypatch.setattr(executor, "run_cell", lambda *a: pytest.fail("a finished cell ran"))
    assert main(argv) == 0


def _point(hs, tp, operable, limiting="stroke", **u):
    utilisations = {c: 0.0 for c in ("min_tension", "max_tension", "stroke", "spool",
                                     "load_heave", "stable")}
    utilisations.update(u)
    return GridPoint(hs, tp, 500.0, operable, limiting, max(
        (v for v in utilisations.values() if v is not None), default=None), 0, utilisations)


def test_the_limiting_hs_interpolates_each_criterion_to_utilisation_one():
    from hcctrl.app.sweep.limits import limit_curve

    grid = _grid(tp_s=(6.0, 8.0, 10.0))
    points = [
        # T_p 6: stroke 0.5 at 1 m, 1.5 at 2 m -> 1.5 m; load_heave 0.9 -> 1.2 would give 1.33
        _point(1.0, 6.0, True, stroke=0.5, load_heave=0.9),
        _point(2.0, 6.0, False, stroke=1.5, load_heave=1.2),
        _point(3.0, 6.0, False, stroke=2.0),
        # T_p 8: unstable at 2 m -> the last operable height, 1 m
        _point(1.0, 8.0, True, stroke=0.5), _point(2.0, 8.0, False, "stable", stable=None),
        _point(3.0, 8.0, True, stroke=0.5),  # operable above a failure: never widens
        # T_p 10: all operable -> the top of the grid
        *[_point(h, 10.0, True, spool=0.2 * h) for h in (1.0, 2.0, 3.0)]]
    curve = limit_curve(grid, points, 500.0)
    assert curve.hs_m[0] == pytest.approx(1.0 + (1 - 0.9) / (1.2 - 0.9))  # load_heave first
    assert curve.criterion[0] == "load_heave"
    assert (curve.hs_m[1], curve.criterion[1]) == (1.0, "stable")
    assert (curve.hs_m[2], curve.criterion[2]) == (3.0, "grid_top")
    failed = [_point(1.0, 6.0, False, "failed")] + points[1:]
    assert limit_curve(grid, failed, 500.0).hs_m[0] == 0.0  # nothing operable: 0


def test_the_limiting_hs_is_never_above_a_failing_point():
    from hcctrl.app.sweep.limits import limit_curve

    rng = np.random.default_rng(5)
    grid = _grid(hs_m=(0.5, 1.0, 1.5, 2.0, 2.5), tp_s=(6.0,))
    for _ in range(200):
        u = np.sort(rng.uniform(0.0, 2.0, size=(5, 2)), axis=0)  # rising with H_s
        points = [_point(h, 6.0, bool(np.all(u[k] <= 1.0)), stroke=u[k, 0], spool=u[k, 1])
                  for k, h in enumerate(grid.hs_m)]
        limit = limit_curve(grid, points, 500.0).hs_m[0]
        first_fail = next((p.hs_m for p in points if not p.operable), math.inf)
        assert limit < first_fail or (limit == 0.0 and first_fail == 0.5)
        assert limit >= max([p.hs_m for p in points if p.hs_m < first_fail], default=0.0)


def test_the_operation_limit_is_the_lowest_over_the_lowered_lengths(baseline):
    from hcctrl.app.sweep.limits import operation_limit

    grid = _grid(hs_m=(1.0, 2.0), tp_s=(6.0,), length_m=(20.0, 500.0, 4000.0))
    points = [GridPoint(h, 6.0, L, ok, "stroke", 0.5, 0, {"stroke": 0.5})
              for L, ok in ((20.0, False), (500.0, True), (4000.0, False)) for h in (1.0, 2.0)]
    limits = operation_limit(grid, points, baseline.lowering)  # lowering 50 -> 3000 m
    assert limits.lengths_m == (500.0,) and limits.within_lowering
    assert limits.curve.hs_m == (2.0,) and limits.binding_length_m == (500.0,)


# --- Ctrl-C while the workers start (issue 15) -----------------------------------------------


def _children(pid: int) -> list[str]:
    kids: list[str] = []
    for task in Path(f"/proc/{pid}/task").iterdir():
        kids += (task / "children").read_text().split()
    return kids


def _interrupted_sweep(out: Path, second: bool):
    """An `hcctrl sweep` on 2 workers, Ctrl-C'd (to its process group) as soon as its second
    child process exists, i.e. while the workers start; ``second``: again 0.5 s later."""
    import os
    import signal
    import subprocess
    import sys
    import time

    root = Path(__file__).resolve().parent.parent
    proc = subprocess.Popen([sys.executable, "-m", "hcctrl", "sweep", "--hs", "1,2,3", "--tp",
                             "6", "--workers", "2", "--gains", "configured", *SHORT, "--out",
                             str(out)], cwd=root, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            start_new_session=True)
    deadline = time.monotonic() + 120
    while len(_children(proc.pid)) < 2 and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.005)
    os.killpg(proc.pid, signal.SIGINT)
    if second:
        time.sleep(0.5)
        os.killpg(proc.pid, signal.SIGINT)
    _, err = proc.communicate(timeout=300)
    return proc.returncode, err.decode()


@pytest.mark.skipif(not Path("/proc/self/task").is_dir(), reason="reads /proc (Linux)")
def test_two_ctrl_c_while_the_workers_start_end_quietly(tmp_path,
                                                        sigint_as_at_a_terminal):
    status, err = _interrupted_sweep(tmp_path / "s", second=True)
    assert status == 130, err
    assert "Traceback" not in err and "BrokenProcessPool" not in err
    assert err.strip().splitlines()[-1] == "hcctrl: interrupted"
    assert "cells stored in" in err and "continues" in err


def test_a_sweep_started_ignoring_ctrl_c_keeps_ignoring_it_while_its_workers_start():
    """A sweep started with SIGINT ignored (nohup, a background job) is not made interruptible
    by the deferral around the workers' start: a SIGINT inside it is not raised after."""
    import os
    import signal

    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        try:
            with executor._interrupt_deferred():
                os.kill(os.getpid(), signal.SIGINT)
        except KeyboardInterrupt:
            pytest.fail("the ignored Ctrl-C was raised when the block ended")
        assert signal.getsignal(signal.SIGINT) is signal.SIG_IGN
    finally:
        signal.signal(signal.SIGINT, previous)


@pytest.mark.slow
@pytest.mark.skipif(not Path("/proc/self/task").is_dir(), reason="reads /proc (Linux)")
def test_ctrl_c_while_the_workers_start_finishes_them_and_resumes_to_the_same_results(
        tmp_path, sigint_as_at_a_terminal):
    status, err = _interrupted_sweep(tmp_path / "part", second=False)
    assert status == 130 and "Traceback" not in err, err
    argv = ["sweep", "--hs", "1,2,3", "--tp", "6", "--gains", "configured", *SHORT,
            "--workers", "1"]
    assert main([*argv, "--out", str(tmp_path / "part")]) == 0
    assert main([*argv, "--out", str(tmp_path / "whole")]) == 0
    for name in ("sweep.json", "cells.csv"):
        assert (tmp_path / "part" / name).read_bytes() == (tmp_path / "whole" / name).read_bytes()
