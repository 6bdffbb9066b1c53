"""``bt-linebot check SCENARIO... [--json] [--tree TREE]... [--nodes F]...``: validate without running.

Each file is read, validated and compiled exactly as ``bt-linebot run`` would. Problems are printed
as ``FILE:LINE:COL: error: MESSAGE`` on stderr, and values that are valid but probably not meant
(see :mod:`bt_linebot.scenario.plausibility`) as ``FILE:LINE:COL: warning: MESSAGE``, which do not
change the exit status; a summary of every file goes to stdout, as a table or,
with ``--json``, as a JSON list. The exit status is 0 when every file is valid and 2 otherwise.
``--tree`` checks behaviour-tree files too (against the built-in nodes and those ``--nodes`` loads;
a node file that breaks the rules is reported in that file).
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

from rich.console import Console, JustifyMethod
from rich.table import Table
from rich.text import Text

from bt_linebot.cli import EXIT_INVALID_INPUT
from bt_linebot.cli.agent_options import add_nodes_option, node_registry
from bt_linebot.errors import InputError
from bt_linebot.scenario import load_world
from bt_linebot.scenario.world import World


def register(subparsers: Any) -> None:
    """Add the ``check`` subcommand."""
    parser: argparse.ArgumentParser = subparsers.add_parser(
        "check",
        help="validate and compile challenge files without running them",
        description="Validate and compile scenario files; print a summary of each (track length, crosses, "
        "gaps, marks, obstacles, bounds). Exit 0 if all are valid, 2 if any is not.",
    )
    parser.add_argument("scenarios", metavar="SCENARIO", nargs="+", help="scenario YAML file(s)")
    parser.add_argument("--json", action="store_true", help="print the summaries as a JSON list on stdout")
    parser.add_argument(
        "--tree",
        dest="trees",
        metavar="TREE",
        action="append",
        default=[],
        help="also check this behaviour-tree file (repeatable)",
    )
    add_nodes_option(parser)
    parser.set_defaults(handler=run)


def summary(file: str, world: World | None, error: InputError | None) -> dict[str, Any]:
    """The ``--json`` record of one file."""
    record: dict[str, Any] = {
        "file": file,
        "name": world.name if world is not None else None,
        "valid": world is not None,
        "track_length": None,
        "closed": None,
        "crosses": None,
        "gaps": None,
        "marks": None,
        "obstacles": None,
        "bounds": None,
        "goal": None,
        "time_limit": None,
        "errors": [],
        "warnings": [d.to_dict() for d in world.warnings] if world is not None else [],
    }
    if world is not None:
        record.update(
            track_length=round(world.length, 6),
            closed=world.closed,
            crosses=len(world.crosses),
            gaps=len(world.gaps),
            marks=len(world.marks),
            obstacles=len(world.obstacles),
            bounds=[round(v, 6) for v in world.bounds],
            goal=[f"laps: {g.count}" if g.kind == "laps" else g.kind for g in world.challenge.goal],
            time_limit=world.challenge.time_limit,
        )
    if error is not None:
        record["errors"] = [d.to_dict() for d in error.diagnostics]
    return record


def check_trees(args: argparse.Namespace) -> bool:
    """Check the ``--tree`` (and ``--nodes``) files; print their problems; True when all are valid."""
    registry = node_registry(args) if args.nodes or args.trees else None
    valid = True
    for path in args.trees:
        from bt_linebot.agent.tree_file import TreeFile

        try:
            TreeFile.read(path, registry)
        except InputError as problem:
            valid = False
            for diagnostic in problem.diagnostics:
                print(diagnostic.format(), file=sys.stderr)
    return valid


def run(args: argparse.Namespace) -> int:
    """Handle ``bt-linebot check``; returns the exit status."""
    trees_valid = check_trees(args)
    records: list[dict[str, Any]] = []
    for file in args.scenarios:
        try:
            world: World | None = load_world(file)
            error: InputError | None = None
            for caution in world.warnings if world is not None else ():
                print(caution.format(), file=sys.stderr)
        except InputError as problem:
            world, error = None, problem
            for diagnostic in problem.diagnostics:
                print(diagnostic.format(), file=sys.stderr)
        records.append(summary(file, world, error))
    if args.json:
        print(json.dumps(records, indent=2))
    else:
        _table(records)
    return 0 if trees_valid and all(r["valid"] for r in records) else EXIT_INVALID_INPUT


def _bounds(bounds: list[float]) -> str:
    x0, y0, x1, y1 = bounds
    return f"x {x0:.2f}..{x1:.2f}, y {y0:.2f}..{y1:.2f}"


def _plain(text: str) -> Text:
    """User text for a table cell: never read as rich markup (``name: "[/b]"`` raised MarkupError), and
    control characters shown escaped rather than sent to the terminal."""
    return Text("".join(c if c.isprintable() else f"\\x{ord(c):02x}" for c in text))


def _table(records: list[dict[str, Any]]) -> None:
    console = Console()
    piped = not console.is_terminal
    if piped:
        # Piped or captured: no terminal width to fit, so do not squeeze the table into 80 columns
        # (and, below, do not pad its lines to that width).
        console = Console(width=200, color_system=None)
    table = Table(title="bt-linebot check", title_justify="left")
    columns: tuple[tuple[str, JustifyMethod], ...] = (
        ("file", "left"),
        ("name", "left"),
        ("valid", "center"),
        ("length (m)", "right"),
        ("crosses", "right"),
        ("gaps", "right"),
        ("marks", "right"),
        ("obstacles", "right"),
        ("bounds (m)", "left"),
    )
    for column, justify in columns:
        table.add_column(column, justify=justify)
    for r in records:
        if r["valid"]:
            table.add_row(
                _plain(r["file"]),
                _plain(r["name"]),
                "[green]yes[/green]",
                f"{r['track_length']:.3f}",
                str(r["crosses"]),
                str(r["gaps"]),
                str(r["marks"]),
                str(r["obstacles"]),
                _bounds(r["bounds"]),
            )
        else:
            count = len(r["errors"])
            table.add_row(
                _plain(r["file"]),
                "",
                "[red]no[/red]",
                "",
                "",
                "",
                "",
                "",
                f"{count} error{'s' * (count != 1)}",
            )
    if not piped:
        console.print(table)
        return
    with console.capture() as captured:
        console.print(table)
    sys.stdout.write("".join(line.rstrip() + "\n" for line in captured.get().splitlines()))
