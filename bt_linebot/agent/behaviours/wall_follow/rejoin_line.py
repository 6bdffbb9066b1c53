"""Rejoin the line: put the axle over the line found, then turn onto it until the centre sensor sees it."""

from __future__ import annotations

import math
from typing import ClassVar

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import LinebotBehaviour, PortInformation, Status, port, wrap_angle
from bt_linebot.agent.behaviours.rotation import RotationTracker
from bt_linebot.agent.behaviours.wall_follow.find_remembered_line import match_line


class RejoinLine(LinebotBehaviour):
    """The paper's finishing zone.

    The robot went round with the wall on its left, so it usually meets the line heading across it
    and must turn right to follow it on. Which way and how far comes from the remembered line
    (``/obstacle/met_at`` and ``/obstacle/curvature``): its expected direction where the bar found
    it, against the robot's heading. When the robot already heads within ``aligned_turn`` degrees of
    it (a line met at a shallow angle, as beyond an obstacle on a curve) it hands straight back to
    line following, which steers onto it. Otherwise it drives ``forward`` metres (the sensor bar's
    distance ahead of the axle, so the axle is over the line and turning on the spot sweeps the bar
    back onto it), then rotates that way until the centre sensor sees the line — steadily, over
    ``confirm_turn`` degrees of rotation, so one flipped bit does not stop it off the line — not
    before ``min_turn`` degrees (at most half the expected turn) and at most ``overshoot`` degrees
    past the expected turn (and never over ``max_turn``). It then clears ``/obstacle/active`` and
    succeeds, handing back to line following.
    """

    INPUT_PORTS: ClassVar[dict[str, PortInformation]] = {
        "forward": port(float, 0.08, "Travel (m) before turning: the sensor bar's distance ahead of the axle.",
                        low=0.0, high=2.0),
        "speed": port(float, 40.0, "Motor command, forward and while rotating.", low=0.0, high=100.0),
        "aligned_turn": port(float, 50.0, "Expected turn (degrees) under which line following takes over at once.",
                             low=0.0, high=180.0),
        "min_turn": port(float, 20.0, "Degrees to turn before the centre sensor counts (at most half the expected turn).",
                         low=0.0, high=360.0),
        "overshoot": port(float, 90.0, "Degrees past the expected turn to go on looking for the line.",
                          low=0.0, high=360.0),
        "max_turn": port(float, 200.0, "Degrees to turn at most.", low=0.0, high=720.0),
        "confirm_turn": port(float, 2.0, "Degrees over which the centre sensor must keep seeing the line.",
                             low=0.0, high=90.0),
    }
    READS = (keys.LINE, keys.DISTANCE, keys.POSE, keys.SPEED, keys.ROBOT, keys.OBSTACLE_MET, keys.OBSTACLE_CURVATURE)
    WRITES = (keys.COMMAND, keys.OBSTACLE_ACTIVE)

    def configure(self) -> None:
        """Constants of the manoeuvre."""
        robot = self.read(keys.ROBOT)
        self._tau = robot.motor_time_constant
        self._ahead = robot.line_sensor_ahead
        self._aligned = math.radians(self.p.aligned_turn)
        self._min_turn = math.radians(self.p.min_turn)
        self._overshoot = math.radians(self.p.overshoot)
        self._max_turn = math.radians(self.p.max_turn)
        self._confirm = math.radians(self.p.confirm_turn)

    def reset_state(self) -> None:
        """No manoeuvre in progress."""
        self._rotation = RotationTracker()
        self._goal: float | None = None
        self._turning = False
        self._seen_at: float | None = None
        self._sign = -1.0
        # Set from the expected turn when the manoeuvre starts.
        self._least = 0.0
        self._most = 0.0

    def initialise(self) -> None:
        """Start with the forward stretch."""
        self._goal = None
        self._turning = False
        self._seen_at = None

    def expected_turn(self) -> float:
        """The signed turn (radians, CCW positive) from the heading onto the remembered line where the bar is."""
        bb = self.bb
        x, y, heading = getattr(bb, keys.POSE)
        met = getattr(bb, keys.OBSTACLE_MET)
        curvature = getattr(bb, keys.OBSTACLE_CURVATURE)
        bar = (x + self._ahead * math.cos(heading), y + self._ahead * math.sin(heading))
        _, _, direction = match_line(bar, met, curvature)
        return wrap_angle(direction - heading)

    def _done(self) -> Status:
        setattr(self.bb, keys.COMMAND, (0.0, 0.0))
        setattr(self.bb, keys.OBSTACLE_ACTIVE, False)
        return Status.SUCCESS

    def step(self) -> Status:
        """Forward, then turn onto the line."""
        bb = self.bb
        speed = self.p.speed
        distance = getattr(bb, keys.DISTANCE)
        if self._goal is None:
            turn = self.expected_turn()
            if abs(turn) < self._aligned:
                return self._done()
            self._sign = 1.0 if turn > 0.0 else -1.0
            self._least = min(self._min_turn, 0.5 * abs(turn))
            self._most = min(self._max_turn, abs(turn) + self._overshoot)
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
        turned = self._sign * self._rotation.turned
        if turned >= self._least and getattr(bb, keys.LINE)[2]:
            if self._seen_at is None:
                self._seen_at = turned
        else:
            self._seen_at = None
        found = self._seen_at is not None and turned - self._seen_at >= self._confirm
        if found or turned >= self._most:
            return self._done()
        setattr(bb, keys.COMMAND, (-self._sign * speed, self._sign * speed))
        return Status.RUNNING
