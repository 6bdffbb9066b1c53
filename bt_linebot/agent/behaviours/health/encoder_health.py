"""Encoder health: an encoder that counts nothing while its wheel is driven and the other one turns."""

from __future__ import annotations

import math

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import SUCCESS, LinebotBehaviour, port, PortInformation, Status

SIDES = ("left", "right")
DEVICES = tuple(f"encoder {side}" for side in SIDES)


class EncoderHealth(LinebotBehaviour):
    """Believe an encoder dead when it stands still while its wheel is driven; count for it.

    Each period the node runs the robot's nominal motor model (first order, ``motor_time_constant``,
    ``speed_at_100`` from the spec sheet) on the commands the tree sent last period, so it knows how
    far each wheel should have turned. An encoder whose count has not moved while its model wheel
    turned ``dead_distance`` metres, as the other encoder counted ``min_counts`` or more, is dead (a
    count is a quarter of a millimetre: a driven wheel cannot turn centimetres without one). From
    then on its count is the model's travel added to the last count it gave, so odometry runs on
    one encoder and the commanded speed; the other encoder is used as it is. A count that moves
    again makes the encoder healthy again (its counts continue from the estimate, without a jump).

    Runs first in the tree (before ``UpdateOdometry``), reading ``/motors/output`` as the last
    period's commands, and writes the repaired observation back. Always succeeds.
    """

    INPUT_PORTS: dict[str, PortInformation] = {
        "dead_distance": port(
            float,
            0.02,
            "Model wheel travel (m) without a count that makes an encoder dead.",
            low=0.001,
            high=1.0,
        ),
        "min_counts": port(int, 20, "Counts the other encoder must give meanwhile.", low=1, high=10000),
    }
    READS = (keys.OBSERVATION, keys.ROBOT, keys.OUTPUT, keys.HEALTH)
    WRITES = (keys.OBSERVATION,)
    SERVICE = True

    def configure(self) -> None:
        """The nominal motor model from the spec sheet."""
        robot = self.read(keys.ROBOT)
        self._per_count = robot.metres_per_count
        self._speed_per_command = robot.speed_at_100 / 100.0
        self._tau = robot.motor_time_constant
        self.reset_state()

    def reset_state(self) -> None:
        """No history: the next reading is the reference."""
        self._last_time: float | None = None
        self._raw = [0, 0]
        self._model_speed = [0.0, 0.0]
        # Per side: model travel (m) and the other side's counts since this count last moved.
        self._still_travel = [0.0, 0.0]
        self._other_counts = [0, 0]
        self._dead = [False, False]
        self._estimate = [0.0, 0.0]  # counts reported while dead (float, rounded down when reported)
        self._offset = [0, 0]  # reported - raw once healthy again

    def _model_travel(self, side: int, command: float, dt: float, decay: float) -> float:
        """The nominal wheel's travel over ``dt`` at ``command`` (exact first-order response).

        ``decay`` is ``exp(-dt / tau)``, the same for both wheels (computed once a period).
        """
        target = max(-100.0, min(100.0, command)) * self._speed_per_command
        v = self._model_speed[side]
        if self._tau > 0:
            travel = target * dt + (v - target) * self._tau * (1.0 - decay)
            self._model_speed[side] = target + (v - target) * decay
        else:
            travel = target * dt
            self._model_speed[side] = target
        return travel

    def step(self) -> Status:
        """Watch both encoders; report the dead one's count from the model."""
        observation = self.read(keys.OBSERVATION)
        raw = observation.encoders
        now = observation.time
        if self._last_time is None:
            self._last_time = now
            self._raw = [raw[0], raw[1]]
            return SUCCESS
        dt = now - self._last_time
        self._last_time = now
        commands = self.read(keys.OUTPUT)
        deltas = (raw[0] - self._raw[0], raw[1] - self._raw[1])
        decay = math.exp(-dt / self._tau) if self._tau > 0 else 0.0
        if deltas[0] and deltas[1] and not (self._dead[0] or self._dead[1]):
            # Both count (the usual period): only the model wheels move; the counts pass as they are.
            self._model_travel(0, commands[0], dt, decay)
            self._model_travel(1, commands[1], dt, decay)
            self._still_travel[0] = self._still_travel[1] = 0.0
            self._other_counts[0] = self._other_counts[1] = 0
            self._raw = [raw[0], raw[1]]
            offset = self._offset
            if offset[0] or offset[1]:
                self.write(
                    keys.OBSERVATION, observation._replace(encoders=(raw[0] + offset[0], raw[1] + offset[1]))
                )
            return SUCCESS
        health = self.read(keys.HEALTH)
        out = [raw[0], raw[1]]
        for k in (0, 1):
            travel = self._model_travel(k, commands[k], dt, decay)
            if deltas[k]:
                if self._dead[k]:
                    self._dead[k] = False
                    self._offset[k] = int(self._estimate[k]) - self._raw[k]
                    health.clear(DEVICES[k], now)
                self._still_travel[k] = 0.0
                self._other_counts[k] = 0
            else:
                self._still_travel[k] += abs(travel)
                self._other_counts[k] += abs(deltas[1 - k])
                if (
                    not self._dead[k]
                    and self._still_travel[k] >= self.p.dead_distance
                    and self._other_counts[k] >= self.p.min_counts
                ):
                    self._dead[k] = True
                    # Count the travel since the count stopped, then go on from the model.
                    self._estimate[k] = raw[k] + self._offset[k] + self._still_travel_signed(k)
                    health.believe(DEVICES[k], f"{DEVICES[k]} dead", now)
                elif self._dead[k]:
                    self._estimate[k] += travel / self._per_count
            out[k] = math.floor(self._estimate[k]) if self._dead[k] else raw[k] + self._offset[k]
        self._raw = [raw[0], raw[1]]
        if out[0] != raw[0] or out[1] != raw[1]:
            self.write(keys.OBSERVATION, observation._replace(encoders=(out[0], out[1])))
        return SUCCESS

    def _still_travel_signed(self, side: int) -> float:
        """The travel (counts) since the count stopped, signed by the wheel's current direction."""
        sign = 1.0 if self._model_speed[side] >= 0 else -1.0
        return sign * self._still_travel[side] / self._per_count
