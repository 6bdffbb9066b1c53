"""Criterion records: what the referee expected, what happened, and the moments that decided it.

Like CARLA ScenarioRunner's criteria, each rule of the challenge is judged on its own and kept as a
record; the verdict of the run is derived from the records (it passes when every one passes), so a
report can always say *why* a run failed.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TypedDict


class Event(TypedDict):
    """A moment that mattered to a criterion: sim time, robot position, and what happened."""

    time: float
    x: float
    y: float
    what: str


def make_event(time: float, x: float, y: float, what: str) -> Event:
    """Build an event with values rounded for reports (ms, mm)."""
    return Event(time=round(float(time), 3), x=round(float(x), 4), y=round(float(y), 4), what=what)


@dataclass
class Criterion:
    """One judged rule.

    Attributes:
        name: Stable identifier, e.g. ``goal1_laps`` or ``collisions``.
        expected: What the rule asks for, in words a student reads.
        actual: What happened, in the same terms.
        passed: Whether the rule is satisfied (a goal step is False until it is reached).
        events: The moments that decided it, in time order.
    """

    name: str
    expected: str
    actual: str
    passed: bool
    events: list[Event] = field(default_factory=list)

    def to_dict(self) -> dict[str, object]:
        """JSON form: ``{name, passed, expected, actual, events}``."""
        return {
            "name": self.name,
            "passed": self.passed,
            "expected": self.expected,
            "actual": self.actual,
            "events": [dict(e) for e in self.events],
        }

    def copy(self) -> Criterion:
        """An independent snapshot of this record."""
        return Criterion(self.name, self.expected, self.actual, self.passed, list(self.events))


def verdict(criteria: list[Criterion]) -> bool:
    """A run passes when every criterion passes (and there is at least one)."""
    return bool(criteria) and all(c.passed for c in criteria)
