"""Same scenario, agent and seed: the same run bit for bit. Different seeds differ when noise is on."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

from drivers import GoalDriver, oval_world, run_truth

from bt_linebot.runner import run_episode
from bt_linebot.sim.reference_driver import ProportionalLineFollower

NOISY = "{motor: 0.02, slip: 0.01, line_flip: 0.002, range_sigma: 0.005}"
BOX = "[{box: {at: 1.2, offset: 0.0, size: [0.15, 0.15]}}]"


def digest(seed: int, noise: str = NOISY) -> str:
    world = oval_world(noise=noise, time_limit=8.0, obstacles=BOX)
    return run_episode(world, ProportionalLineFollower(), seed).trace.digest()


def test_same_seed_same_trace() -> None:
    assert digest(7) == digest(7)


def test_different_seeds_differ_with_noise_on() -> None:
    assert digest(7) != digest(8)


def test_noise_off_ignores_the_seed() -> None:
    assert digest(7, noise="off") == digest(8, noise="off")


def test_the_scenario_seed_is_the_default() -> None:
    world = oval_world(noise=NOISY, time_limit=4.0, seed=8)
    default = run_episode(world, ProportionalLineFollower())
    assert default.seed == 8
    assert default.trace.digest() == run_episode(world, ProportionalLineFollower(), 8).trace.digest()


def test_ground_truth_driver_runs_are_reproducible_too() -> None:
    world = oval_world(noise=NOISY, time_limit=6.0)
    first = run_truth(world, GoalDriver(world), seed=3)
    second = run_truth(world, GoalDriver(world), seed=3)
    assert first.trace.digest() == second.trace.digest()
    assert first.metrics == second.metrics


def test_separate_processes_agree_bit_for_bit(tmp_path: Path) -> None:
    """End to end through the command line: two processes (different hash seeds), same digest."""
    scenario = tmp_path / "oval.yaml"
    scenario.write_text(
        "version: 1\nname: oval\ntrack:\n  path:\n    - straight: 1.0\n    - arc: {radius: 0.4, angle: 180}\n"
        "    - straight: 1.0\n    - arc: {radius: 0.4, angle: 180}\n"
        f"obstacles: {BOX}\nnoise: {NOISY}\nchallenge: {{time_limit: 6}}\n",
        encoding="utf-8",
    )

    def run(seed: int, hash_seed: str) -> dict[str, object]:
        env = {**os.environ, "PYTHONHASHSEED": hash_seed}
        done = subprocess.run(
            [
                sys.executable,
                "-m",
                "bt_linebot",
                "run",
                str(scenario),
                "--seed",
                str(seed),
                "--quiet",
                "--json",
                "-",
            ],
            capture_output=True,
            text=True,
            env=env,
            timeout=120,
            check=False,
        )
        assert done.returncode in (0, 1), done.stderr
        return json.loads(done.stdout)  # type: ignore[no-any-return]

    first, second, other = run(5, "1"), run(5, "2"), run(6, "1")
    assert first["trace_digest"] == second["trace_digest"]
    assert first["metrics"] == second["metrics"]
    assert other["trace_digest"] != first["trace_digest"]
