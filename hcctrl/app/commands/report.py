"""``hcctrl report``: the design report, from config to a reviewable document."""

from __future__ import annotations

import argparse
import contextlib
import os
import time
from pathlib import Path
from typing import TYPE_CHECKING

from hcctrl.errors import ConfigError

if TYPE_CHECKING:
    from hcctrl.app.report.execution import WorkerPool
    from hcctrl.config import Config

HELP = ("the design report: linear design, nonlinear verification, prediction vs verification "
        "-> report.html, report.pdf, summary.json, figures/")
EXAMPLE = "hcctrl report --config my_lift.toml --out lift-report"
DEFAULT_OUT = "hcctrl-report"
WRITING_STEP = "writing report.html, report.pdf, summary.json"


def _cpus() -> int:
    """CPUs this process may run on."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on every platform
        return os.cpu_count() or 1


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", metavar="DIR", default=DEFAULT_OUT,
                        help="output folder, replaced atomically; it must be empty or hold an "
                             f"earlier report (default {DEFAULT_OUT}/)")
    parser.add_argument("--sweep", metavar="DIR",
                        help="add the operability map of the `hcctrl sweep` in DIR")
    parser.add_argument("--hindcast", metavar="FILE",
                        help="with --sweep: add the weather-window section, waiting on weather "
                             "per month at this hindcast's site (the formats of `hcctrl "
                             "window`; T_POP the configured lowering, T_C = T_POP)")
    parser.add_argument("--alpha", metavar="FILE",
                        help="with --hindcast: judge against OP_WF = alpha x OP_LIM from this "
                             "alpha table (`hcctrl window --alpha`)")
    parser.add_argument("--workers", type=int, default=_cpus(), metavar="N",
                        help="compute on N worker processes in parallel (default: the CPUs "
                             "available); 1 computes in this process, one task after the other")
    parser.add_argument("--quiet", action="store_true",
                        help="no progress display; print only the final path")


def input_files(config: Config) -> list[Path]:
    """The files a run of ``config`` reads: the config file, an RAO table, a motion log
    (the candidates that name an existing file; the embedded baseline and the closed-form RAO
    are none)."""
    candidates = (config.source, config.vessel.rao, config.vessel.file)
    return [Path(c) for c in candidates if c is not None and Path(c).is_file()]


def run(args: argparse.Namespace, config: Config) -> int:
    from hcctrl.app.report.execution import WorkerPool  # the standard library only

    if args.workers < 1:
        raise ConfigError("--workers", args.workers, "expected an integer >= 1")
    if args.hindcast and not args.sweep:
        raise ConfigError("--hindcast", args.hindcast, "needs --sweep DIR (its operation limit)")
    if args.alpha and not args.hindcast:
        raise ConfigError("--alpha", args.alpha, "needs --hindcast FILE")
    started = time.perf_counter()
    # Started first: the workers import the numerical stack while this process checks the
    # input and imports it too. Ended before the staging folder is removed (inner ``with``),
    # or, when a check below refuses the input, here.
    pool = WorkerPool(args.workers) if args.workers > 1 else None
    with pool or contextlib.nullcontext():
        return _report(args, config, pool, started)


def _report(args: argparse.Namespace, config: Config, pool: WorkerPool | None,
            started: float) -> int:
    """The report of ``config`` on ``pool`` (None: in this process), ``started`` the
    command's start (``time.perf_counter``)."""
    from hcctrl.app.report.output import staged_folder
    from hcctrl.app.report.progress import Progress
    from hcctrl.jsonout import dumps
    from sim.run import check_run_size

    out = Path(args.out)
    if args.sweep:
        from hcctrl.app.sweep import load_sweep

        sweep = (args.sweep, load_sweep(args.sweep))
    else:
        sweep = None
    weather = _weather(args, config, sweep[1]) if args.hindcast else None
    check_run_size(config)  # a run too long or too large fails now, not after the design
    # fails before any computing if out is not writable or holds anything but a report
    inputs = [*input_files(config), *(Path(p) for p in (args.hindcast, args.alpha) if p)]
    with staged_folder(out, inputs) as stage, contextlib.ExitStack() as workers:
        if pool is not None:
            workers.enter_context(pool)
        import matplotlib

        matplotlib.use("Agg")
        from hcctrl.app.report.assemble import build_report, report_tasks, step_count
        from hcctrl.app.report.figures import FigureFolder
        from hcctrl.app.report.html import render_html
        from hcctrl.app.report.pdf import write_pdf
        from hcctrl.app.report.sections import document
        from hcctrl.app.report.summary import summary_json

        tasks = report_tasks(config, FigureFolder(stage / "figures"), sweep, weather)
        progress = Progress(step_count(tasks) + 1, quiet=args.quiet)  # + writing the files
        progress.note(f"computing on {args.workers} worker processes: the steps overlap, each "
                      "prints its own compute time when it ends" if pool is not None else
                      "computing in this process, one task after the other")
        results = build_report(config, tasks, progress, pool)
        workers.close()  # the workers' part is done
        with progress.step(WRITING_STEP):
            doc = document(results)
            summary = summary_json(results, doc)
            summary["wall_time_s"] = time.perf_counter() - started
            (stage / "summary.json").write_text(dumps(summary) + "\n")
            (stage / "report.html").write_text(render_html(doc), encoding="utf-8")
            write_pdf(doc, stage / "report.pdf")
    print(f"report written in {time.perf_counter() - started:.1f} s: "
          f"open {(out / 'report.html').resolve()}")
    return 0


def _weather(args: argparse.Namespace, config: Config, sweep):
    """The hindcast's weather windows, computed (and any bad input refused) before the report."""
    from hcctrl.app.window import hindcast_analysis, window_setup
    from hcctrl.weather_restricted import read_alpha_table

    alpha = read_alpha_table(args.alpha) if args.alpha else None
    return hindcast_analysis(window_setup(args.sweep, sweep, config, alpha_table=alpha),
                             args.hindcast)
