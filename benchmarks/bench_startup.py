"""Benchmark of start-up: how long short ``bt-linebot`` commands take, against ``python -c pass``.

Each command runs as a fresh process of the installed ``bt-linebot`` console script (beside the
running interpreter), interleaved with ``python -c pass`` so that both see the same machine load; the
medians and their ratio are printed.

    python benchmarks/bench_startup.py [--repeat N]

Target (issue 13): ``--help``, ``schema`` and ``tree trees/seed_agent.xml --format unicode`` each at
most 3x ``python -c pass``. ``tree`` in text forms gives back the answer of an earlier identical run
(:mod:`bt_linebot.cli.result_cache`); the benchmark uses a cache directory of its own, filled by one
run first, and also times the command with the cache off (``tree ... (worked out)``, for the record:
not part of the target).
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
TARGET = 3.0
SCRIPT = Path(sys.executable).parent / "bt-linebot"
TREE = ["tree", str(REPO / "trees" / "seed_agent.xml"), "--format", "unicode"]
COMMANDS = {
    "--help": ["--help"],
    "schema": ["schema"],
    "tree --format unicode": TREE,
}
UNTIMED = {"tree ... (worked out)": TREE}
"""Timed for the record, with the result cache off; not part of the target."""
CACHE_ENV = "BT_LINEBOT_CACHE_DIR"


def wall(argv: list[str], env: dict[str, str] | None = None) -> float:
    """Wall seconds of one process run to its end (output discarded)."""
    start = time.perf_counter()
    subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True, env=env)
    return time.perf_counter() - start


def main() -> int:
    """Time every command; exit 1 when one misses the target."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=15, help="runs of each command (default 15)")
    args = parser.parse_args()
    base: list[float] = []
    times: dict[str, list[float]] = {name: [] for name in (*COMMANDS, *UNTIMED)}
    with tempfile.TemporaryDirectory() as cache:
        cached = {**os.environ, CACHE_ENV: cache}
        uncached = {**os.environ, CACHE_ENV: ""}
        wall([str(SCRIPT), *TREE], cached)  # fills the cache
        for _ in range(args.repeat):
            for name, words in COMMANDS.items():
                base.append(wall([sys.executable, "-c", "pass"]))
                times[name].append(wall([str(SCRIPT), *words], cached))
            for name, words in UNTIMED.items():
                times[name].append(wall([str(SCRIPT), *words], uncached))
    pass_ms = statistics.median(base) * 1e3
    print(f"{'command':<24}{'median ms':>10}{'x pass':>8}")
    print(f"{'python -c pass':<24}{pass_ms:>10.1f}{1.0:>8.2f}")
    worst = 0.0
    for name, samples in times.items():
        ms = statistics.median(samples) * 1e3
        if name in COMMANDS:
            worst = max(worst, ms / pass_ms)
        print(f"{name:<24}{ms:>10.1f}{ms / pass_ms:>8.2f}")
    ok = worst <= TARGET
    print(f"worst {worst:.2f}x python -c pass (target <= {TARGET:g}x): {'met' if ok else 'MISSED'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
