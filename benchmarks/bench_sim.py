"""Speed and memory of the nonlinear plant (not a test): prints the benchmark tables.

    python benchmarks/bench_sim.py [--reference REV] [--python-seconds 20]

1. this checkout beside a reference commit (default :data:`reference.BEFORE`, main before
   issues 14-17), each measured by the same code in its own subprocesses in this run, CPU
   time (the machine is shared; CPU time scatters less than wall time):

   * the first-run JIT: every kind of run the report makes (irregular and regular sea, the
     sensor and spool options, a loss of supply with the balance valve, a winch stop, the
     solve_ivp reference path, the linearisation), each a few seconds long, in a fresh
     process on an empty numba cache (``NUMBA_CACHE_DIR``);
   * the 600 s irregular baseline run (500 m, P control at 6 dB, 200 wave components), best
     of 3 after a warm-up, on the cache the first step filled;
   * a 3-hour run at the default output rate, and the process's peak memory (RSS);
2. for this checkout: the same model through ``solve_ivp(method="RK45")`` with a plain-Python
   right-hand side: a subprocess with ``NUMBA_DISABLE_JIT=1`` runs the identical plant source
   uncompiled (the wave sum vectorised with numpy, as a Python implementation would do it),
   over the first ``--python-seconds`` of the run; the cost per simulated second is
   extrapolated to 600 s;
3. the cost of the motion-sensor, spool and controller options (issue 9), each alone and all
   together, on the 600 s run (best of 3 each, ratio to the default run).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from reference import BEFORE, ROOT, reference_tree

# Both snippets run against the source tree on sys.argv[1] and use only what the reference
# commit has too (ControllerGains(kp=...) for every run: the compiled types do not depend on
# the gains' values).
FIRST_RUN = r"""
import json, sys, time
sys.path.insert(0, sys.argv[1])
start = time.process_time()
from analysis import proportional_gain_6db
from hcctrl.config import load_config
from hcctrl.controller import ControllerGains
from sim import run_simulation
from sim.linearize import linearize_plant
imported = time.process_time()
short = {"sim.duration_s": 5.0, "sim.transient_s": 1.0, "sim.ramp_s": 1.0}
cfg = load_config(None).replace(**short)
gains = ControllerGains(kp=proportional_gain_6db(cfg))
regular = {"sea.kind": "regular", "vessel.motion": "prescribed"}
kinds = [{}, regular,
         {"sensor.delay_s": 0.1037, "sensor.noise_std_m": 0.05, "sensor.highpass_period_s": 60.0,
          "valve.spool_frequency_hz": 5.0},
         {**regular, "supply.loss_time_s": 2.0, "passive.enabled": False,
          "balance_valve.enabled": True},
         {"winch.speed_m_s": 1.0, "winch.stop_length_m": cfg.cable.length_m + 2.0}]
for overrides in kinds:
    run_simulation(cfg.replace(**overrides), gains)
run_simulation(cfg.replace(**{"sim.duration_s": 2.0}), gains, integrator="reference")
linearize_plant(cfg)
print(json.dumps({"import": imported - start, "runs": time.process_time() - imported}))
"""

SPEED = r"""
import json, resource, sys, time
sys.path.insert(0, sys.argv[1])
from analysis import proportional_gain_6db
from hcctrl.config import load_config
from hcctrl.controller import ControllerGains
from sim import run_simulation
cfg = load_config(None)
gains = ControllerGains(kp=proportional_gain_6db(cfg))
run_simulation(cfg.replace(**{"sim.duration_s": 70.0}), gains)  # cache load
def cpu(config):
    start = time.process_time()
    result = run_simulation(config, gains)
    return time.process_time() - start, result
short, r = min((cpu(cfg) for _ in range(3)), key=lambda pair: pair[0])
long, r_long = cpu(cfg.replace(**{"sim.duration_s": 10800.0}))
print(json.dumps({"600 s": short, "steps": r.steps, "step_s": r.step_s, "3 h": long,
                  "samples": int(r_long.time_s.size), "energy": r_long.energy_balance_error,
                  "rss_MB": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0}))
"""

PYTHON_RHS = """
import sys, time, numpy as np
from scipy.integrate import solve_ivp
from hcctrl.config import load_config
from hcctrl.controller import ControllerGains
from analysis import proportional_gain_6db
from hcctrl.vessel import crane_tip_motion
from sim.equilibrium import static_equilibrium
from sim.excitation import apply_ramp
from sim.layout import SIGNALS, STATES, initial_state, plant_parameters, tension_gains
from sim.plant import evaluate
cfg = load_config(None)
gains = ControllerGains(kp=proportional_gain_6db(cfg))
eq = static_equilibrium(cfg, gains)
# uncompiled, the records are read by attribute as numpy.record (recarray elements)
p = plant_parameters(cfg, gains, eq).view(np.recarray)[0]
tension = tension_gains(gains, None).view(np.recarray)[0]
tip = crane_tip_motion(cfg)
w, a, ph = tip.omega_rad_s, tip.amplitude_m, tip.phase_rad
state, rates, signals = STATES.zeros(), STATES.zeros(), SIGNALS.zeros()
x_rec, dx_rec, sig_rec = (r.view(np.recarray)[0] for r in (state, rates, signals))
calls = [0]
def fun(t, x):
    calls[0] += 1
    arg = w * t + ph  # the wave sum vectorised with numpy
    c, s = np.cos(arg), np.sin(arg)
    z, v, acc = apply_ramp(t, cfg.sim.ramp_s, (a @ c, -(a * w) @ s, -(a * w * w) @ c))
    STATES.floats(state)[:] = x
    evaluate(t, x_rec, p, tension, (z, v, acc), (z, v, acc), (0.0, 0.0, 0.0), dx_rec, sig_rec)
    return STATES.floats(rates).copy()
x0 = STATES.floats(initial_state(cfg, eq)).copy()
t_end = float(sys.argv[1])
start = time.perf_counter()
sol = solve_ivp(fun, (0.0, t_end), x0, method="RK45")
wall = time.perf_counter() - start
print(wall, calls[0], sol.success)
"""


def _measure(source: Path) -> dict[str, float]:
    """The first-run JIT on an empty numba cache, then the 600 s and 3-hour runs on the
    filled cache, of the source tree ``source`` (subprocesses)."""
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)

        def run(snippet: str) -> dict[str, float]:
            out = subprocess.run([sys.executable, "-c", snippet, str(source)], env=env,
                                 cwd=source, capture_output=True, text=True, check=True).stdout
            return json.loads(out.strip().splitlines()[-1])

        first = run(FIRST_RUN)
        return {"first run": first["runs"], "import": first["import"], **run(SPEED)}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reference", default=BEFORE,
                        help=f"git revision to compare with (default {BEFORE})")
    parser.add_argument("--python-seconds", type=float, default=20.0,
                        help="simulated seconds of the plain-Python RK45 baseline")
    args = parser.parse_args()

    with reference_tree(args.reference) as ref:
        before = _measure(ref)
    now = _measure(ROOT)
    print(f"| CPU time [s] | {args.reference} | this checkout | ratio | notes |")
    print("|---|---|---|---|---|")
    rows = (("first-run JIT, the report's run kinds", "first run",
             "fresh numba cache; imports excluded"),
            ("fixed-step RK4, 600 s irregular, 200 components", "600 s",
             f"{now['steps']:.0f} steps of {now['step_s'] * 1e3:.2f} ms, best of 3"),
            ("fixed-step RK4, 3 h irregular", "3 h",
             f"{now['samples']:.0f} output samples, energy error {now['energy']:.1e}"),
            ("peak RSS [MB] (3 h run)", "rss_MB", ""))
    for label, key, note in rows:
        print(f"| {label} | {before[key]:.2f} | {now[key]:.2f} | {now[key] / before[key]:.2f} | "
              f"{note} |")
    print()

    from analysis import proportional_gain_6db, resolve_controller
    from hcctrl.config import load_config
    from hcctrl.controller import ControllerGains
    from sim import run_simulation

    cfg = load_config(None)
    gains = ControllerGains(kp=proportional_gain_6db(cfg))
    run_simulation(cfg.replace(**{"sim.duration_s": 70.0}), gains)  # cache load
    fixed = min(run_simulation(cfg, gains).wall_time_s for _ in range(3))

    env = dict(os.environ, NUMBA_DISABLE_JIT="1")
    out = subprocess.run([sys.executable, "-c", PYTHON_RHS, str(args.python_seconds)], env=env,
                         capture_output=True, text=True, check=True).stdout.split()
    py_wall, py_calls = float(out[0]), int(out[1])
    py_600 = py_wall * 600.0 / args.python_seconds

    options = {"sensor delay 0.1 s": {"sensor.delay_s": 0.1},
               "sensor noise 0.05 m": {"sensor.noise_std_m": 0.05},
               "heave filter T_c = 60 s": {"sensor.highpass_period_s": 60.0},
               "spool 5 Hz": {"valve.spool_frequency_hz": 5.0},
               "feedforward + delay compensation": {"sensor.delay_s": 0.1,
                                                    "controller.velocity_feedforward": True,
                                                    "controller.delay_compensation": True}}
    options["all of the above"] = {k: v for o in options.values() for k, v in o.items()}
    option_walls = {}
    for name, overrides in options.items():
        option_cfg = cfg.replace(**overrides)
        option_gains = resolve_controller(option_cfg)  # K_v, and K_p at 6 dB with the spool
        option_walls[name] = min(run_simulation(option_cfg, option_gains).wall_time_s
                                 for _ in range(3))

    print("| run (this checkout) | wall [s] | notes |")
    print("|---|---|---|")
    print(f"| fixed-step RK4, 600 s irregular, 200 components | {fixed:.3f} | best of 3 |")
    print(f"| solve_ivp RK45, plain-Python RHS, 600 s (extrapolated) | {py_600:.1f} | "
          f"{args.python_seconds:g} s simulated in {py_wall:.2f} s, {py_calls} RHS calls, "
          f"{py_wall / py_calls * 1e6:.0f} us/call |")
    print(f"| speed-up | {py_600 / fixed:.0f}x | |")
    for name, wall in option_walls.items():
        print(f"| fixed-step RK4, 600 s irregular, {name} | {wall:.3f} | "
              f"{wall / fixed:.2f}x the default run, best of 3 |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
