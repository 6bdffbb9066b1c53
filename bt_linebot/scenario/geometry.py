"""Maps between arc length s and the plane: ``pose_at`` (s -> pose) and ``project`` ((x, y) -> s).

Both read only the numpy arrays that the compiler precomputed in ``world.index``; no shapely call
happens here, because the referee projects the robot every control step. ``project`` with an
``s_hint`` searches only the chords within ``window`` of the hint (wrapping around on a closed path),
which is both fast and right where the path crosses itself: near a figure-eight's cross the nearest
point of the *other* pass is as close as the current one, and only continuity tells them apart.
"""

from __future__ import annotations

import bisect
import math

import numpy as np

from bt_linebot.pose import Pose
from bt_linebot.scenario.centerline import CenterlineIndex
from bt_linebot.scenario.world import World


def _index(world: World) -> CenterlineIndex:
    index = world.index
    assert index is not None  # World.__post_init__ always builds it
    return index


def wrap_s(world: World, s: float) -> float:
    """Bring *s* into ``[0, length)`` on a closed path, or clamp it to ``[0, length]`` on an open one."""
    length = world.length
    if world.closed:
        s = math.fmod(s, length)
        return s + length if s < 0 else s
    return min(max(s, 0.0), length)


def pose_at(world: World, s: float) -> Pose:
    """The centre-line pose at arc length *s* (wrapped on a closed path, clamped on an open one).

    Positions lie on the discretised centre line (within 1 mm of the true arc); headings are the true
    tangent, interpolated along each chord. At a sharp ``turn`` the pose takes the heading after it.
    """
    index = _index(world)
    s = wrap_s(world, float(s))
    i = bisect.bisect_right(index.s0_list, s) - 1
    i = min(max(i, 0), len(index.s0_list) - 1)
    ax, ay, dx, dy, _, s0, ds = index.rows[i]
    h0, dh = index.headings[i]
    t = (s - s0) / ds if ds > 0 else 0.0
    t = min(max(t, 0.0), 1.0)
    return Pose(ax + t * dx, ay + t * dy, h0 + t * dh)


def poses_at(world: World, s: np.ndarray) -> np.ndarray:
    """Vectorised :func:`pose_at`: an ``(N, 3)`` array of ``x, y, heading`` for an array of s."""
    index = _index(world)
    s = np.asarray(s, dtype=float)
    s = np.mod(s, world.length) if world.closed else np.clip(s, 0.0, world.length)
    i = np.clip(np.searchsorted(index.s0, s, side="right") - 1, 0, len(index.s0) - 1)
    ds = index.ds[i]
    t = np.clip(np.divide(s - index.s0[i], ds, out=np.zeros_like(s), where=ds > 0), 0.0, 1.0)
    xy = index.a[i] + t[:, None] * index.d[i]
    return np.column_stack([xy, index.h0[i] + t * index.dh[i]])


#: Above this many chords in the searched window, numpy's vectorised search beats the plain loop.
_LOOP_LIMIT = 160


def _nearest(
    index: CenterlineIndex, lo: int, hi: int, x: float, y: float, s_min: float, s_max: float
) -> tuple[float, int, float]:
    """Nearest point on chords ``lo:hi`` whose s lies in ``[s_min, s_max]``: ``(squared distance, chord, t)``.

    Only the first and last chord of the range can straddle the window's ends, so only they get
    their ``t`` range narrowed.
    """
    rows = index.rows
    best, best_k, best_t = math.inf, lo, 0.0
    if hi - lo > _LOOP_LIMIT:
        a = index.a[lo:hi]
        d = index.d[lo:hi]
        px = x - a[:, 0]
        py = y - a[:, 1]
        tt = (px * d[:, 0] + py * d[:, 1]) * index.inv_len2[lo:hi]
        np.clip(tt, 0.0, 1.0, out=tt)
        ex = px - tt * d[:, 0]
        ey = py - tt * d[:, 1]
        dist2 = ex * ex + ey * ey
        # The two end chords are redone below with their window limits.
        dist2[0] = dist2[-1] = math.inf
        j = int(np.argmin(dist2))
        best, best_k, best_t = float(dist2[j]), lo + j, float(tt[j])
        chords: tuple[int, ...] = (lo, hi - 1)
    else:
        chords = tuple(range(lo, hi))
    last = hi - 1
    for k in chords:
        ax, ay, dx, dy, inv, s0, ds = rows[k]
        qx = x - ax
        qy = y - ay
        t = (qx * dx + qy * dy) * inv
        t_min, t_max = 0.0, 1.0
        if (k == lo or k == last) and ds > 0.0:
            t_min = max(0.0, (s_min - s0) / ds)
            t_max = min(1.0, (s_max - s0) / ds)
            if t_max < t_min:
                t_max = t_min
        if t < t_min:
            t = t_min
        elif t > t_max:
            t = t_max
        rx = qx - t * dx
        ry = qy - t * dy
        d2 = rx * rx + ry * ry
        if d2 < best:
            best, best_k, best_t = d2, k, t
    return best, best_k, best_t


def _range(index: CenterlineIndex, lo_s: float, hi_s: float) -> tuple[int, int]:
    """Chord index range overlapping ``[lo_s, hi_s]`` (no wrapping; at least one chord)."""
    n = len(index.s0_list)
    lo = min(bisect.bisect_left(index.s1_list, lo_s), n - 1)
    hi = min(max(bisect.bisect_right(index.s0_list, hi_s), lo + 1), n)
    return lo, hi


def project(
    world: World, x: float, y: float, s_hint: float | None = None, window: float = 0.5
) -> tuple[float, float]:
    """The nearest centre-line point to ``(x, y)``.

    Args:
        world: The compiled world.
        x: Query point, x (metres).
        y: Query point, y (metres).
        s_hint: If given, search only within ``window`` of this s (wrapping on a closed path); use the
            previous step's s, so that the answer stays on the same pass through a self-cross.
        window: Half-width of the searched s interval (metres).

    Returns:
        ``(s, distance)``: the arc length of the nearest point (in ``[0, length)`` on a closed path) and
        its distance from ``(x, y)``.
    """
    index = _index(world)
    length = index.length
    n = len(index.s0)
    if s_hint is None or 2.0 * window >= length:
        ranges = [(0.0, length)]
    else:
        s_hint = wrap_s(world, float(s_hint))
        lo_s, hi_s = s_hint - window, s_hint + window
        ranges = [(max(lo_s, 0.0), min(hi_s, length))]
        if index.closed:
            if lo_s < 0.0:
                ranges.append((lo_s + length, length))
            if hi_s > length:
                ranges.append((0.0, hi_s - length))
    best = (math.inf, 0, 0.0)
    for s_min, s_max in ranges:
        lo, hi = (0, n) if (s_min <= 0.0 and s_max >= length) else _range(index, s_min, s_max)
        found = _nearest(index, lo, hi, x, y, s_min, s_max)
        if found[0] < best[0]:
            best = found
    dist2, i, t = best
    row = index.rows[i]
    s = row[5] + t * row[6]
    if index.closed and s >= length:
        s -= length
    return s, math.sqrt(dist2)
