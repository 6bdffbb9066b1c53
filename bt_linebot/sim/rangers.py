"""The three infrared rangers: distance in whole cm from the body's edge to the first obstacle.

Each ranger casts a segment of ``ranger_max`` from the body's edge along its angle (pymunk's
``segment_query_first`` through :meth:`ObstacleField.cast`), only when the obstacle grid says an
obstacle is within reach of the robot; otherwise every ranger reads its maximum without a cast.
Noise is additive (one normal per ranger, drawn by the simulation's generator) and the reading is
clipped to ``ranger_min..ranger_max``. A broken ranger (a scenario's ``faults``) then reports what
:meth:`bt_linebot.sim.faults.FaultSchedule.ranges` says it would.
"""

from __future__ import annotations

import math

from bt_linebot.robot.config import RobotConfig
from bt_linebot.sim.faults import FaultSchedule
from bt_linebot.sim.obstacles import NEAR_RANGER, ObstacleField


class Rangers:
    """The three rangers of one robot in one obstacle field.

    Args:
        config: The robot (body radius, ranger angles and limits).
        field: The world's obstacles.
        faults: The simulation's broken devices, if any (only its ranger faults act here).
    """

    def __init__(
        self, config: RobotConfig, field: ObstacleField, faults: FaultSchedule | None = None
    ) -> None:
        self.field = field
        self.faults = faults
        self._body_radius = float(config.body_radius)
        self._min_cm = round(config.ranger_min * 100)
        self._max_cm = round(config.ranger_max * 100)
        self._reach = float(config.ranger_max)
        self._dirs = tuple(
            (math.cos(math.radians(a)), math.sin(math.radians(a))) for a in config.ranger_angles
        )
        if len(self._dirs) != 3:
            raise ValueError("the robot has three rangers")
        self.nothing = (self._max_cm, self._max_cm, self._max_cm)
        """The reading with no obstacle within reach."""

    def read(
        self, x: float, y: float, c: float, s: float, normals: list[float], t: float = 0.0
    ) -> tuple[int, int, int]:
        """The readings at (x, y) heading (cos c, sin s) and sim time *t*; ``normals[4:7]`` are this
        step's ranger noise."""
        faults = self.faults
        ranges = self._cast(x, y, c, s, normals)
        return ranges if faults is None else faults.ranges(t, ranges)

    def _cast(self, x: float, y: float, c: float, s: float, normals: list[float]) -> tuple[int, int, int]:
        """The healthy rangers' readings."""
        field = self.field
        if not field.grid or not field.flags(x, y) & NEAR_RANGER:
            return self.nothing
        r = self._body_radius
        reach = self._reach
        min_cm = self._min_cm
        max_cm = self._max_cm
        cast = field.cast
        out = []
        for k, (ca, sa) in enumerate(self._dirs):
            dx = c * ca - s * sa
            dy = s * ca + c * sa
            x0 = x + r * dx
            y0 = y + r * dy
            alpha = cast(x0, y0, x0 + reach * dx, y0 + reach * dy)
            if alpha >= 1.0:
                out.append(max_cm)
                continue
            cm = round((alpha * reach + normals[4 + k]) * 100.0)
            out.append(min_cm if cm < min_cm else (max_cm if cm > max_cm else cm))
        return out[0], out[1], out[2]
