"""Files of a run: the time series as CSV, the metrics as JSON and the run figures as PNG."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from hcctrl.output_directory import prepare_output_directory
from sim.plots import save_run_figures

if TYPE_CHECKING:
    from sim.metrics import Metrics
    from sim.result import SimulationResult

TIMESERIES_CSV = "timeseries.csv"
METRICS_JSON = "metrics.json"


@dataclass(frozen=True)
class RunOutputs:
    """Where the files of one run were written.

    Attributes
    ----------
    directory : Path
    timeseries_csv : Path
    metrics_json : Path
    figures : dict
        Figure name -> PNG path.
    """

    directory: Path
    timeseries_csv: Path
    metrics_json: Path
    figures: dict[str, Path]

    def all_paths(self) -> list[Path]:
        """Every written file."""
        return [self.timeseries_csv, self.metrics_json, *self.figures.values()]


def write_timeseries_csv(result: SimulationResult, path: str | Path) -> Path:
    """Write ``time_s`` and every series channel as CSV; the header names carry the units.

    Parameters
    ----------
    result : SimulationResult
    path : str or Path

    Returns
    -------
    Path
    """
    names = list(result.series)
    columns = np.column_stack([result.time_s] + [result.series[n] for n in names])
    np.savetxt(path, columns, delimiter=",", header=",".join(["time_s", *names]),
               comments="", fmt="%.9g")
    return Path(path)


def write_run_outputs(result: SimulationResult, metrics: Metrics,
                      directory: str | Path) -> RunOutputs:
    """Write the CSV time series, the metrics JSON and all run figures into ``directory``.

    Parameters
    ----------
    result : SimulationResult
    metrics : Metrics
        ``compute_metrics(result)``.
    directory : str or Path
        Created when missing.

    Returns
    -------
    RunOutputs
    """
    directory = prepare_output_directory(directory)
    csv_path = write_timeseries_csv(result, directory / TIMESERIES_CSV)
    metrics_path = directory / METRICS_JSON
    metrics_path.write_text(json.dumps(metrics.to_json_dict(), indent=2) + "\n")
    figures = save_run_figures(result, directory)
    return RunOutputs(directory=directory, timeseries_csv=csv_path, metrics_json=metrics_path,
                      figures=figures)
