"""Figures a reader can read: titles inside the figure (wrapped when long), time-plot legends
off the data."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import pytest  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from hcctrl import load_config  # noqa: E402
from hcctrl.app.runs import verification_run  # noqa: E402
from hcctrl.plotting import new_figure  # noqa: E402
from hcctrl.sea_plots import tip_heave_plot  # noqa: E402
from hcctrl.vessel import crane_tip_motion  # noqa: E402
from sim.plots import cable_force_plot, heave_plot, pressures_plot, supply_pressure_plot  # noqa: E402


def _figure(height: float = 3.6) -> tuple[Figure, object]:
    fig = new_figure(8.0, height)  # as the report draws them
    FigureCanvasAgg(fig)  # a renderer to measure with
    return fig, fig.add_subplot()


def test_long_tip_heave_title_stays_inside_the_figure():
    tip = crane_tip_motion(load_config())
    assert len(tip.description) > 80  # longer than one line of an 8-inch figure
    fig, ax = _figure()
    tip_heave_plot(tip, duration_s=60.0, ax=ax)
    renderer = fig.canvas.get_renderer()
    fig.draw(renderer)
    title = ax.title.get_window_extent(renderer)
    page = fig.bbox
    assert page.x0 <= title.x0 and title.x1 <= page.x1
    assert page.y0 <= title.y0 and title.y1 <= page.y1


@pytest.fixture(scope="module")
def short_run():
    return verification_run(load_config(overrides=["sim.duration_s=20", "sim.transient_s=5",
                                                   "sim.ramp_s=2"])).result


@pytest.mark.parametrize("plot", [heave_plot, cable_force_plot, pressures_plot,
                                  supply_pressure_plot])
def test_time_plot_legend_is_off_the_data(short_run, plot):
    fig, ax = _figure(4.5)
    plot(short_run, ax)
    renderer = fig.canvas.get_renderer()
    fig.draw(renderer)
    legend = ax.get_legend().get_window_extent(renderer)
    data = ax.get_window_extent(renderer)
    assert legend.x0 >= data.x1 or legend.y1 <= data.y0  # beside or below the axes
    assert fig.bbox.x0 <= legend.x0 and legend.x1 <= fig.bbox.x1  # and inside the figure


def test_stacked_lowering_panels_label_their_shared_length_axis_once(monkeypatch):
    """The report's lowering figures stack one panel per gains mode on a shared length axis
    (tick labels under the last panel only): the axis label is there too, not under a panel
    whose ticks are hidden."""
    from hcctrl.app.report import lowering

    def plot(run, ax):  # draws as the lowering plots do: each labels its own length axis
        ax.plot([0.0, 1.0], [0.0, 1.0])
        ax.set_xlabel("cable length L [m]")
        ax.set_ylabel(run)

    class Drawn:  # a figure folder that hands back the figure instead of writing it
        def save(self, name, draw, caption):
            return draw()

    monkeypatch.setitem(lowering.FIGURES, "lowering_tension", (plot, "caption", 3.0))
    fig = lowering.lowering_figure(Drawn(), "lowering_tension", "scheduled", "fixed")
    assert [ax.get_ylabel() for ax in fig.axes] == ["scheduled", "fixed"]
    assert [ax.get_xlabel() for ax in fig.axes] == ["", "cable length L [m]"]
