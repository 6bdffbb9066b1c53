"""Micro-Rato constants (SPEC section 3), the single place they live.

A scenario may override any field under its ``robot:`` mapping (same names), and the noise levels
under its top-level ``noise:`` mapping, or switch noise off with ``noise: off``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace
from typing import Any


@dataclass(frozen=True)
class RobotConfig:
    """Physical constants of the robot. Lengths in metres, angles in degrees, times in seconds.

    Attributes:
        wheel_base: Distance between the wheels' contact points (robot library constant).
        wheel_diameter: Wheel diameter (robot library constant).
        encoder_counts: Encoder counts per wheel turn (100 pulses per motor turn, 1:10 gear).
        speed_at_100: Wheel surface speed at motor command 100 (robot library speed loop).
        motor_time_constant: First-order motor response time constant (CiberRato motor model).
        body_radius: The body is a circle of this radius, centred on the wheel axle midpoint.
        line_sensor_ahead: Distance of the row of line sensors ahead of the axle.
        line_sensor_spacing: ``d``: the five elements sit at lateral -3d, -d, 0, d, 3d (left to right).
        ranger_angles: Mounting angles of the three infrared rangers, counter-clockwise, in degrees,
            in the order the observation reports them (left, front, right).
        ranger_min: Shortest distance a ranger reports (from the body edge).
        ranger_max: Longest distance; also what is reported when nothing is seen.
        control_period: The agent is asked for motor commands this often.
        physics_substeps: Kinematic integration sub-steps per control period.
    """

    wheel_base: float = 0.165
    wheel_diameter: float = 0.0806
    encoder_counts: int = 1000
    speed_at_100: float = 0.633
    motor_time_constant: float = 0.070
    body_radius: float = 0.10
    line_sensor_ahead: float = 0.08
    line_sensor_spacing: float = 0.012
    ranger_angles: tuple[float, float, float] = (45.0, 0.0, -45.0)
    ranger_min: float = 0.08
    ranger_max: float = 0.80
    control_period: float = 0.010
    physics_substeps: int = 2

    @property
    def metres_per_count(self) -> float:
        """Wheel travel per encoder count (about 0.25 mm)."""
        return math.pi * self.wheel_diameter / self.encoder_counts

    @property
    def line_sensor_offsets(self) -> tuple[float, float, float, float, float]:
        """Lateral offsets of the five line sensors, left (+) to right (-), in metres."""
        d = self.line_sensor_spacing
        return (3 * d, d, 0.0, -d, -3 * d)

    def with_overrides(self, **overrides: Any) -> "RobotConfig":
        """Return a copy with some fields replaced (names as in the scenario's ``robot:`` mapping).

        Each value has its field's type already: the scenario validator checked it.
        """
        return replace(self, **overrides)

    @classmethod
    def field_names(cls) -> tuple[str, ...]:
        """Names a scenario may override."""
        return tuple(f.name for f in fields(cls))


@dataclass(frozen=True)
class NoiseConfig:
    """Seeded noise levels; every source can be switched off on its own (set it to 0).

    Attributes:
        motor: Relative standard deviation of the multiplicative noise on each wheel's speed.
        slip: Relative standard deviation of wheel slip: the wheel turns (encoders count it) but the
            ground moves by a slightly different amount, so odometry drifts.
        line_flip: Probability that one line-sensor bit reads inverted in a control period.
        range_sigma: Standard deviation of the ranger noise, in metres.
    """

    motor: float = 0.02
    slip: float = 0.01
    line_flip: float = 0.002
    range_sigma: float = 0.005

    @classmethod
    def off(cls) -> "NoiseConfig":
        """A noiseless configuration."""
        return cls(motor=0.0, slip=0.0, line_flip=0.0, range_sigma=0.0)

    @property
    def enabled(self) -> bool:
        """Whether any noise source is on."""
        return any(getattr(self, f.name) > 0 for f in fields(self))


DEFAULT_ROBOT = RobotConfig()
DEFAULT_NOISE = NoiseConfig()
