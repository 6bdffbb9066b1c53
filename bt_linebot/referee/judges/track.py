"""``stay_on_track``: never farther than ``off_track_distance`` from the line for ``off_track_time``.

Being off the track near an obstacle is going around it and does not count. The judge also keeps the
line-following measurements (cross-track error while on the line, time off the line).
"""

from __future__ import annotations

import math

from bt_linebot.referee.config import RefereeConfig
from bt_linebot.referee.criteria import Criterion, Event, make_event
from bt_linebot.referee.judges.step import Step


class TrackJudge:
    """Judges leaving the track (final) and measures how well the line is followed."""

    def __init__(self, config: RefereeConfig) -> None:
        self._on_line = config.on_line_distance
        self._off_distance = config.off_track_distance
        self._off_time = config.off_track_time
        self._off_since: float | None = None
        self._off_xy = (0.0, 0.0)
        self._max_off = 0.0
        self._events: list[Event] = []
        self._failed = False
        self._on_line_steps = 0
        self._sq_error = 0.0
        self._max_error = 0.0
        self.time_off_line = 0.0

    def measure(self, step: Step) -> None:
        """Add this step to the line measurements (the referee calls it before judging direction)."""
        dist = step.dist
        if dist <= self._on_line:
            self._on_line_steps += 1
            self._sq_error += dist * dist
            if dist > self._max_error:
                self._max_error = dist
        else:
            self.time_off_line += step.dt

    def update(self, step: Step) -> str | None:
        """Judge the distance from the line; 'left the track' when off it for too long."""
        dist = step.dist
        if dist > self._off_distance:
            if step.around:
                self._off_since = None
            else:
                if dist > self._max_off:
                    self._max_off = dist
                if self._off_since is None:
                    self._off_since = step.time
                    self._off_xy = (step.x, step.y)
                elif step.time - self._off_since > self._off_time:
                    self._failed = True
                    self._events.append(
                        make_event(
                            self._off_since,
                            *self._off_xy,
                            f"left the track: more than {self._off_distance:g} m from the line "
                            f"for {self._off_time:g} s",
                        )
                    )
                    return "left the track"
        else:
            self._off_since = None
            if dist > self._max_off:
                self._max_off = dist
        return None

    def criteria(self) -> list[Criterion]:
        """The ``stay_on_track`` record."""
        return [
            Criterion(
                "stay_on_track",
                f"within {self._off_distance:g} m of the line, or back within {self._off_time:g} s "
                "(obstacles excepted)",
                "left the track" if self._failed else f"at most {self._max_off:.2f} m off the line",
                not self._failed,
                list(self._events),
            )
        ]

    def metrics(self) -> dict[str, object]:
        """Cross-track error (RMS and maximum while on the line; None if never on it) and time off it."""
        on = self._on_line_steps
        return {
            "cross_track_error_rms": round(math.sqrt(self._sq_error / on), 5) if on else None,
            "cross_track_error_max": round(self._max_error, 5) if on else None,
            "time_off_line": round(self.time_off_line, 3),
        }
