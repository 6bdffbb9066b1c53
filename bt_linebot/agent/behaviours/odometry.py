"""Odometry: dead reckoning of (x, y, heading) from the wheel encoders and the nominal constants."""

from __future__ import annotations

import math

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import SUCCESS, LinebotBehaviour, PortInformation, Status


class UpdateOdometry(LinebotBehaviour):
    """Integrate the encoder counts into the pose, the distance travelled and the speeds.

    Uses the robot's nominal constants (wheel size, encoder resolution, wheel base) from its spec
    sheet, so wheel slip makes the estimate drift just as it does on the real robot; the lap check
    re-anchors it on the start line. Midpoint integration per period (the paper's "small movements").
    Always succeeds.
    """

    INPUT_PORTS: dict[str, PortInformation] = {}
    READS = (keys.OBSERVATION, keys.ROBOT)
    WRITES = (keys.POSE, keys.DISTANCE, keys.SPEED)
    SERVICE = True

    def configure(self) -> None:
        """Take the constants from the robot's spec sheet."""
        robot = self.read(keys.ROBOT)
        self._per_count = robot.metres_per_count
        self._wheel_base = robot.wheel_base
        self.reset_state()

    def reset_state(self) -> None:
        """Forget the previous encoder counts (the next reading becomes the reference)."""
        self._last: tuple[int, int] | None = None
        self._last_time = 0.0

    def step(self) -> Status:
        """Advance the pose by this period's wheel travel."""
        observation = self.read(keys.OBSERVATION)
        left, right = observation.encoders
        last = self._last
        self._last = (left, right)
        now = observation.time
        if last is None:
            self._last_time = now
            return SUCCESS
        dl = (left - last[0]) * self._per_count
        dr = (right - last[1]) * self._per_count
        ds = 0.5 * (dl + dr)
        dtheta = (dr - dl) / self._wheel_base
        x, y, heading = self.read(keys.POSE)
        mid = heading + 0.5 * dtheta
        heading += dtheta
        # Keep the heading in (-pi, pi] without a trig call on every period.
        if heading > math.pi:
            heading -= 2.0 * math.pi
        elif heading <= -math.pi:
            heading += 2.0 * math.pi
        self.write(keys.POSE, (x + ds * math.cos(mid), y + ds * math.sin(mid), heading))
        self.write(keys.DISTANCE, self.read(keys.DISTANCE) + abs(ds))
        dt = now - self._last_time
        self._last_time = now
        if dt > 0:
            self.write(keys.SPEED, (ds / dt, dtheta / dt))
        return SUCCESS
