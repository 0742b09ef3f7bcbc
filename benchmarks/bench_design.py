"""Speed of the linear design (issue 14): this checkout against a reference commit, one run.

    python benchmarks/bench_design.py [--reference REV]

Measures, in-process (imports excluded, best of ``--repeat``): the linear design of the
baseline (``analysis.design.design``), the design with its 9-length tension schedule, and the
robust design; and the whole commands ``hcctrl design --schedule`` and ``hcctrl design
--robust`` (start-up included). The reference (default :data:`BEFORE`, main before issues
14-17) is checked out with ``git
archive`` into a temporary folder and measured by the same code in a subprocess with that
folder first on ``sys.path`` (:mod:`reference`), so both columns come from the same machine state.
"""

from __future__ import annotations

import argparse

from reference import BEFORE, BEST_OF, ROOT, command_seconds, measured_in, reference_tree

IN_PROCESS = BEST_OF + r"""
import json, sys, time
sys.path.insert(0, sys.argv[1])
from hcctrl.config import load_config
from analysis.design import design
from analysis.robust import robust_design
from analysis.tension_feedback import tension_gain_schedule
config = load_config()
def with_schedule():
    d = design(config)
    tension_gain_schedule(config, d.servo, d.gains.kp)
n = int(sys.argv[2])
print(json.dumps({"design": best(lambda: design(config), n),
                  "design + schedule": best(with_schedule, n),
                  "robust": best(lambda: robust_design(config), 1)}))
"""


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reference", default=BEFORE,
                        help=f"git revision to compare with (default {BEFORE})")
    parser.add_argument("--repeat", type=int, default=2)
    args = parser.parse_args()
    with reference_tree(args.reference) as ref:
        rows = {}
        for name, source in ((args.reference, ref), ("this checkout", ROOT)):
            timing = measured_in(source, IN_PROCESS, str(args.repeat))
            timing["hcctrl design --schedule (command)"] = command_seconds(
                source, ["design", "--schedule", "--json"])
            timing["hcctrl design --robust (command)"] = command_seconds(
                source, ["design", "--robust", "--json"])
            rows[name] = timing
    names = list(rows)
    print(f"{'[s]':<40s} " + " ".join(f"{n:>14s}" for n in names) + f" {'ratio':>8s}")
    for key in rows[names[0]]:
        a, b = rows[names[0]][key], rows[names[1]][key]
        print(f"{key:<40s} {a:>14.2f} {b:>14.2f} {a / b:>7.1f}x")


if __name__ == "__main__":
    main()
