"""The agent interface: observation in, two motor commands out."""

from __future__ import annotations

from typing import Protocol, runtime_checkable

from bt_linebot.robot.config import RobotConfig
from bt_linebot.sim.observation import Observation


@runtime_checkable
class Agent(Protocol):
    """Anything that drives the robot.

    ``reset`` is called once before a run with the robot's nominal constants (its spec sheet, which
    the real robot's programmer also has: wheel base, wheel size, encoder resolution), never the
    simulator's state. ``act`` is called every control period.
    """

    def reset(self, robot: RobotConfig) -> None:
        """Prepare for a new run."""
        ...

    def act(self, observation: Observation) -> tuple[float, float]:
        """Return the (left, right) motor commands in -100..100."""
        ...

    @property
    def label(self) -> str:
        """A short name of what the agent is doing now (the active behaviour), for traces and plots."""
        ...

    def belief(self) -> dict[str, object]:
        """What the agent itself believes (e.g. ``{"laps": 2}``), reported next to the referee's view."""
        ...
