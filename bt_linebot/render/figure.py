"""Headless matplotlib figures for every picture this package draws.

The Agg backend is selected before anything from pyplot could be imported, so drawing works on a
machine with no display. Figures are built as :class:`matplotlib.figure.Figure` objects with their own
Agg canvas rather than through pyplot, so they are not kept alive by pyplot's global figure registry:
a long sweep that draws thousands of plots does not leak them.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # before any pyplot import anywhere in this process: headless by construction

from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from bt_linebot.render.output import output_error  # noqa: E402


def new_figure(width_in: float, height_in: float, dpi: float = 100.0, *, constrained: bool = True) -> Figure:
    """Return a figure of the given size in inches, attached to its own Agg canvas.

    Args:
        width_in: Width in inches.
        height_in: Height in inches.
        dpi: Dots per inch when rasterised.
        constrained: Use matplotlib's constrained layout (room for titles and legends outside the axes).
    """
    figure = Figure(figsize=(width_in, height_in), dpi=dpi, layout="constrained" if constrained else None)
    FigureCanvasAgg(figure)
    return figure


def save_figure(figure: Figure, path: Path, *, dpi: float | None = None) -> None:
    """Save *figure* to *path* (format from the ending), turning an OS failure into a located error."""
    try:
        # A tight box: equal-aspect axes leave bands of empty figure that carry nothing.
        figure.savefig(path, dpi=dpi if dpi is not None else figure.dpi, bbox_inches="tight", pad_inches=0.08)
    except OSError as error:
        raise output_error(path, f"cannot write file: {error.strerror or error}") from error
