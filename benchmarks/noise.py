"""Noise sweep: challenges 1-4 x seeds at 1x, 2x and 5x of each single noise source, per tree.

Issue 11's measurement: for each tree, each noise source of the scenario's ``noise:`` mapping
(``motor``, ``slip``, ``line_flip``, ``range_sigma``) is scaled on its own by 2 and by 5 — the
others keep the scenario's levels — beside the unscaled runs (1x, shared by every source). The
runs go through the sweep engine (:mod:`bt_linebot.sweep`: a :class:`~bt_linebot.sweep.NoiseSourceScale`
per point, exactly what ``bt-linebot sweep --noise-scale slip=5`` runs) on local worker processes
(2 by default: the machine is shared). Each finished run is appended to ``--results`` (the sweep's
own JSON lines) at once; ``--resume`` skips the runs already there, so an interrupted sweep goes on
where it stopped, and ``--table-only`` prints the table again from the file.

The table has one row per tree x source: the passes at 1x, 2x and 5x, the goal (at least 97.5 %
at 5x) and the most common first failure at the scales that failed, with the failing runs
(``c3s13`` is challenge 3, seed 13).

Usage::

    nice -n 10 python benchmarks/noise.py [--tree FILE]... [--seeds 1-20] [--workers 2]
        [--sources slip,line_flip] [--scales 2,5] [--results out/noise.jsonl] [--resume] [--table-only]
"""

from __future__ import annotations

import argparse
import collections
import json
import sys
import time
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.table import Table

from bt_linebot import sweep
from bt_linebot.sweep.spec import record_key

REPO = Path(__file__).resolve().parent.parent
CHALLENGES = [REPO / "scenarios" / f"challenge{n}.yaml" for n in (1, 2, 3, 4)]
TREES = [REPO / "trees" / "seed_agent.xml", REPO / "trees" / "competition.xml"]
SOURCES = ("slip", "line_flip", "motor", "range_sigma")
GOAL = 0.975
"""Issue 11: each tree passes at least 97.5 % of the runs at 5x of any single noise source."""


def point_of(record: dict[str, Any]) -> tuple[str, float]:
    """The (source, scale) of a results line: ``("*", 1.0)`` for the unscaled runs."""
    for key in record.get("modifiers") or ():
        source, _, factor = str(key).partition(" x")
        if source in SOURCES:
            return source, float(factor)
    return "*", float(record.get("noise_scale", 1.0))


def run_name(record: dict[str, Any]) -> str:
    """``c3s13``: the challenge number and the seed of a run."""
    stem = Path(str(record["scenario"])).stem.replace("challenge", "c")
    return f"{stem}s{record['seed']}"


def table(records: list[dict[str, Any]], scales: list[float]) -> Table:
    """One row per tree x source: passes per scale, the 5x goal, the commonest first failure."""
    out = Table(title="noise sweep: challenges 1-4, one noise source scaled at a time")
    columns = ["tree", "source", "1x", *(f"{k:g}x" for k in scales), "goal 5x", "top first failure"]
    for column in columns:
        out.add_column(column)
    by_point: dict[tuple[str, str, float], list[dict[str, Any]]] = collections.defaultdict(list)
    for r in records:
        by_point[(Path(str(r["tree"])).name, *point_of(r))].append(r)
    trees = sorted({tree for tree, _, _ in by_point}, key=lambda t: (t != "seed_agent.xml", t))

    def cell(runs: list[dict[str, Any]]) -> str:
        return f"{sum(bool(r['passed']) for r in runs)}/{len(runs)}" if runs else "-"

    for tree in trees:
        base = by_point.get((tree, "*", 1.0), [])
        for source in SOURCES:
            scaled = {k: by_point.get((tree, source, k), []) for k in scales}
            if not any(scaled.values()):
                continue
            five = scaled.get(5.0, [])
            met = "-"
            if five:
                rate = sum(bool(r["passed"]) for r in five) / len(five)
                met = f"[green]{rate:.1%} yes[/]" if rate >= GOAL else f"[red]{rate:.1%} no[/]"
            failing = [r for k in scales for r in scaled[k] if not r["passed"]]
            causes = collections.Counter(str(r["cause"] or r.get("error")) for r in failing)
            top = ", ".join(f"{c} {n}" for c, n in causes.most_common(2))
            if failing:
                top += " (" + " ".join(f"{run_name(r)}@{point_of(r)[1]:g}x" for r in failing[:6]) + ")"
            out.add_row(tree, source, cell(base), *(cell(scaled[k]) for k in scales), met, top)
    return out


def read(path: Path) -> list[dict[str, Any]]:
    """The results lines of ``path`` (none when it does not exist)."""
    if not path.exists():
        return []
    return [json.loads(line) for line in path.read_text().splitlines() if line.strip()]


def main(argv: list[str] | None = None) -> int:
    """Run the sweep (or read it back) and print the table; exit 1 when a 5x goal is missed."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "--tree", action="append", default=None, help="tree XML, repeatable (default: seed, competition)"
    )
    parser.add_argument("--seeds", default="1-20", help="seeds, e.g. 1-20 or 1,4,7 (default 1-20)")
    parser.add_argument("--challenges", default="1-4", help="challenge numbers (default 1-4)")
    parser.add_argument(
        "--sources", default=",".join(SOURCES), help="noise sources to scale (default: all four)"
    )
    parser.add_argument("--scales", default="2,5", help="factors besides 1x (default 2,5)")
    parser.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    parser.add_argument(
        "--results", type=Path, default=REPO / "out" / "noise.jsonl", help="the sweep's JSON lines, appended"
    )
    parser.add_argument("--table-only", action="store_true", help="print the table of --results, run nothing")
    parser.add_argument("--resume", action="store_true", help="skip the runs already in --results")
    args = parser.parse_args(argv)

    scales = [float(k) for k in args.scales.split(",") if k.strip()]
    sources = [s.strip() for s in args.sources.split(",") if s.strip()]
    unknown = [s for s in sources if s not in SOURCES]
    if unknown:
        parser.error(f"--sources: no noise source {unknown[0]!r}; the sources are {', '.join(SOURCES)}")
    console = Console(width=220)
    if args.table_only:
        console.print(table(read(args.results), scales))
        return 0
    trees = [str(Path(t)) for t in args.tree] if args.tree else [str(t) for t in TREES]
    scenarios = [str(CHALLENGES[n - 1]) for n in sweep.parse_seeds(args.challenges)]
    points: list[sweep.NoiseSetting] = [1.0, *(sweep.NoiseSourceScale(s, k) for s in sources for k in scales)]
    specs = sweep.build_matrix(scenarios, trees, sweep.parse_seeds(args.seeds), noise_scales=points)
    prepared = sweep.prepare(specs)
    previous = read(args.results) if args.resume else []
    done = {record_key(r) for r in previous}
    # The 5x runs first (the goal), then 2x, then the unscaled; seed by seed within a scale, so a
    # sweep cut short has as many runs in every cell of the table.
    order = {5.0: 0, 2.0: 1}
    tasks = sorted(
        (t for t in prepared.tasks if t.key not in done),
        key=lambda t: (
            order.get(max((getattr(m, "factor", 1.0) for m in t.spec.modifiers), default=1.0), 2),
            t.seed,
        ),
    )
    wanted = {t.key for t in prepared.tasks}
    records = [r for r in previous if record_key(r) in wanted]
    args.results.parent.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    with sweep.LocalBackend(workers=args.workers) as backend, args.results.open("a") as sink:
        for record in backend.run(tasks, prepared.worlds):
            records.append(record.to_dict())
            sink.write(json.dumps(records[-1]) + "\n")
            sink.flush()
    console.print(table(records, scales))
    console.print(
        f"{len(tasks)} runs, {time.perf_counter() - started:.0f} s wall with {args.workers} workers"
    )
    missed = [r for r in records if point_of(r)[1] == 5.0 and point_of(r)[0] in SOURCES and not r["passed"]]
    per_point = collections.Counter((r["tree"], point_of(r)[0]) for r in missed)
    totals = collections.Counter((r["tree"], point_of(r)[0]) for r in records if point_of(r)[1] == 5.0)
    return 1 if any(per_point[k] > (1 - GOAL) * totals[k] for k in per_point) else 0


if __name__ == "__main__":
    sys.exit(main())
