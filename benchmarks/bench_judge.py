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

from reference import BEST_OF, ROOT, measured_in, reference_tree

IN_PROCESS = BEST_OF + r"""
import json, sys, time
sys.path.insert(0, sys.argv[1])
from hcctrl.app.lowering import lowering_run
from hcctrl.app.runs import verification_run
from hcctrl.config import load_config
from sim.metrics import compute_metrics
from sim.windows import length_windows
config = load_config()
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


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reference", default="main",
                        help="git revision to compare with (default main)")
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    with reference_tree(args.reference) as ref:
        rows = {name: measured_in(source, IN_PROCESS, str(args.repeat))
                for name, source in ((args.reference, ref), ("this checkout", ROOT))}
    names = list(rows)
    print(f"{'[s]':<32s} " + " ".join(f"{n:>14s}" for n in names) + f" {'ratio':>8s}")
    for key in rows[names[0]]:
        a, b = rows[names[0]][key], rows[names[1]][key]
        print(f"{key:<32s} {a:>14.4f} {b:>14.4f} {a / b:>7.2f}x")


if __name__ == "__main__":
    main()
