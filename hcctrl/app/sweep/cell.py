"""One cell of a sweep: its run through :func:`hcctrl.app.runs.verification_run`, judged.

:func:`run_cell` is what a worker executes (a local process or a Dask worker); it never raises
on a failing run: the cell is returned with ``status = "failed"`` and the error. The judgement
is the run's own (:func:`sim.judge.judge_window` through its metrics): a cell is operable
exactly when ``hcctrl simulate`` of its ``set`` list says ``operable``, and the report's
verdict judges its runs the same way. :class:`CellRecord` is the typed result; JSON (the
store ``cells.jsonl``, ``sweep.json``, ``cells.csv``) is made and read only at the edge,
:meth:`CellRecord.to_json_dict` and :meth:`CellRecord.from_json_dict`.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Any, Mapping

from hcctrl.app.sweep.grid import Cell, SweepGrid, cell_config, cell_overrides
from hcctrl.config import CRITERIA, Config
from hcctrl.dynamic_amplification import dynamic_amplification_factor

# the ``hcctrl simulate --json`` values a cell keeps (the criteria's inputs and the headline)
METRIC_KEYS = ("attenuation", "cable_force_min_N", "cable_force_max_N", "cable_force_static_N",
               "slack_fraction", "snap_load_max_N", "stroke_used_m", "stroke_used_fraction",
               "end_stop_hit", "spool_max_fraction", "load_heave_std_m", "tip_heave_std_m",
               "stable", "kp")


@dataclass(frozen=True)
class CellRecord:
    """One finished cell and seed: a line of ``cells.jsonl``, a row of ``cells.csv``.

    Numbers that are not finite (an unstable run's unbounded utilisation, a value a failed
    run does not have) are None, as they are stored.

    Attributes
    ----------
    hs_m, tp_s, length_m : float
        The cell's sea state [m, s] and cable length [m].
    seed : int
        Its ``sea.seed``.
    status : str
        ``"ok"``, or ``"failed"`` when the run raised.
    error : str or None
        The exception of a failed run.
    operable : bool
        The run passes every criterion (:data:`sim.judge.CRITERIA`).
    limiting : str
        The criterion with the largest utilisation, ``"failed"`` for a failed run.
    limiting_utilisation : float or None
    utilisation : mapping
        u = value / limit per criterion (None: unbounded, i.e. unstable, or failed).
    load_heave_significant_m : float or None
        4 sigma(z_lo - trend) [m].
    dynamic_amplification_factor : float or None
        F_max / F_static.
    attenuation ... kp
        The :data:`METRIC_KEYS` values of ``hcctrl simulate --json``.
    set : tuple of str
        The ``--set`` arguments with which ``hcctrl simulate`` reproduces the run.
    sim_wall_time_s, cell_wall_time_s : float or None
        Timing, kept in the store only: the results of a sweep do not depend on it [s].
    """

    hs_m: float
    tp_s: float
    length_m: float
    seed: int
    status: str
    error: str | None
    operable: bool
    limiting: str
    limiting_utilisation: float | None
    utilisation: Mapping[str, float | None]
    load_heave_significant_m: float | None
    dynamic_amplification_factor: float | None
    attenuation: float | None
    cable_force_min_N: float | None
    cable_force_max_N: float | None
    cable_force_static_N: float | None
    slack_fraction: float | None
    snap_load_max_N: float | None
    stroke_used_m: float | None
    stroke_used_fraction: float | None
    end_stop_hit: bool | None
    spool_max_fraction: float | None
    load_heave_std_m: float | None
    tip_heave_std_m: float | None
    stable: bool | None
    kp: float | None
    set: tuple[str, ...]
    sim_wall_time_s: float | None
    cell_wall_time_s: float | None

    @property
    def ok(self) -> bool:
        """The run finished (it may still not be operable)."""
        return self.status == "ok"

    def to_json_dict(self, timing: bool = True) -> dict[str, Any]:
        """The stored record (keys of ``sweep.json``'s ``cells``; with ``timing`` also
        ``sim_wall_time_s`` and ``cell_wall_time_s``, as in ``cells.jsonl``)."""
        out: dict[str, Any] = {
            "hs_m": self.hs_m, "tp_s": self.tp_s, "length_m": self.length_m, "seed": self.seed,
            "status": self.status, "error": self.error, "operable": self.operable,
            "limiting": self.limiting, "limiting_utilisation": self.limiting_utilisation,
            **{f"utilisation_{c}": self.utilisation[c] for c in CRITERIA},
            "load_heave_significant_m": self.load_heave_significant_m,
            "dynamic_amplification_factor": self.dynamic_amplification_factor,
            **{k: getattr(self, k) for k in METRIC_KEYS}}
        if timing:
            out["sim_wall_time_s"] = self.sim_wall_time_s
        out["set"] = list(self.set)
        if timing:
            out["cell_wall_time_s"] = self.cell_wall_time_s
        return out

    @classmethod
    def from_json_dict(cls, record: Mapping[str, Any]) -> "CellRecord":
        """Parse a stored record (a line of ``cells.jsonl``), also one written before the DAF
        was stored (it is derived from the forces then).

        Raises
        ------
        KeyError
            A key of the record is missing.
        """
        daf = (record["dynamic_amplification_factor"] if "dynamic_amplification_factor" in record
               else dynamic_amplification_factor(record["cable_force_max_N"],
                                                 record["cable_force_static_N"]))
        return cls(hs_m=record["hs_m"], tp_s=record["tp_s"], length_m=record["length_m"],
                   seed=record["seed"], status=record["status"], error=record["error"],
                   operable=record["operable"], limiting=record["limiting"],
                   limiting_utilisation=record["limiting_utilisation"],
                   utilisation={c: record[f"utilisation_{c}"] for c in CRITERIA},
                   load_heave_significant_m=record["load_heave_significant_m"],
                   dynamic_amplification_factor=daf,
                   **{k: record[k] for k in METRIC_KEYS}, set=tuple(record["set"]),
                   sim_wall_time_s=record.get("sim_wall_time_s"),
                   cell_wall_time_s=record.get("cell_wall_time_s"))


def _finite(value: float | None) -> float | None:
    """A number as stored: None when it is not finite."""
    return None if value is None or not math.isfinite(value) else float(value)


def run_cell(config: Config, grid: SweepGrid, cell: Cell) -> CellRecord:
    """Run and judge one cell.

    Parameters
    ----------
    config : Config
        The sweep's base config (its ``[criteria]`` judge the run).
    grid : SweepGrid
    cell : Cell

    Returns
    -------
    CellRecord
        The run's judgement (its metrics), or ``status = "failed"`` with the error.
    """
    # the run's stack (sim, analysis) is imported here, not with the module: reading a stored
    # sweep's records (hcctrl window, report --sweep) needs none of it
    from hcctrl.app.runs import set_arguments, verification_run
    from sim.judge import SIGNIFICANT_FACTOR

    started = time.perf_counter()
    where = dict(hs_m=cell.hs_m, tp_s=cell.tp_s, length_m=cell.length_m, seed=cell.seed,
                 set=tuple(set_arguments(cell_overrides(grid, cell))))
    try:
        run = verification_run(cell_config(config, grid, cell))
    except Exception as exc:  # a failing cell is a result, the sweep goes on
        return CellRecord(**where, status="failed", error=f"{type(exc).__name__}: {exc}",
                          operable=False, limiting="failed", limiting_utilisation=None,
                          utilisation={c: None for c in CRITERIA},
                          load_heave_significant_m=None, dynamic_amplification_factor=None,
                          **{k: None for k in METRIC_KEYS}, sim_wall_time_s=None,
                          cell_wall_time_s=time.perf_counter() - started)
    m = run.metrics
    values = {k: _finite(getattr(m, k)) for k in METRIC_KEYS
              if k not in ("end_stop_hit", "stable", "kp")}
    return CellRecord(**where, status="ok", error=None, operable=m.operable,
                      limiting=m.limiting, limiting_utilisation=_finite(m.limiting_utilisation),
                      utilisation={c: _finite(m.utilisation[c]) for c in CRITERIA},
                      load_heave_significant_m=_finite(SIGNIFICANT_FACTOR * m.load_heave_std_m),
                      dynamic_amplification_factor=_finite(m.dynamic_amplification_factor),
                      **values, end_stop_hit=m.end_stop_hit, stable=m.stable,
                      kp=_finite(run.gains.kp), sim_wall_time_s=m.wall_time_s,
                      cell_wall_time_s=time.perf_counter() - started)
