"""Benchmark the scenario layer: compile time of the shipped challenges and the per-step queries.

Run: ``python benchmarks/bench_scenario.py``. Prints medians over repeated runs (wall-clock time
of this machine), so that changes to the compiler or to ``project`` can be compared.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import shapely

from bt_linebot.scenario import load_world
from bt_linebot.scenario.geometry import pose_at, project

SCENARIOS = Path(__file__).resolve().parent.parent / "scenarios"


def median_us(call: Callable[[], object], inner: int, repeats: int = 7) -> float:
    """Median over *repeats* of the mean time of *inner* calls, in microseconds."""
    samples = []
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(inner):
            call()
        samples.append((time.perf_counter() - start) / inner * 1e6)
    return statistics.median(samples)


def main() -> None:
    """Print the benchmark table."""
    print(f"{'scenario':<12} {'compile ms':>10} {'project us':>11} {'project/full us':>16} {'pose_at us':>11} {'paint.contains us':>18}")
    rng = np.random.default_rng(0)
    for n in range(1, 5):
        path = SCENARIOS / f"challenge{n}.yaml"
        compile_ms = median_us(lambda: load_world(path), inner=3, repeats=5) / 1000
        world = load_world(path)
        s_values = rng.uniform(0, world.length, 256)
        points = [pose_at(world, s) for s in s_values]
        queries = [(p.x + rng.normal(0, 0.01), p.y + rng.normal(0, 0.01), s) for p, s in zip(points, s_values)]
        k = iter(range(10**9))

        def hinted() -> object:
            x, y, s = queries[next(k) % 256]
            return project(world, x, y, s_hint=s)

        def full() -> object:
            x, y, _ = queries[next(k) % 256]
            return project(world, x, y)

        def pose() -> object:
            return pose_at(world, s_values[next(k) % 256])

        shapely_points = [shapely.Point(x, y) for x, y, _ in queries]

        def contains() -> object:
            return world.paint.contains(shapely_points[next(k) % 256])

        print(
            f"{world.name:<12} {compile_ms:>10.1f} {median_us(hinted, 2000):>11.2f} {median_us(full, 2000):>16.2f} "
            f"{median_us(pose, 2000):>11.2f} {median_us(contains, 2000):>18.2f}"
        )


if __name__ == "__main__":
    main()
