"""Cost of judging a run (issue 16: one judge): this checkout against a reference commit.

    python benchmarks/bench_judge.py [--reference REV] [--repeat N]

Each checkout runs the same two baseline runs with its own plant -- a 600 s irregular-sea
verification run and the report's 50 -> 3000 m lowering at 0.5 m/s (5910 s, 59 windows of
50 m) -- and then times, in-process and best of ``--repeat``, only the judging:
``sim.metrics.compute_metrics`` of the run and ``sim.windows.length_windows`` of the lowering,
beside the plant's own time for scale. The reference (default ``main``) is checked out with
``git archive`` into a temporary folder and measured by the same code in a subprocess with that
folder first on ``sys.path`` (its plant compiles there once, about a minute), so both columns
come from the same machine state.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

from reference import ROOT, reference_tree

IN_PROCESS = r"""
import json, sys, time
sys.path.insert(0, sys.argv[1])
from hcctrl.app.lowering import lowering_run
from hcctrl.app.runs import verification_run
from hcctrl.config import load_config
from sim.metrics import compute_metrics
from sim.windows import length_windows
config = load_config()
def best(f, n):
    times = []
    for _ in range(n):
        t = time.perf_counter(); f(); times.append(time.perf_counter() - t)
    return min(times)
n = int(sys.argv[2])
verification_run(config.replace(**{"sim.duration_s": 2.0, "sim.transient_s": 1.0,
                                   "sim.ramp_s": 0.5}))  # compile (or load) the plant first
run = verification_run(config)
low = lowering_run(config, "scheduled")
print(json.dumps({
    "plant, 600 s run": run.result.wall_time_s,
    "compute_metrics, 600 s run": best(lambda: compute_metrics(run.result), n),
    "plant, 5910 s lowering": low.result.wall_time_s,
    "length_windows, 59 windows": best(lambda: length_windows(low.result, 50.0), n)}))
"""


def _in_process(source: Path, repeat: int) -> dict[str, float]:
    out = subprocess.run([sys.executable, "-c", IN_PROCESS, str(source), str(repeat)],
                         check=True, capture_output=True, text=True, cwd=source).stdout
    return json.loads(out.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reference", default="main",
                        help="git revision to compare with (default main)")
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    with reference_tree(args.reference) as ref:
        rows = {name: _in_process(source, args.repeat)
                for name, source in ((args.reference, ref), ("this checkout", ROOT))}
    names = list(rows)
    print(f"{'[s]':<32s} " + " ".join(f"{n:>14s}" for n in names) + f" {'ratio':>8s}")
    for key in rows[names[0]]:
        a, b = rows[names[0]][key], rows[names[1]][key]
        print(f"{key:<32s} {a:>14.4f} {b:>14.4f} {a / b:>7.2f}x")


if __name__ == "__main__":
    main()
