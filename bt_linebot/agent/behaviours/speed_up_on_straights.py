"""Speed up on straights: run faster where the line has stayed near the centre, slower in curves."""

from __future__ import annotations

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import SUCCESS, LinebotBehaviour, port, PortInformation, Status


class SpeedUpOnStraights(LinebotBehaviour):
    """Multiply ``/motors/speed_scale`` by ``straight_scale`` on straights and ``curve_scale`` elsewhere.

    A straight is when neither outer sensor has seen the line for ``straight_distance`` metres of
    travel (the line stayed under the middle three sensors). Place it after the obstacle slow-down,
    whose scale it multiplies, so a robot slowed for an obstacle stays slow. Always succeeds.
    """

    INPUT_PORTS: dict[str, PortInformation] = {
        "straight_scale": port(float, 1.5, "Speed multiplier on straights.", low=0.0, high=3.0),
        "curve_scale": port(float, 0.9, "Speed multiplier in curves.", low=0.0, high=3.0),
        "straight_distance": port(
            float, 0.30, "Travel (m) without an outer detection that makes a straight.", low=0.0, high=10.0
        ),
    }
    READS = (keys.GROUND_HISTORY, keys.DISTANCE)
    WRITES = (keys.SPEED_SCALE,)
    SERVICE = True

    def step(self) -> Status:
        """Scale the speed for this period."""
        seen = self.read(keys.GROUND_HISTORY).last_seen
        quiet = self.read(keys.DISTANCE) - max(seen[0], seen[4])
        factor = self.p.straight_scale if quiet >= self.p.straight_distance else self.p.curve_scale
        self.write(keys.SPEED_SCALE, self.read(keys.SPEED_SCALE) * factor)
        return SUCCESS
