"""The obstacles as the simulator meets them: pymunk shapes for range rays and body contacts.

The obstacle polygons of the compiled world are turned once into static pymunk shapes (a convex
polygon becomes one ``pymunk.Poly``; a concave one is split into triangles first, because pymunk's
polygons are convex). The rangers cast ``segment_query_first`` rays against them and the body's
contacts are found with ``point_query_nearest``.

Most of the time the robot is nowhere near an obstacle, so a coarse grid built here answers "is any
obstacle within reach of a body contact / of a ranger from this cell?" with one dictionary lookup,
and the pymunk queries (about a microsecond each) run only when one might hit.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
import pymunk
import shapely

from bt_linebot.scenario.world import Obstacle

NEAR_BODY = 1
"""Grid flag: an obstacle may touch the body somewhere in this cell."""
NEAR_RANGER = 2
"""Grid flag: an obstacle may be within a ranger's reach from somewhere in this cell."""

CELL = 0.10
"""Size of the broad-phase grid cells, metres."""
_KEY = 1 << 21
"""Multiplier packing a cell's (ix, iy) into one int key (|iy| stays far below half of it)."""

CONTACT_TOLERANCE = 1e-4
"""The body is in contact when its edge is within this distance of an obstacle (0.1 mm), so that
sliding along a wall reads as one contact, not a flicker of touches."""


class Contact(NamedTuple):
    """The body touching an obstacle in one sub-step.

    Attributes:
        x: Contact point on the obstacle's surface, x.
        y: Contact point, y.
        obstacle: Index of the obstacle in ``world.obstacles``.
    """

    x: float
    y: float
    obstacle: int


def convex_parts(polygon: shapely.Polygon) -> list[list[tuple[float, float]]]:
    """Split *polygon* into convex vertex lists (itself when convex, else constrained triangles)."""
    hull = polygon.convex_hull
    if not polygon.interiors and hull.area - polygon.area <= 1e-9 * max(hull.area, 1e-12):
        return [list(polygon.exterior.coords)[:-1]]
    triangles = shapely.constrained_delaunay_triangles(polygon)
    return [list(t.exterior.coords)[:-1] for t in shapely.get_parts(triangles) if t.area > 0]


class ObstacleField:
    """Static obstacles indexed for rays and contacts.

    Args:
        obstacles: The world's obstacles.
        body_radius: Radius of the robot's body circle.
        ranger_reach: Farthest any ranger ray reaches from the robot centre (body radius + max range).
        max_step: Longest distance the centre moves in one physics sub-step (for the grid margin).
    """

    def __init__(
        self, obstacles: tuple[Obstacle, ...], body_radius: float, ranger_reach: float, max_step: float
    ) -> None:
        self.obstacles = obstacles
        self.body_radius = body_radius
        self.space = pymunk.Space()
        self.filter = pymunk.ShapeFilter()
        self._index: dict[pymunk.Shape, int] = {}
        for i, obstacle in enumerate(obstacles):
            for vertices in convex_parts(obstacle.polygon):
                shape = pymunk.Poly(self.space.static_body, vertices)
                self.space.add(shape)
                self._index[shape] = i
        self.grid = self._build_grid(body_radius + CONTACT_TOLERANCE + max_step, ranger_reach)

    def _build_grid(self, body_reach: float, ranger_reach: float) -> dict[int, int]:
        """Flag every grid cell from which an obstacle is within body or ranger reach.

        Each obstacle flags only the cells around its own bounds, so obstacles far apart on a long
        track cost a few hundred cells each, not the whole rectangle that spans them all.
        """
        grid: dict[int, int] = {}
        pad = ranger_reach + CELL
        # A point anywhere in a cell is within half a diagonal of the cell's centre.
        half_diagonal = CELL * math.sqrt(0.5)
        for obstacle in self.obstacles:
            minx, miny, maxx, maxy = obstacle.polygon.bounds
            ix = np.arange(math.floor((minx - pad) / CELL), math.floor((maxx + pad) / CELL) + 1)
            iy = np.arange(math.floor((miny - pad) / CELL), math.floor((maxy + pad) / CELL) + 1)
            gx, gy = np.meshgrid(ix, iy, indexing="ij")
            centres = shapely.points((gx.ravel() + 0.5) * CELL, (gy.ravel() + 0.5) * CELL)
            distance = shapely.distance(centres, obstacle.polygon)
            flags = np.where(distance <= body_reach + half_diagonal, NEAR_BODY, 0) | np.where(
                distance <= ranger_reach + half_diagonal, NEAR_RANGER, 0
            )
            near = np.flatnonzero(flags)
            for kx, ky, flag in zip(
                gx.ravel()[near].tolist(), gy.ravel()[near].tolist(), flags[near].tolist()
            ):
                key = kx * _KEY + ky
                grid[key] = grid.get(key, 0) | flag
        return grid

    def flags(self, x: float, y: float) -> int:
        """Grid flags (``NEAR_BODY``, ``NEAR_RANGER``) at a point; 0 far from every obstacle."""
        return self.grid.get(math.floor(x / CELL) * _KEY + math.floor(y / CELL), 0)

    def cast(self, x0: float, y0: float, x1: float, y1: float) -> float:
        """Fraction (0..1) of the segment from (x0, y0) to (x1, y1) before the first obstacle; 1.0 if none."""
        info = self.space.segment_query_first((x0, y0), (x1, y1), 0.0, self.filter)
        return 1.0 if info is None else info.alpha

    def resolve(self, x: float, y: float) -> tuple[float, float, Contact | None]:
        """Push a body centred at (x, y) out of any obstacle it overlaps.

        Returns:
            The corrected centre and the contact (None when the body touches nothing). The body is
            pushed back along the contact normal, so motion along a wall is kept and motion into it
            is cancelled; where obstacles pinch the body from two sides the correction is repeated,
            and the caller rejects the motion if it still overlaps.
        """
        r = self.body_radius
        contact: Contact | None = None
        for _ in range(3):
            info = self.space.point_query_nearest((x, y), r + CONTACT_TOLERANCE, self.filter)
            if info is None:
                return x, y, contact
            px, py = info.point
            if contact is None:
                contact = Contact(px, py, self._index[info.shape])
            if info.distance >= r:
                return x, y, contact
            gx, gy = info.gradient
            x = px + gx * r
            y = py + gy * r
        return x, y, contact

    def overlaps(self, x: float, y: float) -> bool:
        """Whether a body centred at (x, y) overlaps an obstacle (beyond float rounding)."""
        info = self.space.point_query_nearest((x, y), self.body_radius, self.filter)
        return info is not None and info.distance < self.body_radius - 1e-9
