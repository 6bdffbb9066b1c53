"""Benchmark of the renderers on a 60 s run of the seed agent on challenge 2.

One run is simulated (not timed), cut at 60 s of sim time; then each picture is drawn ``--repeat``
times and the median wall time printed: the run plot (PNG), the run animation (GIF, 10 frames per
sim second, at most 300 frames), the tree snapshots (text + SVG + index) and the track plot.
Targets: PNG under 5 s, GIF under 30 s.

With ``--memory`` it also measures how much the process's peak memory grows while the GIF is written,
for the 60 s trace and for it repeated 5 and 20 times (300 s, 1200 s), to show that it does not grow
with the run's length (the frame count is capped and frames are streamed).

    python benchmarks/bench_render.py [--repeat N] [--memory] [--keep DIR]
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
import multiprocessing
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from bt_linebot.agent.bt_agent import BehaviourTreeAgent, mission_inputs
from bt_linebot.render.animation import animate_run
from bt_linebot.render.run_plot import plot_result
from bt_linebot.render.snapshots import SnapshotRecorder
from bt_linebot.render.track import plot_world
from bt_linebot.runner import RunResult, run_episode
from bt_linebot.scenario import World, load_world_from_string

REPO = Path(__file__).resolve().parent.parent
TREE = REPO / "trees" / "seed_agent.xml"

SCENARIO = """\
version: 1
extends: {base}
name: {name}
challenge:
  time_limit: {time_limit}
{goal}
"""


def short_world(name: str, time_limit: float, goal: str = "") -> World:
    """Challenge 2 with another time limit (and optionally another goal)."""
    text = SCENARIO.format(
        base=REPO / "scenarios" / "challenge2.yaml", name=name, time_limit=time_limit, goal=goal
    )
    return load_world_from_string(text, source=f"<{name}>", base_dir=REPO / "scenarios")


def simulate(world: World, recorder: bool = False) -> tuple[RunResult, SnapshotRecorder | None]:
    """One run of the seed agent (optionally recording tree snapshots)."""
    import py_trees

    from bt_linebot.agent import blackboard_keys as keys

    agent = BehaviourTreeAgent(TREE, mission_inputs(world.challenge.goal))
    snaps = None
    if recorder:
        snaps = SnapshotRecorder(
            agent.tree, clock=lambda: py_trees.blackboard.Blackboard.get(keys.OBSERVATION).time
        )
    return run_episode(world, agent, 1), snaps


def median_time(action: Callable[[], object], repeat: int) -> tuple[float, list[float]]:
    """Median wall seconds of *repeat* calls."""
    times = []
    for _ in range(repeat):
        started = time.perf_counter()
        action()
        times.append(time.perf_counter() - started)
    return statistics.median(times), times


@dataclass
class TiledTrace:
    """The 60 s trace repeated end to end (sim time running on), to animate runs of any length.

    Used for the memory measurement only: it must not depend on how far the agent gets in a long run.
    """

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray
    line: np.ndarray
    ranges: np.ndarray
    label: np.ndarray
    labels: list[str]

    @classmethod
    def of(cls, trace: Any, times: int) -> "TiledTrace":
        t = np.asarray(trace.t)
        period = float(t[-1] - t[0]) + float(t[1] - t[0])
        return cls(
            t=np.concatenate([t + k * period for k in range(times)]),
            x=np.tile(trace.x, times),
            y=np.tile(trace.y, times),
            heading=np.tile(trace.heading, times),
            line=np.tile(trace.line, (times, 1)),
            ranges=np.tile(trace.ranges, (times, 1)),
            label=np.tile(trace.label, times),
            labels=list(trace.labels),
        )


def _gif_growth(times: int, out: str, queue: "multiprocessing.Queue[tuple[float, float, int]]") -> None:
    """In a fresh process: simulate, tile the trace, then report how much the peak RSS grew in the GIF."""
    world = short_world("challenge2-60s", 60)
    result, _ = simulate(world)
    trace = TiledTrace.of(result.trace, times)
    before = peak_rss_kb()
    info = animate_run(world, trace, Path(out))
    after = peak_rss_kb()
    queue.put((float(trace.t[-1]), (after - before) / 1024, info.frames))


def peak_rss_kb() -> int:
    """This process's peak resident size in KB (Linux ``VmHWM``).

    Not ``getrusage().ru_maxrss``: that one is inherited from the parent across fork and exec, so a
    child started by a process that was already big would report the parent's peak.
    """
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmHWM:"):
            return int(line.split()[1])
    raise RuntimeError("no VmHWM in /proc/self/status (Linux only)")


def gif_peak_memory(times: int, out: Path) -> tuple[float, float, int]:
    """(sim seconds, MB the peak RSS grew while writing the GIF, frames), measured in a child process.

    Pillow's frame buffers are C allocations that tracemalloc does not see, so the process's peak
    resident size is measured instead, in a fresh process per run so that one does not hide another.
    """
    context = multiprocessing.get_context("spawn")
    queue = context.Queue()
    process = context.Process(target=_gif_growth, args=(times, str(out), queue))
    process.start()
    value = queue.get()
    process.join()
    return value


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--memory", action="store_true", help="also measure the GIF writer's peak memory")
    parser.add_argument(
        "--keep", type=Path, default=None, help="write the pictures here (default: a temp dir)"
    )
    args = parser.parse_args()

    world = short_world("challenge2-60s", 60)
    result, recorder = simulate(world, recorder=True)
    assert recorder is not None
    sim_time = float(result.trace.t[-1])
    print(
        f"run: challenge2 cut at {sim_time:.2f} s of sim time, {len(result.trace)} steps, "
        f"{len(recorder.snapshots)} snapshots"
    )

    with tempfile.TemporaryDirectory() as tmp:
        out = args.keep or Path(tmp)
        out.mkdir(parents=True, exist_ok=True)
        rows = [
            ("run plot PNG", lambda: plot_result(world, result, out / "run.png"), 5.0),
            ("run animation GIF", lambda: animate_run(world, result.trace, out / "run.gif"), 30.0),
            ("tree snapshots (txt+svg)", lambda: recorder.write(out / "snapshots"), None),
            ("track plot PNG", lambda: plot_world(world, out / "track.png"), None),
        ]
        print(f"{'picture':28s} {'median s':>9s}  {'runs':>5s}  target  all runs (s)")
        for name, action, target in rows:
            median, times = median_time(action, args.repeat)
            verdict = "" if target is None else (f"< {target:g} s {'ok' if median < target else 'MISSED'}")
            listed = ", ".join(f"{t:.2f}" for t in times)
            print(f"{name:28s} {median:9.3f}  {len(times):5d}  {verdict:8s} {listed}")
        sizes = {p.name: p.stat().st_size for p in (out / "run.png", out / "run.gif", out / "track.png")}
        print("sizes:", ", ".join(f"{k} {v / 1024:.0f} KB" for k, v in sizes.items()))

        # What recording snapshots costs in the loop: the same run with and without the recorder.
        plain, recorded = [], []
        for _ in range(max(args.repeat, 3)):
            plain.append(median_time(lambda: simulate(world), 1)[0])
            recorded.append(median_time(lambda: simulate(world, recorder=True), 1)[0])
        extra = statistics.median(recorded) - statistics.median(plain)
        steps = len(result.trace)
        print(
            f"snapshot recording in the loop: run {statistics.median(plain):.3f} s without, "
            f"{statistics.median(recorded):.3f} s with ({extra / steps * 1e6:+.1f} us per tick)"
        )

        if args.memory:
            for times in (1, 5, 20):
                seconds, grown, frames = gif_peak_memory(times, out / "memory.gif")
                print(
                    f"GIF of a {seconds:5.0f} s run: peak RSS grew {grown:6.1f} MB while writing "
                    f"{frames} frames"
                )


if __name__ == "__main__":
    main()
