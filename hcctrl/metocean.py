"""Metocean time series (a hindcast or a forecast): H_s and T_p over time, read from a file.

Two formats, told apart by their first line (either may be gzip-compressed, e.g. NDBC's
``.txt.gz`` downloads):

* **CSV** with a header row naming at least ``time``, ``hs_m`` and ``tp_s`` (any order, other
  columns ignored; lines starting with ``#`` are comments). ``time`` is ISO 8601
  (``2024-01-31T18:00``, a space instead of ``T``, seconds optional); times without a zone are
  UTC, times with one (``Z``, ``+01:00``) are converted to UTC; a file must not mix the two.
* **NDBC standard meteorological** text (the US National Data Buoy Center's ``stdmet`` files,
  historical or realtime): whitespace columns under a header naming ``YY``/``YYYY``, ``MM``,
  ``DD``, ``hh``, optionally ``mm``, and ``WVHT`` (H_s [m]) and ``DPD`` (dominant wave period,
  the spectral peak T_p [s]); times are UTC; two-digit years are 19xx. A realtime file (newest
  first) is read in reverse.

Missing values (an empty CSV cell, ``nan``; NDBC's ``MM`` and its ``99.0`` sentinel) drop the
record; the statistics then see a gap there (:mod:`hcctrl.weather_window`). Text must be UTF-8
(a UTF-8 byte-order mark is accepted). Everything else that is not a clean series -- another
encoding, a malformed or negative value, inf, times out of order or repeated -- is refused with
a :class:`~hcctrl.errors.ConfigError` naming the file and line.
"""

from __future__ import annotations

import csv
import gzip
import io
import math
from collections import Counter
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

from hcctrl import textfile
from hcctrl.errors import ConfigError

CSV_COLUMNS = ("time", "hs_m", "tp_s")
NDBC_MISSING_TEXT = "MM"
NDBC_MISSING_FROM = 99.0  # NDBC's sentinel for a missing WVHT / DPD (99.00)
CSV_MISSING_TEXT = frozenset({"", "nan", "na", "n/a", "mm"})
_UTF16_32_BOMS = (b"\xff\xfe", b"\xfe\xff")


@dataclass(frozen=True)
class MetoceanSeries:
    """A metocean time series with its missing records dropped.

    Attributes
    ----------
    path : str
        The file read.
    kind : str
        ``"csv"`` or ``"ndbc"``.
    time_s : ndarray of int64
        Record times, seconds since 1970-01-01 UTC, strictly increasing.
    hs_m, tp_s : ndarray
        Significant wave height [m] and peak period [s] of each record.
    step_s : float
        The nominal time step: the most common spacing of the records [s].
    missing : int
        Records dropped for a missing H_s or T_p.
    """

    path: str
    kind: str
    time_s: np.ndarray
    hs_m: np.ndarray
    tp_s: np.ndarray
    step_s: float
    missing: int

    @property
    def end_s(self) -> float:
        """End of the covered time: the last record plus one step [s since the epoch]."""
        return float(self.time_s[-1]) + self.step_s

    @property
    def duration_s(self) -> float:
        """Covered time, first record to :attr:`end_s` [s]."""
        return self.end_s - float(self.time_s[0])


def iso_utc(time_s: float) -> str:
    """ISO 8601 text of a UTC time in seconds since the epoch (``2024-01-31T18:00:00Z``)."""
    return datetime.fromtimestamp(time_s, tz=timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")


def _error(field: str, path: str | Path, line: int | None, allowed: str) -> ConfigError:
    return ConfigError(field, f"{path}:{line}" if line is not None else str(path), allowed)


def _decode(data: bytes, field: str, path: str | Path) -> str:
    """UTF-8 text of the file's bytes (gunzipped; a UTF-8 BOM dropped)."""
    if data[:2] == b"\x1f\x8b":
        try:
            with gzip.GzipFile(fileobj=io.BytesIO(data)) as unpacked:
                data = unpacked.read(textfile.MAX_FILE_BYTES + 1)
        except (OSError, EOFError) as exc:
            raise _error(field, path, None, f"expected a readable gzip file ({exc})") from None
        if len(data) > textfile.MAX_FILE_BYTES:
            raise _error(field, path, None, f"expected a gzip file of at most "
                         f"{textfile.MAX_FILE_BYTES / 2**20:g} MiB unpacked")
    if data.startswith(_UTF16_32_BOMS):
        raise _error(field, path, 1, "expected UTF-8 text (the file is UTF-16 or UTF-32: save "
                     "it as UTF-8)")
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data[:exc.start].count(b"\n") + 1
        raise _error(field, path, line, f"expected UTF-8 text (byte 0x{data[exc.start]:02x} is "
                     "not UTF-8: another encoding such as Latin-1? save the file as UTF-8)"
                     ) from None


def read_metocean(path: str | Path, field: str = "--hindcast") -> MetoceanSeries:
    """Read a metocean time series in either format of the module docstring.

    Parameters
    ----------
    path : str or Path
    field : str
        The option named in errors (``--hindcast``, ``--forecast``).

    Returns
    -------
    MetoceanSeries

    Raises
    ------
    ConfigError
        Unreadable, not UTF-8, not in either format, a bad value or time, times not strictly
        increasing, or fewer than two records left.
    """
    lines = _decode(textfile.read_bytes(path, field, "metocean file"), field, path).splitlines()
    first = next((ln for ln in lines if ln.strip()), "")
    tokens = first.lstrip("#").split()
    if tokens and tokens[0] in ("YY", "YYYY") and "WVHT" in tokens:
        kind, records = "ndbc", _ndbc_records(lines, field, path)
    else:
        kind, records = "csv", _csv_records(lines, field, path)
    return _series(records, kind, field, path)


# a parsed record: (line number, time [s], H_s [m] or nan, T_p [s] or nan)
_Record = tuple[int, int, float, float]


def _value(text: str, name: str, missing: bool, field: str, path: str | Path, line: int) -> float:
    """A non-negative finite number, or nan when ``missing``."""
    if missing:
        return math.nan
    try:
        value = float(text)
    except ValueError:
        raise _error(field, path, line, f"expected a number for {name} (found {text!r})") from None
    if math.isnan(value):
        return math.nan
    if not math.isfinite(value) or value < 0.0:
        raise _error(field, path, line, f"expected a finite {name} >= 0 (found {text!r})")
    return value


def _csv_records(lines: list[str], field: str, path: str | Path) -> list[_Record]:
    numbered = [(i, ln) for i, ln in enumerate(lines, 1)
                if ln.strip() and not ln.lstrip().startswith("#")]
    if not numbered:
        raise _error(field, path, None, "expected a CSV with a header row time,hs_m,tp_s (the "
                     "file has no data)")
    rows = list(csv.reader(ln for _, ln in numbered))
    header = [c.strip().lower() for c in rows[0]]
    absent = [c for c in CSV_COLUMNS if c not in header]
    if absent:
        raise _error(field, path, numbered[0][0], "expected a header row naming the columns "
                     f"time, hs_m, tp_s, or an NDBC stdmet file (no {', '.join(absent)} in "
                     f"{', '.join(header)})")
    col = {name: header.index(name) for name in CSV_COLUMNS}
    records = []
    zoned: tuple[int, bool] | None = None  # (first line, it had a time zone)
    for (line, _), row in zip(numbered[1:], rows[1:]):
        if len(row) != len(header):
            raise _error(field, path, line, f"expected {len(header)} cells like the header "
                         f"(found {len(row)})")
        text = row[col["time"]].strip()
        try:
            moment = datetime.fromisoformat(text)
        except ValueError:
            raise _error(field, path, line, "expected an ISO 8601 time such as "
                         f"2024-01-31T18:00 (found {text!r})") from None
        aware = moment.tzinfo is not None
        if zoned is None:
            zoned = (line, aware)
        elif zoned[1] != aware:
            raise _error(field, path, line, "expected every time with a time zone or none "
                         f"(line {zoned[0]} {'has' if zoned[1] else 'has none'}, this one "
                         f"{'has' if aware else 'has none'})")
        moment = moment.astimezone(timezone.utc) if aware else moment.replace(tzinfo=timezone.utc)
        cells = {n: row[col[n]].strip() for n in ("hs_m", "tp_s")}
        hs, tp = (_value(cells[n], n, cells[n].lower() in CSV_MISSING_TEXT, field, path, line)
                  for n in ("hs_m", "tp_s"))
        records.append((line, round(moment.timestamp()), hs, tp))
    return records


def _ndbc_records(lines: list[str], field: str, path: str | Path) -> list[_Record]:
    numbered = [(i, ln) for i, ln in enumerate(lines, 1) if ln.strip()]
    header_line, header = numbered[0][0], numbered[0][1].lstrip("#").split()
    col = {name: header.index(name) for name in header}
    year = col.get("YYYY", col.get("YY"))
    needed = {"MM": "month", "DD": "day", "hh": "hour", "WVHT": "H_s", "DPD": "T_p"}
    absent = [name for name in needed if name not in col]
    if absent:
        raise _error(field, path, header_line, "expected an NDBC stdmet header with YY MM DD "
                     f"hh [mm] ... WVHT DPD (no {', '.join(absent)})")
    records = []
    for line, text in numbered[1:]:
        if text.lstrip().startswith("#"):
            continue  # the units line of newer files
        cells = text.split()
        if len(cells) != len(header):
            raise _error(field, path, line, f"expected {len(header)} columns like the header "
                         f"(found {len(cells)})")
        try:
            parts = [int(cells[year]), int(cells[col["MM"]]), int(cells[col["DD"]]),
                     int(cells[col["hh"]]), int(cells[col["mm"]]) if "mm" in col else 0]
            if parts[0] < 100:
                parts[0] += 1900  # NDBC's two-digit years end with 1998
            moment = datetime(*parts, tzinfo=timezone.utc)
        except ValueError:
            raise _error(field, path, line, "expected a date and time in the YY MM DD hh mm "
                         f"columns (found {' '.join(cells[:5])!r})") from None
        values = []
        for name in ("WVHT", "DPD"):
            cell = cells[col[name]]
            v = _value(cell, name, cell == NDBC_MISSING_TEXT, field, path, line)
            values.append(math.nan if v >= NDBC_MISSING_FROM else v)
        records.append((line, round(moment.timestamp()), values[0], values[1]))
    times = [r[1] for r in records]
    if len(times) > 1 and all(b < a for a, b in zip(times, times[1:])):
        records.reverse()  # a realtime file: newest first
    return records


def _series(records: list[_Record], kind: str, field: str, path: str | Path) -> MetoceanSeries:
    for (line_a, t_a, _, _), (line_b, t_b, _, _) in zip(records, records[1:]):
        if t_b == t_a:
            raise _error(field, path, line_b, f"expected each time once ({iso_utc(t_b)} is also "
                         f"on line {line_a})")
        if t_b < t_a:
            raise _error(field, path, line_b, f"expected increasing times ({iso_utc(t_b)} comes "
                         f"after {iso_utc(t_a)} on line {line_a}; sort the file by time)")
    kept = [r for r in records if not (math.isnan(r[2]) or math.isnan(r[3]))]
    if len(kept) < 2:
        raise _error(field, path, None, "expected at least two records with both H_s and T_p "
                     f"(found {len(kept)} of {len(records)})")
    time_s = np.array([r[1] for r in kept], dtype=np.int64)
    # the most common spacing; of equally common ones the shortest
    step = min(Counter(np.diff(time_s).tolist()).most_common(),
               key=lambda kv: (-kv[1], kv[0]))[0]
    return MetoceanSeries(path=str(path), kind=kind, time_s=time_s,
                          hs_m=np.array([r[2] for r in kept]),
                          tp_s=np.array([r[3] for r in kept]), step_s=float(step),
                          missing=len(records) - len(kept))
