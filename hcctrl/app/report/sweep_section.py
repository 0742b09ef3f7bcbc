"""The report's operability section: the map of an existing ``hcctrl sweep`` folder, its
limiting H_s, and the dynamic amplification of the configured sea with and without the
compensator against the code's in-air DAF.

The DAF table uses the report's own irregular-sea runs (P control only, and with tension
feedback) and one more run of the same sea with the passive system alone (the active cylinder
off), made here: the uncompensated load beside the compensated one.
"""

from __future__ import annotations

from typing import Any, Callable, Mapping

from matplotlib.figure import Figure as MplFigure

from hcctrl.app.report.document import Figure, Paragraph, Section, Table
from hcctrl.app.report.figures import new_figure
from hcctrl.app.report.plan import RunRecord, RunSpec, run_spec
from hcctrl.app.sweep import SweepResult
from hcctrl.app.sweep.plots import (
    plot_dynamic_amplification,
    plot_limiting_hs,
    plot_operability_map,
)
from hcctrl.config import Config
from hcctrl.dynamic_amplification import (
    REFERENCE,
    dynamic_amplification_factor,
    offshore_in_air_daf,
)

Save = Callable[[str, Callable[[], MplFigure], str], Figure]
PASSIVE_ONLY = RunSpec("irregular_passive_only", "Irregular sea, passive system alone",
                       {"active.enabled": False, "balance_valve.enabled": False})
DAF_RUNS = (("irregular_p", "active, P control only"),
            ("irregular_tension", "active, with cable-tension feedback"))


def _daf(record: RunRecord) -> float | None:
    m = record.run.metrics
    return dynamic_amplification_factor(m.cable_force_max_N, m.cable_force_static_N)


def _daf_rows(config: Config, records: Mapping[str, RunRecord]) -> list[tuple[str, str, float | None]]:
    """(case, set arguments, DAF) of the configured sea: passive alone, P only, tension."""
    rows = []
    if config.passive.enabled:
        base = records["irregular_p"].config.replace(**PASSIVE_ONLY.overrides)
        passive = run_spec(PASSIVE_ONLY, base)
        rows.append(("passive system alone (no active compensation)",
                     " ".join([*records["irregular_p"].spec.set_args(), *PASSIVE_ONLY.set_args()]),
                     _daf(passive)))
    for key, name in DAF_RUNS:
        rows.append((name, " ".join(records[key].spec.set_args()), _daf(records[key])))
    return rows


def sweep_section(result: SweepResult, folder: str, save: Save, config: Config,
                  records: Mapping[str, RunRecord]) -> tuple[Section, dict[str, Any]]:
    """The section and its ``summary.json`` entry.

    Parameters
    ----------
    result : SweepResult
        :func:`hcctrl.app.sweep.summarize` of the sweep folder.
    folder : str
        The sweep folder, as named on the command line.
    save : callable
        Saves a figure into the report (``name, draw, caption -> Figure``).
    config : Config
        The report's config (its load gives the reference DAF).
    records : mapping
        The report's runs by key (``irregular_p`` and ``irregular_tension`` are used).
    """
    g = result.grid
    limits = result.limits
    reference = offshore_in_air_daf(config.load.mass_kg)
    gains = ("the configured controller" if g.gains == "configured" else
             "the cable-tension feedback the design recommends at each length (" + ", ".join(
                 f"{t.length_m:g} m: K_I = {t.integral_gain:.3g}, K_P = {t.proportional_gain:.3g}"
                 for t in g.tension_gains) + ")")

    def draw_limiting() -> MplFigure:
        fig, ax = new_figure(8.5, 4.5)
        plot_limiting_hs(limits, ax=ax)
        return fig

    def draw_daf() -> MplFigure:
        fig, ax = new_figure()
        plot_dynamic_amplification(g, result.points, reference, "0027/ND offshore in air", ax=ax)
        return fig

    daf_rows = _daf_rows(config, records)
    rows = [[f"{length:g}", *[f"{h:g}" if h is not None else "–" for h in hs]]
            for length, hs in result.allowable.items()]
    limit_rows = [[f"{L:g}" if L != "operation" else "operation",
                   *[f"{h:.2f} ({c})" for h, c in zip(curve.hs_m, curve.criterion)]]
                  for L, curve in [*limits.per_length.items(), ("operation", limits.curve)]]
    blocks: list = [
        Paragraph(f"Sweep {folder}: {len(result.cells)} of {len(g.cells())} runs finished "
                  f"({len(g.hs_m)} H_s × {len(g.tp_s)} T_p × {len(g.length_m)} cable lengths × "
                  f"{len(g.seeds)} seeds, {g.spectrum} spectrum), {result.failed} failed, with "
                  f"{gains}. A grid point is operable when every seed passes every [criteria] "
                  "check (slack, maximum tension, stroke, spool, residual load heave, "
                  "stability); the allowable H_s is the highest below which every point is "
                  "operable. Each panel shades an operable point by its highest utilisation "
                  "(value / limit of the criterion nearest its limit) and colours a point "
                  "that is not operable by the criterion that failed."),
        Table(["L [m] \\ T_p [s]", *[f"{tp:g}" for tp in g.tp_s]], rows,
              "Allowable H_s [m] (– = not even the lowest H_s of the grid)"),
        save("operability_map", lambda: plot_operability_map(g, result.points, limits),
             "Operability map: one panel per cable length; operable points shaded by their "
             "highest utilisation, the others coloured by the criterion that failed; the "
             "limiting H_s of the length (solid) and of the operation (dashed)"),
        Table(["L [m] \\ T_p [s]", *[f"{tp:g}" for tp in g.tp_s]], limit_rows,
              "Limiting H_s [m] (binding criterion): each criterion's utilisation "
              "interpolated linearly in H_s to 1 between the last operable and the first "
              "failing point, never above a failing point; grid_top = every swept H_s "
              "operable. The operation takes the lowest over the lengths "
              + ", ".join(f"{L:g}" for L in limits.lengths_m) + " m"
              + (" (in the lowering's range)" if limits.within_lowering else
                 " (none lies in the lowering's range: all are used)")),
        save("limiting_hs", draw_limiting, "Limiting H_s against T_p per cable length and for "
             "the operation; markers coloured by the binding criterion"),
        Table(["case (configured sea)", "DAF = F_max / F_static", "reproduce with --set"],
              [[case, f"{d:.3f}" if d is not None else "–", sets] for case, sets, d in daf_rows]
              + [[f"{REFERENCE}, W = {config.load.mass_kg / 1e3:g} t", f"{reference:.2f}", "–"]],
              "Dynamic amplification of the configured sea at the configured cable length "
              f"({config.cable.length_m:g} m), uncompensated beside compensated; the code's "
              "factor is for a lift in air, a reference, not this lift's limit"),
        save("dynamic_amplification", draw_daf,
             "Dynamic amplification F_max / F_static of the sweep's cells against H_s, with "
             "the 0027/ND offshore in-air DAF of the load as a reference line")]
    if result.operability is not None:
        blocks.insert(2, Table(["cable length [m]", "share of time operable"],
                               [[f"{L:g}", f"{100 * s:.1f} %"] for L, s in
                                result.operability.items()],
                               f"Weather window at the site of {result.scatter}"))
    payload = result.to_json_dict()
    summary = {"folder": folder, "gains": g.gains, "cells_finished": len(result.cells),
               "cells_failed": result.failed,
               "allowable_hs": payload["allowable_hs"], "limiting_hs": payload["limiting_hs"],
               "operability": payload.get("operability"),
               "dynamic_amplification": {
                   "reference_daf": reference, "reference": REFERENCE,
                   "configured_sea": [{"case": c, "set": s, "daf": d} for c, s, d in daf_rows]}}
    return Section("Operability", blocks), summary
