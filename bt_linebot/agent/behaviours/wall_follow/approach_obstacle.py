"""Approach: confirm an obstacle is close ahead, and remember where it was met and how the line bent."""

from __future__ import annotations

import math
from collections import deque

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import LinebotBehaviour, PortInformation, Status, port

_SAMPLE_SPACING = 0.01
"""Travel (m) between two samples of the heading history: fine enough for a 10 cm window."""
_MAX_STEP_RATE = 15.0
"""Heading change per metre (rad/m) between two samples beyond which the robot was not following a
line (a rotation on the spot, a turn-around): the history before it says nothing of the line."""


def _wrap(angle: float) -> float:
    """The angle in [-pi, pi)."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


class ApproachObstacle(LinebotBehaviour):
    """Enter obstacle mode when the front range stays at or under ``close_range`` for ``confirm_time``.

    Until then line following carries on (at half speed, from the slow-down): this node fails
    while nothing is close. Once something is close the robot stops and confirms over several
    readings (the ranger is noisy); a reading that is not close again drops back to line
    following (the paper: "or it was a false positive"). On confirmation it remembers the odometry
    pose (``/obstacle/met_at``) — the line it must come back to — and the curvature of the path it
    followed over the last ``curvature_window`` metres (``/obstacle/curvature``), so that the line
    beyond an obstacle on a curve is looked for on that curve, not on the tangent; then succeeds.
    While failing it samples the odometry heading every centimetre of travel for that estimate.
    """

    INPUT_PORTS: dict[str, PortInformation] = {
        "close_range": port(int, 11, "Front range (cm) at which the obstacle is close.", low=0, high=500),
        "confirm_time": port(float, 0.03, "Time (s) the obstacle must stay close.", low=0.0, high=10.0),
        "curvature_window": port(
            float,
            0.12,
            "Travel (m) before the meeting point over which the line's curvature is measured.",
            low=0.02,
            high=1.0,
        ),
        "max_curvature": port(
            float, 8.0, "Largest curvature (1/m) believed: a tighter bend is a wiggle.", low=0.0, high=100.0
        ),
    }
    READS = (keys.RANGES, keys.TIME, keys.POSE, keys.DISTANCE)
    WRITES = (
        keys.COMMAND,
        keys.OBSTACLE_MET,
        keys.OBSTACLE_CURVATURE,
        keys.OBSTACLE_ACTIVE,
        keys.OBSTACLE_CORNERS,
        keys.OBSTACLE_WALL_SEEN,
    )

    def reset_state(self) -> None:
        """Nothing close yet, no heading history."""
        self._close_since: float | None = None
        # (distance, unwrapped heading) samples; long enough for the largest window allowed.
        self._history: deque[tuple[float, float]] = deque(maxlen=int(1.0 / _SAMPLE_SPACING) + 2)

    def initialise(self) -> None:
        """A new activation confirms afresh (the heading history is kept: it is ticked every period)."""
        self._close_since = None

    def _sample(self, distance: float, heading: float) -> None:
        """Add a heading sample once the robot has moved on a centimetre; drop a broken history."""
        history = self._history
        if not history:
            history.append((distance, heading))
            return
        last_distance, last_heading = history[-1]
        travelled = distance - last_distance
        turned = _wrap(heading - last_heading)
        if (
            travelled < 0.0
            or travelled > 5.0 * _SAMPLE_SPACING
            or abs(turned) > _MAX_STEP_RATE * max(travelled, _SAMPLE_SPACING)
        ):
            # Not ticked for a while (another behaviour drove), backing, or turning on the spot.
            history.clear()
            history.append((distance, heading))
            return
        if travelled >= _SAMPLE_SPACING:
            history.append((distance, last_heading + turned))

    def curvature(self) -> float:
        """The curvature (1/m) of the path over the last ``curvature_window`` metres; 0 if too short."""
        history = self._history
        if len(history) < 2:
            return 0.0
        end_distance, end_heading = history[-1]
        start_distance, start_heading = history[-1]
        for sample in reversed(history):
            start_distance, start_heading = sample
            if end_distance - start_distance >= self.p.curvature_window:
                break
        span = end_distance - start_distance
        if span < 0.5 * self.p.curvature_window:
            return 0.0
        limit = self.p.max_curvature
        return max(-limit, min(limit, (end_heading - start_heading) / span))

    def step(self) -> Status:
        """Confirm the obstacle or let line following carry on."""
        pose = self.read(keys.POSE)
        if self._close_since is None:
            self._sample(self.read(keys.DISTANCE), pose[2])
        if self.read(keys.RANGES)[1] > self.p.close_range:
            self._close_since = None
            return Status.FAILURE
        now = self.read(keys.TIME)
        if self._close_since is None:
            self._close_since = now
        self.write(keys.COMMAND, (0.0, 0.0))
        if now - self._close_since + 1e-9 < self.p.confirm_time:
            return Status.RUNNING
        self.write(keys.OBSTACLE_MET, pose)
        self.write(keys.OBSTACLE_CURVATURE, self.curvature())
        self.write(keys.OBSTACLE_ACTIVE, True)
        self.write(keys.OBSTACLE_CORNERS, 0)
        self.write(keys.OBSTACLE_WALL_SEEN, False)
        # Going round the obstacle breaks the history; the next approach measures afresh.
        self._history.clear()
        return Status.SUCCESS
