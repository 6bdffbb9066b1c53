"""Pass rate of a tree over the challenge matrix: challenges 1-4 x seeds 1..10, default noise on.

Each run is exactly what ``bt-linebot run scenarios/challengeN.yaml --seed S [--tree FILE]`` does
(the same agent factory, :func:`bt_linebot.cli.run.make_agent`). Runs are spread over worker
processes (2 by default: the project's CI machine has two cores). Prints one row per run — verdict,
lap times, sim time, the first failed criterion — and the totals.

Usage::

    python benchmarks/pass_rate.py [--tree trees/seed_agent.xml] [--seeds 1-10] [--workers 2]
                                   [SCENARIO ...]
"""

from __future__ import annotations

import argparse
import multiprocessing
import statistics
import sys
import time
from pathlib import Path

from rich.console import Console
from rich.table import Table

REPO = Path(__file__).resolve().parent.parent
DEFAULT_SCENARIOS = [REPO / "scenarios" / f"challenge{n}.yaml" for n in (1, 2, 3, 4)]


def run_one(job: tuple[str, int, str | None]) -> dict[str, object]:
    """Run one scenario with one seed; return a small picklable summary."""
    scenario, seed, tree = job
    from bt_linebot.cli.run import make_agent, resolve_tree
    from bt_linebot.runner import run_episode
    from bt_linebot.scenario import load_world

    world = load_world(scenario)
    tree_path = resolve_tree(tree, world)
    agent = make_agent(world, tree_path)
    started = time.perf_counter()
    result = run_episode(world, agent, seed)
    wall = time.perf_counter() - started
    failed = [c for c in result.criteria if not c.passed]
    return {
        "scenario": world.name,
        "seed": seed,
        "default_seed": world.seed,
        "passed": result.passed,
        "lap_times": list(result.metrics.get("lap_times", [])),  # type: ignore[call-overload]
        "sim_time": float(result.metrics.get("sim_time", 0.0)),  # type: ignore[arg-type]
        "wall": wall,
        "failed": f"{failed[0].name}: {failed[0].actual}" if failed else "",
        "belief_laps": result.belief.get("laps"),
    }


def parse_seeds(text: str) -> list[int]:
    """``1-10`` or ``1,2,5``."""
    seeds: list[int] = []
    for part in text.split(","):
        if "-" in part:
            low, high = part.split("-", 1)
            seeds.extend(range(int(low), int(high) + 1))
        else:
            seeds.append(int(part))
    return seeds


def main(argv: list[str] | None = None) -> int:
    """Run the matrix and print the table; exit 0 when every run passed."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scenarios", nargs="*", type=Path, default=DEFAULT_SCENARIOS)
    parser.add_argument("--tree", default=None, help="tree XML (default: each scenario's agent.tree)")
    parser.add_argument("--seeds", default="1-10", help="seeds, e.g. 1-10 or 1,4,7 (default 1-10)")
    parser.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    args = parser.parse_args(argv)

    jobs = [(str(s), seed, args.tree) for s in args.scenarios for seed in parse_seeds(args.seeds)]
    started = time.perf_counter()
    with multiprocessing.get_context("spawn").Pool(args.workers) as pool:
        results = pool.map(run_one, jobs, chunksize=1)
    elapsed = time.perf_counter() - started

    table = Table(title=f"pass rate: {args.tree or 'scenario trees'}")
    for column in ("scenario", "seed", "result", "lap times (s)", "sim (s)", "agent laps", "wall (s)", "first failure"):
        table.add_column(column)
    for r in results:
        seed = f"{r['seed']}*" if r["seed"] == r["default_seed"] else str(r["seed"])
        laps = ", ".join(f"{t:.2f}" for t in r["lap_times"])  # type: ignore[attr-defined]
        table.add_row(
            str(r["scenario"]), seed, "[green]PASS[/]" if r["passed"] else "[red]FAIL[/]", laps,
            f"{r['sim_time']:.2f}", str(r["belief_laps"]), f"{r['wall']:.2f}", str(r["failed"]),
        )
    console = Console(width=200)
    console.print(table)
    passed = sum(1 for r in results if r["passed"])
    console.print(f"{passed} of {len(results)} runs passed (* = the scenario's default seed); "
                  f"{elapsed:.1f} s wall with {args.workers} workers")
    for name in dict.fromkeys(str(r["scenario"]) for r in results):
        laps = [t for r in results if r["scenario"] == name for t in r["lap_times"]]  # type: ignore[attr-defined]
        if laps:
            console.print(f"  {name}: lap time median {statistics.median(laps):.2f} s, "
                          f"min {min(laps):.2f} s, max {max(laps):.2f} s")
    return 0 if passed == len(results) else 1


if __name__ == "__main__":
    sys.exit(main())
