"""Gap crossing: the line stopped with no sign of a curve, so hold the heading until it resumes."""

from __future__ import annotations

import math

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import (
    FAILURE,
    RUNNING,
    LinebotBehaviour,
    port,
    PortInformation,
    Status,
    wrap_angle,
)


class GapCrossing(LinebotBehaviour):
    """Cross a track interruption holding the heading the line had.

    The paper: no line and no recent outer detections means an interruption (they are on
    straights), so keep the direction. Rather than drive blind, the direction is taken from the
    odometry: the direction of travel over the last ``lookback`` metres (recorded in the ground
    history), which averages out the controller's wobble better than the heading of one instant.
    A P controller on the odometry heading then holds it.

    Place it after tight-curve recovery, which claims the case with recent outer detections.
    Returns FAILURE when the line is seen, RUNNING while crossing.
    """

    INPUT_PORTS: dict[str, PortInformation] = {
        "base_speed": port(float, 60.0, "Motor command while crossing.", low=-100.0, high=100.0),
        "kp_heading": port(
            float, 60.0, "Motor command difference per radian of heading error.", low=0.0, high=1000.0
        ),
        "lookback": port(
            float, 0.10, "Travel (m) over which the line's direction is measured.", low=0.0, high=2.0
        ),
    }
    READS = (keys.LINE, keys.POSE, keys.GROUND_HISTORY, keys.SPEED_SCALE)
    WRITES = (keys.COMMAND,)

    def initialise(self) -> None:
        """The heading to hold is chosen on the first tick of an activation."""
        self._target: float | None = None

    def reset_state(self) -> None:
        """No heading held."""
        self._target = None

    def _line_direction(self, x: float, y: float, heading: float) -> float:
        """Direction of travel over the last ``lookback`` metres, or the heading if unknown."""
        back = self.read(keys.GROUND_HISTORY).position_back(self.p.lookback)
        if back is None:
            return heading
        dx = x - back[0]
        dy = y - back[1]
        if dx * dx + dy * dy < 0.25 * self.p.lookback * self.p.lookback:
            return heading  # mostly turning on the spot lately: the displacement means nothing
        return math.atan2(dy, dx)

    def step(self) -> Status:
        """Hold the remembered heading, or fail when the line is back."""
        if True in self.read(keys.LINE):
            return FAILURE
        x, y, heading = self.read(keys.POSE)
        if self._target is None:
            self._target = self._line_direction(x, y, heading)
        error = wrap_angle(self._target - heading)
        turn = self.p.kp_heading * error
        base = self.p.base_speed * self.read(keys.SPEED_SCALE)
        # error > 0: the target is counter-clockwise, so the right wheel speeds up.
        self.write(keys.COMMAND, (base - turn, base + turn))
        return RUNNING
