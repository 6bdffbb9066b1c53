"""Paint geometry: the shapely polygons of the painted line, its gaps, the start line and marks.

The centre line is cut into the pieces that carry paint (the path minus the gap intervals, joined
through s = 0 on a closed path) and each piece is buffered to the line width with mitre joins.
"""

from __future__ import annotations

import math

import numpy as np
import shapely
from shapely.geometry import LineString
from shapely.geometry import Polygon as ShapelyPolygon

from bt_linebot.scenario.centerline import Layout

#: Mitre joins longer than this many half-widths are bevelled (only corners sharper than ~170 deg).
MITRE_LIMIT = 12.0


def bar(x: float, y: float, direction: float, length: float, width: float) -> ShapelyPolygon:
    """A rectangle centred on ``(x, y)``: *length* along *direction* (radians), *width* across."""
    ux, uy = math.cos(direction) * length / 2, math.sin(direction) * length / 2
    nx, ny = -math.sin(direction) * width / 2, math.cos(direction) * width / 2
    return ShapelyPolygon(
        [
            (x - ux - nx, y - uy - ny),
            (x + ux - nx, y + uy - ny),
            (x + ux + nx, y + uy + ny),
            (x - ux + nx, y - uy + ny),
        ]
    )


def _point_at(layout: Layout, s: float) -> tuple[float, float]:
    pts, ss = layout.points, layout.s
    i = int(np.clip(np.searchsorted(ss, s, side="right") - 1, 0, len(ss) - 2))
    span = ss[i + 1] - ss[i]
    t = 0.0 if span <= 0 else min(max((s - ss[i]) / span, 0.0), 1.0)
    p = pts[i] + t * (pts[i + 1] - pts[i])
    return float(p[0]), float(p[1])


def substring(layout: Layout, a: float, b: float) -> list[tuple[float, float]]:
    """Centre-line coordinates from s = a to s = b (a < b, no wrapping)."""
    inner = (layout.s > a) & (layout.s < b)
    coords = [_point_at(layout, a)]
    coords.extend((float(x), float(y)) for x, y in layout.points[inner])
    coords.append(_point_at(layout, b))
    return coords


def painted_pieces(
    layout: Layout, closed: bool, gaps: list[tuple[float, float]]
) -> list[list[tuple[float, float]]]:
    """Centre-line pieces that carry paint: the path with the gap intervals removed."""
    length = float(layout.s[-1])
    if not gaps:
        return [[(float(x), float(y)) for x, y in layout.points]]
    intervals: list[tuple[float, float]] = []
    cursor = 0.0
    for at, size in sorted(gaps):
        if at > cursor:
            intervals.append((cursor, at))
        cursor = max(cursor, at + size)
    if cursor < length:
        intervals.append((cursor, length))
    pieces: list[list[tuple[float, float]]] = []
    wrap = closed and len(intervals) >= 2 and intervals[0][0] == 0.0 and intervals[-1][1] == length
    if wrap:
        # The paint runs on through s = 0: one piece, so the join there is a real join, not two caps.
        last, first = intervals.pop(), intervals.pop(0)
        pieces.append(substring(layout, last[0], length) + substring(layout, 0.0, first[1])[1:])
    pieces.extend(substring(layout, a, b) for a, b in intervals if b - a > 1e-9)
    return pieces


def buffer_piece(coords: list[tuple[float, float]], width: float) -> shapely.Geometry:
    """One painted piece of centre line, buffered to *width* (flat caps, mitre joins)."""
    # A corner that almost reverses the path (`turn: -179.9`) makes GEOS divide by ~0 while it works
    # out the mitre it then bevels (MITRE_LIMIT); the polygon is valid, but numpy's ufunc wrapper would
    # print a RuntimeWarning among the located diagnostics. The result is checked instead.
    with np.errstate(divide="ignore", invalid="ignore"):
        paint = LineString(coords).buffer(
            width / 2, cap_style="flat", join_style="mitre", mitre_limit=MITRE_LIMIT
        )
    if not paint.is_valid:  # pragma: no cover - GEOS's buffer returns valid polygons
        raise AssertionError(f"the painted line is not a valid polygon: {shapely.is_valid_reason(paint)}")
    return paint
