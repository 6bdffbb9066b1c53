"""Rejoin the line: put the axle over the line found, then turn right until the centre sensor sees it."""

from __future__ import annotations

import math
from typing import ClassVar

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import LinebotBehaviour, PortInformation, Status, port
from bt_linebot.agent.behaviours.rotation import RotationTracker


class RejoinLine(LinebotBehaviour):
    """The paper's finishing zone.

    The robot went round with the wall on its left, so it meets the line heading across it and must
    turn right to follow it on. First it drives ``forward`` metres (the sensor bar's distance ahead
    of the axle, so the axle is over the line and turning on the spot sweeps the bar back onto it),
    then rotates right until the centre sensor sees the line — steadily, over ``confirm_turn``
    degrees of rotation, so one flipped bit does not stop it off the line — at most ``max_turn``
    degrees. It then clears ``/obstacle/active`` and succeeds, handing back to line following.
    """

    INPUT_PORTS: ClassVar[dict[str, PortInformation]] = {
        "forward": port(float, 0.08, "Travel (m) before turning: the sensor bar's distance ahead of the axle."),
        "speed": port(float, 40.0, "Motor command, forward and while rotating."),
        "min_turn": port(float, 20.0, "Degrees to turn before the centre sensor counts."),
        "max_turn": port(float, 200.0, "Degrees to turn at most."),
        "confirm_turn": port(float, 2.0, "Degrees over which the centre sensor must keep seeing the line."),
    }
    OUTPUT_PORTS: ClassVar[dict[str, PortInformation]] = {}
    PORT_RANGES = {"forward": (0.0, None), "speed": (0.0, 100.0), "min_turn": (0.0, 360.0), "max_turn": (0.0, 720.0), "confirm_turn": (0.0, 90.0)}
    READS = (keys.LINE, keys.DISTANCE, keys.POSE, keys.SPEED, keys.ROBOT)
    WRITES = (keys.COMMAND, keys.OBSTACLE_ACTIVE)

    def configure(self) -> None:
        """Constants of the manoeuvre."""
        self._tau = self.read(keys.ROBOT).motor_time_constant
        self._min_turn = math.radians(self.p.min_turn)
        self._max_turn = math.radians(self.p.max_turn)
        self._confirm = math.radians(self.p.confirm_turn)

    def reset_state(self) -> None:
        """No manoeuvre in progress."""
        self._rotation = RotationTracker()
        self._goal: float | None = None
        self._turning = False
        self._seen_at: float | None = None

    def initialise(self) -> None:
        """Start with the forward stretch."""
        self._goal = None
        self._turning = False
        self._seen_at = None

    def step(self) -> Status:
        """Forward, then turn right onto the line."""
        bb = self.bb
        speed = self.p.speed
        distance = getattr(bb, keys.DISTANCE)
        if self._goal is None:
            self._goal = distance + self.p.forward
        if not self._turning:
            v = getattr(bb, keys.SPEED)[0]
            if distance + max(v, 0.0) * self._tau < self._goal:
                setattr(bb, keys.COMMAND, (speed, speed))
                return Status.RUNNING
            self._turning = True
            self._rotation.start(getattr(bb, keys.POSE)[2])
        else:
            self._rotation.update(getattr(bb, keys.POSE)[2])
        turned = -self._rotation.turned
        if turned >= self._min_turn and getattr(bb, keys.LINE)[2]:
            if self._seen_at is None:
                self._seen_at = turned
        else:
            self._seen_at = None
        found = self._seen_at is not None and turned - self._seen_at >= self._confirm
        if found or turned >= self._max_turn:
            setattr(bb, keys.COMMAND, (0.0, 0.0))
            setattr(bb, keys.OBSTACLE_ACTIVE, False)
            return Status.SUCCESS
        setattr(bb, keys.COMMAND, (speed, -speed))
        return Status.RUNNING
