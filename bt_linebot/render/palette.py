"""One colour per active-behaviour label, shared by the run plot and the animation so they agree."""

from __future__ import annotations

from collections.abc import Sequence

# Saturated colours that stand out on the white paint and on the dark floor (matplotlib's tab10,
# reordered so the first few labels, the most common ones, get the most distinct colours).
COLOURS: tuple[str, ...] = (
    "#1f77b4",  # blue
    "#ff7f0e",  # orange
    "#2ca02c",  # green
    "#d62728",  # red
    "#9467bd",  # purple
    "#e377c2",  # pink
    "#17becf",  # cyan
    "#bcbd22",  # olive
    "#8c564b",  # brown
    "#7f7f7f",  # grey
)


def label_colours(labels: Sequence[str]) -> list[str]:
    """Colour of each label, by its index in *labels* (the trace's label table); cycles after ten."""
    return [COLOURS[i % len(COLOURS)] for i in range(len(labels))]
