"""Turn around: after the goal's laps in one direction, rotate 180 degrees on the start line."""

from __future__ import annotations

import math
from typing import ClassVar

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import LinebotBehaviour, PortInformation, Status, port
from bt_linebot.agent.behaviours.rotation import RotationTracker


class TurnAround(LinebotBehaviour):
    """Rotate in place by ``angle`` degrees (odometry) once ``laps_before_turn`` laps are counted.

    ``laps_before_turn`` comes from the challenge's goal (the tree's input mapping); 0 means never
    turn. The rotation is ended early by what the motor lag will still add (see
    :mod:`~bt_linebot.agent.behaviours.rotation`). When done it counts the turn in
    ``/mission/turned`` and succeeds; it fails whenever no turn is due.
    """

    INPUT_PORTS: ClassVar[dict[str, PortInformation]] = {
        "laps_before_turn": port(int, 0, "Laps after which to turn around (0: never)."),
        "angle": port(float, 180.0, "Rotation in degrees, counter-clockwise positive."),
        "speed": port(float, 60.0, "Motor command magnitude while rotating."),
    }
    OUTPUT_PORTS: ClassVar[dict[str, PortInformation]] = {}
    PORT_RANGES = {"laps_before_turn": (0, None), "speed": (0.0, 100.0)}
    READS = (keys.LAPS, keys.POSE, keys.SPEED, keys.ROBOT)
    WRITES = (keys.COMMAND, keys.TURNED)

    def configure(self) -> None:
        """Constants of the rotation."""
        self._target = math.radians(self.p.angle)
        self._tau = self.read(keys.ROBOT).motor_time_constant

    def reset_state(self) -> None:
        """No rotation in progress."""
        self._rotation = RotationTracker()

    def initialise(self) -> None:
        """A new activation starts measuring afresh."""
        self._rotation.reset()

    def step(self) -> Status:
        """Rotate while a turn is due."""
        bb = self.bb
        due = self.p.laps_before_turn
        if due <= 0 or getattr(bb, keys.TURNED) > 0 or getattr(bb, keys.LAPS) < due:
            return Status.FAILURE
        heading = getattr(bb, keys.POSE)[2]
        if not self._rotation.started:
            self._rotation.start(heading)
        else:
            self._rotation.update(heading)
        if self._rotation.reached(self._target, getattr(bb, keys.SPEED)[1], self._tau):
            setattr(bb, keys.COMMAND, (0.0, 0.0))
            setattr(bb, keys.TURNED, getattr(bb, keys.TURNED) + 1)
            return Status.SUCCESS
        speed = self.p.speed if self._target >= 0 else -self.p.speed
        setattr(bb, keys.COMMAND, (-speed, speed))
        return Status.RUNNING
