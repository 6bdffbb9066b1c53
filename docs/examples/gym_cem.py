"""Learn to follow challenge 1's line with a linear policy over the five line bits (numpy only).

The policy is ``commands = W @ line_bits + b`` (two rows, five bits: 12 numbers, clipped to the
motor range). The cross-entropy method samples a population of parameter vectors from a Gaussian,
scores each by the return of one episode (truncated after ``--episode-time`` sim seconds, the same
seeds for every candidate so that they are compared on the same noise), refits the Gaussian to the
best ones, and repeats. The learned policy is then judged by the referee on the whole of challenge 1.

Usage::

    python docs/examples/gym_cem.py [--iterations 10] [--population 24] [--plot curve.png]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import gymnasium
import numpy as np

import bt_linebot.gym  # noqa: F401  (registers bt_linebot/LineFollower-v0)

SCENARIO = str(Path(__file__).resolve().parents[2] / "scenarios" / "challenge1.yaml")


def act(theta: np.ndarray, observation: dict[str, np.ndarray]) -> np.ndarray:
    """The linear policy: two motor commands from the five line bits."""
    weights, bias = theta[:10].reshape(2, 5), theta[10:]
    return np.clip(weights @ observation["line"] + bias, -100.0, 100.0)


def episode_return(env: gymnasium.Env, theta: np.ndarray, seed: int) -> float:
    """The return of one episode of the policy *theta*."""
    observation, _ = env.reset(seed=seed)
    total = 0.0
    while True:
        observation, reward, terminated, truncated, _ = env.step(act(theta, observation))
        total += float(reward)
        if terminated or truncated:
            return total


def learn(
    iterations: int, population: int, elite: int, episode_time: float, seed: int
) -> tuple[np.ndarray, list[tuple[float, float]]]:
    """The cross-entropy method; returns the final mean and each iteration's best and mean return."""
    steps = round(episode_time / 0.01)
    env = gymnasium.make("bt_linebot/LineFollower-v0", scenario=SCENARIO, max_episode_steps=steps)
    rng = np.random.default_rng(seed)
    mean = np.zeros(12)
    mean[10:] = 30.0  # start by driving forward
    std = np.full(12, 30.0)
    curve: list[tuple[float, float]] = []
    for iteration in range(iterations):
        candidates = mean + std * rng.standard_normal((population, 12))
        returns = np.array([episode_return(env, theta, seed=iteration) for theta in candidates])
        best = candidates[np.argsort(returns)[-elite:]]
        mean, std = best.mean(axis=0), best.std(axis=0) + 2.0
        curve.append((float(returns.max()), float(returns.mean())))
        print(f"iteration {iteration + 1:2d}: best return {returns.max():7.1f}, mean {returns.mean():7.1f}")
    env.close()
    return mean, curve


def judge(theta: np.ndarray, seed: int = 1) -> dict[str, object]:
    """Run the policy on the whole challenge; the referee's metrics and criteria at the end."""
    env = gymnasium.make("bt_linebot/LineFollower-v0", scenario=SCENARIO)
    observation, _ = env.reset(seed=seed)
    while True:
        observation, _, terminated, truncated, info = env.step(act(theta, observation))
        if terminated or truncated:
            env.close()
            return info


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--iterations", type=int, default=10)
    parser.add_argument("--population", type=int, default=24)
    parser.add_argument("--elite", type=int, default=6)
    parser.add_argument("--episode-time", type=float, default=20.0, help="sim seconds per training episode")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--plot", type=Path, help="write the learning curve here (PNG)")
    args = parser.parse_args()
    started = time.perf_counter()
    theta, curve = learn(args.iterations, args.population, args.elite, args.episode_time, args.seed)
    info = judge(theta)
    laps = info["metrics"]["laps"]
    first = next(c for c in info["criteria"] if c["name"] == "goal1_laps")
    print(
        f"learned in {time.perf_counter() - started:.0f} s; on challenge 1 the referee counts {laps} laps "
        f"({info['end_reason']}); goal1_laps: {'PASS' if first['passed'] else 'FAIL'} ({first['actual']})"
    )
    if args.plot:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        figure, ax = plt.subplots(figsize=(5, 3), dpi=110)
        iterations = range(1, len(curve) + 1)
        ax.plot(iterations, [best for best, _ in curve], marker="o", label="best of the population")
        ax.plot(iterations, [mean for _, mean in curve], marker=".", label="population mean")
        ax.set_xlabel("iteration")
        ax.set_ylabel(f"return ({args.episode_time:g} s episode)")
        ax.legend(loc="lower right", fontsize=8)
        ax.set_title("Cross-entropy method, linear policy on challenge 1")
        ax.grid(alpha=0.3)
        figure.tight_layout()
        figure.savefig(args.plot)


if __name__ == "__main__":
    main()
