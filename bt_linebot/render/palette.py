"""One colour per active behaviour, the same in every run plot, GIF and HTML replay.

A behaviour's colour depends on its label (the node's name) only, never on the order in which a run
met its behaviours: "corner" is purple in every picture of every run, so two pictures can be compared
side by side. The behaviours of the trees shipped in ``trees/`` have fixed colours chosen to be told
apart on the white paint and the dark floor; any other name gets a hue derived from a hash of the
name (SHA-256, so the same in every process, unlike Python's salted ``hash``).
"""

from __future__ import annotations

import colorsys
import hashlib
from collections.abc import Sequence

# matplotlib's tab10 and a few of tab20's lighter shades, one per behaviour of the shipped trees.
KNOWN: dict[str, str] = {
    "follow line": "#1f77b4",  # blue
    "tight-curve recovery": "#ff7f0e",  # orange
    "gap crossing": "#2ca02c",  # green
    "rotate right 90": "#d62728",  # red
    "corner": "#9467bd",  # purple
    "follow the wall on the left": "#e377c2",  # pink
    "rejoin the line": "#17becf",  # cyan
    "approach": "#bcbd22",  # olive
    "turn around": "#8c564b",  # brown
    "stop on the start line": "#7f7f7f",  # grey
    "choose the right line": "#aec7e8",  # light blue
    "idle": "#c7c7c7",  # light grey: before the first tick
}
"""Fixed colours of the behaviours the shipped trees name."""

COLOURS: tuple[str, ...] = tuple(dict.fromkeys(KNOWN.values()))
"""Every fixed colour (for palettes that must contain them)."""


def label_colour(label: str) -> str:
    """The colour of one behaviour label, as ``#rrggbb``: fixed for known names, else from a hash."""
    known = KNOWN.get(label)
    if known is not None:
        return known
    digest = hashlib.sha256(label.encode("utf-8")).digest()
    hue = int.from_bytes(digest[:2], "big") / 65536.0
    lightness = 0.48 + 0.14 * digest[2] / 255.0  # a little variation, so near hues still differ
    red, green, blue = colorsys.hls_to_rgb(hue, lightness, 0.75)
    return "#" + "".join(f"{round(255 * v):02x}" for v in (red, green, blue))


def label_colours(labels: Sequence[str]) -> list[str]:
    """The colour of each label in *labels* (e.g. a trace's label table), by name."""
    return [label_colour(label) for label in labels]
