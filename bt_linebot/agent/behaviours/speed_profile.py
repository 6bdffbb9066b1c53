"""Speed profile: full speed where the line is straight, braking before curves met on earlier laps."""

from __future__ import annotations

import math

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import SUCCESS, LinebotBehaviour, PortInformation, Status, port
from bt_linebot.agent.behaviours.heading_history import HeadingHistory

CELL = 0.05
"""Side (m) of the curve map's cells: about the sensor bar's width, finer than odometry's drift in a lap."""
CROSS_DISTANCE = 0.03
"""Travel (m) since the other outer sensor saw the line before an outer detection is a curve, not a cross."""


class SpeedProfile(LinebotBehaviour):
    """Multiply ``/motors/speed_scale`` by a factor from what the sensors saw, now and on earlier laps.

    The robot learns the track as it drives: every period its odometry says how sharply it turned
    over the last ``window`` metres of travel (heading change over distance: its curvature), and a
    reading with an outer sensor and its inner neighbour on the line, the other outer sensor dark,
    says the line is leaving the bar to one side. Where either happens the robot is in a curve, and
    the cells of a map of the odometry plane (5 cm squares) within ``corridor`` of the axle remember
    the sharpest curvature met there (a spin on the spot at a sharp corner counts as very sharp).
    Odometry is re-anchored on the start line every lap (the lap check), so the map stays in one
    frame, and it holds in either direction of travel and around an obstacle's detour, since it is
    a map of places rather than of distances. The turn-around's spin on the start line, and the
    detour round an obstacle, are not the line's curves and are not recorded.

    The factor, each period:

    * ``sharp_scale`` when a cell within ``brake_distance`` ahead along the heading remembers a
      curvature of at least ``sharp_curvature`` (a sharp corner, a tight arc): braking before it;
    * ``curve_scale`` when one remembers ``curvature`` or more, or the robot is turning that
      sharply now;
    * ``straight_scale`` on a straight: the line has not left the bar for ``straight_distance``
      metres (it stayed under the middle sensors; a cross or a flipped bit does not count), or for
      ``settle_distance`` when every cell ahead was driven before and remembers no curve;
    * ``curve_scale`` otherwise (a curve may be coming: nothing says it is not).

    Place it after the obstacle slow-down, whose scale it multiplies. Always succeeds.
    """

    INPUT_PORTS: dict[str, PortInformation] = {
        "straight_scale": port(float, 1.6, "Speed multiplier on straights.", low=0.0, high=3.0),
        "curve_scale": port(
            float, 1.0, "Speed multiplier in curves and before remembered curves.", low=0.0, high=3.0
        ),
        "sharp_scale": port(
            float, 0.8, "Speed multiplier before remembered sharp curves.", low=0.0, high=3.0
        ),
        "straight_distance": port(
            float, 0.30, "Travel (m) with the line centred that makes a straight.", low=0.0, high=10.0
        ),
        "settle_distance": port(
            float, 0.05, "The same where the map remembers no curve ahead.", low=0.0, high=10.0
        ),
        "curvature": port(
            float, 2.0, "Curvature (1/m) from which the robot is in a curve.", low=0.0, high=1000.0
        ),
        "sharp_curvature": port(
            float, 8.0, "Curvature (1/m) from which a curve is sharp.", low=0.0, high=1000.0
        ),
        "window": port(
            float, 0.05, "Travel (m) over which the robot's curvature is measured.", low=0.005, high=1.0
        ),
        "brake_distance": port(
            float,
            0.35,
            "Distance (m) ahead within which a remembered curve slows the robot.",
            low=0.0,
            high=3.0,
        ),
        "corridor": port(
            float, 0.08, "Distance (m) from the axle within which a curve is remembered.", low=0.0, high=0.5
        ),
        "after_lap": port(
            float, 0.15, "Travel (m) after a lap's detection before curves are recorded.", low=0.0, high=5.0
        ),
    }
    READS = (
        keys.LINE,
        keys.GROUND_HISTORY,
        keys.POSE,
        keys.DISTANCE,
        keys.LAPS,
        keys.LAP_DISTANCE,
        keys.OBSTACLE_ACTIVE,
        keys.SPEED_SCALE,
    )
    WRITES = (keys.SPEED_SCALE,)
    SERVICE = True

    def configure(self) -> None:
        """The cell offsets a curve point marks, and the distances ahead that are looked at."""
        reach = math.ceil(self.p.corridor / CELL)
        limit = (self.p.corridor + 0.5 * CELL) ** 2
        self._marks = [
            (i, j)
            for i in range(-reach, reach + 1)
            for j in range(-reach, reach + 1)
            if (i * CELL) ** 2 + (j * CELL) ** 2 <= limit
        ]
        steps = max(1, math.ceil(self.p.brake_distance / CELL))
        self._ahead = [k * self.p.brake_distance / steps for k in range(steps + 1)]
        self.reset_state()

    def reset_state(self) -> None:
        """A new run knows no track."""
        self.curves: dict[tuple[int, int], float] = {}
        """Cell -> sharpest curvature (1/m) remembered there."""
        self.visited: set[tuple[int, int]] = set()
        """Cells the axle has driven through."""
        self._headings = HeadingHistory()
        self._laps = 0
        self._cell: tuple[int, int] | None = None
        self._left_bar = -math.inf

    def _curvature_now(self, distance: float, heading: float, laps: int) -> float:
        """Heading change over the last ``window`` metres of travel, per metre (0 until measured)."""
        headings = self._headings
        if not headings or laps != self._laps:
            self._laps = laps
            headings.rebase(distance, heading)  # the lap check re-anchored the heading: no turn
            return 0.0
        headings.add(distance, heading)
        headings.trim(self.p.window)
        return abs(headings.turn()[0]) / self.p.window

    def step(self) -> Status:
        """Learn this place, look ahead, and scale the speed for this period."""
        distance = self.read(keys.DISTANCE)
        x, y, heading = self.read(keys.POSE)
        laps = self.read(keys.LAPS)
        kappa = self._curvature_now(distance, heading, laps)
        line = self.read(keys.LINE)
        seen = self.read(keys.GROUND_HISTORY).last_seen
        # One outer sensor on the line with its inner neighbour, the other outer sensor dark for a
        # while: the line is leaving the bar to that side (both outer ones lit lately: a cross).
        leaving = (line[0] and line[1] and distance - seen[4] > CROSS_DISTANCE) or (
            line[4] and line[3] and distance - seen[0] > CROSS_DISTANCE
        )
        cell = (math.floor(x / CELL), math.floor(y / CELL))
        if cell != self._cell:
            # The neighbours too: the look ahead along a drifting heading may stray a cell aside.
            self._cell = cell
            self.visited.update((cell[0] + i, cell[1] + j) for i in (-1, 0, 1) for j in (-1, 0, 1))
        turning = kappa >= self.p.curvature
        recording = not self.read(keys.OBSTACLE_ACTIVE) and (
            laps == 0 or distance - self.read(keys.LAP_DISTANCE) >= self.p.after_lap
        )
        if not recording:
            # The detour's and the turn-around's turns are not the line's: keep them out of the window.
            self._headings.restart()
        elif turning:
            sharpness = max(kappa, self.p.curvature)
            curves = self.curves
            for i, j in self._marks:
                key = (cell[0] + i, cell[1] + j)
                if curves.get(key, 0.0) < sharpness:
                    curves[key] = sharpness
        if leaving:
            self._left_bar = distance
        factor = self._factor(x, y, heading, distance, turning or leaving)
        self.write(keys.SPEED_SCALE, self.read(keys.SPEED_SCALE) * factor)
        return SUCCESS

    def _factor(self, x: float, y: float, heading: float, distance: float, curving: bool) -> float:
        """The speed multiplier for this period (see the class)."""
        cos_h = math.cos(heading)
        sin_h = math.sin(heading)
        sharpest = 0.0
        known = True
        curves = self.curves
        visited = self.visited
        for d in self._ahead:
            key = (math.floor((x + d * cos_h) / CELL), math.floor((y + d * sin_h) / CELL))
            remembered = curves.get(key, 0.0)
            if remembered > sharpest:
                sharpest = remembered
            if key not in visited:
                known = False
        if sharpest >= self.p.sharp_curvature:
            return self.p.sharp_scale
        if curving or sharpest >= self.p.curvature:
            return self.p.curve_scale
        quiet = distance - self._left_bar
        if quiet >= self.p.straight_distance or (known and quiet >= self.p.settle_distance):
            return self.p.straight_scale
        return self.p.curve_scale
