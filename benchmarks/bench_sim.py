"""Benchmark of the simulator step: motors, kinematics, sensors, contacts and the referee.

For each challenge a scripted ground-truth driver (``tests/drivers.py``: follows the centre line,
goes around obstacles, plays the goal) drives a full judged run; only ``sim.step`` plus
``referee.update`` is timed, per step, with ``time.perf_counter_ns`` (the driver's own time is left
out). Prints steps per second, the median, 90th-percentile and mean step time (and the medians of
the simulator and referee parts), and the real-time factor at the 10 ms control period, from the
median step and from the whole run.

    python benchmarks/bench_sim.py [SCENARIO ...] [--repeat N] [--profile]
"""

from __future__ import annotations

import argparse
import cProfile
import pstats
import statistics
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "tests"))

from drivers import GoalDriver  # noqa: E402  (test code: steers from ground truth)

from bt_linebot.referee.referee import Referee  # noqa: E402
from bt_linebot.scenario import load_world  # noqa: E402
from bt_linebot.sim.simulation import Simulation  # noqa: E402
from step_timing import step_figures  # noqa: E402  (this folder is on sys.path when run as a script)

DEFAULT_SCENARIOS = [REPO / "scenarios" / f"challenge{i}.yaml" for i in range(1, 5)]


def bench(path: Path, seed: int | None = None) -> dict[str, float]:
    """One judged run of the scenario; returns timing figures of the sim + referee step."""
    world = load_world(path)
    sim = Simulation(world, seed)
    referee = Referee(world)
    driver = GoalDriver(world, speed=0.35, avoid=0.06)
    driver.bind(sim)
    driver.reset(world.robot)
    observation = sim.reset()
    clock = time.perf_counter_ns
    times: list[int] = []
    sim_times: list[int] = []
    record = times.append
    record_sim = sim_times.append
    while not referee.done:
        left, right = driver.act(observation)
        t0 = clock()
        observation = sim.step(left, right)
        t1 = clock()
        referee.update(sim.time, sim.pose, sim.speed, sim.contacts)
        t2 = clock()
        record(t2 - t0)
        record_sim(t1 - t0)
    return {
        **step_figures(times, sim.time, world.robot.control_period, referee.passed),
        "sim_median_us": statistics.median(sim_times) / 1e3,
        "referee_median_us": statistics.median(t - u for t, u in zip(times, sim_times)) / 1e3,
    }


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenarios", nargs="*", type=Path, default=DEFAULT_SCENARIOS)
    parser.add_argument("--repeat", type=int, default=3, help="runs per scenario; the best median is kept")
    parser.add_argument("--profile", action="store_true", help="cProfile one run of each scenario instead")
    args = parser.parse_args()
    if args.profile:
        for path in args.scenarios:
            profiler = cProfile.Profile()
            profiler.enable()
            bench(path)
            profiler.disable()
            print(f"== {path.name}")
            pstats.Stats(profiler).sort_stats("tottime").print_stats(18)
        return 0
    header = (
        f"{'scenario':<14}{'steps':>7}{'sim s':>8}{'steps/s':>10}{'median us':>11}{'p90 us':>8}{'mean us':>9}"
        f"{'sim us':>8}{'ref us':>8}{'RTF(med)':>10}{'RTF(mean)':>10}  goal"
    )
    print(header)
    for path in args.scenarios:
        best = min((bench(path) for _ in range(args.repeat)), key=lambda r: r["median_us"])
        print(
            f"{path.stem:<14}{best['steps']:>7.0f}{best['sim_time']:>8.1f}{best['steps_per_s']:>10.0f}"
            f"{best['median_us']:>11.1f}{best['p90_us']:>8.1f}{best['mean_us']:>9.1f}"
            f"{best['sim_median_us']:>8.1f}{best['referee_median_us']:>8.1f}"
            f"{best['rtf_median']:>10.0f}{best['rtf_mean']:>10.0f}"
            f"  {'passed' if best['passed'] else 'failed'}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
