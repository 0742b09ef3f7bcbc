"""The sweep grid: H_s x T_p x cable length x seed, parsed from the command line.

A LIST argument is ``a,b,c`` or ``start:stop:step`` (stop included when the steps reach it).
Each grid point with one seed is a :class:`Cell`; :func:`cell_overrides` gives the dotted
config overrides that turn the base config into that cell's run, the same ``--set`` values that
make ``hcctrl simulate`` reproduce it.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, replace
from typing import Any

from hcctrl.app.sweep.controller import TensionGains, design_tension_gains
from hcctrl.config import Config
from hcctrl.controller import SWEEP_GAIN_MODES
from hcctrl.errors import ConfigError
from hcctrl.spectra import ModifiedPiersonMoskowitz

ROUND_DIGITS = 10  # grid values from start:stop:step are rounded so 0.1 steps print as 0.3
MAX_POINTS = 100000  # per LIST: a typo like 0:1000:0.001 is caught before any computing


def parse_list(argument: str, text: str, unit: str) -> tuple[float, ...]:
    """Parse a LIST argument into its positive, finite, strictly increasing values.

    Parameters
    ----------
    argument : str
        The option name, for the error message (``"--hs"``).
    text : str
        ``"a,b,c"`` or ``"start:stop:step"`` (stop included).
    unit : str
        Unit of the values, for the error message.

    Returns
    -------
    tuple of float

    Raises
    ------
    ConfigError
        Malformed, empty, non-positive, non-finite, not increasing, or too many values.
    """
    allowed = (f"expected a,b,c or start:stop:step (stop included) of increasing values > 0 "
               f"[{unit}]")
    try:
        if ":" in text:
            parts = [float(p) for p in text.split(":")]
            if len(parts) != 3:
                raise ValueError
            start, stop, step = parts
            if not (step > 0 and stop >= start):
                raise ConfigError(argument, text, allowed + " with step > 0 and stop >= start")
            count = math.floor((stop - start) / step * (1 + 1e-12)) + 1
            if count > MAX_POINTS:
                raise ConfigError(argument, text, allowed + f", at most {MAX_POINTS} values")
            values = [round(start + k * step, ROUND_DIGITS) for k in range(count)]
        else:
            values = [float(p) for p in text.split(",")]
    except ValueError:
        raise ConfigError(argument, text, allowed) from None
    if not values or not all(math.isfinite(v) and v > 0 for v in values):
        raise ConfigError(argument, text, allowed)
    if any(b <= a for a, b in zip(values, values[1:])):
        raise ConfigError(argument, text, allowed)
    return tuple(values)


@dataclass(frozen=True)
class Cell:
    """One run of the sweep: a sea state, a cable length and a seed.

    Attributes
    ----------
    hs_m, tp_s : float
        Significant wave height [m] and peak period [s].
    length_m : float
        Cable length [m].
    seed : int
        ``sea.seed`` of the run.
    """

    hs_m: float
    tp_s: float
    length_m: float
    seed: int

    @property
    def key(self) -> tuple[float, float, float, int]:
        """The identity of the cell in the store."""
        return (self.hs_m, self.tp_s, self.length_m, self.seed)


@dataclass(frozen=True)
class SweepGrid:
    """The grid of a sweep.

    Attributes
    ----------
    hs_m, tp_s, length_m : tuple of float
        Grid values [m, s, m], increasing.
    seeds : tuple of int
        The ``sea.seed`` values of every grid point.
    spectrum : str
        The wave spectrum of every cell (``sea.spectrum``).
    gains : str
        The controller of the cells, one of :data:`~hcctrl.controller.SWEEP_GAIN_MODES`.
    tension_gains : tuple of TensionGains
        With ``gains = "recommended"``: the designed gains of each length (empty until
        :func:`~hcctrl.app.sweep.controller.design_tension_gains` has run for the grid).
    """

    hs_m: tuple[float, ...]
    tp_s: tuple[float, ...]
    length_m: tuple[float, ...]
    seeds: tuple[int, ...]
    spectrum: str
    gains: str = "configured"
    tension_gains: tuple[TensionGains, ...] = ()

    def cells(self) -> list[Cell]:
        """Every cell, lengths outermost, then T_p, H_s and seed (the output order)."""
        return [Cell(hs, tp, length, seed) for length, tp, hs, seed
                in itertools.product(self.length_m, self.tp_s, self.hs_m, self.seeds)]

    def to_json_dict(self) -> dict[str, Any]:
        """The grid's axes as plain JSON values (the manifest's and sweep.json's ``grid``)."""
        return {"hs_m": list(self.hs_m), "tp_s": list(self.tp_s),
                "length_m": list(self.length_m), "seeds": list(self.seeds),
                "spectrum": self.spectrum}

    def gains_at(self, length_m: float) -> TensionGains | None:
        """The designed tension gains at a grid length (None: the configured controller)."""
        return next((g for g in self.tension_gains if g.length_m == length_m), None)


def sweep_grid(config: Config, hs: str, tp: str, length: str | None, seeds: int,
               spectrum: str = "jonswap", gains: str = "configured") -> SweepGrid:
    """The grid of the command-line LIST arguments.

    Parameters
    ----------
    config : Config
        Base config: its ``sea.seed`` is the first seed and its ``cable.length_m`` the length
        when ``length`` is None.
    hs, tp, length : str
        LIST arguments (see :func:`parse_list`).
    seeds : int
        Seeds per grid point: ``sea.seed``, ``sea.seed + 1``, ...
    spectrum : str
        ``sea.spectrum`` of every cell.
    gains : str
        The cells' controller (:data:`~hcctrl.controller.SWEEP_GAIN_MODES`); the
        recommended gains themselves are designed by :func:`with_designed_gains`.

    Raises
    ------
    ConfigError
        A malformed LIST, ``seeds < 1``, or a grid value outside the config's allowed range
        (named by its argument), or a base config the sweep cannot vary.
    """
    if gains not in SWEEP_GAIN_MODES:
        raise ConfigError("--gains", gains, "one of " + ", ".join(SWEEP_GAIN_MODES))
    if seeds < 1:
        raise ConfigError("--seeds", seeds, "expected an integer >= 1")
    if config.vessel.motion != "rao":
        raise ConfigError("vessel.motion", config.vessel.motion,
                          'expected "rao" for a sweep (the sea state must drive the vessel)')
    grid = SweepGrid(hs_m=parse_list("--hs", hs, "m"), tp_s=parse_list("--tp", tp, "s"),
                     length_m=(parse_list("--length", length, "m") if length is not None
                               else (config.cable.length_m,)),
                     seeds=tuple(config.sea.seed + k for k in range(seeds)),
                     spectrum=spectrum, gains=gains)
    check_grid(config, grid)
    return grid


def with_designed_gains(config: Config, grid: SweepGrid) -> SweepGrid:
    """The grid with the recommended tension feedback of each length designed
    (``recommended`` only; under a second per length; a length where the design is infeasible
    runs without tension feedback, its status recorded). The grid is returned unchanged for
    ``configured``."""
    if grid.gains != "recommended" or grid.tension_gains:
        return grid
    return replace(grid, tension_gains=tuple(design_tension_gains(config, length)
                                             for length in grid.length_m))


_ARGUMENT_OF = {"sea.hs_m": "--hs", "sea.tp_s": "--tp", "sea.t1_s": "--tp",
                "cable.length_m": "--length"}


def check_grid(config: Config, grid: SweepGrid) -> None:
    """Validate the extreme cells of the grid against the config schema, before any run.

    Raises
    ------
    ConfigError
        Naming the grid argument (``--hs``, ``--tp``, ``--length``) whose value the schema
        rejects.
    """
    for hs, tp, length in itertools.product((grid.hs_m[0], grid.hs_m[-1]),
                                            (grid.tp_s[0], grid.tp_s[-1]),
                                            (grid.length_m[0], grid.length_m[-1])):
        try:
            cell_config(config, grid, Cell(hs, tp, length, grid.seeds[0]))
        except ConfigError as exc:
            if exc.field not in _ARGUMENT_OF:
                raise
            raise ConfigError(_ARGUMENT_OF[exc.field], exc.value, exc.allowed) from None


def cell_overrides(grid: SweepGrid, cell: Cell) -> dict[str, Any]:
    """Dotted config overrides that make the base config the cell's run.

    The MPM spectrum is parameterised by T1: its T1 is set so that its peak period is the
    cell's T_p (the MPM peak frequency scales as 1/T1, (2.8)).
    """
    out: dict[str, Any] = {"sea.kind": "irregular", "sea.spectrum": grid.spectrum,
                           "sea.hs_m": cell.hs_m}
    if grid.spectrum == "mpm":
        omega_p_t1 = ModifiedPiersonMoskowitz(cell.hs_m, 1.0).peak_frequency_rad_s
        out["sea.t1_s"] = cell.tp_s * omega_p_t1 / (2.0 * math.pi)
    else:
        out["sea.tp_s"] = cell.tp_s
    out.update({"cable.length_m": cell.length_m, "sea.seed": cell.seed})
    designed = grid.gains_at(cell.length_m)
    if designed is not None:
        out.update(designed.overrides())
    return out


def cell_config(config: Config, grid: SweepGrid, cell: Cell) -> Config:
    """The validated config of one cell's run."""
    return config.replace(**cell_overrides(grid, cell))
