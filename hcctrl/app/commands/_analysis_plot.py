"""Shared body of the analysis plot commands (bode, nyquist, rlocus, resonance)."""

from __future__ import annotations

import argparse
import json

from hcctrl.app.output_file import resolve_output_file
from hcctrl.config import Config
from hcctrl.errors import ConfigError


def add_plot_arguments(parser: argparse.ArgumentParser, default_name: str) -> None:
    """``--out FILE`` (PNG by default, any matplotlib format by extension) and ``--json``."""
    parser.add_argument("--out", metavar="FILE", default=default_name,
                        help=f"figure file to write (default {default_name}); the extension "
                             "picks the format (png, pdf, svg, ...), a folder gets "
                             f"{default_name} inside it")
    parser.add_argument("--json", action="store_true", help="print {\"figure\": path} as JSON")


def run_plot(name: str, args: argparse.Namespace, config: Config) -> int:
    """Compute the design, draw figure ``name`` and save it to ``args.out``."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.backend_bases import FigureCanvasBase

    path = resolve_output_file(args.out, "--out", f"{name}.png",
                               tuple(FigureCanvasBase.get_supported_filetypes()))
    # the design stack is imported (seconds) only for a path that can be written
    from analysis.design import design
    from analysis.plots import FIGURES
    from hcctrl.plotting import save_figure

    fig = FIGURES[name](design(config))
    try:
        save_figure(fig, path)
    except OSError as exc:  # e.g. the disk filled up, or the folder went away meanwhile
        raise ConfigError("--out", str(args.out), f"expected a writable file ({exc.strerror})") from None
    if args.json:
        print(json.dumps({"figure": str(path)}))
    else:
        print(f"wrote {path}")
    return 0
