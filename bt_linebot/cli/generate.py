"""``bt-linebot generate --seed N --count K --out DIR [--features SPEC] [--length A-B] [--force]``.

Writes K competition-style challenges, ``DIR/gen-sN-0000.yaml`` ... Track i of seed N is the same
file whatever K is (each track has its own generator, seeded from ``(N, i)``), so ``--count 50``
extends ``--count 10`` without changing its first ten files. Every option is checked, and every track
generated, before anything is written; existing track files are only replaced with ``--force``.
"""

from __future__ import annotations

import argparse
import math
import re
import sys
from pathlib import Path
from typing import Any

from bt_linebot.errors import InputError

#: Most tracks one command writes.
MAX_COUNT = 10_000
_NUMBER = r"[0-9]+(?:\.[0-9]*)?|\.[0-9]+"
_RANGE = re.compile(rf"(?P<lo>{_NUMBER})-(?P<hi>{_NUMBER})")


def register(subparsers: Any) -> None:
    """Add the ``generate`` subcommand."""
    from bt_linebot.generate.features import FEATURES
    from bt_linebot.generate.generator import DEFAULT_LENGTH

    features = "; ".join(f"{f.name} ({f.probability:g}): {f.meaning}" for f in FEATURES)
    parser: argparse.ArgumentParser = subparsers.add_parser(
        "generate",
        help="write K valid competition-style challenges drawn from a seed",
        description="Generate closed competition-style challenges (rounded rectangles, L-shapes, "
        "polygons, ovals, figure-eights; tight curves, sharp 90-degree corners, S-bends, "
        "gaps, marks, obstacles; goals with laps, turn-around and stop) as readable scenario "
        "files. Track i of seed N is the same whatever --count is.",
    )
    parser.add_argument("--seed", metavar="N", required=True, help="the seed the tracks are drawn from")
    parser.add_argument("--count", metavar="K", required=True, help="how many tracks to write (1 or more)")
    parser.add_argument(
        "--out", metavar="DIR", required=True, help="directory to write them to (created if needed)"
    )
    parser.add_argument(
        "--features",
        metavar="SPEC",
        default=None,
        help="comma-separated NAME, NAME=on, NAME=off or NAME=P (probability 0..1) with the defaults: "
        + features,
    )
    parser.add_argument(
        "--length",
        metavar="A-B",
        default=None,
        help=f"track length range in metres (default {DEFAULT_LENGTH[0]:g}-{DEFAULT_LENGTH[1]:g})",
    )
    parser.add_argument("--force", action="store_true", help="replace track files that already exist")
    parser.set_defaults(handler=run)


def parse_count(text: str) -> int:
    """``--count K`` as an int in 1..MAX_COUNT."""
    if not re.fullmatch(r"[0-9]+", text.strip()):
        raise InputError.single("--count", 0, 0, f"expected a whole number of tracks, got {text!r}")
    count = int(text.strip())
    if not 1 <= count <= MAX_COUNT:
        raise InputError.single("--count", 0, 0, f"must be 1 to {MAX_COUNT}, got {count}")
    return count


def parse_length(text: str | None) -> tuple[float, float]:
    """``--length A-B`` (metres) as ``(A, B)``, within the generator's bounds."""
    from bt_linebot.generate.generator import (
        DEFAULT_LENGTH,
        LENGTH_BOUNDS,
        SHORTEST_LOOP,
    )

    if text is None:
        return DEFAULT_LENGTH
    spec = text.strip()
    lo_bound, hi_bound = LENGTH_BOUNDS
    if spec.startswith("-"):
        raise InputError.single("--length", 0, 0, f"lengths must be positive, got {text!r}")
    match = _RANGE.fullmatch(spec)
    if match is None:
        raise InputError.single("--length", 0, 0, f"expected A-B in metres (e.g. 4-8), got {text!r}")
    lo, hi = float(match["lo"]), float(match["hi"])
    if not (math.isfinite(lo) and math.isfinite(hi)):
        raise InputError.single("--length", 0, 0, f"lengths must be finite, got {text!r}")
    if lo > hi:
        raise InputError.single(
            "--length", 0, 0, f"the range is reversed: {lo:g} > {hi:g} (write {hi:g}-{lo:g})"
        )
    if hi < SHORTEST_LOOP:
        raise InputError.single(
            "--length",
            0,
            0,
            f"{lo:g}-{hi:g} m is too short: the range must reach at least {SHORTEST_LOOP:g} m "
            "(a competition loop with room for its curves, gaps and obstacles)",
        )
    if lo < lo_bound or hi > hi_bound:
        raise InputError.single(
            "--length",
            0,
            0,
            f"must lie within {lo_bound:g}-{hi_bound:g} m (competition tracks), got {lo:g}-{hi:g}",
        )
    return lo, hi


def check_out_dir(text: str) -> Path:
    """``--out DIR``: an existing directory, or a path that can be created as one (nothing is created)."""
    from bt_linebot.render.output import output_error

    if not text.strip():
        raise output_error(repr(text), "--out: the directory name is empty")
    target = Path(text)
    ancestor = target
    while not ancestor.exists() and ancestor.parent != ancestor:
        ancestor = ancestor.parent
    if ancestor == target and not target.is_dir():
        raise output_error(target, "--out: exists and is not a directory")
    if ancestor != target and not ancestor.is_dir():
        raise output_error(target, f"--out: cannot create directory: {ancestor} is not a directory")
    return target


def run(args: argparse.Namespace) -> int:
    """Handle ``bt-linebot generate``; returns the exit status."""
    from bt_linebot.cli.run import parse_seed
    from bt_linebot.generate import generate_track, parse_features, track_name
    from bt_linebot.render.output import check_output_dir, output_error, write_text

    seed = parse_seed(args.seed)
    assert seed is not None
    count = parse_count(args.count)
    length = parse_length(args.length)
    chances = parse_features(args.features)
    out = check_out_dir(args.out)
    targets = [out / f"{track_name(seed, i)}.yaml" for i in range(count)]
    existing = [t for t in targets if t.exists()]
    if existing and not args.force:
        shown = ", ".join(t.name for t in existing[:3]) + (
            f" and {len(existing) - 3} more" if len(existing) > 3 else ""
        )
        raise output_error(
            out, f"--out: {len(existing)} track file(s) already exist ({shown}); give --force to replace them"
        )
    for target in existing:
        if target.is_dir():
            raise output_error(target, "exists and is a directory")
    tracks = [generate_track(seed, i, chances, length) for i in range(count)]
    check_output_dir(out, option="--out")
    for track, target in zip(tracks, targets, strict=True):
        write_text(target, track.text)
        has = ", ".join(name for name, yes in track.features.items() if yes) or "-"
        print(f"{target}  {track.shape:<12} {track.length:6.2f} m  {has}")
    print(f"wrote {count} track{'s' * (count != 1)} to {out}", file=sys.stderr)
    return 0
