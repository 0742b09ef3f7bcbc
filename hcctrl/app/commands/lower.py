"""``hcctrl lower``: a whole deployment in one nonlinear run, judged per window of length.

The composition (:func:`hcctrl.app.lowering.lowering_run`) builds the gains (the tension
schedule of :mod:`analysis` for ``--gains scheduled``), runs the plant of :mod:`sim` with the
winch paying out from ``lowering.start_length_m`` to ``lowering.end_length_m`` and judges every
``lowering.window_m`` of cable; this prints a table or JSON and, with ``--out DIR``, writes
``windows.csv`` and the figures against cable length.
"""

from __future__ import annotations

import argparse
from typing import TYPE_CHECKING

from hcctrl.controller import LOWERING_GAIN_MODES as GAIN_MODES

if TYPE_CHECKING:
    from hcctrl.app.lowering import LoweringRun
    from hcctrl.config import Config

HELP = ("lower the load through the cable lengths of [lowering] in one nonlinear run: "
        "results per window of cable length, resonance crossings, events")
EXAMPLE = "hcctrl lower --set lowering.end_length_m=1500 --gains scheduled --out lowering1"

WINDOWS_CSV = "windows.csv"
CSV_COLUMNS = ("phase", "length_start_m", "length_end_m", "time_start_s", "time_end_s",
               "attenuation", "cable_force_min_N", "cable_force_max_N", "cable_force_static_N",
               "dynamic_amplification_factor", "slack_fraction", "snap_load_max_N",
               "stroke_used_m", "piston_min_m", "piston_max_m", "spool_max_fraction",
               "spool_saturation_fraction", "cable_force_growth_ratio",
               "cable_load_frequency_rad_s", "stable", "operable", "limiting")
TABLE_EVENTS = 20


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--gains", choices=GAIN_MODES, default="scheduled",
                        metavar="|".join(GAIN_MODES),
                        help="tension-feedback gains: the analysis's schedule interpolated in "
                             "L(t) (default), fixed at one length (lowering.fixed_length_m, "
                             "default the end length), or none (P control only)")
    parser.add_argument("--json", action="store_true", help="print the results as JSON")
    parser.add_argument("--out", metavar="DIR",
                        help=f"write {WINDOWS_CSV} and the figures against cable length "
                             "(PNG) here: a new or empty folder, or an earlier lower --out folder")


def run(args: argparse.Namespace, config: Config) -> int:
    from hcctrl.app.lowering import lowering_run
    from hcctrl.app.output_folder import claim_output_folder
    from hcctrl.jsonout import dumps

    out = claim_output_folder(args.out, "lower") if args.out else None
    low = lowering_run(config, args.gains)
    files: dict[str, str] = {}
    if out is not None:
        import matplotlib

        matplotlib.use("Agg")
        from hcctrl.app.lowering_plots import save_lowering_figures

        csv = out.path / WINDOWS_CSV
        write_windows_csv(low, csv)
        files = {"windows_csv": str(csv), **{f"figure_{k}": str(p) for k, p in
                                             save_lowering_figures(low, out.path).items()}}
        out.record(files.values())
    if args.json:
        print(dumps({**low.payload(), "files": files}))
    else:
        print(format_table(low))
        for path in files.values():
            print(f"wrote {path}")
    return 0


def write_windows_csv(low: LoweringRun, path) -> None:
    """One row per window, :data:`CSV_COLUMNS` (units in the names)."""
    lines = [",".join(CSV_COLUMNS)]
    for w in low.windows:
        row = w.to_json_dict()
        lines.append(",".join("" if row[c] is None else
                              (str(row[c]).lower() if isinstance(row[c], bool) else
                               row[c] if isinstance(row[c], str) else f"{row[c]:.9g}")
                              for c in CSV_COLUMNS))
    path.write_text("\n".join(lines) + "\n")


def format_table(low: LoweringRun) -> str:
    """The readable terminal report of a lowering."""
    r = low.result
    length = r.series["cable_length_m"]
    lines = [f"lowering {length[0]:g} -> {length[-1]:g} m, {low.gains_mode} gains, "
             f"{r.time_s[-1]:.0f} s simulated in {r.wall_time_s:.1f} s; "
             f"{'stable' if low.stable else 'NOT stable'} throughout, "
             f"{'operable' if low.operable else 'NOT operable'} ([criteria])"
             f"{'' if r.completed else ' (the run stopped on a non-finite state)'}",
             f"  {'L [m]':>13}  {'atten.':>7}  {'F_c min-max [kN]':>17}  {'slack':>6}  "
             f"{'stroke':>6}  {'spool':>5}  {'operable (limiting)':<19}  stable"]
    for w in low.windows:
        span = (f"{w.length_start_m:6.0f}-{w.length_end_m:<6.0f}" if w.phase == "payout"
                else f"hold {w.length_end_m:<8.0f}")
        lines.append(f"  {span:>13}  {100 * w.attenuation:6.2f}%  "
                     f"{w.cable_force_min_N / 1e3:8.1f}-{w.cable_force_max_N / 1e3:<8.1f}  "
                     f"{100 * w.slack_fraction:5.1f}%  {w.stroke_used_m:5.2f}m  "
                     f"{100 * w.spool_max_fraction:4.0f}%  "
                     f"{('yes' if w.operable else 'NO') + ' (' + w.limiting + ')':<19}  "
                     + ("yes" if w.stable else "NO: " + "; ".join(w.instability_reasons)))
    lines.append(f"wave band {low.band_rad_s[0]:.3f}-{low.band_rad_s[1]:.3f} rad/s: "
                 f"omega_c(L) inside for L = {low.resonance_band_m[0]:.0f}-"
                 f"{low.resonance_band_m[1]:.0f} m")
    for c in low.crossings:
        lines.append(f"  omega_c = {c.omega_rad_s:.3f} rad/s ({c.what}) at L = "
                     f"{c.length_m:.0f} m, t = {c.time_s:.0f} s")
    lines.append(f"energy balance error {r.energy_balance_error:.2e}")
    if r.events:
        lines.append(f"events ({len(r.events)}):")
        lines += [f"  {e.time_s:9.3f} s  {e.kind:<18} {e.detail}" for e in r.events[:TABLE_EVENTS]]
        if len(r.events) > TABLE_EVENTS:
            lines.append(f"  ... {len(r.events) - TABLE_EVENTS} more (all in --json)")
    return "\n".join(lines)
