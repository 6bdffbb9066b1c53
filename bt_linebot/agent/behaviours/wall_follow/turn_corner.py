"""Corner: the wall on the left ended, so go forward a bit and turn left until the wall is seen again."""

from __future__ import annotations

import math

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import RUNNING, LinebotBehaviour, port, PortInformation, Status
from bt_linebot.agent.behaviours.rotation import RotationTracker


class TurnCorner(LinebotBehaviour):
    """The paper's CORNER state.

    Forward ``forward`` metres (``blind_forward`` when no wall was seen since the last corner: the
    paper's blind corner, met right after rotating away from the line, where the robot is already
    part-way round), then rotate left on the spot. The wall follower, placed before this node in a
    reactive fallback, takes over as soon as the left ranger sees the wall again. If ``max_turn``
    degrees pass without a wall, go forward again and turn again. Each forward-then-turn counts a
    corner in ``/obstacle/corners``. Always RUNNING (it ends by being pre-empted).
    """

    INPUT_PORTS: dict[str, PortInformation] = {
        "forward": port(float, 0.20, "Travel (m) past a wall's end before turning.", low=0.0, high=2.0),
        "blind_forward": port(float, 0.10, "Travel (m) before turning at a blind corner.", low=0.0, high=2.0),
        "speed": port(float, 40.0, "Motor command, forward and while rotating.", low=0.0, high=100.0),
        "max_turn": port(
            float, 90.0, "Degrees to turn left before going forward again.", low=0.0, high=360.0
        ),
    }
    READS = (keys.DISTANCE, keys.POSE, keys.SPEED, keys.ROBOT, keys.HEALTH, keys.OBSTACLE_CORNERS)
    WRITES = (keys.COMMAND, keys.OBSTACLE_CORNERS, keys.OBSTACLE_WALL_SEEN)

    def configure(self) -> None:
        """Constants of the turn."""
        self._max_turn = math.radians(self.p.max_turn)
        self._tau = self.read(keys.ROBOT).motor_time_constant

    def reset_state(self) -> None:
        """No corner in progress."""
        self._rotation = RotationTracker()
        self._turning = False
        self._goal: float | None = None

    def initialise(self) -> None:
        """A corner starts with its forward stretch."""
        self._turning = False
        self._goal = None

    def _start_forward(self, distance: float, blind: bool) -> None:
        self._turning = False
        stretch = self.p.blind_forward if blind else self.p.forward
        if self.read(keys.HEALTH).broken("ranger[0]"):
            # No wall can be seen to tell when the obstacle is passed: each stretch one ``forward``
            # longer than the last, a spiral out round it instead of a square that never passes it.
            stretch = self.p.forward * (self.read(keys.OBSTACLE_CORNERS) + 1)
        self._goal = distance + stretch

    def step(self) -> Status:
        """Go forward, then turn left."""
        distance = self.read(keys.DISTANCE)
        speed = self.p.speed
        if self._goal is None:
            self._start_forward(distance, blind=not self.read(keys.OBSTACLE_WALL_SEEN))
        if not self._turning:
            v = self.read(keys.SPEED)[0]
            if distance + max(v, 0.0) * self._tau < self._goal:
                self.write(keys.COMMAND, (speed, speed))
                return RUNNING
            self._turning = True
            self._rotation.start(self.read(keys.POSE)[2])
            self.write(keys.OBSTACLE_CORNERS, self.read(keys.OBSTACLE_CORNERS) + 1)
            self.write(keys.OBSTACLE_WALL_SEEN, False)
        else:
            self._rotation.update(self.read(keys.POSE)[2])
        if self._rotation.reached(self._max_turn, self.read(keys.SPEED)[1], self._tau):
            # A whole turn and still no wall: the corner was blind, go on a little and turn again.
            self._start_forward(distance, blind=True)
            self.write(keys.COMMAND, (speed, speed))
            return RUNNING
        self.write(keys.COMMAND, (-speed, speed))
        return RUNNING
