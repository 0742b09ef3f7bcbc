"""The layout engine of hcctrl's figures: constrained layout's margins from one measuring pass.

Constrained layout measures every axes' decorations twice and solves for the positions; for
figures whose axes lie in one grid the margins follow from one pass over the tight bounding
boxes, and the drawing then finds the tick labels laid out and their text measured (the
measuring costs the figure almost nothing; constrained layout a third of its time).
"""

from __future__ import annotations

from matplotlib.figure import Figure
from matplotlib.layout_engine import LayoutEngine

MARGIN_PAD_PT = 4.0  # free space around the decorations, and between panels [pt]


class MarginLayout(LayoutEngine):
    """Subplot margins and spacing from one pass over the axes' tight bounding boxes.

    Each side's margin is the largest overhang of an axes' decorations (tick labels, axis
    labels, title, a legend beside or above the axes, a twin's right axis) past the axes' box,
    plus :data:`MARGIN_PAD_PT`; the space between rows (columns) is the largest
    bottom-plus-top (right-plus-left) overhang of neighbouring panels plus the pad; a
    suptitle adds its height to the top margin. The axes must lie in one grid
    (``add_subplot``, ``subplots``); a figure legend placed "outside" and colour bars are
    constrained layout's job (``layout="constrained"``).
    """

    _adjust_compatible = True
    _colorbar_gridspec = False

    def execute(self, fig: Figure) -> None:
        """Set ``fig``'s subplot parameters so that its axes' decorations fit inside."""
        axes = [ax for ax in fig.axes if ax.get_visible() and ax.get_in_layout()
                and ax.get_subplotspec() is not None]
        if not axes:
            return
        # the ticks follow the axes' length: measured again when the new sizes changed them
        # (a first draw starts from matplotlib's default margins)
        ticks = _tick_locations(axes)
        _fit(fig, axes)
        if _tick_locations(axes) != ticks:
            _fit(fig, axes)


def _tick_locations(axes: list) -> list[tuple[float, ...]]:
    return [tuple(axis.get_majorticklocs()) for ax in axes for axis in (ax.xaxis, ax.yaxis)]


def _fit(fig: Figure, axes: list) -> None:
    """One pass: the subplot parameters that fit the decorations as they are now measured."""
    renderer = fig._get_renderer()  # as matplotlib's own layout engines get it
    rows, cols = axes[0].get_subplotspec().get_gridspec().get_geometry()
    width, height = fig.bbox.width, fig.bbox.height  # [px]
    pad = MARGIN_PAD_PT * fig.dpi / 72.0
    # per grid row / column: the largest overhang past the axes' boxes on each side [px]
    top, bottom = [0.0] * rows, [0.0] * rows
    left, right = [0.0] * cols, [0.0] * cols
    for ax in axes:
        tight = ax.get_tightbbox(renderer)
        if tight is None:
            continue
        spec = ax.get_subplotspec()
        box = ax.get_position(original=True).transformed(fig.transFigure)
        first_row, last_row = spec.rowspan.start, spec.rowspan.stop - 1
        first_col, last_col = spec.colspan.start, spec.colspan.stop - 1
        top[first_row] = max(top[first_row], tight.y1 - box.y1)
        bottom[last_row] = max(bottom[last_row], box.y0 - tight.y0)
        left[first_col] = max(left[first_col], box.x0 - tight.x0)
        right[last_col] = max(right[last_col], tight.x1 - box.x1)
    title = fig._suptitle
    if title is not None and title.get_visible() and title.get_text():
        top[0] += title.get_window_extent(renderer).height + pad
    margin_top, margin_bottom = top[0] + pad, bottom[-1] + pad
    margin_left, margin_right = left[0] + pad, right[-1] + pad
    gap_rows = max((bottom[k] + top[k + 1] + pad for k in range(rows - 1)), default=0.0)
    gap_cols = max((right[k] + left[k + 1] + pad for k in range(cols - 1)), default=0.0)
    span_y = height - margin_top - margin_bottom - gap_rows * (rows - 1)
    span_x = width - margin_left - margin_right - gap_cols * (cols - 1)
    if span_y <= 0 or span_x <= 0:
        return  # decorations larger than the figure: leave the positions as they are
    # subplots_adjust's spacing is a fraction of the mean axes' height (width)
    fig.subplots_adjust(left=margin_left / width, right=1.0 - margin_right / width,
                        bottom=margin_bottom / height, top=1.0 - margin_top / height,
                        hspace=gap_rows * rows / span_y, wspace=gap_cols * cols / span_x)
