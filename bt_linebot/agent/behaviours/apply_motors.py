"""Apply motors: the command the active behaviour asked for becomes the two values the robot gets."""

from __future__ import annotations

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import RUNNING, clip, LinebotBehaviour, port, PortInformation, Status


class ApplyMotors(LinebotBehaviour):
    """Clip ``/motors/command`` to ``±max_command`` and write it to ``/motors/output``.

    The agent wrapper returns ``/motors/output`` to the simulator. It runs beside the driving part
    of the tree (in a parallel), every period, so it returns RUNNING: it is a service, not a task
    that finishes.
    """

    INPUT_PORTS: dict[str, PortInformation] = {
        "max_command": port(
            float, 100.0, "Largest motor command magnitude (the robot's: 100).", low=0.0, high=100.0
        ),
    }
    READS = (keys.COMMAND,)
    WRITES = (keys.OUTPUT,)
    SERVICE = True

    def step(self) -> Status:
        """Publish the clipped command."""
        left, right = self.read(keys.COMMAND)
        limit = self.p.max_command
        self.write(keys.OUTPUT, (clip(left, -limit, limit), clip(right, -limit, limit)))
        return RUNNING
