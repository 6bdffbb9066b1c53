"""The path's centre line: turtle-style segments laid out as a polyline, and its query arrays.

Arcs are discretised so that every chord stays within :data:`ARC_TOLERANCE` of the true arc (half the
1 mm the contract allows, for margin). Vertices lie on the true curve and carry their *true* arc length,
so the total length of an arc is exactly ``radius * angle`` and straight pieces are exact; between two
vertices, s maps linearly onto the chord.

:class:`~bt_linebot.scenario.centerline_index.CenterlineIndex` (re-exported here) holds the per-chord
arrays and answers ``pose_at`` / ``project`` on them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from bt_linebot.pose import Pose
from bt_linebot.scenario.centerline_index import CenterlineIndex

__all__ = [
    "ARC_TOLERANCE",
    "MAX_CHORDS",
    "CenterlineIndex",
    "Layout",
    "Primitive",
    "TooManyChordsError",
    "arc_pieces",
    "lay_out",
]

#: Largest distance between a chord and the true arc (metres).
ARC_TOLERANCE = 0.0005
#: Most chords in one path (a path needing more is refused as absurd).
MAX_CHORDS = 200_000


@dataclass(frozen=True)
class Primitive:
    """One segment of the path as written, with where it lies along s.

    Attributes:
        kind: ``"straight"``, ``"arc"`` or ``"turn"``.
        index: Position of the segment in ``track.path``.
        s0: Arc length where it begins.
        s1: Arc length where it ends (``s0`` for a turn).
        start: Pose where it begins.
        radius: Arc radius (0 for straights and turns).
        angle: Heading change in radians (+ left; 0 for straights).
    """

    kind: str
    index: int
    s0: float
    s1: float
    start: Pose
    radius: float = 0.0
    angle: float = 0.0


@dataclass(frozen=True)
class Layout:
    """A laid-out path: vertices, their arc lengths and headings at both ends of each chord."""

    points: np.ndarray
    s: np.ndarray
    heading0: np.ndarray
    heading1: np.ndarray
    primitives: tuple[Primitive, ...]
    end: Pose


class TooManyChordsError(ValueError):
    """The path would need more than :data:`MAX_CHORDS` chords."""


def arc_pieces(radius: float, angle: float, tolerance: float = ARC_TOLERANCE) -> int:
    """How many chords keep an arc of *radius* turning *angle* radians within *tolerance*."""
    if radius <= tolerance:
        step = math.pi / 4
    else:
        step = 2.0 * math.acos(1.0 - tolerance / radius)
    return max(1, math.ceil(abs(angle) / step - 1e-9))


def lay_out(start: Pose, segments: list[tuple[str, float, float]]) -> Layout:
    """Lay segments end to end from *start*.

    Args:
        start: Pose at s = 0 (heading in radians).
        segments: ``(kind, length_or_radius, angle_radians)`` per segment: ``("straight", L, 0)``,
            ``("arc", r, a)`` or ``("turn", 0, a)``.

    Returns:
        The polyline with its true arc lengths and chord-end headings.

    Raises:
        TooManyChordsError: The arcs would need an absurd number of chords.
    """
    x, y, h = start
    s = 0.0
    pts: list[tuple[float, float]] = [(x, y)]
    ss: list[float] = [0.0]
    h0: list[float] = []
    h1: list[float] = []
    prims: list[Primitive] = []
    for index, (kind, size, angle) in enumerate(segments):
        begin = Pose(x, y, h)
        if kind == "turn":
            h += angle
            prims.append(Primitive("turn", index, s, s, begin, 0.0, angle))
            continue
        if kind == "straight":
            x += size * math.cos(h)
            y += size * math.sin(h)
            s0, s = s, s + size
            pts.append((x, y))
            ss.append(s)
            h0.append(h)
            h1.append(h)
            prims.append(Primitive("straight", index, s0, s, begin))
            continue
        radius = size
        n = arc_pieces(radius, angle)
        if len(pts) + n > MAX_CHORDS:
            raise TooManyChordsError(index)
        side = 1.0 if angle > 0 else -1.0
        cx = x - side * radius * math.sin(h)
        cy = y + side * radius * math.cos(h)
        s0 = s
        step = angle / n
        for k in range(1, n + 1):
            hk = h + k * step
            px = cx + side * radius * math.sin(hk)
            py = cy - side * radius * math.cos(hk)
            pts.append((px, py))
            ss.append(s0 + radius * abs(angle) * k / n)
            h0.append(hk - step)
            h1.append(hk)
        x, y = pts[-1]
        h += angle
        s = s0 + radius * abs(angle)
        ss[-1] = s
        prims.append(Primitive("arc", index, s0, s, begin, radius, angle))
    return Layout(
        points=np.asarray(pts, dtype=float),
        s=np.asarray(ss, dtype=float),
        heading0=np.asarray(h0, dtype=float),
        heading1=np.asarray(h1, dtype=float),
        primitives=tuple(prims),
        end=Pose(x, y, h),
    )
