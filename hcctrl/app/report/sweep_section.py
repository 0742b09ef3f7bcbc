"""The report's operability section: the map of an existing ``hcctrl sweep`` folder, its
limiting H_s, and the dynamic amplification of the configured sea with and without the
compensator against the code's in-air DAF.

The DAF table uses the report's own irregular-sea runs (P control only, and with tension
feedback) and one more run of the same sea with the passive system alone (the active cylinder
off), made here: the uncompensated load beside the compensated one.

The report's task :func:`operability_study` computes the :class:`OperabilityStudy`;
:func:`operability_section` writes the section from it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Mapping

from matplotlib.figure import Figure as MplFigure

from hcctrl.app.report.document import Figure, Paragraph, Section, Table
from hcctrl.app.report.figures import new_figure
from hcctrl.app.report.plan import RunRecord, RunSpec, run_spec
from hcctrl.app.sweep import SweepResult
from hcctrl.app.sweep.plots import (
    dynamic_amplification_plot,
    limiting_hs_plot,
    operability_map_figure,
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
FIGURES = ("operability_map", "limiting_hs", "dynamic_amplification")
DAF_RUNS = (("irregular_p", "active, P control only"),
            ("irregular_tension", "active, with cable-tension feedback"))


def _daf(record: RunRecord) -> float | None:
    m = record.run.metrics
    return dynamic_amplification_factor(m.cable_force_max_N, m.cable_force_static_N)


@dataclass(frozen=True)
class DafCase:
    """The dynamic amplification of one run of the configured sea.

    Attributes
    ----------
    case : str
        What runs (passive alone, P only, tension feedback).
    set_args : str
        The ``--set`` arguments that reproduce it.
    daf : float or None
        F_max / F_static (None when the run has no static force).
    """

    case: str
    set_args: str
    daf: float | None


@dataclass(frozen=True, eq=False)
class OperabilityStudy:
    """The operability section's content: a sweep's results, the DAF of the configured sea,
    the figures.

    Attributes
    ----------
    folder : str
        The sweep folder, as named on the command line.
    result : SweepResult
    config : Config
        The report's config.
    reference_daf : float
        The code's in-air DAF of the load (:data:`REFERENCE`).
    daf_cases : tuple of DafCase
        Passive alone (with a passive system), P only, tension feedback.
    figures : mapping
        :data:`FIGURES` -> the saved figure.
    """

    folder: str
    result: SweepResult
    config: Config
    reference_daf: float
    daf_cases: tuple[DafCase, ...]
    figures: Mapping[str, Figure]

    def to_json_dict(self) -> dict[str, Any]:
        """``summary.json`` ``sweep``: the folder, its allowable and limiting H_s (as in its
        ``sweep.json``) and the DAF table."""
        swept = self.result.to_json_dict()
        return {"folder": self.folder, "gains": self.result.grid.gains,
                "cells_finished": len(self.result.cells), "cells_failed": self.result.failed,
                **{key: swept.get(key) for key in ("allowable_hs", "limiting_hs",
                                                    "operability")},
                "dynamic_amplification": {
                    "reference_daf": self.reference_daf, "reference": REFERENCE,
                    "configured_sea": [{"case": c.case, "set": c.set_args, "daf": c.daf}
                                       for c in self.daf_cases]}}


def _daf_cases(config: Config, records: Mapping[str, RunRecord]) -> tuple[DafCase, ...]:
    """The configured sea: passive alone (a run of its own), P only, tension feedback."""
    cases = []
    if config.passive.enabled:
        base = records["irregular_p"].config.replace(**PASSIVE_ONLY.overrides)
        passive = run_spec(PASSIVE_ONLY, base)
        cases.append(DafCase("passive system alone (no active compensation)",
                             " ".join([*records["irregular_p"].spec.set_args(),
                                       *PASSIVE_ONLY.set_args()]), _daf(passive)))
    for key, name in DAF_RUNS:
        cases.append(DafCase(name, " ".join(records[key].spec.set_args()), _daf(records[key])))
    return tuple(cases)


def operability_study(result: SweepResult, folder: str, save: Save, config: Config,
                      records: Mapping[str, RunRecord]) -> OperabilityStudy:
    """The sweep's figures and the DAF of the configured sea (one run of its own).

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
    g, limits = result.grid, result.limits
    reference = offshore_in_air_daf(config.load.mass_kg)

    def draw_limiting() -> MplFigure:
        fig, ax = new_figure(8.5, 4.5)
        limiting_hs_plot(limits, ax=ax)
        return fig

    def draw_daf() -> MplFigure:
        fig, ax = new_figure()
        dynamic_amplification_plot(g, result.points, reference, "0027/ND offshore in air", ax=ax)
        return fig

    figures = {
        "operability_map": save(
            "operability_map", lambda: operability_map_figure(g, result.points, limits),
            "Operability map: one panel per cable length; operable points shaded by their "
            "highest utilisation, the others coloured by the criterion that failed; the "
            "limiting H_s of the length (solid) and of the operation (dashed)"),
        "limiting_hs": save("limiting_hs", draw_limiting, "Limiting H_s against T_p per cable "
                            "length and for the operation; markers coloured by the binding "
                            "criterion"),
        "dynamic_amplification": save(
            "dynamic_amplification", draw_daf,
            "Dynamic amplification F_max / F_static of the sweep's cells against H_s, with "
            "the 0027/ND offshore in-air DAF of the load as a reference line")}
    return OperabilityStudy(folder=folder, result=result, config=config,
                            reference_daf=reference, daf_cases=_daf_cases(config, records),
                            figures=figures)


def operability_section(study: OperabilityStudy) -> Section:
    """The section "Operability"."""
    result, config, f = study.result, study.config, study.figures
    g, limits = result.grid, result.limits
    gains = ("the configured controller" if g.gains == "configured" else
             "the cable-tension feedback the design recommends at each length (" + ", ".join(
                 f"{t.length_m:g} m: K_I = {t.integral_gain:.3g}, K_P = {t.proportional_gain:.3g}"
                 for t in g.tension_gains) + ")")
    rows = [[f"{length:g}", *[f"{h:g}" if h is not None else "–" for h in hs]]
            for length, hs in result.allowable.items()]
    limit_rows = [[f"{L:g}" if L != "operation" else "operation",
                   *[f"{h:.2f} ({c})" for h, c in zip(curve.hs_m, curve.criterion)]]
                  for L, curve in [*limits.per_length.items(), ("operation", limits.curve)]]
    blocks: list = [
        Paragraph(f"Sweep {study.folder}: {len(result.cells)} of {len(g.cells())} runs finished "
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
        f["operability_map"],
        Table(["L [m] \\ T_p [s]", *[f"{tp:g}" for tp in g.tp_s]], limit_rows,
              "Limiting H_s [m] (binding criterion): each criterion's utilisation "
              "interpolated linearly in H_s to 1 between the last operable and the first "
              "failing point, never above a failing point; grid_top = every swept H_s "
              "operable. The operation takes the lowest over the lengths "
              + ", ".join(f"{L:g}" for L in limits.lengths_m) + " m"
              + (" (in the lowering's range)" if limits.within_lowering else
                 " (none lies in the lowering's range: all are used)")),
        f["limiting_hs"],
        Table(["case (configured sea)", "DAF = F_max / F_static", "reproduce with --set"],
              [[c.case, f"{c.daf:.3f}" if c.daf is not None else "–", c.set_args]
               for c in study.daf_cases]
              + [[f"{REFERENCE}, W = {config.load.mass_kg / 1e3:g} t",
                  f"{study.reference_daf:.2f}", "–"]],
              "Dynamic amplification of the configured sea at the configured cable length "
              f"({config.cable.length_m:g} m), uncompensated beside compensated; the code's "
              "factor is for a lift in air, a reference, not this lift's limit"),
        f["dynamic_amplification"]]
    if result.operability is not None:
        blocks.insert(2, Table(["cable length [m]", "share of time operable"],
                               [[f"{L:g}", f"{100 * s:.1f} %"] for L, s in
                                result.operability.items()],
                               f"Weather window at the site of {result.scatter}"))
    return Section("Operability", blocks)
