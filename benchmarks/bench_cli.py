"""Start-up of the command line (issue 15: "the command line answers at once"): this checkout
against a reference commit, one run.

    python benchmarks/bench_cli.py [--reference REV] [--repeat N]

Times whole commands as a user waits for them, start-up included (best of ``--repeat``, wall
time of the subprocess): ``hcctrl --help``, ``hcctrl config``, ``hcctrl design``, and
``hcctrl window`` on a tiny sweep and hindcast made once (the reference runs ``window`` only
where it has the command). The reference (default :data:`reference.BEFORE`, main before
issues 14-17) is checked out by :func:`reference.reference_tree` and run by the same code with
its folder first on ``sys.path``; the two trees alternate, so that the load of a shared
machine falls on both.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

from reference import BEFORE, CLI, ROOT, command_seconds, reference_tree


def _window_inputs(folder: Path) -> list[str]:
    """A 2 x 2 sweep of 12 s runs at 500 m (this checkout) and a 60-day hourly hindcast."""
    sweep = folder / "sweep"
    subprocess.run([sys.executable, "-c", CLI, str(ROOT), "sweep", "--hs", "1,2", "--tp", "6,8",
                    "--length", "500", "--gains", "configured", "--set", "sim.duration_s=12",
                    "--set", "sim.transient_s=6", "--set", "sim.ramp_s=3", "--set",
                    "controller.static_force_estimate=load-mass", "--out", str(sweep)],
                   cwd=ROOT, check=True, capture_output=True)
    rows = ["time,hs_m,tp_s"] + [f"2023-03-{1 + k // 24:02d}T{k % 24:02d}:00,0.5,7"
                                 for k in range(30 * 24)]
    hindcast = folder / "hindcast.csv"
    hindcast.write_text("\n".join(rows) + "\n")
    return ["window", "--sweep", str(sweep), "--hindcast", str(hindcast), "--json"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reference", default=BEFORE,
                        help=f"git revision to compare with (default {BEFORE})")
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    with reference_tree(args.reference) as ref, tempfile.TemporaryDirectory() as tmp:
        commands = {"hcctrl --help": ["--help"], "hcctrl config": ["config"],
                    "hcctrl design": ["design"], "hcctrl window": _window_inputs(Path(tmp))}
        trees = ((args.reference, ref), ("this checkout", ROOT))
        times = {name: {key: [] for key in commands} for name, _ in trees}
        for _ in range(args.repeat):
            for name, source in trees:
                for key, argv in commands.items():
                    times[name][key].append(command_seconds(source, argv))
    best = {name: {key: min(t) for key, t in rows.items()} for name, rows in times.items()}
    names = list(best)  # min over a failed command's nan is nan
    print(f"{'wall [s], best of ' + str(args.repeat):<24s} "
          + " ".join(f"{n:>14s}" for n in names) + f" {'ratio':>8s}")
    for key in commands:
        a, b = best[names[0]][key], best[names[1]][key]
        print(f"{key:<24s} {a:>14.3f} {b:>14.3f} {a / b:>7.1f}x")
    print("(nan: the command failed or does not exist in that tree)")


if __name__ == "__main__":
    main()
