"""A track's outline: a closed polygon of legs whose corners are rounded into arcs or kept sharp.

The generator thinks of a track the way a person drawing one on the floor does: a few straight sides
at chosen headings, joined by corners. A corner of turn ``phi`` rounded with radius ``r`` becomes an
arc that starts ``r * tan(|phi| / 2)`` before the polygon's vertex and ends as far after it, so the
rounded path closes exactly when the polygon does. Closure is reached by leaving two legs of
non-parallel headings free and solving a 2x2 linear system for their lengths.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

#: Shortest and longest straight piece of a side (metres), as on competition tracks.
MIN_STRAIGHT = 0.20
MAX_STRAIGHT = 1.50
#: Arc radii (metres); a radius up to TIGHT_RADIUS is a tight curve.
MIN_RADIUS = 0.15
TIGHT_RADIUS = 0.30
MAX_RADIUS = 1.00


@dataclass
class Leg:
    """One side of the polygon.

    Attributes:
        heading: Absolute heading, degrees.
        length: Vertex-to-vertex length (metres); None while it is to be solved for closure.
        free: Solved for closure (by :meth:`Outline.solve`) rather than drawn.
        joint: The length is fixed by the corners on either side (an S-bend's or a hairpin's middle):
            its straight piece is zero and is left out.
        role: What it is, for placement and the header: ``side``, ``diagonal`` or ``s_bend``.
    """

    heading: float
    length: float | None
    free: bool = False
    joint: bool = False
    role: str = "side"


@dataclass
class Corner:
    """The corner after a leg: an arc of ``radius``, or a sharp turn when the radius is 0."""

    radius: float
    role: str = "corner"


@dataclass
class Piece:
    """One segment of the path as it will be written: ``straight``, ``arc`` or ``turn``."""

    kind: str
    size: float  # straight length, or arc radius (0 for a turn)
    angle: float = 0.0  # degrees, + left
    role: str = "side"
    s0: float = 0.0
    s1: float = 0.0

    @property
    def length(self) -> float:
        return self.s1 - self.s0


@dataclass
class Outline:
    """A closed polygon of legs; ``corners[k]`` joins ``legs[k]`` and ``legs[k + 1]`` (cyclically).

    Attributes:
        shape: The template it came from (``rectangle``, ``notch``, ``polygon``, ``oval``, ``figure_eight``).
        legs: The sides.
        corners: The corners, one after each leg.
        start: Where the path begins, as a fraction of leg 0's straight piece.
        crossing_angle: Intended crossing angle of a figure-eight (degrees), else None.
    """

    shape: str
    legs: list[Leg]
    corners: list[Corner]
    start: float = 0.5
    crossing_angle: float | None = None
    notes: list[str] = field(default_factory=list)

    def turn(self, k: int) -> float:
        """The heading change at corner *k* (degrees, in (-180, 180])."""
        a = (self.legs[(k + 1) % len(self.legs)].heading - self.legs[k].heading + 180.0) % 360.0 - 180.0
        return 180.0 if a == -180.0 else a

    def tangent(self, k: int) -> float:
        """How much of each adjacent leg the rounding of corner *k* takes (metres)."""
        phi = math.radians(abs(self.turn(k)))
        return self.corners[k].radius * math.tan(phi / 2.0) if self.corners[k].radius > 0 else 0.0

    def solve(self) -> bool:
        """Give the free legs (length None) the lengths that close the polygon; False if impossible."""
        free = [k for k, leg in enumerate(self.legs) if leg.free]
        fixed = np.zeros(2)
        for leg in self.legs:
            if not leg.free:
                assert leg.length is not None
                h = math.radians(leg.heading)
                fixed += leg.length * np.array([math.cos(h), math.sin(h)])
        if not free:
            return bool(np.hypot(*fixed) < 1e-9)
        if len(free) != 2:
            raise ValueError(f"an outline needs 0 or 2 free legs, not {len(free)}")
        a, b = (math.radians(self.legs[k].heading) for k in free)
        matrix = np.array([[math.cos(a), math.cos(b)], [math.sin(a), math.sin(b)]])
        if abs(np.linalg.det(matrix)) < 1e-6:
            return False
        la, lb = np.linalg.solve(matrix, -fixed)
        if la <= 0 or lb <= 0:
            return False
        self.legs[free[0]].length = float(la)
        self.legs[free[1]].length = float(lb)
        return True

    def straight(self, k: int) -> float:
        """Length of leg *k*'s straight piece once both its corners are rounded."""
        n = len(self.legs)
        length = self.legs[k].length
        assert length is not None
        return length - self.tangent((k - 1) % n) - self.tangent(k)

    def pieces(self) -> list[Piece]:
        """The path, from the start point on leg 0, as straight, arc and turn pieces with their s ranges."""
        n = len(self.legs)
        first = self.straight(0)
        out: list[Piece] = []
        after_start = first * (1.0 - self.start)
        out.append(Piece("straight", after_start, role=self.legs[0].role))
        for k in range(n):
            corner = self.corners[k]
            phi = self.turn(k)
            if corner.radius > 0:
                out.append(Piece("arc", corner.radius, phi, role=corner.role))
            else:
                out.append(Piece("turn", 0.0, phi, role=corner.role))
            nxt = (k + 1) % n
            if nxt == 0:
                out.append(Piece("straight", first * self.start, role=self.legs[0].role))
            elif not self.legs[nxt].joint or self.straight(nxt) > 1e-4:
                out.append(Piece("straight", self.straight(nxt), role=self.legs[nxt].role))
        s = 0.0
        for piece in out:
            piece.s0 = s
            if piece.kind == "straight":
                s += piece.size
            elif piece.kind == "arc":
                s += piece.size * math.radians(abs(piece.angle))
            piece.s1 = s
        return out

    def copy(self) -> Outline:
        return replace(
            self,
            legs=[replace(leg) for leg in self.legs],
            corners=[replace(c) for c in self.corners],
            notes=list(self.notes),
        )

    def scale_sides(self, factor: float) -> None:
        """Stretch every drawn side (not joints, not radii) by *factor*; :meth:`solve` must follow."""
        for leg in self.legs:
            if leg.length is not None and not leg.joint and not leg.free:
                leg.length *= factor


def valid_straights(outline: Outline, start_clearance: float) -> bool:
    """Every side's straight piece within MIN_STRAIGHT..MAX_STRAIGHT (joints: zero), and room at the start."""
    n = len(outline.legs)
    for k in range(n):
        straight = outline.straight(k)
        if outline.legs[k].joint:
            if straight < -1e-6:
                return False
            continue
        if not MIN_STRAIGHT - 1e-9 <= straight <= MAX_STRAIGHT + 1e-9:
            return False
    first = outline.straight(0)
    return first * outline.start >= start_clearance and first * (1.0 - outline.start) >= start_clearance


def path_length(pieces: list[Piece]) -> float:
    return pieces[-1].s1 if pieces else 0.0
