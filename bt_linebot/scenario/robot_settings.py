"""The robot a scenario describes: its configuration, its noise levels and its faults, compiled."""

from __future__ import annotations

from typing import TYPE_CHECKING

from bt_linebot.robot.config import DEFAULT_ROBOT, NoiseConfig, RobotConfig
from bt_linebot.scenario import models as m
from bt_linebot.scenario.faults import Fault, compile_faults

if TYPE_CHECKING:
    from bt_linebot.scenario.compiler import _Errors


def robot_config(scenario: m.Scenario) -> RobotConfig:
    """The default robot with the scenario's `robot:` overrides."""
    overrides: dict[str, object] = {}
    for name in RobotConfig.field_names():
        value = getattr(scenario.robot, name)
        if value is not None:
            overrides[name] = tuple(value) if isinstance(value, list) else value
    return DEFAULT_ROBOT.with_overrides(**overrides)


def noise_config(scenario: m.Scenario) -> NoiseConfig:
    """The noise levels of the scenario's `noise:` (the defaults, off, or a mapping)."""
    setting = scenario.noise
    if setting is None or setting is True:
        return NoiseConfig()
    if setting is False:
        return NoiseConfig.off()
    return NoiseConfig(**setting.model_dump())


def checked_faults(scenario: m.Scenario, robot: RobotConfig, errors: _Errors) -> tuple[Fault, ...]:
    """The compiled faults; a ranger stuck at a number of cm must be a reading the ranger can give."""
    low, high = round(robot.ranger_min * 100), round(robot.ranger_max * 100)
    for k, item in enumerate(scenario.faults):
        if (
            item.ranger is not None
            and isinstance(item.ranger.stuck, int)
            and not low <= item.ranger.stuck <= high
        ):
            errors.add(
                ("faults", k, "ranger", "stuck"),
                f"faults[{k}].ranger.stuck must be a reading the ranger can give, {low}..{high} cm "
                f"(got {item.ranger.stuck}); say `min` or `max` for its ends",
            )
    return compile_faults(scenario.faults)
