"""Turn around: after the goal's laps in one direction, rotate 180 degrees on the start line."""

from __future__ import annotations

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent import port_checks
from bt_linebot.agent.behaviours.base import FAILURE, SUCCESS, port, PortInformation, Status
from bt_linebot.agent.behaviours.rotate_in_place import RotateInPlace


class TurnAround(RotateInPlace):
    """Rotate in place by ``angle`` degrees (odometry) once the laps before a turn are counted.

    ``laps_before_turn`` comes from the challenge's goal (the tree's input mapping): the lap counts
    at which to turn, in order (``"2"``: after the second lap; ``"1;3"``: after the first and the
    third; ``""``: never; ``"0"``: right at the start). The n-th turn is due once
    ``/mission/laps`` reaches the n-th count and ``/mission/turned`` is n - 1. The rotation itself is
    :class:`RotateInPlace`'s. When done it counts the turn in
    ``/mission/turned`` and succeeds; it fails whenever no turn is due.
    """

    INPUT_PORTS: dict[str, PortInformation] = {
        "laps_before_turn": port(
            list[int], [], "Lap counts after which to turn around, in order (empty: never).", low=0, high=1000
        ),
        "angle": port(
            float, 180.0, "Rotation in degrees, counter-clockwise positive.", low=-720.0, high=720.0
        ),
        "speed": port(float, 60.0, "Motor command magnitude while rotating.", low=0.0, high=100.0),
    }
    READS = (keys.LAPS, *RotateInPlace.READS)
    WRITES = (*RotateInPlace.WRITES, keys.TURNED)
    PORT_CHECKS = (port_checks.laps_in_order,)

    def step(self) -> Status:
        """Rotate while a turn is due; count the turn once the rotation is done."""
        turned = self.read(keys.TURNED)
        plan = self.p.laps_before_turn
        if turned >= len(plan) or self.read(keys.LAPS) < plan[turned]:
            return FAILURE
        status = super().step()
        if status is SUCCESS:
            self.write(keys.TURNED, turned + 1)
        return status
