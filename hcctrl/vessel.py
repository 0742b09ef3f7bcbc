"""Crane-tip heave from the sea state and the vessel (thesis chapter 3 and its "further work").

The crane tip at (x, y) in the vessel frame moves z = xi3 + y phi - x theta (:mod:`hcctrl.rao`), so its
transfer function from the wave elevation at the origin is H_tip = H3 + y H4 - x H5, its
spectrum S_tip = |H_tip|^2 S (3.10) and its realisation (3.11)
z(t) = sum |H_tip(w*)| a_n cos(w* t + eps_n + arg H_tip(w*)).

Public functions:

* :func:`crane_tip_motion` -> :class:`hcctrl.tip_motion.TipMotion`, what the nonlinear plant
  consumes, honouring ``sea.kind`` and ``vessel.motion``;
* :func:`tip_heave_spectrum` -> :class:`TipHeaveSpectrum`, S_tip(w) for the linear analysis;
* :func:`rao_from_config`, :func:`tip_transfer_function`.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.integrate import trapezoid
from scipy.signal import welch

from hcctrl.config import Config
from hcctrl.errors import ConfigError
from hcctrl.motion_log import MotionLog, read_motion_log
from hcctrl.rao import RAO
from hcctrl.rao_closed_form import JensenMansourOlsenRAO
from hcctrl.rao_io import read_rao_file
from hcctrl.spectra import spectrum_from_config
from hcctrl.tip_motion import TipMotion
from hcctrl.waves import WaveComponents, irregular_wave, regular_wave

SPECTRUM_POINTS = 2001  # default grid of tip_heave_spectrum over the realisation band
WELCH_SEGMENT_S = 200.0  # Welch segment length for logs: resolution 2 pi/200 = 0.03 rad/s


def rao_from_config(config: Config) -> RAO:
    """The configured vessel RAO: the closed form, or the table at ``vessel.rao``.

    Parameters
    ----------
    config : Config

    Returns
    -------
    RAO
        :class:`hcctrl.rao_closed_form.JensenMansourOlsenRAO` for ``"closed-form"`` (built
        from ``vessel.length_m``, ``beam_m``, ``draft_m``, ``block_coefficient``), else an
        :class:`hcctrl.rao.RAOTable` read by :func:`hcctrl.rao_io.read_rao_file`, interpolated
        as ``vessel.rao_interpolation`` says; a table whose phase turns by more than
        :data:`hcctrl.rao.PHASE_STEP_WARN_DEG` between rows gives an
        :class:`hcctrl.rao.RAOPhaseStepWarning`.
    """
    v = config.vessel
    if v.rao == "closed-form":
        return JensenMansourOlsenRAO(length_m=v.length_m, beam_m=v.beam_m, draft_m=v.draft_m,
                                     block_coefficient=v.block_coefficient)
    table = dataclasses.replace(read_rao_file(v.rao, wamit_length_m=v.wamit_length_m,
                                              wamit_iperout=v.wamit_iperout),
                                interpolation=v.rao_interpolation)
    table.warn_coarse_phase()
    return table


def tip_transfer_function(config: Config, omega_rad_s: np.ndarray | float) -> np.ndarray:
    """Crane-tip heave per unit wave amplitude H_tip = H3 + y H4 - x H5 [m/m] (complex).

    Parameters
    ----------
    config : Config
        Uses ``[vessel]`` (the RAO), ``crane_tip.x_m``, ``crane_tip.y_m``, ``sea.heading_deg``.
    omega_rad_s : ndarray or float
        Wave frequencies [rad/s].

    Returns
    -------
    ndarray of complex
    """
    rao = rao_from_config(config).evaluate(omega_rad_s, config.sea.heading_deg)
    return rao.at_point(config.crane_tip.x_m, config.crane_tip.y_m)


def sea_components(config: Config) -> WaveComponents:
    """The configured wave realisation at the origin: regular (2.1) or irregular (2.11).

    Regular: one component of ``sea.amplitude_m`` at ``sea.period_s``, phase 0. Irregular:
    ``sea.components`` components of ``sea.spectrum`` in [``sea.omega_min_rad_s``,
    ``sea.omega_max_rad_s``], seed ``sea.seed`` (:func:`hcctrl.waves.irregular_wave`).
    """
    sea = config.sea
    if sea.kind == "regular":
        return regular_wave(sea.amplitude_m, sea.period_s)
    return irregular_wave(spectrum_from_config(sea), sea.omega_min_rad_s, sea.omega_max_rad_s,
                          sea.components, sea.seed)


def _motion_log(config: Config) -> MotionLog:
    log = read_motion_log(config.vessel.file)
    # The tolerance forgives the last bit of a time column written in decimal (0.1 ... 600.1).
    if log.duration_s < config.sim.duration_s * (1.0 - 1e-9):
        raise ConfigError("vessel.file", config.vessel.file,
                          f"expected a log at least sim.duration_s = {config.sim.duration_s:g} s "
                          f"long (it has {log.duration_s:g} s)")
    return log


def crane_tip_motion(config: Config) -> TipMotion:
    """Crane-tip heave for the configured run (z up, earth-fixed).

    * ``vessel.motion = "rao"``: the sea realisation of :func:`sea_components` through the
      RAO at the tip, (3.11): amplitude |H_tip(w_n)| a_n, phase eps_n + arg H_tip(w_n);
    * ``"prescribed"``: one component of ``vessel.heave_amplitude_m`` at ``sea.period_s``,
      phase 0 (the sea state is not used);
    * ``"file"``: the logged motion at the tip, heave + y roll - x pitch, as a sampled series
      (the log must cover ``sim.duration_s``).

    Parameters
    ----------
    config : Config

    Returns
    -------
    TipMotion

    Raises
    ------
    ConfigError
        An RAO table that does not cover the requested frequencies or heading, or a bad log.
    """
    v, tip = config.vessel, config.crane_tip
    if v.motion == "prescribed":
        wave = regular_wave(v.heave_amplitude_m, config.sea.period_s)
        return TipMotion(omega_rad_s=wave.omega_rad_s, amplitude_m=wave.amplitude_m,
                         phase_rad=wave.phase_rad,
                         description=f"prescribed regular heave {v.heave_amplitude_m:g} m at "
                                     f"T = {config.sea.period_s:g} s")
    if v.motion == "file":
        log = _motion_log(config)
        return TipMotion(time_s=log.time_s, heave_m=log.at_point(tip.x_m, tip.y_m),
                         description=f"motion log {Path(v.file).name} at the crane tip "
                                     f"({tip.x_m:g}, {tip.y_m:g}) m")
    wave = sea_components(config)
    h = tip_transfer_function(config, wave.omega_rad_s)
    sea = config.sea
    what = (f"regular wave {sea.amplitude_m:g} m, T = {sea.period_s:g} s" if sea.kind == "regular"
            else f"irregular {sea.spectrum} sea H_s = {sea.hs_m:g} m, {sea.components} "
                 f"components, seed {sea.seed}")
    return TipMotion(omega_rad_s=wave.omega_rad_s, amplitude_m=np.abs(h) * wave.amplitude_m,
                     phase_rad=wave.phase_rad + np.angle(h),                     # (3.11)
                     description=f"{what} through the {v.rao} RAO at the crane tip "
                                 f"({tip.x_m:g}, {tip.y_m:g}) m, heading {sea.heading_deg:g} deg")


@dataclass(frozen=True, eq=False)
class TipHeaveSpectrum:
    """Spectrum of the crane-tip heave S_tip(w) = |H_tip(w)|^2 S(w) (3.10).

    Attributes
    ----------
    omega_rad_s : ndarray
        Angular frequencies [rad/s].
    wave_m2s_per_rad : ndarray or None
        Wave spectrum S(w) [m^2 s/rad] (None for a motion log).
    tip_m2s_per_rad : ndarray
        Crane-tip heave spectrum S_tip(w) [m^2 s/rad].
    """

    omega_rad_s: np.ndarray
    wave_m2s_per_rad: np.ndarray | None
    tip_m2s_per_rad: np.ndarray

    @property
    def variance_m2(self) -> float:
        """m0 of the tip heave, the integral of S_tip over the grid [m^2] (trapezoidal rule,
        which keeps the variance of a Welch estimate exactly)."""
        return float(trapezoid(self.tip_m2s_per_rad, x=self.omega_rad_s))

    @property
    def std_m(self) -> float:
        """Standard deviation of the tip heave [m]."""
        return math.sqrt(self.variance_m2)


def tip_heave_spectrum(config: Config, omega_rad_s: np.ndarray | None = None) -> TipHeaveSpectrum:
    """Crane-tip heave spectrum of the configured irregular sea and vessel.

    ``vessel.motion = "rao"``: |H_tip|^2 S(w) (3.10) of ``sea.spectrum`` (whatever
    ``sea.kind``), by default on ``SPECTRUM_POINTS`` points over the realisation band
    [``sea.omega_min_rad_s``, ``sea.omega_max_rad_s``], the band the simulations contain.
    ``"file"``: estimated from the log at the tip by Welch's method (``scipy.signal.welch``,
    Hann segments of ``WELCH_SEGMENT_S`` or the whole log if shorter, converted to rad/s);
    ``omega_rad_s`` is then ignored.

    Parameters
    ----------
    config : Config
    omega_rad_s : ndarray, optional
        Frequencies [rad/s] to evaluate (``rao`` only).

    Returns
    -------
    TipHeaveSpectrum

    Raises
    ------
    ConfigError
        ``vessel.motion = "prescribed"`` (one regular component has no spectrum).
    """
    v, sea = config.vessel, config.sea
    if v.motion == "prescribed":
        raise ConfigError("vessel.motion", v.motion, 'expected "rao" or "file" for a tip heave '
                          "spectrum: a prescribed regular heave has none")
    if v.motion == "file":
        log = _motion_log(config)
        z = log.at_point(config.crane_tip.x_m, config.crane_tip.y_m)
        fs = 1.0 / (log.time_s[1] - log.time_s[0])
        f, s_f = welch(z, fs=fs, nperseg=min(int(round(WELCH_SEGMENT_S * fs)), z.size))
        return TipHeaveSpectrum(2.0 * math.pi * f, None, s_f / (2.0 * math.pi))
    w = (np.linspace(sea.omega_min_rad_s, sea.omega_max_rad_s, SPECTRUM_POINTS)
         if omega_rad_s is None else np.asarray(omega_rad_s, dtype=float))
    s = spectrum_from_config(sea).density(w)
    h = tip_transfer_function(config, w)
    return TipHeaveSpectrum(w, s, np.abs(h) ** 2 * s)  # (3.10)
