"""Fault matrix: challenges 1-4 x seeds 1..10 for each single fault, as a pass-rate table.

Each run is ``bt-linebot run scenarios/challengeN.yaml --seed S`` with one fault added to the
scenario's own (:func:`bt_linebot.scenario.faults.with_faults`), driven by the same agent factory
(:func:`bt_linebot.cli.run.make_agent`). The faults are the single faults of issue 16, on both
sides: each line sensor stuck at 0 and at 1, each ranger stuck at its minimum and at its maximum,
a weak motor (gain 0.8), a slipping wheel (5 %) and a dead encoder, left and right. The table has
one row per fault: the pass count per challenge and overall, issue 16's goal for the fault and
whether it is met, and the commonest first failures. The exit status is 1 when a goal is missed.

Selecting faults (both options may be repeated; a fault is run when any of them selects it):

* ``--only FAULT`` names one fault exactly, by its label as the table prints it
  (``'line_sensor[1] stuck 0'``, ``'wheel right slip 0.05'``) or by its YAML text
  (``'line_sensor: {index: 1, stuck: 0}'``, spacing free). A name that is not a fault of the
  matrix is an error (exit status 2), never an empty run.
* ``--match REGEX`` selects the faults whose whole label matches *REGEX* (anchored at both ends,
  :func:`re.fullmatch`): ``'line_sensor.*'`` every line sensor, ``'.* right .*'`` every right-side
  fault, ``'ranger\\[1\\] stuck .*'`` the front ranger both ways. A regex that selects nothing is
  an error too.

Runs are spread over worker processes (2 by default: the machine is shared); each finished run is
appended to ``--results`` (JSON lines, one record per run with its tree) at once, so an interrupted
matrix still has its table: ``--resume`` skips the runs of the same tree already in the file, and
``--table-only`` prints the table (and the goals' exit status) again from the file.

Usage::

    nice -n 10 python benchmarks/faults.py [--tree FILE] [--seeds 1-10] [--challenges 1-4]
        [--workers 2] [--only FAULT]... [--match REGEX]... [--results out/faults.jsonl]
        [--resume] [--table-only]
"""

from __future__ import annotations

import argparse
import collections
import json
import multiprocessing
import re
import sys
import time
from pathlib import Path

from rich.console import Console
from rich.table import Table

from bt_linebot.errors import InputError
from bt_linebot.scenario.faults import parse_fault
from bt_linebot.sweep import parse_seeds


REPO = Path(__file__).resolve().parent.parent
CHALLENGES = {n: REPO / "scenarios" / f"challenge{n}.yaml" for n in (1, 2, 3, 4)}
SIDES = ("left", "right")

FAULTS: list[str] = [
    *(f"line_sensor: {{index: {i}, stuck: {v}}}" for v in (0, 1) for i in range(5)),
    *(f"ranger: {{index: {i}, stuck: {v}}}" for v in ("min", "max") for i in range(3)),
    *(f"motor: {{side: {s}, gain: 0.8}}" for s in SIDES),
    *(f"wheel: {{side: {s}, slip: 0.05}}" for s in SIDES),
    *(f"encoder: {{side: {s}, dead: true}}" for s in SIDES),
]
"""Every single fault of the matrix, as a ``--fault`` YAML item."""

GOALS: dict[str, tuple[tuple[int, ...], float]] = {
    "line_sensor": ((1, 3, 4), 0.90),
    "ranger": ((1, 3, 4), 0.90),
    "motor": ((1, 2, 3, 4), 0.95),
    "wheel": ((1, 2, 3, 4), 0.95),
    "encoder": ((1, 2, 3, 4), 0.80),
}
"""Issue 16's goals: the device's challenges and the pass rate wanted on them. A stuck ranger must
also never stall on challenge 2 (the obstacle: a blind front ranger may collide, not stall)."""


def label(fault_text: str) -> str:
    """The fault's label (``line_sensor[1] stuck 0``), as the referee and the table name it."""
    return parse_fault(fault_text).label


def select(only: list[str], match: list[str]) -> list[str]:
    """The matrix's faults named by ``--only`` (exactly) or matched by ``--match`` (anchored regex).

    With neither, every fault. The order is the matrix's.

    Raises:
        InputError: An ``--only`` that names no fault of the matrix, a ``--match`` that is not a
            regular expression or selects nothing.
    """
    if not only and not match:
        return list(FAULTS)
    by_label = {label(f): f for f in FAULTS}
    by_item = {parse_fault(f): f for f in FAULTS}
    chosen: set[str] = set()
    for name in only:
        if name in by_label:
            chosen.add(by_label[name])
            continue
        try:
            fault = by_item.get(parse_fault(name, "--only"))
        except InputError:
            fault = None
        if fault is None:
            raise InputError.single(
                "--only", 0, 0, f"{name!r} is not a fault of the matrix; its faults: {', '.join(by_label)}"
            )
        chosen.add(fault)
    for pattern in match:
        try:
            compiled = re.compile(pattern)
        except re.error as error:
            raise InputError.single(
                "--match", 0, 0, f"{pattern!r} is not a regular expression: {error}"
            ) from None
        found = [f for name, f in by_label.items() if compiled.fullmatch(name)]
        if not found:
            raise InputError.single(
                "--match", 0, 0, f"{pattern!r} matches no whole label; the labels: {', '.join(by_label)}"
            )
        chosen.update(found)
    return [f for f in FAULTS if f in chosen]


def run_one(job: tuple[str, int, int, str | None]) -> dict[str, object]:
    """Run one challenge with one seed and one fault; return a small picklable summary."""
    fault_text, challenge, seed, tree = job
    from bt_linebot.cli.run import make_agent, resolve_tree
    from bt_linebot.runner import run_episode
    from bt_linebot.scenario import load_world
    from bt_linebot.scenario.faults import with_faults

    world = with_faults(load_world(CHALLENGES[challenge]), [parse_fault(fault_text)])
    agent = make_agent(world, resolve_tree(tree, world))
    started = time.perf_counter()
    result = run_episode(world, agent, seed)
    failed = [c for c in result.criteria if not c.passed]
    final = [c for c in failed if c.name in ("direction", "stay_on_track", "progress", "time_limit")]
    return {
        "fault": fault_text,
        "tree": tree,
        "challenge": challenge,
        "seed": seed,
        "passed": result.passed,
        "cause": (final or failed)[0].name if failed else None,
        "sim_time": float(result.metrics.get("sim_time", 0.0)),  # type: ignore[arg-type]
        "wall": time.perf_counter() - started,
        "believed": result.belief.get("faults", []),
        "agent_laps": result.belief.get("laps"),
    }


def goal_met(fault: str, runs: list[dict[str, object]]) -> bool | None:
    """Whether *runs* of *fault* meet issue 16's goal (``None``: none of them is on its challenges)."""
    challenges, rate = GOALS[fault.split(":", 1)[0]]
    goal_runs = [r for r in runs if r["challenge"] in challenges]
    if not goal_runs:
        return None
    met = sum(bool(r["passed"]) for r in goal_runs) >= rate * len(goal_runs)
    if fault.startswith("ranger"):
        met = met and not any(r["cause"] == "progress" for r in runs if r["challenge"] == 2)
    return met


def by_fault(results: list[dict[str, object]]) -> dict[str, list[dict[str, object]]]:
    """The runs of each fault, in the matrix's order (faults no longer in it last)."""
    grouped: dict[str, list[dict[str, object]]] = collections.defaultdict(list)
    for r in results:
        grouped[str(r["fault"])].append(r)
    order = [f for f in FAULTS if f in grouped] + [f for f in grouped if f not in FAULTS]
    return {f: grouped[f] for f in order}


def table(results: list[dict[str, object]], title: str) -> Table:
    """One row per fault: passes per challenge, overall, the goal, whether met, the commonest causes."""
    out = Table(title=title)
    for column in ("fault", "ch1", "ch2", "ch3", "ch4", "all", "goal", "met", "failures"):
        out.add_column(column)
    for fault, runs in by_fault(results).items():
        cells = []
        for n in (1, 2, 3, 4):
            mine = [r for r in runs if r["challenge"] == n]
            cells.append(f"{sum(bool(r['passed']) for r in mine)}/{len(mine)}" if mine else "-")
        challenges, rate = GOALS.get(fault.split(":", 1)[0], ((), 0.0))
        met = {None: "-", True: "[green]yes[/]", False: "[red]no[/]"}[goal_met(fault, runs)]
        goal = f">= {rate:.0%} on ch {','.join(map(str, challenges))}"
        if fault.startswith("ranger"):
            goal += ", no ch2 stall"
            stalls = sum(r["cause"] == "progress" for r in runs if r["challenge"] == 2)
            met += f" (ch2 stalls {stalls})"
        failed = [r for r in runs if not r["passed"]]
        causes = collections.Counter(f"ch{r['challenge']} {r['cause']}" for r in failed)
        top = ", ".join(f"{c} {k}" for c, k in causes.most_common(3))
        passed = sum(bool(r["passed"]) for r in runs)
        out.add_row(label(fault), *cells, f"{passed}/{len(runs)}", goal, met, top)
    return out


def read_results(path: Path, tree: str | None) -> list[dict[str, object]]:
    """The records of *path* run with *tree* (records without a tree: the scenarios' own)."""
    if not path.exists():
        return []
    records = [json.loads(line) for line in path.read_text().splitlines() if line.strip()]
    return [r for r in records if r.get("tree") == tree]


def report(console: Console, results: list[dict[str, object]], title: str) -> int:
    """Print the table; 1 when a goal is missed, else 0."""
    console.print(table(results, title))
    missed = [label(f) for f, runs in by_fault(results).items() if goal_met(f, runs) is False]
    if missed:
        console.print(f"goal missed: {', '.join(missed)}")
    return 1 if missed else 0


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    """The command line (see the module's docstring)."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--tree", default=None, help="tree XML (default: each scenario's agent.tree)")
    parser.add_argument("--seeds", default="1-10", help="seeds, e.g. 1-10 or 1,4,7 (default 1-10)")
    parser.add_argument("--challenges", default="1-4", help="challenge numbers (default 1-4)")
    parser.add_argument(
        "--only",
        action="append",
        default=[],
        metavar="FAULT",
        help="run this fault (its label or YAML text, exactly); repeatable",
    )
    parser.add_argument(
        "--match",
        action="append",
        default=[],
        metavar="REGEX",
        help="run the faults whose whole label matches REGEX (re.fullmatch); repeatable",
    )
    parser.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    parser.add_argument(
        "--results", type=Path, default=REPO / "out" / "faults.jsonl", help="JSON lines, appended"
    )
    parser.add_argument(
        "--table-only", action="store_true", help="print the table of --results (this --tree), run nothing"
    )
    parser.add_argument(
        "--resume", action="store_true", help="skip the runs already in --results; table them too"
    )
    return parser.parse_args(argv)


def main(argv: list[str] | None = None) -> int:
    """Run the matrix (or read it back), print the table; 1 when a goal is missed, 2 on bad input."""
    args = parse_args(argv)
    console = Console(width=200)
    title = f"fault matrix: {args.tree or 'scenario trees'}"
    try:
        faults = select(args.only, args.match)
        seeds = parse_seeds(args.seeds)
        challenges = parse_seeds(args.challenges, "--challenges")
        if not set(challenges) <= set(CHALLENGES):
            raise InputError.single("--challenges", 0, 0, f"challenges are 1-4, got {args.challenges!r}")
    except InputError as error:
        for diagnostic in error.diagnostics:
            print(diagnostic.format(), file=sys.stderr)
        return 2
    wanted = {(f, n, s) for f in faults for n in challenges for s in seeds}
    if args.table_only:
        done = read_results(args.results, args.tree)
        return report(console, [r for r in done if (r["fault"], r["challenge"], r["seed"]) in wanted], title)
    jobs = [(f, n, s, args.tree) for f in faults for n in challenges for s in seeds]
    results: list[dict[str, object]] = []
    if args.resume:
        results = [
            r
            for r in read_results(args.results, args.tree)
            if (r["fault"], r["challenge"], r["seed"]) in wanted
        ]
        done_keys = {(r["fault"], r["challenge"], r["seed"]) for r in results}
        jobs = [j for j in jobs if j[:3] not in done_keys]
    args.results.parent.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    with multiprocessing.get_context("spawn").Pool(args.workers) as pool, args.results.open("a") as sink:
        for r in pool.imap_unordered(run_one, jobs, chunksize=1):
            results.append(r)
            sink.write(json.dumps(r) + "\n")
            sink.flush()
    status = report(console, results, title)
    console.print(f"{len(jobs)} runs now, {len(results)} tabled, {time.perf_counter() - started:.0f} s wall")
    return status


if __name__ == "__main__":
    sys.exit(main())
