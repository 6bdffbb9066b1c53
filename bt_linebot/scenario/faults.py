"""Faults in the scenario language: broken sensors and motors, as a challenge states them.

A scenario's top-level ``faults:`` list holds items such as::

    faults:
      - line_sensor: {index: 4, stuck: 0}          # the rightmost element reads dark, the whole run
      - {from: 20, until: 40, ranger: {index: 1, stuck: min}}
      - motor: {side: left, gain: 0.8}
      - wheel: {side: right, slip: 0.05}
      - encoder: {side: left, dead: true}

Each item has optional ``from`` / ``until`` times (sim seconds; default the whole run) and exactly
one device key. The pydantic models here validate the file (and give ``bt-linebot schema`` its
rules); :func:`compile_faults` turns them into :class:`Fault` records, the compiled world's
``faults``, that :mod:`bt_linebot.sim.faults` applies inside the simulator.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Annotated, Any, Literal

from pydantic import ConfigDict, Field, model_validator
from pydantic_core import PydanticCustomError

from bt_linebot.scenario.strict import Strict
from bt_linebot.scenario.yamlio import Loc

if TYPE_CHECKING:
    from bt_linebot.scenario.world import World

#: Most faults in one list.
MAX_FAULTS = 100

Probability = Annotated[float, Field(ge=0, le=1, description="probability per control period, 0..1")]
Side = Literal["left", "right"]
DEVICES = ("line_sensor", "ranger", "motor", "wheel", "encoder")


def _fail(message: str) -> PydanticCustomError:
    return PydanticCustomError("scenario", message)


def _exactly_one(model: Strict, keys: tuple[str, ...], what: str) -> str:
    given = [k for k in keys if getattr(model, k) is not None]
    if len(given) != 1:
        listed = ", ".join(f"`{k}`" for k in keys[:-1]) + f" or `{keys[-1]}`"
        raise _fail(
            f"{what} needs exactly one of {listed}"
            + (f" (got {', '.join(f'`{k}`' for k in given)})" if given else "")
        )
    return given[0]


class LineSensorFault(Strict):
    """One line-sensor element: stuck at a value, or flipping at random."""

    index: Annotated[int, Field(ge=0, le=4, description="element, 0 = leftmost .. 4 = rightmost")]
    stuck: Literal[0, 1] | None = Field(None, description="reads 0 (dark) or 1 (line) whatever it is over")
    flip_rate: Probability | None = Field(
        None, description="probability that the bit reads inverted, per period"
    )

    @model_validator(mode="after")
    def _one(self) -> LineSensorFault:
        _exactly_one(self, ("stuck", "flip_rate"), "a line_sensor fault")
        return self


class RangerFault(Strict):
    """One infrared ranger: stuck at a reading, or dropping out at random."""

    index: Annotated[int, Field(ge=0, le=2, description="ranger: 0 = left (+45), 1 = front, 2 = right (-45)")]
    stuck: Literal["max", "min"] | Annotated[int, Field(ge=0, le=1000)] | None = Field(
        None, description="reads `max` (nothing seen), `min`, or this many whole cm"
    )
    dropout: Probability | None = Field(
        None, description="probability that a reading is lost (reads max), per period"
    )

    @model_validator(mode="before")
    @classmethod
    def _stuck_word(cls, data: Any) -> Any:
        # A union would report a bad `stuck` three times over (each alternative); say it once.
        if isinstance(data, dict) and "stuck" in data:
            value = data["stuck"]
            if not (value in ("max", "min") or (isinstance(value, int) and not isinstance(value, bool))):
                shown = f"the string {value!r}" if isinstance(value, str) else repr(value)
                raise _fail(f"`stuck` of a ranger must be `max`, `min` or whole cm (e.g. 30), not {shown}")
        return data

    @model_validator(mode="after")
    def _one(self) -> RangerFault:
        _exactly_one(self, ("stuck", "dropout"), "a ranger fault")
        return self


class MotorFault(Strict):
    """One motor: weaker (or dead), or deaf to small commands."""

    side: Side
    gain: Annotated[float, Field(ge=0, le=2)] | None = Field(
        None, description="the wheel turns at this fraction of the commanded speed (0 = dead)"
    )
    deadband: Annotated[float, Field(ge=0, le=100)] | None = Field(
        None, description="commands smaller than this (in magnitude) do not turn the wheel"
    )

    @model_validator(mode="after")
    def _one(self) -> MotorFault:
        _exactly_one(self, ("gain", "deadband"), "a motor fault")
        return self


class WheelFault(Strict):
    """One wheel slips on the floor: it turns (the encoder counts it) but the ground moves less."""

    side: Side
    slip: Annotated[float, Field(ge=0, lt=1)] = Field(
        description="fraction of the wheel's travel lost, 0 <= S < 1"
    )


class EncoderFault(Strict):
    """One wheel encoder: dead (the count stops), or missing counts at random."""

    side: Side
    dead: Literal[True] | None = Field(None, description="`true`: the count stops changing")
    missed: Probability | None = Field(None, description="probability that each count is missed")

    @model_validator(mode="before")
    @classmethod
    def _dead_true(cls, data: Any) -> Any:
        if isinstance(data, dict) and "dead" in data and data["dead"] is not True:
            raise _fail("`dead` of an encoder can only be `true` (leave the fault out for a working encoder)")
        return data

    @model_validator(mode="after")
    def _one(self) -> EncoderFault:
        _exactly_one(self, ("dead", "missed"), "an encoder fault")
        return self


class FaultItem(Strict):
    """One fault: optional ``from`` / ``until`` (sim seconds) and exactly one device."""

    model_config = ConfigDict(populate_by_name=True)

    start: Annotated[float, Field(ge=0, le=100_000)] = Field(
        0.0, alias="from", description="sim time the fault begins (default: the start)"
    )
    until: Annotated[float, Field(gt=0, le=100_000)] | None = Field(
        None, description="sim time the fault ends (default: never)"
    )
    line_sensor: LineSensorFault | None = None
    ranger: RangerFault | None = None
    motor: MotorFault | None = None
    wheel: WheelFault | None = None
    encoder: EncoderFault | None = None

    @model_validator(mode="after")
    def _valid(self) -> FaultItem:
        _exactly_one(self, DEVICES, "a fault")
        if self.until is not None and self.until <= self.start:
            raise _fail(f"`until` ({self.until:g} s) must be after `from` ({self.start:g} s)")
        return self

    @property
    def device(self) -> str:
        """The device key given."""
        return next(k for k in DEVICES if getattr(self, k) is not None)


FaultList = Annotated[list[FaultItem], Field(max_length=MAX_FAULTS)]

_MODES = {
    "line_sensor": ("stuck", "flip_rate"),
    "ranger": ("stuck", "dropout"),
    "motor": ("gain", "deadband"),
    "wheel": ("slip",),
    "encoder": ("dead", "missed"),
}


@dataclass(frozen=True)
class Fault:
    """A compiled fault: which device, how it is broken, and when.

    Attributes:
        device: ``"line_sensor"``, ``"ranger"``, ``"motor"``, ``"wheel"`` or ``"encoder"``.
        target: The element's index (line sensor, ranger) or the side (``"left"`` / ``"right"``).
        mode: ``"stuck"``, ``"flip_rate"``, ``"dropout"``, ``"gain"``, ``"deadband"``, ``"slip"``,
            ``"dead"`` or ``"missed"``.
        value: The mode's value as written (``0``, ``"min"``, ``0.8``, ``True``, ...).
        start: Sim time it begins, seconds.
        end: Sim time it ends (``math.inf``: never).
    """

    device: str
    target: int | str
    mode: str
    value: float | int | str | bool
    start: float = 0.0
    end: float = math.inf

    @property
    def label(self) -> str:
        """A short name, e.g. ``line_sensor[4] stuck 0``, ``motor left gain 0.8``, ``encoder left dead``."""
        where = (
            f"{self.device}[{self.target}]"
            if isinstance(self.target, int)
            else f"{self.device} {self.target}"
        )
        if self.value is True:
            return f"{where} {self.mode}"
        value = f"{self.value:g}" if isinstance(self.value, float) else self.value
        return f"{where} {self.mode} {value}"

    def active(self, time: float) -> bool:
        """Whether the fault acts at sim time *time*."""
        return self.start <= time < self.end

    def to_dict(self) -> dict[str, object]:
        """The fault as a scenario item (``{"line_sensor": {...}, "from": t0, "until": t1}``) and label."""
        key = "index" if isinstance(self.target, int) else "side"
        return {
            self.device: {key: self.target, self.mode: self.value},
            "from": self.start,
            "until": None if math.isinf(self.end) else self.end,
            "label": self.label,
        }


def compile_fault(item: FaultItem) -> Fault:
    """The :class:`Fault` record of one validated item."""
    device = item.device
    spec = getattr(item, device)
    target = spec.index if hasattr(spec, "index") else spec.side
    mode = next(m for m in _MODES[device] if getattr(spec, m) is not None)
    return Fault(
        device=device,
        target=target,
        mode=mode,
        value=getattr(spec, mode),
        start=float(item.start),
        end=math.inf if item.until is None else float(item.until),
    )


def compile_faults(items: list[FaultItem] | None) -> tuple[Fault, ...]:
    """The compiled fault list of a scenario (empty when it has none)."""
    return tuple(compile_fault(item) for item in items or ())


def parse_fault(text: str, source: str = "--fault") -> Fault:
    """One fault item written as YAML (``line_sensor: {index: 4, stuck: 0}``), validated and compiled.

    Args:
        text: The item, as in a scenario's ``faults:`` list.
        source: The name used in diagnostics (e.g. the command-line option).

    Raises:
        ScenarioError: Located problems (``SOURCE:LINE:COL: error: faults[0]...``).
    """
    # Imported here: the validator imports the models, which import this module.
    from pydantic import ValidationError

    from bt_linebot.errors import ScenarioError
    from bt_linebot.scenario.validate import diagnostics
    from bt_linebot.scenario.yamlio import Located, parse

    located = parse(text, source)
    prefix = ("faults", 0)
    rooted = Located(
        file=located.file,
        data={"faults": [located.data]},
        values={
            (): located.values.get((), Loc(located.file, 1, 1)),
            **{prefix + p: v for p, v in located.values.items()},
        },
        keys={prefix + p: v for p, v in located.keys.items()},
    )
    try:
        item = FaultItem.model_validate(located.data)
    except ValidationError as error:
        errors = [{**e, "loc": prefix + tuple(e["loc"])} for e in error.errors()]
        raise ScenarioError(diagnostics(rooted, errors)) from None
    return compile_fault(item)


def with_faults(world: World, faults: Sequence[Fault]) -> World:
    """The same compiled world with *faults* added after its own (the world is immutable)."""
    return dataclasses.replace(world, faults=(*world.faults, *faults))
