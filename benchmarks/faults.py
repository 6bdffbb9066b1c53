"""Fault matrix: challenges 1-4 x seeds 1..10 for each single fault, as a pass-rate table.

Each run is ``bt-linebot run scenarios/challengeN.yaml --seed S`` with one fault added to the
scenario's own (:func:`bt_linebot.scenario.faults.with_faults`), driven by the same agent factory
(:func:`bt_linebot.cli.run.make_agent`). The faults are the single faults of issue 16: each line
sensor stuck at 0 and at 1, each ranger stuck at its minimum and the front one at its maximum, a
weak left motor (gain 0.8), a slipping left wheel (5 %) and a dead left encoder. The table has one
row per fault: the pass count per challenge and overall, and the most common first failure.

Runs are spread over worker processes (2 by default: the machine is shared); each finished run is
appended to ``--results`` (JSON lines) at once, so an interrupted matrix still has its table
(``--table-only`` prints it again from the file).

Usage::

    nice -n 10 python benchmarks/faults.py [--tree FILE] [--seeds 1-10] [--workers 2]
        [--only 'line_sensor'] [--results out/faults.jsonl] [--resume] [--table-only]
"""

from __future__ import annotations

import argparse
import collections
import json
import multiprocessing
import sys
import time
from pathlib import Path

from rich.console import Console
from rich.table import Table

from bt_linebot.sweep import parse_seeds


REPO = Path(__file__).resolve().parent.parent
CHALLENGES = {n: REPO / "scenarios" / f"challenge{n}.yaml" for n in (1, 2, 3, 4)}

FAULTS: list[str] = [
    *(f"line_sensor: {{index: {i}, stuck: {v}}}" for v in (0, 1) for i in range(5)),
    *(f"ranger: {{index: {i}, stuck: min}}" for i in range(3)),
    "ranger: {index: 1, stuck: max}",
    "motor: {side: left, gain: 0.8}",
    "wheel: {side: left, slip: 0.05}",
    "encoder: {side: left, dead: true}",
]
"""Every single fault of the matrix, as a ``--fault`` YAML item."""

GOALS: dict[str, tuple[tuple[int, ...], float]] = {
    "line_sensor": ((1, 3, 4), 0.90),
    "ranger": ((1, 3, 4), 0.90),
    "motor": ((1, 2, 3, 4), 0.95),
    "wheel": ((1, 2, 3, 4), 0.95),
    "encoder": ((1, 2, 3, 4), 0.80),
}
"""Issue 16's goals: the device's challenges and the pass rate wanted on them."""


def run_one(job: tuple[str, int, int, str | None]) -> dict[str, object]:
    """Run one challenge with one seed and one fault; return a small picklable summary."""
    fault_text, challenge, seed, tree = job
    from bt_linebot.cli.run import make_agent, resolve_tree
    from bt_linebot.runner import run_episode
    from bt_linebot.scenario import load_world
    from bt_linebot.scenario.faults import parse_fault, with_faults

    world = with_faults(load_world(CHALLENGES[challenge]), [parse_fault(fault_text)])
    agent = make_agent(world, resolve_tree(tree, world))
    started = time.perf_counter()
    result = run_episode(world, agent, seed)
    failed = [c for c in result.criteria if not c.passed]
    final = [c for c in failed if c.name in ("direction", "stay_on_track", "progress", "time_limit")]
    return {
        "fault": fault_text,
        "challenge": challenge,
        "seed": seed,
        "passed": result.passed,
        "cause": (final or failed)[0].name if failed else None,
        "sim_time": float(result.metrics.get("sim_time", 0.0)),  # type: ignore[arg-type]
        "wall": time.perf_counter() - started,
        "believed": result.belief.get("faults", []),
        "agent_laps": result.belief.get("laps"),
    }


def table(results: list[dict[str, object]], title: str) -> Table:
    """One row per fault: passes per challenge, overall, the goal, the commonest cause of failure."""
    out = Table(title=title)
    for column in ("fault", "ch1", "ch2", "ch3", "ch4", "all", "goal", "met", "top cause"):
        out.add_column(column)
    by_fault: dict[str, list[dict[str, object]]] = collections.defaultdict(list)
    for r in results:
        by_fault[str(r["fault"])].append(r)
    for fault in [f for f in FAULTS if f in by_fault] + [f for f in by_fault if f not in FAULTS]:
        runs = by_fault[fault]
        cells = []
        for n in (1, 2, 3, 4):
            mine = [r for r in runs if r["challenge"] == n]
            cells.append(f"{sum(bool(r['passed']) for r in mine)}/{len(mine)}" if mine else "-")
        device = fault.split(":", 1)[0]
        challenges, rate = GOALS.get(device, ((), 0.0))
        goal_runs = [r for r in runs if r["challenge"] in challenges]
        met = "-"
        if goal_runs:
            achieved = sum(bool(r["passed"]) for r in goal_runs) / len(goal_runs)
            met = "[green]yes[/]" if achieved >= rate else "[red]no[/]"
        if fault.startswith("ranger"):
            stalls = sum(r["cause"] == "progress" for r in runs if r["challenge"] == 2)
            met += f" (ch2 stalls {stalls})"
        causes = collections.Counter(str(r["cause"]) for r in runs if not r["passed"])
        top = ", ".join(f"{c} {k}" for c, k in causes.most_common(2))
        passed = sum(bool(r["passed"]) for r in runs)
        goal = f">= {rate:.0%} on ch {','.join(map(str, challenges))}" if challenges else ""
        out.add_row(fault, *cells, f"{passed}/{len(runs)}", goal, met, top)
    return out


def main(argv: list[str] | None = None) -> int:
    """Run the matrix (or read it back) and print the table."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--tree", default=None, help="tree XML (default: each scenario's agent.tree)")
    parser.add_argument("--seeds", default="1-10", help="seeds, e.g. 1-10 or 1,4,7 (default 1-10)")
    parser.add_argument("--challenges", default="1-4", help="challenge numbers (default 1-4)")
    parser.add_argument("--only", default="", help="run only the faults whose YAML contains this text")
    parser.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    parser.add_argument(
        "--results", type=Path, default=REPO / "out" / "faults.jsonl", help="JSON lines, appended"
    )
    parser.add_argument("--table-only", action="store_true", help="print the table of --results, run nothing")
    parser.add_argument(
        "--resume", action="store_true", help="skip the runs already in --results; table them too"
    )
    args = parser.parse_args(argv)

    console = Console(width=200)
    title = f"fault matrix: {args.tree or 'scenario trees'}"
    if args.table_only:
        results = [json.loads(line) for line in args.results.read_text().splitlines() if line.strip()]
        console.print(table(results, title))
        return 0
    faults = [f for f in FAULTS if args.only in f]
    jobs = [
        (fault, n, seed, args.tree)
        for fault in faults
        for n in parse_seeds(args.challenges)
        for seed in parse_seeds(args.seeds)
    ]
    args.results.parent.mkdir(parents=True, exist_ok=True)
    results = []
    if args.resume and args.results.exists():
        results = [json.loads(line) for line in args.results.read_text().splitlines() if line.strip()]
        done = {(r["fault"], r["challenge"], r["seed"]) for r in results}
        results = [r for r in results if (r["fault"], r["challenge"], r["seed"]) in {j[:3] for j in jobs}]
        jobs = [j for j in jobs if j[:3] not in done]
    started = time.perf_counter()
    with multiprocessing.get_context("spawn").Pool(args.workers) as pool, args.results.open("a") as sink:
        for r in pool.imap_unordered(run_one, jobs, chunksize=1):
            results.append(r)
            sink.write(json.dumps(r) + "\n")
            sink.flush()
    console.print(table(results, title))
    console.print(
        f"{len(results)} runs, {time.perf_counter() - started:.0f} s wall with {args.workers} workers"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
