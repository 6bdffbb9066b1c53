"""Follow the wall on the left at a distance band, with P control on the left ranger."""

from __future__ import annotations

from typing import ClassVar

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import LinebotBehaviour, PortInformation, Status, port


class FollowWall(LinebotBehaviour):
    """Keep the left ranger's reading between ``min_distance`` and ``max_distance`` (the paper: 20-22 cm).

    Inside the band there is no correction; outside it the error is the distance to the band's
    nearer edge, times ``kp`` (too far: turn left toward the wall; too near: turn right). A wall
    straight ahead (front under ``front_min``) turns the robot right on the spot. Fails when the
    left ranger sees nothing nearer than ``lost_range`` — the wall ended, a corner — so the corner
    step takes over; RUNNING otherwise. Marks ``/obstacle/wall_seen``.
    """

    INPUT_PORTS: ClassVar[dict[str, PortInformation]] = {
        "min_distance": port(int, 17, "Near edge of the band (cm, left ranger)."),
        "max_distance": port(int, 25, "Far edge of the band (cm, left ranger)."),
        "kp": port(float, 3.0, "Motor command difference per cm outside the band."),
        "speed": port(float, 40.0, "Forward motor command."),
        "lost_range": port(int, 40, "Left range (cm) from which the wall counts as ended."),
        "front_min": port(int, 12, "Front range (cm) under which to turn right on the spot."),
    }
    OUTPUT_PORTS: ClassVar[dict[str, PortInformation]] = {}
    PORT_RANGES = {"min_distance": (0, None), "max_distance": (0, None), "kp": (0.0, None), "speed": (-100.0, 100.0), "lost_range": (0, None), "front_min": (0, None)}
    READS = (keys.RANGES,)
    WRITES = (keys.COMMAND, keys.OBSTACLE_WALL_SEEN)

    def step(self) -> Status:
        """Steer along the wall, or fail when it ended."""
        bb = self.bb
        left, front, _ = getattr(bb, keys.RANGES)
        if left >= self.p.lost_range:
            return Status.FAILURE
        setattr(bb, keys.OBSTACLE_WALL_SEEN, True)
        speed = self.p.speed
        if front < self.p.front_min:
            setattr(bb, keys.COMMAND, (speed, -speed))
            return Status.RUNNING
        if left > self.p.max_distance:
            error = left - self.p.max_distance
        elif left < self.p.min_distance:
            error = left - self.p.min_distance
        else:
            error = 0
        turn = self.p.kp * error
        setattr(bb, keys.COMMAND, (speed - turn, speed + turn))
        return Status.RUNNING
