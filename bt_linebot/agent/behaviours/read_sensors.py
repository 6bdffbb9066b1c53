"""Sensing: the observation the wrapper left on the blackboard becomes line bits, ranges and history."""

from __future__ import annotations

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import SUCCESS, LinebotBehaviour, port, PortInformation, Status
from bt_linebot.agent.ground_history import GroundHistory


class ReadSensors(LinebotBehaviour):
    """Publish this period's line bits, ranges and time, and push the bits into the ground history.

    Runs after ``UpdateOdometry`` so that each history entry carries the odometry of its reading.
    Always succeeds.
    """

    INPUT_PORTS: dict[str, PortInformation] = {
        "history_size": port(
            int, 100, "Readings kept in the ground history (the paper: 100).", low=1, high=10_000
        ),
    }
    READS = (keys.OBSERVATION, keys.POSE, keys.DISTANCE)
    WRITES = (keys.TIME, keys.LINE, keys.RANGES, keys.GROUND_HISTORY)
    SERVICE = True

    def configure(self) -> None:
        """Install a history of the configured size if the one on the blackboard differs."""
        history = self.read(keys.GROUND_HISTORY)
        if history.size != self.p.history_size:
            self.write(keys.GROUND_HISTORY, GroundHistory(self.p.history_size))
        self._history: GroundHistory = self.read(keys.GROUND_HISTORY)

    def reset_state(self) -> None:
        """Start a new run with an empty history of the configured size."""
        if self._ports_loaded:
            self.write(keys.GROUND_HISTORY, GroundHistory(self.p.history_size))
            self._history = self.read(keys.GROUND_HISTORY)

    def step(self) -> Status:
        """Copy the observation's fields and record the line bits."""
        observation = self.read(keys.OBSERVATION)
        line = observation.line
        self.write(keys.TIME, observation.time)
        self.write(keys.LINE, line)
        self.write(keys.RANGES, observation.ranges)
        x, y, _ = self.read(keys.POSE)
        self._history.push(line, x, y, self.read(keys.DISTANCE))
        return SUCCESS
