"""The scenario language as pydantic models: the validator and the JSON Schema come from here.

Every model forbids unknown keys and is strict (a string is not a number, a number is not a bool), and
non-finite numbers are refused, so that ``bt-linebot schema`` gives editors exactly the rules
:func:`bt_linebot.scenario.load_world` applies. Lengths are metres, angles degrees (counter-clockwise
positive), times seconds. Checks that need the compiled geometry (closure, gaps on the path, obstacles
in the world, ...) live in :mod:`bt_linebot.scenario.compiler`.
"""

from __future__ import annotations

import math
import typing
from dataclasses import fields as dc_fields
from typing import TYPE_CHECKING, Annotated, Any, Literal

from pydantic import AfterValidator, BaseModel, ConfigDict, Discriminator, Field, Tag, create_model, field_validator, model_validator
from pydantic_core import PydanticCustomError

from bt_linebot.robot.config import NoiseConfig, RobotConfig
from bt_linebot.scenario.faults import FaultList
from bt_linebot.scenario.strict import Strict

#: Any length, width or radius above this is refused as absurd (a classroom is ~10 m).
MAX_LENGTH = 100.0
#: Coordinates beyond +/- this are refused as absurd.
MAX_COORD = 1000.0
#: Most path segments, gaps, marks or obstacles in one list.
MAX_ITEMS = 1000

SUPPORTED_VERSIONS = (1,)

#: Lengths, sizes and radii below this are refused: far below what the robot can resolve (its
#: encoder counts 0.25 mm), and a straight of 1e-300 m leaves the centre line with no chord at all.
MIN_LENGTH = 0.001


def _resolvable(value: float) -> float:
    if value < MIN_LENGTH:
        raise fail(f"{value:g} m is below {MIN_LENGTH * 1000:g} mm, less than the robot can resolve; "
                   "remove the piece or make it at least 0.001")
    return value


Length = Annotated[
    float,
    Field(gt=0, le=MAX_LENGTH, description="metres, >= 0.001", json_schema_extra={"minimum": MIN_LENGTH}),
    AfterValidator(_resolvable),
]
Distance = Annotated[float, Field(ge=0, le=MAX_LENGTH * MAX_ITEMS, description="arc length s along the path, metres")]
Offset = Annotated[float, Field(ge=-MAX_LENGTH, le=MAX_LENGTH, description="metres, + to the left of the path")]
Coord = Annotated[float, Field(ge=-MAX_COORD, le=MAX_COORD, description="metres")]
Degrees = Annotated[float, Field(ge=-360, le=360, description="degrees, counter-clockwise positive")]
Point = Annotated[list[Coord], Field(min_length=2, max_length=2, description="[x, y] in metres")]
Size = Annotated[list[Length], Field(min_length=2, max_length=2)]


def fail(message: str) -> PydanticCustomError:
    """A validation error whose message is shown to the user as is."""
    return PydanticCustomError("scenario", message)


# --------------------------------------------------------------------------------------------- track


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

    line_width: Annotated[float, Field(gt=0, le=1.0), AfterValidator(_resolvable)] = Field(
        0.02, description="painted line width (metres)"
    )
    start: StartPose = Field(StartPose())
    path: Annotated[list[Segment], Field(min_length=1, max_length=MAX_ITEMS)] = Field(
        description="segments laid end to end, turtle-style"
    )
    closed: bool = Field(True, description="the path must come back to its start pose (5 mm, 1 degree)")
    start_line: StartLine | None = Field(
        StartLine(), description="the start line; null for none"
    )
    gaps: Annotated[list[Gap], Field(max_length=MAX_ITEMS)] = Field(default_factory=list)
    marks: Annotated[list[Mark], Field(max_length=MAX_ITEMS)] = Field(default_factory=list)


# ----------------------------------------------------------------------------------------- obstacles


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


# -------------------------------------------------------------------------------------- robot, agent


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


_NON_NEGATIVE = {"motor_time_constant", "line_sensor_ahead"}
#: Tighter bounds where the general ones would let one line of YAML stall a run: the number of
#: steps, the sub-steps per step and the obstacle grid around each obstacle grow with these.
_ROBOT_LIMITS: dict[str, dict[str, float]] = {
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
        return Annotated[list[Degrees], Field(min_length=n, max_length=n)] | None, Field(None, description=description)
    if annotation is int:
        bounds = _ROBOT_LIMITS.get(name, {"ge": 1, "le": 1_000_000})
        # Field(**bounds): the bounds are ge/le numbers; mypy sees dict[str, float] against every keyword.
        return Annotated[int, Field(**bounds)] | None, Field(None, description=description)  # type: ignore[call-overload]
    if name in _ROBOT_LIMITS:
        limits = Field(**_ROBOT_LIMITS[name])  # type: ignore[call-overload]  # ge/le numbers, as above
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
    extra: dict[str, Any] = {f.name: _robot_field(f.name, hints[f.name], f.default) for f in dc_fields(RobotConfig)}
    model: type[RobotBase] = create_model("Robot", __base__=RobotBase, __doc__=RobotBase.__doc__ or "", **extra)
    return model




def _noise_model() -> type[Strict]:
    extra: dict[str, Any] = {}
    for f in dc_fields(NoiseConfig):
        upper = 1.0 if f.name == "line_flip" else MAX_LENGTH
        default: Any = f.default
        extra[f.name] = (Annotated[float, Field(ge=0, le=upper)], Field(default, description=f"default {default}"))
    model: type[Strict] = create_model(
        "Noise", __base__=Strict, __doc__="Noise levels (NoiseConfig fields); 0 switches a source off.", **extra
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

    tree: str | None = Field(None, description="behaviour-tree XML file, relative to this file; null for the default")


# ----------------------------------------------------------------------------------------- challenge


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
    extends: str | None = Field(None, description="deep-merge onto this scenario (path relative to this file)")
    track: Track
    obstacles: Annotated[list[ObstacleItem], Field(max_length=MAX_ITEMS)] = Field(default_factory=list)
    robot: Robot = Field(Robot())
    agent: Agent = Field(Agent())
    challenge: Challenge = Field(Challenge())
    noise: NoiseSetting | None = Field(None, description="`off`, or a mapping of noise levels")
    faults: FaultList = Field(
        default_factory=list, description="broken sensors and motors, each with optional `from` / `until` seconds"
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
