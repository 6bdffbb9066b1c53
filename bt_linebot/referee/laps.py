"""Laps: passages of the start line in the direction of travel, along the unwrapped path coordinate.

A lap is completed when the robot's centre comes within ``lap_tolerance`` of the next start-line
passage ahead (the body's front has reached it: an agent sees the start line with sensors ahead of
its axle and may stop or turn there). After a turn-around the next lap ends at the first passage at
least ``turn_margin`` of a lap away from the turning point, so turning on the line is not a lap.
"""

from __future__ import annotations

import math

from bt_linebot.referee.config import DIRECTION_NAMES, FORWARD, RefereeConfig
from bt_linebot.referee.criteria import Criterion
from bt_linebot.referee.judges.goal import GoalJudge
from bt_linebot.referee.judges.step import Step


class LapCounter:
    """Counts laps and tells the goal about each one.

    Args:
        length: The path's length.
        closed: Whether the path is a loop.
        config: Thresholds.
        goal: The goal judge that counts the laps toward its steps.
        u: The robot's starting path coordinate.
        direction: The starting direction of travel.
    """

    def __init__(
        self, length: float, closed: bool, config: RefereeConfig, goal: GoalJudge, u: float, direction: int
    ) -> None:
        self.length = length
        self.closed = closed
        self._tolerance = config.lap_tolerance
        self._turn_margin = config.turn_margin
        self._goal = goal
        self.direction = direction
        self._boundary = self._first_boundary(u, direction, self._tolerance)
        self._ref_time = 0.0
        self.lap_times: list[float] = []
        self.lap_directions: list[str] = []

    def _first_boundary(self, u: float, direction: int, margin: float) -> float:
        """The first start-line passage (a multiple of the length) at least *margin* ahead of *u*."""
        if not self.closed:
            return self.length if direction == FORWARD else 0.0
        if direction == FORWARD:
            return self.length * math.floor((u + margin) / self.length + 1.0)
        return self.length * math.ceil((u - margin) / self.length - 1.0)

    def reversed(self, u_turn: float, direction: int, turn_time: float) -> None:
        """The robot turned at *u_turn* (at *turn_time*) and now travels *direction*."""
        self.direction = direction
        self._boundary = self._first_boundary(u_turn, direction, self._turn_margin * self.length)
        self._ref_time = turn_time

    def update(self, step: Step) -> str | None:
        """Count a lap when the start line is reached; 'goal complete' when that completes the goal."""
        direction = self.direction
        if direction * (step.u - self._boundary) < -self._tolerance:
            return None
        time = step.time
        lap_time = time - self._ref_time
        self._ref_time = time
        self._boundary += direction * self.length
        self.lap_times.append(lap_time)
        self.lap_directions.append(DIRECTION_NAMES[direction])
        was_complete = self._goal.complete
        self._goal.lap(time, step.x, step.y, len(self.lap_times), direction, lap_time)
        return "goal complete" if self._goal.complete and not was_complete else None

    def criteria(self) -> list[Criterion]:
        """No record of its own: laps are judged by the goal's steps."""
        return []
