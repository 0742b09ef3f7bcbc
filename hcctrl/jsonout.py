"""JSON where it leaves the program: results as strict JSON data, in one place for all layers.

Every ``--json`` output, ``summary.json``, ``metrics.json`` and the sweep's records go through
:func:`json_value` (or :func:`dumps`): numpy scalars and arrays become Python numbers and
lists, a non-finite number (an empty analysis window's NaN, an infinite time constant)
becomes ``null``, dataclasses (an :class:`sim.events.Event`, a resonance crossing) become
objects of their fields. Anything else is refused, so a new result type cannot slip into the
output as a ``repr``.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
from collections.abc import Mapping
from typing import Any

import numpy as np

JsonData = None | bool | int | float | str | list["JsonData"] | dict[str, "JsonData"]


def json_value(value: Any) -> JsonData:
    """``value`` as plain JSON data: mappings and sequences element-wise, dataclass instances
    as objects of their fields, numpy scalars and arrays as Python numbers and lists, paths
    as strings, non-finite numbers as None.

    Parameters
    ----------
    value : object

    Returns
    -------
    None, bool, int, float, str, list or dict
        Data that :func:`json.dumps` writes as strict JSON (``allow_nan=False`` holds).

    Raises
    ------
    TypeError
        For a value of any other type (an object without a JSON form).
    """
    if value is None or isinstance(value, str):
        return value
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return float(value) if math.isfinite(value) else None
    if isinstance(value, Mapping):
        return {str(k): json_value(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [json_value(v) for v in value]
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: json_value(getattr(value, f.name)) for f in dataclasses.fields(value)}
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    raise TypeError(f"no JSON form for a {type(value).__name__}: {value!r}")


def dumps(value: Any, indent: int | None = 2) -> str:
    """``value`` (:func:`json_value`) as strict JSON text (no NaN or Infinity literals).

    Parameters
    ----------
    value : object
    indent : int or None
        As for :func:`json.dumps`.
    """
    return json.dumps(json_value(value), indent=indent, allow_nan=False)
