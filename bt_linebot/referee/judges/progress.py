"""``progress``: the robot gets ``progress_step`` farther along the path every ``no_progress_time``."""

from __future__ import annotations

from bt_linebot.referee.config import RefereeConfig
from bt_linebot.referee.criteria import Criterion, Event, make_event
from bt_linebot.referee.judges.step import Step


class ProgressJudge:
    """Judges stalls (final): progress is measured in the direction of travel, from each reversal on."""

    def __init__(self, config: RefereeConfig, v: float) -> None:
        self._step = config.progress_step
        self._limit = config.no_progress_time
        self._mark = v
        self._time = 0.0
        self.longest_stall = 0.0
        self._events: list[Event] = []
        self._failed = False

    def update(self, step: Step) -> str | None:
        """Move the progress mark, or measure the stall; 'no progress' when it lasts too long."""
        time = step.time
        if step.reversed:  # progress starts again from where the robot turned
            self._mark = step.v
            self._time = time
        if step.v >= self._mark + self._step:
            self._mark = step.v
            self._time = time
            return None
        stall = time - self._time
        if stall > self.longest_stall:
            self.longest_stall = stall
        if stall > self._limit:
            self._failed = True
            self._events.append(
                make_event(time, step.x, step.y, f"no progress along the path for {self._limit:g} s")
            )
            return "no progress"
        return None

    def criteria(self) -> list[Criterion]:
        """The ``progress`` record."""
        return [
            Criterion(
                "progress",
                f"moves along the path at least every {self._limit:g} s",
                "stalled" if self._failed else f"longest stall {self.longest_stall:.1f} s",
                not self._failed,
                list(self._events),
            )
        ]
