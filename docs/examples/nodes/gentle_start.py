"""A behaviour node of your own, outside the bt_linebot package: a gentle start.

Load it with ``--nodes docs/examples/nodes/gentle_start.py`` (or install a package that lists the
module under the entry-point group ``bt_linebot.nodes``) and use it in a tree as ``<GentleStart/>``.
"""

from __future__ import annotations

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import LinebotBehaviour, PortInformation, Status, port


class GentleStart(LinebotBehaviour):
    """Ramp the motor commands up over the first ``ramp_time`` seconds of the run (sim time).

    Full commands from a standstill make the wheels slip; this scales ``/motors/command`` from
    ``start_scale`` at time 0 up to 1 at ``ramp_time``, and leaves it alone after. Put it after the
    driving nodes and before ``ApplyMotors``. Always succeeds.
    """

    INPUT_PORTS: dict[str, PortInformation] = {
        "ramp_time": port(float, 1.0, "Seconds (sim time) to reach full commands.", low=0.0, high=10.0),
        "start_scale": port(float, 0.3, "Share of the commands at time 0.", low=0.0, high=1.0),
    }
    READS = (keys.TIME, keys.COMMAND)
    WRITES = (keys.COMMAND,)
    SERVICE = True  # bookkeeping: never "what the robot is doing" in the agent's label

    def step(self) -> Status:
        """Scale this period's commands while the ramp lasts."""
        now = self.read(keys.TIME)
        if now < self.p.ramp_time:
            scale = self.p.start_scale + (1.0 - self.p.start_scale) * now / self.p.ramp_time
            left, right = self.read(keys.COMMAND)
            self.write(keys.COMMAND, (scale * left, scale * right))
        return Status.SUCCESS
