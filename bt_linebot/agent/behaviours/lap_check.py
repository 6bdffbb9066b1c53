"""Lap check: a perpendicular line near where the robot started is the start line: count a lap."""

from __future__ import annotations

import math

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.ground_history import SENSORS
from bt_linebot.agent.behaviours.base import (
    SUCCESS,
    LinebotBehaviour,
    port,
    PortInformation,
    Status,
    wrap_angle,
)


class LapCheck(LinebotBehaviour):
    """The paper's lap verification, checked every period whatever the robot is doing.

    A perpendicular line (the start line, or a cross) is when every sensor saw the line within the
    last ``window`` metres travelled (the paper: within the last 30 readings) and at least
    ``min_lit`` of them saw it in one reading: a line square across the bar lights them together,
    while the bar sweeping over a sharp corner lights one or two at a time, and flipped bits can
    make up the others of "every sensor within the window" but not of one reading. Each sensor must
    also have seen the line in ``min_readings`` readings of the window: a line crossed stays under a
    sensor for several readings, a flipped bit lights it for one (at 5x flips, a sharp corner swept
    just before the start line lit four sensors at once and a flip the fifth: a lap 0.4 m early);
    an element believed broken (``/health/faults``) is left out of that count, since the health
    node lights a masked outer element on a bar's last reading only.
    Crosses look the same, so odometry tells them apart: it is the start line when the sensor bar is within
    ``start_tolerance`` (the paper: 12.5 cm, half the distance to the next possible cross) of where
    the start line is — ``start_line_behind`` metres behind the robot's starting position, since
    the robot is placed just after it — and the robot crosses it within ``heading_tolerance``
    degrees of the start line's normal (the way it is going round: forward, or back after an odd
    number of turns). Odometry is only a hint: wheel slip turns its heading a few degrees a lap,
    which moves the position it reports at the end of a lap by tens of centimetres. So the distance
    that still counts grows by ``drift_per_metre`` for every metre travelled since the odometry was
    last anchored, up to ``max_tolerance``; the heading test keeps a cross that is crossed another
    way (a diagonal, a side of the track) from passing for the start line. Once a lap is missed
    the next one is searched for with the larger tolerance, so one miss does not lose every lap
    after it. On a lap the odometry is re-anchored on the start line (the paper resets it "to
    RESET the error"), and the heading is snapped to the start line's normal when it is within
    ``snap_heading`` of it. ``min_lap_distance`` of travel must separate two laps, so the start
    line is counted once, even after turning around on it. While the robot goes round an obstacle,
    and for ``after_obstacle`` metres after, nothing counts: rejoining the line means crossing it
    and sweeping the sensors over it, which looks like a perpendicular line.

    Always succeeds (it is a check, not an action).
    """

    INPUT_PORTS: dict[str, PortInformation] = {
        "window": port(
            float, 0.05, "Travel (m) within which all sensors must have seen the line.", low=0.0, high=1.0
        ),
        "start_tolerance": port(
            float, 0.125, "Distance (m) from the start line's position that counts.", low=0.0, high=1.0
        ),
        "start_line_behind": port(
            float, 0.10, "How far (m) behind the starting position the start line is.", low=-5.0, high=5.0
        ),
        "min_lap_distance": port(float, 1.0, "Travel (m) needed between two laps.", low=0.0, high=1000.0),
        "snap_heading": port(
            float, 45.0, "Snap the heading on a lap when within this many degrees.", low=0.0, high=180.0
        ),
        "heading_tolerance": port(
            float,
            30.0,
            "Largest angle (degrees) between the heading and the start line's normal for a line to count.",
            low=0.0,
            high=180.0,
        ),
        "drift_per_metre": port(
            float,
            0.05,
            "Growth (m per m travelled since the last lap) of the distance "
            "from the start line's position that counts.",
            low=0.0,
            high=1.0,
        ),
        "max_tolerance": port(
            float, 0.5, "Largest distance (m) from the start line's position that counts.", low=0.0, high=5.0
        ),
        "min_lit": port(
            int, 4, "Sensors that must see the line in one reading of the window.", low=1, high=5
        ),
        "min_readings": port(
            int,
            2,
            "Readings of the window in which each sensor must have seen the line.",
            low=1,
            high=100,
        ),
        "after_obstacle": port(
            float, 0.15, "Travel (m) after an obstacle manoeuvre before a line counts.", low=0.0, high=5.0
        ),
    }
    READS = (
        keys.GROUND_HISTORY,
        keys.DISTANCE,
        keys.ROBOT,
        keys.TURNED,
        keys.OBSTACLE_ACTIVE,
        keys.HEALTH,
    )
    WRITES = (keys.LAPS, keys.LAP_DISTANCE, keys.POSE)
    SERVICE = True

    def configure(self) -> None:
        """The start line's position in the odometry frame, and the bar's offset from the axle."""
        self._ahead = self.read(keys.ROBOT).line_sensor_ahead
        self._start = (-self.p.start_line_behind, 0.0)
        self._snap = math.radians(self.p.snap_heading)
        self._heading_tolerance = math.radians(self.p.heading_tolerance)
        self._max_tolerance = max(self.p.max_tolerance, self.p.start_tolerance)

    def reset_state(self) -> None:
        """No obstacle manoeuvre to wait out."""
        self._blocked_until = -math.inf

    def step(self) -> Status:
        """Count a lap when the start line passes under the sensors."""
        distance = self.read(keys.DISTANCE)
        if self.read(keys.OBSTACLE_ACTIVE):
            self._blocked_until = distance + self.p.after_obstacle
            return SUCCESS
        if distance < self._blocked_until:
            return SUCCESS
        if distance - self.read(keys.LAP_DISTANCE) < self.p.min_lap_distance:
            return SUCCESS
        history = self.read(keys.GROUND_HISTORY)
        if not history.all_seen_within(distance, self.p.window):
            return SUCCESS
        if history.most_lit_within(distance, self.p.window) < self.p.min_lit:
            return SUCCESS  # the sensors saw the line one by one: a corner swept, or noise
        health = self.read(keys.HEALTH)
        masked = tuple(i for i in range(SENSORS) if health.broken(f"line_sensor[{i}]"))
        if history.fewest_readings_within(distance, self.p.window, masked) < self.p.min_readings:
            return SUCCESS  # one sensor lit once: a flipped bit made up "every sensor"
        x, y, heading = self.read(keys.POSE)
        nominal = 0.0 if self.read(keys.TURNED) % 2 == 0 else math.pi
        if abs(wrap_angle(heading - nominal)) > self._heading_tolerance:
            return SUCCESS  # a line crossed another way than the start line is
        bar_x = x + self._ahead * math.cos(heading)
        bar_y = y + self._ahead * math.sin(heading)
        since_anchor = distance - self.read(keys.LAP_DISTANCE)
        tolerance = min(self.p.start_tolerance + self.p.drift_per_metre * since_anchor, self._max_tolerance)
        if math.hypot(bar_x - self._start[0], bar_y - self._start[1]) > tolerance:
            return SUCCESS  # a cross somewhere else on the track
        self.write(keys.LAPS, self.read(keys.LAPS) + 1)
        self.write(keys.LAP_DISTANCE, distance)
        # Re-anchor: the sensor bar is on the start line now.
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
        return SUCCESS
