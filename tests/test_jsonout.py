"""The one JSON cleaner (hcctrl.jsonout): strict JSON from results of every layer."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from hcctrl.jsonout import dumps, json_value
from sim.events import Event


def test_non_finite_numbers_become_null_and_the_text_is_strict_json():
    data = {"nan": math.nan, "inf": math.inf, "np": np.float64(-np.inf), "ok": 1.5}
    text = dumps(data)
    assert json.loads(text) == {"nan": None, "inf": None, "np": None, "ok": 1.5}
    assert "NaN" not in text and "Infinity" not in text


def test_numpy_values_become_python_numbers_and_lists():
    value = json_value({"b": np.bool_(True), "i": np.int64(3), "a": np.array([1.0, np.nan])})
    assert value == {"b": True, "i": 3, "a": [1.0, None]}
    assert type(value["b"]) is bool and type(value["i"]) is int


def test_dataclasses_become_objects_of_their_fields():
    """A plant event, nested in a tuple, is {time_s, kind, detail} (the ``--json`` form)."""
    events = (Event(time_s=math.nan, kind="unstable", detail="growth"),)
    assert json_value({"events": events}) == {
        "events": [{"time_s": None, "kind": "unstable", "detail": "growth"}]}


def test_paths_are_strings_and_keys_stay_in_order():
    assert json_value({"z": Path("a/b"), "a": None}) == {"z": "a/b", "a": None}
    assert list(json_value({"z": 1, "a": 2})) == ["z", "a"]


def test_a_value_without_a_json_form_is_refused_naming_its_type():
    with pytest.raises(TypeError, match="complex"):
        json_value({"pole": 1 + 2j})
