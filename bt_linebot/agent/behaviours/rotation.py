"""Measuring a rotation in place by odometry, shared by every behaviour that turns on the spot.

The motors answer a command with a first-order lag (time constant ``tau`` on the robot's spec
sheet), so a wheel commanded to stop keeps turning for about ``omega * tau`` more radians. A
rotation is therefore ended that much early; otherwise every 90 degree turn would overshoot by
10 to 20 degrees at the speeds used here.
"""

from __future__ import annotations


from bt_linebot.agent.behaviours.base import wrap_angle


class RotationTracker:
    """Accumulates the heading change since :meth:`start`, unwrapped, from successive odometry headings."""

    __slots__ = ("turned", "_last")

    def __init__(self) -> None:
        self.turned = 0.0
        self._last: float | None = None

    def start(self, heading: float) -> None:
        """Begin measuring from ``heading`` (radians)."""
        self.turned = 0.0
        self._last = heading

    @property
    def started(self) -> bool:
        """Whether :meth:`start` has been called since the last :meth:`reset`."""
        return self._last is not None

    def reset(self) -> None:
        """Forget the rotation in progress."""
        self.turned = 0.0
        self._last = None

    def update(self, heading: float) -> float:
        """Add the change to ``heading`` and return the signed total turned (radians, CCW positive)."""
        if self._last is None:
            self._last = heading
        self.turned += wrap_angle(heading - self._last)
        self._last = heading
        return self.turned

    def reached(self, target: float, omega: float, tau: float) -> bool:
        """Whether the rotation, with what the motor lag will still add, has reached ``target``.

        Args:
            target: Signed target rotation (radians, CCW positive).
            omega: Current turn rate (rad/s) from odometry.
            tau: The motors' time constant (seconds).
        """
        coast = omega * tau
        if target >= 0:
            return self.turned + max(coast, 0.0) >= target
        return self.turned + min(coast, 0.0) <= target
