"""``hcctrl sea``: statistics of the configured sea state and of the crane-tip heave.

The wave statistics come from integrating the configured spectrum (``sea.spectrum``) on the
grid of :func:`hcctrl.sea_state.integration_grid`; the tip heave from the configured run's
:func:`hcctrl.vessel.crane_tip_motion` (regular or irregular sea through the RAO, prescribed
heave, or a replayed log).

JSON keys: ``spectrum``, ``m0`` [m^2], ``m1`` [m^2 rad/s], ``m2`` [m^2 rad^2/s^2], ``hs_m``,
``t1_s``, ``tz_s``, ``tp_s``, ``omega_modal_rad_s``, ``jonswap_gamma`` (JONSWAP only, the value
used), ``sea_kind``, ``vessel_motion``, ``rao``, ``crane_tip_x_m``, ``crane_tip_y_m``,
``tip_heave_std_m`` (of the motion the simulations use: sum a_n^2/2 of the components, or the
log's standard deviation), ``tip_heave_significant_m`` (= 4 tip_heave_std_m), and
``tip_heave_std_spectrum_m`` (sqrt of the integral of the tip spectrum (3.10) over the
realisation band; null for a prescribed heave).
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from hcctrl.config import Config
from hcctrl.errors import ConfigError
from hcctrl.sea_state import integration_grid, summarize_spectrum
from hcctrl.spectra import Jonswap, spectrum_from_config
from hcctrl.tip_motion import TipMotion
from hcctrl.vessel import crane_tip_motion, tip_heave_spectrum

HELP = "sea-state statistics (H_1/3, T1, T_z, T_p, moments) and the crane-tip heave"
EXAMPLE = "hcctrl sea --json --set sea.spectrum=jonswap --set sea.tp_s=8 --spectrum-csv S.csv"

# (key, label, unit, format) of the human-readable table
_ROWS = (
    ("spectrum", "wave spectrum", "", "{}"),
    ("hs_m", "significant wave height H_1/3 = 4 sqrt(m0)", "m", "{:.4f}"),
    ("t1_s", "mean period T1 = 2 pi m0/m1", "s", "{:.4f}"),
    ("tz_s", "zero-crossing period T_z = 2 pi sqrt(m0/m2)", "s", "{:.4f}"),
    ("tp_s", "peak period T_p", "s", "{:.4f}"),
    ("omega_modal_rad_s", "modal frequency w0", "rad/s", "{:.4f}"),
    ("jonswap_gamma", "JONSWAP gamma used", "", "{:.4f}"),
    ("m0", "spectral moment m0", "m^2", "{:.6g}"),
    ("m1", "spectral moment m1", "m^2 rad/s", "{:.6g}"),
    ("m2", "spectral moment m2", "m^2 rad^2/s^2", "{:.6g}"),
    ("sea_kind", "sea for the run", "", "{}"),
    ("vessel_motion", "vessel motion", "", "{}"),
    ("rao", "vessel RAO", "", "{}"),
    ("crane_tip_x_m", "crane tip x", "m", "{:g}"),
    ("crane_tip_y_m", "crane tip y", "m", "{:g}"),
    ("tip_heave_std_m", "crane-tip heave std (run's motion)", "m", "{:.4f}"),
    ("tip_heave_significant_m", "crane-tip significant heave 4 std", "m", "{:.4f}"),
    ("tip_heave_std_spectrum_m", "crane-tip heave std from S_tip (3.10)", "m", "{:.4f}"),
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--json", action="store_true", help="print JSON (snake_case keys)")
    parser.add_argument("--spectrum-csv", metavar="FILE",
                        help="write the wave spectrum on the integration grid "
                             "(columns omega_rad_s,S_m2s_per_rad)")


def _tip_std(tip: TipMotion) -> float:
    if tip.is_sampled:
        return float(np.std(tip.heave_m))
    return math.sqrt(0.5 * float(np.sum(tip.amplitude_m**2)))


def sea_report(config: Config) -> dict[str, Any]:
    """The ``hcctrl sea --json`` dictionary for a configuration (keys in the module docstring)."""
    spectrum = spectrum_from_config(config.sea)
    summary = summarize_spectrum(spectrum)
    out: dict[str, Any] = {
        "spectrum": summary.spectrum, "hs_m": summary.hs_m, "t1_s": summary.t1_s,
        "tz_s": summary.tz_s, "tp_s": summary.tp_s,
        "omega_modal_rad_s": summary.omega_modal_rad_s,
        "m0": summary.m0, "m1": summary.m1, "m2": summary.m2,
    }
    if isinstance(spectrum, Jonswap):
        out["jonswap_gamma"] = spectrum.gamma_used
    tip = crane_tip_motion(config)
    std = _tip_std(tip)
    try:
        spectral = tip_heave_spectrum(config).std_m
    except ConfigError:  # prescribed heave: no spectrum
        spectral = None
    out.update({
        "sea_kind": config.sea.kind, "vessel_motion": config.vessel.motion,
        "rao": config.vessel.rao, "crane_tip_x_m": config.crane_tip.x_m,
        "crane_tip_y_m": config.crane_tip.y_m,
        "tip_heave_std_m": std, "tip_heave_significant_m": 4.0 * std,
        "tip_heave_std_spectrum_m": spectral,
    })
    return out


def _write_spectrum_csv(path: str, config: Config) -> None:
    spectrum = spectrum_from_config(config.sea)
    w = integration_grid(spectrum)
    try:
        np.savetxt(path, np.column_stack([w, spectrum.density(w)]), delimiter=",",
                   header="omega_rad_s,S_m2s_per_rad", comments="", fmt="%.10g")
    except OSError as exc:
        raise ConfigError("--spectrum-csv", path, f"expected a writable file ({exc.strerror})")


def run(args: argparse.Namespace, config: Config) -> int:
    report = sea_report(config)
    if args.spectrum_csv:
        _write_spectrum_csv(args.spectrum_csv, config)
    if args.json:
        print(json.dumps(report, indent=2))
        return 0
    rows = [(label, fmt.format(report[key]) if report.get(key) is not None else "-", unit)
            for key, label, unit, fmt in _ROWS if key in report]
    width = max(len(r[0]) for r in rows)
    vwidth = max(len(r[1]) for r in rows)
    for label, value, unit in rows:
        print(f"{label:<{width}}  {value:>{vwidth}}  {unit}".rstrip())
    if args.spectrum_csv:
        print(f"spectrum written to {Path(args.spectrum_csv)}")
    return 0
