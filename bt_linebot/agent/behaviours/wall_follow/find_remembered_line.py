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
    corners, so the line the robot just left does not count. Fails otherwise (a condition).
    """

    INPUT_PORTS: ClassVar[dict[str, PortInformation]] = {
        "tolerance": port(float, 0.10, "Largest sideways distance (m) from the remembered line."),
        "min_corners": port(int, 1, "Corners to turn before a line may be accepted."),
    }
    OUTPUT_PORTS: ClassVar[dict[str, PortInformation]] = {}
    PORT_RANGES = {"tolerance": (0.0, None), "min_corners": (0, None)}
    READS = (keys.LINE, keys.POSE, keys.ROBOT, keys.OBSTACLE_MET, keys.OBSTACLE_CORNERS)
    WRITES = ()

    def configure(self) -> None:
        """The bar's offset from the axle."""
        self._ahead = self.read(keys.ROBOT).line_sensor_ahead

    def step(self) -> Status:
        """Check the line under the sensors against the remembered one."""
        bb = self.bb
        if getattr(bb, keys.OBSTACLE_CORNERS) < self.p.min_corners:
            return Status.FAILURE
        if True not in getattr(bb, keys.LINE):
            return Status.FAILURE
        x, y, heading = getattr(bb, keys.POSE)
        mx, my, mheading = getattr(bb, keys.OBSTACLE_MET)
        rx = x + self._ahead * math.cos(heading) - mx
        ry = y + self._ahead * math.sin(heading) - my
        ux = math.cos(mheading)
        uy = math.sin(mheading)
        along = rx * ux + ry * uy
        across = ux * ry - uy * rx
        if along > 0.0 and abs(across) <= self.p.tolerance:
            return Status.SUCCESS
        return Status.FAILURE
