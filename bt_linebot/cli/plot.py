"""``bt-linebot plot SCENARIO -o track.png``: draw a compiled challenge, to scale.

The first thing to run on a new scenario file: it shows what the compiler made of it (paint, gaps,
crosses, marks, start line, obstacles, the robot's start pose) with arc-length ticks along the path.
"""

from __future__ import annotations

import argparse
import math
import sys
from typing import Any

from bt_linebot.errors import InputError
from bt_linebot.render.output import check_output_file

# Matplotlib picks the writer from the file's ending.
PLOT_SUFFIXES: tuple[str, ...] = (".png", ".svg", ".pdf")
#: Most arc-length ticks drawn along the path (each gets a label: more is unreadable, and slow).
MAX_TICKS = 1000
#: Tick spacing when ``--tick-every`` is not given (metres) ...
DEFAULT_TICK_EVERY = 0.5
#: ... the most ticks the default aims for (beyond it labels overlap), ...
_DEFAULT_MAX_TICKS = 100
#: ... and the round spacings tried in turn when the path is too long for the default.
_COARSER = (1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 5000.0, 10000.0, 100000.0)


def register(subparsers: Any) -> None:
    """Add the ``plot`` subcommand."""
    parser: argparse.ArgumentParser = subparsers.add_parser(
        "plot",
        help="draw a scenario's compiled track, obstacles and start pose, to scale",
        description="Draw a scenario as the simulator will see it: paint, gaps, crosses, marks, start line, "
        "obstacles, the robot's start pose, and arc-length ticks along the path.",
    )
    parser.add_argument("scenario", metavar="SCENARIO", help="scenario YAML file")
    parser.add_argument(
        "-o",
        "--output",
        dest="output",
        required=True,
        metavar="FILE",
        help="image to write (.png, .svg or .pdf)",
    )
    parser.add_argument(
        "--tick-every",
        dest="tick_every",
        type=float,
        default=None,
        metavar="M",
        help=f"arc-length tick spacing along the path in metres (default {DEFAULT_TICK_EVERY:g}, coarser "
        f"on a path longer than {DEFAULT_TICK_EVERY * _DEFAULT_MAX_TICKS:g} m; at most {MAX_TICKS} "
        "ticks)",
    )
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Handle ``bt-linebot plot``; returns the exit status."""
    # Imported here: matplotlib takes a moment to load, and other subcommands do not need it.
    from bt_linebot.cli.outputs import OutputPlan, atomic_output
    from bt_linebot.render.track import plot_world
    from bt_linebot.scenario import load_world

    target = check_output_file(args.output, PLOT_SUFFIXES)
    every = args.tick_every
    if every is not None and not (every > 0 and math.isfinite(every)):
        raise InputError.single("--tick-every", 0, 0, f"must be a positive length in metres, not {every}")
    world = load_world(args.scenario)
    plan = OutputPlan()
    plan.output("-o", args.output)
    plan.scenario_inputs(world)
    plan.check()
    if every is None:
        every = next(e for e in (DEFAULT_TICK_EVERY, *_COARSER) if world.length / e <= _DEFAULT_MAX_TICKS)
    elif world.length / every > MAX_TICKS:
        raise InputError.single(
            "--tick-every",
            0,
            0,
            f"{every:g} m would draw {world.length / every:.0f} ticks along the {world.length:.2f} m path "
            f"(at most {MAX_TICKS}); give a larger spacing",
        )
    with atomic_output(target) as temporary:
        plot_world(world, temporary, tick_every=every)
    print(f"wrote {target}", file=sys.stderr)
    return 0
