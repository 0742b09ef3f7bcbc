"""The plant's named layout (:mod:`sim.layout`, issue 16): every parameter, state, signal and
channel declared once by name, by the element that computes it (:mod:`sim.declaration`);
compiled code reads no constants of other modules, takes no
argument whose numba type names a Python class, and numba's disk cache compiles anew when a
layout or a compiled source changes instead of serving stale machine code."""

from __future__ import annotations

import ast
import builtins
import dataclasses
import dis
import importlib
import inspect
import io
import os
import pickle
import pkgutil
import subprocess
import sys
import textwrap
import types
from pathlib import Path

import numpy as np
import pytest
from numba.core.registry import CPUDispatcher

import sim
from hcctrl.controller import ControllerGains, TensionGainTable
from sim.components.controller import gains_at
from sim.equilibrium import static_equilibrium
from sim.integrate import record
from sim.layout import (
    CHANNEL_SOURCE_INDEX,
    CHANNEL_SOURCES,
    CHANNELS,
    ELEMENTS,
    MAX_TENSION_KNOTS,
    SIGNALS,
    STATES,
    plant_parameters,
    tension_gains,
)
from sim.records import Layout, real, switch


def _sim_modules() -> list[types.ModuleType]:
    return [importlib.import_module(info.name)
            for info in pkgutil.walk_packages(sim.__path__, "sim.")]


def _compiled_functions() -> list[tuple[types.ModuleType, CPUDispatcher]]:
    return [(module, obj) for module in _sim_modules() for obj in vars(module).values()
            if isinstance(obj, CPUDispatcher) and obj.py_func.__module__ == module.__name__]


def test_every_channel_records_its_declared_source():
    """The recorder writes channel j from the state or signal the declaration names."""
    states = 1.0 + np.arange(len(STATES))
    signals = 1000.0 + np.arange(len(SIGNALS))
    row = np.zeros(len(CHANNELS))
    record(row, states, signals, CHANNEL_SOURCE_INDEX)
    for (name, source), value in zip(CHANNEL_SOURCES, row):
        expected = (states[STATES.index(source)] if source in STATES
                    else signals[SIGNALS.index(source)])
        assert value == expected, name
    assert CHANNELS == sim.CHANNELS and len(set(CHANNELS)) == len(CHANNELS)


def _written(source: str, record: str) -> set[str]:
    """Fields of ``record`` (``dx``, ``sig``) that ``source`` assigns (``dx.a = dx.b = ...``,
    ``sig.a, sig.b = ...``)."""
    fields = set()
    for node in ast.walk(ast.parse(source)):
        targets = node.targets if isinstance(node, ast.Assign) else []
        for target in targets:
            for item in (target.elts if isinstance(target, ast.Tuple) else [target]):
                if (isinstance(item, ast.Attribute) and isinstance(item.value, ast.Name)
                        and item.value.id == record):
                    fields.add(item.attr)
    return fields


def test_each_element_declares_exactly_the_rates_and_signals_its_module_writes():
    """A state's rate and a signal are declared by the module that writes them, and every
    declared state's rate is written (RK4's stage rows are reused: a rate nobody writes would
    carry a stale value)."""
    modules = [inspect.getmodule(element.parameter_values) for element in ELEMENTS]
    assert len(set(modules)) == len(ELEMENTS)
    for element, module in zip(ELEMENTS, modules):
        source = inspect.getsource(module)
        rates = {s.quantity.name for s in element.states} | {
            f"energy_{flow}" for flow in element.energy_supplied + element.energy_leaving}
        assert _written(source, "dx") == rates, element.element
        assert _written(source, "sig") == {q.name for q in element.signals}, element.element


def test_parameter_values_that_do_not_match_their_declaration_are_refused(baseline,
                                                                             monkeypatch):
    """An element's parameter function must give exactly its own declared names; the error
    names the element and the names."""
    import sim.layout

    gains = ControllerGains(kp=0.08)
    eq = static_equilibrium(baseline, gains)
    valve = next(e for e in ELEMENTS if e.element.startswith("servo valve"))

    def short(point, gains):
        values = dict(valve.parameter_values(point, gains))
        del values["spool_max_m"]
        return dict(values, kp=1.0)

    elements = tuple(dataclasses.replace(e, parameter_values=short) if e is valve else e
                     for e in ELEMENTS)
    monkeypatch.setattr(sim.layout, "ELEMENTS", elements)
    with pytest.raises(ValueError, match=r"servo valve.*missing \['spool_max_m'\], "
                                         r"undeclared \['kp'\]"):
        plant_parameters(baseline, gains, eq)


def test_a_layout_refuses_repeated_names_and_values_that_do_not_match_it():
    with pytest.raises(ValueError, match="declared twice"):
        Layout("toy", (real("a", ""), real("a", "")))
    toy = Layout("toy", (real("a", ""), switch("b", "")))
    with pytest.raises(ValueError, match=r"missing \['b'\]"):
        toy.pack({"a": 1.0})
    with pytest.raises(ValueError, match=r"undeclared \['c'\]"):
        toy.pack({"a": 1.0, "b": True, "c": 2.0})
    record_ = toy.pack({"a": 1.5, "b": True})[0]
    assert record_["a"] == 1.5 and record_["b"]


def test_constant_tension_gains_are_one_knot_and_tables_are_bounded():
    """Without a table the gains are one knot: the same K_I, K_P at every cable length."""
    gains = ControllerGains(kp=0.08, tension_integral_gain=2e-5, tension_proportional_gain=1e-8)
    one = tension_gains(gains, None)
    for length in (1.0, 500.0, 3000.0):
        assert gains_at(length, one[0]) == (2e-5, 1e-8)
    table = TensionGainTable(lengths_m=(100.0, 200.0), integral_gains=(1e-5, 3e-5),
                             proportional_gains=(0.0, 2e-8))
    assert gains_at(150.0, tension_gains(gains, table)[0]) == pytest.approx((2e-5, 1e-8))
    n = MAX_TENSION_KNOTS + 1
    big = TensionGainTable(lengths_m=tuple(float(i + 1) for i in range(n)),
                           integral_gains=(0.0,) * n, proportional_gains=(0.0,) * n)
    with pytest.raises(ValueError, match=f"{n} knots.*at most {MAX_TENSION_KNOTS}"):
        tension_gains(gains, big)


def _global_loads(code: types.CodeType) -> set[str]:
    names = {i.argval for i in dis.get_instructions(code) if i.opname == "LOAD_GLOBAL"}
    for const in code.co_consts:
        if isinstance(const, types.CodeType):
            names |= _global_loads(const)
    return names


def _assigned_at_top_level(module: types.ModuleType) -> set[str]:
    names = set()
    for line in inspect.getsource(module).splitlines():
        head = line.split("=")[0].split(":")[0].strip() if "=" in line and not line[:1].isspace() \
            else ""
        names |= {name.strip() for name in head.split(",") if name.strip().isidentifier()}
    return names


def test_compiled_code_reads_constants_only_from_its_own_module():
    """numba freezes a global's value into the machine code and caches it keyed on the
    function's own source file: a constant read from another module would go stale in the
    cache when only that module changes. Compiled functions take their layout from their
    arguments' types and read module constants only of their own module."""
    compiled = _compiled_functions()
    assert len(compiled) > 30
    for module, function in compiled:
        own = _assigned_at_top_level(module)
        for name in _global_loads(function.py_func.__code__):
            value = function.py_func.__globals__.get(name, getattr(builtins, name, None))
            if isinstance(value, (types.ModuleType, type, CPUDispatcher)) or callable(value):
                continue
            where = f"{module.__name__}.{function.py_func.__name__} reads {name}"
            assert isinstance(value, (bool, int, float, str)), where + " (mutable)"
            assert name in own, where + " (a constant of another module)"


class _NamesAClass(Exception):
    pass


class _IndexReader(pickle.Unpickler):
    """Reads a numba cache index and stops at the first class of this project it names."""

    def find_class(self, module: str, name: str):
        if module.split(".")[0] in ("sim", "hcctrl", "analysis"):
            raise _NamesAClass(f"{module}.{name}")
        return super().find_class(module, name)


def test_no_cached_signature_names_a_python_class(baseline):
    """numba's cache index of a function is a pickle of its compiled signatures, loaded before
    numba checks that the source is unchanged. A NamedTuple or IntEnum in a signature is
    pickled by reference to its class: once the class is renamed or removed, loading that
    index raises instead of compiling anew. The compiled functions therefore take records,
    arrays, scalars and plain tuples: after the fixed path, the reference path and the
    linearisation have run, no index of a ``sim`` function names a class of this project."""
    from sim.linearize import linearize_plant

    short = {"sim.duration_s": 2.0, "sim.transient_s": 1.0, "sim.ramp_s": 1.0}
    gains = ControllerGains(kp=0.08)
    for integrator in ("fixed", "reference"):
        sim.run_simulation(baseline.replace(**short), gains, integrator=integrator)
    linearize_plant(baseline)
    indexes = [Path(function._cache._cache_file._index_path)  # numba's own index location
               for _, function in _compiled_functions()
               if function.targetoptions.get("inline") != "always"]  # never compiled alone
    indexes = [path for path in indexes if path.is_file()]
    assert len(indexes) > 30
    for path in indexes:
        with path.open("rb") as handle:
            pickle.load(handle)  # numba's cache format version
            try:
                _IndexReader(io.BytesIO(handle.read())).load()
            except _NamesAClass as named:
                pytest.fail(f"{path.name}: a signature names {named}")


TOY_LAYOUT = """
import importlib.util, os, sys
from pathlib import Path
spec = importlib.util.spec_from_file_location("records", os.environ["SIM_RECORDS"])
records = sys.modules["records"] = importlib.util.module_from_spec(spec)
spec.loader.exec_module(records)  # sim.records alone, without importing the plant
P = records.Layout("toy parameter", ({fields}),
                   fingerprint=records.compiled_sources_fingerprint(Path(__file__).parent))
"""
TOY_LAW = """
from numba import njit
@njit(cache=True)
def law(x):
    return {factor} * x
"""
TOY_PLANT = """
from numba import njit
from toy.law import law
@njit(cache=True)
def plant(p):
    return law(p.b) + p.a
"""
TOY_RUN = """
from toy.layout import P
from toy.plant import plant
value = plant(P.pack({"a": 1.0, "b": 10.0})[0])
print(value, sum(plant.stats.cache_hits.values()))
"""


def test_the_disk_cache_compiles_anew_after_a_layout_or_a_source_change(tmp_path):
    """A toy plant built like :mod:`sim` (a parameter record declared in one module, read by
    name in a second, calling a law in a third), each run in a fresh process with numba's
    disk cache: an unchanged run loads the cache; reordering the layout and editing the
    law's body (a file the cached function does not live in) each compile anew, and every
    run computes with the current sources (p.a + 2 p.b, then p.a + 3 p.b)."""
    package = tmp_path / "toy"
    package.mkdir()
    (package / "__init__.py").write_text("")
    (package / "plant.py").write_text(TOY_PLANT)

    def write(fields: str, factor: str) -> None:
        (package / "layout.py").write_text(TOY_LAYOUT.format(fields=fields))
        (package / "law.py").write_text(TOY_LAW.format(factor=factor))

    def run() -> tuple[float, int]:
        env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "cache"), PYTHONPATH=str(tmp_path),
                   SIM_RECORDS=str(Path(sim.__file__).parent / "records.py"))
        out = subprocess.run([sys.executable, "-c", textwrap.dedent(TOY_RUN)], env=env,
                             capture_output=True, text=True, check=True).stdout.split()
        return float(out[0]), int(out[1])

    real = 'records.real("{}", "")'.format
    write(f'{real("a")}, {real("b")}', "2.0")
    assert run() == (21.0, 0)  # compiled
    assert run() == (21.0, 1)  # loaded from the cache
    write(f'{real("b")}, {real("a")}', "2.0")
    assert run() == (21.0, 0)  # the fields moved: compiled for the new record type
    write(f'{real("b")}, {real("a")}', "3.0")
    assert run() == (31.0, 0)  # the law changed in another file: compiled anew
