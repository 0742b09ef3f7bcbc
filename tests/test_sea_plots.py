"""Sea-state figures draw what the compute layer returns."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import numpy as np  # noqa: E402

from hcctrl.config import load_config  # noqa: E402
from hcctrl.sea_plots import heave_spectra_plot, tip_heave_plot  # noqa: E402
from hcctrl.vessel import crane_tip_motion, tip_heave_spectrum  # noqa: E402


def test_spectra_plot_draws_wave_and_tip_spectra_3_10():
    spec = tip_heave_spectrum(load_config())
    ax = heave_spectra_plot(spec)
    lines = ax.get_lines()
    assert len(lines) == 2
    np.testing.assert_array_equal(lines[1].get_ydata(), spec.tip_m2s_per_rad)
    assert "ω" in ax.get_xlabel()


def test_tip_heave_plot_shows_the_realisation_3_11():
    tip = crane_tip_motion(load_config())
    ax = tip_heave_plot(tip, duration_s=60.0, samples=601)
    x, y = ax.get_lines()[0].get_data()
    np.testing.assert_allclose(y, tip.heave(x))
    assert x[-1] == 60.0
