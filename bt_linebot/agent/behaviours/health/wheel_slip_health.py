"""Wheel-slip health: odometry that turns steadily while the line says the robot goes straight."""

from __future__ import annotations

import math

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import (
    SUCCESS,
    LinebotBehaviour,
    port,
    PortInformation,
    Status,
    wrap_angle,
)

SIDES = ("left", "right")


def _centred(line: tuple[bool, ...]) -> bool:
    """The line under the centre element, alone or with one inner neighbour (not at a bar)."""
    return line[2] and not line[0] and not line[4] and not (line[1] and line[3])


def _slope(points: list[tuple[float, float]]) -> float | None:
    """Least-squares slope of heading against travel (None: no spread of travel)."""
    n = len(points)
    mean_d = sum(d for d, _ in points) / n
    mean_h = sum(h for _, h in points) / n
    spread = sum((d - mean_d) ** 2 for d, _ in points)
    if spread <= 0:
        return None
    return sum((d - mean_d) * (h - mean_h) for d, h in points) / spread


class WheelSlipHealth(LinebotBehaviour):
    """Measure a slipping wheel on the straights and scale its encoder counts to the ground's travel.

    A wheel that slips turns (its encoder counts it) but the ground moves less under it, so the
    odometry heading turns steadily toward that side: 5 % on one side turns it about 17 degrees a
    metre. The line tells the straights: while the line stays under the centre element (alone or
    with an inner neighbour) for ``straight_distance`` or more, the robot follows a line no curvier
    than the band it stays in, so the heading the encoders integrate over that stretch should not
    turn; its slope (least squares of heading against travel, so the wiggle of following does not
    count) is the slip's. Stretches that turn more than ``max_turn_rate`` are gentle curves and
    are left out. Once three straights or more, of ``evidence_distance`` together, agree (within
    ``agreement``) with the length-weighted median slope, a slope that
    means a slip of ``min_slip`` or more on one side (slope times wheel base) is believed
    (``wheel left slip 0.05``), and from then on that wheel's counts are scaled by ``1 - slip``, so
    odometry (the lap check, the obstacle manoeuvre) sees the ground's travel. The estimate keeps
    being refined; below ``min_slip`` nothing is believed and the counts pass untouched, so a run
    without a slipping wheel is the run of a tree without this node, bit for bit.

    Runs after ``EncoderHealth`` and before ``UpdateOdometry``, writing the repaired observation
    back. Always succeeds.
    """

    INPUT_PORTS: dict[str, PortInformation] = {
        "straight_distance": port(
            float,
            0.30,
            "Travel (m) with the line under the centre that makes a straight to measure.",
            low=0.05,
            high=5.0,
        ),
        "max_turn_rate": port(
            float,
            30.0,
            "Largest heading slope (degrees per metre) of a stretch taken as a straight.",
            low=1.0,
            high=360.0,
        ),
        "trim_distance": port(
            float,
            0.10,
            "Travel (m) left out at each end of a straight (a curve's approach).",
            low=0.0,
            high=1.0,
        ),
        "evidence_distance": port(
            float, 1.0, "Straight travel (m) measured before a slip is believed.", low=0.1, high=100.0
        ),
        "agreement": port(
            float,
            4.0,
            "Largest difference (degrees per metre) of a straight's slope from the median that agrees.",
            low=0.1,
            high=90.0,
        ),
        "min_slip": port(
            float, 0.02, "Least slip (fraction of the wheel's travel) believed.", low=0.001, high=0.5
        ),
    }
    READS = (
        keys.OBSERVATION,
        keys.ROBOT,
        keys.HEALTH,
        keys.OBSTACLE_ACTIVE,
        keys.POSE,
        keys.LAP_DISTANCE,
        keys.GROUND_HISTORY,
    )
    WRITES = (keys.OBSERVATION, keys.POSE)
    SERVICE = True

    def configure(self) -> None:
        """The odometry constants from the spec sheet."""
        robot = self.read(keys.ROBOT)
        self._per_count = robot.metres_per_count
        self._wheel_base = robot.wheel_base
        self._max_rate = math.radians(self.p.max_turn_rate)
        self._agreement = math.radians(self.p.agreement)
        self.reset_state()

    def reset_state(self) -> None:
        """No slip known, no stretch measured."""
        self._raw: tuple[int, int] | None = None
        self._heading = 0.0  # the raw counts' heading, unwrapped
        self._distance = 0.0
        self._new_stretch()
        self._straights: list[tuple[float, float]] = []  # (slope, length) of each straight measured
        self._travel = 0.0  # their length
        self._slip = [0.0, 0.0]
        self._out = [0.0, 0.0]  # reported counts (float: scaled increments)
        self._applied = 0.0  # the slip the counts and the pose were last corrected for
        # The wheels' travel (m) since the odometry was last anchored (the start, or a lap), and
        # the pose it was anchored at: a slip believed late corrects the pose for all of it.
        self._path: list[tuple[float, float]] = []
        self._anchor: tuple[float, float, float] = (0.0, 0.0, 0.0)
        self._anchor_lap = 0.0

    def _new_stretch(self) -> None:
        self._s0 = self._distance
        self._readings: list[tuple[float, float]] = []  # (travel, heading) along the stretch

    def step(self) -> Status:
        """Measure the straights; report the slipping wheel's counts scaled to the ground."""
        observation = self.read(keys.OBSERVATION)
        raw = observation.encoders
        lap = self.read(keys.LAP_DISTANCE)
        if self._raw is None or lap != self._anchor_lap:
            self._anchor, self._anchor_lap, self._path = self.read(keys.POSE), lap, []
        if self._raw is None:
            self._raw = (raw[0], raw[1])
            self._out = [float(raw[0]), float(raw[1])]
            return SUCCESS
        dl = (raw[0] - self._raw[0]) * self._per_count
        dr = (raw[1] - self._raw[1]) * self._per_count
        self._raw = (raw[0], raw[1])
        self._heading += (dr - dl) / self._wheel_base
        self._distance += 0.5 * (dl + dr)
        forward = dl > 0 and dr > 0
        if forward and _centred(observation.line) and not self.read(keys.OBSTACLE_ACTIVE):
            self._add_reading()
        else:
            self._end_stretch(observation.time)
        self._path.append((dl, dr))
        out, slip, per_count = self._out, self._slip, self._per_count
        out[0] += dl / per_count * (1.0 - slip[0])
        out[1] += dr / per_count * (1.0 - slip[1])
        if self._slip[0] or self._slip[1]:
            encoders = (math.floor(self._out[0] + 1e-9), math.floor(self._out[1] + 1e-9))
            self.write(keys.OBSERVATION, observation._replace(encoders=encoders))
        return SUCCESS

    def _add_reading(self) -> None:
        self._readings.append((self._distance, self._heading))

    def _end_stretch(self, time: float) -> None:
        readings = self._readings
        if readings:
            # Trim both ends: a curve begins to turn the robot before the line leaves the centre.
            trim = self.p.trim_distance
            first, last = readings[0][0] + trim, readings[-1][0] - trim
            kept = [(d, h) for d, h in readings if first <= d <= last]
            slope = _slope(kept) if len(kept) >= 3 and last - first >= self.p.straight_distance else None
            if slope is not None and abs(slope) <= self._max_rate:
                self._straights.append((slope, last - first))
                self._travel += last - first
                self._judge(time)
            self._new_stretch()

    def _judge(self, time: float) -> None:
        if self._travel < self.p.evidence_distance:
            return
        # The median (by length) slope: a stretch that took in some of a curve is an outlier. Only
        # believed when straights of evidence_distance agree with it: a slip turns every straight
        # alike, while the curves' leftovers scatter.
        ordered = sorted(self._straights)
        half, run = 0.5 * self._travel, 0.0
        slope = ordered[-1][0]
        for value, length in ordered:
            run += length
            if run >= half:
                slope = value
                break
        agreeing = [length for value, length in ordered if abs(value - slope) <= self._agreement]
        # ... and at least three of them: two stretches of one long gentle arc agree with each other.
        if len(agreeing) < 3 or sum(agreeing) < self.p.evidence_distance:
            return
        # Left wheel slipping: the encoders count more travel on the left than the ground made, so
        # the odometry turns right (a negative slope) on a straight.
        side = 0 if slope < 0 else 1
        slip = min(abs(slope) * self._wheel_base, 0.5)
        health = self.read(keys.HEALTH)
        if slip < self.p.min_slip:
            for k in (0, 1):
                if self._slip[k]:
                    self._slip[k] = 0.0
                    health.clear(f"wheel {SIDES[k]}", time)
            if self._applied:
                self._applied = 0.0
                self._replay()
            return
        self._slip[side], self._slip[1 - side] = slip, 0.0
        if abs(slip - self._applied) >= 0.005:
            self._applied = slip
            self._replay()
        if health.broken(f"wheel {SIDES[1 - side]}"):
            health.clear(f"wheel {SIDES[1 - side]}", time)
        health.believe(f"wheel {SIDES[side]}", f"wheel {SIDES[side]} slip {round(slip, 2):g}", time)

    def _replay(self) -> None:
        """Integrate the travel since the last anchor again with the slip now believed; move the pose.

        The midpoint integration of ``UpdateOdometry``, on the scaled travel; the ground history
        moves with the pose, as on a lap's re-anchoring.
        """
        x, y, heading = self._anchor
        kl, kr = 1.0 - self._slip[0], 1.0 - self._slip[1]
        base = self._wheel_base
        for dl, dr in self._path:
            dl, dr = dl * kl, dr * kr
            ds = 0.5 * (dl + dr)
            dtheta = (dr - dl) / base
            mid = heading + 0.5 * dtheta
            x += ds * math.cos(mid)
            y += ds * math.sin(mid)
            heading += dtheta
        heading = wrap_angle(heading)
        old = self.read(keys.POSE)
        self.read(keys.GROUND_HISTORY).reanchor(old, (x, y, heading))
        self.write(keys.POSE, (x, y, heading))
