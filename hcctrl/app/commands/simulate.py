"""``hcctrl simulate``: one nonlinear verification run, or the linear <-> nonlinear overlay.

The composition layer: :func:`hcctrl.app.runs.verification_run` resolves ``controller.kp = "6dB"``
through :mod:`analysis`, runs the plant of :mod:`sim` and judges it; this prints a table or
JSON; ``--out DIR`` writes the time series and the run figures. ``--linearize`` instead
linearises the plant numerically at static equilibrium and overlays its Bode diagram on the
(6.33) transfer function (fig. 6.7).
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from hcctrl.app.output_folder import OutputFolder
    from hcctrl.config import Config
    from sim.metrics import Metrics

HELP = "run one nonlinear verification: attenuation, cable force, stroke/valve/supply usage, events"
EXAMPLE = ("hcctrl simulate --set sea.kind=regular --set vessel.motion=prescribed "
           "--set sim.duration_s=180 --out run1")

LINEARIZE_FIGURE = "linearization_bode.png"
TABLE_EVENTS = 20  # events listed in the text table


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--json", action="store_true", help="print the results as JSON")
    parser.add_argument("--out", metavar="DIR",
                        help="write timeseries.csv, metrics.json and the run figures (PNG) here: a new or "
                             "empty folder, or an earlier simulate --out folder")
    parser.add_argument("--linearize", action="store_true",
                        help="instead of a time run: linearise the plant at static equilibrium "
                             f"and write the Bode overlay with (6.33) ({LINEARIZE_FIGURE} in "
                             "--out DIR, default the current directory)")


def run(args: argparse.Namespace, config: Config) -> int:
    from hcctrl.app.output_folder import claim_output_folder
    from hcctrl.app.runs import verification_run
    from hcctrl.jsonout import dumps

    out = claim_output_folder(args.out, "simulate") if args.out else None
    if args.linearize:
        return _run_linearize(args, config, out)
    run_ = verification_run(config)
    files: dict[str, str] = {}
    if out is not None:
        import matplotlib

        matplotlib.use("Agg")
        from sim.output import write_run_outputs

        outputs = write_run_outputs(run_.result, run_.metrics, out.path)
        files = {"timeseries_csv": str(outputs.timeseries_csv),
                 "metrics_json": str(outputs.metrics_json),
                 **{f"figure_{k}": str(p) for k, p in outputs.figures.items()}}
        out.record(files.values())
    if args.json:
        print(dumps({**run_.payload(), "files": files}))
    else:
        print(format_table(run_.metrics, run_.gains.kp))
        for path in files.values():
            print(f"wrote {path}")
    return 0


def format_table(m: Metrics, kp: float) -> str:
    """The readable terminal report of one run."""
    rows: list[tuple[str, str, str]] = [
        ("attenuation (std form)", f"{100 * m.attenuation:.2f}", "%"),
        ("attenuation (amplitude form)", f"{100 * m.attenuation_amplitude:.2f}", "%"),
        ("crane-tip heave std", f"{m.tip_heave_std_m:.4f}", "m"),
        ("load heave std (detrended)", f"{m.load_heave_std_m:.4f}", "m"),
        ("cable force min / static / max",
         f"{m.cable_force_min_N / 1e3:.1f} / {m.cable_force_static_N / 1e3:.1f} / "
         f"{m.cable_force_max_N / 1e3:.1f}", "kN"),
        ("slack fraction", f"{100 * m.slack_fraction:.2f}", "%"),
        ("snap load max", f"{m.snap_load_max_N / 1e3:.1f}", "kN"),
        ("stroke used", f"{m.stroke_used_m:.3f} m ({100 * m.stroke_used_fraction:.0f} % of "
                        "the stroke)", ""),
        ("piston mean / min / max (mid-stroke 0)",
         f"{m.piston_mean_m:.3f} / {m.piston_min_m:.3f} / {m.piston_max_m:.3f}", "m"),
        ("end stop hit", "yes" if m.end_stop_hit else "no", ""),
        ("spool max", f"{100 * m.spool_max_fraction:.1f}", "% of x_v,max"),
        ("piston speed max", f"{m.piston_speed_max_m_s:.3f}", "m/s"),
        ("supply pressure min / max",
         f"{m.supply_pressure_min_bar:.1f} / {m.supply_pressure_max_bar:.1f}", "bar"),
        ("cable-load mode omega_c / share",
         f"{m.cable_load_frequency_rad_s:.3f} rad/s / {100 * m.cable_load_mode_share:.0f} % of "
         "the load-velocity variance", ""),
        ("cable-force growth ratio", f"{m.cable_force_growth_ratio:.2f}", ""),
        ("energy balance error", f"{m.energy_balance_error:.2e}", ""),
        ("K_p", f"{kp:.4f}", "m/m"),
        ("stable", "yes" if m.stable else "NO: " + "; ".join(m.instability_reasons), ""),
        ("operable ([criteria])", ("yes" if m.operable else "NO") + f", limiting {m.limiting}"
         + ("" if m.limiting == "stable" else f" at {100 * m.limiting_utilisation:.0f} % of "
            "its limit"), ""),
        ("simulated / wall time", f"{m.duration_s:.0f} / {m.wall_time_s:.2f}", "s"),
        ("steps", f"{m.steps}", ""),
    ]
    width = max(len(r[0]) for r in rows)
    lines = [f"nonlinear run, analysis window {m.analysis_start_s:g}-{m.duration_s:g} s"]
    lines += [f"  {name:<{width}}  {value} {unit}".rstrip() for name, value, unit in rows]
    if m.events:
        lines.append(f"events ({len(m.events)}):")
        lines += [f"  {e.time_s:9.3f} s  {e.kind:<18} {e.detail}"
                  for e in m.events[:TABLE_EVENTS]]
        if len(m.events) > TABLE_EVENTS:
            lines.append(f"  ... {len(m.events) - TABLE_EVENTS} more (all in --json)")
    return "\n".join(lines)


def _run_linearize(args: argparse.Namespace, config: Config, out: OutputFolder | None) -> int:
    """The linearisation check; the figure goes into the claimed ``--out`` folder, or the
    working folder without one."""
    import matplotlib

    from hcctrl.app.linearization_check import linearization_check, linearization_figure
    from hcctrl.jsonout import dumps
    from hcctrl.plotting import save_figure

    matplotlib.use("Agg")
    check = linearization_check(config)
    fig = linearization_figure(check)
    path = (Path(".") if out is None else out.path) / LINEARIZE_FIGURE
    save_figure(fig, path)
    if out is not None:
        out.record([path])
    if args.json:
        print(dumps({**check.to_json_dict(), "figure": str(path)}))
    else:
        print("linearised plant vs (6.33), x_v -> x_p")
        print(f"  omega_h  linearised {check.omega_h_linearized_rad_s:.2f} rad/s, (6.35) "
              f"{check.omega_h_analysis_rad_s:.2f} rad/s ({100 * check.omega_h_relative_error:+.2f} %)")
        print(f"  zeta_h   linearised {check.zeta_h_linearized:.4f}, (6.35) "
              f"{check.zeta_h_analysis:.4f}")
        print(f"  max magnitude deviation {check.magnitude_deviation_max_dB:.3f} dB over "
              f"{check.omega_rad_s[0]:g}-{check.omega_rad_s[-1]:g} rad/s")
        print(f"wrote {path}")
    return 0
