"""Shrinking a failing challenge to its smallest case: ``bt-linebot shrink``.

:func:`scenario_data` reads a scenario (``extends`` merged) as plain data; :class:`Shrinker` runs the
greedy passes (see :mod:`bt_linebot.shrink.shrinker`); :func:`shrunk_text` writes the result as a
scenario file whose header says what was removed.
"""

from __future__ import annotations

import copy
import os
from pathlib import Path
from typing import Any

from bt_linebot.shrink.cause import cause_of
from bt_linebot.shrink.shrinker import Judge, Outcome, Shrinker, Shrunk, to_yaml


def scenario_data(path: str | Path, tree: Path) -> dict[str, Any]:
    """The scenario at *path* as plain data: ``extends`` merged, the tree named by absolute path.

    Raises:
        ScenarioError: The file is invalid.
    """
    from bt_linebot.scenario.loader import load_scenario

    _, merged = load_scenario(path)
    data = copy.deepcopy(merged.data)
    data.pop("extends", None)
    data["agent"] = {**(data.get("agent") or {}), "tree": str(Path(tree).resolve())}
    return data


def shrunk_text(shrunk: Shrunk, *, source: str, seed: int, tree: Path, out: Path) -> str:
    """The shrunk scenario as a file: a header of what was removed, then the scenario."""
    data = copy.deepcopy(shrunk.data)
    name = (
        shrunk.original.world.name
        if shrunk.original.world is not None
        else str(data.get("name") or "scenario")
    )
    data["name"] = f"{name}-shrunk"
    data["description"] = f"Shrunk from {source}: fails `{shrunk.cause}` with seed {seed}, like the original."
    data["seed"] = seed
    from bt_linebot.cli.run import DEFAULT_TREE

    if Path(tree).resolve() == DEFAULT_TREE.resolve():
        data.pop("agent", None)  # the default tree: the file runs with it wherever it is moved
    else:
        data["agent"] = {
            **(data.get("agent") or {}),
            "tree": os.path.relpath(Path(tree).resolve(), out.resolve().parent),
        }
    ordered: dict[str, Any] = {k: data[k] for k in ("version", "name", "description", "seed") if k in data}
    ordered.update({k: v for k, v in data.items() if k not in ordered})
    before, after = shrunk.original, shrunk.final
    header = [
        f"Shrunk by `bt-linebot shrink {source} --seed {seed} --tree {tree}`.",
        (
            f"The original fails `{shrunk.cause}` ({before.end_reason} at {before.end_time:.2f} s "
            f"on a {before.length:.2f} m track); this one fails `{shrunk.cause}` too "
            f"({after.end_reason} at {after.end_time:.2f} s on {after.length:.2f} m), "
            f"found in {shrunk.runs} runs."
        ),
        "Removed:" if shrunk.removed else "Nothing could be removed: every part is needed for the failure.",
        *(f"  - {what}" for what in shrunk.removed),
    ]
    return "".join(f"# {line}\n" for line in header) + to_yaml(ordered)


__all__ = ["Judge", "Outcome", "Shrinker", "Shrunk", "cause_of", "scenario_data", "shrunk_text", "to_yaml"]
