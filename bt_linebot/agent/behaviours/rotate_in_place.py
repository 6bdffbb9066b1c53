"""Rotate in place by a given angle, measured by odometry (e.g. the wall follow's "rotate right 90")."""

from __future__ import annotations

import math
from typing import ClassVar

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import RUNNING, SUCCESS, LinebotBehaviour, port, PortInformation, Status
from bt_linebot.agent.behaviours.rotation import RotationTracker


class RotateInPlace(LinebotBehaviour):
    """Spin on the spot by ``angle`` degrees (counter-clockwise positive), then succeed.

    RUNNING while rotating; ended early by the motor lag's coast (see
    :mod:`~bt_linebot.agent.behaviours.rotation`). Each activation measures from where it starts.
    """

    INPUT_PORTS: dict[str, PortInformation] = {
        "angle": port(
            float,
            -90.0,
            "Rotation in degrees, counter-clockwise positive (-90: right).",
            low=-720.0,
            high=720.0,
        ),
        "speed": port(float, 50.0, "Motor command magnitude while rotating.", low=0.0, high=100.0),
    }
    # Widened to any length: TurnAround extends both.
    READS: ClassVar[tuple[str, ...]] = (keys.POSE, keys.SPEED, keys.ROBOT)
    WRITES: ClassVar[tuple[str, ...]] = (keys.COMMAND,)

    def configure(self) -> None:
        """Constants of the rotation."""
        self._target = math.radians(self.p.angle)
        self._tau = self.read(keys.ROBOT).motor_time_constant

    def reset_state(self) -> None:
        """No rotation in progress."""
        self._rotation = RotationTracker()

    def initialise(self) -> None:
        """Measure from the heading of the first tick."""
        self._rotation.reset()

    def step(self) -> Status:
        """Rotate until the angle is reached."""
        heading = self.read(keys.POSE)[2]
        if not self._rotation.started:
            self._rotation.start(heading)
        else:
            self._rotation.update(heading)
        if self._rotation.reached(self._target, self.read(keys.SPEED)[1], self._tau):
            self.write(keys.COMMAND, (0.0, 0.0))
            return SUCCESS
        speed = self.p.speed if self._target >= 0 else -self.p.speed
        self.write(keys.COMMAND, (-speed, speed))
        return RUNNING
