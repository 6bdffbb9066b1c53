"""Benchmark the scenario layer: compile time of the shipped challenges and the per-step queries.

Run: ``python benchmarks/bench_scenario.py``. Prints medians over repeated runs (wall-clock time
of this machine), so that changes to the compiler or to ``project`` can be compared.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
import shapely

from bt_linebot.scenario import load_world
from bt_linebot.scenario.geometry import pose_at, project
from bt_linebot.scenario.world import World

SCENARIOS = Path(__file__).resolve().parent.parent / "scenarios"
QUERIES = 256


def median_us(call: Callable[[int], object], inner: int, repeats: int = 7) -> float:
    """Median over *repeats* of the mean time of *inner* calls ``call(i)``, in microseconds."""
    samples = []
    for _ in range(repeats):
        start = time.perf_counter()
        for i in range(inner):
            call(i % QUERIES)
        samples.append((time.perf_counter() - start) / inner * 1e6)
    return statistics.median(samples)


class Queries:
    """Random query points within 1 cm of the centre line, with their true s as the hint."""

    def __init__(self, world: World, seed: int = 0) -> None:
        rng = np.random.default_rng(seed)
        self.world = world
        self.s: Sequence[float] = rng.uniform(0.0, world.length, QUERIES).tolist()
        poses = [pose_at(world, s) for s in self.s]
        self.x = [p.x + rng.normal(0.0, 0.01) for p in poses]
        self.y = [p.y + rng.normal(0.0, 0.01) for p in poses]
        self.points = [shapely.Point(x, y) for x, y in zip(self.x, self.y, strict=True)]

    def hinted(self, i: int) -> object:
        return project(self.world, self.x[i], self.y[i], s_hint=self.s[i])

    def full(self, i: int) -> object:
        return project(self.world, self.x[i], self.y[i])

    def pose(self, i: int) -> object:
        return pose_at(self.world, self.s[i])

    def painted(self, i: int) -> object:
        return self.world.paint.contains(self.points[i])


def main() -> None:
    """Print the benchmark table."""
    header = (
        "scenario",
        "compile ms",
        "project us",
        "project (no hint) us",
        "pose_at us",
        "paint.contains us",
    )
    print("  ".join(f"{h:>20}" for h in header))
    for n in range(1, 5):
        path = SCENARIOS / f"challenge{n}.yaml"
        compile_ms = median_us(lambda _i, p=path: load_world(p), inner=3, repeats=5) / 1000
        q = Queries(load_world(path))
        row = (
            q.world.name,
            f"{compile_ms:.1f}",
            f"{median_us(q.hinted, 2000):.2f}",
            f"{median_us(q.full, 2000):.2f}",
            f"{median_us(q.pose, 2000):.2f}",
            f"{median_us(q.painted, 2000):.2f}",
        )
        print("  ".join(f"{v:>20}" for v in row))


if __name__ == "__main__":
    main()
