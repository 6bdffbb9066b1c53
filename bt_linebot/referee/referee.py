"""The referee: judges a run from ground truth, step by step, the way a competition judge would.

Each control step the runner hands the referee the sim time, the robot's true pose, its ground speed
and its contacts with obstacles. The referee itself keeps:

* the robot's progress along the path: the arc length s of its projection (local, so it stays on the
  right pass at a cross) unwrapped into a continuous coordinate ``u`` (it grows by one path length per
  forward lap and shrinks going the other way);
* the direction of travel, which reverses when ``u`` has moved back by ``reversal_distance`` from
  its extreme in the current direction (so wobbling on the line is not a turn-around). While the
  robot is going around an obstacle (off the line, near the obstacle) its projection says little
  about where it is headed — inside a curve it can run backward, and at a curve's centre jump — so
  neither the extreme nor a reversal is judged there; both resume when it is back on the line or
  away from the obstacle. A reversal completes the goal's ``turn_around`` step or fails ``direction``.

Then it hands the step to its judges in order (:mod:`bt_linebot.referee.judges`): progress, laps
(:mod:`bt_linebot.referee.laps`, told to the goal), stay on track, collisions, the goal's stop, time
limit. Each keeps its own :class:`~bt_linebot.referee.criteria.Criterion` record. The run is over
(``done``) when the goal is complete or when a failure is final (a reversal the goal did not ask
for, off the track for too long, no progress for too long, the time limit); collisions are not
final. The verdict is derived from the records.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import shapely

from bt_linebot.pose import Pose
from bt_linebot.referee.config import BACKWARD, DIRECTION_NAMES, FORWARD, RefereeConfig
from bt_linebot.referee.criteria import Criterion, verdict
from bt_linebot.referee.judges import (
    CollisionJudge,
    DirectionJudge,
    GoalJudge,
    Judge,
    ProgressJudge,
    Step,
    TimeLimitJudge,
    TrackJudge,
)
from bt_linebot.referee.laps import LapCounter
from bt_linebot.referee.progress import ProgressTracker
from bt_linebot.scenario.world import World
from bt_linebot.sim.obstacles import Contact

_intersects_xy = getattr(shapely, "lib", shapely).intersects_xy
"""shapely's C predicate: ``shapely.intersects_xy`` wraps it with argument handling that costs more than
the test itself on one point (as :mod:`bt_linebot.sim.line_sensors` does for ``contains_xy``)."""

__all__ = ["BACKWARD", "DIRECTION_NAMES", "END_REASON_CRITERION", "FORWARD", "Referee", "RefereeConfig"]

GOAL_COMPLETE = "goal complete"

END_REASON_CRITERION: dict[str, str] = {
    "no progress": "progress",
    "left the track": "stay_on_track",
    "time limit": "time_limit",
    "reversed": "direction",
}
"""The end reasons (``metrics["end_reason"]``) that are failures, and the criterion each one fails."""


class Referee:
    """Judges one run of *world* from ground truth.

    Args:
        world: The compiled scenario (track, start line, obstacles, challenge).
        config: Thresholds; the defaults are the documented rules.
    """

    def __init__(self, world: World, config: RefereeConfig | None = None) -> None:
        self.world = world
        self.config = cfg = config or RefereeConfig()
        self.goal = world.challenge.goal
        self.time_limit = float(world.challenge.time_limit)
        self.length = float(world.length)
        self.closed = bool(world.closed)
        start = world.robot_start
        self._tracker = ProgressTracker(world, start.x, start.y)
        # Where being off the track counts as going around an obstacle: the obstacles grown by the
        # clearance, prepared once (a point test is then about a microsecond).
        self._near_area = (
            shapely.union_all([o.polygon for o in world.obstacles]).buffer(cfg.obstacle_clearance)
            if world.obstacles
            else None
        )
        if self._near_area is not None:
            shapely.prepare(self._near_area)

        self._step = step = Step(float(start.x), float(start.y))
        self._s = self._tracker.s
        self.u = step.u = self._tracker.s
        # A robot placed facing against the path travels backward from the start.
        assert world.index is not None  # World.__post_init__ always builds it
        tangent = world.index.pose_at(self.u).heading
        self.direction = FORWARD if math.cos(start.heading - tangent) >= 0.0 else BACKWARD
        step.v = self.direction * self.u
        self._extreme = step.v
        self._extreme_t = 0.0
        self._extreme_xy = (step.x, step.y)
        self.reversals = 0
        self.distance = 0.0
        self._on_line = cfg.on_line_distance
        self._reversal_distance = cfg.reversal_distance

        self._goal = GoalJudge(world, cfg, self.direction)
        self._direction = DirectionJudge(self.direction)
        self._laps = LapCounter(self.length, self.closed, cfg, self._goal, self.u, self.direction)
        self._track = TrackJudge(cfg)
        self._collisions = CollisionJudge(world, cfg)
        self._progress = ProgressJudge(cfg, step.v)
        self._time = TimeLimitJudge(self.time_limit, step, lambda: self._goal.goal_time)
        # The order a step is judged in: a final failure ends the step (later judges do not see it).
        self._judges: tuple[Judge, ...] = (
            self._progress,
            self._laps,
            self._track,
            self._collisions,
            self._goal,
            self._time,
        )
        self._updates = tuple(judge.update for judge in self._judges)
        self._measure = self._track.measure
        if not self.goal:
            self._finish(GOAL_COMPLETE)

    # ------------------------------------------------------------------ state
    @property
    def time(self) -> float:
        """Sim time of the last judged step."""
        return self._step.time

    @property
    def done(self) -> bool:
        """The run is over."""
        return self._step.done

    @property
    def end_reason(self) -> str:
        """Why the run ended: ``goal complete``, ``reversed``, ``left the track``, ... ('' while running)."""
        return self._step.end_reason

    @property
    def goal_time(self) -> float | None:
        """When the goal was complete (None while it is not)."""
        return self._goal.goal_time

    @property
    def collisions(self) -> int:
        """Collisions so far."""
        return self._collisions.collisions

    @property
    def lap_times(self) -> list[float]:
        """Every lap's time, in order (in either direction)."""
        return self._laps.lap_times

    @property
    def time_off_line(self) -> float:
        """Sim seconds with the centre farther than ``on_line_distance`` from the line."""
        return self._track.time_off_line

    def start_line_distance(self, x: float, y: float) -> float:
        """Distance from (x, y) to the start-line bar (0 on it)."""
        return self._goal.start_line_distance(x, y)

    def _near_obstacle(self, x: float, y: float) -> bool:
        """Whether (x, y) is within ``obstacle_clearance`` of an obstacle."""
        area = self._near_area
        return area is not None and bool(_intersects_xy(area, x, y))

    def _finish(self, reason: str) -> None:
        self._step.done = True
        self._step.end_reason = reason

    # ------------------------------------------------------------------ the step
    def update(self, time: float, pose: Pose, speed: float, contacts: Sequence[Contact] = ()) -> None:
        """Judge one control step.

        Args:
            time: Sim time at the end of the step.
            pose: The robot's true pose.
            speed: Ground speed of the robot's faster wheel (0 at rest).
            contacts: Contacts with obstacles during the step.
        """
        step = self._step
        if step.done:
            return
        x = pose[0]
        y = pose[1]
        step.dt = time - step.time
        step.time = time
        s, dist = self._tracker.update(x, y)
        ds = s - self._s
        if self.closed:
            half = 0.5 * self.length
            if ds > half:
                ds -= self.length
            elif ds < -half:
                ds += self.length
        self._s = s
        u = self.u + ds
        self.u = step.u = u
        self.distance += math.hypot(x - step.x, y - step.y)
        step.x = x
        step.y = y
        step.dist = dist
        step.speed = speed
        step.contacts = contacts
        self._measure(step)
        step.around = around = dist > self._on_line and self._near_obstacle(x, y)

        v = self.direction * u
        step.reversed = False
        # Off the line going around an obstacle, the projection is no guide to the direction of
        # travel (it may run back along a curve's inside), so the direction is judged on either side.
        if not around:
            if v > self._extreme:
                self._extreme = v
                self._extreme_t = time
                self._extreme_xy = (x, y)
            elif self._extreme - v > self._reversal_distance:
                if not self._reverse(time):
                    return
                v = self.direction * u
        step.v = v

        for update in self._updates:
            reason = update(step)
            if reason is not None:
                self._finish(reason)
                if reason != GOAL_COMPLETE:
                    return

    def _reverse(self, time: float) -> bool:
        """The direction of travel has reversed (sustained); the turning point was the extreme.

        It completes the goal's current ``turn_around`` step; anywhere else it is a final failure
        (returns False): the robot is heading back the way it came, e.g. on the wrong line after an
        obstacle.
        """
        step = self._step
        new = -self.direction
        tx, ty = self._extreme_xy
        turn_time = self._extreme_t
        u_turn = self.direction * self._extreme
        self.direction = new
        self.reversals += 1
        self._extreme = new * self.u
        self._extreme_t = time
        self._extreme_xy = (step.x, step.y)
        self._laps.reversed(u_turn, new, turn_time)
        step.reversed = True
        during = self._goal.step_name(self._goal.step) if self._goal.current() is not None else ""
        asked_by = self._goal.reversal(time, turn_time, tx, ty, new)
        if not self._direction.reversal(turn_time, tx, ty, new, asked_by, during):
            self._finish("reversed")
            return False
        if self._goal.complete:
            self._finish(GOAL_COMPLETE)
        return True

    # ------------------------------------------------------------------ records
    def criteria(self) -> list[Criterion]:
        """Every criterion's record as of now (goal steps in order, then the rules)."""
        records = self._goal.criteria()
        for judge in (self._direction, self._collisions, self._track, self._progress, self._time):
            records.extend(judge.criteria())
        return records

    @property
    def passed(self) -> bool:
        """The verdict as of now: every criterion passes."""
        return verdict(self.criteria())

    def events(self) -> list[dict[str, object]]:
        """Every criterion's events in time order, each tagged with its criterion's name."""
        tagged = [(e["time"], {**e, "criterion": c.name}) for c in self.criteria() for e in c.events]
        return [event for _, event in sorted(tagged, key=lambda pair: pair[0])]

    def metrics(self) -> dict[str, object]:
        """The run's measurements (SPEC section 2 keys first)."""
        step = self._step
        return {
            "sim_time": round(step.time, 3),
            "laps": len(self._laps.lap_times),
            "lap_times": [round(t, 3) for t in self._laps.lap_times],
            "lap_directions": list(self._laps.lap_directions),
            "collisions": self.collisions,
            "distance": round(self.distance, 4),
            **self._track.metrics(),
            # None when there is no start line to stop on (`start_line: null`): a distance to nothing.
            "stop_error": round(self.start_line_distance(step.x, step.y), 4)
            if not self.world.start_line.is_empty
            else None,
            "turnarounds": self.reversals,
            "goal_steps_done": self._goal.step,
            "goal_steps": len(self.goal),
            "end_reason": step.end_reason or "running",
        }
