"""The project's plotting convention: the axes a ``*_plot`` draws on, and the one figure saver.

Every plotting function of hcctrl follows python-control's ``*_plot`` style: it takes the
computed data object and an optional ``ax`` (``axes`` for a figure of several panels), draws
on it, creates a figure (through pyplot, so ``plt.show()`` shows it) only when none is given,
and returns what it drew on: the Axes, or a 2-D array of Axes in the panels' layout (as
``control.ControlPlot.axes``). Code that writes files draws on a :func:`new_figure` (no pyplot
state) and writes it with :func:`save_figure`, at the one resolution :data:`FIGURE_DPI`.

Every new figure is laid out by :class:`hcctrl.margin_layout.MarginLayout`: the margins
constrained layout would leave (tick labels, axis labels, titles, legends beside the axes all
inside the figure), from one measuring pass instead of constrained layout's two and its solver.

matplotlib is imported inside the functions: importing this module costs the CLI's start
nothing.
"""

from __future__ import annotations

from os import PathLike
from pathlib import Path
from typing import IO, TYPE_CHECKING, Any

if TYPE_CHECKING:
    import numpy as np
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure
    from matplotlib.layout_engine import LayoutEngine

FIGURE_DPI = 110  # every figure file hcctrl writes [dots per inch]
PNG_COMPRESS_LEVEL = 3  # zlib level of the PNGs: 6 (Pillow's default) costs 1.5x the time for 10 % less size


def margin_layout() -> LayoutEngine:
    """A new :class:`hcctrl.margin_layout.MarginLayout`, the layout of every new figure."""
    from hcctrl.margin_layout import MarginLayout

    return MarginLayout()


def axes_or_new(ax: Axes | None, size_in: tuple[float, float] = (8.0, 4.5)) -> Axes:
    """``ax``, or the axes of a new pyplot figure of ``size_in`` (width, height) [in]."""
    if ax is not None:
        return ax
    import matplotlib.pyplot as plt

    return plt.figure(figsize=size_in, layout=margin_layout()).add_subplot()


def panels_or_new(axes: Any, shape: tuple[int, int], size_in: tuple[float, float],
                **subplots: Any) -> np.ndarray:
    """``axes`` as a ``shape`` (rows, columns) array, or the panels of a new pyplot figure.

    Parameters
    ----------
    axes : Axes or array of Axes, optional
        Given by the caller: as many as ``shape`` holds, in row-major order.
    shape : (int, int)
        Rows and columns of panels.
    size_in : (float, float)
        Width and height of a new figure [in].
    **subplots
        Passed to :meth:`matplotlib.figure.Figure.subplots` for a new figure (``sharex``, ...).

    Raises
    ------
    ValueError
        When the given axes are not as many as ``shape`` holds.
    """
    import numpy as np

    if axes is None:
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=size_in, layout=margin_layout())
        return fig.subplots(*shape, squeeze=False, **subplots)
    given = np.asarray(axes, dtype=object)
    if given.size != shape[0] * shape[1]:
        raise ValueError(f"axes: {given.size} given, this plot draws on {shape[0]} x {shape[1]}")
    return given.reshape(shape)


def new_figure(width_in: float, height_in: float, layout: str | LayoutEngine | None = None
               ) -> Figure:
    """A figure of its own (no pyplot state, any backend), to save.

    Parameters
    ----------
    width_in, height_in : float
        Size [in].
    layout : str or LayoutEngine, optional
        Default a :class:`~hcctrl.margin_layout.MarginLayout`; ``"constrained"`` for a
        figure with a colour bar or a figure legend outside the axes.
    """
    from matplotlib.figure import Figure

    return Figure(figsize=(width_in, height_in),
                  layout=margin_layout() if layout is None else layout)


def save_figure(fig: Figure, target: str | PathLike[str] | IO[bytes],
                format: str | None = None) -> None:
    """Write ``fig`` at :data:`FIGURE_DPI`: the one saver of every figure file hcctrl writes.

    A PNG is written as RGB, drawn once: the pixels ``fig.savefig(target, dpi=FIGURE_DPI)``
    writes, without the layout pass of its own that ``savefig`` makes for a constrained
    figure (a quarter of a figure's time) and without the alpha channel (the figures are
    opaque: a tenth smaller, and a PDF embeds the image without a soft mask). Other formats
    (pdf, svg, ...) go through ``savefig``.

    Parameters
    ----------
    fig : Figure
    target : path or binary file
        Where to write; a path's suffix picks the format unless ``format`` is given.
    format : str, optional
        ``"png"``, ``"pdf"``, ... ; default the path's suffix, PNG for a file object.
    """
    if format is None:
        suffix = Path(target).suffix if isinstance(target, (str, PathLike)) else ""
        format = suffix.lstrip(".") or "png"
    format = format.lower()
    if format != "png":
        fig.savefig(target, dpi=FIGURE_DPI, format=format)
        return
    import numpy as np
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from PIL import Image

    canvas, dpi = fig.canvas, fig.dpi
    agg = canvas if isinstance(canvas, FigureCanvasAgg) else FigureCanvasAgg(fig)
    try:
        fig.set_dpi(FIGURE_DPI)
        agg.draw()
        rgb = np.asarray(agg.buffer_rgba())[..., :3]
        Image.fromarray(rgb).save(target, format="png", dpi=(FIGURE_DPI, FIGURE_DPI),
                                  compress_level=PNG_COMPRESS_LEVEL)
    finally:  # a figure on screen keeps its canvas and resolution
        fig.set_dpi(dpi)
        if agg is not canvas:
            fig.set_canvas(canvas)
