"""Choose the right line: the line found after the corners must be the one the obstacle was met on."""

from __future__ import annotations

import math

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import (
    FAILURE,
    SUCCESS,
    LinebotBehaviour,
    port,
    PortInformation,
    Status,
    wrap_angle,
)

_STRAIGHT = 1e-3
"""Curvature (1/m) under which the remembered line is taken as straight (radius over 1 km)."""


def _local(point: tuple[float, float], met: tuple[float, float, float]) -> tuple[float, float]:
    """``point`` in the frame of ``met``: (ahead along its heading, to its left)."""
    mx, my, heading = met
    ux, uy = math.cos(heading), math.sin(heading)
    rx, ry = point[0] - mx, point[1] - my
    return rx * ux + ry * uy, ux * ry - uy * rx


def along_and_off(
    point: tuple[float, float], met: tuple[float, float, float], curvature: float
) -> tuple[float, float]:
    """Where ``point`` lies relative to the arc that leaves ``met`` along its heading with ``curvature``.

    Args:
        point: The (x, y) to place, odometry frame.
        met: The pose ``(x, y, heading)`` the arc starts from, tangent to its heading.
        curvature: The arc's curvature, 1/m, positive turning left; near 0 a straight line.

    Returns:
        ``(along, off)``: the arc length (m) from ``met`` to the point's foot on the arc (negative
        behind ``met``; on a curve, between -pi and pi radians of it), and the point's distance (m)
        from the arc.
    """
    ahead, left = _local(point, met)
    if abs(curvature) < _STRAIGHT:
        return ahead, abs(left)
    radius = 1.0 / curvature  # signed: the centre is at (0, radius) in the frame of ``met``
    size = abs(radius)
    angle = math.atan2(ahead, size - math.copysign(1.0, radius) * left)
    return size * angle, abs(math.hypot(ahead, left - radius) - size)


def match_line(
    point: tuple[float, float], met: tuple[float, float, float], curvature: float, bend: float = 0.0
) -> tuple[float, float, float]:
    """How well ``point`` continues the line met at ``met``, bending 0 to ``curvature``, or ``bend`` each way.

    Measured just before an obstacle, the curvature says how the line bent there, not how it goes
    on under the obstacle: a curve may end there (the line straightens) or a straight may give way
    to a curve either way (``bend``: the tightest curve a track may start under an obstacle). So the
    line beyond is looked for in the fan of arcs tangent to the heading at ``met`` with curvatures
    from ``min(curvature, -bend, 0)`` to ``max(curvature, bend, 0)``: a point inside the fan is on
    one of them (off 0), one outside is as far off as the nearer edge.

    Args:
        point: The (x, y) to place, odometry frame.
        met: The pose ``(x, y, heading)`` where the line was last followed.
        curvature: The curvature (1/m, positive turning left) measured there.
        bend: The largest curvature (1/m, >= 0) the line may take either way under the obstacle.

    Returns:
        ``(along, off, heading)``: the arc length (m) along the fitting arc to the point's foot,
        the point's distance (m) from the fan, and the fitting arc's direction (radians) at the foot:
        the direction the line is expected to run there.
    """
    ahead, left = _local(point, met)
    square = ahead * ahead + left * left
    # The arc through the point, tangent to the heading at ``met``: curvature 2 * left / d^2.
    through = 2.0 * left / square if square > 0.0 else 0.0
    low, high = min(0.0, curvature, -bend), max(0.0, curvature, bend)
    fitted = min(max(through, low), high)
    along, off = along_and_off(point, met, fitted)
    return along, off, met[2] + fitted * along


class FindRememberedLine(LinebotBehaviour):
    """Succeed when a sensor sees a line that continues the one the obstacle was met on.

    The paper's answer to an obstacle lying over two lines: remember the position where the
    obstacle was met and, after going round, accept a line only where it matches. Here the match is
    geometric: the line is expected to continue from the remembered pose along its heading, bending
    by up to the curvature measured just before (``/obstacle/curvature``: on a curve the line beyond
    the obstacle is not on the tangent; see :func:`match_line`). The sensor bar must be within
    ``tolerance`` metres of that fan of arcs and more than ``min_ahead`` metres along it past the remembered
    pose — past the obstacle, never
    the line the robot came on (behind, or between the meeting point and the obstacle). Only armed
    after ``min_corners`` corners. The line must stay seen over ``confirm_distance`` metres of
    travel: a single flipped sensor bit is not a line. Fails otherwise (a condition).

    The fan also spreads ``bend`` either way (a straight may turn into a curve under the obstacle),
    so a point in it is not enough: the robot goes round with the obstacle on its left, turning
    left, so it crosses a line that runs away from the obstacle from the line's right to its left,
    heading across it: the line runs clockwise of the robot's heading, by at most ``max_crossing``
    degrees (``min_crossing`` below zero allows a shallow crossing the other way). A line the fan
    predicts nearly opposite to the robot's heading runs toward the obstacle (the other line of an
    obstacle over two lines, met on the obstacle's far side). On success it writes the expected
    direction of the line there, ``/obstacle/line_heading``, for the rejoin.

    A gap (track interruption) may begin just beyond the obstacle, so that the line is not there to
    be seen where the robot comes back to it; going on round, the robot would come back to the
    line it came on. So when the remembered line is straight (the measured curvature at most
    ``gap_curvature``: interruptions are on straights) it also succeeds when the bar crosses the
    line's expected position — from its right to its left, past ``min_ahead``, at an allowed
    crossing angle — and gets ``gap_margin`` metres beyond it without a line seen on the way (over
    two readings or more, not one flipped bit) from ``tolerance`` before it. The rejoin then turns
    onto the expected direction and gap crossing holds it.
    """

    INPUT_PORTS: dict[str, PortInformation] = {
        "tolerance": port(
            float, 0.10, "Largest distance (m) from the remembered line's continuation.", low=0.0, high=1.0
        ),
        "min_ahead": port(
            float,
            0.25,
            "Distance (m) along the remembered line past the meeting point before a line counts.",
            low=0.0,
            high=5.0,
        ),
        "min_corners": port(int, 1, "Corners to turn before a line may be accepted.", low=0, high=8),
        "confirm_distance": port(
            float, 0.004, "Travel (m) over which the line must stay seen.", low=0.0, high=0.5
        ),
        "bend": port(
            float,
            0.0,
            "Largest curvature (1/m) the line may take either way under the "
            "obstacle (0: only the one measured).",
            low=0.0,
            high=20.0,
        ),
        "min_crossing": port(
            float,
            -45.0,
            "Least clockwise angle (degrees) from the heading to the expected line direction.",
            low=-180.0,
            high=180.0,
        ),
        "max_crossing": port(
            float,
            135.0,
            "Largest clockwise angle (degrees) from the heading to the expected line direction.",
            low=-180.0,
            high=180.0,
        ),
        "bend_max_crossing": port(
            float,
            120.0,
            "The same, for a line that only the bend either way places where it is.",
            low=-180.0,
            high=180.0,
        ),
        "gap_margin": port(
            float,
            0.0,
            "Distance (m) past a straight line's expected position, with no "
            "line seen, that makes it a gap (0: never).",
            low=0.0,
            high=0.5,
        ),
        "gap_curvature": port(
            float,
            1.0,
            "Largest measured curvature (1/m) of a line that may have a gap beyond the obstacle.",
            low=0.0,
            high=20.0,
        ),
    }
    READS = (
        keys.LINE,
        keys.POSE,
        keys.DISTANCE,
        keys.ROBOT,
        keys.OBSTACLE_MET,
        keys.OBSTACLE_CURVATURE,
        keys.OBSTACLE_CORNERS,
    )
    WRITES = (keys.OBSTACLE_LINE_HEADING, keys.OBSTACLE_GAP)

    def configure(self) -> None:
        """The bar's offset from the axle."""
        self._ahead = self.read(keys.ROBOT).line_sensor_ahead
        self._crossing = (math.radians(self.p.min_crossing), math.radians(self.p.max_crossing))
        self._bend_crossing = math.radians(self.p.bend_max_crossing)

    def reset_state(self) -> None:
        """No line being confirmed, no crossing of the expected line watched."""
        self._seen_since: float | None = None
        # For gaps: the bar's last signed offset from the expected straight line, whether a line was
        # seen near it since the bar came within ``tolerance``, and the run of readings seeing one.
        self._last_left: float | None = None
        self._seen_near = False
        self._run = 0
        self._watching: tuple[float, float, float] | None = None

    def _gap_crossed(self, bar: tuple[float, float], heading: float, lit: bool) -> bool:
        """Whether the bar just went ``gap_margin`` past the expected straight line, no line seen near it."""
        margin = self.p.gap_margin
        met, curvature = self.read(keys.OBSTACLE_MET), self.read(keys.OBSTACLE_CURVATURE)
        if margin <= 0.0 or abs(curvature) > self.p.gap_curvature:
            return False
        if met != self._watching:  # a new obstacle: nothing watched yet
            self._watching, self._last_left, self._seen_near, self._run = met, None, False, 0
        # The straight line's continuation (the measured curvature is small: a straight's wobble).
        along, left = _local(bar, met)
        last, self._last_left = self._last_left, left
        self._run = self._run + 1 if lit else 0
        if left < -self.p.tolerance or last is None:
            self._seen_near = False
            return False
        if self._run >= 2:
            self._seen_near = True
        if self._seen_near or not last <= margin < left or along <= self.p.min_ahead:
            return False
        clockwise = wrap_angle(heading - met[2])
        armed = self.read(keys.OBSTACLE_CORNERS) >= self.p.min_corners
        return armed and self._crossing[0] <= clockwise <= self._crossing[1]

    def step(self) -> Status:
        """Check the line under the sensors against the remembered one."""
        x, y, heading = self.read(keys.POSE)
        bar = (x + self._ahead * math.cos(heading), y + self._ahead * math.sin(heading))
        lit = True in self.read(keys.LINE)
        if self._gap_crossed(bar, heading, lit):
            self._seen_since = None
            self._last_left = None
            self.write(keys.OBSTACLE_LINE_HEADING, self.read(keys.OBSTACLE_MET)[2])
            self.write(keys.OBSTACLE_GAP, True)
            return SUCCESS
        if self.read(keys.OBSTACLE_CORNERS) < self.p.min_corners or not lit:
            # Kept across ticks (not in initialise: a failing condition is re-initialised every tick).
            self._seen_since = None
            return FAILURE
        met, curvature = self.read(keys.OBSTACLE_MET), self.read(keys.OBSTACLE_CURVATURE)
        along, off, direction = match_line(bar, met, curvature, self.p.bend)
        _, measured_off, measured = match_line(bar, met, curvature)
        clockwise = wrap_angle(heading - direction)
        # A line only the bend places (off the arcs measured) is crossed no steeper than
        # ``bend_max_crossing``: the other line of an obstacle over two parallel lines, met on the
        # obstacle's far side, is some 0.3 m off the tangent (a gentle arc of the fan reaches it) and
        # crossed at 130 degrees, while a curve that begins under an obstacle is crossed at 55-100.
        steepest = (
            self._crossing[1]
            if measured_off <= self.p.tolerance
            else min(self._crossing[1], self._bend_crossing)
        )
        if (
            along <= self.p.min_ahead
            or off > self.p.tolerance
            or not self._crossing[0] <= clockwise <= steepest
        ):
            self._seen_since = None
            return FAILURE
        distance = self.read(keys.DISTANCE)
        if self._seen_since is None:
            self._seen_since = distance
        if distance - self._seen_since >= self.p.confirm_distance:
            self._seen_since = None
            # Only the arcs between the tangent and the measured bend say which way the line runs;
            # one found only thanks to ``bend`` may be a curve that straightened under the obstacle
            # or one that began there, running anywhere between: take it as crossed square on, so
            # the rejoin turns right onto it and finds it with the centre sensor.
            self.write(
                keys.OBSTACLE_LINE_HEADING,
                measured if measured_off <= self.p.tolerance else heading - 0.5 * math.pi,
            )
            self.write(keys.OBSTACLE_GAP, False)
            return SUCCESS
        return FAILURE
