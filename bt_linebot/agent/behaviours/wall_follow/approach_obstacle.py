"""Approach: confirm an obstacle is close ahead, and remember where it was met and how the line bent."""

from __future__ import annotations

import math

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import LinebotBehaviour, PortInformation, Status, port
from bt_linebot.agent.behaviours.heading_history import HeadingHistory
from bt_linebot.agent.behaviours.wall_follow.ranger_memory import RangerMemory, off_arc

_SAMPLE_SPACING = 0.01
"""Travel (m) between two samples of the heading history: fine enough for a 10 cm window."""
_MAX_STEP_RATE = 15.0
"""Heading change per metre (rad/m) between two samples beyond which the robot was not following a
line (a rotation on the spot, a turn-around): the history before it says nothing of the line."""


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

    The front ranger is one ray from the middle of the body: in a curve, a small obstacle on the
    line ahead stays beside it until the body is about to touch it (a circle of radius 6 cm on an
    arc of radius 0.3 m, seen at the front ranger's minimum, 2 cm from the body, or never before the
    body's side meets it), while the side ranger on the inside of the curve reads it at 8-12 cm for
    a good part of a second before its ray slides off it. So with ``side_range`` set (0: the front
    ranger alone, as in the paper), a side ranger at or under it counts as close too when the point
    its ray meets lies in the band the body sweeps (within ``side_margin``) if the robot goes on
    along the arc it is following (the curvature measured): on a straight, or curving away, that
    point passes beside the body. The rotation off the line is on the spot, which a round body can
    always do, and the wall follower finds the obstacle on its left.

    Seen that late, the obstacle may be under the front ranger's minimum reading (8 cm) once the
    robot has stopped, a centimetre from the body: the wall follower, losing a small circle at once,
    drove on into it. With ``clearance`` set, a front reading under it after confirmation backs the
    robot away along its heading (the way it came) until the front reads ``clearance`` or it has
    backed ``max_back`` metres, then succeeds.

    A ray may also slide off a small circle before it is close: on an S-bend the front ranger
    reads one at 15 cm while the robot swings away from it, and turning back the body drives into
    it; on a tight curve the inside ranger reads one at 11-13 cm, then the ray passes it. With
    ``memory_range`` set (0: never), the points the rays met at ranges in (``memory_close``,
    ``memory_range``] are kept in the odometry frame for ``memory_travel`` metres, and one that
    has come within ``memory_close`` of the body's edge, lying ahead in the band the body sweeps
    along the arc it follows, counts as close as well.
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
        "clearance": port(
            int,
            0,
            "Front range (cm) to back away to, once confirmed, from a nearer obstacle (0: never).",
            low=0,
            high=500,
        ),
        "max_back": port(float, 0.05, "Travel (m) to back away at most.", low=0.0, high=0.5),
        "back_speed": port(float, 30.0, "Motor command while backing away.", low=0.0, high=100.0),
        "side_range": port(
            int,
            0,
            "Side range (cm) at which an obstacle on the inside of a curve is close (0: never).",
            low=0,
            high=500,
        ),
        "side_margin": port(
            float,
            0.02,
            "Clearance (m) beyond the body's swept band within which a side reading counts.",
            low=0.0,
            high=0.5,
        ),
        "memory_range": port(
            int,
            0,
            "Range (cm) under which the points the rangers' rays meet are remembered (0: never).",
            low=0,
            high=500,
        ),
        "memory_close": port(
            int,
            5,
            "Distance (cm) from the body's edge at which a remembered point in the swept band is close.",
            low=0,
            high=500,
        ),
        "memory_travel": port(
            float, 0.4, "Travel (m) after which a remembered point is forgotten.", low=0.0, high=2.0
        ),
    }
    READS = (keys.RANGES, keys.TIME, keys.POSE, keys.DISTANCE, keys.ROBOT, keys.LINE)
    WRITES = (
        keys.COMMAND,
        keys.OBSTACLE_MET,
        keys.OBSTACLE_CURVATURE,
        keys.OBSTACLE_ACTIVE,
        keys.OBSTACLE_CORNERS,
        keys.OBSTACLE_WALL_SEEN,
    )

    def configure(self) -> None:
        """The body and the side rangers' mounting."""
        robot = self.read(keys.ROBOT)
        self._body_radius = robot.body_radius
        self._side_angles = (math.radians(robot.ranger_angles[0]), math.radians(robot.ranger_angles[2]))
        self._memory = (
            RangerMemory(
                robot.body_radius,
                tuple(math.radians(a) for a in robot.ranger_angles),
                near=self.p.memory_close,
                far=self.p.memory_range,
                travel=self.p.memory_travel,
            )
            if self.p.memory_range > 0
            else None
        )

    def reset_state(self) -> None:
        """Nothing close yet, no heading history."""
        self._close_since: float | None = None
        # (distance, unwrapped heading) samples; long enough for the largest window allowed.
        self._history = HeadingHistory(maxlen=int(1.0 / _SAMPLE_SPACING) + 2)
        self.initialise()

    def initialise(self) -> None:
        """A new activation confirms afresh (the heading history is kept: it is ticked every period)."""
        self._close_since = None
        self._backing_from: tuple[float, float, float] | None = None
        self._met: tuple[tuple[float, float, float], float] = ((0.0, 0.0, 0.0), 0.0)

    def _sample(self, distance: float, heading: float) -> None:
        """Add a heading sample once the robot has moved on a centimetre; drop a broken history."""
        history = self._history
        if history.last is None:
            history.add(distance, heading)
            return
        travelled = distance - history.last[0]
        turned = history.turn_to(heading)
        if (
            travelled < 0.0
            or travelled > 5.0 * _SAMPLE_SPACING
            or abs(turned) > _MAX_STEP_RATE * max(travelled, _SAMPLE_SPACING)
        ):
            # Not ticked for a while (another behaviour drove), backing, or turning on the spot.
            history.clear()
            history.add(distance, heading)
            return
        if travelled >= _SAMPLE_SPACING:
            history.add(distance, heading)

    def curvature(self) -> float:
        """The curvature (1/m) of the path over the last ``curvature_window`` metres; 0 if too short."""
        turned, span = self._history.turn_over(self.p.curvature_window)
        if span < 0.5 * self.p.curvature_window:
            return 0.0
        limit = self.p.max_curvature
        return max(-limit, min(limit, turned / span))

    def _is_close(self, ranges: tuple[int, int, int]) -> bool:
        """Whether the front ranger, or a side ranger on the inside of the curve, reads an obstacle close."""
        left, front, right = ranges
        if front <= self.p.close_range:
            return True
        side = self.p.side_range
        if left > side and right > side:
            return False
        # Only now (rarely: an obstacle beside the body) is the curvature worth measuring.
        curvature = self.curvature()
        return (left <= side and self._swept(left, self._side_angles[0], curvature)) or (
            right <= side and self._swept(right, self._side_angles[1], curvature)
        )

    def _remembered_close(self, pose: tuple[float, float, float]) -> bool:
        """Whether a point a ray met a moment ago is now within ``memory_close`` of the body, ahead."""
        if not self._memory:  # None, or nothing remembered (nearly always: no obstacle near)
            return False
        if True not in self.read(keys.LINE):
            # The line lost (a gap crossed, a recovery turn): the arc measured is not where the body
            # goes, and a stop here is met where the line beyond cannot be found from.
            return False
        # No margin: a point the rays met a moment ago is not seen now, and one the body would only
        # pass close to is better passed than gone round from so near.
        nearest = self._memory.nearest_swept(pose, self.curvature(), self._body_radius)
        return nearest is not None and nearest <= 0.01 * self.p.memory_close

    def _swept(self, reading: int, angle: float, curvature: float) -> bool:
        """Whether the point a side ranger's ray meets lies in the band the body sweeps along the arc."""
        reach = self._body_radius + 0.01 * reading
        x, y = reach * math.cos(angle), reach * math.sin(angle)
        return off_arc(x, y, curvature) < self._body_radius + self.p.side_margin

    def step(self) -> Status:
        """Confirm the obstacle or let line following carry on."""
        pose = self.read(keys.POSE)
        if self._backing_from is not None:
            return self._back_away(pose)
        ranges = self.read(keys.RANGES)
        if self._close_since is None:
            distance = self.read(keys.DISTANCE)
            self._sample(distance, pose[2])
            if self._memory is not None:
                self._memory.add(pose, distance, ranges)
        if not (self._is_close(ranges) or self._remembered_close(pose)):
            self._close_since = None
            return Status.FAILURE
        now = self.read(keys.TIME)
        if self._close_since is None:
            self._close_since = now
        self.write(keys.COMMAND, (0.0, 0.0))
        if now - self._close_since + 1e-9 < self.p.confirm_time:
            return Status.RUNNING
        self._met = (pose, self.curvature())
        if self.read(keys.RANGES)[1] < self.p.clearance:
            self._backing_from = pose
            return self._back_away(pose)
        return self._confirmed()

    def _back_away(self, pose: tuple[float, float, float]) -> Status:
        """Reverse along the heading until the front reads ``clearance`` (or ``max_back`` is backed)."""
        start = self._backing_from
        assert start is not None
        backed = math.hypot(pose[0] - start[0], pose[1] - start[1])
        if self.read(keys.RANGES)[1] >= self.p.clearance or backed >= self.p.max_back:
            self._backing_from = None
            return self._confirmed()
        speed = self.p.back_speed
        self.write(keys.COMMAND, (-speed, -speed))
        return Status.RUNNING

    def _confirmed(self) -> Status:
        """Remember where the obstacle was met and hand over to going round it."""
        pose, curvature = self._met
        self.write(keys.COMMAND, (0.0, 0.0))
        self.write(keys.OBSTACLE_MET, pose)
        self.write(keys.OBSTACLE_CURVATURE, curvature)
        self.write(keys.OBSTACLE_ACTIVE, True)
        self.write(keys.OBSTACLE_CORNERS, 0)
        self.write(keys.OBSTACLE_WALL_SEEN, False)
        # Going round the obstacle breaks the history; the next approach measures afresh.
        self._history.clear()
        if self._memory is not None:
            self._memory.clear()
        return Status.SUCCESS
