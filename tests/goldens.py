"""Portable goldens: the ``--json`` output of representative commands, stored with a tolerance per
quantity that says what it protects.

The goldens guard refactors of the plant and the design (results equal before and after), not
the last bits of one machine: another CPU, BLAS or library release changes the rounding, so every
stored float carries an absolute tolerance (``tests/data/goldens.json``, ``"tolerance"``), set
when the file is generated:

* **linear algebra** (servo linearisation, margins, poles, transfer functions, closed forms):
  rtol 1e-9 relative to the size of the quantity (the largest entry of a pole list or polynomial:
  eigenvalues and coefficients are accurate relative to the norm, not entrywise);
* **iterative searches** (Brent roots, the drag fixed point, the tension-gain search): the
  search's own tolerance, because rounding can change its path (table :data:`SEARCHED`);
* **nonlinear runs**: the integrator's own error, estimated at generation by the same run at half
  the step (fixed RK4) or a tenth of the tolerance (solve_ivp, at least 100 times its relative
  tolerance: :data:`REFERENCE_GLOBAL_FACTOR`), and at least ten times the change
  from a rounding-level perturbation of an input (the load mass times 1 + 1e-12, which models
  another machine's last digits), with a relative floor of 1e-9 and absolute floors by unit for
  quantities near zero (:data:`ABSOLUTE_FLOORS`; e.g. the energy-audit error, which protects
  "the audit closes", not its value).

Strings, booleans and integers compare exactly (the event list by kind, with times within the
run tolerance; event texts and file names are presentation and not compared), except the step
count of the adaptive reference integrator (rtol 5 %: its step-size controller's choices move
with rounding).

Regenerate after an intended change of results, and say why in the commit::

    python tests/goldens.py                  # every run: writes tests/data/goldens.json
    python tests/goldens.py design lower     # only the named runs
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import re
import subprocess
import sys
from pathlib import Path
from typing import Any, Callable, Iterator

GOLDENS = Path(__file__).parent / "data" / "goldens.json"

SHORT = ("--set", "sim.duration_s=100")
RUN_ARGS = ("--set", "sim.duration_s=40", "--set", "sim.transient_s=20", "--set", "sim.ramp_s=10")
REGULAR = ("--set", "sea.kind=regular", "--set", "vessel.motion=prescribed")

# (name, argv): the design of the baseline and of a regular sea, and short runs through every
# path of the plant (irregular and regular seas, the reference integrator, tension feedback on a
# wrong static force with the drift remedy, engaged at t = 0 and after a measured engagement
# phase, the sensing and spool options, the loss of supply
# with the fallback, the passive and the active cylinder alone, a lowering with its gain table)
RUNS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("design", ("design",)),
    ("design regular", ("design", *REGULAR)),
    ("simulate irregular", ("simulate", *SHORT)),
    ("simulate regular", ("simulate", *SHORT, *REGULAR)),
    ("simulate reference", ("simulate", "--set", "sim.duration_s=20", "--set", "sim.transient_s=10",
                            "--set", "sim.ramp_s=5", "--set", "sim.integrator=reference")),
    ("simulate tension feedback, 0.1 % mass error", (
        "simulate", *RUN_ARGS, "--set", "controller.tension_integral_gain=2e-5",
        "--set", "controller.tension_proportional_gain=1e-8",
        "--set", "controller.force_reference_time_s=20", "--set", "controller.integral_leak_time_s=20",
        "--set", "controller.static_force_estimate=load-mass",
        "--set", "controller.load_mass_estimate_kg=99900")),
    ("simulate tension feedback, measured estimate", (
        "simulate", "--set", "sim.duration_s=60", "--set", "sim.transient_s=20",
        "--set", "sim.ramp_s=10", "--set", "controller.engagement_average_s=20",
        "--set", "controller.tension_integral_gain=1e-4",
        "--set", "controller.force_reference_time_s=8", "--set", "controller.integral_leak_time_s=512",
        "--set", "controller.load_mass_estimate_kg=105000")),
    ("simulate sensing and spool", (
        "simulate", *RUN_ARGS, "--set", "sensor.delay_s=0.1", "--set", "sensor.noise_std_m=0.0003",
        "--set", "sensor.sample_time_s=0.05",
        "--set", "sensor.highpass_period_s=60", "--set", "valve.spool_frequency_hz=10",
        "--set", "controller.velocity_feedforward=true", "--set", "controller.delay_compensation=true")),
    ("simulate loss of supply", (
        "simulate", *RUN_ARGS, *REGULAR, "--set", "supply.loss_time_s=25")),
    ("simulate passive only", ("simulate", *RUN_ARGS, *REGULAR, "--set", "active.enabled=false")),
    ("simulate active only, payout", (
        "simulate", *RUN_ARGS, "--set", "passive.enabled=false", "--set", "winch.speed_m_s=0.5",
        "--set", "cable.mass_per_length_kg_m=20")),
    ("lower", ("lower", "--set", "lowering.end_length_m=150", "--set", "lowering.speed_m_s=1",
               "--set", "sim.transient_s=20", "--set", "sim.ramp_s=10")),
)

NOT_COMPARED = frozenset({"wall_time_s", "files"})  # machine load, paths

# Iterative results: (pattern on the key path, relative tolerance, why)
SEARCHED: tuple[tuple[str, float, str], ...] = (
    (r"predicted_attenuation_irregular_(recommended|integral_only|without_remedy|wave_band)",
     1e-4, "attenuation at the searched gains: first order in the gain at a constraint boundary"),
    (r"tension_|recommended|integral_only|without_remedy|drift_peak|drift_rate|gain_table"
     r"|engagement_drift|static_force_(standard_)?error",
     5e-3, "tension-gain search: bounded searches to 1e-3 in log(gain), Brent roots; the "
     "estimate's error and the drift are the searched design's"),
    (r"predicted_attenuation|cable_mode|drag", 1e-5,
     "linearised drag: Brent fixed point to rtol 1e-6"),
    (r"K_p_limit_from_poles|resonance_length", 1e-9, "Brent root to rtol 1e-12"),
)
LINEAR_ALGEBRA_RTOL = 1e-9
RUN_RTOL_FLOOR = 1e-9
ROUNDING_PERTURBATION = 1e-12  # relative change of load.mass_kg that stands for another machine
ROUNDING_FACTOR = 10.0  # tolerance over the change that perturbation makes
# absolute floors by key suffix for quantities near zero [their unit]
ABSOLUTE_FLOORS: tuple[tuple[str, float], ...] = (
    ("energy_balance_error", 1e-8), ("_m3_s_Pa", 1e-21), ("_Pa", 1e-3), ("_bar", 1e-8),
    ("_N", 1e-6), ("energy_J", 1e-3), ("_m3_s", 1e-15), ("", 1e-12),
)
REFERENCE_STEPS_RTOL = 0.05
# solve_ivp controls the local error: its global error over a run can exceed the tolerance by
# orders of magnitude, and its step sequence moves with any change of the state set (e.g. an
# added state, even a constant one, enters the error norm)
REFERENCE_GLOBAL_FACTOR = 100.0
EVENT_TIME_FLOOR_S = 0.01  # five steps of the baseline's 2 ms: a threshold crossed a step later

Leaf = tuple[str, Any]


def leaves(value: Any, path: str = "") -> Iterator[Leaf]:
    """(path, value) of every scalar in a JSON value; a list of numbers (poles, polynomials)
    stays one leaf, compared relative to its largest entry."""
    if isinstance(value, dict):
        for key, item in value.items():
            if key not in NOT_COMPARED:
                yield from leaves(item, f"{path}.{key}" if path else key)
    elif isinstance(value, list) and value and all(_is_number_list(v) for v in value):
        yield path, value
    elif isinstance(value, list):
        for i, item in enumerate(value):
            yield from leaves(item, f"{path}[{i}]")
    else:
        yield path, value


def _is_number_list(value: Any) -> bool:
    if isinstance(value, list):
        return all(_is_number_list(v) for v in value)
    return isinstance(value, float) or (isinstance(value, int) and not isinstance(value, bool))


def _flat(value: Any) -> list[float]:
    return [x for v in value for x in _flat(v)] if isinstance(value, list) else [float(value)]


def _size(value: Any) -> float:
    return max((abs(x) for x in _flat(value)), default=0.0)


def _floor(path: str) -> float:
    for suffix, floor in ABSOLUTE_FLOORS:
        if path.endswith(suffix) or (suffix and f"{suffix}." in f"{path}."):
            return floor
    return ABSOLUTE_FLOORS[-1][1]


def _difference(a: Any, b: Any) -> float:
    """Largest absolute difference of two numbers or number lists (inf if shaped differently)."""
    fa, fb = _flat(a), _flat(b)
    if len(fa) != len(fb):
        return math.inf
    return max((abs(x - y) for x, y in zip(fa, fb)), default=0.0)


def run_json(argv: tuple[str, ...]) -> dict[str, Any]:
    """``hcctrl <argv> --json`` in this process, parsed."""
    from hcctrl.app.cli import main

    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        status = main([*argv, "--json"])
    if status != 0:
        raise RuntimeError(f"hcctrl {' '.join(argv)} exited with {status}")
    return json.loads(out.getvalue())


def _is_float_leaf(value: Any) -> bool:
    return isinstance(value, float) or (isinstance(value, list) and _is_number_list(value))


def design_tolerances(output: dict[str, Any]) -> dict[str, float]:
    """Absolute tolerance of every float of a design output (module docstring)."""
    tolerance = {}
    for path, value in leaves(output):
        if not _is_float_leaf(value):
            continue
        rtol = next((r for pattern, r, _ in SEARCHED if re.search(pattern, path)),
                    LINEAR_ALGEBRA_RTOL)
        tolerance[path] = max(rtol * _size(value), _floor(path))
    return tolerance


def _with_override(argv: tuple[str, ...], key: str, value: str) -> tuple[str, ...]:
    """``argv`` with ``--set key=value`` replacing any earlier setting of ``key``."""
    kept: list[str] = []
    skip = False
    for i, arg in enumerate(argv):
        if skip:
            skip = False
            continue
        if arg == "--set" and i + 1 < len(argv) and argv[i + 1].startswith(f"{key}="):
            skip = True
            continue
        kept.append(arg)
    return (*kept, "--set", f"{key}={value}")


def run_tolerances(argv: tuple[str, ...], output: dict[str, Any],
                   run: Callable[[tuple[str, ...]], dict[str, Any]] = run_json) -> dict[str, float]:
    """Absolute tolerance of every float of a run's output from the integrator's own error and
    a rounding-level perturbation (module docstring)."""
    from hcctrl.config import load_config

    overrides = [argv[i + 1] for i, a in enumerate(argv) if a == "--set"]
    config = load_config(overrides=overrides)
    reference = config.sim.integrator == "reference"
    if reference:
        finer = _with_override(argv, "sim.reference_rtol", repr(config.sim.reference_rtol / 10.0))
    else:
        finer = _with_override(argv, "sim.dt_s", repr(config.sim.dt_s / 2.0))
    perturbed = _with_override(argv, "load.mass_kg",
                               repr(config.load.mass_kg * (1.0 + ROUNDING_PERTURBATION)))
    fine = dict(leaves(run(finer)))
    bumped = dict(leaves(run(perturbed)))
    tolerance = {}
    for path, value in leaves(output):
        if not _is_float_leaf(value):
            continue
        error = _difference(value, fine[path]) if path in fine else 0.0
        rounding = _difference(value, bumped[path]) if path in bumped else 0.0
        rtol = REFERENCE_GLOBAL_FACTOR * config.sim.reference_rtol if reference else RUN_RTOL_FLOOR
        candidates = [rtol * _size(value), _floor(path), ROUNDING_FACTOR * rounding]
        if math.isfinite(error):
            candidates.append(error)
        tolerance[path] = max(candidates)
    return tolerance


def compare(stored: dict[str, Any], tolerance: dict[str, float], now: dict[str, Any],
            reference_integrator: bool = False) -> list[str]:
    """What differs between a stored output and today's, beyond the tolerances; one line each."""
    problems = []
    current = dict(leaves(now))
    for path, value in leaves(stored):
        if path.endswith(".detail") or re.search(r"events\[\d+\]\.detail", path):
            continue
        if path not in current:
            problems.append(f"{path}: missing (stored {value!r})")
            continue
        got = current[path]
        if path in tolerance:
            if got is None or value is None:
                if got is not value:
                    problems.append(f"{path}: {got!r}, stored {value!r}")
                continue
            diff = _difference(value, got)
            if not diff <= tolerance[path]:
                problems.append(f"{path}: {got!r}, stored {value!r}, |diff| {diff:.3g} > "
                                f"tolerance {tolerance[path]:.3g}")
        elif reference_integrator and path == "steps":
            if abs(got - value) > REFERENCE_STEPS_RTOL * value:
                problems.append(f"steps: {got}, stored {value} (rtol {REFERENCE_STEPS_RTOL})")
        elif got != value:
            problems.append(f"{path}: {got!r}, stored {value!r} (compared exactly)")
    return problems


def generate(names: set[str] | None = None) -> dict[str, Any]:
    """The runs of :data:`RUNS` (all, or those ``names``) with their tolerances."""
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True, cwd=Path(__file__).parent).stdout.strip()
    runs = []
    for name, argv in RUNS:
        if names is not None and name not in names:
            continue
        output = run_json(argv)
        tolerance = (design_tolerances(output) if argv[0] == "design"
                     else run_tolerances(argv, output))
        for path, _ in leaves(output):  # an event may cross its threshold a few steps later
            if re.search(r"events\[\d+\]\.time_s$", path):
                tolerance[path] = max(tolerance.get(path, 0.0), EVENT_TIME_FLOOR_S)
        runs.append({"name": name, "argv": list(argv), "output": output,
                     "tolerance": dict(sorted(tolerance.items()))})
        print(f"{name}: {len(tolerance)} floats", file=sys.stderr)
    return {"generated_by": f"python tests/goldens.py at commit {commit} (plus the working tree)",
            "runs": runs}


if __name__ == "__main__":
    # python tests/goldens.py [NAME ...]: regenerate all runs, or only the named ones
    names = set(sys.argv[1:])
    unknown = names - {name for name, _ in RUNS}
    if unknown:
        raise SystemExit(f"unknown golden runs: {sorted(unknown)}")
    fresh = generate(names or None)
    if names:
        old = {r["name"]: r for r in json.loads(GOLDENS.read_text())["runs"]}
        new = {r["name"]: r for r in fresh["runs"]}
        fresh["runs"] = [new[name] if name in new else old[name] for name, _ in RUNS]
        fresh["generated_by"] += f"; regenerated: {', '.join(sorted(names))}"
    GOLDENS.write_text(json.dumps(fresh, indent=1) + "\n")
    print(f"wrote {GOLDENS}", file=sys.stderr)
