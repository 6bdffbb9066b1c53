"""``direction``: the direction of travel changes only where the goal says ``turn_around``.

A reversal anywhere else (e.g. the robot back on the line the wrong way after an obstacle) is final,
so every lap a ``laps`` step counts is in that step's direction.
"""

from __future__ import annotations

from bt_linebot.referee.config import DIRECTION_NAMES
from bt_linebot.referee.criteria import Criterion, Event, make_event


class DirectionJudge:
    """Records every reversal: asked for by the goal, or a final failure."""

    def __init__(self, direction: int) -> None:
        self.direction = direction
        self._failed = False
        self._actual = ""
        self._events: list[Event] = []
        self._requested: list[tuple[str, float]] = []

    def reversal(
        self, turn_time: float, x: float, y: float, new: int, asked_by: str | None, during: str
    ) -> bool:
        """Judge a reversal that turned at *turn_time* at (x, y); False when it fails the run.

        Args:
            turn_time: When the robot turned (its extreme along the path).
            x: Where it turned, x.
            y: Where it turned, y.
            new: The new direction of travel.
            asked_by: The goal step's criterion name when that step asked for it, else None.
            during: The current goal step's criterion name.
        """
        self.direction = new
        if asked_by is not None:
            self._requested.append((asked_by, turn_time))
            return True
        self._failed = True
        self._actual = f"reversed at {turn_time:.2f} s ({x:.3f}, {y:.3f}) during {during}"
        what = f"turned around: now travelling {DIRECTION_NAMES[new]}"
        self._events.append(
            make_event(turn_time, x, y, f"{what}, which the goal did not ask for (during {during})")
        )
        return False

    def criteria(self) -> list[Criterion]:
        """The ``direction`` record."""
        if self._failed:
            actual = self._actual
        elif self._requested:
            actual = "reversed only where asked: " + ", ".join(
                f"{name} at {t:.2f} s" for name, t in self._requested
            )
        else:
            actual = f"no reversal (travelling {DIRECTION_NAMES[self.direction]})"
        return [
            Criterion(
                "direction",
                "travel direction changes only where the goal says turn_around",
                actual,
                not self._failed,
                list(self._events),
            )
        ]
