"""Where the centre line crosses itself: one :class:`~bt_linebot.scenario.world.Cross` per place.

Found before any buffering, on the chords alone (an STRtree query in blocks), because a path laid
over itself would make GEOS's buffer crawl: such a path is refused here first.
"""

from __future__ import annotations

import math

import numpy as np
import shapely

from bt_linebot.scenario.centerline_index import CenterlineIndex
from bt_linebot.scenario.world import Cross

#: Most places where the centre line may meet itself: a track crosses itself at a few places; more
#: means it runs along itself (a loop laid over another), which cannot be painted or followed.
MAX_SELF_MEETINGS = 5000
#: Chords queried at once when looking for places where the path meets itself: the first block,
#: and the largest (each block doubles).
_FIRST_BLOCK = 16
_LAST_BLOCK = 4096


class PathOverlapsItselfError(ValueError):
    """The centre line meets itself at more than :data:`MAX_SELF_MEETINGS` places: it runs along itself.

    ``args[0]`` is the first chord found to meet too many others.
    """


def _meeting_pairs(index: CenterlineIndex, chords: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Pairs ``(i, j)``, ``j > i + 1``, of chords that meet (closing chords of a ring excluded).

    Queried in blocks that start small and double, so that a path laid over itself (every chord
    meeting hundreds of others) is refused after a small block instead of materialising millions of
    pairs, while an ordinary path needs only a handful of queries.

    Raises:
        PathOverlapsItselfError: More than :data:`MAX_SELF_MEETINGS` pairs.
    """
    m_chords = len(chords)
    tree = shapely.STRtree(chords)
    found_i: list[np.ndarray] = []
    found_j: list[np.ndarray] = []
    total, lo, block = 0, 0, _FIRST_BLOCK
    while lo < m_chords:
        i, j = tree.query(chords[lo : lo + block], predicate="intersects")
        i = i + lo
        keep = j - i > 1
        if index.closed:
            keep &= ~((i == 0) & (j == m_chords - 1))
        i, j = i[keep], j[keep]
        total += len(i)
        if total > MAX_SELF_MEETINGS:
            raise PathOverlapsItselfError(int(i[0]))
        found_i.append(i)
        found_j.append(j)
        lo, block = lo + block, min(2 * block, _LAST_BLOCK)
    return np.concatenate(found_i), np.concatenate(found_j)


def self_crosses(index: CenterlineIndex, width: float) -> list[Cross]:
    """Where the centre line crosses itself, one :class:`Cross` per place, with every pass's s.

    Raises:
        PathOverlapsItselfError: The path runs along itself rather than crossing itself.
    """
    m_chords = len(index.s0)
    if m_chords < 3:
        return []
    ends = index.a + index.d
    chords = shapely.linestrings(np.stack([index.a, ends], axis=1))
    i, j = _meeting_pairs(index, chords)
    if len(i) == 0:
        return []
    points = shapely.centroid(shapely.intersection(chords[i], chords[j]))
    # Per pair, not get_coordinates (which skips empty points): chords that touch only within
    # floating-point noise (a 1e-9 m chord) can intersect as an empty geometry.
    found = ~shapely.is_empty(points)
    xy = shapely.get_coordinates(points[found])
    hits: list[tuple[float, float, float, float]] = []
    for (x, y), a, b in zip(xy, i[found], j[found], strict=True):
        sa = _s_on(index, int(a), x, y)
        sb = _s_on(index, int(b), x, y)
        if not index.closed and min(sa, sb) < 1e-9 and max(sa, sb) > index.length - 1e-9:
            continue  # an open path ending where it began only touches itself
        hits.append((x, y, sa, sb))
    crosses: list[Cross] = []
    used = [False] * len(hits)
    hx = np.array([h[0] for h in hits])
    hy = np.array([h[1] for h in hits])
    for k, (x, y, _, _) in enumerate(hits):
        if used[k]:
            continue
        # numpy picks the few candidates near this hit; the exact test is the scalar one.
        near = np.flatnonzero(np.abs(hx - x) + np.abs(hy - y) <= 2 * width)
        members = [
            int(n) for n in near if not used[n] and math.hypot(hits[n][0] - x, hits[n][1] - y) <= width
        ]
        group = [hits[n] for n in members]
        for n in members:
            used[n] = True
        passes = _distinct(sorted(s for h in group for s in h[2:]), 2 * width, index)
        if len(passes) >= 2:
            gx = float(np.mean([h[0] for h in group]))
            gy = float(np.mean([h[1] for h in group]))
            crosses.append(Cross(x=gx, y=gy, s=tuple(passes), kind="self"))
    return crosses


def _s_on(index: CenterlineIndex, chord: int, x: float, y: float) -> float:
    ax, ay = index.a[chord]
    dx, dy = index.d[chord]
    t = min(max(((x - ax) * dx + (y - ay) * dy) * index.inv_len2[chord], 0.0), 1.0)
    return float(index.s0[chord] + t * index.ds[chord])


def _distinct(values: list[float], tolerance: float, index: CenterlineIndex) -> list[float]:
    """Merge s values closer than *tolerance* (across s = 0 too on a closed path)."""
    out: list[float] = []
    for v in values:
        if out and v - out[-1] <= tolerance:
            continue
        out.append(v)
    if index.closed and len(out) >= 2 and out[0] + index.length - out[-1] <= tolerance:
        out.pop()
    return out
