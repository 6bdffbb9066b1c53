"""Benchmark of the Gymnasium environment's step beside the bare simulator step, in the same run.

The same commands drive both: a P controller on the line bits, computed once per step from the
observation and left out of the timing. ``env.step`` (simulator, referee, reward, observation
arrays) and the bare ``sim.step`` + ``referee.update`` are each timed step by step, on challenge 1
for ``--steps`` steps (noise on), alternating rounds so that both see the same machine load.
Prints steps per second (by the median step and over all steps) and the ratio: the environment's
overhead over the simulator.

    python benchmarks/bench_gym.py [--steps 20000] [--rounds 3]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import gymnasium
import numpy as np

import bt_linebot.gym  # noqa: F401
from bt_linebot.referee.referee import Referee
from bt_linebot.scenario import load_world
from bt_linebot.sim.simulation import Simulation

REPO = Path(__file__).resolve().parent.parent
SCENARIO = REPO / "scenarios" / "challenge1.yaml"
WEIGHTS = (-3.0, -1.0, 0.0, 1.0, 3.0)


def command(line) -> tuple[float, float]:
    seen = [w for w, bit in zip(WEIGHTS, line) if bit]
    error = sum(seen) / len(seen) if seen else 0.0
    return 60.0 + 19.0 * error, 60.0 - 19.0 * error


def time_env(steps: int) -> list[int]:
    env = gymnasium.make("bt_linebot/LineFollower-v0", scenario=str(SCENARIO)).unwrapped
    observation, _ = env.reset(seed=1)
    clock = time.perf_counter_ns
    times = []
    for _ in range(steps):
        action = np.array(command(observation["line"]))
        t0 = clock()
        observation, _, terminated, truncated, _ = env.step(action)
        times.append(clock() - t0)
        if terminated or truncated:
            observation, _ = env.reset()
    return times


def time_sim(steps: int) -> list[int]:
    world = load_world(SCENARIO)
    sim = Simulation(world, 1)
    referee = Referee(world)
    observation = sim.observation
    clock = time.perf_counter_ns
    times = []
    for _ in range(steps):
        left, right = command(observation.line)
        t0 = clock()
        observation = sim.step(left, right)
        referee.update(sim.time, sim.pose, sim.speed, sim.contacts)
        times.append(clock() - t0)
        if referee.done:
            sim, referee = Simulation(world, 1), Referee(world)
            observation = sim.observation
    return times


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=20_000)
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()
    env_times: list[int] = []
    sim_times: list[int] = []
    for _ in range(args.rounds):
        env_times += time_env(args.steps)
        sim_times += time_sim(args.steps)
    env_median = statistics.median(env_times) / 1e3
    sim_median = statistics.median(sim_times) / 1e3
    print(f"{'':<22}{'median us':>10}{'steps/s (median)':>18}{'steps/s (all)':>15}")
    for name, times, median in (
        ("env.step", env_times, env_median),
        ("sim.step + referee", sim_times, sim_median),
    ):
        print(f"{name:<22}{median:>10.1f}{1e6 / median:>18.0f}{len(times) / (sum(times) / 1e9):>15.0f}")
    print(f"env overhead over the simulator: {env_median / sim_median:.2f}x (median step)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
