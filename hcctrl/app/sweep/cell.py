"""One cell of a sweep: its run through :func:`hcctrl.app.runs.verification_run`, judged.

:func:`run_cell` is what a worker executes (a local process or a Dask worker); it never raises
on a failing run: the cell is returned with ``status = "failed"`` and the error.
"""

from __future__ import annotations

import time
from typing import Any

from hcctrl.app.runs import set_arguments, verification_run
from hcctrl.app.sweep.criteria import CRITERIA, SIGNIFICANT_FACTOR, CriteriaInputs, evaluate_criteria
from hcctrl.app.sweep.grid import Cell, SweepGrid, cell_config, cell_overrides
from hcctrl.config import Config
from hcctrl.dynamic_amplification import dynamic_amplification_factor
from hcctrl.jsonout import json_value

# the ``hcctrl simulate --json`` keys a cell keeps (the criteria's inputs and the headline)
METRIC_KEYS = ("attenuation", "cable_force_min_N", "cable_force_max_N", "cable_force_static_N",
               "slack_fraction", "snap_load_max_N", "stroke_used_m", "stroke_used_fraction",
               "end_stop_hit", "spool_max_fraction", "load_heave_std_m", "tip_heave_std_m",
               "stable", "kp")
# timing of a cell, kept in the store only: the results of a sweep do not depend on it
TIMING_KEYS = ("sim_wall_time_s", "cell_wall_time_s")


def run_cell(config: Config, grid: SweepGrid, cell: Cell) -> dict[str, Any]:
    """Run and judge one cell.

    Parameters
    ----------
    config : Config
        The sweep's base config (its ``[criteria]`` judge the run).
    grid : SweepGrid
    cell : Cell

    Returns
    -------
    dict
        A flat JSON-ready record (a row of ``cells.csv``): the cell, ``status`` (``ok`` or
        ``failed``), ``error``, ``operable``, ``limiting``, ``limiting_utilisation``,
        ``utilisation_<criterion>``, ``load_heave_significant_m``,
        ``dynamic_amplification_factor`` (F_max / F_static), the :data:`METRIC_KEYS` of
        the ``hcctrl simulate --json`` payload, the ``set`` arguments that reproduce it, and
        the :data:`TIMING_KEYS`.
    """
    started = time.perf_counter()
    overrides = cell_overrides(grid, cell)
    record: dict[str, Any] = {"hs_m": cell.hs_m, "tp_s": cell.tp_s, "length_m": cell.length_m,
                              "seed": cell.seed}
    try:
        run = verification_run(cell_config(config, grid, cell))
    except Exception as exc:  # a failing cell is a result, the sweep goes on
        record.update(status="failed", error=f"{type(exc).__name__}: {exc}", operable=False,
                      limiting="failed", limiting_utilisation=None,
                      **{f"utilisation_{c}": None for c in CRITERIA},
                      load_heave_significant_m=None, dynamic_amplification_factor=None,
                      **{k: None for k in METRIC_KEYS}, sim_wall_time_s=None)
    else:
        payload = run.payload()
        verdict = evaluate_criteria(CriteriaInputs.from_payload(payload), config.criteria)
        std = payload["load_heave_std_m"]
        record.update(status="ok", error=None, operable=verdict.operable,
                      limiting=verdict.limiting,
                      limiting_utilisation=verdict.limiting_utilisation,
                      **{f"utilisation_{c}": verdict.utilisation[c] for c in CRITERIA},
                      load_heave_significant_m=None if std is None else SIGNIFICANT_FACTOR * std,
                      dynamic_amplification_factor=dynamic_amplification_factor(
                          payload["cable_force_max_N"], payload["cable_force_static_N"]),
                      **{k: payload[k] for k in METRIC_KEYS},
                      sim_wall_time_s=payload["wall_time_s"])
    record["set"] = set_arguments(overrides)
    record["cell_wall_time_s"] = time.perf_counter() - started
    return json_value(record)
