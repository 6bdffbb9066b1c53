"""Hints for the mistakes newcomers make most: the message says what was probably meant.

* Angles are degrees. ``arc: {radius: 0.4, angle: 3.14}`` and ``turn: 1.5708`` are radians written
  where degrees belong; the path then fails to close, which alone does not say why.
  :func:`radian_lookalikes` finds the angles that look like radians (near pi/4, pi/2, 3 pi/4, pi,
  3 pi/2 or 2 pi) so the message can say so.
* A key of a nested mapping written level with its parent (``- arc:`` then ``radius:`` on the next
  line at the same indentation) makes the parent empty and the key a sibling. :func:`misplaced_key`
  recognises it so the message says where the key belongs.
* A tab in the indentation gets the YAML scanner's words; :func:`tab_hint` adds "indent with spaces".
* Swapped arguments: a tree file given as the scenario, or a scenario given as the tree
  (:func:`tree_given_as_scenario`, :func:`scenario_given_as_tree`).
"""

from __future__ import annotations

import math
import re
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # yamlio imports this module for tab_hint
    from bt_linebot.scenario.models import Scenario
    from bt_linebot.scenario.yamlio import Path_

#: Radian values a newcomer writes for a degree angle, with their name and their value in degrees.
_RADIANS: tuple[tuple[float, str, int], ...] = (
    (math.pi / 4, "pi/4", 45),
    (math.pi / 2, "pi/2", 90),
    (3 * math.pi / 4, "3 pi/4", 135),
    (math.pi, "pi", 180),
    (3 * math.pi / 2, "3 pi/2", 270),
    (2 * math.pi, "2 pi", 360),
)
#: How close (relative) a value must be to one of them: 3.14, 1.57, 0.785 and 6.28 all are.
_RADIAN_TOLERANCE = 0.01


def looks_like_radians(angle: float) -> tuple[str, int] | None:
    """``("pi/2", 90)`` when *angle* (degrees as written) looks like that many radians, else None."""
    size = abs(angle)
    for value, name, degrees in _RADIANS:
        if abs(size - value) <= _RADIAN_TOLERANCE * value:
            return ("-" if angle < 0 else "") + name, degrees if angle > 0 else -degrees
    return None


def radian_lookalikes(scenario: Scenario) -> list[tuple[Path_, str]]:
    """Every path angle of *scenario* that looks like radians: its path in the file and the message."""
    found: list[tuple[Path_, str]] = []
    for k, segment in enumerate(scenario.track.path):
        if segment.arc is not None:
            path: Path_ = ("track", "path", k, "arc", "angle")
            value = segment.arc.angle
        elif segment.turn is not None:
            path, value = ("track", "path", k, "turn"), segment.turn
        else:
            continue
        meant = looks_like_radians(value)
        if meant is not None:
            name, degrees = meant
            message = (
                f"{'.'.join(_parts(path))} is {value:g}: angles are in degrees, and {value:g} looks like "
                f"{name} radians; for {degrees} degrees write `{path[-1]}: {degrees}`"
            )
            found.append((path, message))
    return found


def _parts(path: Path_) -> list[str]:
    out: list[str] = []
    for part in path:
        if isinstance(part, int):
            out[-1] += f"[{part}]"
        else:
            out.append(part)
    return out


def misplaced_key(data: Any, parent: Path_, key: str, model_at: Any) -> str | None:
    """Why *key* is unknown in the mapping at *parent*, when it belongs to an empty sibling mapping.

    Args:
        data: The whole document's data.
        parent: Where the mapping holding the unknown key is.
        key: The unknown key.
        model_at: ``validate.model_at`` (passed in: the validator imports this module).

    Returns:
        ``"`arc:` is empty, and `radius` is a key of `arc`: indent it under `arc:` ..."``, or None.
    """
    mapping = data
    for part in parent:
        try:
            mapping = mapping[part]
        except (KeyError, IndexError, TypeError):
            return None
    if not isinstance(mapping, dict):
        return None
    for sibling, value in mapping.items():
        if value is not None or sibling == key:
            continue
        model = model_at((*parent, sibling))
        if model is not None and key in model.model_fields:
            return (
                f"`{sibling}:` is empty, and `{key}` is a key of `{sibling}`: indent it under `{sibling}:` "
                f"(further right than `{sibling}` itself), or write `{sibling}: {{{key}: ...}}`"
            )
    return None


def tab_hint(text: str, line: int, problem: str) -> str | None:
    """ "indent with spaces" when a YAML error is about a tab, or its line is indented with one."""
    lines = text.splitlines()
    indent = (
        lines[line - 1][: len(lines[line - 1]) - len(lines[line - 1].lstrip())]
        if 0 < line <= len(lines)
        else ""
    )
    if "'\\t'" in problem or "\t" in indent:
        return "YAML does not allow tabs in indentation: indent with spaces"
    return None


#: The start of a behaviour-tree file: an XML declaration, a comment or an element.
_XML_START = re.compile(r"\A\ufeff?\s*<(?:\?xml|!--|[A-Za-z_])")
#: A line of a scenario file: a top-level key of the scenario language.
_SCENARIO_KEY = re.compile(r"^(?:version|track|extends|challenge|obstacles|robot)\s*:", re.MULTILINE)

TREE_AS_SCENARIO = (
    "this is a behaviour tree (XML), not a scenario (YAML): a scenario is a YAML file like "
    "scenarios/challenge1.yaml, and a tree goes after --tree, as in `bt-linebot run SCENARIO --tree TREE`"
)
SCENARIO_AS_TREE = (
    "this is a scenario (YAML), not a behaviour tree (XML): a tree is an XML file like "
    "trees/seed_agent.xml, and a scenario goes first, as in `bt-linebot run SCENARIO --tree TREE`"
)


def tree_given_as_scenario(text: str) -> bool:
    """Whether a file read as a scenario is XML (most likely a behaviour tree)."""
    return _XML_START.match(text) is not None


def scenario_given_as_tree(text: str | bytes) -> str | None:
    """:data:`SCENARIO_AS_TREE` when a file read as a tree is a scenario (no leading ``<``, has its keys)."""
    if isinstance(text, bytes):
        text = text.decode("utf-8", errors="replace")
    if text.lstrip("\ufeff \t\r\n").startswith("<") or _SCENARIO_KEY.search(text) is None:
        return None
    return SCENARIO_AS_TREE
