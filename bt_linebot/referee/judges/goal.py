"""The goal's ordered steps (``goal<N>_<kind>``): laps, turn-arounds and a stop on the start line.

A ``laps`` step counts laps only in its direction (the starting one, flipped by each ``turn_around``
step); a ``turn_around`` step is completed by the referee's next reversal; ``stop_at_start`` by a rest
of ``rest_time`` within ``stop_tolerance`` of the start line.
"""

from __future__ import annotations

from collections.abc import Sequence

import shapely

from bt_linebot.referee.config import DIRECTION_NAMES, RefereeConfig, plural
from bt_linebot.referee.criteria import Criterion, Event, make_event
from bt_linebot.referee.judges.step import Step
from bt_linebot.scenario.world import GoalStep, World


class GoalJudge:
    """Follows the goal's steps in order; ``complete`` once the last is done.

    Args:
        world: The compiled scenario (goal, start line).
        config: Thresholds.
        direction: The direction of travel at the start.
    """

    def __init__(self, world: World, config: RefereeConfig, direction: int) -> None:
        self.goal: Sequence[GoalStep] = world.challenge.goal
        self._start_line = world.start_line
        shapely.prepare(self._start_line)
        self._stop_tolerance = config.stop_tolerance
        self._rest_speed = config.rest_speed
        self._rest_time = config.rest_time
        n = len(self.goal)
        self.step = 0
        self._laps = 0
        self._events: list[list[Event]] = [[] for _ in range(n)]
        self._passed = [False] * n
        self._actual = ["not reached"] * n
        self._done_time: list[float | None] = [None] * n
        self.goal_time: float | None = None if n else 0.0
        # The direction each step asks for: the starting direction, flipped by each turn_around.
        self._direction: list[int] = []
        wanted = direction
        for step in self.goal:
            self._direction.append(wanted)
            if step.kind == "turn_around":
                wanted = -wanted
        self._rest_since: float | None = None
        self._rest_judged = False

    @property
    def complete(self) -> bool:
        """Every step is done."""
        return self.goal_time is not None

    def current(self) -> str | None:
        """The current step's kind (None once the goal is complete)."""
        return self.goal[self.step].kind if self.step < len(self.goal) else None

    def step_name(self, i: int) -> str:
        """The criterion name of goal step *i* (``goal2_turn_around``)."""
        return f"goal{i + 1}_{self.goal[i].kind}"

    def start_line_distance(self, x: float, y: float) -> float:
        """Distance from (x, y) to the start-line bar (0 on it)."""
        return float(shapely.distance(self._start_line, shapely.Point(x, y)))

    def _advance(self, time: float) -> None:
        self._passed[self.step] = True
        self._done_time[self.step] = time
        self.step += 1
        self._laps = 0
        if self.step >= len(self.goal):
            self.goal_time = time

    # ------------------------------------------------------------------ what the referee reports
    def reversal(self, time: float, turn_time: float, x: float, y: float, new: int) -> str | None:
        """The direction of travel reversed (turning at *turn_time*): the step's name if it asked for it."""
        step = self.step
        if self.current() != "turn_around":
            return None
        what = f"turned around: now travelling {DIRECTION_NAMES[new]}"
        self._events[step].append(make_event(turn_time, x, y, what))
        self._actual[step] = f"turned around at {turn_time:.2f} s"
        self._advance(time)
        return self.step_name(step)

    def lap(self, time: float, x: float, y: float, number: int, direction: int, lap_time: float) -> None:
        """Lap *number* was completed travelling *direction*."""
        kind = self.current()
        if kind is None:
            return
        step = self.step
        name = DIRECTION_NAMES[direction]
        if kind == "laps" and direction == self._direction[step]:
            self._laps += 1
            self._events[step].append(make_event(time, x, y, f"lap {number} ({name}) in {lap_time:.2f} s"))
            if self._laps >= self.goal[step].count:
                self._advance(time)
        elif kind == "laps":
            self._events[step].append(
                make_event(
                    time,
                    x,
                    y,
                    f"lap {number} ({name}) does not count: the step asks for "
                    f"{DIRECTION_NAMES[self._direction[step]]} laps",
                )
            )
        else:
            self._events[step].append(
                make_event(time, x, y, f"lap {number} ({name}) while waiting to {kind}")
            )

    def update(self, step: Step) -> str | None:
        """Judge a stop after a rest of ``rest_time``; 'goal complete' when that completes the goal."""
        time = step.time
        if step.speed < self._rest_speed:
            if self._rest_since is None:
                self._rest_since = time
            elif not self._rest_judged and time - self._rest_since >= self._rest_time - 1e-9:
                self._rest(time, step.x, step.y)
                if self.complete:
                    return "goal complete"
        else:
            self._rest_since = None
            self._rest_judged = False
        return None

    def _rest(self, time: float, x: float, y: float) -> None:
        self._rest_judged = True
        if self.current() != "stop_at_start":
            return
        error = self.start_line_distance(x, y)
        step = self.step
        self._actual[step] = f"at rest {error:.3f} m from the start line"
        if error <= self._stop_tolerance:
            self._events[step].append(make_event(time, x, y, f"stopped {error:.3f} m from the start line"))
            self._advance(time)
        else:
            self._events[step].append(
                make_event(time, x, y, f"at rest {error:.3f} m from the start line (too far)")
            )

    # ------------------------------------------------------------------ records
    def criteria(self) -> list[Criterion]:
        """One record per goal step, in order."""
        records = []
        for i, step in enumerate(self.goal):
            name = self.step_name(i)
            if step.kind == "laps":
                expected = f"{plural(step.count, 'lap')} travelling {DIRECTION_NAMES[self._direction[i]]}"
                done_time = self._done_time[i]
                if done_time is not None:
                    actual = f"{plural(step.count, 'lap')} done at {done_time:.2f} s"
                elif i == self.step:
                    actual = f"{self._laps} of {step.count}"
                else:
                    actual = "not reached"
            elif step.kind == "turn_around":
                expected = "reverse the direction of travel"
                actual = (
                    self._actual[i]
                    if self._passed[i]
                    else ("did not turn around" if i == self.step else "not reached")
                )
            else:
                expected = f"at rest within {self._stop_tolerance:.2f} m of the start line"
                if self._passed[i] or (i == self.step and self._actual[i] != "not reached"):
                    actual = self._actual[i]
                elif i == self.step:
                    actual = "did not stop near the start line"
                else:
                    actual = "not reached"
            records.append(Criterion(name, expected, actual, self._passed[i], list(self._events[i])))
        return records
