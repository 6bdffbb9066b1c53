"""Line-sensor health: an element that never changes while the others show it should have."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import LinebotBehaviour, PortInformation, Status, port

if TYPE_CHECKING:
    from bt_linebot.agent.health_belief import HealthBelief

SENSORS = 5
CENTRE = 2
INNER = (1, 2, 3)

ONE_LINE: frozenset[frozenset[int]] = frozenset(
    frozenset(s) for s in ((), (0,), (1,), (2,), (3,), (4,), (1, 2), (2, 3))
)
"""The lit sets one 2 cm line can make under the bar: one element, or two inner neighbours.

Inner neighbours are 12 mm apart, so a 2 cm line lights both when it lies between them; an outer
element is 24 mm from its neighbour, with a 4 mm band between where neither sees a line, so one line
never lights an outer element together with another.
"""


_INNER_SET = frozenset(INNER)

# The lit set of each reading while no element is masked (the usual case), looked up, not built.
_LIT: dict[tuple[bool, ...], frozenset[int]] = {}


def _lit(bits: tuple[bool, ...], masked: list[bool]) -> frozenset[int]:
    if True not in masked:
        found = _LIT.get(bits)
        if found is None:
            found = _LIT[bits] = frozenset(i for i in range(SENSORS) if bits[i])
        return found
    return frozenset(i for i in range(SENSORS) if bits[i] and not masked[i])


class LineSensorHealth(LinebotBehaviour):
    """Detect a stuck line element, mask it, and give the rest of the tree a reading it can use.

    Rules, each on the raw bits (an element that changes is healthy again at once):

    * **stuck at 1**: an element lit for at least ``min_lit_distance`` of travel that, for
      ``lit_readings`` readings in a row, is the one element too many: the reading is no single
      line's (see :data:`ONE_LINE`), has a dark element between lit ones (paint wider than a line,
      like the start line met at an angle, lights neighbours side by side), and would be one line's
      without it (``10100`` with the line under the centre: the outer left is the odd one). Readings
      count only while the robot moves and follows the line.
    * **stuck at 0, inner element**: ``dark_events`` times the line passed over it unseen: the
      elements on both sides of it lit at once (both lit for less than ``min_lit_distance``: a bar
      passing), or the line seen next to it on one side and then,
      within ``cross_distance`` of travel, next to it on the other.
    * **stuck at 0, outer element**: a full bar passed (the three inner elements lit at once, which
      no single line does, and the far outer element too) and the line went on under the middle —
      the start line or a cross, not a sharp corner's paint, after which the line is lost — while
      this outer element stayed dark, as it had for ``outer_dark_distance`` of travel or since the
      run began (a robot placed just before the start line crosses it square, where a healthy
      outer element sees it).
    * **stuck at 0, outer element dark since the start**: the line drifted out to its neighbour
      alone (stable readings, a flipped bit as it leaves allowed) and vanished, which a healthy
      outer element sees; the robot is placed past the start line, so without this rule the
      first curve its way, before any bar, would be crossed straight.

    A masked element reads what the others imply: lit under a bar across it (elements lit on
    both sides; for an outer element, on the reading that ends a full bar passing, so the lap check
    sees all five within its window), and lit while no other sees the line
    within ``infer_distance`` of travel after its neighbour last did (the line passed from the
    neighbour onto it; for the centre, only after a reading of its neighbours alone, seen twice
    in a row: paint reaching farther went out that way, and one reading may be a flipped bit; for
    an outer element, only when the line was moving outward: drifting out
    to the neighbour alone, or sweeping onto it (seen there twice or more, for ``sweep_distance``
    at most) within ``cross_distance`` before it vanished, as at a sharp corner, or when the paint
    last seen was wider than a line, reached this side and not the far outer element (a sharp
    corner turning this way); a line that vanishes where it was,
    in a gap, is not followed out; nor is a bit flipped in a gap, or two jumping over the middle: a
    sweep is readings that follow one another, step by step; once inferred, the line stays on the
    element through one stray reading). Only a convicted element is repaired: a healthy robot's
    readings pass untouched, so a run without faults is bit for bit the run without this node. So
    line following
    runs on four elements with the lost one's position re-weighted in, the ground history records
    the line where it went, and the start line still lights all five for the lap check.

    Runs after ``UpdateOdometry`` (it measures travel) and before ``ReadSensors``, writing the
    repaired observation back. Always succeeds.
    """

    INPUT_PORTS: dict[str, PortInformation] = {
        "lit_readings": port(
            int, 3, "Readings in a row an element must be the odd one lit (stuck at 1).", low=1, high=100
        ),
        "min_lit_distance": port(
            float, 0.03, "Travel (m) an element must stay lit before it can be stuck at 1.", low=0.0, high=1.0
        ),
        "dark_events": port(
            int, 2, "Times the line must pass an inner element unseen (stuck at 0).", low=1, high=20
        ),
        "cross_distance": port(
            float, 0.02, "Travel (m) within which the line passing an element counts.", low=0.0, high=0.2
        ),
        "sweep_distance": port(
            float,
            0.03,
            "Travel (m) the line may stay on an outer element's neighbour and still sweep onto it.",
            low=0.0,
            high=0.2,
        ),
        "outer_dark_distance": port(
            float,
            0.3,
            "Travel (m) an outer element must be dark before a bar convicts it.",
            low=0.0,
            high=5.0,
        ),
        "infer_distance": port(
            float,
            0.03,
            "Travel (m) after its neighbour that a masked element reads the line.",
            low=0.0,
            high=0.2,
        ),
    }
    READS = (keys.OBSERVATION, keys.DISTANCE, keys.HEALTH, keys.OBSTACLE_ACTIVE)
    WRITES = (keys.OBSERVATION,)
    SERVICE = True

    def reset_state(self) -> None:
        """Every element healthy, no history."""
        self._prev: tuple[bool, ...] | None = None
        self._prev_distance = 0.0
        self._changed_at = [0.0] * SENSORS
        self._ever_changed = [False] * SENSORS
        self._lit_evidence = [0] * SENSORS
        self._dark_evidence = [0] * SENSORS
        self._masked = [False] * SENSORS
        self._both_sides = [False] * SENSORS
        self._in_bar = [False] * SENSORS
        self._bar_other = [False] * SENSORS
        self._bar_self = [False] * SENSORS
        self._bar_end = [False] * SENSORS
        # The last non-empty reading of the healthy elements, where, and the one before it.
        self._last: frozenset[int] = frozenset()
        self._last_at = -math.inf
        self._last_since = -math.inf
        self._run_set: frozenset[int] = frozenset()
        self._run = 0
        self._stable: frozenset[int] = frozenset()
        self._stable_before: frozenset[int] = frozenset()
        self._before: frozenset[int] = frozenset()
        self._before_at = -math.inf
        self._before_since = -math.inf
        # A masked outer element inferred lit: until when (travel), and lit readings in a row since.
        self._onto_until = [-math.inf] * SENSORS
        self._onto_seen = [0] * SENSORS

    def step(self) -> Status:
        """Update the evidence, then publish the repaired reading."""
        observation = self.read(keys.OBSERVATION)
        raw = observation.line
        d = self.read(keys.DISTANCE)
        health = self.read(keys.HEALTH)
        if self._prev is None:
            self._prev = raw
            self._changed_at = [d] * SENSORS
        changed = [i for i in range(SENSORS) if raw[i] != self._prev[i]] if raw != self._prev else []
        for i in changed:
            self._changed_at[i] = d
            self._ever_changed[i] = True
            self._lit_evidence[i] = 0
            self._dark_evidence[i] = 0
            if self._masked[i]:
                self._masked[i] = False
                health.clear(f"line_sensor[{i}]", observation.time)
        moved = d != self._prev_distance
        self._prev = raw
        self._prev_distance = d
        # Evidence is taken only while following the line: going round an obstacle the robot meets
        # lines at any angle and turns on the spot across them, so a line can sweep past a healthy
        # element between two readings, and its silence there says nothing.
        following = not self.read(keys.OBSTACLE_ACTIVE)
        self._stuck_lit(raw, d, health, observation.time, moved and following)
        self._stuck_dark(raw, d, health, observation.time, following)
        line = self._repaired(raw, d)
        if line != raw:
            self.write(keys.OBSERVATION, observation._replace(line=line))
        return Status.SUCCESS

    def _convict(self, i: int, value: int, health: HealthBelief, time: float) -> None:
        self._masked[i] = True
        health.believe(f"line_sensor[{i}]", f"line_sensor[{i}] stuck {value}", time)

    def _stuck_lit(
        self, raw: tuple[bool, ...], d: float, health: HealthBelief, time: float, counts: bool
    ) -> None:
        lit = _lit(raw, self._masked)
        odd = -1
        # Only a reading with a dark element between lit ones: paint wider than a line (the start
        # line met at an angle, a corner) lights neighbours side by side and looks like one too many.
        if lit not in ONE_LINE and max(lit) - min(lit) + 1 > len(lit):
            candidates = [
                i for i in lit if lit - {i} in ONE_LINE and d - self._changed_at[i] >= self.p.min_lit_distance
            ]
            if candidates:
                odd = min(candidates, key=lambda i: self._changed_at[i])  # lit the longest
        evidence = self._lit_evidence
        if odd < 0:
            evidence[:] = [0] * SENSORS
        else:
            kept = evidence[odd]
            evidence[:] = [0] * SENSORS
            evidence[odd] = kept
        if odd >= 0 and counts:  # readings at rest repeat one another: only a moving bar is evidence
            self._lit_evidence[odd] += 1
            if self._lit_evidence[odd] >= self.p.lit_readings:
                self._convict(odd, 1, health, time)

    def _stuck_dark(
        self, raw: tuple[bool, ...], d: float, health: HealthBelief, time: float, following: bool
    ) -> None:
        masked = self._masked
        lit = _lit(raw, masked)
        changed_at = self._changed_at
        fresh = self.p.min_lit_distance
        for i in INNER:
            if raw[i] or masked[i]:
                self._both_sides[i] = False
                continue
            # Both neighbours lit at once, freshly (a bar passing; one lit for long may itself be stuck).
            both_sides = (
                (i - 1) in lit
                and d - changed_at[i - 1] < fresh
                and (i + 1) in lit
                and d - changed_at[i + 1] < fresh
            )
            crossed = False
            if lit and self._last and d - self._last_at <= self.p.cross_distance:
                left_then_right = max(self._last) == i - 1 and min(lit) == i + 1
                right_then_left = min(self._last) == i + 1 and max(lit) == i - 1
                crossed = left_then_right or right_then_left
            arrived = both_sides and not self._both_sides[i]  # one event per bar passing
            self._both_sides[i] = both_sides
            if (arrived or crossed) and following:
                self._dark_evidence[i] += 1
                if self._dark_evidence[i] >= self.p.dark_events:
                    self._convict(i, 0, health, time)
        self._bar_end = [False] * SENSORS
        bar = _INNER_SET <= lit
        for i, other in ((0, 4), (4, 0)):
            if bar:
                self._in_bar[i] = True
                self._bar_other[i] = self._bar_other[i] or other in lit
                self._bar_self[i] = self._bar_self[i] or (raw[i] and not masked[i])
                continue
            if not self._in_bar[i]:
                continue
            # A bar passed over the middle: if the far outer element saw it, this one did not, and
            # the line goes on under the middle, it was a full bar (the start line, a cross), not
            # a corner's paint (after which the line is lost), and this element missed it.
            goes_on = lit in ONE_LINE and CENTRE in lit  # the line under the middle, not a flipped bit
            if goes_on and following and self._bar_other[i] and not self._bar_self[i]:
                # Dark for long, or since the run began: a robot placed just before the start line
                # crosses it square, where a healthy outer element sees it.
                dark_long = d - self._changed_at[i] >= self.p.outer_dark_distance or not self._ever_changed[i]
                if masked[i] or (dark_long and not raw[i]):
                    if not masked[i]:
                        self._convict(i, 0, health, time)
                    self._bar_end[i] = True
            self._in_bar[i] = self._bar_other[i] = self._bar_self[i] = False
        if not lit and following:
            self._drifted_out_unseen(raw, health, time)
        if lit and lit != self._last:
            self._before, self._before_at, self._before_since = self._last, self._last_at, self._last_since
            self._last_since = d
        if lit:
            self._last, self._last_at = lit, d
            # The stable readings: a lit set seen twice in a row or more (one may be a flipped bit).
            self._run = self._run + 1 if lit == self._run_set else 1
            self._run_set = lit
            if self._run == 2 and lit != self._stable:
                self._stable_before, self._stable = self._stable, lit

    def _drifted_out_unseen(self, raw: tuple[bool, ...], health: HealthBelief, time: float) -> None:
        # The line drifted out to an outer element's neighbour alone (stable readings) and vanished,
        # and that outer element has never lit since the run began: a healthy one sees a line
        # leaving the bar its way (the 4 mm band between them takes a reading at most), so it is
        # dead. Convicted at once, the drift rule of the repair lights it now, so the robot turns
        # after the line instead of crossing a curve straight (the challenges place the robot past
        # the start line: without this, the first curve its way comes before any bar).
        for i, inner in ((0, 1), (4, 3)):
            if self._masked[i] or self._ever_changed[i] or raw[i]:
                continue
            if self._drifted_to(inner):
                self._convict(i, 0, health, time)

    def _drifted_to(self, inner: int) -> bool:
        """Whether the line last stepped from ``inner`` and the centre to ``inner`` alone.

        In stable readings (each seen twice in a row), the last reading showing it, or a one-off
        right after it: a bit that flips as the line leaves the bar is common enough to matter.
        """
        if self._stable != {inner} or self._stable_before != {inner, CENTRE}:
            return False
        if self._last & self._stable:
            return True
        return (
            self._run == 1
            and bool(self._before & self._stable)
            and self._last_since - self._before_at <= self.p.cross_distance
        )

    def _repaired(self, raw: tuple[bool, ...], d: float) -> tuple[bool, ...]:
        masked = self._masked
        # Only a convicted element is repaired: a healthy robot's readings pass untouched, so a run
        # without faults is the run of a tree without this node, bit for bit.
        if True not in masked:
            return raw
        lit = _lit(raw, masked)
        out = [raw[i] and not masked[i] for i in range(SENSORS)]
        recent = d - self._last_at <= self.p.infer_distance
        for i in range(SENSORS):
            if not masked[i]:
                continue
            if i in INNER:
                bar = any(j < i for j in lit) and any(j > i for j in lit)
                # The centre only from its neighbours alone (paint reaching past one, ``00011``,
                # went out that way), seen twice (once is likely a flipped bit): a line inferred
                # under the centre would hide where it left the bar from tight-curve recovery's
                # since_centre. (The same rule for the inner left and right lost more runs on
                # challenge 4 than it saved: they steer, and since_centre does not read them.)
                neighbour = (i - 1) in self._last or (i + 1) in self._last
                if i == CENTRE:
                    neighbour = self._run >= 2 and bool(self._last) and self._last <= {i - 1, i + 1}
                onto = not lit and recent and neighbour
            else:
                inner = 1 if i == 0 else 3
                bar = self._bar_end[i]  # the full bar's last reading: it went over this element too
                # The line was moving out: the reading before the last lay farther in. Either it
                # drifted out to the neighbour alone, or it swept out onto the neighbour within
                # cross_distance before vanishing (a sharp corner: the bar crossing the new line).
                last, before = self._last, self._before
                if self._onto_until[i] >= d:
                    # Inferring the line on it: nothing seen, or one reading (a flipped bit, most
                    # likely: the line went out this way), does not end it; two in a row do.
                    self._onto_seen[i] = self._onto_seen[i] + 1 if lit else 0
                    if self._onto_seen[i] < 2:
                        out[i] = True
                        continue
                    self._onto_until[i] = -math.inf
                if not last or lit or not recent:
                    out[i] = bar
                    continue
                moved = bool(before) and (
                    sum(before) / len(before) > sum(last) / len(last)
                    if i == 0
                    else sum(before) / len(before) < sum(last) / len(last)
                )
                # ... from a reading just before it: a bit flipped in a gap, after nothing, is no sweep;
                # seen for sweep_distance at most, and twice at least unless the reading before was
                # a brief step too (a corner's paint lights the pair for a line's width; one reading
                # after the line stood still is the line's end in a gap, cut at a slant).
                steady = self._run >= 2 or self._before_at - self._before_since <= self.p.cross_distance
                swept = (
                    steady
                    and self._last_at - self._last_since <= self.p.sweep_distance
                    and self._last_since - self._before_at <= self.p.cross_distance
                )
                # ... on this element's side of the bar (a corner the other way lights the middle too).
                near_side = max(last) <= CENTRE if i == 0 else min(last) >= CENTRE
                # A drift: the line stepped from the neighbouring pair to the neighbour alone, in
                # stable readings (each seen twice in a row: one reading may be a flipped bit).
                drift = self._drifted_to(inner)
                # ... step by step: a line jumping over the middle is two flipped bits, not a sweep.
                adjacent = bool(before) and (
                    min(before) <= max(last) + 1 if i == 0 else max(before) >= min(last) - 1
                )
                sweep = swept and adjacent and inner in last and moved and near_side and len(before) <= 2
                # Paint wider than a line (three or more lit) that reached this side and not the far
                # outer element: a sharp corner turning this way (one the other way lights the far one).
                far = 4 if i == 0 else 0
                # The paint may have shrunk to its last element this side just before it vanished.
                paint = last
                if (
                    len(last) < 3
                    and last <= before
                    and self._last_since - self._before_at <= self.p.cross_distance
                ):
                    paint = before
                wide = len(paint) >= 3 and inner in last and far not in paint and not masked[far]
                onto = drift or sweep or wide
                if onto:
                    self._onto_until[i], self._onto_seen[i] = self._last_at + self.p.infer_distance, 0
            out[i] = bar or onto
        return tuple(out)
