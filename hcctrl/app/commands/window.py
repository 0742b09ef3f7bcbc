"""``hcctrl window``: weather windows of a weather-restricted operation, from a sweep.

With ``--hindcast``: per calendar month, the probability that a window of T_R starting at a
random time is workable, the mean and P90 waiting time to the next one, and the share of the
time workable. With ``--forecast``: GO or NO-GO over T_R from the forecast's first time. Both
judge against the operation's limiting H_s of the sweep (OP_LIM), reduced by the alpha factors
of ``--alpha`` (OP_WF). The engine is :mod:`hcctrl.app.window`.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from hcctrl.app.output_file import check_output_folder
from hcctrl.config import Config, load_config
from hcctrl.errors import ConfigError
from hcctrl.output_directory import prepare_output_directory

HELP = ("weather windows of the lift: waiting on weather per month from a hindcast, or GO / "
        "NO-GO from a forecast, against the operation's limiting H_s of a sweep")
EXAMPLE = ("hcctrl window --sweep sweep1 --hindcast buoy_46042_2023.txt "
           "--alpha examples/alpha_dnv_rules_examples.csv --out sweep1-window")
OUTPUTS = {"hindcast": ("window.json", "window.png"), "forecast": ("forecast.json", "forecast.png")}
OWN_FILES = frozenset(name for names in OUTPUTS.values() for name in names)
MONTHS = ("Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--sweep", metavar="DIR", required=True,
                        help="folder of an `hcctrl sweep`: its operation limit (limiting H_s "
                             "over the lowering's lengths) and its config (the lift; --set "
                             "applies on top)")
    series = parser.add_mutually_exclusive_group(required=True)
    series.add_argument("--hindcast", metavar="FILE",
                        help="metocean time series (CSV time,hs_m,tp_s or NDBC stdmet text): "
                             "monthly window probability, waiting time, share workable")
    series.add_argument("--forecast", metavar="FILE",
                        help="forecast (the same formats): GO / NO-GO over T_R from its "
                             "first time")
    parser.add_argument("--alpha", metavar="FILE",
                        help="alpha-factor table (CSV): judge against OP_WF = alpha x OP_LIM "
                             "(default alpha = 1)")
    parser.add_argument("--t-pop-h", type=float, metavar="H",
                        help="planned operation time T_POP [h] (default: the configured "
                             "lowering's duration)")
    parser.add_argument("--t-c-h", type=float, metavar="H",
                        help="contingency time T_C [h] (default T_POP); T_R = T_POP + T_C")
    parser.add_argument("--json", action="store_true", help="print the results as JSON")
    parser.add_argument("--out", metavar="DIR",
                        help="write window.json and window.png (hindcast) or forecast.json "
                             "and forecast.png (forecast) into DIR (new, empty, or an earlier "
                             "window's)")


def run(args: argparse.Namespace, config: Config) -> int:
    from hcctrl.app.sweep import load_sweep
    from hcctrl.app.sweep.store import CONFIG, SweepStore
    from hcctrl.app.window import forecast_analysis, hindcast_analysis, window_setup
    from hcctrl.jsonout import dumps
    from hcctrl.weather_restricted import read_alpha_table

    if args.config is not None:
        raise ConfigError("--config", args.config, "no --config: the lift's config is the "
                          f"sweep's ({Path(args.sweep) / CONFIG}); --set applies on top of it")
    mode = "hindcast" if args.hindcast is not None else "forecast"
    if args.out is not None:
        check_output_folder(args.out, "--out", OWN_FILES, "one of an earlier hcctrl window")
        prepare_output_directory(args.out)
    store = SweepStore.open_existing(args.sweep, field="--sweep", for_writing=False)
    lift = load_config(store.folder / CONFIG, args.overrides)
    alpha = read_alpha_table(args.alpha) if args.alpha is not None else None
    setup = window_setup(args.sweep, load_sweep(args.sweep), lift, args.t_pop_h, args.t_c_h,
                         alpha)
    if mode == "hindcast":
        analysis = hindcast_analysis(setup, args.hindcast)
        text = format_hindcast(analysis)
    else:
        analysis = forecast_analysis(setup, args.forecast)
        text = format_forecast(analysis)
    payload = dumps(analysis.to_json_dict(), indent=1) + "\n"
    written = _write_outputs(args.out, mode, payload, analysis) if args.out is not None else []
    if args.json:
        print(payload, end="")
    else:
        print(text)
        for path in written:
            print(f"wrote {path}")
    return 0


def _write_outputs(out: str, mode: str, payload: str, analysis) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    from hcctrl.app.window.plots import forecast_figure, window_figure
    from hcctrl.plotting import save_figure

    folder = Path(out)  # made ready in run(), before the computing
    json_name, figure_name = OUTPUTS[mode]
    fig = window_figure(analysis) if mode == "hindcast" else forecast_figure(analysis)
    for name, write in ((json_name, lambda p: p.write_text(payload, encoding="utf-8")),
                        (figure_name, lambda p: save_figure(fig, p, format="png"))):
        tmp = folder / (name + ".tmp")
        write(tmp)
        tmp.replace(folder / name)
    return [folder / json_name, folder / figure_name]


def _header(setup) -> list[str]:
    t = setup.times
    curve = setup.limit
    lines = [f"sweep {setup.sweep_folder} (gains {setup.sweep.grid.gains}): operation limit over "
             "L = " + ", ".join(f"{L:g}" for L in setup.sweep.limits.lengths_m) + " m",
             f"T_POP = {t.t_pop_h:.3g} h, T_C = {t.t_c_h:.3g} h, T_R = {t.t_r_h:.3g} h "
             f"({'weather restricted' if t.weather_restricted else 'NOT weather restricted'})",
             f"{setup.limit_name} [m] at T_p [s] (alpha; binding criterion):"]
    for tp, hs, a, c in zip(curve.tp_s, curve.hs_m, setup.alpha, curve.criterion):
        lines.append(f"  T_p {tp:>5g}: {hs:5.2f} m  (alpha {a:.2f}; {c})")
    lines += [f"note: {n}" for n in setup.notes]
    return lines


def _cell(value: float | None, scale: float = 1.0, fmt: str = "{:6.1f}") -> str:
    return fmt.format(scale * value) if value is not None else f"{'-':>{len(fmt.format(0.0))}}"


def format_hindcast(analysis) -> str:
    """The terminal report of a hindcast: inputs, then one line per month and the year."""
    s, st = analysis.series, analysis.statistics
    lines = _header(analysis.setup)
    lines.append(f"hindcast {s.path} ({s.kind}, {s.time_s.size} records, step "
                 f"{s.step_s / 3600:.3g} h, {s.missing} missing; {st.outside_tp_range} with T_p "
                 "outside the swept range, not workable)")
    lines.append("  month  data [h]  P(window) [%]  mean wait [h]  P90 wait [h]  workable [%]")
    for m in (*st.months, st.whole):
        name = MONTHS[m.month - 1] if m.month is not None else "all"
        lines.append(f"  {name:>5}  {m.hours_of_data:8.0f}  {_cell(m.window_probability, 100):>13}"
                     f"  {_cell(m.mean_wait_h):>13}  {_cell(m.p90_wait_h):>12}"
                     f"  {_cell(m.share_workable, 100):>12}")
    return "\n".join(lines)


def format_forecast(analysis) -> str:
    """The terminal report of a forecast: inputs, the decision and why."""
    import numpy as np

    from hcctrl.metocean import iso_utc

    d = analysis.decision
    lines = _header(analysis.setup)
    lines.append(f"forecast {analysis.series.path}: window {iso_utc(d.start_s)} to "
                 f"{iso_utc(d.end_s)} ({d.time_s.size} records)")
    if d.go:
        ratio = np.divide(d.hs_m, d.limit_hs_m, out=np.ones_like(d.hs_m), where=d.limit_hs_m > 0)
        k = int(np.argmax(ratio))
        lines.append(f"GO: every record is workable; nearest to its limit at "
                     f"{iso_utc(float(d.time_s[k]))}: H_s {d.hs_m[k]:.2f} m of "
                     f"{d.limit_hs_m[k]:.2f} m at T_p {d.tp_s[k]:.3g} s ({d.binding_criterion})")
    else:
        lines.append(f"NO-GO: first failure at {iso_utc(d.first_failure_s)} "
                     f"({d.binding_criterion})")
    return "\n".join(lines)
