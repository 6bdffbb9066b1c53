"""Approach: confirm an obstacle is close ahead, and remember where it was met."""

from __future__ import annotations

from typing import ClassVar

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import LinebotBehaviour, PortInformation, Status, port


class ApproachObstacle(LinebotBehaviour):
    """Enter obstacle mode when the front range stays at or under ``close_range`` for ``confirm_time``.

    Until then line following carries on (at half speed, from the slow-down): this node fails
    while nothing is close. Once something is close the robot stops and confirms over several
    readings (the ranger is noisy); a reading that is not close again drops back to line
    following (the paper: "or it was a false positive"). On confirmation it remembers the odometry
    pose (``/obstacle/met_at``) — the line it must come back to — and succeeds.
    """

    INPUT_PORTS: ClassVar[dict[str, PortInformation]] = {
        "close_range": port(int, 11, "Front range (cm) at which the obstacle is close."),
        "confirm_time": port(float, 0.03, "Time (s) the obstacle must stay close."),
    }
    OUTPUT_PORTS: ClassVar[dict[str, PortInformation]] = {}
    PORT_RANGES = {"close_range": (0, None), "confirm_time": (0.0, None)}
    READS = (keys.RANGES, keys.TIME, keys.POSE)
    WRITES = (keys.COMMAND, keys.OBSTACLE_MET, keys.OBSTACLE_ACTIVE, keys.OBSTACLE_CORNERS, keys.OBSTACLE_WALL_SEEN)

    def reset_state(self) -> None:
        """Nothing close yet."""
        self._close_since: float | None = None

    def initialise(self) -> None:
        """A new activation confirms afresh."""
        self._close_since = None

    def step(self) -> Status:
        """Confirm the obstacle or let line following carry on."""
        bb = self.bb
        if getattr(bb, keys.RANGES)[1] > self.p.close_range:
            self._close_since = None
            return Status.FAILURE
        now = getattr(bb, keys.TIME)
        if self._close_since is None:
            self._close_since = now
        setattr(bb, keys.COMMAND, (0.0, 0.0))
        if now - self._close_since + 1e-9 < self.p.confirm_time:
            return Status.RUNNING
        setattr(bb, keys.OBSTACLE_MET, getattr(bb, keys.POSE))
        setattr(bb, keys.OBSTACLE_ACTIVE, True)
        setattr(bb, keys.OBSTACLE_CORNERS, 0)
        setattr(bb, keys.OBSTACLE_WALL_SEEN, False)
        return Status.SUCCESS
