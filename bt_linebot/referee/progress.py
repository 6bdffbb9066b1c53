"""Where along the path the robot is, every control step, cheaply.

The referee needs the robot's arc length s and its distance from the centre line at every step.
:func:`bt_linebot.scenario.geometry.project` answers that with a numpy search over the chords within
half a metre of a hint, about ten microseconds a call. While the robot is on the line, the nearest
chord is the previous step's or one of its neighbours (the robot moves a few millimetres a step), so
this tracker walks from the previous chord to a local minimum in plain Python, about a microsecond.
That walk never jumps to the other pass of a self-cross, because it only moves to adjacent chords.
Away from the line, where the nearest chord is less obvious (going around an obstacle, a hairpin),
the tracker defers to ``project`` with the previous s as its hint, which is the contract's answer.
"""

from __future__ import annotations

import bisect
import math

from bt_linebot.scenario.geometry import project
from bt_linebot.scenario.world import World

WALK_DISTANCE = 0.05
"""Within this distance of the line the local walk is used; farther away, ``project``."""
_NEIGHBOURS = (-2, -1, 1, 2)
"""Chords looked at around the current one per walk move (two, to step over a vertex tie)."""


class ProgressTracker:
    """Follows the robot's projection onto the centre line from step to step.

    Args:
        world: The compiled world.
        x: Robot start position, x.
        y: Robot start position, y.
    """

    def __init__(self, world: World, x: float, y: float) -> None:
        index = world.index
        assert index is not None
        self.world = world
        self.length = float(index.length)
        self.closed = bool(index.closed)
        # Chords with no length (a sharp turn repeats a vertex) are dropped: they would tie with
        # their neighbours and stall the walk.
        keep = [i for i in range(len(index.s0)) if index.inv_len2[i] > 0 and index.ds[i] > 0]
        self._ax = [float(index.a[i, 0]) for i in keep]
        self._ay = [float(index.a[i, 1]) for i in keep]
        self._dx = [float(index.d[i, 0]) for i in keep]
        self._dy = [float(index.d[i, 1]) for i in keep]
        self._inv = [float(index.inv_len2[i]) for i in keep]
        self._s0 = [float(index.s0[i]) for i in keep]
        self._ds = [float(index.ds[i]) for i in keep]
        self._n = len(keep)
        if self._n == 0:
            raise ValueError("the centre line has no chord of positive length")
        s, distance = project(world, x, y)
        self.s = s
        self.distance = distance
        self._chord = self._chord_at(s)

    def _chord_at(self, s: float) -> int:
        """Index of the chord containing arc length *s*."""
        return min(max(bisect.bisect_right(self._s0, s) - 1, 0), self._n - 1)

    def _dist2(self, i: int, x: float, y: float) -> tuple[float, float]:
        """Squared distance from (x, y) to chord *i*, and the position t (0..1) along it."""
        px = x - self._ax[i]
        py = y - self._ay[i]
        dx = self._dx[i]
        dy = self._dy[i]
        t = (px * dx + py * dy) * self._inv[i]
        t = 0.0 if t < 0.0 else (1.0 if t > 1.0 else t)
        ex = px - t * dx
        ey = py - t * dy
        return ex * ex + ey * ey, t

    def update(self, x: float, y: float) -> tuple[float, float]:
        """Project the robot's new position; returns ``(s, distance)`` and remembers them."""
        n = self._n
        closed = self.closed
        ax, ay, dxs, dys, inv = self._ax, self._ay, self._dx, self._dy, self._inv
        i = self._chord
        best, t = self._dist2(i, x, y)
        # Walk to the local minimum among adjacent chords (bounded: it cannot cycle, each move is
        # a strict improvement). _dist2 is written out in the loop (the same arithmetic): a call
        # per neighbour cost more than the sums, some five times a step.
        while True:
            move = -1
            for k in _NEIGHBOURS:
                j = i + k
                if closed:
                    j %= n
                elif j < 0 or j >= n:
                    continue
                px = x - ax[j]
                py = y - ay[j]
                dx = dxs[j]
                dy = dys[j]
                tj = (px * dx + py * dy) * inv[j]
                tj = 0.0 if tj < 0.0 else (1.0 if tj > 1.0 else tj)
                ex = px - tj * dx
                ey = py - tj * dy
                d2 = ex * ex + ey * ey
                if d2 < best:
                    best, t, move = d2, tj, j
            if move < 0:
                break
            i = move
        distance = math.sqrt(best)
        if distance <= WALK_DISTANCE:
            s = self._s0[i] + t * self._ds[i]
            if closed and s >= self.length:
                s -= self.length
        else:
            s, distance = project(self.world, x, y, s_hint=self.s)
            i = self._chord_at(s)
        self._chord = i
        self.s = s
        self.distance = distance
        return s, distance
