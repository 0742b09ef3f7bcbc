"""Named records for the compiled plant: a numpy structured dtype per kind of quantity.

The plant's parameters, states and signals reach the compiled code as numba records (one
numpy structured scalar each): a compiled function reads ``p.kp`` or ``x.p_a1`` and writes
``dx.p_a1``, and numba resolves the field to a fixed byte offset at compile time, as fast as a
constant index. The field names and offsets are part of the record's numba *type*, so the
layout is part of every compiled function's signature: numba's on-disk cache (keyed on a
function's own source file and its argument types) compiles anew when a layout changes, and
no compiled code reads index constants from another module.

numba's cache does not see a change in *another* file that a compiled function calls (a
component's law called from :func:`sim.plant.evaluate`). The parameter layout therefore also
carries a fingerprint of every ``sim`` source that defines compiled code, as the title of its
first field (:func:`compiled_sources_fingerprint`): an edit anywhere in the plant changes the
parameter record's type, and every function that takes it compiles again instead of loading
machine code built from the old sources. Nothing is deleted; numba keeps one entry per type.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Mapping

import numpy as np

PACKAGE_DIR = Path(__file__).resolve().parent


@dataclass(frozen=True)
class Quantity:
    """One named field of a layout.

    Attributes
    ----------
    name : str
        Field name, as compiled code reads it (``x.p_a1``).
    description : str
        What it is, with the thesis symbol and the unit where the name does not say it.
    dtype : str
        numpy type code: ``"f8"`` (a real), ``"?"`` (a switch), ``"i8"`` (a count), ``"u1"``
        (a 0/1 flag in a :func:`table`: numba cannot type a bool array nested in a record).
    shape : tuple of int
        () for a scalar, (n,) for a fixed-size array inside the record.
    """

    name: str
    description: str
    dtype: str = "f8"
    shape: tuple[int, ...] = ()


def real(name: str, description: str) -> Quantity:
    """A float64 field."""
    return Quantity(name, description)


def switch(name: str, description: str) -> Quantity:
    """A boolean field (an element fitted or not, a mode)."""
    return Quantity(name, description, "?")


def count(name: str, description: str) -> Quantity:
    """An int64 field."""
    return Quantity(name, description, "i8")


def table(name: str, description: str, dtype: str, length: int) -> Quantity:
    """A fixed-size array field of ``length`` elements (compiled code indexes ``rec.name[i]``)."""
    return Quantity(name, description, dtype, (length,))


def unique_names(what: str, names: Iterable[str]) -> tuple[str, ...]:
    """``names`` as a tuple.

    Raises
    ------
    ValueError
        A name occurs twice (``what``: what one name names, for the message).
    """
    names = tuple(names)
    if len(set(names)) != len(names):
        repeated = sorted({n for n in names if names.count(n) > 1})
        raise ValueError(f"{what} names declared twice: {repeated}")
    return names


class Layout:
    """An ordered set of named quantities and the structured dtype that holds one record.

    Parameters
    ----------
    what : str
        What one field is (``"state"``), for error messages.
    quantities : iterable of Quantity
        The fields, in storage order.
    fingerprint : str, optional
        Stored as the title of the first field, so that it is part of the record's numba type
        (module docstring).
    """

    def __init__(self, what: str, quantities: Iterable[Quantity],
                 fingerprint: str | None = None) -> None:
        self.what = what
        self.quantities: tuple[Quantity, ...] = tuple(quantities)
        self.names = unique_names(what, (q.name for q in self.quantities))
        fields: list = [(q.name, q.dtype, q.shape) for q in self.quantities]
        if fingerprint is not None:
            fields[0] = ((fingerprint, fields[0][0]), *fields[0][1:])
        self.dtype = np.dtype(fields)
        self._index = {name: i for i, name in enumerate(self.names)}

    def __len__(self) -> int:
        return len(self.names)

    def __contains__(self, name: object) -> bool:
        return name in self._index

    def index(self, name: str) -> int:
        """Position of ``name`` (the float index of a state in a solver's vector)."""
        try:
            return self._index[name]
        except KeyError:
            raise KeyError(f"no {self.what} named {name!r}") from None

    def zeros(self) -> np.ndarray:
        """One record of zeros: an array of shape (1,), the form in which Python hands a
        record to compiled code (numba's dispatcher types a plain array from a cached key, a
        record scalar or a ``recarray`` in microseconds per argument); ``[0]`` is the record
        compiled code reads by name. In Python: ``rec[0]["name"]``."""
        return np.zeros(1, dtype=self.dtype)

    def pack(self, values: Mapping[str, float | bool]) -> np.ndarray:
        """One record (shape (1,)) holding exactly ``values``.

        Raises
        ------
        ValueError
            A declared field is missing or an undeclared name is given.
        """
        missing = [n for n in self.names if n not in values]
        unknown = [n for n in values if n not in self._index]
        if missing or unknown:
            raise ValueError(f"{self.what} values do not match the layout: missing {missing}, "
                             f"undeclared {unknown}")
        record = self.zeros()
        for name, value in values.items():
            record[name] = value
        return record

    def floats(self, record: np.ndarray) -> np.ndarray:
        """The record's fields as a float64 vector (all fields must be scalar reals), no
        copy."""
        return np.asarray(record).reshape(1).view(np.float64)


def compiled_sources_fingerprint(package_dir: Path = PACKAGE_DIR) -> str:
    """SHA-256 over every source file under ``package_dir`` (default: ``sim``) that defines
    compiled code (numba's ``njit`` or the decorators of :mod:`sim.compiled`)."""
    digest = hashlib.sha256()
    for path in sorted(package_dir.rglob("*.py")):
        source = path.read_bytes()
        if b"njit" in source or b"sim.compiled" in source:
            digest.update(path.relative_to(package_dir).as_posix().encode())
            digest.update(source)
    return "compiled sources " + digest.hexdigest()[:16]
