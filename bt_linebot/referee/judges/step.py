"""What every judge sees of a control step, and the judge protocol."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol

from bt_linebot.referee.criteria import Criterion
from bt_linebot.sim.obstacles import Contact


class Step:
    """The referee's view of the current control step, shared by all judges (one object, updated).

    Attributes:
        time: Sim time at the end of the step.
        dt: Sim time since the previous step.
        x: True position, x.
        y: True position, y.
        dist: Distance from the centre line.
        around: Off the line and near an obstacle (going around it).
        speed: Ground speed of the faster wheel.
        contacts: This step's contacts with obstacles.
        u: The unwrapped path coordinate (grows by one path length per forward lap).
        v: Progress along the path in the direction of travel (``direction * u``).
        reversed: The direction of travel reversed this step.
        done: The run is over (set by the referee; judges after the goal's completion still see the step).
        end_reason: Why the run ended ('' while it runs).
    """

    __slots__ = (
        "time",
        "dt",
        "x",
        "y",
        "dist",
        "around",
        "speed",
        "contacts",
        "u",
        "v",
        "reversed",
        "done",
        "end_reason",
    )

    def __init__(self, x: float, y: float) -> None:
        self.time = 0.0
        self.dt = 0.0
        self.x = x
        self.y = y
        self.dist = 0.0
        self.around = False
        self.speed = 0.0
        self.contacts: Sequence[Contact] = ()
        self.u = 0.0
        self.v = 0.0
        self.reversed = False
        self.done = False
        self.end_reason = ""


class Judge(Protocol):
    """One criterion (or a few, for the goal's steps), judged step by step."""

    def update(self, step: Step) -> str | None:
        """Judge one step; return the end reason when this judge's failure ends the run."""

    def criteria(self) -> list[Criterion]:
        """The records as of now."""
