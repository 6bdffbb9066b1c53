"""The rules in the scenario language: the time limit and the goal, an ordered list of steps."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import Discriminator, Field, Tag

from bt_linebot.scenario.quantities import MAX_ITEMS
from bt_linebot.scenario.strict import Strict


class LapsStep(Strict):
    """Complete this many laps in the current direction."""

    laps: Annotated[int, Field(ge=1, le=1000)]


GOAL_WORDS = ("turn_around", "stop_at_start")


def _goal_tag(value: Any) -> str | None:
    if isinstance(value, str):
        return "<word>"
    if isinstance(value, (dict, LapsStep)):  # a mapping when validating, a model when serialising
        return "<laps>"
    return None


GoalItem = Annotated[
    Annotated[Literal["turn_around", "stop_at_start"], Tag("<word>")] | Annotated[LapsStep, Tag("<laps>")],
    Discriminator(
        _goal_tag,
        custom_error_type="scenario",
        custom_error_message="unknown goal step: expected `laps: N`, `turn_around` or `stop_at_start`",
    ),
]


def _default_goal() -> list[GoalItem]:
    return [LapsStep(laps=1)]


class Challenge(Strict):
    """The rules."""

    time_limit: Annotated[float, Field(gt=0, le=100_000)] = Field(300.0, description="sim seconds")
    goal: Annotated[list[GoalItem], Field(min_length=1, max_length=MAX_ITEMS)] = Field(
        default_factory=lambda: _default_goal(), description="ordered steps judged by the referee"
    )
