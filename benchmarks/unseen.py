"""Trees on unseen tracks: 200 generated challenges (fixed seed) x every tree in trees/ x 2 seeds.

    nice -n 10 python benchmarks/unseen.py [--tracks 200] [--track-seed 2026] [--seeds 1,2] [--workers 2]
                                           [--tree FILE]... [--records FILE.jsonl [--resume]]

Prints the pass rate of each tree overall and on the tracks with each feature (tight curve, 90-degree
turn, gap, obstacle, obstacle near a curve, crossing, turn-around), and the median lap time over the
ideal lap (track length at 0.633 m/s), over all tracks and over those without an obstacle.
`--tree FILE` (repeatable) measures only those trees. Runs go through the sweep engine
(bt_linebot.sweep, local worker processes) when it is installed, else through a multiprocessing
pool of the same size.
`--records` writes one JSON line per run as it ends; with `--resume` the runs already in that file
are not run again (the file is appended to), so an interrupted measurement goes on where it stopped.
Pass rates are deterministic; wall times measured on a shared machine are not.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from collections import defaultdict
from multiprocessing import get_context
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.table import Table

REPO = Path(__file__).resolve().parent.parent
IDEAL_SPEED = 0.633
#: Feature columns: (generator feature, heading).
COLUMNS = (
    ("tight_curve", "tight curve"),
    ("turn90", "90° turn"),
    ("gap", "gap"),
    ("obstacle", "obstacle"),
    ("obstacle_on_curve", "obst. near curve"),
    ("crossing", "crossing"),
    ("turn_around", "turn-around"),
)
#: obstacle_on_curve is opt-in for `generate`; the benchmark asks for it on a quarter of the tracks.
FEATURES = "obstacle_on_curve=0.25"


def _run_one(job: tuple[str, str, str, int]) -> dict[str, Any]:
    """One run in a worker: (scenario file, tree file, track name, seed) -> a small record."""
    from bt_linebot.cli.run import make_agent
    from bt_linebot.runner import run_episode
    from bt_linebot.scenario import load_world

    scenario, tree, name, seed = job
    world = load_world(scenario)
    result = run_episode(world, make_agent(world, Path(tree)), seed)
    from bt_linebot.shrink.cause import cause_of

    failed = [c.name for c in result.criteria if not c.passed]
    return {
        "name": name,
        "tree": tree,
        "seed": seed,
        "passed": result.passed,
        "failed": failed,
        "cause": cause_of(result),
        "lap_times": list(result.metrics.get("lap_times") or []),
        "length": world.length,
    }


def _key(name: str, tree: str, seed: int) -> tuple[str, str, int]:
    return (name, Path(tree).name, int(seed))


def _through_sweep(
    files: list[Path],
    trees: list[Path],
    seeds: list[int],
    workers: int,
    deadline: float | None,
    emit: Any,
    done: set[tuple[str, str, int]],
) -> list[dict[str, Any]]:
    from bt_linebot import sweep

    specs = sweep.build_matrix([str(f) for f in files], [str(t) for t in trees], seeds)
    specs = [s for s in specs if _key(Path(s.scenario).stem, str(s.tree), int(s.seed or 0)) not in done]
    if not specs:
        return []
    out = []
    with sweep.LocalBackend(workers=workers) as backend:
        for r in sweep.run_specs(specs, backend):
            out.append(
                {
                    "name": Path(r.scenario).stem,
                    "tree": r.tree,
                    "seed": r.seed,
                    "passed": r.passed,
                    "failed": r.failed,
                    "cause": r.cause,
                    "lap_times": list(r.metrics.get("lap_times") or []),
                    "length": r.track_length,
                    "error": r.error,
                }
            )
            emit(out[-1])
            if deadline is not None and time.perf_counter() > deadline:
                break
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--tracks", type=int, default=200)
    parser.add_argument("--track-seed", type=int, default=2026)
    parser.add_argument("--seeds", default="1,2")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument(
        "--budget",
        type=float,
        default=None,
        metavar="SECONDS",
        help="stop after this much wall time and report the tracks whose runs all finished",
    )
    parser.add_argument(
        "--tree",
        action="append",
        type=Path,
        default=None,
        metavar="FILE",
        help="measure only this tree (repeatable; default: every tree in trees/)",
    )
    parser.add_argument(
        "--records",
        type=Path,
        default=None,
        metavar="FILE.jsonl",
        help="also write one JSON line per run (track, features, tree, seed, passed, cause)",
    )
    parser.add_argument(
        "--resume",
        action="store_true",
        help="skip the runs already in --records (and append the others to it)",
    )
    args = parser.parse_args()
    if args.resume and args.records is None:
        parser.error("--resume needs --records FILE.jsonl")
    previous: list[dict[str, Any]] = []
    if args.resume and args.records.exists():
        lines = args.records.read_text(encoding="utf-8").splitlines()
        previous = [json.loads(line) for line in lines if line.strip()]
    finished = {_key(r["name"], r["tree"], r["seed"]) for r in previous}
    from bt_linebot.generate import generate_track, parse_features

    seeds = [int(s) for s in args.seeds.split(",")]
    trees = [t.resolve() for t in args.tree] if args.tree else sorted((REPO / "trees").glob("*.xml"))
    chances = parse_features(FEATURES)
    started = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="unseen-") as tmp:
        tracks = [generate_track(args.track_seed, i, chances) for i in range(args.tracks)]
        files = []
        for track in tracks:
            path = Path(tmp) / f"{track.name}.yaml"
            path.write_text(track.text, encoding="utf-8")
            files.append(path)
        generated = time.perf_counter() - started
        all_features = {t.name: t.features for t in tracks}
        mode = "a" if args.resume else "w"
        sink = args.records.open(mode, encoding="utf-8") if args.records is not None else None

        def emit(r: dict[str, Any]) -> None:
            # Written as each run ends, so that an interrupted measurement still leaves its records.
            if sink is not None:
                sink.write(
                    json.dumps(
                        {**r, "tree": Path(r["tree"]).name, "features": all_features[r["name"]]},
                        sort_keys=True,
                    )
                    + "\n"
                )
                sink.flush()

        deadline = started + args.budget if args.budget is not None else None
        try:
            import bt_linebot.sweep  # noqa: F401

            engine = "sweep engine (LocalBackend)"
            records = _through_sweep(files, trees, seeds, args.workers, deadline, emit, finished)
        except ImportError:
            engine = "multiprocessing pool"
            jobs = [
                (str(f), str(t), f.stem, s)
                for f in files
                for t in trees
                for s in seeds
                if _key(f.stem, str(t), s) not in finished
            ]
            records = []
            with get_context("spawn").Pool(args.workers) as pool:
                for record in pool.imap(_run_one, jobs):
                    records.append(record)
                    emit(record)
                    if deadline is not None and time.perf_counter() > deadline:
                        break
                pool.terminate()
    # With a budget, report only the tracks whose runs all finished.
    per_track = len(trees) * len(seeds)
    wanted = {_key(f.stem, str(t), s) for f in files for t in trees for s in seeds}
    records = [r for r in previous if _key(r["name"], r["tree"], r["seed"]) in wanted] + records
    runs: dict[str, list[dict[str, Any]]] = defaultdict(list)
    for record in records:
        runs[record["name"]].append(record)
    tracks = [t for t in tracks if len(runs[t.name]) == per_track]
    records = [r for t in tracks for r in runs[t.name]]
    done = len(tracks)
    wall = time.perf_counter() - started
    features = {t.name: t.features for t in tracks}
    _table(records, features, trees)
    if sink is not None:
        sink.close()
    if done < args.tracks:
        print(
            f"budget of {args.budget:g} s reached: {done} of {args.tracks} tracks completed (all their runs)"
        )
    print(
        f"{len(tracks)} tracks (generate --seed {args.track_seed}, features {FEATURES}) x "
        f"{len(trees)} trees x seeds {args.seeds} = {len(records)} runs via the {engine}, "
        f"{args.workers} workers; generation {generated:.0f} s, total wall {wall:.0f} s (measured "
        "under load)"
    )
    counts = {name: sum(f[name] for f in features.values()) for name, _ in COLUMNS}
    print("tracks with each feature: " + ", ".join(f"{h} {counts[n]}" for n, h in COLUMNS))
    return 0


def _rate(rows: list[dict[str, Any]]) -> str:
    if not rows:
        return "-"
    return f"{100.0 * sum(r['passed'] for r in rows) / len(rows):.0f}% ({len(rows)})"


def _table(records: list[dict[str, Any]], features: dict[str, dict[str, bool]], trees: list[Path]) -> None:
    by_tree: dict[str, list[dict[str, Any]]] = defaultdict(list)
    for r in records:
        by_tree[Path(r["tree"]).name].append(r)
    table = Table(title="unseen tracks: pass rate (runs) and median lap time / ideal")
    table.add_column("tree")
    table.add_column("all", justify="right")
    for _, heading in COLUMNS:
        table.add_column(heading, justify="right")
    table.add_column("lap / ideal", justify="right")
    table.add_column("no obstacle", justify="right")
    table.add_column("top cause", justify="left")
    for tree in trees:
        rows = by_tree[tree.name]
        cells = [_rate(rows)] + [_rate([r for r in rows if features[r["name"]][n]]) for n, _ in COLUMNS]
        ratios = [
            statistics.median(r["lap_times"]) / (r["length"] / IDEAL_SPEED) for r in rows if r["lap_times"]
        ]
        # The lap-time goal of the competition tree is on tracks without obstacles (a detour is slow).
        clear = [
            statistics.median(r["lap_times"]) / (r["length"] / IDEAL_SPEED)
            for r in rows
            if r["lap_times"]
            and not (features[r["name"]]["obstacle"] or features[r["name"]]["obstacle_on_curve"])
        ]
        causes: dict[str, int] = defaultdict(int)
        for r in rows:
            if not r["passed"] and r.get("cause"):
                causes[r["cause"]] += 1
        top = max(causes.items(), key=lambda kv: kv[1]) if causes else ("-", 0)
        table.add_row(
            tree.name,
            *cells,
            f"{statistics.median(ratios):.2f}" if ratios else "-",
            f"{statistics.median(clear):.2f}" if clear else "-",
            f"{top[0]} ({top[1]})" if causes else "-",
        )
    Console(width=200).print(table)


if __name__ == "__main__":
    sys.exit(main())
