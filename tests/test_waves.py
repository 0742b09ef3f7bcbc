"""Regular waves (2.1) and irregular realisations (2.9)-(2.11)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hcctrl.sea_state import summarize_spectrum
from hcctrl.spectra import Jonswap, ModifiedPiersonMoskowitz
from hcctrl.waves import irregular_wave, regular_wave

MPM = ModifiedPiersonMoskowitz(2.5, 6.0)


def test_regular_wave_is_a_cosine_2_1():
    wave = regular_wave(1.25, 6.0, 0.4)
    t = np.linspace(0.0, 30.0, 301)
    np.testing.assert_allclose(wave.elevation(t), 1.25 * np.cos(2 * math.pi * t / 6.0 + 0.4))


def test_frequencies_drawn_inside_their_bins_and_amplitudes_2_10():
    wave = irregular_wave(MPM, 0.2, 5.0, 200, seed=3)
    dw = (5.0 - 0.2) / 200
    centres = 0.2 + (np.arange(200) + 0.5) * dw
    assert wave.bin_width_rad_s == pytest.approx(dw)
    assert np.all(np.abs(wave.omega_rad_s - centres) <= dw / 2)
    assert not np.allclose(wave.omega_rad_s, centres)  # really drawn, not the bin centres
    np.testing.assert_allclose(wave.amplitude_m, np.sqrt(2 * MPM.density(wave.omega_rad_s) * dw))
    assert np.all((wave.phase_rad >= 0) & (wave.phase_rad < 2 * math.pi))


def test_sample_variance_of_a_long_realisation_matches_m0():
    """(2.2): var(zeta) = m0. A 3 h record at 0.5 s: the sampling error is well below 3 %."""
    wave = irregular_wave(MPM, 0.2, 5.0, 200, seed=11)
    t = np.arange(0.0, 3 * 3600.0, 0.5)
    zeta = wave.elevation(t)
    m0 = summarize_spectrum(MPM).m0
    assert np.var(zeta) == pytest.approx(m0, rel=0.03)
    assert abs(np.mean(zeta)) < 0.02 * math.sqrt(m0)
    assert 4 * np.std(zeta) == pytest.approx(2.5, rel=0.02)  # (2.5)


def test_same_seed_reproduces_exactly_different_seed_differs():
    t = np.linspace(0.0, 200.0, 401)
    a = irregular_wave(Jonswap(3.0, 8.0), 0.2, 4.0, 150, seed=7)
    b = irregular_wave(Jonswap(3.0, 8.0), 0.2, 4.0, 150, seed=7)
    c = irregular_wave(Jonswap(3.0, 8.0), 0.2, 4.0, 150, seed=8)
    np.testing.assert_array_equal(a.elevation(t), b.elevation(t))
    assert not np.allclose(a.elevation(t), c.elevation(t))


def test_component_variance_is_the_band_integral():
    """sum a_n^2/2 = sum S(w*) dw -> the integral of S over the band for many components."""
    wave = irregular_wave(MPM, 0.2, 5.0, 5000, seed=1)
    assert wave.variance_m2 == pytest.approx(summarize_spectrum(MPM).m0, rel=2e-3)
