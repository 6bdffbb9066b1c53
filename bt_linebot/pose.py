"""A planar pose, the one small value type every layer shares."""

from __future__ import annotations

from typing import NamedTuple


class Pose(NamedTuple):
    """Position in metres and heading in radians (counter-clockwise from +x)."""

    x: float
    y: float
    heading: float
