"""Benchmark of loading a tree file: read, parse and check it once (``TreeFile.read``), then build it.

What ``bt-linebot run`` does before the first tick (``make_agent``): one ``TreeFile.read`` and one
``build(inputs)``, medians over N repeats, each on an empty blackboard. Before issue 13 the file was
read and validated twice (the main tree's ports, then the build) and parsed a third time by py_trees.

    python benchmarks/bench_tree_load.py [TREE ...] [--repeat N]
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import py_trees

from bt_linebot.agent.tree_file import TreeFile

REPO = Path(__file__).resolve().parent.parent
INPUTS = {"laps_before_turn": "", "laps_total": "2", "start_line_behind": "0.1"}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("trees", nargs="*", default=[str(p) for p in sorted((REPO / "trees").glob("*.xml"))])
    parser.add_argument("--repeat", type=int, default=30)
    args = parser.parse_args()
    for path in args.trees:
        reads, builds = [], []
        for _ in range(args.repeat):
            py_trees.blackboard.Blackboard.clear()
            started = time.perf_counter()
            tree = TreeFile.read(path)
            read = time.perf_counter()
            tree.build({k: v for k, v in INPUTS.items() if k in tree.ports})
            reads.append(read - started)
            builds.append(time.perf_counter() - read)
        nodes = len(tree.nodes())
        print(
            f"{Path(path).name}: {nodes} nodes | read+check {statistics.median(reads) * 1e3:.1f} ms | "
            f"build {statistics.median(builds) * 1e3:.1f} ms | total "
            f"{(statistics.median(reads) + statistics.median(builds)) * 1e3:.1f} ms (medians of "
            f"{args.repeat})"
        )


if __name__ == "__main__":
    main()
