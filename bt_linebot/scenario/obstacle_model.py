"""Obstacles in the scenario language: boxes, circles and polygons, placed along the path or absolutely."""

from __future__ import annotations

from typing import Annotated

from pydantic import ConfigDict, Field, model_validator

from bt_linebot.scenario.quantities import MAX_ITEMS, Degrees, Distance, Length, Offset, Point, Size, fail
from bt_linebot.scenario.strict import Strict


class _Placed(Strict):
    """Placement shared by boxes and circles: along the path (``at``, ``offset``) or ``center``."""

    at: Distance | None = Field(None, description="s along the path of the centre")
    offset: Offset | None = Field(None, description="metres to the left of the path (with `at`)")
    center: Point | None = Field(None, description="absolute centre [x, y]")

    @model_validator(mode="after")
    def _placement(self) -> _Placed:
        if (self.at is None) == (self.center is None):
            raise fail("place the obstacle with exactly one of `at` (along the path) or `center` ([x, y])")
        if self.offset is not None and self.at is None:
            raise fail("`offset` goes with `at` (along the path), not with `center`")
        return self


class Box(_Placed):
    """A rectangle: size ``[along, across]`` when placed along the path, ``[x, y]`` when absolute."""

    size: Size = Field(description="[along, across] with `at`; [x, y] with `center` (metres)")
    angle: Degrees = Field(0.0, description="rotation, relative to the path with `at` (degrees)")


class Circle(_Placed):
    """A circle (a round pillar)."""

    radius: Length


class Polygon(Strict):
    """A polygon with absolute corner points."""

    points: Annotated[list[Point], Field(min_length=3, max_length=MAX_ITEMS)]


class ObstacleItem(Strict):
    """One obstacle: exactly one of ``box``, ``circle``, ``polygon``."""

    model_config = ConfigDict(json_schema_extra={"minProperties": 1, "maxProperties": 1})

    box: Box | None = None
    circle: Circle | None = None
    polygon: Polygon | None = None

    @model_validator(mode="after")
    def _exactly_one(self) -> ObstacleItem:
        given = [k for k in ("box", "circle", "polygon") if getattr(self, k) is not None]
        if len(given) != 1:
            raise fail(
                "an obstacle needs exactly one shape: `box`, `circle` or `polygon`"
                + (f" (got {', '.join(f'`{k}`' for k in given)})" if given else "")
            )
        return self

    @property
    def kind(self) -> str:
        """``"box"``, ``"circle"`` or ``"polygon"``."""
        return next(k for k in ("box", "circle", "polygon") if getattr(self, k) is not None)
