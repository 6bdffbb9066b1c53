"""Where gaps, marks and obstacles go: on straights, away from corners, the start, the crossing and
each other, with room round an obstacle for the detour.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from bt_linebot.generate.outline import Piece
from bt_linebot.generate.spacing import Samples, clear_of_other_passes

#: How far (metres) a gap keeps from the ends of its straight: a gap is met running straight.
GAP_FROM_CORNER = 0.25
#: How far an obstacle's centre keeps from the ends of its straight.
OBSTACLE_FROM_CORNER = 0.45
#: Room round an obstacle (from its centre) with no other part of the line: the detour.
DETOUR_ROOM = 0.55
#: Along-path distance that counts as "the obstacle's own piece of line" for the detour check.
DETOUR_LOCAL = 1.0


@dataclass(frozen=True)
class Placed:
    """One placed thing: ``gap``, ``mark``, ``box`` or ``circle`` at arc length ``at``.

    Attributes:
        size: Gap or mark length; box ``[along, across]``; circle radius (as a 1-tuple).
        where: Which piece it is on, for the comment (``straight``, ``arc``, ``after an arc``).
    """

    kind: str
    at: float
    size: tuple[float, ...]
    where: str


class Zones:
    """Stretches of the path already taken (cyclic), each with its own keep-out."""

    def __init__(self, length: float) -> None:
        self.length = length
        self.taken: list[tuple[float, float]] = []

    def take(self, lo: float, hi: float) -> None:
        self.taken.append((lo, hi))

    def free(self, lo: float, hi: float) -> bool:
        for a, b in self.taken:
            for shift in (-self.length, 0.0, self.length):
                if lo < b + shift and a + shift < hi:
                    return False
        return True


def _straights(pieces: list[Piece], margin: float, need: float) -> list[tuple[float, float]]:
    """The stretches of straights at least *margin* from their ends that can hold *need* metres."""
    spans = [(p.s0 + margin, p.s1 - margin - need) for p in pieces if p.kind == "straight"]
    return [(a, b) for a, b in spans if b >= a]


def _pick(rng: np.random.Generator, spans: list[tuple[float, float]]) -> float | None:
    if not spans:
        return None
    widths = np.array([b - a for a, b in spans]) + 0.05
    a, b = spans[int(rng.choice(len(spans), p=widths / widths.sum()))]
    return float(rng.uniform(a, b)) if b > a else a


def place_gaps(
    rng: np.random.Generator, pieces: list[Piece], zones: Zones, count: int
) -> list[Placed] | None:
    placed: list[Placed] = []
    for _ in range(count):
        length = float(rng.uniform(0.15, 0.30))
        for _try in range(20):
            at = _pick(rng, _straights(pieces, GAP_FROM_CORNER, length))
            if at is not None and zones.free(at - 0.3, at + length + 0.3):
                zones.take(at - 0.3, at + length + 0.3)
                placed.append(Placed("gap", round(at, 4), (round(length, 4),), "straight"))
                break
        else:
            return None
    return placed


def place_marks(
    rng: np.random.Generator, pieces: list[Piece], zones: Zones, count: int
) -> list[Placed] | None:
    placed: list[Placed] = []
    for _ in range(count):
        for _try in range(20):
            at = _pick(rng, _straights(pieces, 0.20, 0.0))
            if at is not None and zones.free(at - 0.25, at + 0.25):
                zones.take(at - 0.25, at + 0.25)
                placed.append(Placed("mark", round(at, 4), (0.30,), "straight"))
                break
        else:
            return None
    return placed


def _obstacle_size(rng: np.random.Generator) -> tuple[str, tuple[float, ...]]:
    if rng.random() < 0.5:
        return "box", (round(float(rng.uniform(0.10, 0.20)), 3), round(float(rng.uniform(0.10, 0.20)), 3))
    return "circle", (round(float(rng.uniform(0.05, 0.10)), 3),)


def place_obstacles(
    rng: np.random.Generator, pieces: list[Piece], samples: Samples, zones: Zones, count: int, on_curve: bool
) -> list[Placed] | None:
    """*count* obstacles on straights, plus one on or just after a curve when *on_curve*."""
    placed: list[Placed] = []
    wanted = ["straight"] * count + (["curve"] if on_curve else [])
    for where in wanted:
        kind, size = _obstacle_size(rng)
        for _try in range(30):
            if where == "straight":
                at = _pick(rng, _straights(pieces, OBSTACLE_FROM_CORNER, 0.0))
                label = "straight"
            else:
                at, label = _on_curve(rng, pieces)
            if at is None or not zones.free(at - 0.6, at + 0.6):
                continue
            if not clear_of_other_passes(samples, at, samples.point(at), DETOUR_ROOM, DETOUR_LOCAL):
                continue
            zones.take(at - 0.6, at + 0.6)
            placed.append(Placed(kind, round(at, 4), size, label))
            break
        else:
            return None
    return placed


def _on_curve(rng: np.random.Generator, pieces: list[Piece]) -> tuple[float | None, str]:
    """A spot on the second half of an arc, or just after one (where a robot is still turning)."""
    arcs = [p for p in pieces if p.kind == "arc" and p.length > 0.1]
    if not arcs:
        return None, ""
    arc = arcs[int(rng.integers(len(arcs)))]
    if rng.random() < 0.5:
        return float(rng.uniform(arc.s0 + 0.5 * arc.length, arc.s1)), "arc"
    return float(arc.s1 + rng.uniform(0.0, 0.12)), "after an arc"
