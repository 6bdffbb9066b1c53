"""A run's memory does not grow with its length, apart from the trace's preallocated arrays."""

from __future__ import annotations

import gc
import tracemalloc

from drivers import oval_world

from bt_linebot.runner import Episode
from bt_linebot.sim.reference_driver import ProportionalLineFollower


def retained_bytes(time_limit: float) -> tuple[int, int]:
    """Bytes still allocated after a run (excluding the trace arrays), and the run's step count."""
    world = oval_world(goal="[{laps: 1000}]", time_limit=time_limit, noise="{motor: 0.02, slip: 0.01}")
    gc.collect()
    tracemalloc.start()
    before = tracemalloc.get_traced_memory()[0]
    result = Episode(world, ProportionalLineFollower()).run()
    gc.collect()
    after = tracemalloc.get_traced_memory()[0]
    tracemalloc.stop()
    trace = result.trace
    arrays = sum(a.nbytes for a in (trace._floats, trace._line, trace._ranges, trace._label))
    return after - before - arrays, len(trace)


def test_memory_beyond_the_trace_does_not_grow_with_run_length() -> None:
    retained_bytes(1.0)  # warm-up: one-time caches of the libraries
    short, short_steps = retained_bytes(5.0)
    long, long_steps = retained_bytes(20.0)
    assert long_steps == 4 * short_steps
    # 1500 more steps retain less than 20 kB more (a few lap events), not ~3000 Python objects.
    assert long - short < 20_000, (short, long)
    assert short < 200_000  # the simulator, referee and agent themselves are small
