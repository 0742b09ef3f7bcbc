"""One plotting convention (issue 16): every public ``*_plot`` draws on the axes it is given and
returns them, creating no figure; the one saver writes one file at the one resolution."""

from __future__ import annotations

import io
from functools import partial

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from PIL import Image  # noqa: E402

from hcctrl.plotting import FIGURE_DPI, new_figure, panels_or_new, save_figure  # noqa: E402


def _drawn_on_given(plot, data, shape=None, **kwargs):
    """``plot(*data)`` on the axes of a figure of its own: it returns those axes, and pyplot
    holds no new figure afterwards."""
    before = plt.get_fignums()
    fig = new_figure(8.0, 6.0)
    if shape is None:
        ax = fig.add_subplot()
        assert plot(*data, ax=ax, **kwargs) is ax
    else:
        given = fig.subplots(*shape, squeeze=False)
        drawn = plot(*data, axes=given, **kwargs)
        assert drawn.shape == shape and all(a is b for a, b in zip(drawn.flat, given.flat))
    assert plt.get_fignums() == before
    assert all(ax.has_data() for ax in fig.axes if ax.get_visible())
    return fig


# --- the saver ----------------------------------------------------------------------------------

def _figure() -> Figure:
    fig = new_figure(4.0, 3.0)
    ax = fig.add_subplot()
    ax.plot([0.0, 1.0, 2.0], [1.0, 0.0, 2.0], label="line")
    ax.set_title("title")
    ax.legend()
    return fig


def test_saver_writes_an_rgb_png_at_the_one_dpi(tmp_path):
    path = tmp_path / "f.png"
    save_figure(_figure(), path)
    with Image.open(path) as png:
        assert png.format == "PNG" and png.mode == "RGB"
        assert png.size == (4 * FIGURE_DPI, 3 * FIGURE_DPI)
        assert png.info["dpi"] == pytest.approx((FIGURE_DPI, FIGURE_DPI), abs=0.01)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f.png"]


def test_saver_png_has_the_pixels_savefig_writes():
    """Drawn once without savefig's layout pass: the same image (constrained layout settles in
    the first draw)."""
    ours, theirs = io.BytesIO(), io.BytesIO()
    save_figure(_figure(), ours)
    _figure().savefig(theirs, dpi=FIGURE_DPI, format="png")
    a = np.asarray(Image.open(ours).convert("RGB"), dtype=int)
    b = np.asarray(Image.open(theirs).convert("RGB"), dtype=int)
    assert a.shape == b.shape
    assert np.abs(a - b).max() <= 1


def test_saver_leaves_a_figure_its_canvas_and_resolution(tmp_path):
    fig = _figure()
    canvas, dpi = fig.canvas, fig.dpi
    save_figure(fig, tmp_path / "f.png")
    assert fig.canvas is canvas and fig.dpi == dpi
    agg = FigureCanvasAgg(fig)
    save_figure(fig, tmp_path / "g.png")
    assert fig.canvas is agg


def test_saver_writes_other_formats_by_suffix(tmp_path):
    save_figure(_figure(), tmp_path / "f.pdf")
    save_figure(_figure(), tmp_path / "f.svg")
    assert (tmp_path / "f.pdf").read_bytes().startswith(b"%PDF")
    assert b"<svg" in (tmp_path / "f.svg").read_bytes()[:400]


def test_panels_of_the_wrong_count_are_refused():
    fig = new_figure(4.0, 3.0)
    with pytest.raises(ValueError, match="3 given, this plot draws on 2 x 1"):
        panels_or_new(fig.subplots(1, 3), (2, 1), (4.0, 3.0))


def test_a_plot_without_axes_makes_one_pyplot_figure():
    from hcctrl.sea_plots import tip_heave_plot
    from hcctrl.tip_motion import TipMotion

    before = len(plt.get_fignums())
    tip = TipMotion(time_s=np.linspace(0.0, 10.0, 11), heave_m=np.zeros(11), description="")
    ax = tip_heave_plot(tip, duration_s=10.0, samples=11)
    try:
        assert len(plt.get_fignums()) == before + 1 and plt.gcf() is ax.figure
    finally:
        plt.close(ax.figure)


# --- the linear design (control.bode_plot / nyquist_plot) ----------------------------------------

@pytest.fixture(scope="module")
def design_report(baseline):
    from analysis.design import design

    return design(baseline)


def test_design_plots_draw_on_the_given_axes(design_report):
    from analysis.plots import (
        bode_plot,
        loop_bode_plot,
        nyquist_plot,
        resonance_plot,
        root_locus_plot,
    )

    _drawn_on_given(bode_plot, (design_report,), (2, 1))
    _drawn_on_given(nyquist_plot, (design_report,))
    _drawn_on_given(root_locus_plot, (design_report,))
    _drawn_on_given(resonance_plot, (design_report,))
    _drawn_on_given(loop_bode_plot, ({"P loop": design_report.loop},
                                     design_report.servo.omega_h_rad_s), (2, 1))


def test_root_locus_plot_marks_the_limit_gain_of_6_36_on_the_imaginary_axis(design_report):
    """control.root_locus_plot's loci pass through the marked closed-loop poles: at the
    stability limit K_p of (6.36) a pole pair sits on the imaginary axis, at the 6 dB gain
    (6.37) every pole is in the left half-plane; one legend entry per kind of line."""
    from analysis.plots import root_locus_plot

    ax = root_locus_plot(design_report)
    try:
        lines = {line.get_label(): line for line in ax.get_lines()}
        w_h = design_report.servo.omega_h_rad_s
        limit = next(v for k, v in lines.items() if k.startswith("stability limit (6.36)"))
        six_db = next(v for k, v in lines.items() if k.startswith("6 dB gain (6.37)"))
        assert np.min(np.abs(limit.get_xdata())) < 1e-6 * w_h
        assert np.max(six_db.get_xdata()) < 0.0
        loci = np.concatenate([line.get_xdata() + 1j * line.get_ydata()
                               for line in ax.get_lines() if line.get_color() == "C0"])
        for pole in six_db.get_xdata() + 1j * six_db.get_ydata():
            assert np.min(np.abs(loci - pole)) < 0.02 * w_h
        legend = [t.get_text() for t in ax.get_legend().get_texts()]
        assert legend[:2] == ["open-loop poles", "closed-loop poles over $K_p$"]
    finally:
        plt.close(ax.figure)


def test_bode_plot_marks_the_6_dB_gain_margin_of_6_37(design_report):
    """control.bode_plot's margin line on the magnitude axes reaches the P loop's magnitude at
    its phase crossover, -GM = -6 dB for K_p of (6.37)."""
    from analysis.plots import bode_plot

    loop = design_report.loop
    fig = new_figure(7.5, 7.0)
    mag, _ = bode_plot(design_report, fig.subplots(2, 1, squeeze=False))[:, 0]
    assert loop.gain_margin_dB == pytest.approx(6.02, abs=0.05)
    assert f"Gm = {loop.gain_margin_dB:.2f} dB" in mag.get_title()
    loop_line = next(ln for ln in mag.get_lines() if ln.get_label().startswith("P loop"))
    w, db = loop_line.get_data()
    assert np.interp(loop.phase_crossover_rad_s, w, db) == pytest.approx(
        -loop.gain_margin_dB, abs=0.05)


def test_design_figures_are_figures_of_their_own(design_report):
    from analysis.plots import FIGURES

    before = plt.get_fignums()
    for name, draw in FIGURES.items():
        fig = draw(design_report)
        assert isinstance(fig, Figure) and fig.axes, name
    assert plt.get_fignums() == before


@pytest.fixture(scope="module")
def robust(baseline):
    from analysis.robust import robust_design

    # the shorter length range of tests/test_analysis_robust.py keeps the set small
    return robust_design(baseline.replace(**{"uncertainty.cable_length_min_m": 100.0,
                                             "uncertainty.cable_length_max_m": 500.0}))


def test_robust_margins_plot_draws_on_the_given_axes(robust):
    from analysis.robust_plots import robust_margins_plot

    _drawn_on_given(robust_margins_plot, (robust,), (1, 2))


def test_linearization_plot_draws_both_systems_on_control_bode_plot(design_report):
    """fig. 6.7 on control.bode_plot: the drawn magnitudes are those of the two systems (here
    the (6.33) servo and a copy 10 % stiffer in gain, no plant run needed)."""
    import control as ct

    from hcctrl.app.linearization_check import OMEGA_GRID_RAD_S, LinearizationCheck, linearization_plot

    servo = design_report.servo_tfs.spool_to_piston
    check = LinearizationCheck(
        plant=ct.ss(1.1 * servo), reference=servo, omega_rad_s=OMEGA_GRID_RAD_S,
        omega_h_linearized_rad_s=1.0, omega_h_analysis_rad_s=1.0, zeta_h_linearized=0.1,
        zeta_h_analysis=0.1, magnitude_deviation_max_dB=20 * np.log10(1.1))
    fig = _drawn_on_given(linearization_plot, (check,), (2, 1))
    mag = fig.axes[0]
    for line, system in zip(mag.get_lines()[:2], (check.plant, check.reference)):
        w, db = line.get_data()
        expected = 20 * np.log10(ct.frequency_response(system, w).magnitude.ravel())
        np.testing.assert_allclose(db, expected, rtol=1e-9, atol=1e-9)


# --- the application's figures ------------------------------------------------------------------

@pytest.fixture(scope="module")
def lowering(baseline):
    from hcctrl.app.lowering import lowering_run

    return lowering_run(baseline.replace(**{"lowering.end_length_m": 150.0,
                                            "lowering.speed_m_s": 2.0,
                                            "sim.transient_s": 20.0}), "p-only")


def test_lowering_plots_draw_on_the_given_axes(lowering):
    from hcctrl.app.lowering_plots import (
        stroke_plot,
        tension_envelope_plot,
        window_attenuation_plot,
    )

    for plot in (tension_envelope_plot, window_attenuation_plot, stroke_plot):
        _drawn_on_given(plot, (lowering,))


def test_sweep_and_window_plots_draw_on_the_given_axes(baseline_sweep, baseline_hindcast,
                                                       baseline):
    from hcctrl.app.sweep import load_sweep
    from hcctrl.app.sweep.plots import (
        dynamic_amplification_plot,
        limiting_hs_plot,
        operability_map_plot,
        operability_map_shape,
        operability_panel_plot,
    )
    from hcctrl.app.window import hindcast_analysis, window_setup
    from hcctrl.app.window.plots import (
        waiting_time_plot,
        window_probability_plot,
        window_statistics_plot,
    )

    sweep = load_sweep(str(baseline_sweep))
    g = sweep.grid
    _drawn_on_given(operability_map_plot, (g, sweep.points, sweep.limits),
                    operability_map_shape(g))
    _drawn_on_given(operability_panel_plot, (g, sweep.points, sweep.limits, g.length_m[0]))
    _drawn_on_given(limiting_hs_plot, (sweep.limits,))
    _drawn_on_given(dynamic_amplification_plot, (g, sweep.points, 1.3, "reference"))
    analysis = hindcast_analysis(window_setup(str(baseline_sweep), sweep, baseline),
                                 str(baseline_hindcast))
    _drawn_on_given(window_probability_plot, (analysis.statistics,))
    _drawn_on_given(waiting_time_plot, (analysis.statistics,))
    _drawn_on_given(window_statistics_plot, (analysis,), (2, 1))


# --- the layout: every kind of figure the report draws, nothing clipped, nothing overlapping ----

def _report_figures(baseline, design_report, robust, lowering, sweep, hindcast):
    """name -> a function drawing the figure as the report (or its command) draws it: one per
    plotting function, at the report's sizes."""
    from analysis.plots import FIGURES, loop_bode_plot, tension_schedule_plot
    from analysis.robust_plots import robust_margins_plot
    from hcctrl.app.linearization_check import linearization_check, linearization_figure
    from hcctrl.app.report.assemble import configured_schedule
    from hcctrl.app.report.figures import new_figure as report_figure
    from hcctrl.app.report.lowering import FIGURES as LOWERING_FIGURES
    from hcctrl.app.runs import verification_run
    from hcctrl.app.sweep import load_sweep
    from hcctrl.app.sweep.plots import (
        dynamic_amplification_plot,
        limiting_hs_plot,
        operability_map_figure,
    )
    from hcctrl.app.window import hindcast_analysis, window_setup
    from hcctrl.app.window.plots import window_figure
    from hcctrl.sea_plots import heave_spectra_plot, tip_heave_plot
    from hcctrl.vessel import crane_tip_motion, tip_heave_spectrum
    from sim.plots import RUN_FIGURES

    def one_axes(plot, *data, size=(8.0, 4.2)):
        def draw():
            fig, ax = report_figure(*size)
            plot(*data, ax)
            return fig
        return draw

    def rows(plot, height):
        def draw():  # scheduled and fixed gains one above the other, as the report shows them
            fig = new_figure(8.0, 2 * height)
            for ax in fig.subplots(2, 1, sharex=True):
                plot(lowering, ax)
            return fig
        return draw

    run = verification_run(baseline.replace(**{"sim.duration_s": 60.0, "sim.transient_s": 10.0,
                                                "sim.ramp_s": 5.0})).result
    loops = {"P loop": design_report.loop}
    grid = load_sweep(str(sweep))
    analysis = hindcast_analysis(window_setup(str(sweep), grid, baseline), str(hindcast))
    figures = {
        "sea_spectra": one_axes(heave_spectra_plot, tip_heave_spectrum(baseline)),
        "tip_heave": one_axes(lambda tip, ax: tip_heave_plot(tip, 120.0, ax),
                              crane_tip_motion(baseline), size=(8.0, 3.6)),
        **{f"design_{name}": partial(draw, design_report) for name, draw in FIGURES.items()},
        "tension_schedule": lambda: tension_schedule_plot(configured_schedule(baseline)).figure,
        "linearization": lambda: linearization_figure(linearization_check(baseline)),
        "robust_margins": lambda: robust_margins_plot(robust)[0, 0].figure,
        "spool_bode": lambda: loop_bode_plot(loops, design_report.servo.omega_h_rad_s)[0, 0].figure,
        **{f"run_{name}": one_axes(plot, run, size=(8.0, 4.5)) for name, plot in RUN_FIGURES.items()},
        **{name: rows(plot, height) for name, (plot, _, height) in LOWERING_FIGURES.items()},
        "operability_map": lambda: operability_map_figure(grid.grid, grid.points, grid.limits),
        "limiting_hs": one_axes(limiting_hs_plot, grid.limits, size=(8.5, 4.5)),
        "dynamic_amplification": one_axes(
            lambda *a: dynamic_amplification_plot(*a[:-1], "reference", ax=a[-1]),
            grid.grid, grid.points, 1.3),
        "weather_windows": lambda: window_figure(analysis),
    }
    return figures


# one of each way the figures are laid out: a legend beside the axes (and equal axes), a
# wrapped title, two rows sharing x (a new figure's and pyplot's), two columns, a legend above
# with a suptitle, the constrained map with its colour bar and figure legend
REPRESENTATIVE = ("run_heave", "tip_heave", "design_nyquist", "design_bode", "spool_bode",
                  "robust_margins", "lowering_tension", "limiting_hs", "weather_windows",
                  "operability_map")


def _assert_laid_out(name, fig):
    """Drawn as saved: each axes' decorations (tick labels, axis labels, title, legend, texts
    on the data) and the figure's own texts lie inside the figure, and no two panels'
    decorations overlap (a twin axes shares its panel, a colour bar its neighbours')."""
    try:
        fig.set_dpi(FIGURE_DPI)
        canvas = FigureCanvasAgg(fig)
        canvas.draw()
        renderer = canvas.get_renderer()
        page = fig.bbox.padded(0.5)  # half a pixel of rounding
        panels = [ax for ax in fig.axes if ax.get_visible()]
        boxes = {ax: ax.get_tightbbox(renderer) for ax in panels}
        texts = [t for t in (fig._suptitle, *fig.legends, *fig.texts)
                 if t is not None and t.get_visible()]
        for artist in (*boxes.values(), *(t.get_window_extent(renderer) for t in texts)):
            assert (page.x0 <= artist.x0 and artist.x1 <= page.x1 and page.y0 <= artist.y0
                    and artist.y1 <= page.y1), (name, artist, fig.bbox)
        for k, a in enumerate(panels):
            for b in panels[k + 1:]:
                twins = a.get_position().bounds == b.get_position().bounds
                colorbar = hasattr(a, "_colorbar") or hasattr(b, "_colorbar")
                if not twins and not colorbar:
                    assert not boxes[a].overlaps(boxes[b]), (name, a, b)
    finally:
        plt.close(fig)


def test_report_figures_keep_their_text_inside_and_their_panels_apart(
        baseline, design_report, robust, lowering, baseline_sweep, baseline_hindcast):
    figures = _report_figures(baseline, design_report, robust, lowering, baseline_sweep,
                              baseline_hindcast)
    for name in REPRESENTATIVE:
        _assert_laid_out(name, figures[name]())


@pytest.mark.slow
def test_every_report_figure_keeps_its_text_inside_and_its_panels_apart(
        baseline, design_report, robust, lowering, baseline_sweep, baseline_hindcast):
    """The check above on every kind of figure the report draws (one per plotting function)."""
    figures = _report_figures(baseline, design_report, robust, lowering, baseline_sweep,
                              baseline_hindcast)
    assert len(figures) >= 20
    for name, draw in figures.items():
        _assert_laid_out(name, draw())
