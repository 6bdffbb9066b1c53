"""``bt-linebot tune SCENARIO_OR_DIR... --tree FILE --param TARGET.PORT=LOW:HIGH... [--trials N]
[--seeds SPEC] [--storage FILE] [--workers N | --dask ADDRESS|local] -o TUNED.xml``.

An Optuna study (engine: :mod:`bt_linebot.tune`) proposes port values; each trial is a sweep of
every scenario × seed with those values set (``--set``'s machinery, the sweep's backends). It
minimises the lap ratio with every run passing (a trial with a failed run is pruned), prints the
best trials as a table and writes the tree with the best values. Exit status: 0 the tuned tree was
written, 1 no trial passed every run (nothing written), 2 invalid input (nothing runs).

The handler is a pipeline of named steps, like ``sweep``'s: plan (every input and output checked),
study, backend, optimise, report, write.
"""

from __future__ import annotations

import argparse
import os
import stat
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from bt_linebot.cli.sweep import REPORT_WIDTH, note, parse_workers
from bt_linebot.errors import Diagnostic, InputError
from bt_linebot.render.output import check_output_file, write_bytes
from bt_linebot.sweep import (
    Backend,
    DaskBackend,
    InProcessBackend,
    LocalBackend,
    Prepared,
    default_workers,
    discover,
    parse_seeds,
    prepare,
)
from bt_linebot.sweep import build_matrix as sweep_matrix
from bt_linebot.textio import file_kind
from bt_linebot.tune.params import check_params, tuned_text
from bt_linebot.tune.study import (
    Evaluation,
    Problem,
    baseline_values,
    best_trials,
    create_study,
    finished_trials,
    make_objective,
    open_storage,
    require_optuna,
)

SHOWN_TRIALS = 5
"""Rows of the best-trials table."""

MAX_TRIALS = 100_000

SQLITE_URL = "sqlite:///"
"""How ``--storage`` names a SQLite database by URL rather than by file (``sqlite:///study.db``)."""


def register(subparsers: Any) -> None:
    """Add the ``tune`` subcommand."""
    parser: argparse.ArgumentParser = subparsers.add_parser(
        "tune",
        help="search port values (Optuna) for the fastest laps with every run passing; write the tuned tree",
        description="Search the ranges of --param ports with Optuna: each trial runs every scenario x seed "
        "with its values (as sweep --set does) and scores the median lap time over the ideal lap, averaged "
        "over the scenarios; a trial with a failed run is pruned (infeasible). Prints the best trials and "
        "writes the tree with the best values (only those attributes change). With --storage the study is "
        "kept and the same command resumes it. Exit status: 0 written, 1 no trial passed every run, "
        "2 invalid input.",
    )
    parser.add_argument(
        "scenarios", metavar="SCENARIO_OR_DIR", nargs="+", help="challenge files or directories"
    )
    parser.add_argument("--tree", metavar="FILE", required=True, help="the behaviour-tree XML to tune")
    parser.add_argument(
        "--param",
        metavar="TARGET.PORT=LOW:HIGH",
        action="append",
        required=True,
        dest="params",
        help="a numeric port to search between LOW and HIGH (TARGET: a node's name or type, "
        "as in sweep --set); repeat for several",
    )
    parser.add_argument(
        "--trials", metavar="N", default="20", help="trials to run (more, when resuming; default 20)"
    )
    parser.add_argument(
        "--seeds",
        metavar="SPEC",
        default=None,
        help="seeds of every trial: A-B, A,B,C or a mix. Default: each scenario's own seed",
    )
    parser.add_argument(
        "--storage",
        metavar="FILE",
        default=None,
        help="keep the study here to resume it: FILE.db/.sqlite (SQLite) or any other name "
        "(Optuna's journal file). Default: in memory",
    )
    parser.add_argument(
        "--sampler-seed", metavar="N", default="0", help="seed of the TPE sampler (default 0)"
    )
    parser.add_argument(
        "--workers",
        metavar="N",
        default=None,
        help=f"local worker processes (default: the cores, {default_workers()} here)",
    )
    parser.add_argument(
        "--dask",
        metavar="ADDRESS|local",
        default=None,
        help="run the trials' runs on a Dask scheduler or a LocalCluster (pip install 'bt-linebot[dask]')",
    )
    parser.add_argument(
        "-o", "--output", metavar="TUNED.xml", required=True, help="where to write the tuned tree"
    )
    parser.add_argument("--quiet", action="store_true", help="no line per trial and no notes on stderr")
    parser.set_defaults(handler=tune)


@dataclass
class Plan:
    """Everything checked: the problem, where the study lives, where the tree goes."""

    problem: Problem
    raw: bytes
    trials: int
    sampler_seed: int
    workers: int | None
    storage: str | None
    output: Path


def _whole(option: str, text: str, low: int, high: int) -> int:
    if not text.isascii() or not text.isdigit() or not low <= int(text) <= high:
        raise InputError.single(option, 0, 0, f"expected a whole number from {low} to {high}, got {text!r}")
    return int(text)


def plan(args: argparse.Namespace) -> Plan:
    """Check every option, input and output (nothing runs yet); every problem at once."""
    require_optuna()
    problems: list[Diagnostic] = []
    parsed: dict[str, Any] = {}
    for name, parse in (
        ("seeds", lambda: parse_seeds(args.seeds) if args.seeds is not None else [None]),
        ("trials", lambda: _whole("--trials", args.trials, 1, MAX_TRIALS)),
        ("sampler_seed", lambda: _whole("--sampler-seed", args.sampler_seed, 0, 2**32 - 1)),
        ("workers", lambda: parse_workers(args.workers)),
        ("found", lambda: discover(args.scenarios)),
    ):
        try:
            parsed[name] = parse()
        except InputError as error:
            problems.extend(error.diagnostics)
    if args.dask is not None and args.dask != "local" and args.workers is not None:
        problems.append(
            Diagnostic(
                "--workers",
                0,
                0,
                "applies to local workers and --dask local; a Dask "
                "scheduler's workers are started with `dask worker`",
            )
        )
    if problems:
        raise InputError(problems)
    files = parsed["found"].files
    # The scenarios and the tree as the sweep checks them (located errors of every file at once).
    prepared = prepare(sweep_matrix(files, trees=[args.tree], seeds=[parsed["seeds"][0]]))
    raw = Path(args.tree).read_bytes()
    params = check_params(args.tree, raw, args.params)
    guard_outputs(args, prepared)
    output = check_output_file(args.output, option="-o")
    if output.suffix.lower() != ".xml":
        raise InputError.single(
            args.output, 0, 0, "-o: the tuned tree is XML; give a file name ending in .xml"
        )
    storage_path = args.storage
    if storage_path is not None:
        check_storage_file(storage_path)
    if storage_path is not None and not storage_path.startswith(SQLITE_URL):
        checked = check_output_file(storage_path, option="--storage")
        if checked.exists() and checked.suffix.lower() in (".xml", ".yaml", ".yml"):
            raise InputError.single(
                storage_path,
                0,
                0,
                "--storage: this is not a study's storage (a tree or "
                "a scenario?); give a .db file or a journal file",
            )
    problem = Problem(scenarios=files, tree=args.tree, params=params, seeds=parsed["seeds"])
    problem.baseline = baseline_values(raw, params)
    return Plan(
        problem=problem,
        raw=raw,
        trials=parsed["trials"],
        sampler_seed=parsed["sampler_seed"],
        workers=parsed["workers"],
        storage=storage_path,
        output=output,
    )


def check_storage_file(storage: str) -> None:
    """Refuse a ``--storage`` that exists and is not a regular file: Optuna would wait forever on a
    pipe with no writer (a journal is read first), or fail on a device."""
    path = storage.removeprefix(SQLITE_URL)
    try:
        mode = os.stat(path).st_mode
    except (OSError, ValueError):
        return  # not there yet (the study is created), or a name check_output_file reports
    if not stat.S_ISREG(mode) and not stat.S_ISDIR(mode):
        raise InputError.single(
            path,
            0,
            0,
            f"--storage: is not a regular file ({file_kind(mode)}), not a "
            "study's storage; give a .db file or a journal file",
        )


def guard_outputs(args: argparse.Namespace, prepared: Prepared) -> None:
    """Refuse a ``-o`` or ``--storage`` that names an input (the tree, a scenario, a file it extends, a
    node file) or each other (see :mod:`bt_linebot.cli.outputs`)."""
    from bt_linebot.cli.outputs import OutputPlan

    plan = OutputPlan()
    plan.output("-o", args.output)
    storage = args.storage
    if storage is not None and storage.startswith(SQLITE_URL):
        storage = storage.removeprefix(SQLITE_URL) or None  # sqlite:///study.db is the file study.db
    plan.output("--storage", storage)
    plan.prepared_inputs(prepared)
    plan.check()


def open_study(the_plan: Plan) -> Any:
    """The problem's study in its storage (created, or resumed); a storage that is no study is refused."""
    try:
        return create_study(the_plan.problem, open_storage(the_plan.storage), the_plan.sampler_seed)
    except Exception as error:  # noqa: BLE001 - not a database, not a journal: Optuna and SQLAlchemy raise many kinds
        raise InputError.single(
            the_plan.storage or "--storage",
            0,
            0,
            f"--storage: cannot open it as an Optuna study: {type(error).__name__}: "
            f"{str(error).splitlines()[0] if str(error) else ''}",
        ) from None


def make_backend(args: argparse.Namespace, the_plan: Plan) -> Backend:
    """The sweep's backends: Dask, local processes (at most one per run of a trial), or with
    ``--workers 1`` (or a single run per trial) this process (no worker to start)."""
    if args.dask is not None:
        return DaskBackend(args.dask, the_plan.workers)
    runs = len(the_plan.problem.scenarios) * len(the_plan.problem.seeds)
    workers = max(1, min(the_plan.workers or default_workers(), runs))
    return InProcessBackend() if workers == 1 else LocalBackend(workers)


def optimise(args: argparse.Namespace, the_plan: Plan, study: Any, backend: Backend) -> None:
    """Run ``--trials`` trials, a line per trial on stderr."""

    def on_trial(number: int, evaluation: Evaluation) -> None:
        if args.quiet:
            return
        verdict = (
            f"lap ratio {evaluation.lap_ratio:.4f}"
            if evaluation.feasible
            else f"infeasible: {evaluation.runs - evaluation.passed} of {evaluation.runs} runs failed "
            f"({', '.join(evaluation.causes) or 'no lap'}), pruned"
        )
        print(f"trial {number}: {evaluation.passed}/{evaluation.runs} passed, {verdict}", file=sys.stderr)

    study.optimize(make_objective(the_plan.problem, backend, on_trial), n_trials=the_plan.trials, catch=())


def report(args: argparse.Namespace, the_plan: Plan, study: Any) -> list[Any]:
    """Print the best trials as a table (and how many were infeasible); returns them, best first."""
    import optuna
    from rich.console import Console
    from rich.table import Table

    best = best_trials(study, SHOWN_TRIALS)
    states = [t.state for t in finished_trials(study)]
    pruned = states.count(optuna.trial.TrialState.PRUNED)
    table = Table(title=f"best trials of {len(states)} ({pruned} infeasible: a run failed, pruned)")
    table.add_column("rank", justify="right")
    table.add_column("trial", justify="right")
    for param in the_plan.problem.params:
        table.add_column(param.name, justify="right")
    table.add_column("lap ratio", justify="right")
    table.add_column("median lap (s)", justify="right")
    table.add_column("runs passed", justify="right")
    for rank, trial in enumerate(best, start=1):
        values = trial.user_attrs.get("values", {})
        laps = trial.user_attrs.get("median_laps", {})
        shown_laps = ", ".join("-" if v is None else f"{v:.2f}" for v in laps.values())
        table.add_row(
            str(rank),
            str(trial.number),
            *[values.get(p.name, "?") for p in the_plan.problem.params],
            f"{trial.value:.4f}",
            shown_laps,
            f"{trial.user_attrs.get('passed')}/{trial.user_attrs.get('runs')}",
        )
    console = Console(highlight=False, width=None if sys.stdout.isatty() else REPORT_WIDTH)
    console.print(table)
    return best


def tune(args: argparse.Namespace) -> int:
    """Handle ``bt-linebot tune``; returns the exit status."""
    the_plan = plan(args)
    study = open_study(the_plan)
    if finished_trials(study):
        note(
            args,
            f"resuming study {study.study_name} in {args.storage}: {len(finished_trials(study))} trials "
            "already run",
        )
    backend = make_backend(args, the_plan)
    try:
        optimise(args, the_plan, study, backend)
    finally:
        backend.close()
    best = report(args, the_plan, study)
    if not best:
        print("no trial passed every run: nothing written (widen the ranges or add trials)", file=sys.stderr)
        return 1
    write_bytes(the_plan.output, tuned_text(the_plan.raw, best[0].user_attrs["values"]))
    note(args, f"wrote {the_plan.output} (trial {best[0].number}, lap ratio {best[0].value:.4f})")
    return 0
