"""``hcctrl report``: the design report, from config to a reviewable document."""

from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from hcctrl.config import Config

HELP = ("the design report: linear design, nonlinear verification, prediction vs verification "
        "-> report.html, report.pdf, summary.json, figures/")
EXAMPLE = "hcctrl report --config my_lift.toml --out lift-report"
DEFAULT_OUT = "hcctrl-report"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", metavar="DIR", default=DEFAULT_OUT,
                        help="output folder, replaced atomically; it must be empty or hold an "
                             f"earlier report (default {DEFAULT_OUT}/)")
    parser.add_argument("--sweep", metavar="DIR",
                        help="add the operability map of the `hcctrl sweep` in DIR")
    parser.add_argument("--quiet", action="store_true",
                        help="no progress display; print only the final path")


def input_files(config: Config) -> list[Path]:
    """The files a run of ``config`` reads: the config file, an RAO table, a motion log
    (the candidates that name an existing file; the embedded baseline and the closed-form RAO
    are none)."""
    candidates = (config.source, config.vessel.rao, config.vessel.file)
    return [Path(c) for c in candidates if c is not None and Path(c).is_file()]


def run(args: argparse.Namespace, config: Config) -> int:
    from hcctrl.app.report.output import staged_folder
    from hcctrl.app.report.progress import Progress
    from hcctrl.app.sweep import load_sweep
    from hcctrl.jsonout import dumps
    from sim.run import check_run_size

    out = Path(args.out)
    started = time.perf_counter()
    sweep = (args.sweep, load_sweep(args.sweep)) if args.sweep else None
    check_run_size(config)  # a run too long or too large fails now, not after the design
    # fails before any computing if out is not writable or holds anything but a report
    with staged_folder(out, input_files(config)) as stage:
        import matplotlib

        matplotlib.use("Agg")
        from hcctrl.app.report.assemble import build_report, step_count
        from hcctrl.app.report.html import render_html
        from hcctrl.app.report.pdf import write_pdf

        progress = Progress(step_count(config) + 1, quiet=args.quiet)
        doc, summary = build_report(config, stage, progress, sweep)
        with progress.step("writing report.html, report.pdf, summary.json"):
            summary["wall_time_s"] = time.perf_counter() - started
            (stage / "summary.json").write_text(dumps(summary) + "\n")
            (stage / "report.html").write_text(render_html(doc), encoding="utf-8")
            write_pdf(doc, stage / "report.pdf")
    print(f"report written in {time.perf_counter() - started:.1f} s: "
          f"open {(out / 'report.html').resolve()}")
    return 0
