"""Draw a contact sheet of generated tracks, each drawn like ``bt-linebot plot`` draws a scenario.

    python docs/scripts/contact_sheet.py --seed 1 --count 12 -o docs/img/generated_tracks.png

Uses the generator's Python API and :mod:`bt_linebot.render.track`: the same paint, start line, gaps,
marks, crosses, obstacles and robot start as the single-track plot, twelve to a sheet.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from bt_linebot.generate import generate_track, parse_features
from bt_linebot.render.figure import new_figure, save_figure
from bt_linebot.render.track import draw_track, setup_axes
from bt_linebot.scenario import load_world_from_string


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--count", type=int, default=12)
    parser.add_argument("--features", default=None)
    parser.add_argument("--columns", type=int, default=4)
    parser.add_argument("-o", "--output", type=Path, default=Path("docs/img/generated_tracks.png"))
    args = parser.parse_args()
    chances = parse_features(args.features)
    rows = math.ceil(args.count / args.columns)
    figure = new_figure(4.0 * args.columns, 3.6 * rows, dpi=90)
    axes = figure.subplots(rows, args.columns, squeeze=False)
    for i in range(rows * args.columns):
        ax = axes[i // args.columns][i % args.columns]
        if i >= args.count:
            ax.set_axis_off()
            continue
        track = generate_track(args.seed, i, chances)
        world = load_world_from_string(track.text, source=f"{track.name}.yaml")
        setup_axes(ax, world)
        draw_track(ax, world, tick_every=None)
        ax.set_xlabel("")
        ax.set_ylabel("")
        ax.tick_params(labelsize=6)
        has = [name for name, yes in track.features.items() if yes and name not in ("laps", "stop")]
        ax.set_title(f"{track.name}: {world.length:.1f} m\n{', '.join(has) or 'plain'}", fontsize=8)
    save_figure(figure, args.output)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
