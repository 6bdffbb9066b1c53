"""The paper's ground buffer: the last readings of the five line sensors, newest first.

The author kept 100 entries and scanned them for two things: a recency-weighted count of the outer
sensors' detections (to tell a tight curve from a track interruption) and "all sensors saw the line
recently" (a perpendicular line). Here each entry also remembers the odometry at that reading, so a
window the author counted in loop iterations can be a distance instead, and so the heading the robot
held while it still saw the line can be recovered when the line disappears.

The buffer is one mutable object stored once on the blackboard (``/history/ground``) and updated in
place: pushing a reading costs no blackboard write.
"""

from __future__ import annotations

import math

SENSORS = 5
"""Line sensors per reading, leftmost first."""

LEFTMOST = 0
"""Index of the outermost left sensor (the author's ``G_ML``)."""
RIGHTMOST = SENSORS - 1
"""Index of the outermost right sensor (the author's ``G_MR``)."""
CENTRE = SENSORS // 2
"""Index of the centre sensor."""


def _middle_only(bits: tuple[bool, ...]) -> bool:
    """Whether the centre sensor sees the line and neither outer one does."""
    return bits[CENTRE] and not bits[LEFTMOST] and not bits[RIGHTMOST]


def _one_run(bits: tuple[bool, ...]) -> bool:
    """Whether the sensors that see the line are side by side (no dark sensor between two lit ones)."""
    lit = [i for i, bit in enumerate(bits) if bit]
    return not lit or lit[-1] - lit[0] + 1 == len(lit)


ONE_LINE: dict[tuple[bool, ...], bool] = {
    tuple(bool(n >> (SENSORS - 1 - i) & 1) for i in range(SENSORS)): False for n in range(1 << SENSORS)
}
"""Every reading, mapped to whether one line could light it: its lit sensors form one run.

A line (2 cm) is narrower than the gap between two sensors plus a sensor (the outer and inner ones
are 2.4 cm apart), so one line lights one sensor or two neighbours, never two with a dark one
between them. A reading such as ``10100`` (the centre on the line, the outer left on, the inner
left dark) is a flipped bit or a second line, and says nothing about a curve.
"""
for _reading in ONE_LINE:
    ONE_LINE[_reading] = _one_run(_reading)

SWEEP_DISTANCE = 0.02
"""Travel (m) within which an outer detection must have its inner neighbour lit to be a line leaving.

The band where a line lights neither the inner nor the outer sensor is 4 mm wide (line centre 22 to
26 mm off the bar's middle); 2 cm of travel covers crossing it at any angle the track makes.
"""

DARK_DISTANCE = 0.015
"""Travel (m) without any sensor on the line that parts an outer detection from the line followed.

A line leaving the bar is dark only while it crosses the 4 mm band between the inner and the outer
sensor: a few millimetres of travel in a curve tight enough to lose it. Sensor noise in a track
interruption comes after centimetres of darkness.
"""

LONG_RUN = 4
"""Consecutive readings of an outer sensor that count as a line even with no inner detection near.

Three flips of the same bit in a row come once in 10**8 periods at the default noise, but once in
10**6 at five times it: challenge 4, seed 13 at 5x flips read ``00001`` three times in a row inside
a track interruption and spun the robot round. Four in a row is once in 10**8 periods at 5x.
"""


class GroundHistory:
    """A ring buffer of line readings with the odometry at each.

    Args:
        size: Number of readings kept (the paper: 100).
    """

    __slots__ = ("size", "_bits", "_x", "_y", "_distance", "_head", "count", "last_seen")

    def __init__(self, size: int = 100) -> None:
        if size < 1:
            raise ValueError("a ground history needs at least one entry")
        self.size = size
        self._bits: list[tuple[bool, ...]] = [(False,) * SENSORS] * size
        self._x = [0.0] * size
        self._y = [0.0] * size
        self._distance = [0.0] * size
        self._head = -1  # index of the newest entry
        self.count = 0  # readings pushed so far (saturates at size)
        # Odometry distance at which each sensor last saw the line (-inf: never).
        self.last_seen = [-math.inf] * SENSORS

    def clear(self) -> None:
        """Forget every reading."""
        self.__init__(self.size)  # type: ignore[misc]  # re-running __init__ is the one definition of empty

    def forget_readings(self) -> None:
        """Forget the readings (the paper's buffer) but not where each sensor last saw the line.

        After a manoeuvre whose readings say nothing of the line's shape (the sweep onto the line
        after an obstacle), recovery must not weigh them; the straight detector and the lap check
        go on by ``last_seen`` as before.
        """
        last_seen = self.last_seen
        self.clear()
        self.last_seen = last_seen

    def push(self, bits: tuple[bool, ...], x: float, y: float, distance: float) -> None:
        """Record one reading.

        Args:
            bits: The five line bits, leftmost first.
            x: Odometry x at this reading.
            y: Odometry y at this reading.
            distance: Odometry distance travelled at this reading.
        """
        head = self._head + 1
        if head == self.size:
            head = 0
        self._head = head
        self._bits[head] = bits
        self._x[head] = x
        self._y[head] = y
        self._distance[head] = distance
        if self.count < self.size:
            self.count += 1
        if bits[0]:
            self.last_seen[0] = distance
        if bits[1]:
            self.last_seen[1] = distance
        if bits[2]:
            self.last_seen[2] = distance
        if bits[3]:
            self.last_seen[3] = distance
        if bits[4]:
            self.last_seen[4] = distance

    def newest(self, age: int = 0) -> tuple[bool, ...]:
        """The reading ``age`` entries ago (0 = newest)."""
        if age >= self.count:
            raise IndexError(f"only {self.count} readings recorded")
        return self._bits[(self._head - age) % self.size]

    def outer_weights(
        self,
        within: float | None = None,
        ignore_isolated: bool = False,
        ignore_crossings: bool = False,
        since_centre: bool = False,
    ) -> tuple[int, int]:
        """Recency-weighted detections of the outer sensors, as in the paper.

        The newest entry weighs ``size``, the oldest 1: ``sum(size - age)`` over the entries where
        the leftmost (rightmost) sensor saw the line.

        Args:
            within: Only entries recorded within this many metres of travel count (None: all). The
                author's buffer spanned a fixed number of loop iterations; a distance keeps "recent"
                meaning the same at any speed.
            ignore_isolated: Count an outer detection only when one line could have made its
                reading (the lit sensors side by side, :data:`ONE_LINE`) and it is part of a line
                leaving the bar: its run (the consecutive readings in which that outer sensor saw
                the line) has the inner neighbour lit in it or within :data:`SWEEP_DISTANCE` of
                travel around it — a line leaving sweeps across neighbouring sensors — or lasts
                :data:`LONG_RUN` readings or more. Sensor noise does neither: not a single flipped
                bit, nor the same bit flipped twice in a row (about once in 50,000 periods at the
                default noise), which faked a curve twice in long runs: ``10100`` twice with the
                centre on the line before a track interruption, and ``00001`` twice in the middle
                of one; each spun the robot round to drive the track backward.
            ignore_crossings: Skip readings where both outer sensors saw the line: a line across the
                bar (start line, cross) says nothing about which way a curve goes.
            since_centre: Skip the readings older than the line's last pass under the middle of
                the bar (two readings in a row with the centre sensor lit and neither outer one:
                one may be a flipped bit; an outer one lit with the centre is a corner's leg across
                the bar, which still says where the line went). A line seen leaving on one side and
                then back under the middle did not leave there: coming out of a gap at 5x wheel
                slip, the bar swung from ``00001`` over the centre to ``11000`` and the eight older
                right readings outweighed the four newer left ones.

        Returns:
            ``(left, right)`` weights.
        """
        size = self.size
        bits = self._bits
        distances = self._distance
        index = self._head
        oldest = -math.inf if within is None else distances[index] - within
        # Every reading held (newest first); only the first ``recent`` of them are weighed, the
        # older ones can still join a recent detection to the line followed before.
        entries: list[tuple[bool, ...]] = []
        dists: list[float] = []
        recent = 0
        for _ in range(self.count):
            if distances[index] >= oldest and recent == len(entries):
                recent += 1
            entries.append(bits[index])
            dists.append(distances[index])
            index -= 1
            if index < 0:
                index = size - 1
        if since_centre:
            for age in range(recent - 1):
                if _middle_only(entries[age]) and _middle_only(entries[age + 1]):
                    recent = age + 2
                    break
        weights = [0, 0]
        for side, outer, inner in ((0, LEFTMOST, LEFTMOST + 1), (1, RIGHTMOST, RIGHTMOST - 1)):
            counted = [
                entry[outer]
                and not (ignore_crossings and entry[LEFTMOST] and entry[RIGHTMOST])
                and (not ignore_isolated or ONE_LINE[entry])
                for entry in entries[:recent]
            ]
            if ignore_isolated:
                self._keep_supported_runs(entries, dists, counted, inner)
            weights[side] = sum(size - age for age, kept in enumerate(counted) if kept)
        return weights[0], weights[1]

    @staticmethod
    def _keep_supported_runs(
        entries: list[tuple[bool, ...]], dists: list[float], counted: list[bool], inner: int
    ) -> None:
        """Clear, in place, the runs of ``counted`` readings that no line leaving the bar explains.

        A run (consecutive ``counted`` readings, newest first) is kept when it is at least
        :data:`LONG_RUN` readings long, or when both hold: the ``inner`` sensor saw the line in a
        reading within :data:`SWEEP_DISTANCE` of travel of the run, and the run is joined to the
        line the robot was following — going back in time from it, some sensor saw the line at
        least every :data:`DARK_DISTANCE` of travel until the centre sensor did (or the history
        ended).
        """
        n = len(counted)
        age = 0
        while age < n:
            if not counted[age]:
                age += 1
                continue
            end = age
            while end + 1 < n and counted[end + 1]:
                end += 1
            if end - age + 1 < LONG_RUN:
                swept = GroundHistory._swept(entries, dists, age, end, inner)
                if not swept or not GroundHistory._joined(entries, dists, age, end):
                    for k in range(age, end + 1):
                        counted[k] = False
            age = end + 1

    @staticmethod
    def _swept(
        entries: list[tuple[bool, ...]], dists: list[float], newest: int, oldest: int, inner: int
    ) -> bool:
        """Whether the ``inner`` sensor saw the line within :data:`SWEEP_DISTANCE` of ``newest..oldest``.

        Odometry distance only grows (it sums the travel's magnitude), so the readings within that
        distance are the run and its neighbours on either side: the search walks out from the run and
        stops at the first reading beyond the window, instead of testing the whole history.
        """
        low = dists[oldest] - SWEEP_DISTANCE
        high = dists[newest] + SWEEP_DISTANCE
        for k in range(newest, oldest + 1):
            if entries[k][inner] and low <= dists[k] <= high:
                return True
        k = newest - 1
        while k >= 0 and dists[k] <= high:
            if entries[k][inner] and dists[k] >= low:
                return True
            k -= 1
        k = oldest + 1
        n = len(entries)
        while k < n and dists[k] >= low:
            if entries[k][inner] and dists[k] <= high:
                return True
            k += 1
        return False

    @staticmethod
    def _joined(entries: list[tuple[bool, ...]], dists: list[float], newest: int, oldest: int) -> bool:
        """Whether readings ``newest..oldest`` lead back to a centre detection without a long dark stretch."""
        last_lit = dists[oldest]
        for k in range(newest, len(entries)):
            entry = entries[k]
            if entry[CENTRE]:
                return True
            if True in entry:
                last_lit = dists[k]
            elif last_lit - dists[k] > DARK_DISTANCE:
                return False
        return True  # the history ends with no darkness parting them: no sign of a gap

    def all_seen_within(self, distance: float, window: float) -> bool:
        """Whether every sensor saw the line within the last ``window`` metres travelled.

        This is the paper's perpendicular-line test (all ground sensors detected the line within
        the last 30 readings), with the window as a distance so it does not depend on speed.
        """
        limit = distance - window
        for seen in self.last_seen:
            if seen < limit:
                return False
        return True

    def fewest_readings_within(self, distance: float, window: float, skip: tuple[int, ...] = ()) -> int:
        """The fewest readings of the last ``window`` metres travelled in which one sensor saw the line.

        A line crossed lights each sensor for as long as the bar takes to cross its 2 cm (several
        readings at any speed the robot drives); a flipped bit lights one sensor in one reading.
        The sensors in ``skip`` are left out (masked ones: they read what the others imply, a bar's
        end in one reading); with every sensor skipped the answer is the history's length.
        """
        limit = distance - window
        counts = [0] * SENSORS
        index = self._head
        for _ in range(self.count):
            if self._distance[index] < limit:
                break
            reading = self._bits[index]
            for sensor in range(SENSORS):
                if reading[sensor]:
                    counts[sensor] += 1
            index -= 1
            if index < 0:
                index = self.size - 1
        kept = [n for sensor, n in enumerate(counts) if sensor not in skip]
        return min(kept) if kept else self.count

    def most_lit_within(self, distance: float, window: float) -> int:
        """The most sensors on the line at once in one reading of the last ``window`` metres travelled.

        A line across the bar lights all five sensors together while the bar is on it; a sweep over a
        sharp corner lights them one or two at a time, and flipped bits fill in the rest only
        spread over several readings.
        """
        limit = distance - window
        most = 0
        index = self._head
        for _ in range(self.count):
            if self._distance[index] < limit:
                break
            lit = sum(self._bits[index])
            if lit > most:
                most = lit
            index -= 1
            if index < 0:
                index = self.size - 1
        return most

    def position_back(self, distance_back: float) -> tuple[float, float] | None:
        """The odometry position recorded ``distance_back`` metres of travel ago, if still held.

        Returns the position of the newest entry at least that far back, or ``None`` when the
        buffer does not reach that far.
        """
        if self.count == 0:
            return None
        index = self._head
        target = self._distance[index] - distance_back
        for _ in range(self.count):
            if self._distance[index] <= target:
                return self._x[index], self._y[index]
            index -= 1
            if index < 0:
                index = self.size - 1
        return None

    def reanchor(self, old: tuple[float, float, float], new: tuple[float, float, float]) -> None:
        """Apply to every recorded position the rigid motion that takes pose ``old`` to ``new``.

        The lap check re-anchors the odometry on the start line; the history must move with it, or
        the positions it holds would jump.
        """
        turn = new[2] - old[2]
        c = math.cos(turn)
        s = math.sin(turn)
        ox, oy = old[0], old[1]
        nx, ny = new[0], new[1]
        for i in range(self.size):
            rx = self._x[i] - ox
            ry = self._y[i] - oy
            self._x[i] = nx + c * rx - s * ry
            self._y[i] = ny + s * rx + c * ry
