"""``hcctrl sweep``: operability over H_s x T_p x cable length x seeds, resumable, local or Dask.

One nonlinear run per cell through :func:`hcctrl.app.runs.verification_run` (so a cell equals
``hcctrl simulate --json`` with the cell's ``--set`` values), judged by the ``[criteria]``
section; the engine is :mod:`hcctrl.app.sweep`.
"""

from __future__ import annotations

import argparse
import os
import sys
from typing import TYPE_CHECKING

from hcctrl.controller import SWEEP_GAIN_MODES as GAIN_MODES
from hcctrl.dynamic_amplification import offshore_in_air_daf
from hcctrl.errors import ConfigError

if TYPE_CHECKING:
    from hcctrl.app.sweep import SweepResult
    from hcctrl.config import Config

HELP = ("operability map: one nonlinear run per H_s x T_p x cable length x seed, judged by "
        "[criteria]; optional weather window from a scatter table")
EXAMPLE = "hcctrl sweep --hs 0.5:5:0.5 --tp 4:16:1 --length 100,500,1500 --seeds 3 --out sweep1"
FIGURES = ("operability_map.png", "limiting_hs.png", "dynamic_amplification.png")
SPECTRA = ("jonswap", "pm", "torsethaugen", "mpm")
DAF_LABEL = "0027/ND offshore in-air DAF"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--hs", metavar="LIST", help="significant wave heights H_s [m]: a,b,c "
                        "or start:stop:step (stop included); required unless --resume")
    parser.add_argument("--tp", metavar="LIST", help="peak periods T_p [s], a LIST as --hs; "
                        "required unless --resume")
    parser.add_argument("--length", metavar="LIST",
                        help="cable lengths [m], a LIST as --hs (default cable.length_m)")
    parser.add_argument("--spectrum", default="jonswap", choices=SPECTRA, metavar="NAME",
                        help="wave spectrum of every cell: " + ", ".join(SPECTRA) + " (default "
                             "jonswap, with sea.gamma or, absent, the DNV-RP-C205 gamma rule; "
                             "mpm gets the T1 of its T_p)")
    parser.add_argument("--gains", default="recommended", choices=GAIN_MODES, metavar="MODE",
                        help="controller of the cells: recommended (default: the tension "
                             "feedback the design recommends at each cell's length, as the "
                             "lowering schedules it, designed once per length) or configured "
                             "(the config's controller as it is)")
    parser.add_argument("--seeds", type=int, default=1, metavar="N",
                        help="wave realisations per grid point: sea.seed, sea.seed + 1, ... "
                             "(default 1)")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1, metavar="N",
                        help="local worker processes (default: all cores)")
    parser.add_argument("--scheduler", metavar="ADDRESS",
                        help="submit the cells to a running Dask scheduler, e.g. "
                             "tcp://10.0.0.5:8786 (needs the [distributed] extra)")
    parser.add_argument("--scatter", metavar="FILE",
                        help="site scatter table (H_s x T_p or T_z, CSV): adds the share of "
                             "time operable per length")
    parser.add_argument("--resume", action="store_true",
                        help="continue the sweep in --out; grid and config are read from it "
                             "when --hs/--tp are not given (the same command resumes too)")
    parser.add_argument("--json", action="store_true", help="print sweep.json to stdout")
    parser.add_argument("--out", metavar="DIR", required=True,
                        help="sweep folder: manifest, cells.jsonl (appended cell by cell), "
                             "cells.csv, sweep.json, " + ", ".join(FIGURES))


def run(args: argparse.Namespace, config: Config) -> int:
    from hcctrl.app.sweep import cells_csv, execute, summarize, sweep_json
    from hcctrl.app.sweep.grid import sweep_grid
    from hcctrl.app.sweep.progress import SweepProgress
    from hcctrl.app.sweep.scatter import read_scatter
    from hcctrl.app.sweep.store import SweepStore

    if args.workers < 1:
        raise ConfigError("--workers", args.workers, "expected an integer >= 1")
    scatter = read_scatter(args.scatter) if args.scatter else None
    if args.resume and args.hs is None and args.tp is None:
        store = SweepStore.open_existing(args.out)
    else:
        for name in ("hs", "tp"):
            if getattr(args, name) is None:
                raise ConfigError(f"--{name}", None, "required (a LIST), unless --resume "
                                  "continues the sweep in --out")
        grid = sweep_grid(config, args.hs, args.tp, args.length, args.seeds, args.spectrum,
                          args.gains)
        if grid.gains == "recommended" and not SweepStore.holds_sweep(args.out):
            print(f"designing the recommended tension gains at {len(grid.length_m)} "
                  "length(s) ...", file=sys.stderr, flush=True)
        store = SweepStore.create_or_open(args.out, grid, config)
    pending = store.pending()
    total = len(store.grid.cells())
    progress = SweepProgress(total, done=total - len(pending))
    try:
        execute(store, pending, workers=args.workers, scheduler=args.scheduler,
                progress=progress)
    except KeyboardInterrupt:
        progress.close()
        print(f"hcctrl sweep: {progress.done} of {total} cells stored in {args.out}; the same "
              "command (or --resume) continues", file=sys.stderr)
        raise
    progress.close()
    result = summarize(store, scatter)
    store.write_outputs({"cells.csv": cells_csv(result), "sweep.json": sweep_json(result),
                         **sweep_figures(result, store.config)})
    if args.json:
        print(sweep_json(result), end="")
    else:
        print(format_summary(result, store.config))
        for name in ("cells.csv", "sweep.json", *FIGURES):
            print(f"wrote {store.folder / name}")
    return 0


def sweep_figures(result: SweepResult, config: Config) -> dict[str, bytes]:
    """The PNG files of a sweep: operability map, limiting H_s, dynamic amplification."""
    import io

    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    from hcctrl.app.sweep.plots import (
        dynamic_amplification_plot,
        limiting_hs_plot,
        operability_map_figure,
    )
    from hcctrl.plotting import new_figure, save_figure

    def png(fig: Figure) -> bytes:
        buf = io.BytesIO()
        save_figure(fig, buf)
        return buf.getvalue()

    g = result.grid
    limiting = new_figure(8.5, 4.5)
    limiting_hs_plot(result.limits, ax=limiting.add_subplot())
    daf = new_figure(8.0, 4.2)
    dynamic_amplification_plot(g, result.points, offshore_in_air_daf(config.load.mass_kg),
                               DAF_LABEL, ax=daf.add_subplot())
    return {FIGURES[0]: png(operability_map_figure(g, result.points, result.limits)),
            FIGURES[1]: png(limiting), FIGURES[2]: png(daf)}


def format_summary(result: SweepResult, config: Config) -> str:
    """The terminal summary: counts, controller, allowable and limiting H_s per length and
    T_p, the DAF, time operable."""
    g = result.grid
    ok = sum(p.operable for p in result.points)
    lines = [f"sweep: {len(result.cells)} runs ({len(g.hs_m)} H_s x {len(g.tp_s)} T_p x "
             f"{len(g.length_m)} lengths x {len(g.seeds)} seeds, {g.spectrum}), "
             f"{result.failed} failed; {ok} of {len(result.points)} grid points operable",
             "gains: " + ("configured controller" if g.gains == "configured" else
                          "recommended tension feedback, " + ", ".join(
                              f"L {t.length_m:g} m: K_I = {t.integral_gain:.3g}, "
                              f"K_P = {t.proportional_gain:.3g}" for t in g.tension_gains)),
             "allowable H_s [m] (- = not even the lowest):",
             "  T_p [s]    " + " ".join(f"{tp:>6g}" for tp in g.tp_s)]
    for length, hs in result.allowable.items():
        lines.append(f"  L {length:>6g} m " + " ".join(
            f"{h:>6g}" if h is not None else f"{'-':>6}" for h in hs))
    lines.append("limiting H_s [m], interpolated (binding criterion per T_p in sweep.json):")
    limits = result.limits
    for length, curve in [*limits.per_length.items(), ("operation", limits.curve)]:
        name = f"L {length:>6g} m" if length != "operation" else "operation "
        lines.append(f"  {name} " + " ".join(f"{h:>6.2f}" for h in curve.hs_m))
    dafs = [p.dynamic_amplification_factor for p in result.points
            if p.dynamic_amplification_factor is not None]
    if dafs:
        lines.append(f"DAF = F_max / F_static: {min(dafs):.3f} to {max(dafs):.3f} "
                     f"({DAF_LABEL}: {offshore_in_air_daf(config.load.mass_kg):.2f})")
    limiting: dict[str, int] = {}
    for p in result.points:
        if not p.operable:
            limiting[p.limiting] = limiting.get(p.limiting, 0) + 1
    if limiting:
        lines.append("not operable, limited by: " + ", ".join(
            f"{name} {n}" for name, n in sorted(limiting.items(), key=lambda kv: -kv[1])))
    if result.operability is not None:
        lines.append(f"share of time operable ({result.scatter}): " + ", ".join(
            f"L {length:g} m {100 * share:.1f} %" for length, share in result.operability.items()))
    return "\n".join(lines)
