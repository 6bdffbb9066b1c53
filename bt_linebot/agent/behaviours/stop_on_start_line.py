"""Stop on the start line: after the goal's last lap, come to rest with the axle over the line."""

from __future__ import annotations

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import (
    FAILURE,
    RUNNING,
    SUCCESS,
    LinebotBehaviour,
    port,
    PortInformation,
    Status,
)


class StopOnStartLine(LinebotBehaviour):
    """Once ``laps_total`` laps are counted, stop on the start line and stay stopped.

    The lap is counted when the sensor bar reaches the line, ``stop_offset`` metres ahead of the
    axle; the robot drives on that far (less what the motor lag will coast, ``v * tau``) and then
    commands zero. ``laps_total`` comes from the challenge's goal; -1 means never stop.

    Fails while laps remain; RUNNING while braking; SUCCESS once at rest (``/mission/done``).
    """

    INPUT_PORTS: dict[str, PortInformation] = {
        "laps_total": port(
            int, -1, "Laps after which to stop on the start line (-1: never).", low=-1, high=1000
        ),
        "stop_offset": port(
            float, 0.08, "Travel (m) after the lap's detection before stopping.", low=0.0, high=2.0
        ),
        "rest_speed": port(float, 0.005, "Speed (m/s) below which the robot is at rest.", low=0.0, high=1.0),
        "min_command": port(
            float, 30.0, "Least forward motor command while driving on to the line.", low=0.0, high=100.0
        ),
    }
    READS = (keys.LAPS, keys.LAP_DISTANCE, keys.DISTANCE, keys.SPEED, keys.ROBOT, keys.COMMAND)
    WRITES = (keys.COMMAND, keys.DONE)

    def configure(self) -> None:
        """The motors' lag."""
        self._tau = self.read(keys.ROBOT).motor_time_constant

    def reset_state(self) -> None:
        """Not braking."""
        self._braking = False

    def step(self) -> Status:
        """Drive on to the line, then stop."""
        total = self.p.laps_total
        if total < 0 or self.read(keys.LAPS) < total:
            return FAILURE
        v = self.read(keys.SPEED)[0]
        if not self._braking:
            travelled = self.read(keys.DISTANCE) - self.read(keys.LAP_DISTANCE)
            if travelled + max(v, 0.0) * self._tau < self.p.stop_offset:
                # Keep going straight: the bar is on the start line, there is nothing to steer by.
                left, right = self.read(keys.COMMAND)
                mean = max(0.5 * (left + right), self.p.min_command)
                self.write(keys.COMMAND, (mean, mean))
                return RUNNING
            self._braking = True
        self.write(keys.COMMAND, (0.0, 0.0))
        if abs(v) < self.p.rest_speed:
            self.write(keys.DONE, True)
            return SUCCESS
        return RUNNING
