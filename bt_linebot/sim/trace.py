"""The recorded run: one row per control step, in numpy arrays.

Row k holds control step k as the agent lived it: the sim time, the robot's true pose when the sensors
were read, the sensor readings the agent saw, the motor commands it answered with, and its label (the
active behaviour) as it answered. Renderers draw pictures from this after the run; the hot loop never
draws.

Rows are gathered in a small Python buffer and copied into preallocated arrays in blocks (a block
copy is far cheaper than a dozen numpy item writes per step); the arrays double when full. Memory
therefore grows only with the recorded rows, about 60 bytes a step.
"""

from __future__ import annotations

import hashlib
from collections.abc import Sequence

import numpy as np

from bt_linebot.scenario.faults import Fault

FLUSH_ROWS = 1024
"""Rows buffered before they are copied into the arrays."""

_FLOAT_COLUMNS = ("t", "x", "y", "heading", "cmd_left", "cmd_right")


class Trace:
    """Per-step record of a run.

    Args:
        capacity: Rows to preallocate (the arrays grow when a run is longer).

    Attributes:
        labels: The distinct agent labels, in order of first appearance; ``label`` indexes them.
        faults: The run's faults (the scenario's ``faults``); which act at each step is
            :attr:`fault_active` (a fault acts from its ``start`` to its ``end`` in sim time, so the
            rows' times say it exactly and the hot loop records nothing for it).
    """

    def __init__(self, capacity: int = 4096) -> None:
        capacity = max(int(capacity), 1)
        self._n = 0
        self._floats = np.zeros((capacity, len(_FLOAT_COLUMNS)))
        self._line = np.zeros((capacity, 5), dtype=bool)
        self._ranges = np.zeros((capacity, 3), dtype=np.int16)
        self._label = np.zeros(capacity, dtype=np.int16)
        self.labels: list[str] = []
        self._label_index: dict[str, int] = {}
        self._buffer: list[tuple[float, ...]] = []
        self._line_buffer: list[Sequence[bool]] = []
        self._range_buffer: list[Sequence[int]] = []
        self._label_buffer: list[int] = []
        self.faults: tuple[Fault, ...] = ()

    def append(
        self,
        t: float,
        x: float,
        y: float,
        heading: float,
        cmd_left: float,
        cmd_right: float,
        line: Sequence[bool],
        ranges: Sequence[int],
        label: str,
    ) -> None:
        """Record one control step."""
        index = self._label_index.get(label)
        if index is None:
            index = self._intern(label)
        self._buffer.append((t, x, y, heading, cmd_left, cmd_right))
        self._line_buffer.append(line)
        self._range_buffer.append(ranges)
        self._label_buffer.append(index)
        if len(self._buffer) >= FLUSH_ROWS:
            self.flush()

    def _intern(self, label: str) -> int:
        index = len(self.labels)
        if index > np.iinfo(np.int16).max:
            raise ValueError("more than 32767 distinct agent labels")
        self.labels.append(label)
        self._label_index[label] = index
        return index

    def flush(self) -> None:
        """Copy buffered rows into the arrays."""
        k = len(self._buffer)
        if not k:
            return
        n = self._n
        if n + k > len(self._label):
            self._grow(n + k)
        self._floats[n : n + k] = self._buffer
        self._line[n : n + k] = self._line_buffer
        self._ranges[n : n + k] = self._range_buffer
        self._label[n : n + k] = self._label_buffer
        self._n = n + k
        self._buffer.clear()
        self._line_buffer.clear()
        self._range_buffer.clear()
        self._label_buffer.clear()

    def _grow(self, needed: int) -> None:
        capacity = max(needed, 2 * len(self._label))

        def grown(a: np.ndarray) -> np.ndarray:
            b = np.zeros((capacity, *a.shape[1:]), dtype=a.dtype)
            b[: self._n] = a[: self._n]
            return b

        self._floats = grown(self._floats)
        self._line = grown(self._line)
        self._ranges = grown(self._ranges)
        self._label = grown(self._label)

    def __len__(self) -> int:
        return self._n + len(self._buffer)

    def _column(self, i: int) -> np.ndarray:
        self.flush()
        return self._floats[: self._n, i]

    @property
    def t(self) -> np.ndarray:
        """(N,) sim time of each step, s."""
        return self._column(0)

    @property
    def x(self) -> np.ndarray:
        """(N,) true x of the robot centre, m."""
        return self._column(1)

    @property
    def y(self) -> np.ndarray:
        """(N,) true y, m."""
        return self._column(2)

    @property
    def heading(self) -> np.ndarray:
        """(N,) true heading, rad, in -pi..pi."""
        return self._column(3)

    @property
    def cmd_left(self) -> np.ndarray:
        """(N,) left motor command the agent gave (before clipping)."""
        return self._column(4)

    @property
    def cmd_right(self) -> np.ndarray:
        """(N,) right motor command."""
        return self._column(5)

    @property
    def line(self) -> np.ndarray:
        """(N, 5) line-sensor bits the agent saw, leftmost first."""
        self.flush()
        return self._line[: self._n]

    @property
    def ranges(self) -> np.ndarray:
        """(N, 3) ranger readings in cm (left, front, right)."""
        self.flush()
        return self._ranges[: self._n]

    @property
    def label(self) -> np.ndarray:
        """(N,) index into ``labels`` of the agent's label at each step."""
        self.flush()
        return self._label[: self._n]

    @property
    def fault_active(self) -> np.ndarray:
        """(N, F) whether fault j of :attr:`faults` acted on the sensors the agent saw at step k."""
        t = self.t
        active = np.zeros((len(t), len(self.faults)), dtype=bool)
        for j, fault in enumerate(self.faults):
            active[:, j] = (t >= fault.start) & (t < fault.end)
        return active

    def fault_spans(self) -> list[dict[str, object]]:
        """Each fault with the sim-time intervals in which it acted during the recorded run.

        Returns:
            One ``{"label", "active": [[t0, t1], ...]}`` per fault (``active`` empty when the run
            ended before it began).
        """
        t = self.t
        spans: list[dict[str, object]] = []
        for fault, column in zip(self.faults, self.fault_active.T):
            intervals = []
            if column.any():
                rows = np.flatnonzero(column)
                intervals.append([float(t[rows[0]]), float(t[rows[-1]])])
            spans.append({"label": fault.label, "active": intervals})
        return spans

    def label_names(self) -> list[str]:
        """The label of every step as a string (for reports; allocates N strings)."""
        return [self.labels[i] for i in self.label.tolist()]

    def digest(self) -> str:
        """SHA-256 of every recorded array and the labels: equal digests mean identical runs."""
        self.flush()
        n = self._n
        h = hashlib.sha256()
        for array in (self._floats[:n], self._line[:n], self._ranges[:n], self._label[:n]):
            h.update(np.ascontiguousarray(array).tobytes())
        h.update("\x00".join(self.labels).encode())
        if self.faults:  # a run without faults keeps the digest it always had
            h.update(repr([(f.label, f.start, f.end) for f in self.faults]).encode())
        return h.hexdigest()
