"""``generate_track(seed, index, ...)``: one competition-style challenge, a pure function of
``(seed, index)`` and the options.

Track *i* of seed *N* has its own random generator, seeded from ``SeedSequence([N, i])``, so it is
the same whether 1 or 1000 tracks are generated. Features are drawn first (one draw each, in a fixed
order), then outlines are drawn, stretched to the length drawn, and refused until one satisfies
every rule: straights and radii in range, the spacing rule, the crossing where it should be, room
for every gap, mark and obstacle. The accepted file is compiled by the scenario compiler itself.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from bt_linebot.errors import InputError, ScenarioError
from bt_linebot.generate.features import FEATURES
from bt_linebot.generate.outline import TIGHT_RADIUS, Outline, Piece, valid_straights
from bt_linebot.generate.placement import (
    Placed,
    Zones,
    place_gaps,
    place_marks,
    place_obstacles,
)
from bt_linebot.generate.shapes import draw_outline, eligible_shapes
from bt_linebot.generate.spacing import Samples, crossing_zone, crossings, well_spaced
from bt_linebot.generate.writer import goal_text, scenario_text

#: The default range of track lengths (metres): Micro-Rato and RoboCup-junior sizes.
DEFAULT_LENGTH = (3.0, 12.0)
#: The widest range ``--length`` accepts.
LENGTH_BOUNDS = (3.0, 20.0)
#: A range must reach this long (metres): below it the shapes have no room for their arcs and features.
SHORTEST_LOOP = 5.0
#: How near the range a track's length must come (metres): a millimetre, the contract's own tolerance.
LENGTH_TOLERANCE = 0.001
#: Outlines tried for one draw of the features.
MAX_ATTEMPTS = 200
#: How many times the features left to chance are drawn again when a draw does not fit.
REDRAWS = 4
#: Clear straight before and after the start line (metres): the start line and the robot's start.
START_CLEARANCE = 0.35
#: Speed (m/s) the time limit allows for, well below the seed tree's 0.38 m/s, plus time per obstacle.
ALLOWED_SPEED = 0.18
OBSTACLE_TIME = 15.0


@dataclass(frozen=True)
class GeneratedTrack:
    """One generated challenge.

    Attributes:
        index: Its number within the seed.
        name: The scenario's name (also the file's stem).
        text: The scenario file.
        features: What the track really has, by feature name.
        length: Track length, metres.
        shape: The outline template.
    """

    index: int
    name: str
    text: str
    features: dict[str, bool]
    length: float
    shape: str


def track_name(seed: int, index: int) -> str:
    """The name (and file stem) of track *index* of *seed*; independent of how many are made."""
    return f"gen-s{seed}-{index:04d}"


def track_rng(seed: int, index: int) -> np.random.Generator:
    """The generator that owns all of track *index*'s randomness."""
    return np.random.Generator(np.random.PCG64(np.random.SeedSequence([seed, index])))


def generate_track(
    seed: int, index: int, chances: dict[str, float], length: tuple[float, float] = DEFAULT_LENGTH
) -> GeneratedTrack:
    """Generate track *index* of *seed* with feature probabilities *chances* and a length in *length*.

    Raises:
        InputError: No track with the drawn features fits the length range (``--length`` is blamed).
    """
    rng = track_rng(seed, index)
    want = {f.name: bool(rng.random() < chances[f.name]) for f in FEATURES}
    for _round in range(REDRAWS + 1):
        for _attempt in range(MAX_ATTEMPTS):
            track = _attempt_track(rng, seed, index, want, length)
            if track is not None:
                return track
        # This draw does not fit the length range (a figure-eight in 3 m, say): draw again the features
        # left to chance, each less likely every time (the last draw leaves them all out); those switched
        # on or off stay as they are.
        fade = 1.0 - (_round + 1) / REDRAWS
        want = {
            f.name: bool(rng.random() < chances[f.name] * fade)
            if 0.0 < chances[f.name] < 1.0
            else want[f.name]
            for f in FEATURES
        }
    drawn = ", ".join(name for name, yes in want.items() if yes) or "no features"
    raise InputError.single(
        "--length",
        0,
        0,
        f"track {index} of seed {seed} ({drawn}) did not fit {length[0]:g}-{length[1]:g} m in "
        f"{MAX_ATTEMPTS * (REDRAWS + 1)} tries; widen --length or ask for fewer features",
    )


def _fit_length(outline: Outline, target: float) -> list[Piece] | None:
    """Stretch the drawn sides until the path is *target* long; the pieces, or None."""
    if not outline.solve():
        return None
    pieces = outline.pieces()
    for _ in range(10):
        total = pieces[-1].s1
        if abs(total - target) < LENGTH_TOLERANCE / 2:
            break
        if any(p.kind == "straight" and p.size < 0.0 for p in pieces):
            return None  # sides shorter than their arcs need
        # Stretching the drawn sides by c stretches the solved ones too: the legs grow by about c.
        sides = sum(leg.length or 0.0 for leg in outline.legs if not leg.joint)
        outline.scale_sides(min(1.6, max(0.5, 1.0 + (target - total) / sides)))
        if not outline.solve():
            return None
        pieces = outline.pieces()
    return pieces


def _attempt_track(
    rng: np.random.Generator, seed: int, index: int, want: dict[str, bool], length: tuple[float, float]
) -> GeneratedTrack | None:
    shape = str(rng.choice(eligible_shapes(want)))
    # A track with more on it needs longer sides to hold it all.
    load = sum(want[name] for name in ("s_bend", "gap", "mark", "obstacle", "obstacle_on_curve"))
    scale = float(rng.uniform(0.9, 1.0 + 0.1 * load))
    aim = float(rng.uniform(*length))
    for _ in range(3):
        outline = draw_outline(rng, shape, want, scale=scale)
        if not outline.solve():
            return None
        # Stretch the shape to a length drawn from the range, not so far that it loses its proportions;
        # a shape far from the range is drawn again at a size that suits it.
        natural = outline.pieces()[-1].s1
        lo, hi = max(length[0], 0.85 * natural), min(length[1], 1.25 * natural)
        if lo <= hi:
            break
        scale *= aim / natural
    else:
        return None
    target = float(rng.uniform(lo, hi))
    pieces = _fit_length(outline, target)
    if pieces is None or not valid_straights(outline, START_CLEARANCE):
        return None
    total = pieces[-1].s1
    if not length[0] - LENGTH_TOLERANCE <= total <= length[1] + LENGTH_TOLERANCE:
        return None
    samples = Samples(pieces)
    if math.hypot(samples.end.x, samples.end.y) > 1e-6:
        return None
    zones = Zones(total)
    zones.take(-0.45, 0.45)
    crossing = None
    if want["crossing"]:
        found = crossings(samples)
        if len(found) != 1:
            return None
        s_a, s_b, point = found[0]
        assert outline.crossing_angle is not None
        zone = crossing_zone(outline.crossing_angle)
        if not all(_on_diagonal(pieces, s, zone) for s in (s_a, s_b)):
            return None
        crossing = (point, zone)
        for s in (s_a, s_b):
            zones.take(s - zone - 0.1, s + zone + 0.1)
    if not well_spaced(samples, crossing):
        return None
    obstacles = place_obstacles(
        rng, pieces, samples, zones, _count(rng, want["obstacle"], total), want["obstacle_on_curve"]
    )
    gaps = place_gaps(rng, pieces, zones, _count(rng, want["gap"], total))
    marks = place_marks(rng, pieces, zones, _count(rng, want["mark"], total))
    if obstacles is None or gaps is None or marks is None:
        return None
    goal = _goal(rng, want)
    time_limit = _time_limit(total, goal, len(obstacles))
    features = _features(outline, pieces, gaps, marks, obstacles, goal)
    if features != want:  # e.g. every tight arc of the S-bend side was stretched away: draw again
        return None
    name = track_name(seed, index)
    text = scenario_text(
        name=name,
        header=_header(seed, index, outline, pieces, features, gaps, marks, obstacles, goal, time_limit),
        description=_description(outline, total, features),
        seed=index,
        pieces=pieces,
        gaps=gaps,
        marks=marks,
        obstacles=obstacles,
        goal=goal,
        time_limit=time_limit,
    )
    from bt_linebot.scenario import load_world_from_string

    try:
        load_world_from_string(text, source=f"{name}.yaml")
    except ScenarioError:
        return None
    return GeneratedTrack(index, name, text, features, round(total, 4), shape)


def _on_diagonal(pieces: list[Piece], s: float, zone: float) -> bool:
    """*s* lies on a diagonal straight with at least *zone* of it on both sides."""
    return any(
        p.kind == "straight" and p.role == "diagonal" and p.s0 + zone <= s <= p.s1 - zone for p in pieces
    )


def _count(rng: np.random.Generator, wanted: bool, total: float) -> int:
    extra = rng.random() < (0.4 if total > 7.0 else 0.1)
    return (1 + int(extra)) if wanted else 0


def _goal(rng: np.random.Generator, want: dict[str, bool]) -> list[object]:
    laps = int(rng.integers(2, 4)) if want["laps"] else 1
    goal: list[object] = [laps]
    if want["turn_around"]:
        goal += ["turn_around", 1]
    if want["stop"]:
        goal.append("stop_at_start")
    return goal


def _time_limit(total: float, goal: list[object], obstacles: int) -> float:
    """Enough for a sane tree: every lap at ALLOWED_SPEED, time round each obstacle, turning, stopping."""
    laps = sum(g for g in goal if isinstance(g, int))
    seconds = laps * (total / ALLOWED_SPEED + OBSTACLE_TIME * obstacles) + 10.0
    seconds += 10.0 * goal.count("turn_around") + 5.0 * goal.count("stop_at_start")
    return float(10 * math.ceil(seconds / 10))


def _features(
    outline: Outline,
    pieces: list[Piece],
    gaps: list[Placed],
    marks: list[Placed],
    obstacles: list[Placed],
    goal: list[object],
) -> dict[str, bool]:
    laps = sum(g for g in goal if isinstance(g, int))
    return {
        "crossing": outline.shape == "figure_eight",
        "tight_curve": any(p.kind == "arc" and p.size <= TIGHT_RADIUS for p in pieces),
        "turn90": any(p.kind == "turn" for p in pieces),
        "s_bend": any(p.role == "s_bend" for p in pieces),
        "gap": bool(gaps),
        "mark": bool(marks),
        "obstacle": any(o.where == "straight" for o in obstacles),
        "obstacle_on_curve": any(o.where != "straight" for o in obstacles),
        "laps": laps > (2 if "turn_around" in goal else 1),
        "turn_around": "turn_around" in goal,
        "stop": "stop_at_start" in goal,
    }


_SHAPE_NAMES = {
    "rectangle": "rounded rectangle",
    "notch": "L-shaped loop",
    "polygon": "irregular polygon",
    "oval": "stadium oval",
    "figure_eight": "figure-eight",
}


def _description(outline: Outline, total: float, features: dict[str, bool]) -> str:
    has = [name for name, yes in features.items() if yes]
    return f"Generated {_SHAPE_NAMES[outline.shape]}, {total:.2f} m; features: {', '.join(has) or 'none'}."


def _header(
    seed: int,
    index: int,
    outline: Outline,
    pieces: list[Piece],
    features: dict[str, bool],
    gaps: list[Placed],
    marks: list[Placed],
    obstacles: list[Placed],
    goal: list[object],
    time_limit: float,
) -> list[str]:
    total = pieces[-1].s1
    shape = _SHAPE_NAMES[outline.shape]
    if outline.crossing_angle is not None:
        shape += f", crossing itself once at {outline.crossing_angle:.0f} deg"
    arcs = [p for p in pieces if p.kind == "arc"]
    radii = (
        f"arc radii {min(p.size for p in arcs):.2f}-{max(p.size for p in arcs):.2f} m" if arcs else "no arcs"
    )
    turns = sum(p.kind == "turn" for p in pieces)
    placed = [f"gap {g.size[0]:.2f} m at s = {g.at:.2f}" for g in gaps]
    placed += [f"mark at s = {m.at:.2f}" for m in marks]
    for o in obstacles:
        size = (
            f"{o.size[0]:.2f} x {o.size[1]:.2f} m box" if o.kind == "box" else f"circle r {o.size[0]:.2f} m"
        )
        placed.append(f"{size} at s = {o.at:.2f} ({o.where})")
    return [
        f"Generated by `bt-linebot generate --seed {seed}`: track {index} of seed {seed} (the same "
        "whatever --count).",
        f"Drawn: {shape}, {total:.2f} m, {len(pieces)} segments, {radii}, {turns} sharp corner(s).",
        *(f"  {note}" for note in outline.notes),
        f"Placed: {'; '.join(placed) if placed else 'nothing on the line'}.",
        f"Goal: {goal_text(goal)} within {time_limit:g} s.",
        "Features: " + ", ".join(f"{name} {'yes' if yes else 'no'}" for name, yes in features.items()) + ".",
        "",
    ]
