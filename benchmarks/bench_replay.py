"""Benchmark of the HTML replay (``run --html``) on runs of the seed agent on challenge 2.

Prints, as medians of ``--repeat`` runs:

- what recording costs in the control loop: the same 60 s run with and without the
  :class:`~bt_linebot.render.replay.recorder.ReplayRecorder` (runs interleaved, so a machine's
  changing load hits both alike), in microseconds of the process's CPU time per tick (CPU time,
  not wall time: on a shared machine the wall time of a run varies by tens of percent);
- the time to write the page after the run, and its size;
- with ``--long``: the same for a real 600 s run (the size limits are 3 MB for 60 s, 15 MB for 600 s).

    python benchmarks/bench_replay.py [--repeat N] [--long] [--keep DIR]
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

from bt_linebot.agent.bt_agent import BehaviourTreeAgent, mission_inputs
from bt_linebot.render.replay import ReplayRecorder, write_replay
from bt_linebot.runner import RunResult, run_episode
from bt_linebot.scenario import World, load_world_from_string

REPO = Path(__file__).resolve().parent.parent
TREE = REPO / "trees" / "seed_agent.xml"


def cut_world(seconds: float) -> World:
    """Challenge 2 cut at *seconds* (many laps asked, so the run lasts the whole time)."""
    text = (
        f"version: 1\nextends: {REPO / 'scenarios' / 'challenge2.yaml'}\nname: challenge2-{seconds:g}s\n"
        f"challenge: {{time_limit: {seconds}, goal: [{{laps: 1000}}]}}\n"
    )
    return load_world_from_string(text, source=f"<challenge2-{seconds:g}s>", base_dir=REPO / "scenarios")


def timed_run(world: World, record: bool) -> tuple[float, RunResult, ReplayRecorder | None]:
    """CPU seconds of one run (with or without the recorder), its result and recorder."""
    agent = BehaviourTreeAgent(TREE, mission_inputs(world.challenge.goal))
    recorder = ReplayRecorder(agent.tree) if record else None
    started = time.process_time()
    result = run_episode(world, agent, 1)
    return time.process_time() - started, result, recorder


def measure(seconds: float, repeat: int, out: Path) -> None:
    world = cut_world(seconds)
    plain, recorded, writes, sizes = [], [], [], []
    for k in range(repeat):
        plain.append(timed_run(world, record=False)[0])
        wall, result, recorder = timed_run(world, record=True)
        recorded.append(wall)
        assert recorder is not None
        started = time.perf_counter()
        sizes.append(write_replay(world, result, recorder, out / f"replay_{seconds:g}s_{k}.html"))
        writes.append(time.perf_counter() - started)
    steps = len(result.trace)
    extra = (statistics.median(recorded) - statistics.median(plain)) / steps * 1e6
    print(
        f"{seconds:5g} s run ({steps} ticks, {len(recorder.changes)} status changes): run "
        f"{statistics.median(plain):.2f} s CPU without recording, {statistics.median(recorded):.2f} s "
        f"with ({extra:+.1f} us per tick); page written in {statistics.median(writes):.2f} s, "
        f"{statistics.median(sizes) / 1e6:.2f} MB"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--long", action="store_true", help="also a 600 s run")
    parser.add_argument(
        "--keep", type=Path, default=None, help="write the replays here (default: a temp dir)"
    )
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        out = args.keep or Path(tmp)
        out.mkdir(parents=True, exist_ok=True)
        measure(60, args.repeat, out)
        if args.long:
            measure(600, max(1, args.repeat // 3), out)


if __name__ == "__main__":
    main()
