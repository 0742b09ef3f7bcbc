"""The report's figure files: matplotlib figures saved as PNG into the staging ``figures/``."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Callable

from matplotlib.figure import Figure as MplFigure

from hcctrl import plotting
from hcctrl.app.report.document import Figure
from hcctrl.plotting import save_figure


def new_figure(width: float = 8.0, height: float = 4.2) -> tuple[MplFigure, Any]:
    """A figure with one axes (:func:`hcctrl.plotting.new_figure`: titles and legends inside)."""
    fig = plotting.new_figure(width, height)
    return fig, fig.add_subplot()


class FigureFolder:
    """Saves matplotlib figures into a folder (created) and returns document figures."""

    def __init__(self, folder: Path) -> None:
        self.folder = folder
        folder.mkdir(parents=True, exist_ok=True)

    def save(self, name: str, draw: Callable[[], MplFigure], caption: str) -> Figure:
        """Draw a figure and save it as ``<name>.png``."""
        import matplotlib.pyplot as plt

        fig = draw()
        path = self.folder / f"{name}.png"
        save_figure(fig, path)
        plt.close(fig)  # some plotters draw through pyplot, which would keep the figure
        return Figure(path, caption)
