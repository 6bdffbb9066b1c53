"""``bt-linebot shrink SCENARIO --seed N [--tree FILE] -o SMALL.yaml [--force]``.

Runs the scenario with the tree and seed; if it fails, searches greedily for a smaller challenge that
still fails with the same run-ending criterion (see :mod:`bt_linebot.shrink.shrinker`) and writes it,
with a header saying what was removed. Exit 0 written, 1 the scenario does not fail (nothing is
written), 2 invalid input.
"""

from __future__ import annotations

import argparse
import contextlib
import re
import sys
import tempfile
from pathlib import Path
from typing import Any

from bt_linebot.errors import InputError


def register(subparsers: Any) -> None:
    """Add the ``shrink`` subcommand."""
    parser: argparse.ArgumentParser = subparsers.add_parser(
        "shrink",
        help="shrink a failing challenge to a smaller one that fails the same way",
        description="Search for a smaller challenge that still fails with the same run-ending criterion: "
        "a simpler goal, a short open track round the failing spot, fewer obstacles, gaps and "
        "marks, the shortest time limit. Exit 0 written, 1 the scenario does not fail "
        "(nothing written), 2 invalid input.",
    )
    parser.add_argument("scenario", metavar="SCENARIO", help="the failing challenge (YAML)")
    parser.add_argument("--seed", metavar="N", required=True, help="the seed it fails with")
    parser.add_argument(
        "--tree",
        metavar="FILE",
        default=None,
        help="behaviour-tree XML (default: the scenario's agent.tree, else trees/seed_agent.xml)",
    )
    parser.add_argument(
        "-o", "--output", metavar="FILE", required=True, help="the smaller scenario to write (.yaml)"
    )
    parser.add_argument("--force", action="store_true", help="replace the output file if it exists")
    parser.add_argument(
        "--workers",
        metavar="N",
        default="2",
        help="sweep worker processes for the candidates (default 2; 1 runs them in this process)",
    )
    parser.add_argument("--quiet", action="store_true", help="no progress notes on stderr")
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Handle ``bt-linebot shrink``; returns the exit status."""
    from bt_linebot.cli.outputs import OutputPlan
    from bt_linebot.cli.run import parse_seed, resolve_tree
    from bt_linebot.render.output import check_output_file, output_error, write_text
    from bt_linebot.scenario import load_world
    from bt_linebot.shrink import Judge, Shrinker, scenario_data, shrunk_text

    seed = parse_seed(args.seed)
    assert seed is not None
    _workers(args.workers)
    out = check_output_file(args.output, (".yaml", ".yml"), option="-o")
    world = load_world(args.scenario)
    tree = resolve_tree(args.tree, world)
    plan = OutputPlan()  # even with --force, -o never replaces the scenario, a file it extends or the tree
    plan.output("-o", out)
    plan.scenario_inputs(world)
    plan.input(tree, "the behaviour tree")
    plan.check()
    if out.exists() and not args.force:
        raise output_error(out, "-o: the file exists; give --force to replace it")
    from bt_linebot.cli.run import make_agent

    make_agent(world, tree)  # a bad tree is a located error before any run
    data = scenario_data(args.scenario, tree)

    def note(message: str) -> None:
        if not args.quiet:
            print(f"shrink: {message}", file=sys.stderr)

    workers = _workers(args.workers)
    with contextlib.ExitStack() as stack:
        backend = workdir = None
        if workers > 1:
            from bt_linebot import sweep

            backend = stack.enter_context(sweep.LocalBackend(workers=workers))
            workdir = Path(stack.enter_context(tempfile.TemporaryDirectory(prefix="bt-linebot-shrink-")))
        judge = Judge(tree, seed, Path(args.scenario).resolve().parent, backend=backend, workdir=workdir)
        shrinker = Shrinker(data, judge, note)
        if shrinker.cause is None:
            print(
                f"{args.scenario}: passes with seed {seed} and tree {tree}: there is no failure to shrink; "
                "nothing written",
                file=sys.stderr,
            )
            return 1
        note(
            f"{args.scenario} fails `{shrinker.cause}` ({shrinker.original.end_reason} at "
            f"{shrinker.original.end_time:.2f} s) with seed {seed}; shrinking"
        )
        shrunk = shrinker.run()
    shrunk.runs = judge.runs
    write_text(out, shrunk_text(shrunk, source=args.scenario, seed=seed, tree=tree, out=out))
    note(
        f"wrote {out}: {len(shrunk.removed)} simplification(s), still fails `{shrunk.cause}` "
        f"({judge.runs} runs)"
    )
    return 0


def _workers(text: str) -> int:
    if not re.fullmatch(r"[0-9]+", text.strip()) or not 1 <= int(text) <= 64:
        raise InputError.single(
            "--workers", 0, 0, f"expected a number of worker processes 1-64, got {text!r}"
        )
    return int(text)
