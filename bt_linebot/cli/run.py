"""``bt-linebot run SCENARIO [--tree FILE] [--seed N] [--json FILE|-] [--junit FILE] [--quiet]
[--plot FILE] [--gif FILE [--gif-width PX]] [--snapshots DIR [--snapshots-max N]] [--html FILE]``.

Runs one challenge headless and prints the referee's verdict: a table with one row per criterion
(expected, actual, PASS/FAIL) and a line of metrics (``--quiet``: the one-line verdict only). ``--json``
writes the report of SPEC section 2
(``-`` for stdout, in which case the table goes to stderr), ``--junit`` a JUnit XML file with one
test case per criterion. Exit status: 0 passed, 1 failed, 2 invalid input.

The handler is a short pipeline of small functions (check outputs, load the world, pick the tree and
agent, run, report) so that options can be added at the step they belong to. The steps about the
option values live in :mod:`bt_linebot.cli.run_options`, those about what the run writes besides
its verdict (output targets, recorders, pictures) in :mod:`bt_linebot.cli.run_outputs`; both are
importable from here too.
"""

from __future__ import annotations

import argparse
import io
import sys
import time
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import TYPE_CHECKING, Any

from bt_linebot.agent.protocol import Agent
from bt_linebot.api import DEFAULT_TREE  # the seed agent's tree: no --tree, no agent.tree
from bt_linebot.cli.agent_options import (
    add_btlog_option,
    add_nodes_option,
    attach_btlog,
    node_registry,
    write_btlog,
)
from bt_linebot.cli.run_options import parse_gif_width, parse_seed, seed_limit
from bt_linebot.cli.run_outputs import (
    attach_replay,
    attach_snapshots,
    check_outputs,
    check_picture_outputs,
    check_snapshot_dir,
    draw_pictures,
    guard_outputs,
    make_snapshot_dir,
    note,
)
from bt_linebot.report import junit_xml, metrics_line, report_json, verdict_line, verdict_table
from bt_linebot.errors import Diagnostic, InputError
from bt_linebot.render.output import write_text
from bt_linebot.runner import RunResult, run_episode
from bt_linebot.scenario import World, load_world

__all__ = [
    # the pipeline
    "DEFAULT_TREE",
    "PROGRESS_AFTER",
    "REPORT_WIDTH",
    "execute",
    "make_agent",
    "progress_reporter",
    "register",
    "report",
    "resolve_tree",
    "run",
    "warn",
    "warn_tree",
    # its steps in run_options and run_outputs, re-exported
    "attach_replay",
    "attach_snapshots",
    "check_outputs",
    "check_picture_outputs",
    "check_snapshot_dir",
    "draw_pictures",
    "guard_outputs",
    "make_snapshot_dir",
    "note",
    "parse_gif_width",
    "parse_seed",
    "seed_limit",
]

if TYPE_CHECKING:
    from bt_linebot.agent.node_registry import NodeRegistry

REPORT_WIDTH = 120
"""Most columns the verdict table takes when the output is not a terminal (lines are not padded to it)."""

PROGRESS_AFTER = 2.0
"""Wall seconds a run must take before the progress bar appears."""


def register(subparsers: Any) -> None:
    """Add the ``run`` subcommand."""
    parser: argparse.ArgumentParser = subparsers.add_parser(
        "run",
        help="run one challenge headless and print the referee's verdict",
        description="Run a challenge in the headless simulator with a behaviour-tree agent and judge it. "
        "Exit status: 0 passed, 1 failed, 2 invalid input.",
    )
    parser.add_argument("scenario", metavar="SCENARIO", help="challenge YAML file")
    parser.add_argument(
        "--tree",
        metavar="FILE",
        default=None,
        help="behaviour-tree XML (default: the scenario's agent.tree, else trees/seed_agent.xml)",
    )
    parser.add_argument(
        "--seed", metavar="N", default=None, help="random seed (default: the scenario's seed)"
    )
    parser.add_argument(
        "--json", metavar="FILE|-", default=None, help="write the JSON report here (- for stdout)"
    )
    parser.add_argument("--junit", metavar="FILE", default=None, help="write a JUnit XML report here")
    parser.add_argument(
        "--quiet",
        action="store_true",
        help="print only the one-line verdict: no table, no progress bar, no notes on stderr",
    )
    add_nodes_option(parser)
    add_btlog_option(parser)
    pictures = parser.add_argument_group("pictures (drawn after the run from its trace)")
    pictures.add_argument(
        "--plot",
        metavar="FILE",
        default=None,
        help="the track with the robot's path coloured by behaviour (.png, .svg or .pdf)",
    )
    pictures.add_argument(
        "--gif",
        metavar="FILE",
        default=None,
        help="an animation of the run (.gif; .mp4 when ffmpeg is installed)",
    )
    pictures.add_argument(
        "--gif-width",
        metavar="PX",
        default=None,
        help="width of the animation in pixels (default 800; 200-4000)",
    )
    pictures.add_argument(
        "--snapshots",
        metavar="DIR",
        default=None,
        help="the tree's state each time the active branch changes: NNNN.txt, NNNN.svg, NNNN.png, index",
    )
    pictures.add_argument(
        "--snapshots-max",
        metavar="N",
        type=int,
        default=200,
        help="keep at most N snapshots (default 200); later changes are counted, not kept",
    )
    pictures.add_argument(
        "--html",
        metavar="FILE",
        default=None,
        help="a self-contained HTML replay: track, robot and tree on one timeline (.html)",
    )
    parser.set_defaults(handler=run)


# ---------------------------------------------------------------------- the steps


def resolve_tree(cli_tree: str | None, world: World) -> Path:
    """The tree to run: ``--tree``, else the scenario's ``agent.tree``, else the seed agent's."""
    if cli_tree is not None:
        from bt_linebot.agent.tree_loader import NO_SUCH_FILE, check_tree_file
        from bt_linebot.errors import TreeError

        try:
            check_tree_file(cli_tree)  # the loader's own messages: a directory, a device, a NUL byte, ...
        except TreeError as error:
            problem = error.diagnostics[0]
            reason = "file not found" if problem.message == NO_SUCH_FILE else problem.message
            raise InputError.single(problem.file, problem.line, problem.column, f"--tree: {reason}") from None
        return Path(cli_tree)
    if world.tree is not None:
        return Path(world.tree)
    if not DEFAULT_TREE.is_file():
        raise InputError.single(str(DEFAULT_TREE), 0, 0, "default tree not found; give --tree FILE")
    return DEFAULT_TREE


def make_agent(world: World, tree_path: Path, registry: NodeRegistry | None = None) -> Agent:
    """The agent that drives the run: the behaviour tree in ``tree_path``.

    What the challenge publishes — its goal (laps before turning around, laps before stopping) and
    where the robot is placed relative to the start line — is passed to the tree's main ports, as
    the paper's programmer knew it; nothing else about the world is. A tree receives only the inputs
    its main tree declares. An invalid tree raises a located ``TreeError``.
    """
    from bt_linebot.agent.bt_agent import BehaviourTreeAgent, challenge_inputs
    from bt_linebot.agent.tree_file import TreeFile

    if registry is None:
        from bt_linebot.agent.node_registry import load_registry

        registry = load_registry()  # the built-in nodes and those of installed packages (entry points)
    tree = TreeFile.read(tree_path, registry)
    inputs = {k: v for k, v in challenge_inputs(world).items() if k in tree.ports}
    return BehaviourTreeAgent(tree, inputs)


def progress_reporter(quiet: bool) -> tuple[Callable[[float, float], None] | None, Callable[[], None]]:
    """A progress callback that shows a transient bar on stderr once a run has taken 2 s of wall time.

    Returns:
        The callback (None when quiet or stderr is not a terminal) and a function that removes the bar.
    """
    if quiet or not sys.stderr.isatty():
        return None, lambda: None
    from rich.console import Console
    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

    started = time.perf_counter()
    state: dict[str, Any] = {}

    def update(sim_time: float, time_limit: float) -> None:
        if "bar" not in state:
            if time.perf_counter() - started < PROGRESS_AFTER:
                return
            bar = Progress(
                TextColumn("sim {task.completed:.0f} / {task.total:.0f} s"),
                BarColumn(),
                TimeElapsedColumn(),
                console=Console(stderr=True),
                transient=True,
            )
            bar.start()
            state["bar"] = bar
            state["task"] = bar.add_task("run", total=time_limit)
        state["bar"].update(state["task"], completed=sim_time)

    def close() -> None:
        if "bar" in state:
            state["bar"].stop()

    return update, close


def execute(world: World, agent: Agent, seed: int | None, quiet: bool) -> tuple[RunResult, float]:
    """Run the episode (with a progress bar when it is slow); returns the result and wall seconds."""
    progress, close = progress_reporter(quiet)
    started = time.perf_counter()
    try:
        result = run_episode(world, agent, seed, progress=progress)
    finally:
        close()
    return result, time.perf_counter() - started


def report(result: RunResult, args: argparse.Namespace, outputs: dict[str, Path | None], wall: float) -> None:
    """Print the verdict table and metrics; write the JSON and JUnit reports."""
    from rich.console import Console

    to_stdout_json = args.json == "-"
    stream = sys.stderr if to_stdout_json else sys.stdout
    if args.quiet:
        print(verdict_line(result), file=stream)
    elif stream.isatty():
        console = Console(file=stream, highlight=False)
        console.print(verdict_table(result))
        console.print(metrics_line(result, wall))
    else:
        # A log file or CI page: room for the expected/actual texts, but no padding to that width and
        # the metrics on one line (rich pads and wraps to the console's width).
        console = Console(file=io.StringIO(), highlight=False, width=REPORT_WIDTH, color_system=None)
        with console.capture() as captured:
            console.print(verdict_table(result))
        lines = [line.rstrip() for line in captured.get().splitlines()]
        stream.write("\n".join([*lines, str(metrics_line(result, wall))]) + "\n")
    if to_stdout_json:
        sys.stdout.write(report_json(result))
        sys.stdout.flush()
    json_path = outputs["json"]
    if json_path is not None:
        write_text(json_path, report_json(result))
        note(args, f"wrote {json_path}")
    junit_path = outputs["junit"]
    if junit_path is not None:
        write_text(junit_path, junit_xml(result))
        note(args, f"wrote {junit_path}")


def warn(warnings: Iterable[Diagnostic]) -> None:
    """Print located warnings on stderr (also with ``--quiet``: they are about the input, like errors)."""
    for caution in warnings:
        print(caution.format(), file=sys.stderr)


def warn_tree(tree_path: Path, agent: Agent) -> None:
    """Print the tree's warnings (motor commands written as fractions, fallback children shadowed)."""
    tree = getattr(agent, "tree", None)
    if tree is not None:
        from bt_linebot.agent.tree_warnings import tree_warnings

        warn(tree_warnings(tree_path, tree.root))


def run(args: argparse.Namespace) -> int:
    """Handle ``bt-linebot run``; returns the exit status."""
    seed = parse_seed(args.seed)
    outputs = check_outputs(args)
    world = load_world(args.scenario)
    warn(world.warnings)
    tree_path = resolve_tree(args.tree, world)
    guard_outputs(args, world, tree_path)
    # Called with two arguments unless --nodes is given: callers and tests replace make_agent(world, tree).
    agent = make_agent(world, tree_path, node_registry(args)) if args.nodes else make_agent(world, tree_path)
    warn_tree(tree_path, agent)
    btlog = attach_btlog(agent, outputs.get("btlog"))
    recorder = attach_snapshots(agent, outputs.get("snapshots"), getattr(args, "snapshots_max", 200))
    make_snapshot_dir(outputs.get("snapshots"))  # every input is valid: only now is anything created
    replay = attach_replay(agent, outputs.get("html"))
    result, wall = execute(world, agent, seed, args.quiet)
    report(result, args, outputs, wall)
    written = write_btlog(btlog, outputs.get("btlog"))
    if written:
        note(args, written)
    draw_pictures(world, result, args, outputs, recorder)
    if replay is not None:
        note(args, replay.write(world, result))
    return 0 if result.passed else 1
