"""``time_limit``: the goal is complete within the challenge's time limit (final)."""

from __future__ import annotations

from collections.abc import Callable

from bt_linebot.referee.criteria import Criterion, Event, make_event
from bt_linebot.referee.judges.step import Step


class TimeLimitJudge:
    """Ends the run at the time limit; its record says when the goal was complete.

    Args:
        time_limit: Sim seconds.
        step: The referee's shared step (for the time and the end reason in the record).
        goal_time: When the goal was complete (None while it is not).
    """

    def __init__(self, time_limit: float, step: Step, goal_time: Callable[[], float | None]) -> None:
        self.time_limit = time_limit
        self._step = step
        self._goal_time = goal_time
        self._events: list[Event] = []
        self._failed = False

    def update(self, step: Step) -> str | None:
        """'time limit' at the limit, unless the run is already over."""
        if not step.done and step.time >= self.time_limit - 1e-9:
            self._failed = True
            self._events.append(
                make_event(step.time, step.x, step.y, f"time limit of {self.time_limit:g} s reached")
            )
            return "time limit"
        return None

    def criteria(self) -> list[Criterion]:
        """The ``time_limit`` record."""
        goal_time = self._goal_time()
        step = self._step
        if goal_time is not None:
            actual = f"goal complete at {goal_time:.2f} s"
        elif self._failed:
            actual = f"goal not complete at {self.time_limit:g} s"
        elif step.done:
            actual = f"run ended at {step.time:.2f} s ({step.end_reason})"
        else:
            actual = f"running at {step.time:.2f} s"
        return [
            Criterion(
                "time_limit",
                f"goal complete within {self.time_limit:g} s",
                actual,
                not self._failed,
                list(self._events),
            )
        ]
