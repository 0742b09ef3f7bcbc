"""Speed and memory of the nonlinear plant (not a test): prints the benchmark table.

    python benchmarks/bench_sim.py [--python-seconds 20]

1. fixed-step RK4 path: 600 s irregular baseline sea (500 m, P control at 6 dB, 200 wave
   components), after the JIT warm-up;
2. the same model through ``solve_ivp(method="RK45")`` with a plain-Python right-hand side: a
   subprocess with ``NUMBA_DISABLE_JIT=1`` runs the identical plant source uncompiled (the wave
   sum vectorised with numpy, as a Python implementation would do it), over the first
   ``--python-seconds`` of the run; the cost per simulated second is extrapolated to 600 s;
3. a 3-hour run at the default output rate: wall time and peak memory (RSS);
4. the cost of the motion-sensor, spool and controller options (issue 9), each alone and all
   together, on run 1 (best of 3 each, ratio to the default run).
"""

from __future__ import annotations

import argparse
import os
import resource
import subprocess
import sys
import time

SNIPPET = """
import sys, time, numpy as np
from scipy.integrate import solve_ivp
from hcctrl.config import load_config
from hcctrl.controller import ControllerGains
from analysis import proportional_gain_6db
from hcctrl.vessel import crane_tip_motion
from sim.excitation import apply_ramp
from sim.parameters import plant_parameters
from sim.plant import N_AUX, evaluate
from sim.run import initial_state
cfg = load_config(None)
gains = ControllerGains(kp=proportional_gain_6db(cfg))
p = plant_parameters(cfg, gains).as_array()
tip = crane_tip_motion(cfg)
w, a, ph = tip.omega_rad_s, tip.amplitude_m, tip.phase_rad
calls = [0]
def fun(t, x):
    calls[0] += 1
    arg = w * t + ph  # the wave sum vectorised with numpy
    c, s = np.cos(arg), np.sin(arg)
    z, v, acc = apply_ramp(t, cfg.sim.ramp_s, a @ c, -(a * w) @ s, -(a * w * w) @ c)
    dx = np.empty(x.size)
    evaluate(t, x, p, z, v, acc, (z, v, acc), (0.0, 0.0, 0.0), dx, np.empty(N_AUX))
    return dx
x0 = initial_state(cfg, gains)
t_end = float(sys.argv[1])
start = time.perf_counter()
sol = solve_ivp(fun, (0.0, t_end), x0, method="RK45")
wall = time.perf_counter() - start
print(wall, calls[0], sol.success)
"""


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--python-seconds", type=float, default=20.0,
                        help="simulated seconds of the plain-Python RK45 baseline")
    args = parser.parse_args()

    from analysis import proportional_gain_6db, resolve_controller
    from hcctrl.config import load_config
    from hcctrl.controller import ControllerGains
    from sim import run_simulation

    cfg = load_config(None)
    gains = ControllerGains(kp=proportional_gain_6db(cfg))
    run_simulation(cfg.replace(**{"sim.duration_s": 70.0}), gains)  # JIT warm-up / cache load
    walls = []
    for _ in range(3):
        r = run_simulation(cfg, gains)
        walls.append(r.wall_time_s)
    fixed = min(walls)
    steps = r.steps

    env = dict(os.environ, NUMBA_DISABLE_JIT="1")
    out = subprocess.run([sys.executable, "-c", SNIPPET, str(args.python_seconds)], env=env,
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

    long_cfg = cfg.replace(**{"sim.duration_s": 10800.0})
    start = time.perf_counter()
    long = run_simulation(long_cfg, gains)
    long_wall = time.perf_counter() - start
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0

    print("| run | wall [s] | notes |")
    print("|---|---|---|")
    print(f"| fixed-step RK4, 600 s irregular, 200 components | {fixed:.3f} | "
          f"{steps} steps of {r.step_s * 1e3:.2f} ms, best of 3 |")
    print(f"| solve_ivp RK45, plain-Python RHS, 600 s (extrapolated) | {py_600:.1f} | "
          f"{args.python_seconds:g} s simulated in {py_wall:.2f} s, {py_calls} RHS calls, "
          f"{py_wall / py_calls * 1e6:.0f} us/call |")
    print(f"| speed-up | {py_600 / fixed:.0f}x | |")
    print(f"| fixed-step RK4, 3 h irregular | {long_wall:.2f} | peak RSS {peak_mb:.0f} MB, "
          f"{long.time_s.size} output samples, energy error {long.energy_balance_error:.1e} |")
    for name, wall in option_walls.items():
        print(f"| fixed-step RK4, 600 s irregular, {name} | {wall:.3f} | "
              f"{wall / fixed:.2f}x the default run, best of 3 |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
