"""Pass rate of a tree over the challenge matrix: challenges 1-4 x seeds 1..10, default noise on.

A thin call of the sweep engine (:mod:`bt_linebot.sweep`, the engine of ``bt-linebot sweep``): the
same runs as ``bt-linebot sweep scenarios/ --seeds 1-10 --workers 2 [--tree FILE]``, printed one row
per run — verdict, lap times, sim time, the agent's lap count, the run-ending cause — then the
summary table. The results are not written to a file.

Usage::

    python benchmarks/pass_rate.py [--tree trees/seed_agent.xml] [--seeds 1-10] [--workers 2]
                                   [SCENARIO ...]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from rich.console import Console
from rich.table import Table

from bt_linebot.sweep import (
    LocalBackend,
    build_matrix,
    parse_seeds,
    prepare,
    run_specs,
    summarize,
)
from bt_linebot.sweep.report import summary_table

REPO = Path(__file__).resolve().parent.parent
DEFAULT_SCENARIOS = [REPO / "scenarios" / f"challenge{n}.yaml" for n in (1, 2, 3, 4)]


def main(argv: list[str] | None = None) -> int:
    """Run the matrix and print the tables; exit 0 when every run passed."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scenarios", nargs="*", type=Path, default=DEFAULT_SCENARIOS)
    parser.add_argument("--tree", default=None, help="tree XML (default: each scenario's agent.tree)")
    parser.add_argument("--seeds", default="1-10", help="seeds, e.g. 1-10 or 1,4,7 (default 1-10)")
    parser.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    args = parser.parse_args(argv)

    prepared = prepare(
        build_matrix([str(s) for s in args.scenarios], trees=[args.tree], seeds=parse_seeds(args.seeds))
    )
    order = {task.key: i for i, task in enumerate(prepared.tasks)}
    started = time.perf_counter()
    with LocalBackend(args.workers) as backend:
        records = sorted(run_specs(prepared, backend), key=lambda r: order[r.key])
    elapsed = time.perf_counter() - started

    table = Table(title=f"pass rate: {args.tree or 'scenario trees'}")
    for column in (
        "scenario",
        "seed",
        "result",
        "lap times (s)",
        "sim (s)",
        "agent laps",
        "wall (s)",
        "cause",
    ):
        table.add_column(column)
    for r in records:
        laps = ", ".join(f"{t:.2f}" for t in r.metrics.get("lap_times", []))
        table.add_row(
            r.name,
            str(r.seed),
            "[green]PASS[/]" if r.passed else "[red]FAIL[/]",
            laps,
            f"{r.metrics.get('sim_time', 0.0):.2f}",
            str(r.metrics.get("agent_laps")),
            f"{r.wall:.2f}",
            r.error or r.cause or "",
        )
    console = Console(width=200)
    console.print(table)
    summary = summarize(records)
    console.print(summary_table(summary))
    console.print(
        f"{summary.passed} of {summary.runs} runs passed; {elapsed:.1f} s wall with {args.workers} workers"
    )
    return 0 if summary.all_passed else 1


if __name__ == "__main__":
    sys.exit(main())
