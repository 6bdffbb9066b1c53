"""Follow the wall on the left at a distance band, with P control on the left ranger."""

from __future__ import annotations

import math

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import FAILURE, RUNNING, LinebotBehaviour, port, PortInformation, Status
from bt_linebot.agent.behaviours.rotation import RotationTracker


class FollowWall(LinebotBehaviour):
    """Keep the left ranger's reading between ``min_distance`` and ``max_distance`` (the paper: 20-22 cm).

    Inside the band there is no correction; outside it the error is the distance to the band's
    nearer edge, times ``kp`` (too far: turn left toward the wall; too near: turn right). A wall
    straight ahead (front under ``front_min``) turns the robot right on the spot. Fails when the
    left ranger sees nothing nearer than ``lost_range`` — the wall ended, a corner — so the corner
    step takes over; RUNNING otherwise. Marks ``/obstacle/wall_seen``.

    A wall nearer than ``back_off`` (the left ranger points 45 degrees left of ahead, so this may
    be a box's corner at the body's left front, as after rotating off the line on a tight curve
    with the box on its inside) also turns the robot right on the spot: steering right while going
    forward would sweep the body into that corner. When such a wall is lost, it has not ended: the
    beam swung off it while the corner is still at the left front. The robot turns right on the
    spot ``clear_turn`` degrees more (odometry), so that the corner is beside it, and only then
    fails for the corner step's forward stretch.
    """

    INPUT_PORTS: dict[str, PortInformation] = {
        "min_distance": port(int, 17, "Near edge of the band (cm, left ranger).", low=0, high=500),
        "max_distance": port(int, 25, "Far edge of the band (cm, left ranger).", low=0, high=500),
        "kp": port(float, 3.0, "Motor command difference per cm outside the band.", low=0.0, high=100.0),
        "speed": port(float, 40.0, "Forward motor command.", low=-100.0, high=100.0),
        "lost_range": port(int, 40, "Left range (cm) from which the wall counts as ended.", low=0, high=500),
        "front_min": port(
            int, 12, "Front range (cm) under which to turn right on the spot.", low=0, high=500
        ),
        "back_off": port(int, 10, "Left range (cm) under which to turn right on the spot.", low=0, high=500),
        "clear_turn": port(
            float,
            18.0,
            "Degrees to turn right on the spot after losing a wall nearer than back_off.",
            low=0.0,
            high=180.0,
        ),
    }
    READS = (keys.RANGES, keys.POSE, keys.SPEED, keys.ROBOT)
    WRITES = (keys.COMMAND, keys.OBSTACLE_WALL_SEEN)

    def configure(self) -> None:
        """Constants of the clearing turn."""
        self._clear_turn = -math.radians(self.p.clear_turn)
        self._tau = self.read(keys.ROBOT).motor_time_constant

    def reset_state(self) -> None:
        """No wall seen yet."""
        self._too_close = False
        self._clearing = RotationTracker()

    def initialise(self) -> None:
        """A fresh activation remembers no too-near wall.

        The wall lost right after a too-near reading is seen while this node is still RUNNING (it
        ran on the previous tick), so nothing it needs is forgotten here; what is forgotten is a
        too-near reading from before a pre-emption (the line found again), which must not turn
        the robot at the next obstacle.
        """
        self._too_close = False
        self._clearing.reset()

    def step(self) -> Status:
        """Steer along the wall, or fail when it ended."""
        left, front, _ = self.read(keys.RANGES)
        speed = self.p.speed
        if left >= self.p.lost_range:
            if not self._too_close:
                return FAILURE
            return self._clear(speed)
        self._too_close = left < self.p.back_off
        self._clearing.reset()
        self.write(keys.OBSTACLE_WALL_SEEN, True)
        if front < self.p.front_min or self._too_close:
            self.write(keys.COMMAND, (speed, -speed))
            return RUNNING
        if left > self.p.max_distance:
            error = left - self.p.max_distance
        elif left < self.p.min_distance:
            error = left - self.p.min_distance
        else:
            error = 0
        turn = self.p.kp * error
        self.write(keys.COMMAND, (speed - turn, speed + turn))
        return RUNNING

    def _clear(self, speed: float) -> Status:
        """A too-near wall was lost: turn right on the spot until its corner is beside the robot."""
        heading = self.read(keys.POSE)[2]
        if not self._clearing.started:
            self._clearing.start(heading)
        else:
            self._clearing.update(heading)
        if self._clearing.reached(self._clear_turn, self.read(keys.SPEED)[1], self._tau):
            self._too_close = False
            self._clearing.reset()
            return FAILURE
        self.write(keys.COMMAND, (speed, -speed))
        return RUNNING
