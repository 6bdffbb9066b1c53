"""What the rangers saw a moment ago: the points their rays met, kept in the odometry frame.

A small obstacle (a circle of radius 5-9 cm) on the line of a curve or of an S-bend is seen by a
ranger's single ray for a fraction of a second, then the ray slides off it as the robot turns,
and the robot, turning back, drives into it with every ranger reading nothing. The points the rays
met are still there: :class:`RangerMemory` keeps them (dead-reckoned by odometry, good over the
few decimetres they are kept) so that the approach can stop before the body reaches one.
"""

from __future__ import annotations

import math
from collections import deque

_SPACING = 0.01
"""Travel (m) between two points kept from the same ranger: the rays sample the surface this finely."""
_KEPT = 64
"""Points kept at most (a few decimetres of travel beside an obstacle)."""


def off_arc(ahead: float, left: float, curvature: float) -> float:
    """How far (m) the point ``(ahead, left)`` of the axle lies from the arc the body follows.

    The arc leaves the axle along the heading with ``curvature`` (1/m, positive turning left); a
    nearly straight one is the heading's line.
    """
    if abs(curvature) < 1e-3:
        return abs(left)
    radius = 1.0 / curvature  # signed: the arc's centre is at (0, radius)
    return abs(math.hypot(ahead, left - radius) - abs(radius))


class RangerMemory:
    """Points met by the rangers' rays at a range in ``(near, far]`` cm, for ``travel`` metres.

    Args:
        body_radius: The body's radius (m); readings are from its edge.
        angles: The rangers' mounting angles (radians, counter-clockwise from ahead).
        near: Readings at or under this (cm) are not kept: the rangers' minimum, which a ranger stuck
            at it reads everywhere, and what the approach's own ranges already act on.
        far: Readings over this (cm) are not kept (nothing seen, or too far to matter).
        travel: Travel (m) after which a point is forgotten.
    """

    def __init__(
        self, body_radius: float, angles: tuple[float, ...], near: int, far: int, travel: float
    ) -> None:
        self._body = body_radius
        self._angles = angles
        self._near = near
        self._far = far
        self._travel = travel
        self._points: deque[tuple[float, float, float]] = deque(maxlen=_KEPT)
        self._last: list[float | None] = [None] * len(angles)

    def __len__(self) -> int:
        return len(self._points)

    def clear(self) -> None:
        """Forget every point (an obstacle gone round: its points are behind)."""
        self._points.clear()
        self._last = [None] * len(self._angles)

    def add(self, pose: tuple[float, float, float], distance: float, ranges: tuple[int, ...]) -> None:
        """Keep the points this reading's rays met; forget the ones seen ``travel`` metres ago."""
        points = self._points
        while points and distance - points[0][2] > self._travel:
            points.popleft()
        x, y, heading = pose
        for i, (reading, angle) in enumerate(zip(ranges, self._angles)):
            if not self._near < reading <= self._far:
                continue
            last = self._last[i]
            if last is not None and abs(distance - last) < _SPACING:
                continue
            self._last[i] = distance
            reach = self._body + 0.01 * reading
            points.append(
                (x + reach * math.cos(heading + angle), y + reach * math.sin(heading + angle), distance)
            )

    def nearest_swept(self, pose: tuple[float, float, float], curvature: float, band: float) -> float | None:
        """The least distance (m, from the body's edge) of a point ahead in the band the body sweeps.

        The band is ``band`` either side of the arc of ``curvature`` (1/m, positive turning left)
        that leaves ``pose`` along its heading; a point behind the axle, or beside the body outside
        that band, does not count. None when no point counts.
        """
        x, y, heading = pose
        cos_h, sin_h = math.cos(heading), math.sin(heading)
        nearest: float | None = None
        for px, py, _ in self._points:
            rx, ry = px - x, py - y
            ahead, left = rx * cos_h + ry * sin_h, ry * cos_h - rx * sin_h
            if ahead <= 0.0:
                continue
            if off_arc(ahead, left, curvature) >= band:
                continue
            gap = math.hypot(ahead, left) - self._body
            if nearest is None or gap < nearest:
                nearest = gap
        return nearest
