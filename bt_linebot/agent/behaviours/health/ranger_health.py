"""Ranger health: a reading that stays put while the robot's own motion says it must change."""

from __future__ import annotations

import math

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import LinebotBehaviour, PortInformation, Status, port, wrap_angle

FRONT = 1
NAMES = ("left", "front", "right")


class RangerHealth(LinebotBehaviour):
    """Detect a stuck ranger from the robot's motion, mask it, and estimate the front from the sides.

    Rules, on the raw readings (a reading that changes makes its ranger healthy again at once):

    * **constant against the motion**: a reading above the minimum and under the maximum that has
      not changed by a single cm while the robot turned ``stuck_turn`` degrees (odometry; a beam
      sweeping that far over anything real reads another distance; at the minimum the reading
      saturates, so it proves nothing), or, for the front ranger, while it drove
      ``stuck_travel`` metres forward (it drove toward what it sees: the distance must shrink).
      The ranger then reads the maximum (nothing seen), so obstacle handling runs on the others.
    * **a side at its minimum for long**: a side ranger unchanged at its minimum for
      ``side_travel`` of line following (no box stays at the body's corner that long; travel going
      round an obstacle, beside its wall, does not count).
    * **a close reading that was never approached**: while line following, a ranger whose very
      first reading is ``sudden_range`` cm or less (no scenario starts the robot against an
      obstacle) is not believed until it changes, so a ranger stuck at its minimum from the start
      does not send the robot round an obstacle that is not there (a side at its body's corner
      counts as close, too); driving ``stuck_travel`` forward with the front unchanged, or
      ``side_travel`` with a side unchanged at its minimum, then convicts it. (A jump to a close
      reading later is believed: an obstacle met on a curve enters the beam from the side.)
    * **blind front**: the front ranger reading nothing (or masked) while both side rangers see
      something within ``blind_side`` cm (an obstacle square ahead), or — when the front is
      already believed stuck — while line following one side reads its minimum (an obstacle at the
      body's front corner, touching it; also when the front has never read anything since the
      start, as a healthy front sees an obstacle on the line before the body touches it), is believed
      stuck at its maximum; the front reads the nearer side's distance, so the obstacle manoeuvre
      still starts instead of the robot pushing against the obstacle.

    Runs after ``UpdateOdometry`` and before ``ReadSensors``, writing the repaired observation back.
    Always succeeds.
    """

    INPUT_PORTS: dict[str, PortInformation] = {
        "stuck_turn": port(
            float,
            45.0,
            "Degrees turned with an unchanged reading that make a ranger stuck.",
            low=1.0,
            high=360.0,
        ),
        "stuck_travel": port(
            float,
            0.10,
            "Forward travel (m) with an unchanged front reading that makes it stuck.",
            low=0.0,
            high=2.0,
        ),
        "sudden_range": port(
            int, 15, "Range (cm) not believed when a ranger reads it first (from nothing).", low=0, high=100
        ),
        "side_travel": port(
            float,
            0.5,
            "Line-following travel (m) with a side ranger unchanged at its minimum that makes it stuck.",
            low=0.0,
            high=10.0,
        ),
        "blind_side": port(
            int, 25, "Side range (cm) both sides must see for a silent front to be blind.", low=0, high=100
        ),
    }
    READS = (keys.OBSERVATION, keys.POSE, keys.DISTANCE, keys.ROBOT, keys.HEALTH, keys.OBSTACLE_ACTIVE)
    WRITES = (keys.OBSERVATION,)
    SERVICE = True

    def configure(self) -> None:
        """The ranger's limits from the spec sheet."""
        robot = self.read(keys.ROBOT)
        self._min_cm = round(robot.ranger_min * 100)
        self._max_cm = round(robot.ranger_max * 100)
        self._stuck_turn = math.radians(self.p.stuck_turn)
        self.reset_state()

    def reset_state(self) -> None:
        """Every ranger healthy, no history."""
        self._value: list[int | None] = [None, None, None]
        self._since_distance = [0.0, 0.0, 0.0]
        self._since_following = [0.0, 0.0, 0.0]  # travel since unchanged and line following
        self._turned = [0.0, 0.0, 0.0]
        self._masked = [False, False, False]
        self._has_changed = [False, False, False]
        self._untrusted = [False, False, False]
        self._heading: float | None = None

    def _word(self, cm: int) -> str:
        return "min" if cm == self._min_cm else ("max" if cm == self._max_cm else str(cm))

    def step(self) -> Status:
        """Update the evidence, then publish the repaired ranges."""
        observation = self.read(keys.OBSERVATION)
        raw = observation.ranges
        d = self.read(keys.DISTANCE)
        heading = self.read(keys.POSE)[2]
        health = self.read(keys.HEALTH)
        turn = 0.0 if self._heading is None else abs(wrap_angle(heading - self._heading))
        self._heading = heading
        max_cm = self._max_cm
        following = not self.read(keys.OBSTACLE_ACTIVE)
        for k in range(3):
            if not following:
                self._since_following[k] = d
            previous = self._value[k]
            if raw[k] != previous:
                self._has_changed[k] = previous is not None
                # Only the first reading: an obstacle met on a curve enters the beam from the side
                # and may well appear close at once.
                self._untrusted[k] = following and raw[k] <= self.p.sudden_range and previous is None
                self._value[k] = raw[k]
                self._since_distance[k] = d
                self._since_following[k] = d
                self._turned[k] = 0.0
                if self._masked[k]:
                    self._masked[k] = False
                    health.clear(f"ranger[{k}]", observation.time)
                continue
            self._turned[k] += turn
            if self._masked[k] or raw[k] >= max_cm:
                continue
            travelled = k == FRONT and d - self._since_distance[k] >= self.p.stuck_travel
            # A reading at the minimum saturates (anything nearer reads the same), so turning beside
            # a wall that close does not contradict it: only a reading in range can be stuck by turning.
            turned = self._turned[k] >= self._stuck_turn and raw[k] > self._min_cm
            # ... unless the robot follows the line meanwhile: no obstacle stays at a side's corner
            # for side_travel of line following (the manoeuvre, where a wall does, is not counted).
            touching = (
                k != FRONT and raw[k] <= self._min_cm and d - self._since_following[k] >= self.p.side_travel
            )
            if turned or travelled or touching:
                self._masked[k] = True
                health.believe(f"ranger[{k}]", f"ranger[{k}] stuck {self._word(raw[k])}", observation.time)
        out = [max_cm if self._masked[k] or self._untrusted[k] else raw[k] for k in range(3)]
        side = min(out[0], out[2])
        both = out[0] <= self.p.blind_side and out[2] <= self.p.blind_side
        # A side ranger come down to its minimum is an obstacle at the body's front corner, touching
        # it (one that read its minimum from the start may itself be stuck).
        # Only for a front believed broken: a healthy front that reads nothing while a side is that
        # near is beside an obstacle already gone round (the end of the manoeuvre), not facing one.
        # Or for a front that has never read anything: a healthy one sees an obstacle on the line
        # before it reaches the body's corner.
        touching = (
            (self._masked[FRONT] or not self._has_changed[FRONT])
            and following
            and any(out[k] <= self._min_cm and self._has_changed[k] for k in (0, 2))
        )
        if out[FRONT] >= max_cm and (both or touching):
            out[FRONT] = side
            if raw[FRONT] >= max_cm and not self._masked[FRONT]:
                self._masked[FRONT] = True  # until it reads anything else
                health.believe(f"ranger[{FRONT}]", f"ranger[{FRONT}] stuck max", observation.time)
        ranges = (out[0], out[1], out[2])
        if ranges != raw:
            self.write(keys.OBSERVATION, observation._replace(ranges=ranges))
        return Status.SUCCESS
