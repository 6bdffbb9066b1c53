"""The painted track in the scenario language: its start pose, its path pieces, gaps and marks."""

from __future__ import annotations

import math
from typing import Annotated

from pydantic import AfterValidator, ConfigDict, Field, model_validator

from bt_linebot.scenario.quantities import MAX_ITEMS, Coord, Degrees, Distance, Length, fail, resolvable
from bt_linebot.scenario.strict import Strict


class StartPose(Strict):
    """Pose where the path begins (s = 0)."""

    x: Coord = 0.0
    y: Coord = 0.0
    heading: Degrees = Field(0.0, description="degrees, counter-clockwise from +x")


class Arc(Strict):
    """A circular arc: +angle turns left, -angle turns right."""

    radius: Length
    angle: Degrees = Field(description="degrees turned; + left, - right; not 0")

    @model_validator(mode="after")
    def _nonzero(self) -> Arc:
        if self.angle == 0:
            raise fail("an arc must turn: `angle` is 0 (use `straight:` for a straight piece)")
        return self


class Segment(Strict):
    """One piece of the path: exactly one of ``straight``, ``arc`` or ``turn``."""

    model_config = ConfigDict(json_schema_extra={"minProperties": 1, "maxProperties": 1})

    straight: Length | None = Field(None, description="a straight piece of this length (metres)")
    arc: Arc | None = Field(None, description="a circular arc")
    turn: Annotated[float, Field(gt=-180, lt=180)] | None = Field(
        None, description="a sharp corner: the heading changes in place by this many degrees (+ left)"
    )

    @model_validator(mode="after")
    def _exactly_one(self) -> Segment:
        given = [k for k in ("straight", "arc", "turn") if getattr(self, k) is not None]
        if len(given) != 1:
            raise fail(
                "a path segment needs exactly one of `straight`, `arc`, `turn`"
                + (f" (got {', '.join(f'`{k}`' for k in given)})" if given else "")
            )
        if self.turn == 0:
            raise fail("a turn of 0 degrees does nothing; remove it")
        return self

    @property
    def kind(self) -> str:
        """``"straight"``, ``"arc"`` or ``"turn"``."""
        return next(k for k in ("straight", "arc", "turn") if getattr(self, k) is not None)


class StartLine(Strict):
    """The start line: a bar perpendicular to the path, centred on s = 0."""

    length: Length = Field(0.30, description="bar length across the path (metres)")


class Gap(Strict):
    """An interruption: no paint from s = at to s = at + length."""

    at: Distance
    length: Length


class Mark(Strict):
    """Extra paint that is not the path, e.g. a crossing bar, centred on the path at s."""

    at: Distance
    length: Length = Field(0.30, description="bar length (metres)")
    angle: Degrees = Field(90.0, description="angle of the bar to the path (degrees)")

    @model_validator(mode="after")
    def _not_along(self) -> Mark:
        if math.isclose(math.remainder(self.angle, 180.0), 0.0, abs_tol=1e-9):
            raise fail("a mark along the path (angle 0 or 180) would not cross it; use e.g. `angle: 90`")
        return self


class Track(Strict):
    """The painted track."""

    line_width: Annotated[float, Field(gt=0, le=1.0), AfterValidator(resolvable)] = Field(
        0.02, description="painted line width (metres)"
    )
    start: StartPose = Field(StartPose())
    path: Annotated[list[Segment], Field(min_length=1, max_length=MAX_ITEMS)] = Field(
        description="segments laid end to end, turtle-style"
    )
    closed: bool = Field(True, description="the path must come back to its start pose (5 mm, 1 degree)")
    start_line: StartLine | None = Field(StartLine(), description="the start line; null for none")
    gaps: Annotated[list[Gap], Field(max_length=MAX_ITEMS)] = Field(default_factory=list)
    marks: Annotated[list[Mark], Field(max_length=MAX_ITEMS)] = Field(default_factory=list)
