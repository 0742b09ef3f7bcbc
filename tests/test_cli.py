"""The CLI: bad input is one line on stderr, exit status 2, no traceback."""

from __future__ import annotations

import json
import subprocess
import sys
import tomllib

import pytest

from hcctrl.app.cli import main


def test_config_prints_the_resolved_toml(capsys):
    assert main(["config", "--set", "cable.length_m=100"]) == 0
    text = capsys.readouterr().out
    assert tomllib.loads(text)["cable"]["length_m"] == 100.0


def test_config_json(capsys):
    assert main(["config", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["load"]["mass_kg"] == 1.0e5 and data["controller"]["kp"] == "6dB"


def test_printed_config_is_a_valid_config_file(tmp_path, capsys):
    main(["config", "--set", "sea.kind=regular"])
    f = tmp_path / "mine.toml"
    f.write_text(capsys.readouterr().out)
    assert main(["config", "--config", str(f), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["sea"]["kind"] == "regular"


@pytest.mark.parametrize("argv", [
    ["config", "--set", "load.mass_kg=-5"],
    ["config", "--set", "cable.lenght_m=5"],
    ["config", "--config", "/nonexistent/x.toml"],
    ["nosuchcommand"],
    ["config", "--bogus"],
])
def test_bad_input_exits_2_with_one_line(argv, capsys):
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err


def test_subprocess_error_has_no_traceback():
    proc = subprocess.run([sys.executable, "-m", "hcctrl", "config", "--set", "sea.hs_m=nan"],
                          capture_output=True, text=True)
    assert proc.returncode == 2
    assert "sea.hs_m" in proc.stderr and "Traceback" not in proc.stderr


NUMERICAL_STACK = ("numpy", "scipy", "control", "matplotlib", "numba", "reportlab")


COMMAND_LINES = [["--help"], ["config"], ["config", "--json"], ["design", "--help"],
                 ["report", "--help"], ["sweep", "--help"], ["window", "--help"]]


def test_the_command_line_answers_without_the_numerical_stack():
    """Issue 15: `hcctrl --help` and `hcctrl config` answer at once; the parser is built
    without importing numpy, scipy, python-control, matplotlib or numba (each command imports
    what it needs when it runs). One fresh process runs the command lines one after another
    and lists the stack's modules after each (what one imported, the next would still show:
    the first line that lists any is the culprit)."""
    probe = ("import sys\nfrom hcctrl.app.cli import main\n"
             f"for argv in {COMMAND_LINES!r}:\n"
             "    try:\n        main(argv)\n    except SystemExit:\n        pass\n"
             f"    print(argv, sorted(m for m in {NUMERICAL_STACK!r} if m in sys.modules), "
             "file=sys.stderr)")
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                          timeout=60)
    lines = [line for line in done.stderr.splitlines() if line.startswith("[")]
    assert lines == [f"{argv!r} []" for argv in COMMAND_LINES], done.stderr
