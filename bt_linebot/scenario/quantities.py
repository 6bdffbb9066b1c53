"""The numbers of the scenario language: units, bounds and the one error every model raises.

Lengths are metres, angles degrees (counter-clockwise positive), times seconds. Every bound here is
part of the JSON Schema (``bt-linebot schema``) as well as of the validator.
"""

from __future__ import annotations

from typing import Annotated

from pydantic import AfterValidator, Field
from pydantic_core import PydanticCustomError

#: Any length, width or radius above this is refused as absurd (a classroom is ~10 m).
MAX_LENGTH = 100.0
#: Coordinates beyond +/- this are refused as absurd.
MAX_COORD = 1000.0
#: Most path segments, gaps, marks or obstacles in one list.
MAX_ITEMS = 1000

#: Lengths, sizes and radii below this are refused: far below what the robot can resolve (its
#: encoder counts 0.25 mm), and a straight of 1e-300 m leaves the centre line with no chord at all.
MIN_LENGTH = 0.001


def resolvable(value: float) -> float:
    """*value* (metres), refused below :data:`MIN_LENGTH` (an ``AfterValidator``)."""
    if value < MIN_LENGTH:
        raise fail(
            f"{value:g} m is below {MIN_LENGTH * 1000:g} mm, less than the robot can resolve; "
            "remove the piece or make it at least 0.001"
        )
    return value


Length = Annotated[
    float,
    Field(gt=0, le=MAX_LENGTH, description="metres, >= 0.001", json_schema_extra={"minimum": MIN_LENGTH}),
    AfterValidator(resolvable),
]
Distance = Annotated[
    float, Field(ge=0, le=MAX_LENGTH * MAX_ITEMS, description="arc length s along the path, metres")
]
Offset = Annotated[
    float, Field(ge=-MAX_LENGTH, le=MAX_LENGTH, description="metres, + to the left of the path")
]
Coord = Annotated[float, Field(ge=-MAX_COORD, le=MAX_COORD, description="metres")]
Degrees = Annotated[float, Field(ge=-360, le=360, description="degrees, counter-clockwise positive")]
Point = Annotated[list[Coord], Field(min_length=2, max_length=2, description="[x, y] in metres")]
Size = Annotated[list[Length], Field(min_length=2, max_length=2)]


def fail(message: str) -> PydanticCustomError:
    """A validation error whose message is shown to the user as is."""
    return PydanticCustomError("scenario", message)
