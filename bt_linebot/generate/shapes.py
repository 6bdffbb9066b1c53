"""Shape templates: competition-style outlines (rectangles, notched rectangles, irregular polygons,
stadium ovals, figure-eights), with corners rounded or sharp and S-bends put into long sides.

Every function draws from the generator it is given and nothing else, so a track is a pure function
of its seed.
"""

from __future__ import annotations

import math

import numpy as np

from bt_linebot.generate.outline import (
    MAX_RADIUS,
    MAX_STRAIGHT,
    MIN_RADIUS,
    MIN_STRAIGHT,
    TIGHT_RADIUS,
    Corner,
    Leg,
    Outline,
)

#: Crossing angles of a figure-eight (degrees between the two diagonals).
CROSSING_ANGLES = (55.0, 120.0)
#: Which shapes can carry which features (a shape without a 90-degree corner cannot have a sharp turn).
SHAPES = ("rectangle", "notch", "polygon", "oval", "figure_eight")
#: What a leg solved for closure is taken to be when a corner's radius is drawn (metres).
FREE_LEG_GUESS = 0.9


def eligible_shapes(want: dict[str, bool]) -> list[str]:
    """The templates that can give a track exactly the features drawn for it."""
    if want["crossing"]:
        return ["figure_eight"]
    shapes = ["rectangle", "notch", "polygon", "oval"]
    if want["turn90"]:
        shapes = [s for s in shapes if s in ("rectangle", "notch")]
    if want["s_bend"]:
        shapes = [s for s in shapes if s != "oval"]
    return shapes


def _u(rng: np.random.Generator, lo: float, hi: float) -> float:
    return float(rng.uniform(lo, hi))


def draw_outline(rng: np.random.Generator, shape: str, want: dict[str, bool], scale: float) -> Outline:
    """One outline of *shape*, its sides about *scale* times their nominal size, corners to suit *want*."""
    if shape == "rectangle":
        outline = _rectangle(rng, scale)
    elif shape == "notch":
        outline = _notch(rng, scale)
    elif shape == "polygon":
        outline = _polygon(rng, scale)
    elif shape == "oval":
        outline = _oval(rng, want, scale)
    else:
        outline = _figure_eight(rng, scale)
    if want["s_bend"]:
        _add_s_bend(rng, outline, want, scale)
    _round_corners(rng, outline, want)
    _make_room(outline)
    if rng.random() < 0.5:  # clockwise as often as counter-clockwise
        for leg in outline.legs:
            leg.heading = -leg.heading
    outline.start = _u(rng, 0.4, 0.6)
    return outline


def _rectangle(rng: np.random.Generator, k: float) -> Outline:
    legs = [
        Leg(0, _u(rng, 0.9, 1.5) * k),
        Leg(90, _u(rng, 0.6, 1.3) * k),
        Leg(180, None, free=True),
        Leg(270, None, free=True),
    ]
    return Outline("rectangle", legs, [Corner(0.0) for _ in legs])


def _notch(rng: np.random.Generator, k: float) -> Outline:
    # Turns +90, +90, -90, +90, +90, +90: a rectangle with one corner cut away (an L).
    legs = [
        Leg(0, _u(rng, 1.0, 1.5) * k),
        Leg(90, _u(rng, 0.5, 0.8) * k),
        Leg(180, _u(rng, 0.5, 0.8) * k),
        Leg(90, _u(rng, 0.5, 0.8) * k),
        Leg(180, None, free=True),
        Leg(270, None, free=True),
    ]
    return Outline("notch", legs, [Corner(0.0) for _ in legs])


def _polygon(rng: np.random.Generator, k: float) -> Outline:
    n = int(rng.integers(5, 7))
    while True:
        turns = rng.dirichlet(np.full(n, 6.0)) * 360.0
        if turns.min() >= 40.0 and turns.max() <= 110.0:
            break
    headings = np.concatenate([[0.0], np.cumsum(turns)[:-1]])
    legs = [Leg(float(h), _u(rng, 0.6, 1.4) * k) for h in headings]
    legs[-1].length = legs[-2].length = None
    legs[-1].free = legs[-2].free = True
    return Outline("polygon", legs, [Corner(0.0) for _ in legs])


def _oval(rng: np.random.Generator, want: dict[str, bool], k: float) -> Outline:
    # A stadium: two straights joined by half circles (two 90-degree corners on a hairpin joint each).
    radius = _u(rng, 0.25, 0.30) if want["tight_curve"] else _u(rng, 0.32, min(MAX_RADIUS, 0.55 * k + 0.2))
    side = _u(rng, 0.9, 1.5) * k
    legs = [Leg(0, side), Leg(90, 2 * radius, joint=True), Leg(180, side), Leg(270, 2 * radius, joint=True)]
    return Outline("oval", legs, [Corner(radius, "hairpin") for _ in legs])


def _figure_eight(rng: np.random.Generator, k: float) -> Outline:
    """Two rectangular lobes joined by two diagonals that cross at their middles (like track two).

    The left lobe is as tall as a diagonal rises and as wide at the top as at the bottom; the right
    lobe's outer side and bottom are solved for closure, so with nothing added the right lobe closes
    on its own and the diagonals cross exactly at their middles.
    """
    theta = _u(rng, *CROSSING_ANGLES)
    alpha = (180.0 - theta) / 2.0  # the diagonals head alpha and 180 - alpha
    diagonal = _u(rng, 1.0, 1.5) * k
    rise = diagonal * math.sin(math.radians(alpha))
    left = _u(rng, 0.9, 1.4) * k
    legs = [
        Leg(0, left),  # left lobe, bottom (the start)
        Leg(alpha, diagonal, role="diagonal"),
        Leg(0, _u(rng, 0.6, 1.3) * k),  # right lobe, top
        Leg(-90, None, free=True),  # right lobe, outer side
        Leg(-180, None, free=True),  # right lobe, bottom
        Leg(180 - alpha, diagonal, role="diagonal"),
        Leg(180, left),  # left lobe, top
        Leg(270, rise),  # left lobe, outer side
    ]
    return Outline("figure_eight", legs, [Corner(0.0) for _ in legs], crossing_angle=theta)


def _add_s_bend(rng: np.random.Generator, outline: Outline, want: dict[str, bool], k: float) -> None:
    """Replace a drawn side by straight, S-bend (two opposite arcs), straight."""
    # Not leg 0: the start line and the robot's start need its straight.
    sides = [
        i
        for i, leg in enumerate(outline.legs)
        if i > 0 and not leg.free and not leg.joint and leg.role == "side"
    ]
    long_sides = [i for i in sides if (outline.legs[i].length or 0.0) >= 0.9]
    i = int(rng.choice(long_sides)) if long_sides else max(sides, key=lambda j: outline.legs[j].length or 0.0)
    leg = outline.legs[i]
    assert leg.length is not None
    angle = _u(rng, 30.0, 65.0) * (1 if rng.random() < 0.5 else -1)
    radius = (
        _u(rng, MIN_RADIUS + 0.05, TIGHT_RADIUS)
        if want["tight_curve"] and rng.random() < 0.6
        else _u(rng, 0.32, 0.4)
    )
    joint = 2 * radius * math.tan(math.radians(abs(angle)) / 2)
    # The side keeps its extent along its heading: the S-bend takes its share of it.
    before = leg.length * _u(rng, 0.3, 0.5)
    after = leg.length - before - joint * math.cos(math.radians(angle))
    new = [
        Leg(leg.heading, before),
        Leg(leg.heading + angle, joint, joint=True, role="s_bend"),
        Leg(leg.heading, after),
    ]
    outline.legs[i : i + 1] = new
    outline.corners[i:i] = [Corner(radius, "s_bend"), Corner(radius, "s_bend")]
    outline.notes.append(f"S-bend of radius {radius:.2f} m turning {abs(angle):.0f} deg")


def _round_corners(rng: np.random.Generator, outline: Outline, want: dict[str, bool]) -> None:
    """Radii for the corners not fixed by the template: sharp 90s, tight arcs or ordinary arcs."""
    open_corners = [k for k, c in enumerate(outline.corners) if c.role == "corner"]
    right_angles = [k for k in open_corners if abs(abs(outline.turn(k)) - 90.0) < 1e-6]
    sharp: set[int] = set()
    if want["turn90"] and right_angles:
        sharp = {k for k in right_angles if rng.random() < 0.5} or {int(rng.choice(right_angles))}
    arcs = [k for k in open_corners if k not in sharp]
    tight: set[int] = set()
    fixed_tight = any(c.radius and c.radius <= TIGHT_RADIUS for c in outline.corners)
    if want["tight_curve"] and arcs:
        tight = {k for k in arcs if rng.random() < 0.4}
        if not tight and not fixed_tight:
            tight = {int(rng.choice(arcs))}
    for k in open_corners:
        if k in sharp:
            outline.corners[k].radius = 0.0
        elif k in tight:
            outline.corners[k].radius = _u(rng, MIN_RADIUS, TIGHT_RADIUS)
        else:
            outline.corners[k].radius = _u(
                rng, TIGHT_RADIUS + 0.02, max(TIGHT_RADIUS + 0.03, _room(outline, k))
            )


def _make_room(outline: Outline) -> None:
    """Lengthen drawn sides too short for the arcs at their ends (the free legs absorb the change)."""
    n = len(outline.legs)
    for k, leg in enumerate(outline.legs):
        if leg.free or leg.joint or leg.length is None:
            continue
        need = outline.tangent((k - 1) % n) + outline.tangent(k) + MIN_STRAIGHT + 0.05
        if k == 0:
            need += 0.8  # the start line and the robot's start
        longest = outline.tangent((k - 1) % n) + outline.tangent(k) + MAX_STRAIGHT - 0.05
        leg.length = min(max(leg.length, need), max(need, longest))


def _room(outline: Outline, k: float) -> float:
    """The largest radius (at most 0.7 m) that leaves the drawn legs beside corner *k* a real straight."""
    n = len(outline.legs)
    half = math.tan(math.radians(abs(outline.turn(int(k)))) / 2)
    room = 0.5
    for leg in (outline.legs[int(k)], outline.legs[(int(k) + 1) % n]):
        if leg.joint:
            continue
        length = FREE_LEG_GUESS if leg.free or leg.length is None else leg.length
        room = min(room, (length - 0.25) / 2 / half)
    return room
