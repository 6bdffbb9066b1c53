"""``bt-linebot sweep SCENARIO_OR_DIR... [--tree FILE]... [--seeds SPEC] [--set TARGET.PORT=V1,V2,...]...
[--noise-scale K1,SOURCE=K2,...] [--workers N] [--dask ADDRESS|local] [--results FILE.jsonl] [--resume]
[--json FILE|-] [--junit FILE] [--html DIR [--html-all]] [--quiet]``.

Runs the matrix scenarios × trees × seeds × settings × noise scales on local worker processes or a
Dask cluster (engine: :mod:`bt_linebot.sweep`), appends one JSON line per run to the results file
as runs finish, and prints a summary table per group. Exit status: 0 every run passed, 1 some run
failed (or raised), 2 invalid input (nothing runs).

The handler is a pipeline of named steps, like ``run``'s: options, matrix, outputs, resume,
backend, execute, report. A new option adds its argument in :func:`register` (outputs go in the
``outputs`` group and are checked in :func:`check_outputs`) and its work at the step it belongs to.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from bt_linebot.cli.agent_options import add_nodes_option

# Re-exported: the sweep checks its outputs before the first run.
from bt_linebot.cli.sweep_outputs import check_outputs as check_outputs
from bt_linebot.cli.sweep_outputs import guard_outputs as guard_outputs
from bt_linebot.errors import InputError
from bt_linebot.render.output import write_text
from bt_linebot.sweep import (
    Backend,
    DaskBackend,
    LocalBackend,
    Prepared,
    RunRecord,
    Summary,
    build_matrix,
    default_workers,
    discover,
    parse_noise_scales,
    parse_seeds,
    parse_settings,
    prepare,
    summarize,
)
from bt_linebot.sweep.faults import parse_fault_options
from bt_linebot.sweep.matrix import check_trees
from bt_linebot.sweep.report import junit_xml, leaderboard_table, summary_table
from bt_linebot.sweep.results import (
    DEFAULT_RESULTS,
    ResultsWriter,
    read_results,
)

REPORT_WIDTH = 160
"""Width of the summary table when the output is not a terminal."""

_DIGITS = re.compile(r"[0-9]+")

MAX_WORKERS = 256
"""Most local worker processes (more would only compete for the same cores)."""


def register(subparsers: Any) -> None:
    """Add the ``sweep`` subcommand."""
    parser: argparse.ArgumentParser = subparsers.add_parser(
        "sweep",
        help="run many challenges x trees x seeds x settings in parallel and summarise them",
        description="Run every combination of scenarios (a directory: every *.yaml below it, except the "
        "tracks without a challenge that others there extend), trees, seeds, --set port values and noise "
        "scales, on local worker processes or a Dask cluster. One JSON line per run goes to the results "
        "file as runs finish. "
        "Exit status: 0 every run passed, 1 some run failed, 2 invalid input.",
    )
    parser.add_argument(
        "scenarios", metavar="SCENARIO_OR_DIR", nargs="+", help="challenge files or directories"
    )
    matrix = parser.add_argument_group("the matrix")
    matrix.add_argument(
        "--tree",
        metavar="FILE",
        action="append",
        default=None,
        help="behaviour-tree XML; repeat to compare trees (a leaderboard). Default: each "
        "scenario's agent.tree, else trees/seed_agent.xml",
    )
    matrix.add_argument(
        "--seeds",
        metavar="SPEC",
        default=None,
        help="seeds: A-B, A,B,C or a mix (1-10,20). Default: each scenario's own seed",
    )
    matrix.add_argument(
        "--set",
        metavar="TARGET.PORT=V1,V2,...",
        action="append",
        default=[],
        dest="settings",
        help="sweep a port: TARGET is a node's name or a node type (every node of it); repeat for a grid",
    )
    matrix.add_argument(
        "--noise-scale",
        metavar="K1,K2,...",
        default="1",
        help="multiply every noise source by each K (default 1; 0 is noise off); SOURCE=K "
        "multiplies one source (motor, slip, line_flip, range_sigma): 1,slip=5,line_flip=5",
    )
    matrix.add_argument(
        "--fault",
        metavar="YAML",
        action="append",
        default=[],
        dest="faults",
        help="add this fault to every run, written as a scenario's faults: item, e.g. "
        "'line_sensor: {index: 4, stuck: 0}'; repeat for several at once",
    )
    add_nodes_option(matrix)
    execution = parser.add_argument_group("execution")
    execution.add_argument(
        "--workers",
        metavar="N",
        default=None,
        help=f"local worker processes (default: the cores, {default_workers()} here); "
        "with --dask local, the cluster's workers",
    )
    execution.add_argument(
        "--dask",
        metavar="ADDRESS|local",
        default=None,
        help="run on a Dask scheduler (tcp://host:8786) or a LocalCluster started for the "
        "sweep (needs pip install 'bt-linebot[dask]')",
    )
    outputs = parser.add_argument_group("outputs")
    outputs.add_argument(
        "--results",
        metavar="FILE.jsonl",
        default=DEFAULT_RESULTS,
        help=f"append one JSON line per run here (default {DEFAULT_RESULTS})",
    )
    outputs.add_argument(
        "--resume",
        action="store_true",
        help="skip the runs already in the results file (errors are run again)",
    )
    outputs.add_argument(
        "--json", metavar="FILE|-", default=None, help="write the summary as JSON (- for stdout)"
    )
    outputs.add_argument(
        "--junit", metavar="FILE", default=None, help="write a JUnit XML report, one case per run"
    )
    outputs.add_argument(
        "--html",
        metavar="DIR",
        default=None,
        help="DIR/index.html: the summary table linking to HTML replays of the failing runs",
    )
    outputs.add_argument(
        "--html-all", action="store_true", help="with --html: replays of every run, passing too"
    )
    outputs.add_argument("--quiet", action="store_true", help="no progress bar and no notes on stderr")
    parser.set_defaults(handler=sweep)


# ---------------------------------------------------------------------- the steps
@dataclass
class Plan:
    """What the sweep will do, every input checked."""

    prepared: Prepared
    skipped: dict[str, list[str]]
    workers: int | None
    outputs: dict[str, Path | None] = field(default_factory=dict)
    previous: list[RunRecord] = field(default_factory=list)
    """Records of this matrix already in the results file (``--resume``)."""
    order: dict[tuple[Any, ...], int] = field(default_factory=dict)
    """Each run's place in the matrix (the report lists runs in this order, however they finished)."""


def parse_workers(text: str | None) -> int | None:
    """``--workers N``: a whole number, 1 or more."""
    if text is None:
        return None
    if _DIGITS.fullmatch(text) is None:
        raise InputError.single(
            "--workers", 0, 0, f"expected a whole number of workers (1 or more), got {text!r}"
        )
    if int(text) < 1:
        raise InputError.single("--workers", 0, 0, f"must be 1 or more, got {text}")
    if len(text) > 6 or int(text) > MAX_WORKERS:
        raise InputError.single(
            "--workers",
            0,
            0,
            f"at most {MAX_WORKERS} worker processes, got {text} "
            f"(runs are CPU-bound: this machine has {default_workers()} cores)",
        )
    return int(text)


def plan(args: argparse.Namespace) -> Plan:
    """Check every option and input, build the matrix and resolve it (nothing runs yet)."""
    problems = []
    parsed: dict[str, Any] = {}
    for name, parse in (
        ("seeds", lambda: parse_seeds(args.seeds) if args.seeds is not None else [None]),
        ("noise", lambda: parse_noise_scales(args.noise_scale)),
        ("faults", lambda: parse_fault_options(args.faults)),
        ("settings", lambda: parse_settings(args.settings)),
        ("workers", lambda: parse_workers(args.workers)),
        ("found", lambda: discover(args.scenarios)),
        ("trees", lambda: check_trees(args.tree or [])),
    ):
        try:
            parsed[name] = parse()
        except InputError as error:
            problems.extend(error.diagnostics)
    if args.dask is not None and args.dask != "local" and args.workers is not None:
        problems.extend(
            InputError.single(
                "--workers",
                0,
                0,
                "applies to local workers and --dask local; a Dask "
                "scheduler's workers are started with `dask worker`",
            ).diagnostics
        )
    if problems:
        raise InputError(problems)
    specs = build_matrix(
        parsed["found"].files,
        trees=args.tree or [None],
        seeds=parsed["seeds"],
        settings=parsed["settings"],
        noise_scales=parsed["noise"],
        modifiers=parsed["faults"],
    )
    prepared = prepare(specs, args.nodes)
    result = Plan(
        prepared=prepared,
        skipped=parsed["found"].skipped,
        workers=parsed["workers"],
        order={task.key: index for index, task in enumerate(prepared.tasks)},
    )
    result.outputs = check_outputs(args, prepared)
    return result


def resume(args: argparse.Namespace, the_plan: Plan) -> None:
    """With ``--resume``: drop the tasks whose run is already in the results file (errors run again)."""
    if not args.resume:
        return
    path = the_plan.outputs["results"]
    assert path is not None
    wanted = {task.key for task in the_plan.prepared.tasks}
    latest: dict[tuple[Any, ...], RunRecord] = {}
    for record in read_results(path):
        if record.key in wanted:
            latest[record.key] = record
    done = {key for key, record in latest.items() if record.error is None}
    tasks = {task.key: task for task in the_plan.prepared.tasks}
    the_plan.previous = [record for key, record in latest.items() if key in done]
    for record in the_plan.previous:
        # The same run by content: report it under the names this sweep gives its files.
        record.scenario, record.tree = tasks[record.key].spec.scenario, tasks[record.key].tree
    before = len(the_plan.prepared.tasks)
    the_plan.prepared.tasks = [task for task in the_plan.prepared.tasks if task.key not in done]
    note(args, f"resuming: {before - len(the_plan.prepared.tasks)} of {before} runs already in {path}")


def make_backend(args: argparse.Namespace, the_plan: Plan) -> Backend:
    """Local worker processes, or Dask (connected now, so an unreachable scheduler stops the sweep here)."""
    tasks = len(the_plan.prepared.tasks)
    if args.dask is not None:
        return DaskBackend(args.dask, the_plan.workers)
    return LocalBackend(max(1, min(the_plan.workers or default_workers(), tasks)))


def execute(args: argparse.Namespace, the_plan: Plan, backend: Backend) -> list[RunRecord]:
    """Run the tasks, writing each record as it arrives; returns every record of the matrix, in order."""
    from rich.console import Console
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    tasks = the_plan.prepared.tasks
    records: list[RunRecord] = list(the_plan.previous)
    progress = Progress(
        TextColumn("sweep"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("{task.fields[failed]} failed"),
        TimeElapsedColumn(),
        TextColumn("ETA"),
        TimeRemainingColumn(),
        console=Console(stderr=True),
        transient=True,
        disable=args.quiet or not tasks,
    )
    path = the_plan.outputs["results"]
    assert path is not None
    with ResultsWriter(path) as writer, progress:
        bar = progress.add_task("runs", total=len(tasks), failed=0)
        failed = 0
        for record in backend.run(tasks, the_plan.prepared.worlds):
            writer.write(record)
            records.append(record)
            failed += not record.passed
            progress.update(bar, advance=1, failed=failed)
    records.sort(key=lambda r: the_plan.order.get(r.key, len(the_plan.order)))
    return records


def report(args: argparse.Namespace, the_plan: Plan, records: list[RunRecord]) -> Summary:
    """Print the summary table (and leaderboard); write the JSON summary and the JUnit report."""
    from rich.console import Console

    summary = summarize(records)
    to_stdout_json = args.json == "-"
    stream = sys.stderr if to_stdout_json else sys.stdout
    console = Console(file=stream, highlight=False, width=None if stream.isatty() else REPORT_WIDTH)
    console.print(summary_table(summary))
    if len(summary.trees) > 1:
        console.print(leaderboard_table(summary))
    errors = sum(1 for r in records if r.error is not None)
    if errors:
        first = next(r for r in records if r.error is not None)
        console.print(
            f"{errors} runs raised; the first: {first.scenario} seed {first.seed}: {first.error}",
            markup=False,
        )
    if to_stdout_json:
        sys.stdout.write(json.dumps(summary.to_dict(), indent=2) + "\n")
    if (json_path := the_plan.outputs.get("json")) is not None:
        write_text(json_path, json.dumps(summary.to_dict(), indent=2) + "\n")
        note(args, f"wrote {json_path}")
    if (junit_path := the_plan.outputs.get("junit")) is not None:
        write_text(junit_path, junit_xml(records))
        note(args, f"wrote {junit_path}")
    note(args, f"results: {the_plan.outputs['results']}")
    return summary


def note(args: argparse.Namespace, message: str) -> None:
    """A note on stderr, unless ``--quiet``."""
    if not args.quiet:
        print(message, file=sys.stderr)


def sweep(args: argparse.Namespace) -> int:
    """Handle ``bt-linebot sweep``; returns the exit status."""
    the_plan = plan(args)
    for base, users in the_plan.skipped.items():
        verb = "extends" if len(users) == 1 else "extend"
        note(
            args,
            f"skipped {base}: a track without a challenge that {', '.join(users)} {verb}; "
            "name it on its own to sweep it",
        )
    tasks = list(the_plan.prepared.tasks)  # the replays may need the runs --resume skips
    resume(args, the_plan)
    backend = make_backend(args, the_plan)
    try:
        records = execute(args, the_plan, backend)
    finally:
        backend.close()
    summary = report(args, the_plan, records)
    if (html_dir := the_plan.outputs.get("html")) is not None:
        from bt_linebot.render.replay.sweep_pages import write_sweep_pages

        index = write_sweep_pages(
            html_dir,
            summary,
            tasks,
            the_plan.prepared.worlds,
            all_runs=args.html_all,
            progress=lambda text: note(args, text),
        )
        note(args, f"wrote {index}")
    return 0 if summary.all_passed else 1
