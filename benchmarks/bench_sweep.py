"""Sweep speed: the 40-run matrix (challenges 1-4 x seeds 1-10) with 1 and with 2 local workers.

Runs the matrix through the sweep engine exactly as ``bt-linebot sweep`` does (local worker
processes, results appended to a JSONL file), first with ``--workers 1``, then with ``--workers 2``,
side by side in one process, and reports:

* the wall time of each and their ratio (workers 2 / workers 1; 0.5 is a perfect 2x);
* the per-run overhead share with 1 worker: everything that is not an episode (planning the
  matrix, spawning the worker, compiling each scenario, building each tree, shipping the run and
  its record, writing the results line) as a share of the sweep's wall time, and per run, with
  its parts.

Measurements on a machine other people use are disturbed: report them as measured.

Usage::

    python benchmarks/bench_sweep.py [--seeds 1-10] [--repeat 1] [SCENARIO ...]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

from bt_linebot.sweep import LocalBackend, build_matrix, parse_seeds, prepare, run_specs
from bt_linebot.sweep.results import ResultsWriter

REPO = Path(__file__).resolve().parent.parent
DEFAULT_SCENARIOS = [REPO / "scenarios" / f"challenge{n}.yaml" for n in (1, 2, 3, 4)]


def sweep_once(scenarios: list[str], seeds: list[int], workers: int, results: Path) -> dict[str, float]:
    """One sweep; returns its wall time and where it went (seconds)."""
    started = time.perf_counter()
    prepared = prepare(build_matrix(scenarios, seeds=seeds))
    planned = time.perf_counter()
    figures = {"episodes": 0.0, "setup": 0.0, "passed": 0, "first": 0.0}
    with LocalBackend(workers) as backend, ResultsWriter(results) as writer:
        for record in run_specs(prepared, backend):
            writer.write(record)
            if not figures["first"]:  # the first record: worker start-up is what came before its run
                figures["first"] = time.perf_counter() - planned - record.wall
            figures["episodes"] += record.wall - record.setup_wall
            figures["setup"] += record.setup_wall
            figures["passed"] += record.passed
    figures["wall"] = time.perf_counter() - started
    figures["plan"] = planned - started
    return figures


def main(argv: list[str] | None = None) -> int:
    """Measure and print the figures."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scenarios", nargs="*", type=Path, default=DEFAULT_SCENARIOS)
    parser.add_argument("--seeds", default="1-10", help="seeds (default 1-10)")
    parser.add_argument(
        "--repeat", type=int, default=1, help="measure each setting this many times (medians)"
    )
    args = parser.parse_args(argv)
    scenarios = [str(s) for s in args.scenarios]
    seeds = parse_seeds(args.seeds)
    runs = len(scenarios) * len(seeds)
    walls: dict[int, list[float]] = {1: [], 2: []}
    shares: list[float] = []
    with tempfile.TemporaryDirectory() as scratch:
        for repeat in range(args.repeat):
            for workers in (1, 2):
                f = sweep_once(scenarios, seeds, workers, Path(scratch) / f"{repeat}-{workers}.jsonl")
                walls[workers].append(f["wall"])
                if workers == 1:
                    shares.append((f["wall"] - f["episodes"]) / f["wall"])
                print(
                    f"workers {workers}: {f['wall']:.1f} s wall, {f['passed']:.0f}/{runs} passed; planning "
                    f"{f['plan']:.1f} s, worker start {f['first']:.1f} s, compile + tree build in workers "
                    f"{f['setup']:.1f} s, episodes {f['episodes']:.1f} s (summed over workers)",
                    file=sys.stderr,
                )
    one, two = statistics.median(walls[1]), statistics.median(walls[2])
    share = statistics.median(shares)
    print(f"matrix: {len(scenarios)} scenarios x {len(seeds)} seeds = {runs} runs (medians of {args.repeat})")
    print(f"--workers 1: {one:.1f} s wall")
    print(f"--workers 2: {two:.1f} s wall  ({two / one:.2f}x the wall time of --workers 1)")
    print(
        f"per-run overhead with 1 worker: {share:.1%} of the wall time "
        f"({share * one / runs * 1000:.0f} ms a run: planning, worker start, compile, tree build, "
        "shipping, results line)"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
