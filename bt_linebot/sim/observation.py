"""What the robot senses in one control period: the only thing an agent ever sees."""

from __future__ import annotations

from typing import NamedTuple


class Observation(NamedTuple):
    """One control period's sensor readings. No pose, no map: ground truth stays with the referee.

    Attributes:
        time: Sim time in seconds.
        line: Five line-sensor bits, leftmost first (weights -3, -1, 0, 1, 3). True = sees paint.
        ranges: The three infrared rangers in whole cm (8..80, 80 = nothing seen), ordered
            left (+45 deg), front (0 deg), right (-45 deg).
        encoders: Cumulative encoder counts of the (left, right) wheels.
    """

    time: float
    line: tuple[bool, bool, bool, bool, bool]
    ranges: tuple[int, int, int]
    encoders: tuple[int, int]
