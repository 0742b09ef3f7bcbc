"""Measured vessel-motion logs (``vessel.motion = "file"``): reading, checking, resampling.

Format: a CSV file with a header row naming the columns; ``#`` starts a comment line.
Required columns ``time_s`` [s] and ``heave_m`` [m, up]; optional ``roll_rad`` and
``pitch_rad`` [rad] in :mod:`hcctrl.rao`'s axes (roll about x forward, positive lifts port; pitch
about y to port, positive bow down), zero when absent. Other columns are ignored.

Time must be strictly increasing. A log may be sampled unevenly; it is resampled (linear
interpolation) onto a uniform grid from the first to the last sample, at the median step
rounded so that a whole number of steps spans the log. A step longer than ``MAX_GAP_FACTOR``
times the median is a gap (dropped samples) and is rejected rather than bridged. Time is
shifted to start at 0.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hcctrl.errors import ConfigError
from hcctrl.textfile import read_text

FIELD = "vessel.file"
REQUIRED = ("time_s", "heave_m")
OPTIONAL = ("roll_rad", "pitch_rad")
MAX_GAP_FACTOR = 3.0
MIN_SAMPLES = 4


@dataclass(frozen=True, eq=False)
class MotionLog:
    """A motion log on a uniform time grid starting at 0.

    Attributes
    ----------
    time_s : ndarray
        Uniform time grid [s], starting at 0.
    heave_m, roll_rad, pitch_rad : ndarray
        Heave [m], roll [rad] and pitch [rad] on that grid (zeros where not logged).
    """

    time_s: np.ndarray
    heave_m: np.ndarray
    roll_rad: np.ndarray
    pitch_rad: np.ndarray

    def at_point(self, x_m: float, y_m: float) -> np.ndarray:
        """Vertical motion of the vessel point (x, y): heave + y roll - x pitch [m]."""
        return self.heave_m + y_m * self.roll_rad - x_m * self.pitch_rad

    @property
    def duration_s(self) -> float:
        """Length of the log [s]."""
        return float(self.time_s[-1])


def read_motion_log(path: str | Path, field: str = FIELD) -> MotionLog:
    """Read, check and resample a motion log (format in the module docstring).

    Parameters
    ----------
    path : str or Path
        The CSV file.
    field : str
        Config field named in errors.

    Returns
    -------
    MotionLog

    Raises
    ------
    ConfigError
        Unreadable file, missing column, non-numeric value, fewer than 4 samples,
        non-increasing time, or a gap in time.
    """
    text = read_text(path, field, "CSV motion log")
    rows = [r for r in csv.reader(text.splitlines()) if r and not r[0].lstrip().startswith("#")]
    if not rows:
        raise ConfigError(field, str(path),
                          "expected a header row time_s,heave_m[,roll_rad,pitch_rad]")
    header = [h.strip() for h in rows[0]]
    missing = [c for c in REQUIRED if c not in header]
    if missing:
        raise ConfigError(field, str(path), f"missing column(s) {', '.join(missing)}: expected a "
                          f"header with time_s and heave_m (optional roll_rad, pitch_rad); "
                          f"found {', '.join(header)}")
    wanted = [c for c in REQUIRED + OPTIONAL if c in header]
    index = [header.index(c) for c in wanted]
    data = np.empty((len(rows) - 1, len(wanted)))
    for n, row in enumerate(rows[1:]):
        try:
            data[n] = [float(row[i]) for i in index]
        except (ValueError, IndexError):
            raise ConfigError(field, str(path), f"expected numbers in columns {', '.join(wanted)} "
                              f"(line {n + 2} of the data: {','.join(row)})") from None
    if not np.all(np.isfinite(data)):
        raise ConfigError(field, str(path), "expected finite numbers (found NaN or inf)")
    if data.shape[0] < MIN_SAMPLES:
        raise ConfigError(field, str(path), f"expected at least {MIN_SAMPLES} samples")
    columns = dict(zip(wanted, data.T))
    t = columns["time_s"]
    dt = np.diff(t)
    if np.any(dt <= 0.0):
        i = int(np.flatnonzero(dt <= 0.0)[0])
        raise ConfigError(field, str(path), f"expected strictly increasing time_s (non-monotonic "
                          f"at t = {t[i + 1]:g} s after {t[i]:g} s)")
    step = float(np.median(dt))
    if np.any(dt > MAX_GAP_FACTOR * step):
        i = int(np.flatnonzero(dt > MAX_GAP_FACTOR * step)[0])
        raise ConfigError(field, str(path), f"expected no gaps in time_s: {dt[i]:g} s between "
                          f"t = {t[i]:g} s and {t[i + 1]:g} s is more than {MAX_GAP_FACTOR:g} x "
                          f"the median step {step:g} s")
    # Whole steps between the first and the last sample, so that the grid ends exactly at the
    # last sample: stepping by the median itself loses the last sample to rounding (a 600 s
    # log came out 599.99 s long).
    count = int(round((t[-1] - t[0]) / step)) + 1
    grid = np.linspace(t[0], t[-1], count)
    resampled = {c: np.interp(grid, t, columns[c]) if c in columns else np.zeros(grid.size)
                 for c in ("heave_m",) + OPTIONAL}
    return MotionLog(time_s=grid - t[0], **resampled)
