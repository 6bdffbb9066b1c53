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
        "-o", "--output", dest="output", required=True, metavar="FILE", help="image to write (.png, .svg or .pdf)"
    )
    parser.add_argument(
        "--tick-every", dest="tick_every", type=float, default=0.5, metavar="M",
        help="arc-length tick spacing along the path in metres (default 0.5)",
    )
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Handle ``bt-linebot plot``; returns the exit status."""
    # Imported here: matplotlib takes a moment to load, and other subcommands do not need it.
    from bt_linebot.render.track import plot_world
    from bt_linebot.scenario import load_world

    target = check_output_file(args.output, PLOT_SUFFIXES)
    if not (args.tick_every > 0 and math.isfinite(args.tick_every)):
        raise InputError.single("--tick-every", 0, 0, f"must be a positive length in metres, not {args.tick_every}")
    world = load_world(args.scenario)
    ticks = world.length / args.tick_every
    if ticks > MAX_TICKS:
        raise InputError.single(
            "--tick-every", 0, 0,
            f"{args.tick_every:g} m would draw {ticks:.0f} ticks along the {world.length:.2f} m path "
            f"(at most {MAX_TICKS}); give a larger spacing",
        )
    plot_world(world, target, tick_every=args.tick_every)
    print(f"wrote {target}", file=sys.stderr)
    return 0
