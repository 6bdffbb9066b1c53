"""The robot, its noise and its agent in the scenario language.

The ``robot:`` and ``noise:`` models are built from :class:`~bt_linebot.robot.config.RobotConfig` and
:class:`~bt_linebot.robot.config.NoiseConfig`, so a new field there is a new scenario key.
"""

from __future__ import annotations

import typing
from dataclasses import fields as dc_fields
from typing import TYPE_CHECKING, Annotated, Any, TypedDict

from pydantic import BaseModel, Discriminator, Field, Tag, create_model, model_validator

from bt_linebot.robot.config import NoiseConfig, RobotConfig
from bt_linebot.scenario.quantities import MAX_LENGTH, Coord, Degrees, Distance, fail
from bt_linebot.scenario.strict import Strict


class RobotStart(Strict):
    """Where the robot begins: ``{at: s}`` (facing along the path) or ``{x, y, heading}``."""

    at: Distance | None = Field(None, description="s along the path")
    x: Coord | None = None
    y: Coord | None = None
    heading: Degrees | None = None

    @model_validator(mode="after")
    def _one_form(self) -> RobotStart:
        absolute = [k for k in ("x", "y", "heading") if getattr(self, k) is not None]
        if self.at is not None and absolute:
            raise fail(
                "give the robot's start either as `at` or as `x`, `y`, `heading`, not both "
                "(in a file with `extends`, set the base's other keys to null, e.g. `x: null`)"
            )
        if self.at is None and len(absolute) != 3:
            raise fail("the robot's start needs `at` (s along the path) or all of `x`, `y`, `heading`")
        return self


class _Bounds(TypedDict, total=False):
    """Keyword bounds of a pydantic ``Field``."""

    ge: float
    gt: float
    le: float


_NON_NEGATIVE = {"motor_time_constant", "line_sensor_ahead"}
#: Tighter bounds where the general ones would let one line of YAML stall a run: the number of
#: steps, the sub-steps per step and the obstacle grid around each obstacle grow with these.
_ROBOT_LIMITS: dict[str, _Bounds] = {
    "control_period": {"ge": 0.0005, "le": 1.0},  # 0.5 ms .. 1 s (default 10 ms)
    "physics_substeps": {"ge": 1, "le": 100},
    "ranger_min": {"gt": 0, "le": 10.0},
    "ranger_max": {"gt": 0, "le": 10.0},  # the grid around each obstacle reaches this far
}


def _robot_field(name: str, annotation: Any, default: Any) -> tuple[Any, Any]:
    """The pydantic field for one :class:`RobotConfig` override."""
    description = f"overrides RobotConfig.{name} (default {default!r})"
    if typing.get_origin(annotation) is tuple:
        n = len(typing.get_args(annotation))
        return Annotated[list[Degrees], Field(min_length=n, max_length=n)] | None, Field(
            None, description=description
        )
    if annotation is int:
        bounds = _ROBOT_LIMITS.get(name, _Bounds(ge=1, le=1_000_000))
        return Annotated[int, Field(**bounds)] | None, Field(None, description=description)
    if name in _ROBOT_LIMITS:
        limits = Field(**_ROBOT_LIMITS[name])
    elif name in _NON_NEGATIVE:
        limits = Field(ge=0, le=MAX_LENGTH)
    else:
        limits = Field(gt=0, le=MAX_LENGTH)
    return Annotated[float, limits] | None, Field(None, description=description)


class RobotBase(Strict):
    """The robot: its start, and optional overrides of any RobotConfig constant by name."""

    start: RobotStart = Field(RobotStart(at=0.10), description="`{at: s}` or `{x, y, heading}`")

    @model_validator(mode="after")
    def _ranger_span(self) -> RobotBase:
        low = getattr(self, "ranger_min", None)
        high = getattr(self, "ranger_max", None)
        low = RobotConfig.ranger_min if low is None else low
        high = RobotConfig.ranger_max if high is None else high
        if low >= high:
            raise fail(f"ranger_min ({low:g} m) must be less than ranger_max ({high:g} m)")
        return self


def _robot_model() -> type[RobotBase]:
    hints = typing.get_type_hints(RobotConfig)
    extra: dict[str, Any] = {
        f.name: _robot_field(f.name, hints[f.name], f.default) for f in dc_fields(RobotConfig)
    }
    model: type[RobotBase] = create_model(
        "Robot", __base__=RobotBase, __doc__=RobotBase.__doc__ or "", **extra
    )
    return model


def _noise_model() -> type[Strict]:
    extra: dict[str, Any] = {}
    for f in dc_fields(NoiseConfig):
        upper = 1.0 if f.name == "line_flip" else MAX_LENGTH
        default: Any = f.default
        extra[f.name] = (
            Annotated[float, Field(ge=0, le=upper)],
            Field(default, description=f"default {default}"),
        )
    model: type[Strict] = create_model(
        "Noise",
        __base__=Strict,
        __doc__="Noise levels (NoiseConfig fields); 0 switches a source off.",
        **extra,
    )
    return model


if TYPE_CHECKING:
    Robot = RobotBase
    Noise = Strict
else:
    # Built from the dataclasses, so a new RobotConfig or NoiseConfig field is a new scenario key.
    Robot = _robot_model()
    Noise = _noise_model()


def _noise_tag(value: Any) -> str | None:
    if isinstance(value, bool):
        return "<switch>"
    if isinstance(value, (dict, BaseModel)):  # a mapping when validating, a model when serialising
        return "<levels>"
    return None


NoiseSetting = Annotated[
    Annotated[bool, Tag("<switch>")] | Annotated[Noise, Tag("<levels>")],
    Discriminator(
        _noise_tag,
        custom_error_type="scenario",
        custom_error_message="must be `off` (or false), `on` (or true), or a mapping of noise levels",
    ),
]


class Agent(Strict):
    """The agent."""

    tree: str | None = Field(
        None, description="behaviour-tree XML file, relative to this file; null for the default"
    )
