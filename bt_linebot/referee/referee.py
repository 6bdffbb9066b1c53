"""The referee: judges a run from ground truth, step by step, the way a competition judge would.

Each control step the runner hands the referee the sim time, the robot's true pose, its ground speed
and its contacts with obstacles. From those the referee keeps:

* the robot's progress along the path: the arc length s of its projection (local, so it stays on the
  right pass at a cross) unwrapped into a continuous coordinate ``u`` (it grows by one path length per
  forward lap and shrinks going the other way);
* the direction of travel, which reverses when ``u`` has moved back by ``reversal_distance`` from
  its extreme in the current direction (so wobbling on the line is not a turn-around). While the
  robot is going around an obstacle (off the line, near the obstacle) its projection says little
  about where it is headed — inside a curve it can run backward, and at a curve's centre jump — so
  neither the extreme nor a reversal is judged there; both resume when it is back on the line or
  away from the obstacle;
* laps: a lap is completed when the robot reaches the start line in the current direction; the body's
  front reaching it counts, i.e. the centre within ``lap_tolerance``, because an agent sees the start
  line with sensors ahead of its axle and may stop or turn there. A lap counts toward a ``laps`` step
  only in that step's direction: the direction at the start, flipped by each ``turn_around`` step;
* the ordered goal steps, collisions (one per contact episode), reversals the goal did not ask for,
  leaving the track, stalls and the time limit, each as a
  :class:`~bt_linebot.referee.criteria.Criterion` record.

The run is over (``done``) when the goal is complete, when a failure is final (a reversal the goal
did not ask for, off the track for too long, no progress for too long, the time limit), and the
verdict is derived from the records.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import shapely

from bt_linebot.pose import Pose
from bt_linebot.referee.criteria import Criterion, Event, make_event, verdict
from bt_linebot.referee.progress import ProgressTracker
from bt_linebot.scenario.geometry import pose_at
from bt_linebot.scenario.world import World
from bt_linebot.sim.obstacles import Contact

FORWARD = 1
BACKWARD = -1
DIRECTION_NAMES = {FORWARD: "forward", BACKWARD: "backward"}


@dataclass(frozen=True)
class RefereeConfig:
    """The referee's thresholds (metres, seconds, m/s).

    Attributes:
        lap_tolerance: A lap counts when the robot centre is this close to the start line (its body's
            front has reached it).
        turn_margin: After a turn-around, the next lap ends at the first start-line passage at least
            this fraction of a lap away (turning around on the start line is not a lap).
        reversal_distance: How far the robot must travel back along the path for its direction of
            travel to count as reversed (not judged while going around an obstacle: off the line,
            i.e. farther than ``on_line_distance``, and within ``obstacle_clearance`` of one).
        rest_speed: Below this speed (of the faster wheel over the ground) the robot is at rest.
        rest_time: It must stay at rest this long for a stop to count.
        stop_tolerance: A stop is on the start line when the centre is within this of the line.
        on_line_distance: The centre within this of the centre line counts as on the line (for the
            cross-track error and the time off the line).
        off_track_distance: The centre farther than this from the centre line is off the track.
        off_track_time: Off the track for longer than this (while not near an obstacle) fails the run.
        obstacle_clearance: Within this distance of an obstacle, being off the track is going around it.
        no_progress_time: No progress along the path for longer than this fails the run.
        progress_step: Progress means getting this much farther along the path than before.
        contact_gap: Contacts with one obstacle less than this apart belong to one collision.
    """

    lap_tolerance: float = 0.10
    turn_margin: float = 0.5
    reversal_distance: float = 0.15
    rest_speed: float = 0.01
    rest_time: float = 0.5
    stop_tolerance: float = 0.10
    on_line_distance: float = 0.05
    off_track_distance: float = 0.25
    off_track_time: float = 3.0
    obstacle_clearance: float = 0.45
    no_progress_time: float = 15.0
    progress_step: float = 0.05
    contact_gap: float = 0.2


def _plural(n: int, word: str) -> str:
    return f"{n} {word}" if n == 1 else f"{n} {word}s"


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
        shapely.prepare(world.start_line)

        self.time = 0.0
        self.done = False
        self.end_reason = ""
        self._x = float(start.x)
        self._y = float(start.y)
        self._s = self._tracker.s
        self.u = self._tracker.s
        # A robot placed facing against the path travels backward from the start.
        tangent = pose_at(world, self.u).heading
        self.direction = FORWARD if math.cos(start.heading - tangent) >= 0.0 else BACKWARD
        self._extreme = self.direction * self.u
        self._extreme_t = 0.0
        self._extreme_xy = (self._x, self._y)
        self._boundary = self._first_boundary(self.u, self.direction, cfg.lap_tolerance)
        self._lap_ref_time = 0.0
        self._reversals = 0
        # A reversal the goal did not ask for: the failure record (final).
        self._direction_failed = False
        self._direction_actual = ""
        self._direction_events: list[Event] = []
        # Where the goal asked for the reversals that happened: (goal step name, turning time).
        self._requested_turns: list[tuple[str, float]] = []

        # Goal steps.
        self._step = 0
        self._step_laps = 0
        self._step_events: list[list[Event]] = [[] for _ in self.goal]
        self._step_passed = [False] * len(self.goal)
        self._step_actual = ["not reached"] * len(self.goal)
        self._step_done_time: list[float | None] = [None] * len(self.goal)
        self.goal_time: float | None = None if self.goal else 0.0
        # The direction each step asks for: the starting direction, flipped by each turn_around.
        self._step_direction: list[int] = []
        wanted = self.direction
        for step in self.goal:
            self._step_direction.append(wanted)
            if step.kind == "turn_around":
                wanted = -wanted

        # Laps.
        self.lap_times: list[float] = []
        self.lap_directions: list[str] = []

        # Metrics.
        self.distance = 0.0
        self._on_line_steps = 0
        self._sq_error = 0.0
        self._max_error = 0.0
        self.time_off_line = 0.0

        # Progress.
        self._progress_mark = self.direction * self.u
        self._progress_time = 0.0
        self._longest_stall = 0.0
        self._progress_events: list[Event] = []
        self._progress_failed = False

        # Off track.
        self._off_since: float | None = None
        self._off_xy = (0.0, 0.0)
        self._max_off = 0.0
        self._track_events: list[Event] = []
        self._track_failed = False

        # Collisions.
        self._last_contact: dict[int, float] = {}
        self.collisions = 0
        self._collision_events: list[Event] = []

        # Rest.
        self._rest_since: float | None = None
        self._rest_judged = False

        # Time limit.
        self._time_events: list[Event] = []
        self._time_failed = False
        if not self.goal:
            self._finish(0.0, "goal complete")

    # ------------------------------------------------------------------ laps geometry
    def _first_boundary(self, u: float, direction: int, margin: float) -> float:
        """The first start-line passage (a multiple of the length) at least *margin* ahead of *u*."""
        if not self.closed:
            return self.length if direction == FORWARD else 0.0
        if direction == FORWARD:
            return self.length * math.floor((u + margin) / self.length + 1.0)
        return self.length * math.ceil((u - margin) / self.length - 1.0)

    def start_line_distance(self, x: float, y: float) -> float:
        """Distance from (x, y) to the start-line bar (0 on it)."""
        return float(shapely.distance(self.world.start_line, shapely.Point(x, y)))

    def _near_obstacle(self, x: float, y: float) -> bool:
        """Whether (x, y) is within ``obstacle_clearance`` of an obstacle."""
        area = self._near_area
        return area is not None and bool(shapely.intersects_xy(area, x, y))

    # ------------------------------------------------------------------ the step
    def update(self, time: float, pose: Pose, speed: float, contacts: Sequence[Contact] = ()) -> None:
        """Judge one control step.

        Args:
            time: Sim time at the end of the step.
            pose: The robot's true pose.
            speed: Ground speed of the robot's faster wheel (0 at rest).
            contacts: Contacts with obstacles during the step.
        """
        if self.done:
            return
        cfg = self.config
        x = pose[0]
        y = pose[1]
        dt = time - self.time
        self.time = time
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
        self.u = u
        self.distance += math.hypot(x - self._x, y - self._y)
        self._x = x
        self._y = y

        around = False
        if dist <= cfg.on_line_distance:
            self._on_line_steps += 1
            self._sq_error += dist * dist
            if dist > self._max_error:
                self._max_error = dist
        else:
            self.time_off_line += dt
            around = self._near_obstacle(x, y)

        direction = self.direction
        v = direction * u
        # Off the line going around an obstacle, the projection is no guide to the direction of
        # travel (it may run back along a curve's inside), so the direction is judged on either side.
        if not around:
            if v > self._extreme:
                self._extreme = v
                self._extreme_t = time
                self._extreme_xy = (x, y)
            elif self._extreme - v > cfg.reversal_distance:
                self._reverse(time)
                if self._direction_failed:
                    return
                direction = self.direction
                v = direction * u

        if v >= self._progress_mark + cfg.progress_step:
            self._progress_mark = v
            self._progress_time = time
        else:
            stall = time - self._progress_time
            if stall > self._longest_stall:
                self._longest_stall = stall
            if stall > cfg.no_progress_time:
                self._progress_failed = True
                self._progress_events.append(
                    make_event(time, x, y, f"no progress along the path for {cfg.no_progress_time:g} s")
                )
                self._finish(time, "no progress")
                return

        if direction * (u - self._boundary) >= -cfg.lap_tolerance:
            self._lap(time, x, y)

        if dist > cfg.off_track_distance:
            if around:
                self._off_since = None
            else:
                if dist > self._max_off:
                    self._max_off = dist
                if self._off_since is None:
                    self._off_since = time
                    self._off_xy = (x, y)
                elif time - self._off_since > cfg.off_track_time:
                    self._track_failed = True
                    self._track_events.append(
                        make_event(
                            self._off_since,
                            *self._off_xy,
                            f"left the track: more than {cfg.off_track_distance:g} m from the line "
                            f"for {cfg.off_track_time:g} s",
                        )
                    )
                    self._finish(time, "left the track")
                    return
        else:
            self._off_since = None
            if dist > self._max_off:
                self._max_off = dist

        if contacts:
            self._contacts(time, contacts)

        if speed < cfg.rest_speed:
            if self._rest_since is None:
                self._rest_since = time
            elif not self._rest_judged and time - self._rest_since >= cfg.rest_time - 1e-9:
                self._rest(time, x, y)
        else:
            self._rest_since = None
            self._rest_judged = False

        if not self.done and time >= self.time_limit - 1e-9:
            self._time_failed = True
            self._time_events.append(make_event(time, x, y, f"time limit of {self.time_limit:g} s reached"))
            self._finish(time, "time limit")

    # ------------------------------------------------------------------ happenings
    def _finish(self, time: float, reason: str) -> None:
        self.done = True
        self.end_reason = reason

    def _current(self) -> str | None:
        return self.goal[self._step].kind if self._step < len(self.goal) else None

    def _advance(self, time: float) -> None:
        """The current goal step is complete: move to the next, or finish the run."""
        self._step_passed[self._step] = True
        self._step_done_time[self._step] = time
        self._step += 1
        self._step_laps = 0
        if self._step >= len(self.goal):
            self.goal_time = time
            self._finish(time, "goal complete")

    def _reverse(self, time: float) -> None:
        """The direction of travel has reversed (sustained); the turning point was the extreme.

        It completes the goal's current ``turn_around`` step; anywhere else it is a final failure.
        """
        old = self.direction
        new = -old
        tx, ty = self._extreme_xy
        turn_time = self._extreme_t
        u_turn = old * self._extreme
        self.direction = new
        self._reversals += 1
        self._extreme = new * self.u
        self._extreme_t = time
        self._extreme_xy = (self._x, self._y)
        margin = self.config.turn_margin * self.length
        self._boundary = self._first_boundary(u_turn, new, margin)
        self._lap_ref_time = turn_time
        self._progress_mark = new * self.u
        self._progress_time = time
        what = f"turned around: now travelling {DIRECTION_NAMES[new]}"
        step = self._step
        if self._current() == "turn_around":
            self._step_events[step].append(make_event(turn_time, tx, ty, what))
            self._step_actual[step] = f"turned around at {turn_time:.2f} s"
            self._requested_turns.append((self._step_name(step), turn_time))
            self._advance(time)
            return
        # The goal's current step (laps or a stop; a finished goal has already ended the run) did
        # not ask for this: the robot is heading back the way it came, e.g. on the wrong line after
        # an obstacle. That is final, so every lap a laps step counts is in the step's direction.
        during = f"during {self._step_name(step)}"
        self._direction_failed = True
        self._direction_actual = f"reversed at {turn_time:.2f} s ({tx:.3f}, {ty:.3f}) {during}"
        self._direction_events.append(
            make_event(turn_time, tx, ty, f"{what}, which the goal did not ask for ({during})")
        )
        self._finish(time, "reversed")

    def _lap(self, time: float, x: float, y: float) -> None:
        """The robot has reached the start line in its direction of travel: one lap more."""
        direction = self.direction
        lap_time = time - self._lap_ref_time
        self._lap_ref_time = time
        self._boundary += direction * self.length
        self.lap_times.append(lap_time)
        self.lap_directions.append(DIRECTION_NAMES[direction])
        number = len(self.lap_times)
        kind = self._current()
        if kind is None:
            return
        step = self._step
        if kind == "laps" and direction == self._step_direction[step]:
            self._step_laps += 1
            self._step_events[step].append(
                make_event(time, x, y, f"lap {number} ({DIRECTION_NAMES[direction]}) in {lap_time:.2f} s")
            )
            if self._step_laps >= self.goal[step].count:
                self._advance(time)
        elif kind == "laps":
            self._step_events[step].append(
                make_event(
                    time, x, y,
                    f"lap {number} ({DIRECTION_NAMES[direction]}) does not count: the step asks for "
                    f"{DIRECTION_NAMES[self._step_direction[step]]} laps",
                )
            )
        else:
            self._step_events[step].append(
                make_event(time, x, y, f"lap {number} ({DIRECTION_NAMES[direction]}) while waiting to {kind}")
            )

    def _contacts(self, time: float, contacts: Sequence[Contact]) -> None:
        gap = self.config.contact_gap
        for contact in contacts:
            last = self._last_contact.get(contact.obstacle)
            if last is None or time - last > gap:
                self.collisions += 1
                kind = self.world.obstacles[contact.obstacle].kind
                self._collision_events.append(
                    make_event(time, contact.x, contact.y, f"hit obstacle {contact.obstacle} ({kind})")
                )
            self._last_contact[contact.obstacle] = time

    def _rest(self, time: float, x: float, y: float) -> None:
        """The robot has been at rest for ``rest_time``: judge a stop."""
        self._rest_judged = True
        if self._current() != "stop_at_start":
            return
        error = self.start_line_distance(x, y)
        step = self._step
        self._step_actual[step] = f"at rest {error:.3f} m from the start line"
        if error <= self.config.stop_tolerance:
            self._step_events[step].append(make_event(time, x, y, f"stopped {error:.3f} m from the start line"))
            self._advance(time)
        else:
            self._step_events[step].append(
                make_event(time, x, y, f"at rest {error:.3f} m from the start line (too far)")
            )

    # ------------------------------------------------------------------ records
    def _step_name(self, i: int) -> str:
        """The criterion name of goal step *i* (``goal2_turn_around``)."""
        return f"goal{i + 1}_{self.goal[i].kind}"

    def _goal_criteria(self) -> list[Criterion]:
        records = []
        for i, step in enumerate(self.goal):
            if step.kind == "laps":
                name = f"goal{i + 1}_laps"
                expected = f"{_plural(step.count, 'lap')} travelling {DIRECTION_NAMES[self._step_direction[i]]}"
                done_time = self._step_done_time[i]
                if done_time is not None:
                    actual = f"{_plural(step.count, 'lap')} done at {done_time:.2f} s"
                elif i == self._step:
                    actual = f"{self._step_laps} of {step.count}"
                else:
                    actual = "not reached"
            elif step.kind == "turn_around":
                name = f"goal{i + 1}_turn_around"
                expected = "reverse the direction of travel"
                actual = self._step_actual[i] if self._step_passed[i] else (
                    "did not turn around" if i == self._step else "not reached"
                )
            else:
                name = f"goal{i + 1}_{step.kind}"
                expected = f"at rest within {self.config.stop_tolerance:.2f} m of the start line"
                if self._step_passed[i] or (i == self._step and self._step_actual[i] != "not reached"):
                    actual = self._step_actual[i]
                elif i == self._step:
                    actual = "did not stop near the start line"
                else:
                    actual = "not reached"
            records.append(Criterion(name, expected, actual, self._step_passed[i], list(self._step_events[i])))
        return records

    def criteria(self) -> list[Criterion]:
        """Every criterion's record as of now (goal steps in order, then the rules)."""
        cfg = self.config
        records = self._goal_criteria()
        records.append(self._direction_criterion())
        records.append(
            Criterion(
                "collisions",
                "0 collisions",
                _plural(self.collisions, "collision"),
                self.collisions == 0,
                list(self._collision_events),
            )
        )
        records.append(
            Criterion(
                "stay_on_track",
                f"within {cfg.off_track_distance:g} m of the line, or back within {cfg.off_track_time:g} s "
                "(obstacles excepted)",
                "left the track" if self._track_failed else f"at most {self._max_off:.2f} m off the line",
                not self._track_failed,
                list(self._track_events),
            )
        )
        records.append(
            Criterion(
                "progress",
                f"moves along the path at least every {cfg.no_progress_time:g} s",
                "stalled" if self._progress_failed else f"longest stall {self._longest_stall:.1f} s",
                not self._progress_failed,
                list(self._progress_events),
            )
        )
        if self.goal_time is not None:
            time_actual = f"goal complete at {self.goal_time:.2f} s"
        elif self._time_failed:
            time_actual = f"goal not complete at {self.time_limit:g} s"
        elif self.done:
            time_actual = f"run ended at {self.time:.2f} s ({self.end_reason})"
        else:
            time_actual = f"running at {self.time:.2f} s"
        records.append(
            Criterion(
                "time_limit",
                f"goal complete within {self.time_limit:g} s",
                time_actual,
                not self._time_failed,
                list(self._time_events),
            )
        )
        return records

    def _direction_criterion(self) -> Criterion:
        """Reversals only where the goal says ``turn_around``."""
        if self._direction_failed:
            actual = self._direction_actual
        elif self._requested_turns:
            actual = "reversed only where asked: " + ", ".join(
                f"{name} at {t:.2f} s" for name, t in self._requested_turns
            )
        else:
            actual = f"no reversal (travelling {DIRECTION_NAMES[self.direction]})"
        return Criterion(
            "direction",
            "travel direction changes only where the goal says turn_around",
            actual,
            not self._direction_failed,
            list(self._direction_events),
        )

    @property
    def passed(self) -> bool:
        """The verdict as of now: every criterion passes."""
        return verdict(self.criteria())

    def events(self) -> list[dict[str, object]]:
        """Every criterion's events in time order, each tagged with its criterion's name."""
        tagged = [{**e, "criterion": c.name} for c in self.criteria() for e in c.events]
        return sorted(tagged, key=lambda e: float(e["time"]))  # type: ignore[arg-type]

    def metrics(self) -> dict[str, object]:
        """The run's measurements (SPEC section 2 keys first)."""
        on = self._on_line_steps
        return {
            "sim_time": round(self.time, 3),
            "laps": len(self.lap_times),
            "lap_times": [round(t, 3) for t in self.lap_times],
            "lap_directions": list(self.lap_directions),
            "collisions": self.collisions,
            "distance": round(self.distance, 4),
            "cross_track_error_rms": round(math.sqrt(self._sq_error / on), 5) if on else None,
            "cross_track_error_max": round(self._max_error, 5) if on else None,
            "time_off_line": round(self.time_off_line, 3),
            # None when there is no start line to stop on (`start_line: null`): a distance to nothing.
            "stop_error": round(self.start_line_distance(self._x, self._y), 4) if not self.world.start_line.is_empty
            else None,
            "turnarounds": self._reversals,
            "goal_steps_done": self._step,
            "goal_steps": len(self.goal),
            "end_reason": self.end_reason or "running",
        }
