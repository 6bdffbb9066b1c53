"""Obstacle slow-down: something is seen ahead but is not yet close, so halve the speed."""

from __future__ import annotations

import math

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import SUCCESS, LinebotBehaviour, port, PortInformation, Status


class ObstacleSlowDown(LinebotBehaviour):
    """Set ``/motors/speed_scale`` to ``factor`` while the front ranger sees something within ``slow_range``.

    The paper: an obstacle seen from afar may stand beside another part of the track, so the robot
    does not leave the line for it; it halves its speed and keeps following until the obstacle is
    close (the wall-follow subtree's approach) or turns out to be elsewhere. Writes 1.0 otherwise.
    Always succeeds.

    The front ranger is one ray from the middle of a body 20 cm wide. On a curve, a small obstacle
    on the line ahead stays beside that ray until it is a few centimetres from the body (a circle of
    radius 6 cm on an arc of radius 0.3 m is first seen by it at its minimum reading, 8 cm), and one
    met coming out of a curve or an S-bend slips off it again as the heading swings: the robot sped
    up and touched it while stopping. The 45-degree side rangers see such an obstacle from 20-30 cm
    off, so ``side_range`` (0: the front ranger alone, as in the paper) slows the robot for them
    too, and ``hold_distance`` keeps it slowed for that much travel after the last reading under
    either range, so a ray sliding off the obstacle does not speed the robot into it.
    """

    INPUT_PORTS: dict[str, PortInformation] = {
        "slow_range": port(int, 40, "Front range (cm) under which to slow down.", low=0, high=500),
        "factor": port(float, 0.5, "Speed multiplier while slowed (the paper: half).", low=0.0, high=2.0),
        "side_range": port(
            int,
            0,
            "Side range (cm) under which to slow down too (0: the front ranger alone).",
            low=0,
            high=500,
        ),
        "hold_distance": port(
            float,
            0.0,
            "Travel (m) after the last reading under a range during which the robot stays slowed.",
            low=0.0,
            high=5.0,
        ),
    }
    READS = (keys.RANGES, keys.DISTANCE)
    WRITES = (keys.SPEED_SCALE,)
    SERVICE = True

    def reset_state(self) -> None:
        """Nothing seen yet."""
        self._seen_at = -math.inf

    def step(self) -> Status:
        """Write the speed scale for this period."""
        left, front, right = self.read(keys.RANGES)
        side = self.p.side_range
        distance = self.read(keys.DISTANCE)
        seen = front < self.p.slow_range or left < side or right < side
        if seen:
            self._seen_at = distance
        slowed = seen or distance - self._seen_at < self.p.hold_distance
        self.write(keys.SPEED_SCALE, self.p.factor if slowed else 1.0)
        return SUCCESS
