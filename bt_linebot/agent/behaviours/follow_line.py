"""Follow the line: the paper's proportional controller on the line's position under the sensors."""

from __future__ import annotations

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent import port_checks
from bt_linebot.agent.behaviours.base import FAILURE, RUNNING, LinebotBehaviour, port, PortInformation, Status


class FollowLine(LinebotBehaviour):
    """P control on the mean weight of the sensors that see the line.

    The error ``e`` is the mean of ``weights`` over the sensors that see the line (leftmost first,
    so ``e < 0`` means the line is on the left). Motors: ``(base + kp*e, base - kp*e)``, so the
    wheel on the line's side slows and the robot turns toward it. Both are multiplied by
    ``/motors/speed_scale`` (the obstacle slow-down), which keeps the curvature and halves the speed.

    Returns FAILURE when no sensor sees the line (recovery and gap crossing take over), RUNNING
    otherwise.
    """

    INPUT_PORTS: dict[str, PortInformation] = {
        "kp": port(float, 19.0, "Proportional gain (the paper: 19).", low=0.0, high=200.0),
        "base_speed": port(
            float, 60.0, "Motor command at zero error (the paper: 60).", low=-100.0, high=100.0
        ),
        "weights": port(
            list[float],
            [-3.0, -1.0, 0.0, 1.0, 3.0],
            "Sensor weights, leftmost first.",
            low=-100.0,
            high=100.0,
        ),
    }
    READS = (keys.LINE, keys.SPEED_SCALE)
    WRITES = (keys.COMMAND,)
    PORT_CHECKS = (port_checks.five_weights,)

    def configure(self) -> None:
        """Check the weights (one per sensor)."""
        if len(self.p.weights) != 5:
            raise ValueError(f"{self.name}: weights needs 5 values, got {len(self.p.weights)}")
        self._weights = tuple(float(w) for w in self.p.weights)

    def step(self) -> Status:
        """Steer toward the line, or fail when it is not seen."""
        line = self.read(keys.LINE)
        total = 0.0
        seen = 0
        for bit, weight in zip(line, self._weights):
            if bit:
                total += weight
                seen += 1
        if not seen:
            return FAILURE
        error = total / seen
        scale = self.read(keys.SPEED_SCALE)
        base = self.p.base_speed
        turn = self.p.kp * error
        self.write(keys.COMMAND, (scale * (base + turn), scale * (base - turn)))
        return RUNNING
