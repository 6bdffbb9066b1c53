"""Behaviour colours are stable: a label has one colour whatever run, order or picture it is in."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

from bt_linebot.agent.tree_loader import load_tree
from bt_linebot.render.palette import KNOWN, label_colour, label_colours

ROOT = Path(__file__).resolve().parents[2]


def test_colour_depends_on_the_name_not_the_order() -> None:
    first = dict(
        zip(
            ["follow line", "approach", "corner", "my own step"],
            label_colours(["follow line", "approach", "corner", "my own step"]),
            strict=True,
        )
    )
    second = dict(
        zip(
            ["my own step", "corner", "follow line"],
            label_colours(["my own step", "corner", "follow line"]),
            strict=True,
        )
    )
    assert all(first[name] == colour for name, colour in second.items())
    assert label_colour("corner") == KNOWN["corner"] != label_colour("follow line")


def test_unknown_names_are_hashed_the_same_in_every_process() -> None:
    code = "from bt_linebot.render.palette import label_colour; print(label_colour('weave between cones'))"
    runs = {
        subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
        for _ in range(2)
    }
    assert len(runs) == 1
    colour = runs.pop().strip()
    assert re.fullmatch(r"#[0-9a-f]{6}", colour)
    assert colour == label_colour("weave between cones")
    assert colour not in KNOWN.values()


def test_every_driving_behaviour_of_the_shipped_trees_has_its_own_fixed_colour() -> None:
    from bt_linebot.agent.behaviours.base import LinebotBehaviour

    names: set[str] = set()
    for path in sorted((ROOT / "trees").glob("*.xml")):
        root = load_tree(path)
        names |= {
            n.name.rsplit(".", 1)[-1]
            for n in root.iterate()
            if isinstance(n, LinebotBehaviour) and not n.SERVICE
        }
    assert names <= set(KNOWN), f"give these a colour in palette.KNOWN: {sorted(names - set(KNOWN))}"
    colours = [KNOWN[name] for name in names]
    assert len(set(colours)) == len(colours)
