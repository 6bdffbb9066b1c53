"""Lap check: a perpendicular line near where the robot started is the start line: count a lap."""

from __future__ import annotations

import math

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import LinebotBehaviour, PortInformation, Status, port, wrap_angle


class LapCheck(LinebotBehaviour):
    """The paper's lap verification, checked every period whatever the robot is doing.

    A perpendicular line (the start line, or a cross) is when every sensor saw the line within the
    last ``window`` metres travelled (the paper: within the last 30 readings). Crosses look the
    same, so odometry tells them apart: it is the start line when the sensor bar is within
    ``start_tolerance`` (the paper: 12.5 cm, half the distance to the next possible cross) of where
    the start line is — ``start_line_behind`` metres behind the robot's starting position, since
    the robot is placed just after it. On a lap the odometry is re-anchored on the start line (the
    paper resets it "to RESET the error"), and the heading is snapped to the start line's normal
    when it is close to it. ``min_lap_distance`` of travel must separate two laps, so the start
    line is counted once, even after turning around on it. While the robot goes round an obstacle,
    and for ``after_obstacle`` metres after, nothing counts: rejoining the line means crossing it
    and sweeping the sensors over it, which looks like a perpendicular line.

    Always succeeds (it is a check, not an action).
    """

    INPUT_PORTS: dict[str, PortInformation] = {
        "window": port(float, 0.05, "Travel (m) within which all sensors must have seen the line.",
                       low=0.0, high=1.0),
        "start_tolerance": port(float, 0.125, "Distance (m) from the start line's position that counts.",
                                low=0.0, high=1.0),
        "start_line_behind": port(float, 0.10, "How far (m) behind the starting position the start line is.",
                                  low=-5.0, high=5.0),
        "min_lap_distance": port(float, 1.0, "Travel (m) needed between two laps.", low=0.0, high=1000.0),
        "snap_heading": port(float, 20.0, "Snap the heading on a lap when within this many degrees.",
                             low=0.0, high=180.0),
        "after_obstacle": port(float, 0.15, "Travel (m) after an obstacle manoeuvre before a line counts.",
                               low=0.0, high=5.0),
    }
    READS = (keys.GROUND_HISTORY, keys.DISTANCE, keys.ROBOT, keys.TURNED, keys.OBSTACLE_ACTIVE)
    WRITES = (keys.LAPS, keys.LAP_DISTANCE, keys.POSE)
    SERVICE = True

    def configure(self) -> None:
        """The start line's position in the odometry frame, and the bar's offset from the axle."""
        self._ahead = self.read(keys.ROBOT).line_sensor_ahead
        self._start = (-self.p.start_line_behind, 0.0)
        self._snap = math.radians(self.p.snap_heading)

    def reset_state(self) -> None:
        """No obstacle manoeuvre to wait out."""
        self._blocked_until = -math.inf

    def step(self) -> Status:
        """Count a lap when the start line passes under the sensors."""
        distance = self.read(keys.DISTANCE)
        if self.read(keys.OBSTACLE_ACTIVE):
            self._blocked_until = distance + self.p.after_obstacle
            return Status.SUCCESS
        if distance < self._blocked_until:
            return Status.SUCCESS
        if distance - self.read(keys.LAP_DISTANCE) < self.p.min_lap_distance:
            return Status.SUCCESS
        history = self.read(keys.GROUND_HISTORY)
        if not history.all_seen_within(distance, self.p.window):
            return Status.SUCCESS
        x, y, heading = self.read(keys.POSE)
        bar_x = x + self._ahead * math.cos(heading)
        bar_y = y + self._ahead * math.sin(heading)
        if math.hypot(bar_x - self._start[0], bar_y - self._start[1]) > self.p.start_tolerance:
            return Status.SUCCESS  # a cross somewhere else on the track
        self.write(keys.LAPS, self.read(keys.LAPS) + 1)
        self.write(keys.LAP_DISTANCE, distance)
        # Re-anchor: the sensor bar is on the start line now.
        nominal = 0.0 if self.read(keys.TURNED) % 2 == 0 else math.pi
        if abs(wrap_angle(heading - nominal)) <= self._snap:
            heading_new = nominal
        else:
            heading_new = heading
        new = (
            self._start[0] - self._ahead * math.cos(heading_new),
            self._start[1] - self._ahead * math.sin(heading_new),
            heading_new,
        )
        history.reanchor((x, y, heading), new)
        self.write(keys.POSE, new)
        return Status.SUCCESS
