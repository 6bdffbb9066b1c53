"""The five ground elements: is there paint under each of them?

The painted area is one prepared shapely geometry built by the scenario compiler; each control step
the five sensor points are tested against it with one vectorised ``contains_xy`` call on two small
arrays reused from step to step. Measured on the 2-core development machine: 1.6 us for the call
plus 0.4 us to fill the arrays. A precomputed grid of cells classified inside/outside/boundary was
considered and dropped: five cell lookups alone cost 2.1 us in Python, before the exact fallback
that the boundary cells need, and a line follower's sensors sit on the paint's edges most of the
time.
"""

from __future__ import annotations

import numpy as np
import shapely
from shapely.geometry.base import BaseGeometry

_contains_xy = getattr(shapely, "lib", shapely).contains_xy
"""shapely's C predicate; ``shapely.contains_xy`` wraps it with argument handling that costs more
than the test itself on five points. The geometry is prepared once in the constructor."""


class LineSensors:
    """Samples the painted area at the five sensor points.

    Args:
        paint: All painted area of the world.
        ahead: Distance of the sensor row ahead of the axle.
        offsets: Lateral offsets of the five sensors, leftmost (+) first.
    """

    def __init__(self, paint: BaseGeometry, ahead: float, offsets: tuple[float, ...]) -> None:
        self.paint = paint
        shapely.prepare(paint)
        self.ahead = ahead
        self.offsets = tuple(float(o) for o in offsets)
        if len(self.offsets) != 5:
            raise ValueError("the robot has five line sensors")
        self._xs = np.zeros(5)
        self._ys = np.zeros(5)

    def points(self, x: float, y: float, cos_h: float, sin_h: float) -> list[tuple[float, float]]:
        """The five sensor positions for a robot at (x, y) with the given heading cosine and sine."""
        cx = x + self.ahead * cos_h
        cy = y + self.ahead * sin_h
        return [(cx - o * sin_h, cy + o * cos_h) for o in self.offsets]

    def read(self, x: float, y: float, cos_h: float, sin_h: float) -> list[bool]:
        """Paint under each sensor, leftmost first, for a robot at (x, y) with heading (cos, sin)."""
        o0, o1, o2, o3, o4 = self.offsets
        cx = x + self.ahead * cos_h
        cy = y + self.ahead * sin_h
        xs = self._xs
        ys = self._ys
        xs[0] = cx - o0 * sin_h
        xs[1] = cx - o1 * sin_h
        xs[2] = cx - o2 * sin_h
        xs[3] = cx - o3 * sin_h
        xs[4] = cx - o4 * sin_h
        ys[0] = cy + o0 * cos_h
        ys[1] = cy + o1 * cos_h
        ys[2] = cy + o2 * cos_h
        ys[3] = cy + o3 * cos_h
        ys[4] = cy + o4 * cos_h
        return _contains_xy(self.paint, xs, ys).tolist()
