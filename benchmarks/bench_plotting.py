"""Cost of writing a figure file (issue 16: one saver): ``savefig`` against
:func:`hcctrl.plotting.save_figure`, on the four design figures of the baseline.

    python benchmarks/bench_plotting.py [--repeat N]

Both write PNGs at :data:`hcctrl.plotting.FIGURE_DPI` into memory; each figure is drawn fresh
for every repeat (a drawn figure saves faster) and only the saving is timed, in CPU time (the
machine is shared), best of ``--repeat``. Prints the two times and their ratio.
"""

from __future__ import annotations

import argparse
import io
import time

import matplotlib

matplotlib.use("Agg")

from analysis.design import design  # noqa: E402
from analysis.plots import FIGURES  # noqa: E402
from hcctrl import load_config  # noqa: E402
from hcctrl.plotting import FIGURE_DPI, save_figure  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    repeat = parser.parse_args().repeat
    report = design(load_config())

    def best(save) -> float:
        times = []
        for _ in range(repeat):
            figures = [draw(report) for draw in FIGURES.values()]
            start = time.process_time()
            for fig in figures:
                save(fig)
            times.append(time.process_time() - start)
        return min(times)

    savefig = best(lambda f: f.savefig(io.BytesIO(), dpi=FIGURE_DPI, format="png"))
    ours = best(lambda f: save_figure(f, io.BytesIO()))
    print(f"{len(FIGURES)} design figures: savefig {savefig:.3f} s CPU, save_figure "
          f"{ours:.3f} s CPU, ratio {ours / savefig:.2f}")


if __name__ == "__main__":
    main()
