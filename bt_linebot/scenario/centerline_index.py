"""The centre line's query arrays, and the two maps they answer: ``pose_at`` (s -> pose) and
``project`` ((x, y) -> s).

Both read only numpy arrays and plain tuples precomputed once at compile time; no shapely call
happens here, because the referee projects the robot every control step. ``project`` with an
``s_hint`` searches only the chords within ``window`` of the hint (wrapping around on a closed path),
which is both fast and right where the path crosses itself: near a figure-eight's cross the nearest
point of the *other* pass is as close as the current one, and only continuity tells them apart.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass

import numpy as np

from bt_linebot.pose import Pose


@dataclass(frozen=True, eq=False)
class CenterlineIndex:
    """Per-chord arrays of the centre line, for fast projection and interpolation.

    Attributes:
        a: ``(M, 2)`` chord start points.
        d: ``(M, 2)`` chord vectors (end - start).
        inv_len2: ``(M,)`` 1 / squared chord length.
        s0: ``(M,)`` arc length at each chord's start (sorted).
        s1: ``(M,)`` arc length at each chord's end.
        ds: ``(M,)`` arc length spanned by each chord.
        h0: ``(M,)`` heading at each chord's start (radians; true tangent on arcs).
        dh: ``(M,)`` heading change along each chord.
        length: Total path length.
        closed: Whether s wraps around at ``length``.
        rows: The same per chord as plain Python tuples ``(ax, ay, dx, dy, inv_len2, s0, ds)``: a
            windowed projection touches only a few dozen chords, and plain floats beat numpy's
            per-call overhead there by an order of magnitude.
        headings: ``(h0, dh)`` per chord as plain Python tuples (for ``pose_at``).
        s0_list: ``s0`` as a list, for :mod:`bisect`.
        s1_list: ``s1`` as a list, for :mod:`bisect`.
    """

    a: np.ndarray
    d: np.ndarray
    inv_len2: np.ndarray
    s0: np.ndarray
    s1: np.ndarray
    ds: np.ndarray
    h0: np.ndarray
    dh: np.ndarray
    length: float
    closed: bool
    rows: tuple[tuple[float, float, float, float, float, float, float], ...] = ()
    headings: tuple[tuple[float, float], ...] = ()
    s0_list: tuple[float, ...] = ()
    s1_list: tuple[float, ...] = ()

    @classmethod
    def build(
        cls,
        points: np.ndarray,
        s: np.ndarray,
        closed: bool,
        heading0: np.ndarray | None = None,
        heading1: np.ndarray | None = None,
    ) -> CenterlineIndex:
        """Build the arrays from a polyline and its vertex arc lengths.

        Headings default to each chord's direction (right for polylines made only of straights).
        """
        pts = np.asarray(points, dtype=float)
        a = pts[:-1].copy()
        d = pts[1:] - pts[:-1]
        len2 = np.einsum("ij,ij->i", d, d)
        inv = np.where(len2 > 0, 1.0 / np.where(len2 > 0, len2, 1.0), 0.0)
        direction = np.arctan2(d[:, 1], d[:, 0])
        h0 = direction if heading0 is None else np.asarray(heading0, dtype=float)
        h1 = direction if heading1 is None else np.asarray(heading1, dtype=float)
        ss = np.asarray(s, dtype=float)
        for arr in (a, d, inv, ss, h0, h1):
            arr.setflags(write=False)
        dh = h1 - h0
        dh.setflags(write=False)
        ds = ss[1:] - ss[:-1]
        ds.setflags(write=False)
        columns = np.column_stack([a, d, inv, ss[:-1], ds]).tolist()
        return cls(
            a=a,
            d=d,
            inv_len2=inv,
            s0=ss[:-1],
            s1=ss[1:],
            ds=ds,
            h0=h0,
            dh=dh,
            length=float(ss[-1]),
            closed=closed,
            rows=tuple(tuple(r) for r in columns),
            headings=tuple(tuple(r) for r in np.column_stack([h0, dh]).tolist()),
            s0_list=tuple(ss[:-1].tolist()),
            s1_list=tuple(ss[1:].tolist()),
        )

    # ------------------------------------------------------------------ queries
    def wrap_s(self, s: float) -> float:
        """Bring *s* into ``[0, length)`` on a closed path, or clamp it to ``[0, length]`` on an open one."""
        length = self.length
        if self.closed:
            s = math.fmod(s, length)
            return s + length if s < 0 else s
        return min(max(s, 0.0), length)

    def pose_at(self, s: float) -> Pose:
        """The centre-line pose at arc length *s* (wrapped on a closed path, clamped on an open one).

        Positions lie on the discretised centre line (within 1 mm of the true arc); headings are the
        true tangent, interpolated along each chord. At a sharp ``turn`` the pose takes the heading
        after it.
        """
        s = self.wrap_s(float(s))
        i = bisect.bisect_right(self.s0_list, s) - 1
        i = min(max(i, 0), len(self.s0_list) - 1)
        ax, ay, dx, dy, _, s0, ds = self.rows[i]
        h0, dh = self.headings[i]
        t = (s - s0) / ds if ds > 0 else 0.0
        t = min(max(t, 0.0), 1.0)
        return Pose(ax + t * dx, ay + t * dy, h0 + t * dh)

    def poses_at(self, s: np.ndarray) -> np.ndarray:
        """Vectorised :meth:`pose_at`: an ``(N, 3)`` array of ``x, y, heading`` for an array of s."""
        s = np.asarray(s, dtype=float)
        s = np.mod(s, self.length) if self.closed else np.clip(s, 0.0, self.length)
        i = np.clip(np.searchsorted(self.s0, s, side="right") - 1, 0, len(self.s0) - 1)
        ds = self.ds[i]
        t = np.clip(np.divide(s - self.s0[i], ds, out=np.zeros_like(s), where=ds > 0), 0.0, 1.0)
        xy = self.a[i] + t[:, None] * self.d[i]
        return np.column_stack([xy, self.h0[i] + t * self.dh[i]])

    def project(
        self, x: float, y: float, s_hint: float | None = None, window: float = 0.5
    ) -> tuple[float, float]:
        """The nearest centre-line point to ``(x, y)``.

        Args:
            x: Query point, x (metres).
            y: Query point, y (metres).
            s_hint: If given, search only within ``window`` of this s (wrapping on a closed path); use
                the previous step's s, so that the answer stays on the same pass through a self-cross.
            window: Half-width of the searched s interval (metres).

        Returns:
            ``(s, distance)``: the arc length of the nearest point (in ``[0, length)`` on a closed path)
            and its distance from ``(x, y)``.
        """
        length = self.length
        n = len(self.s0)
        if s_hint is None or 2.0 * window >= length:
            ranges = [(0.0, length)]
        else:
            s_hint = self.wrap_s(float(s_hint))
            lo_s, hi_s = s_hint - window, s_hint + window
            ranges = [(max(lo_s, 0.0), min(hi_s, length))]
            if self.closed:
                if lo_s < 0.0:
                    ranges.append((lo_s + length, length))
                if hi_s > length:
                    ranges.append((0.0, hi_s - length))
        best = (math.inf, 0, 0.0)
        for s_min, s_max in ranges:
            lo, hi = (0, n) if (s_min <= 0.0 and s_max >= length) else _range(self, s_min, s_max)
            found = _nearest(self, lo, hi, x, y, s_min, s_max)
            if found[0] < best[0]:
                best = found
        dist2, i, t = best
        row = self.rows[i]
        s = row[5] + t * row[6]
        if self.closed and s >= length:
            s -= length
        return s, math.sqrt(dist2)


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
