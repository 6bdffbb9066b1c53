"""Benchmark of the full control step with a behaviour tree: simulator + referee + one tree tick.

For each challenge one judged run is played with the tree (the seed agent by default); each control
step — ``agent.act`` (blackboard write, tree tick, label) plus ``sim.step`` plus ``referee.update`` —
is timed with ``time.perf_counter_ns``, and the tree tick alone is timed too. Prints the median and
90th-percentile step times, steps per second and the real-time factor at the 10 ms period.

Side by side, after every control step, one tick of a trivial stock py_trees tree is timed: a
memoryless selector over three memoryless sequences of five plain leaves (``Success`` x4 then
``Failure``, twice, then ``Success`` x4 and ``Running``), so every one of its 19 behaviours is ticked,
through ``BehaviourTree.tick()``. The ratio of the two medians, measured in the same run, says how
heavy a full control step is in units of plain py_trees work, and is much less disturbed by the load
of a shared machine than either figure alone.

    python benchmarks/bench_agent.py [SCENARIO ...] [--tree FILE] [--repeat N] [--profile]

Targets: full step median <= 250 us, real-time factor >= 40 (issue 4); full step <= 0.6x the trivial
tick (issue 13).
"""

from __future__ import annotations

import argparse
import cProfile
import pstats
import statistics
import sys
import time
from pathlib import Path

import py_trees

from bt_linebot.agent.bt_agent import BehaviourTreeAgent, challenge_inputs
from bt_linebot.referee.referee import Referee
from bt_linebot.scenario import load_world
from bt_linebot.sim.simulation import Simulation
from step_timing import step_figures  # this folder is on sys.path when a benchmark runs as a script

REPO = Path(__file__).resolve().parent.parent
DEFAULT_SCENARIOS = [REPO / "scenarios" / f"challenge{i}.yaml" for i in range(1, 5)]
DEFAULT_TREE = REPO / "trees" / "seed_agent.xml"
RATIO_TARGET = 0.6
"""Most a full control step may cost, in ticks of the trivial stock tree."""


def trivial_tree() -> py_trees.trees.BehaviourTree:
    """The yardstick: a memoryless selector over three memoryless sequences of five plain leaves."""
    sequences = []
    for k, last in enumerate(
        (py_trees.behaviours.Failure, py_trees.behaviours.Failure, py_trees.behaviours.Running)
    ):
        leaves = [py_trees.behaviours.Success(name=f"s{k}.{i}") for i in range(4)] + [last(name=f"s{k}.last")]
        sequence = py_trees.composites.Sequence(name=f"seq{k}", memory=False)
        sequence.add_children(leaves)
        sequences.append(sequence)
    root = py_trees.composites.Selector(name="root", memory=False)
    root.add_children(sequences)
    tree = py_trees.trees.BehaviourTree(root=root)
    tree.setup()
    return tree


def bench(path: Path, tree: Path, seed: int | None = None) -> dict[str, float]:
    """One judged run; returns timing figures of the full step and of the agent alone."""
    world = load_world(path)
    agent = BehaviourTreeAgent(tree, challenge_inputs(world))
    sim = Simulation(world, seed)
    referee = Referee(world)
    agent.reset(world.robot)
    observation = sim.reset()
    clock = time.perf_counter_ns
    full: list[int] = []
    tick: list[int] = []
    trivial: list[int] = []
    yardstick = trivial_tree()
    trivial_tick = yardstick.tick
    while not referee.done:
        t0 = clock()
        left, right = agent.act(observation)
        _ = agent.label
        t1 = clock()
        observation = sim.step(left, right)
        referee.update(sim.time, sim.pose, sim.speed, sim.contacts)
        t2 = clock()
        trivial_tick()
        t3 = clock()
        full.append(t2 - t0)
        tick.append(t1 - t0)
        trivial.append(t3 - t2)
    figures = step_figures(full, sim.time, world.robot.control_period, referee.passed)
    trivial_us = statistics.median(trivial) / 1e3
    return {
        **figures,
        "agent_median_us": statistics.median(tick) / 1e3,
        "trivial_median_us": trivial_us,
        "ratio": figures["median_us"] / trivial_us,
    }


def main() -> int:
    """Run the benchmark and print one line per scenario; exit 1 when a target is missed."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenarios", nargs="*", type=Path, default=DEFAULT_SCENARIOS)
    parser.add_argument("--tree", type=Path, default=DEFAULT_TREE, help="tree XML (default: the seed agent)")
    parser.add_argument("--repeat", type=int, default=3, help="runs per scenario; the best median is kept")
    parser.add_argument("--profile", action="store_true", help="cProfile one run of each scenario instead")
    args = parser.parse_args()
    if args.profile:
        for path in args.scenarios:
            profiler = cProfile.Profile()
            profiler.enable()
            bench(path, args.tree)
            profiler.disable()
            print(f"== {path.name}")
            pstats.Stats(profiler).sort_stats("tottime").print_stats(25)
        return 0
    print(f"tree: {args.tree}")
    print(
        f"{'scenario':<14}{'steps':>7}{'median us':>11}{'p90 us':>9}{'agent us':>10}{'steps/s':>10}"
        f"{'RTF med':>9}{'RTF mean':>10}{'trivial us':>11}{'ratio':>7}  verdict"
    )
    medians: list[float] = []
    rtfs: list[float] = []
    ratios: list[float] = []
    for path in args.scenarios:
        best = min((bench(path, args.tree) for _ in range(args.repeat)), key=lambda r: r["median_us"])
        medians.append(best["median_us"])
        rtfs.append(best["rtf_mean"])
        ratios.append(best["ratio"])
        print(
            f"{path.stem:<14}{best['steps']:>7.0f}{best['median_us']:>11.1f}{best['p90_us']:>9.1f}"
            f"{best['agent_median_us']:>10.1f}{best['steps_per_s']:>10.0f}{best['rtf_median']:>9.1f}"
            f"{best['rtf_mean']:>10.1f}{best['trivial_median_us']:>11.1f}{best['ratio']:>7.2f}"
            f"  {'passed' if best['passed'] else 'FAILED'}"
        )
    worst_median = max(medians)
    worst_rtf = min(rtfs)
    worst_ratio = max(ratios)
    ok = worst_median <= 250.0 and worst_rtf >= 40.0 and worst_ratio <= RATIO_TARGET
    print(
        f"worst median {worst_median:.1f} us (target <= 250), worst real-time factor {worst_rtf:.1f}x "
        f"(target >= 40), worst ratio to the trivial tick {worst_ratio:.2f} (target <= {RATIO_TARGET}): "
        f"{'met' if ok else 'MISSED'}"
    )
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
