"""Tight-curve recovery: the line vanished to one side, so turn hard toward that side until it is back."""

from __future__ import annotations

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import FAILURE, RUNNING, LinebotBehaviour, port, PortInformation, Status
from bt_linebot.agent.ground_history import CENTRE, LEFTMOST, RIGHTMOST


class TightCurveRecovery(LinebotBehaviour):
    """The paper's tight-curve routine.

    When no sensor sees the line, weigh the outer sensors' detections in the ground history by
    recency (newest ``size``, oldest 1) — only those within ``recent_distance`` metres of travel, and
    (``ignore_isolated``) only those a line leaving the bar explains (one line lit the reading, and
    the inner neighbour saw it too, or the outer sensor kept seeing it for several readings; see
    :meth:`~bt_linebot.agent.ground_history.GroundHistory.outer_weights`), so sensor noise does not
    fake a curve before or inside a track interruption. Readings with both outer sensors on the line (a line
    across the bar: the start line, a cross) are skipped, and (``since_centre``) so are the readings
    older than the line's last pass under the centre sensor: an outer detection the line has since
    come back from says nothing of where it left. If the heavier side weighs at least
    ``min_weight`` and ``dominance`` times the other, the line left on that side: steer with the
    error of that outer sensor (``-3`` left, ``+3`` right) multiplied by ``gain`` (the paper: 9),
    which saturates the motors
    into a spin toward the line. The side is chosen once and held until the line is seen again, so
    the decaying weights cannot hand over to gap crossing mid-turn.

    A line that left the bar in a curve leaves it through that outer sensor. With
    ``settled_distance`` set (0: never, the paper), outer detections the robot has driven on past
    — the inner sensors kept seeing the line for that much travel after the heavy side's outer
    sensor last did — are a curve or a corner already taken, and the line then ended under the
    middle of the bar: a track interruption. A gap 0.26 m after a 90-degree corner was taken for a
    tight curve toward the corner's side: the robot spun off the line's direction and gap
    crossing held the wrong heading across the gap.

    Returns FAILURE when the line is seen or neither side is heavy enough (a track interruption),
    RUNNING while turning.
    """

    INPUT_PORTS: dict[str, PortInformation] = {
        "gain": port(
            float, 9.0, "Error multiplier toward the heavy side (the paper: 9).", low=0.0, high=100.0
        ),
        "kp": port(float, 19.0, "Proportional gain, as in follow line.", low=0.0, high=200.0),
        "base_speed": port(float, 60.0, "Base motor command, as in follow line.", low=-100.0, high=100.0),
        "outer_weight": port(
            float, 3.0, "Weight of the outer sensors (the error they alone give).", low=0.0, high=10.0
        ),
        "min_weight": port(
            int, 150, "Recency weight one side needs to count as the line's side.", low=0, high=100_000
        ),
        "recent_distance": port(
            float, 0.20, "Only detections within this travel (m) count as recent.", low=0.0, high=5.0
        ),
        "ignore_isolated": port(
            bool, True, "Ignore outer detections no line leaving the bar explains (noise)."
        ),
        "since_centre": port(
            bool,
            True,
            "Ignore outer detections older than the line's last pass under the centre sensor.",
        ),
        "dominance": port(
            float, 2.0, "How many times the other side the heavy side must weigh.", low=1.0, high=100.0
        ),
        "settled_distance": port(
            float,
            0.0,
            "Travel (m) the inner sensors saw the line after the heavy side's outer one that makes "
            "the loss a track interruption (0: never).",
            low=0.0,
            high=5.0,
        ),
    }
    READS = (keys.LINE, keys.GROUND_HISTORY)
    WRITES = (keys.COMMAND,)

    def initialise(self) -> None:
        """A new activation chooses its side afresh."""
        self._side = 0

    def reset_state(self) -> None:
        """No side chosen."""
        self._side = 0

    def step(self) -> Status:
        """Turn toward the side the line was last seen on, or fail."""
        if True in self.read(keys.LINE):
            self._side = 0
            return FAILURE
        if not self._side:
            history = self.read(keys.GROUND_HISTORY)
            left, right = history.outer_weights(
                self.p.recent_distance, self.p.ignore_isolated, True, self.p.since_centre
            )
            heavy = max(left, right)
            if heavy < self.p.min_weight or heavy < self.p.dominance * min(left, right):
                return FAILURE  # no curve, or no clear side: hold the heading instead
            side = -1 if left > right else 1
            if self.p.settled_distance > 0.0:
                seen = history.last_seen
                outer = seen[LEFTMOST if side < 0 else RIGHTMOST]
                if (
                    max(seen[LEFTMOST + 1], seen[CENTRE], seen[RIGHTMOST - 1]) - outer
                    >= self.p.settled_distance
                ):
                    return FAILURE  # driven on past that side's detections: the line ended
            self._side = side
        error = self._side * self.p.outer_weight * self.p.gain
        turn = self.p.kp * error
        base = self.p.base_speed
        self.write(keys.COMMAND, (base + turn, base - turn))
        return RUNNING
