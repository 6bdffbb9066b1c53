"""Choose the right line: the line found after the corners must be the one the obstacle was met on."""

from __future__ import annotations

import math
from typing import ClassVar

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import LinebotBehaviour, PortInformation, Status, port


class FindRememberedLine(LinebotBehaviour):
    """Succeed when a sensor sees a line that continues the one the obstacle was met on.

    The paper's answer to an obstacle lying over two lines: remember the position where the
    obstacle was met and, after going round, accept a line only where it matches. Here the match is
    geometric: the sensor bar must be within ``tolerance`` metres of the straight line through the
    remembered pose along its heading, and ahead of that pose. Only armed after ``min_corners``
    corners, so the line the robot just left does not count. The line must stay seen over
    ``confirm_distance`` metres of travel: a single flipped sensor bit is not a line. Fails otherwise
    (a condition).
    """

    INPUT_PORTS: ClassVar[dict[str, PortInformation]] = {
        "tolerance": port(float, 0.10, "Largest sideways distance (m) from the remembered line."),
        "min_corners": port(int, 1, "Corners to turn before a line may be accepted."),
        "confirm_distance": port(float, 0.004, "Travel (m) over which the line must stay seen."),
    }
    OUTPUT_PORTS: ClassVar[dict[str, PortInformation]] = {}
    PORT_RANGES = {"tolerance": (0.0, None), "min_corners": (0, None), "confirm_distance": (0.0, None)}
    READS = (keys.LINE, keys.POSE, keys.DISTANCE, keys.ROBOT, keys.OBSTACLE_MET, keys.OBSTACLE_CORNERS)
    WRITES = ()

    def configure(self) -> None:
        """The bar's offset from the axle."""
        self._ahead = self.read(keys.ROBOT).line_sensor_ahead

    def reset_state(self) -> None:
        """No line being confirmed."""
        self._seen_since: float | None = None

    def step(self) -> Status:
        """Check the line under the sensors against the remembered one."""
        bb = self.bb
        if getattr(bb, keys.OBSTACLE_CORNERS) < self.p.min_corners or True not in getattr(bb, keys.LINE):
            # Kept across ticks (not in initialise: a failing condition is re-initialised every tick).
            self._seen_since = None
            return Status.FAILURE
        x, y, heading = getattr(bb, keys.POSE)
        mx, my, mheading = getattr(bb, keys.OBSTACLE_MET)
        rx = x + self._ahead * math.cos(heading) - mx
        ry = y + self._ahead * math.sin(heading) - my
        ux = math.cos(mheading)
        uy = math.sin(mheading)
        along = rx * ux + ry * uy
        across = ux * ry - uy * rx
        if along <= 0.0 or abs(across) > self.p.tolerance:
            self._seen_since = None
            return Status.FAILURE
        distance = getattr(bb, keys.DISTANCE)
        if self._seen_since is None:
            self._seen_since = distance
        if distance - self._seen_since >= self.p.confirm_distance:
            self._seen_since = None
            return Status.SUCCESS
        return Status.FAILURE
