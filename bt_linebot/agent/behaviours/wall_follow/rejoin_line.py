"""Rejoin the line: put the axle over the line found, then turn onto it until the centre sensor sees it."""

from __future__ import annotations

import math

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import (
    RUNNING,
    SUCCESS,
    LinebotBehaviour,
    port,
    PortInformation,
    Status,
    wrap_angle,
)
from bt_linebot.agent.behaviours.rotation import RotationTracker


_BACKWARD = math.radians(100.0)
"""Angle off the heading beyond which the line found runs backward. Over a right angle, since a line
only the bend places is written as crossed square on (90 degrees off the heading it was found at),
and a few degrees of turning since then do not say which way along it the line runs."""


class RejoinLine(LinebotBehaviour):
    """The paper's finishing zone.

    The robot went round with the wall on its left, so it usually meets the line heading across it
    and must turn right to follow it on. How far, and which way, it reads off the line itself: it
    drives ``forward`` metres (the sensor bar's distance ahead of the axle, so the axle ends over
    where the bar found the line and turning on the spot sweeps the bar back onto it) and watches
    the line cross the bar. A line still under the bar at the end, moving across it no faster than
    one at ``aligned_turn`` degrees would, runs along the heading (met at a shallow angle, as beyond an
    obstacle on a curve): line following takes over — unless the line found runs well over a right
    angle (100 degrees) off the heading (``/obstacle/line_heading``): then it runs backward under
    the bar, the way the robot came round, and the robot turns onto it as onto a steep one. Otherwise the
    travel over which the line moved across the bar gives its axis (a line square across passes
    under every sensor at once; one at a slant moves across the bar as the robot advances), and the
    line found (``/obstacle/line_heading``, written by "choose the right line") says which way
    along that axis it runs: the robot turns that way, on the spot, until the centre sensor sees
    the line — steadily, over ``confirm_turn`` degrees of rotation, so one flipped bit does not stop
    it off the line — not before ``min_turn`` degrees (at most half the expected turn) and at most
    ``overshoot`` degrees past the expected turn (and never over ``max_turn``). Not found by then
    (the axle stopped beside the line and the centre sensor's circle meets it only in a gap), it
    turns back to the direction it chose. For a gap found by "choose the right line"
    (``/obstacle/gap``) with no line under the bar on the way, it turns onto the expected direction
    and no further. It then clears ``/obstacle/active``, forgets the ground history's readings, and
    succeeds, handing back to line following (or to gap crossing, which holds that heading).

    The readings are forgotten because what the sensors saw while going round and turning on the
    spot says nothing of where the line goes: the bar swept its outer sensors over the line,
    and a gap just beyond the obstacle, met a few centimetres later, looked like a tight curve to
    that side; tight-curve recovery spun the robot round onto the line it came on.

    The expected direction alone was not enough: beyond an obstacle where a curve ends (or begins)
    the remembered arc says the line runs 20-40 degrees off the heading where it runs 70, and line
    following, handed a line crossing the bar from the left, turned left onto it: backward.
    """

    INPUT_PORTS: dict[str, PortInformation] = {
        "forward": port(
            float,
            0.08,
            "Travel (m) before turning: the sensor bar's distance ahead of the axle.",
            low=0.0,
            high=2.0,
        ),
        "speed": port(float, 40.0, "Motor command, forward and while rotating.", low=0.0, high=100.0),
        "aligned_turn": port(
            float,
            45.0,
            "Angle (degrees) to the heading under which a line still "
            "under the bar is left to line following.",
            low=0.0,
            high=89.0,
        ),
        "min_turn": port(
            float,
            20.0,
            "Degrees to turn before the centre sensor counts (at most half the expected turn).",
            low=0.0,
            high=360.0,
        ),
        "overshoot": port(
            float, 90.0, "Degrees past the expected turn to go on looking for the line.", low=0.0, high=360.0
        ),
        "max_turn": port(float, 200.0, "Degrees to turn at most.", low=0.0, high=720.0),
        "confirm_turn": port(
            float, 2.0, "Degrees over which the centre sensor must keep seeing the line.", low=0.0, high=90.0
        ),
        "still_seen": port(
            float,
            0.02,
            "Travel (m) at the end of the forward stretch over which a "
            "line still seen runs along the heading.",
            low=0.0,
            high=0.5,
        ),
        "near_gaps": port(
            bool,
            False,
            "Forget the ground history's readings on success, turn back to the "
            "direction chosen when the search finds nothing, and take a line as "
            "still under the bar only if seen at the very end (gaps near obstacles).",
        ),
    }
    READS = (
        keys.LINE,
        keys.DISTANCE,
        keys.POSE,
        keys.SPEED,
        keys.ROBOT,
        keys.OBSTACLE_LINE_HEADING,
        keys.OBSTACLE_GAP,
        keys.GROUND_HISTORY,
    )
    WRITES = (keys.COMMAND, keys.OBSTACLE_ACTIVE)

    def configure(self) -> None:
        """Constants of the manoeuvre."""
        robot = self.read(keys.ROBOT)
        self._tau = robot.motor_time_constant
        self._offsets = robot.line_sensor_offsets
        self._spacing = robot.line_sensor_spacing
        self._aligned = math.tan(math.radians(self.p.aligned_turn))
        self._min_turn = math.radians(self.p.min_turn)
        self._overshoot = math.radians(self.p.overshoot)
        self._max_turn = math.radians(self.p.max_turn)
        self._confirm = math.radians(self.p.confirm_turn)

    def reset_state(self) -> None:
        """No manoeuvre in progress."""
        self._rotation = RotationTracker()
        self.initialise()
        self._sign = -1.0
        # Set from the expected turn when the rotation starts.
        self._least = 0.0
        self._most = 0.0

    def initialise(self) -> None:
        """Start with the forward stretch."""
        self._goal: float | None = None
        self._turning = False
        self._returning = False
        self._back_to = 0.0
        self._seen_at: float | None = None
        # (distance, lateral offset) of the first and the last reading that saw the line, and the
        # readings that saw it in the last ``still_seen`` metres.
        self._first: tuple[float, float] | None = None
        self._last: tuple[float, float] | None = None
        self._recent: list[float] = []

    def expected_turn(self) -> float:
        """The signed turn (radians, CCW positive) from the heading onto the line found (its expected way)."""
        return wrap_angle(self.read(keys.OBSTACLE_LINE_HEADING) - self.read(keys.POSE)[2])

    def _watch(self, distance: float, line: tuple[bool, ...]) -> None:
        """Record where across the bar the line is (right positive), while going forward."""
        lit = [offset for offset, bit in zip(self._offsets, line) if bit]
        if not lit:
            return
        sample = (distance, -sum(lit) / len(lit))  # the robot's offsets are left positive
        if self._first is None:
            self._first = sample
        self._last = sample
        self._recent.append(distance)

    def crossing_turn(self, distance: float) -> float | None:
        """The turn (radians, CCW positive) onto the line watched, or None if it runs along the heading."""
        expected = self.expected_turn()
        if self._first is None or self._last is None:
            return expected
        shift = self._last[1] - self._first[1]
        travel = max(self._last[0] - self._first[0], 1e-6)
        recent = [d for d in self._recent if d >= distance - self.p.still_seen]
        # Still under the bar at the end (not only in the last ``still_seen``: a gap may have cut
        # off a line met at a slant just before it), less than aligned_turn off the heading.
        at_the_end = not self.p.near_gaps or (
            bool(recent) and recent[-1] >= distance - 0.25 * self.p.still_seen
        )
        # And only a line found running forward of the heading: one expected well over a right angle
        # off it, under the bar at a slant, runs back the way the robot came round the obstacle
        # (where a curve begins beyond it), and line following would take it backward.
        if (
            len(recent) >= 3
            and at_the_end
            and abs(shift) <= self._aligned * travel
            and abs(expected) <= _BACKWARD
        ):
            return None
        # A line at a clockwise angle a from the heading moves tan(a) to the right across the bar per
        # metre advanced (square across, it is under every sensor at once). One gone, or moving
        # faster than at ``aligned_turn``, is steeper; it runs forward on the side it moved to or
        # backward on the other, and the line found says which.
        if abs(shift) < 0.5 * self._spacing:
            options = (-0.5 * math.pi, 0.5 * math.pi)
        else:
            angle = min(max(math.atan2(abs(shift), travel), 0.25 * math.pi), 0.5 * math.pi)
            side = -1.0 if shift > 0.0 else 1.0  # moving right: the line runs forward-right
            options = (side * angle, -side * (math.pi - angle))
        return min(options, key=lambda turn: abs(wrap_angle(turn - expected)))

    def _done(self) -> Status:
        self.write(keys.COMMAND, (0.0, 0.0))
        self.write(keys.OBSTACLE_ACTIVE, False)
        if self.p.near_gaps:
            self.read(keys.GROUND_HISTORY).forget_readings()
        return SUCCESS

    def step(self) -> Status:
        """Forward watching the line, then turn onto it."""
        speed = self.p.speed
        distance = self.read(keys.DISTANCE)
        if self._goal is None:
            self._goal = distance + self.p.forward
        if not self._turning:
            self._watch(distance, self.read(keys.LINE))
            v = self.read(keys.SPEED)[0]
            if distance + max(v, 0.0) * self._tau < self._goal:
                self.write(keys.COMMAND, (speed, speed))
                return RUNNING
            turn = self.crossing_turn(distance)
            if turn is None:
                return self._done()
            self._sign = 1.0 if turn > 0.0 else -1.0
            self._least = min(self._min_turn, 0.5 * abs(turn))
            # A gap found by "choose the right line", and no line under the bar on the way: nothing
            # to look for past the expected direction.
            gap = self.read(keys.OBSTACLE_GAP) and self._first is None
            self._most = min(self._max_turn, abs(turn) + (0.0 if gap else self._overshoot))
            self._back_to = abs(turn)
            self._turning = True
            self._rotation.start(self.read(keys.POSE)[2])
        else:
            self._rotation.update(self.read(keys.POSE)[2])
        turned = self._sign * self._rotation.turned
        if (self._returning or turned >= self._least) and self.read(keys.LINE)[2]:
            if self._seen_at is None:
                self._seen_at = turned
        else:
            self._seen_at = None
        if self._seen_at is not None and abs(turned - self._seen_at) >= self._confirm:
            return self._done()
        if not self._returning and turned >= self._most:
            if self._most <= self._back_to + 1e-9 or not self.p.near_gaps:
                return self._done()
            # Not found by the end of the search (the axle stopped beside the line, its centre
            # sensor's circle meeting it only in a gap): turn back to the direction the line was
            # expected to run, and let line following or gap crossing go on from there.
            self._returning = True
            self._seen_at = None
        if self._returning:
            if turned <= self._back_to:
                return self._done()
            self.write(keys.COMMAND, (self._sign * speed, -self._sign * speed))
            return RUNNING
        self.write(keys.COMMAND, (-self._sign * speed, self._sign * speed))
        return RUNNING
