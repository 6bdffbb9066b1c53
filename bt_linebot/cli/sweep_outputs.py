"""The outputs of ``bt-linebot sweep``, checked before the first run: no input is ever overwritten."""

from __future__ import annotations

import argparse
from pathlib import Path

from bt_linebot.errors import InputError
from bt_linebot.render.output import check_output_file
from bt_linebot.sweep import Prepared
from bt_linebot.sweep.results import check_results_file


def check_outputs(args: argparse.Namespace, prepared: Prepared) -> dict[str, Path | None]:
    """Check every output path before the first run (no input is ever overwritten)."""
    if args.junit == "-":
        raise InputError.single("--junit", 0, 0, "give a file name (only --json may write to stdout)")
    if args.html_all and args.html is None:
        raise InputError.single("--html-all", 0, 0, "needs --html DIR (where the replays go)")
    guard_outputs(args, prepared)
    outputs: dict[str, Path | None] = {
        "results": check_results_file(args.results),
        "json": None,
        "junit": None,
    }
    for name in ("json", "junit"):
        value = getattr(args, name)
        if value is not None and value != "-":
            outputs[name] = check_output_file(value, option=f"--{name}")
    if args.html is not None:
        from bt_linebot.cli.run import check_snapshot_dir

        outputs["html"] = check_snapshot_dir(args.html, option="--html")
    return outputs


def guard_outputs(args: argparse.Namespace, prepared: Prepared) -> None:
    """Refuse an output naming an input of the sweep or another output (:mod:`bt_linebot.cli.outputs`)."""
    from bt_linebot.cli.outputs import OutputPlan

    plan = OutputPlan()
    for option in ("results", "json", "junit"):
        plan.output(f"--{option}", getattr(args, option))
    if args.html is not None:
        from bt_linebot.render.replay.sweep_pages import INDEX, RUNS

        plan.output_dir("--html", args.html, owns=lambda name: name in (INDEX, RUNS))
        plan.output_dir("--html", Path(args.html) / RUNS, owns=lambda name: name.lower().endswith(".html"))
    plan.prepared_inputs(prepared)
    plan.check()
