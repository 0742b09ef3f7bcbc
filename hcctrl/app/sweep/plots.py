"""Figures of a sweep: the operability map (one panel per cable length), the limiting H_s, and
the dynamic amplification against H_s.

The map shows each grid point as a cell of the H_s x T_p grid: an operable point shaded by its
highest utilisation (how close the worst criterion is to its limit, white at 0, dark at 1), a
point that is not operable coloured by the criterion that failed; on each panel the limiting
H_s of :mod:`~hcctrl.app.sweep.limits` at that length (solid) and of the whole operation
(dashed, with more than one length). Each ``*_plot`` function follows :mod:`hcctrl.plotting`
(an optional ``ax``, or ``axes`` for the map's panels; returns what it drew on);
:func:`operability_map_figure` lays the map out on a figure of its own, to save.
"""

from __future__ import annotations

import math
from typing import Any, Sequence

import numpy as np
from matplotlib import colormaps
from matplotlib.axes import Axes
from matplotlib.cm import ScalarMappable
from matplotlib.collections import PatchCollection
from matplotlib.colors import ListedColormap, Normalize
from matplotlib.figure import Figure
from matplotlib.patches import Patch, Rectangle

from hcctrl.app.sweep.grid import SweepGrid
from hcctrl.app.sweep.limits import GRID_TOP, MISSING, OperationLimit
from hcctrl.app.sweep.results import GridPoint
from hcctrl.config import CRITERIA
from hcctrl.plotting import axes_or_new, new_figure, panels_or_new
from hcctrl.weather_window import LimitCurve

FAILED_COLOURS = dict(zip((*CRITERIA, "failed"), ("tab:blue", "tab:orange", "tab:green",
                                                  "tab:purple", "tab:olive", "tab:red",
                                                  "black")))
# operable points: white (u = 0) to the grey at 70 % of "Greys" (u = 1), dark enough to see,
# light enough to read the numbers on it
UTILISATION_MAP = ListedColormap(colormaps["Greys"](np.linspace(0.0, 0.7, 256)))
MAX_ANNOTATED = 15  # write the utilisation into the cells up to this many rows and columns
PANEL_COLUMNS = 3
LINESTYLES = ("-", "--", ":", "-.")
MARKERS = "os^Dv<>p"


PLOT_SIZE_IN = (8.0, 4.5)  # a new figure of one plot [in]


def _edges(values: Sequence[float]) -> np.ndarray:
    """Cell edges around grid values: midway between neighbours, half a step beyond the ends."""
    v = np.asarray(values, dtype=float)
    if v.size == 1:
        return np.array([v[0] * 0.9, v[0] * 1.1])
    mid = (v[1:] + v[:-1]) / 2.0
    return np.concatenate([[v[0] - (mid[0] - v[0])], mid, [v[-1] + (v[-1] - mid[-1])]])


def operability_panel_plot(grid: SweepGrid, points: Sequence[GridPoint], limits: OperationLimit,
                           length_m: float, ax: Axes | None = None) -> Axes:
    """One length's panel of the operability map (module docstring).

    Parameters
    ----------
    grid : SweepGrid
    points : sequence of GridPoint
    limits : OperationLimit
    length_m : float
        The swept length to draw.
    ax : Axes, optional
    """
    ax = axes_or_new(ax, PLOT_SIZE_IN)
    tp_edges, hs_edges = _edges(grid.tp_s), _edges(grid.hs_m)
    shade = Normalize(0.0, 1.0)
    annotate = len(grid.tp_s) <= MAX_ANNOTATED and len(grid.hs_m) <= MAX_ANNOTATED
    cells, colours = [], []
    for p in (p for p in points if p.length_m == length_m):
        i, j = grid.tp_s.index(p.tp_s), grid.hs_m.index(p.hs_m)
        x0, y0 = tp_edges[i], hs_edges[j]
        cells.append(Rectangle((x0, y0), tp_edges[i + 1] - x0, hs_edges[j + 1] - y0))
        u = p.utilisation if p.utilisation is not None else math.inf
        if p.operable:
            colours.append(UTILISATION_MAP(shade(u)))
            label, dark = f"{u:.2f}", False
        else:
            colours.append(FAILED_COLOURS[p.limiting])
            label, dark = (f"{u:.1f}" if math.isfinite(u) else "∞"), True
        if annotate:
            ax.text(p.tp_s, p.hs_m, label, ha="center", va="center", fontsize=6,
                    color="white" if dark else "black")
    ax.add_collection(PatchCollection(cells, facecolors=colours, edgecolors="white",
                                      linewidths=0.6))
    own = limits.per_length[length_m]
    ax.plot(own.tp_s, own.hs_m, color="black", lw=2.0, marker="o", ms=3,
            label="limiting H_s at the panel's length")
    if len(limits.per_length) > 1:
        ax.plot(limits.curve.tp_s, limits.curve.hs_m, color="tab:red", lw=1.2, ls="--",
                label="operation (lowest of " + ", ".join(f"{L:g}" for L in limits.lengths_m)
                      + " m)")
    ax.set_xlim(tp_edges[0], tp_edges[-1])
    ax.set_ylim(0.0, hs_edges[-1])
    ax.set_title(f"L = {length_m:g} m", fontsize=10)
    ax.set_xlabel("peak period T_p [s]")
    ax.set_ylabel("H_s [m]")
    return ax


def operability_map_shape(grid: SweepGrid) -> tuple[int, int]:
    """Rows and columns of the map's panels: one per swept length, :data:`PANEL_COLUMNS` wide."""
    n = len(grid.length_m)
    cols = min(n, PANEL_COLUMNS)
    return math.ceil(n / cols), cols


def operability_map_plot(grid: SweepGrid, points: Sequence[GridPoint],
                         limits: OperationLimit, axes: Any = None) -> np.ndarray:
    """The operability map: one panel per swept length, with the figure's legend, colour
    scale and title (module docstring).

    Parameters
    ----------
    grid : SweepGrid
    points : sequence of GridPoint
    limits : OperationLimit
    axes : array of Axes, optional
        :func:`operability_map_shape` panels (best sharing x and y); a new figure when None.

    Returns
    -------
    ndarray
        The rows x columns array of Axes; the panels beyond the lengths are hidden.
    """
    rows, cols = operability_map_shape(grid)
    panels = panels_or_new(axes, (rows, cols), _map_size_in(rows, cols), sharex=True,
                           sharey=True)
    flat = panels.ravel()
    n = len(grid.length_m)
    for ax, length in zip(flat, grid.length_m):
        operability_panel_plot(grid, points, limits, length, ax=ax)
        ax.label_outer()
    for ax in flat[n:]:
        ax.set_visible(False)
    fig = flat[0].figure
    failed = [name for name in FAILED_COLOURS if any(not p.operable and p.limiting == name
                                                     for p in points)]
    handles = [Patch(color=FAILED_COLOURS[name], label=f"not operable: {name}")
               for name in failed]
    handles += flat[0].get_legend_handles_labels()[0]
    labels = [h.get_label() for h in handles]
    fig.legend(handles, labels, loc="outside lower center", ncols=min(len(handles), 3),
               fontsize=7)
    scale = fig.colorbar(ScalarMappable(Normalize(0.0, 1.0), UTILISATION_MAP),
                         ax=list(flat[:n]), location="right", shrink=0.8, pad=0.02)
    scale.set_label("operable: highest utilisation", fontsize=8)
    fig.suptitle(f"Operability map ({grid.spectrum}, {len(grid.seeds)} seed(s) per point, "
                 f"gains {grid.gains}); cell numbers: highest utilisation, value / limit "
                 "(∞: unstable)", fontsize=9, wrap=True)  # longer than a narrow map is wide
    return panels


def _map_size_in(rows: int, cols: int) -> tuple[float, float]:
    return 3.6 * cols + 2.4, 3.2 * rows + 0.9


def operability_map_figure(grid: SweepGrid, points: Sequence[GridPoint],
                           limits: OperationLimit) -> Figure:
    """:func:`operability_map_plot` on a figure of its own, sized to its panels, to save."""
    rows, cols = operability_map_shape(grid)
    # the colour bar and the figure legend below the panels: constrained layout's job
    fig = new_figure(*_map_size_in(rows, cols), layout="constrained")
    operability_map_plot(grid, points, limits,
                         fig.subplots(rows, cols, sharex=True, sharey=True, squeeze=False))
    return fig


def limiting_hs_plot(limits: OperationLimit, ax: Axes | None = None) -> Axes:
    """The limiting H_s against T_p per swept length and for the operation; markers coloured
    by the criterion that binds there.

    Parameters
    ----------
    limits : OperationLimit
    ax : Axes, optional
    """
    ax = axes_or_new(ax, PLOT_SIZE_IN)
    curves: list[tuple[str, LimitCurve, dict]] = [
        (f"L = {L:g} m", c, dict(color="0.45", lw=1.0, ls=LINESTYLES[k % len(LINESTYLES)]))
        for k, (L, c) in enumerate(limits.per_length.items())]
    curves.append(("operation", limits.curve, dict(color="black", lw=2.4)))
    seen: set[str] = set()
    for k, (label, curve, style) in enumerate(curves):
        ax.plot(curve.tp_s, curve.hs_m, label=label, zorder=2, **style)
        for tp, hs, name in zip(curve.tp_s, curve.hs_m, curve.criterion):
            colour = FAILED_COLOURS.get(name, "white")
            ax.scatter(tp, hs, s=30, zorder=3, color=colour, edgecolors="black",
                       marker=MARKERS[k % len(MARKERS)],
                       label=None if name in seen else _criterion_label(name))
            seen.add(name)
    ax.set_xlabel("peak period T_p [s]")
    ax.set_ylabel("limiting H_s [m]")
    ax.set_ylim(bottom=0.0)
    ax.set_title("Limiting H_s: interpolated to utilisation 1 between grid points, never above "
                 "a point that fails", fontsize=9, wrap=True)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    return ax


def _criterion_label(name: str) -> str:
    if name == GRID_TOP:
        return "not reached in the grid"
    if name == MISSING:
        return "unfinished point above"
    return f"bound by {name}"


def dynamic_amplification_plot(grid: SweepGrid, points: Sequence[GridPoint],
                               reference_daf: float, reference_label: str,
                               ax: Axes | None = None) -> Axes:
    """DAF = F_max / F_static against H_s: per length the largest over the grid's T_p, every
    point faint behind; the code's in-air DAF as a reference line.

    Parameters
    ----------
    grid : SweepGrid
    points : sequence of GridPoint
    reference_daf : float
        The reference DAF (e.g. :func:`hcctrl.dynamic_amplification.offshore_in_air_daf`).
    reference_label : str
        Its source, for the legend.
    ax : Axes, optional
    """
    ax = axes_or_new(ax, PLOT_SIZE_IN)
    for k, length in enumerate(grid.length_m):
        at = [p for p in points if p.length_m == length
              and p.dynamic_amplification_factor is not None]
        ax.scatter([p.hs_m for p in at], [p.dynamic_amplification_factor for p in at], s=8,
                   color=f"C{k}", alpha=0.3)
        worst = [(hs, max(p.dynamic_amplification_factor for p in at if p.hs_m == hs))
                 for hs in grid.hs_m if any(p.hs_m == hs for p in at)]
        ax.plot([w[0] for w in worst], [w[1] for w in worst], color=f"C{k}",
                marker=MARKERS[k % len(MARKERS)], ms=4, label=f"L = {length:g} m, max over T_p")
    ax.axhline(reference_daf, color="tab:red", ls="--", lw=1.2,
               label=f"{reference_label}: {reference_daf:.2f}")
    ax.axhline(1.0, color="0.5", lw=0.8)
    ax.set_xlabel("significant wave height H_s [m]")
    ax.set_ylabel("DAF = F_max / F_static")
    ax.set_title(f"Dynamic amplification (gains {grid.gains}; failed runs left out)", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    return ax
