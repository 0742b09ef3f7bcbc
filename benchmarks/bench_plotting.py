"""Cost of the figure files: drawing, layout and saving.

    python benchmarks/bench_plotting.py [--repeat N]

Two comparisons, in CPU time (the machine is shared), best of ``--repeat``, PNGs at
:data:`hcctrl.plotting.FIGURE_DPI` into memory:

* issue 16, one saver: ``savefig`` against :func:`hcctrl.plotting.save_figure` on the four
  design figures of the baseline, each drawn fresh for every repeat, only the saving timed;
* issue 15, cheap figures: a verification run's seven figures as the report draws them
  (:data:`sim.plots.RUN_FIGURES` and the heave excerpt) and the design figures, each built,
  laid out, drawn and saved, with the layout and PNG level before issue 15 (constrained
  layout, zlib level 6) and now (:class:`hcctrl.margin_layout.MarginLayout`, level
  :data:`hcctrl.plotting.PNG_COMPRESS_LEVEL`).

Prints the times and their ratios.
"""

from __future__ import annotations

import argparse
import io
import time
from contextlib import contextmanager
from typing import Callable, Iterator

import matplotlib

matplotlib.use("Agg")

from matplotlib.figure import Figure  # noqa: E402
from matplotlib.layout_engine import ConstrainedLayoutEngine  # noqa: E402

from analysis.design import design  # noqa: E402
from analysis.plots import FIGURES  # noqa: E402
from hcctrl import load_config, plotting  # noqa: E402
from hcctrl.app.runs import verification_run  # noqa: E402
from hcctrl.plotting import FIGURE_DPI, new_figure, save_figure  # noqa: E402
from sim.plots import RUN_FIGURES, heave_plot  # noqa: E402

BEFORE_PNG_COMPRESS_LEVEL = 6  # Pillow's default, the level before issue 15


@contextmanager
def before_issue_15() -> Iterator[None]:
    """New figures with constrained layout, PNGs at zlib level 6, as before issue 15."""
    layout, level = plotting.margin_layout, plotting.PNG_COMPRESS_LEVEL
    plotting.margin_layout = ConstrainedLayoutEngine
    plotting.PNG_COMPRESS_LEVEL = BEFORE_PNG_COMPRESS_LEVEL
    try:
        yield
    finally:
        plotting.margin_layout, plotting.PNG_COMPRESS_LEVEL = layout, level


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    repeat = parser.parse_args().repeat
    config = load_config()
    report = design(config)

    def best_saving(save: Callable[[Figure], None]) -> float:
        times = []
        for _ in range(repeat):
            figures = [draw(report) for draw in FIGURES.values()]
            start = time.process_time()
            for fig in figures:
                save(fig)
            times.append(time.process_time() - start)
        return min(times)

    savefig = best_saving(lambda f: f.savefig(io.BytesIO(), dpi=FIGURE_DPI, format="png"))
    ours = best_saving(lambda f: save_figure(f, io.BytesIO()))
    print(f"{len(FIGURES)} design figures, saving: savefig {savefig:.3f} s CPU, save_figure "
          f"{ours:.3f} s CPU, ratio {ours / savefig:.2f}")

    result = verification_run(config.replace(**{"sea.kind": "irregular"})).result

    def run_figure(plot: Callable) -> Callable[[], Figure]:
        def draw() -> Figure:
            fig = new_figure(8.0, 4.5)
            plot(result, fig.add_subplot())
            return fig
        return draw

    def excerpt() -> Figure:
        fig = new_figure(8.0, 3.6)
        ax = heave_plot(result, fig.add_subplot())
        ax.set_xlim(float(result.time_s[-1]) - 60.0, float(result.time_s[-1]))
        return fig

    builders = {"run": [*(run_figure(p) for p in RUN_FIGURES.values()), excerpt],
                "design": [lambda draw=draw: draw(report) for draw in FIGURES.values()]}

    def best_whole(draws: list[Callable[[], Figure]]) -> float:
        times = []
        for _ in range(repeat):
            start = time.process_time()
            for draw in draws:
                save_figure(draw(), io.BytesIO())
            times.append(time.process_time() - start)
        return min(times)

    for name, draws in builders.items():
        now = best_whole(draws)
        with before_issue_15():
            before = best_whole(draws)
        print(f"{len(draws)} {name} figures, built + laid out + drawn + saved: before issue 15 "
              f"{before:.3f} s CPU, now {now:.3f} s CPU, ratio {now / before:.2f}")


if __name__ == "__main__":
    main()
