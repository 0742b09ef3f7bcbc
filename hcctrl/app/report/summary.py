"""``summary.json``: every number of the report, machine-readable.

It nests the exact payloads of ``hcctrl sea --json``, ``hcctrl design --json`` and, per run,
``hcctrl simulate --json`` with the ``--set`` overrides that reproduce it; each section's
entry is its typed result's ``to_json_dict`` (the keys are in the README).
"""

from __future__ import annotations

from typing import Any

from hcctrl import __version__
from hcctrl.app.report.document import Document
from hcctrl.app.report.results import ReportResults


def summary_json(results: ReportResults, doc: Document) -> dict[str, Any]:
    """The ``summary.json`` dict of a report (``wall_time_s`` is added by the writer, which
    writes it through :func:`hcctrl.jsonout.dumps`)."""
    r = results
    return {
        "hcctrl_version": __version__,
        "config_source": r.config.source,
        "config": r.config.to_dict(),
        "sea": r.sea.to_json_dict(),
        "design": r.design.to_json_dict(),
        "tension_gain_schedule": r.schedule.rows(),
        "linearization": r.linearization.to_json_dict(),
        "simulations": {
            key: {"title": rec.spec.title, "overrides": rec.spec.overrides,
                  "set": rec.spec.set_args(), "results": rec.run.payload()}
            for key, rec in r.records.items()},
        "prediction_vs_verification": [c.to_json_dict() for c in r.comparisons],
        "thesis_checks": None if r.thesis is None else [t.to_json_dict() for t in r.thesis],
        "lowering": r.lowering.to_json_dict(),
        "tension_drift": r.drift.to_json_dict(),
        "robustness": r.robustness.to_json_dict(),
        "sensing_and_valve": r.sensing.to_json_dict(),
        "sweep": None if r.sweep is None else r.sweep.to_json_dict(),
        "weather_window": None if r.weather is None else r.weather.to_json_dict(),
        "verdict": r.verdict.to_json_dict(),
        "figures": [f.path.name for f in doc.figures()],
    }
