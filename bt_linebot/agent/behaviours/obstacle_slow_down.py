"""Obstacle slow-down: something is seen ahead but is not yet close, so halve the speed."""

from __future__ import annotations

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import LinebotBehaviour, PortInformation, Status, port


class ObstacleSlowDown(LinebotBehaviour):
    """Set ``/motors/speed_scale`` to ``factor`` while the front ranger sees something within ``slow_range``.

    The paper: an obstacle seen from afar may stand beside another part of the track, so the robot
    does not leave the line for it; it halves its speed and keeps following until the obstacle is
    close (the wall-follow subtree's approach) or turns out to be elsewhere. Writes 1.0 otherwise.
    Always succeeds.
    """

    INPUT_PORTS: dict[str, PortInformation] = {
        "slow_range": port(int, 40, "Front range (cm) under which to slow down.", low=0, high=500),
        "factor": port(float, 0.5, "Speed multiplier while slowed (the paper: half).", low=0.0, high=2.0),
    }
    READS = (keys.RANGES,)
    WRITES = (keys.SPEED_SCALE,)
    SERVICE = True

    def step(self) -> Status:
        """Write the speed scale for this period."""
        front = self.read(keys.RANGES)[1]
        self.write(keys.SPEED_SCALE, self.p.factor if front < self.p.slow_range else 1.0)
        return Status.SUCCESS
