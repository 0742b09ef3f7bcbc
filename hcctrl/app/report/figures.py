"""The report's figure files: matplotlib figures saved as PNG into the staging ``figures/``."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Callable

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure as MplFigure
from PIL import Image

from hcctrl.app.report.document import Figure

FIGURE_DPI = 110


def new_figure(width: float = 8.0, height: float = 4.2) -> tuple[MplFigure, Any]:
    """A figure with one axes and constrained layout (titles and legends stay inside)."""
    fig = MplFigure(figsize=(width, height), layout="constrained")
    return fig, fig.add_subplot()


def save_png(fig: MplFigure, path: Path, dpi: int = FIGURE_DPI) -> None:
    """Write ``fig`` as an RGB PNG at ``dpi``, the pixels ``fig.savefig(path, dpi=dpi)`` writes.

    Drawn once: ``savefig`` draws a figure with a layout engine twice (a pass of its own for
    the layout), which is a quarter of the time of the report's figures. Without the alpha
    channel (the figures are opaque): a tenth smaller, and the PDF embeds each image without
    a soft mask of its own.
    """
    fig.set_dpi(dpi)
    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    rgb = np.asarray(canvas.buffer_rgba())[..., :3]
    Image.fromarray(rgb).save(path, format="png", dpi=(dpi, dpi))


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
        save_png(fig, path)
        plt.close(fig)  # some plotters draw through pyplot, which would keep the figure
        return Figure(path, caption)
