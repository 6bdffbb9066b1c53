"""The scenario language as pydantic models: the validator and the JSON Schema come from here.

Every model forbids unknown keys and is strict (a string is not a number, a number is not a bool), and
non-finite numbers are refused, so that ``bt-linebot schema`` gives editors exactly the rules
:func:`bt_linebot.scenario.load_world` applies. Lengths are metres, angles degrees (counter-clockwise
positive), times seconds. Checks that need the compiled geometry (closure, gaps on the path, obstacles
in the world, ...) live in :mod:`bt_linebot.scenario.compiler`.

This module is the root, :class:`Scenario`, and the one place to import the language from: its parts
live beside it, one concept each, and are re-exported here.

- :mod:`~bt_linebot.scenario.strict`: the base of every model;
- :mod:`~bt_linebot.scenario.quantities`: units, bounds (``MAX_LENGTH``, ...) and :func:`fail`;
- :mod:`~bt_linebot.scenario.track_model`: ``track:`` (path pieces, start line, gaps, marks);
- :mod:`~bt_linebot.scenario.obstacle_model`: ``obstacles:``;
- :mod:`~bt_linebot.scenario.robot_model`: ``robot:``, ``noise:`` and ``agent:``;
- :mod:`~bt_linebot.scenario.challenge_model`: ``challenge:`` (time limit, goal steps).
"""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import ConfigDict, Field, field_validator
from pydantic_core import PydanticCustomError

from bt_linebot.scenario.faults import FaultList
from bt_linebot.scenario.challenge_model import GOAL_WORDS, Challenge, GoalItem, LapsStep
from bt_linebot.scenario.obstacle_model import Box, Circle, ObstacleItem, Polygon
from bt_linebot.scenario.quantities import (
    MAX_COORD,
    MAX_ITEMS,
    MAX_LENGTH,
    MIN_LENGTH,
    Coord,
    Degrees,
    Distance,
    Length,
    Offset,
    Point,
    Size,
    fail,
)
from bt_linebot.scenario.robot_model import Agent, Noise, NoiseSetting, Robot, RobotBase, RobotStart
from bt_linebot.scenario.strict import Strict
from bt_linebot.scenario.track_model import Arc, Gap, Mark, Segment, StartLine, StartPose, Track

__all__ = [
    "GOAL_WORDS",
    "MAX_COORD",
    "MAX_ITEMS",
    "MAX_LENGTH",
    "MIN_LENGTH",
    "SUPPORTED_VERSIONS",
    "Agent",
    "Arc",
    "Box",
    "Challenge",
    "Circle",
    "Coord",
    "Degrees",
    "Distance",
    "Gap",
    "GoalItem",
    "LapsStep",
    "Length",
    "Mark",
    "Noise",
    "NoiseSetting",
    "ObstacleItem",
    "Offset",
    "Point",
    "Polygon",
    "Robot",
    "RobotBase",
    "RobotStart",
    "Scenario",
    "Segment",
    "Size",
    "StartLine",
    "StartPose",
    "Strict",
    "Track",
    "fail",
    "json_schema",
]

SUPPORTED_VERSIONS = (1,)


# ---------------------------------------------------------------------------------------------- root


class Scenario(Strict):
    """A bt-linebot challenge file."""

    model_config = ConfigDict(title="bt-linebot scenario")

    version: int = Field(
        1, description="scenario language version (1)", json_schema_extra={"enum": list(SUPPORTED_VERSIONS)}
    )
    name: str | None = Field(None, description="scenario name (default: the file name)")
    description: str = ""
    seed: Annotated[int, Field(ge=0, lt=2**63)] = Field(0, description="default RNG seed; --seed overrides")
    extends: str | None = Field(
        None, description="deep-merge onto this scenario (path relative to this file)"
    )
    track: Track
    obstacles: Annotated[list[ObstacleItem], Field(max_length=MAX_ITEMS)] = Field(default_factory=list)
    robot: Robot = Field(Robot())
    agent: Agent = Field(Agent())
    challenge: Challenge = Field(Challenge())
    noise: NoiseSetting | None = Field(None, description="`off`, or a mapping of noise levels")
    faults: FaultList = Field(
        default_factory=list,
        description="broken sensors and motors, each with optional `from` / `until` seconds",
    )

    @field_validator("version")
    @classmethod
    def _version(cls, version: int) -> int:
        if version not in SUPPORTED_VERSIONS:
            raise PydanticCustomError(
                "version",
                "unsupported `version: {version}`; this bt-linebot reads version {supported}",
                {"version": version, "supported": ", ".join(map(str, SUPPORTED_VERSIONS))},
            )
        return version


def json_schema() -> dict[str, Any]:
    """The JSON Schema of the scenario language (draft 2020-12), for editors.

    One adjustment to the models' own schema: a file with ``extends`` is merged onto its base before
    validation, so it may leave out ``track`` and ``track.path``; the schema requires them only in a
    file without ``extends``. Everything else (types, bounds, unknown keys) is the models' schema.
    """
    schema = Scenario.model_json_schema()
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["required"] = [k for k in schema.get("required", []) if k != "track"]
    track = schema["$defs"]["Track"]
    track["required"] = [k for k in track.get("required", []) if k != "path"]
    if not track["required"]:
        del track["required"]
    if not schema["required"]:
        del schema["required"]
    schema["if"] = {"not": {"required": ["extends"]}}
    schema["then"] = {"required": ["track"], "properties": {"track": {"required": ["path"]}}}
    return schema
