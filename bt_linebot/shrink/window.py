"""A short open track cut out of a longer one around a failing spot.

The cut keeps the segments (or parts of them) from ``s = a`` to ``s = b``, starts the new path at the
pose the old one had at ``a`` (so absolutely placed obstacles stay where they were), moves gaps,
marks and ``at:`` obstacles inside the cut by ``-a``, and drops the rest. The goal becomes one lap of
the open path: drive from its start to its end.
"""

from __future__ import annotations

import copy
import math
from typing import Any

import shapely

from bt_linebot.scenario.geometry import pose_at
from bt_linebot.scenario.world import World

#: Pieces shorter than this (metres) are left out of the cut.
TINY = 1e-4


def _round(value: float) -> float:
    return round(float(value), 6)


def _pieces(world: World, a: float, b: float) -> list[dict[str, Any]]:
    """The path segments between unwrapped arc lengths *a* and *b* (closed paths wrap once)."""
    length = world.length
    laps = (-length, 0.0, length) if world.closed else (0.0,)
    path: list[dict[str, Any]] = []
    for offset in laps:
        for p in world.primitives:
            s0, s1 = p.s0 + offset, p.s1 + offset
            if p.kind == "turn":
                if a + TINY < s0 < b - TINY:
                    path.append({"turn": _round(math.degrees(p.angle))})
                continue
            lo, hi = max(s0, a), min(s1, b)
            if hi - lo < TINY:
                continue
            if p.kind == "straight":
                path.append({"straight": _round(hi - lo)})
            else:
                fraction = (hi - lo) / (s1 - s0)
                path.append(
                    {"arc": {"radius": _round(p.radius), "angle": _round(math.degrees(p.angle) * fraction)}}
                )
    return path


def _inside(at: float, a: float, b: float, length: float, closed: bool) -> float | None:
    """*at* as an offset from *a* when it lies in ``[a, b]`` (trying one lap either way on a closed path)."""
    for shift in (-length, 0.0, length) if closed else (0.0,):
        if a <= at + shift <= b:
            return at + shift - a
    return None


def cut(data: dict[str, Any], world: World, a: float, b: float) -> tuple[dict[str, Any], list[str]]:
    """The scenario *data* reduced to an open track from s = *a* to *b* (``a < b``, unwrapped).

    Returns:
        The new data and what the cut removed, in words.
    """
    length = world.length
    new = copy.deepcopy(data)
    track = new["track"]
    start = pose_at(world, a % length if world.closed else max(a, 0.0))
    track["start"] = {
        "x": _round(start.x),
        "y": _round(start.y),
        "heading": _round(math.degrees(start.heading)),
    }
    track["path"] = _pieces(world, a, b)
    track["closed"] = False
    new_length = b - a
    removed: list[str] = []
    gaps = []
    for gap in track.get("gaps") or []:
        at = _inside(float(gap["at"]), a, b, length, world.closed)
        if at is not None and at + float(gap["length"]) <= new_length:
            gaps.append({**gap, "at": _round(at)})
        else:
            removed.append(f"gap at s = {float(gap['at']):.2f} (outside the cut)")
    track["gaps"] = gaps
    marks = []
    for mark in track.get("marks") or []:
        at = _inside(float(mark["at"]), a, b, length, world.closed)
        if at is not None and 0.35 <= at <= new_length - 0.05:
            marks.append({**mark, "at": _round(at)})
        else:
            removed.append(f"mark at s = {float(mark['at']):.2f} (outside the cut)")
    track["marks"] = marks
    line = shapely.LineString(
        [(p.x, p.y) for p in (pose_at(world, (a + k * new_length / 50) % length) for k in range(51))]
    )
    obstacles = []
    for i, item in enumerate(new.get("obstacles") or []):
        compiled = world.obstacles[i] if i < len(world.obstacles) else None
        shape = next(iter(item))
        spec = item[shape]
        if isinstance(spec, dict) and spec.get("at") is not None:
            at = _inside(float(spec["at"]), a, b, length, world.closed)
            if at is not None and 0.25 <= at <= new_length:
                obstacles.append({shape: {**spec, "at": _round(at)}})
                continue
        elif compiled is None or compiled.polygon.distance(line) <= 0.6:
            obstacles.append(item)
            continue
        removed.append(f"obstacle {i + 1} ({shape}, outside the cut)")
    new["obstacles"] = obstacles
    robot = dict(new.get("robot") or {})
    robot["start"] = {"at": 0.10}
    new["robot"] = robot
    new.setdefault("challenge", {})["goal"] = [{"laps": 1}]
    return new, removed
