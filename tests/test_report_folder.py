"""`hcctrl report --out DIR` loses nothing: it replaces only an empty folder or an earlier
report, refuses the working folder and folders holding its inputs before computing, honours
the umask, and cleans its staging folder on SIGTERM as on SIGINT."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from hcctrl.app.cli import main
from hcctrl.app.report.output import MARKER, Terminated, _raise_terminated, staged_folder
from hcctrl.errors import ConfigError

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture()
def no_compute(monkeypatch):
    """Fail the test if the report starts computing."""
    def forbidden(*args, **kwargs):
        pytest.fail("the report started computing")

    monkeypatch.setattr("hcctrl.app.report.assemble.build_report", forbidden)


def _refused(capsys, argv: list[str], folder: str) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "--out" in err and folder in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1
    return err


def test_folder_with_the_config_and_notes_is_refused_and_kept(tmp_path, capsys, no_compute):
    proj = tmp_path / "proj"
    proj.mkdir()
    (proj / "lift.toml").write_text("[cable]\nlength_m = 400\n")
    (proj / "notes.txt").write_text("mine")
    _refused(capsys, ["report", "--config", str(proj / "lift.toml"), "--out", str(proj)],
             str(proj))
    assert sorted(p.name for p in proj.iterdir()) == ["lift.toml", "notes.txt"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["proj"]  # no staging folder


def test_folder_with_other_files_is_refused_naming_them(tmp_path, capsys, no_compute):
    out = tmp_path / "out"
    out.mkdir()
    (out / "notes.txt").write_text("mine")
    err = _refused(capsys, ["report", "--out", str(out)], str(out))
    assert "notes.txt" in err and (out / "notes.txt").read_text() == "mine"


def test_earlier_report_with_an_added_file_is_refused(tmp_path, capsys, no_compute):
    out = tmp_path / "out"
    (out / "figures").mkdir(parents=True)
    (out / MARKER).write_text("")
    (out / "report.html").write_text("old")
    (out / "figures" / "notes.txt").write_text("mine")
    err = _refused(capsys, ["report", "--out", str(out)], str(out))
    assert "figures/notes.txt" in err


@pytest.mark.parametrize("out", [".", "..", "sub/.."])
def test_working_folder_and_its_parents_are_refused(tmp_path, monkeypatch, capsys, no_compute,
                                                    out):
    work = tmp_path / "work"
    (work / "sub").mkdir(parents=True)
    monkeypatch.chdir(work)
    _refused(capsys, ["report", "--out", out], out)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["work"]
    assert sorted(p.name for p in work.iterdir()) == ["sub"]


def test_folder_holding_the_config_is_refused_even_when_marked(tmp_path, capsys, no_compute):
    out = tmp_path / "out"
    out.mkdir()
    (out / MARKER).write_text("")
    (out / "lift.toml").write_text("")
    _refused(capsys, ["report", "--config", str(out / "lift.toml"), "--out", str(out)],
             str(out))


def test_empty_folder_and_earlier_report_are_replaced(tmp_path):
    empty = tmp_path / "empty"
    empty.mkdir()
    with staged_folder(empty) as stage:
        (stage / "report.html").write_text("new")
    assert sorted(p.name for p in empty.iterdir()) == [MARKER, "report.html"]
    with staged_folder(empty) as stage:  # now an earlier report: replaced again
        (stage / "summary.json").write_text("{}")
    assert sorted(p.name for p in empty.iterdir()) == [MARKER, "summary.json"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["empty"]


def test_a_file_added_while_the_report_runs_is_not_lost(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    with pytest.raises(ConfigError):
        with staged_folder(out) as stage:
            (stage / "report.html").write_text("new")
            (out / "notes.txt").write_text("mine")
    assert [p.name for p in out.iterdir()] == ["notes.txt"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


@pytest.mark.parametrize("umask", [0o022, 0o077, 0o002])
def test_report_folder_honours_the_umask(tmp_path, umask):
    previous = os.umask(umask)
    try:
        with staged_folder(tmp_path / "out") as stage:
            (stage / "figures").mkdir()
    finally:
        os.umask(previous)
    expected = 0o777 & ~umask
    assert (tmp_path / "out").stat().st_mode & 0o777 == expected
    assert (tmp_path / "out" / "figures").stat().st_mode & 0o777 == expected


@pytest.mark.parametrize("signum, raised", [(signal.SIGTERM, Terminated),
                                            (signal.SIGINT, KeyboardInterrupt)])
def test_a_signal_while_staging_keeps_the_earlier_report_and_no_staging_folder(
        tmp_path, signum, raised, sigint_as_at_a_terminal):
    """SIGTERM (raised as :class:`Terminated`, exit status 128 + 15) or Ctrl-C arriving while a
    report is being staged over an earlier one: the earlier report is left as it was and the
    staging folder is removed (the report's cleanup, in this process; the whole command with
    its workers is the slow test below)."""
    if threading.current_thread() is not threading.main_thread():
        pytest.skip("signal handlers run in the main thread only")
    out = tmp_path / "rep"
    with staged_folder(out) as stage:
        (stage / "report.html").write_text("earlier")
    with pytest.raises(raised) as caught:
        with staged_folder(out) as stage:
            (stage / "report.html").write_text("new")
            os.kill(os.getpid(), signum)
            time.sleep(10.0)  # the handler raises at once
    if raised is Terminated:
        assert caught.value.code == 128 + signal.SIGTERM
    assert signal.getsignal(signal.SIGTERM) is not _raise_terminated  # handler put back
    assert sorted(p.name for p in tmp_path.iterdir()) == ["rep"]
    assert (out / "report.html").read_text() == "earlier" and (out / MARKER).is_file()


@pytest.mark.slow
@pytest.mark.parametrize("signum, status", [(signal.SIGTERM, 128 + signal.SIGTERM),
                                            (signal.SIGINT, 130)])
def test_a_signal_mid_report_leaves_no_staging_folder(tmp_path, signum, status,
                                                     sigint_as_at_a_terminal):
    """SIGTERM to the report, or Ctrl-C (SIGINT to its whole process group, the worker
    processes included), after its first progress line, while the workers compute: the run ends
    at once with status 128 + 15 or 130 and removes its staging folder, and nothing is written
    there afterwards.

    Slow: a whole ``hcctrl report`` in a process of its own, its fork server and two workers
    each importing the numerical stack (about 10 s of CPU per signal, most of it imports). The
    default suite checks the parts: the cleanup above, a Ctrl-C to the report's pool while its
    fork server imports (``test_report_execution``), and the sweep's Ctrl-C as a whole command
    (``test_sweep``)."""
    proc = subprocess.Popen([sys.executable, "-m", "hcctrl", "report", "--out", "rep"],
                            cwd=tmp_path, stderr=subprocess.PIPE, stdout=subprocess.DEVNULL,
                            env={**os.environ, "PYTHONPATH": str(ROOT)}, start_new_session=True)
    seen = b""
    while b"\n" not in seen:
        chunk = proc.stderr.read1(256)
        assert chunk, f"report ended before its first progress line: {seen!r}"
        seen += chunk
    staging = [p.name for p in tmp_path.iterdir() if p.name.startswith(".rep.staging-")]
    assert staging, "the staging folder exists while the report runs"
    if signum == signal.SIGINT:
        os.killpg(proc.pid, signum)
    else:
        proc.send_signal(signum)
    assert proc.wait(timeout=60) == status
    proc.stderr.close()
    assert list(tmp_path.iterdir()) == []
    time.sleep(1.0)  # a worker left running would still write figures
    assert list(tmp_path.iterdir()) == []
