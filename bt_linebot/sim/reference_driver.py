"""A yardstick agent: the seed agent's follow-line rule alone, from observations only.

Proportional control on the mean weight of the line sensors that see paint (weights -3, -1, 0, 1, 3,
leftmost first; Kp 19, base speed 60; motors ``(base + Kp*e, base - Kp*e)``), holding the last
commands when no sensor sees the line. It never reads ground truth. It exists to exercise the
simulator without the behaviour-tree machinery (smoke runs, comparisons); it neither counts laps nor
avoids obstacles, so it passes no challenge on its own.
"""

from __future__ import annotations

from bt_linebot.robot.config import RobotConfig
from bt_linebot.sim.observation import Observation

WEIGHTS = (-3.0, -1.0, 0.0, 1.0, 3.0)


class ProportionalLineFollower:
    """Follows the line with P control on the five line bits.

    Args:
        kp: Proportional gain on the weighted error.
        base: Base motor command.
    """

    def __init__(self, kp: float = 19.0, base: float = 60.0) -> None:
        self.kp = kp
        self.base = base
        self._commands = (base, base)
        self._label = "follow_line"

    def reset(self, robot: RobotConfig) -> None:
        """Start a run (the robot's constants are not needed by this rule)."""
        self._commands = (self.base, self.base)
        self._label = "follow_line"

    def act(self, observation: Observation) -> tuple[float, float]:
        """Steer toward the line; keep the last commands while it is not seen."""
        seen = [w for w, bit in zip(WEIGHTS, observation.line) if bit]
        if seen:
            error = sum(seen) / len(seen)
            self._commands = (self.base + self.kp * error, self.base - self.kp * error)
            self._label = "follow_line"
        else:
            self._label = "line_lost"
        return self._commands

    @property
    def label(self) -> str:
        """``follow_line`` or ``line_lost``."""
        return self._label

    def belief(self) -> dict[str, object]:
        """This rule keeps no beliefs about its run."""
        return {}
