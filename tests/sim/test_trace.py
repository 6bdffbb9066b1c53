"""The trace: numpy arrays one row per step, growing without per-step objects, hashable."""

from __future__ import annotations

import numpy as np

from bt_linebot.sim.trace import FLUSH_ROWS, Trace


def fill(trace: Trace, n: int, label_every: int = 7) -> None:
    for i in range(n):
        trace.append(
            i * 0.01,
            i * 1e-3,
            -i * 1e-3,
            0.1,
            60.0,
            40.0,
            (i % 2 == 0, False, True, False, i % 3 == 0),
            (80, 8 + i % 70, 80),
            f"label{i // label_every % 3}",
        )


def test_rows_land_in_typed_arrays() -> None:
    trace = Trace(capacity=10)
    fill(trace, 25)
    assert len(trace) == 25
    assert trace.t.shape == (25,) and trace.t.dtype == np.float64
    assert trace.line.shape == (25, 5) and trace.line.dtype == bool
    assert trace.ranges.shape == (25, 3) and trace.ranges.dtype == np.int16
    assert trace.label.dtype == np.int16
    assert trace.t[24] == 0.24 and trace.x[3] == 3e-3 and trace.y[3] == -3e-3
    assert trace.cmd_left[0] == 60.0 and trace.cmd_right[0] == 40.0
    assert trace.line[2].tolist() == [True, False, True, False, False]
    assert trace.ranges[5].tolist() == [80, 13, 80]
    assert trace.labels == ["label0", "label1", "label2"]
    assert trace.label_names()[:8] == ["label0"] * 7 + ["label1"]


def test_arrays_grow_past_the_preallocated_capacity_and_buffers_stay_bounded() -> None:
    trace = Trace(capacity=100)
    fill(trace, 3 * FLUSH_ROWS + 5)
    assert len(trace._buffer) <= FLUSH_ROWS  # only a block of rows is ever held as Python objects
    assert len(trace.t) == 3 * FLUSH_ROWS + 5
    assert np.allclose(np.diff(trace.t), 0.01)


def test_digest_is_equal_for_equal_runs_and_differs_otherwise() -> None:
    a, b, c = Trace(), Trace(), Trace()
    fill(a, 500)
    fill(b, 500)
    fill(c, 500)
    c.append(5.0, 0, 0, 0, 0, 0, (False,) * 5, (80, 80, 80), "x")
    assert a.digest() == b.digest()
    assert a.digest() != c.digest()
    d = Trace()
    fill(d, 500, label_every=8)
    assert a.digest() != d.digest()
