"""How sharply the path turned over its last metres of travel, from odometry, shared by the behaviours
that measure the line's curvature (the speed profile, the approach to an obstacle).

The odometry heading is kept in (-pi, pi], so each sample stores it unwrapped (the last one plus the
wrapped change): the heading change over a stretch is then one subtraction, whichever way the robot
faced. A stretch's curvature is that change over the travel it took.
"""

from __future__ import annotations

import math
from collections import deque


def wrap(angle: float) -> float:
    """The angle in [-pi, pi)."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


class HeadingHistory:
    """``(travel, unwrapped heading)`` samples, oldest first, with the turn over the last ``window`` metres.

    Args:
        maxlen: Samples kept at most (the oldest go first); None: all until trimmed.
    """

    __slots__ = ("_samples",)

    def __init__(self, maxlen: int | None = None) -> None:
        self._samples: deque[tuple[float, float]] = deque(maxlen=maxlen)

    def __len__(self) -> int:
        return len(self._samples)

    @property
    def last(self) -> tuple[float, float] | None:
        """The newest sample, None when there is none."""
        return self._samples[-1] if self._samples else None

    def clear(self) -> None:
        """Forget every sample."""
        self._samples.clear()

    def restart(self) -> None:
        """Forget the path before the newest sample: turns are measured from it."""
        samples = self._samples
        if len(samples) > 1:
            last = samples[-1]
            samples.clear()
            samples.append(last)

    def turn_to(self, heading: float) -> float:
        """The wrapped change from the newest sample's heading to ``heading`` (0 with no sample)."""
        return wrap(heading - self._samples[-1][1]) if self._samples else 0.0

    def add(self, distance: float, heading: float) -> None:
        """Record the odometry ``heading`` (radians, any range) at ``distance`` travelled."""
        samples = self._samples
        if samples:
            last = samples[-1][1]
            samples.append((distance, last + wrap(heading - last)))
        else:
            samples.append((distance, heading))

    def rebase(self, distance: float, heading: float) -> None:
        """The odometry was re-anchored: record ``heading`` as the same direction as the newest sample.

        The turns already recorded are kept (every sample moves with the frame), the jump is no turn.
        """
        samples = self._samples
        if samples:
            shift = heading - samples[-1][1]
            moved = [(d, h + shift) for d, h in samples]
            samples.clear()
            samples.extend(moved)
        samples.append((distance, heading))

    def turn_over(self, window: float) -> tuple[float, float]:
        """``(turn, travel)`` from the newest sample ``window`` metres or more before the newest one (the
        oldest sample when none is that far back) to the newest: ``(0, 0)`` with fewer than two."""
        samples = self._samples
        if len(samples) < 2:
            return 0.0, 0.0
        end_distance, end_heading = samples[-1]
        start_distance, start_heading = end_distance, end_heading
        for start_distance, start_heading in reversed(samples):
            if end_distance - start_distance >= window:
                break
        return end_heading - start_heading, end_distance - start_distance

    def turn(self) -> tuple[float, float]:
        """``(turn, travel)`` from the oldest sample to the newest (``(0, 0)`` with fewer than two)."""
        samples = self._samples
        if len(samples) < 2:
            return 0.0, 0.0
        (start_distance, start_heading), (end_distance, end_heading) = samples[0], samples[-1]
        return end_heading - start_heading, end_distance - start_distance

    def trim(self, window: float) -> None:
        """Drop the samples older than the one :meth:`turn_over` measures ``window`` from (after it,
        :meth:`turn` is the turn over ``window``, in constant time)."""
        samples = self._samples
        end = samples[-1][0] if samples else 0.0
        while len(samples) > 1 and end - samples[1][0] >= window:
            samples.popleft()
