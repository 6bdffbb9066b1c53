"""Warnings for valid trees that are probably not what their author meant.

Two checks over a loaded tree, each reported as ``FILE:LINE:COL: warning: ...`` at the element that
wrote it (the exit status is unchanged):

* **Motor commands written as fractions.** Speeds are motor commands out of 100; ``base_speed="0.6"``
  (meaning 60 %) is accepted, and the robot crawls until the time limit. A port whose description
  says it is a motor command, with a default of 10 or more, given a value of magnitude 1 or less,
  is flagged.
* **A fallback child that can never run.** A fallback ticks its children in order and stops at the
  first that does not fail, so a child that answers every tick the ones after it would answer
  shadows them. ``GapCrossing`` answers every tick without a line (it holds the heading), so placed
  before ``TightCurveRecovery`` (which answers only the ticks without a line after recent outer
  detections) it drives straight off at the first sharp corner; a node that never fails
  (``ApplyMotors``, ``RotateInPlace``, a sensing node) shadows everything after it. Each node's
  claim is in :data:`CLAIMS` (from its docstring's "Returns ..."); nodes not listed are assumed to
  fail often enough and shadow nothing. docs/agent.md ("Safe orders") explains the orders.

The checks read the loaded nodes (their types and converted port values); the places come from a
light pass of expat over the file (the loader does not keep positions in the nodes).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from xml.parsers import expat

import py_trees

from bt_linebot.errors import Diagnostic, warning
from bt_linebot.render.ports import describe_ports
from bt_linebot.render.tree import short_name

#: The situations of one control tick, for the fallback check: the line is seen; it is not, right
#: after outer detections (a tight curve); it is not, and there were none (a gap).
LINE, CURVE, GAP = "line seen", "line lost in a curve", "line lost in a gap"
EVERY_TICK = frozenset({LINE, CURVE, GAP})

#: The ticks each node type answers (RUNNING or SUCCESS) rather than failing.
CLAIMS: dict[str, frozenset[str]] = {
    "FollowLine": frozenset({LINE}),
    "TightCurveRecovery": frozenset({CURVE}),
    "GapCrossing": frozenset({CURVE, GAP}),
    # Never fail: each answers every tick.
    "ApplyMotors": EVERY_TICK,
    "RotateInPlace": EVERY_TICK,
    "UpdateOdometry": EVERY_TICK,
    "ReadSensors": EVERY_TICK,
    "LapCheck": EVERY_TICK,
    "ObstacleSlowDown": EVERY_TICK,
    "SpeedUpOnStraights": EVERY_TICK,
    "SpeedProfile": EVERY_TICK,
    "TurnCorner": EVERY_TICK,
    "RejoinLine": EVERY_TICK,
}

#: A motor command with a default of at least this much, given at most this much, looks like a fraction.
COMMAND_DEFAULT, FRACTION = 10.0, 1.0


@dataclass(frozen=True)
class _Element:
    tag: str
    name: str
    attributes: dict[str, str]
    line: int
    column: int


def _elements(path: Path) -> list[_Element]:
    """Every element of the (already validated) tree file, with its position."""
    found: list[_Element] = []
    parser = expat.ParserCreate()
    parser.SetParamEntityParsing(expat.XML_PARAM_ENTITY_PARSING_NEVER)

    def start(tag: str, attributes: dict[str, str]) -> None:
        found.append(
            _Element(
                tag,
                attributes.get("name", ""),
                attributes,
                parser.CurrentLineNumber,
                parser.CurrentColumnNumber + 1,
            )
        )

    parser.StartElementHandler = start
    try:
        parser.Parse(path.read_bytes(), True)
    except (OSError, expat.ExpatError):  # the loader read it a moment ago; nothing to locate then
        return []
    return found


def _element_of(node: py_trees.behaviour.Behaviour, shown: str, elements: list[_Element]) -> _Element | None:
    tag = type(node).__name__
    same_tag = [e for e in elements if e.tag == tag]
    named = [e for e in same_tag if e.name and (e.name == shown or shown.endswith("." + e.name))]
    if named:
        return named[0]
    return same_tag[0] if len(same_tag) == 1 else None


def tree_warnings(path: str | Path, root: py_trees.behaviour.Behaviour) -> list[Diagnostic]:
    """Every warning for the tree *root* loaded from *path*, in file order, each place once."""
    source = str(path)
    elements = _elements(Path(path))
    shown: dict[int, str] = {id(root): root.name}
    for node in root.iterate():
        for child in node.children:
            shown[id(child)] = short_name(child.name, node.name)
    found: dict[tuple[int, int, str], Diagnostic] = {}

    def add(node: py_trees.behaviour.Behaviour, message: str) -> None:
        element = _element_of(node, shown[id(node)], elements)
        line, column = (element.line, element.column) if element is not None else (0, 0)
        found.setdefault((line, column, message), warning(source, line, column, message))

    for node in root.iterate():
        for text in _fraction_commands(node):
            add(node, text)
        if isinstance(node, py_trees.composites.Selector):
            for child, message in _shadowed(node, shown):
                add(child, message)
    return sorted(found.values(), key=lambda d: (d.line, d.column))


def _fraction_commands(node: py_trees.behaviour.Behaviour) -> list[str]:
    ports = getattr(node, "INPUT_PORTS", None)
    if not isinstance(ports, dict):
        return []
    out: list[str] = []
    for view in describe_ports(node):
        info = ports.get(view.name)
        if view.kind != "value" or info is None or "motor command" not in (info.description or "").lower():
            continue
        try:
            value, default = float(view.text), float(info.default_value)
        except (TypeError, ValueError):
            continue
        if default >= COMMAND_DEFAULT and 0 < abs(value) <= FRACTION:
            out.append(
                f'{view.name}="{view.text}" is a motor command out of 100, so {value:g} is {abs(value):g} % '
                f"of full power and the robot will hardly move; for {value * 100:g} % write "
                f'{view.name}="{value * 100:g}" (the default is {default:g})'
            )
    return out


def _shadowed(
    fallback: py_trees.composites.Selector, shown: dict[int, str]
) -> list[tuple[py_trees.behaviour.Behaviour, str]]:
    out: list[tuple[py_trees.behaviour.Behaviour, str]] = []
    covered: set[str] = set()
    claimed_by: dict[str, py_trees.behaviour.Behaviour] = {}
    for child in fallback.children:
        claims = CLAIMS.get(type(child).__name__)
        if claims is None:
            continue
        if claims <= covered:
            first = claimed_by[min(claims)]
            others = sorted({shown[id(claimed_by[c])] for c in claims})
            out.append(
                (
                    child,
                    (
                        f"`{shown[id(child)]}` ({type(child).__name__}) can never run: in fallback "
                        f"`{shown[id(fallback)]}`, {_listing(others)} before it already "
                        f"answer{'s' * (len(others) == 1)} every tick it would "
                        f"({', '.join(sorted(claims))}); move it before `{shown[id(first)]}` (see "
                        "docs/agent.md, Safe orders)"
                    ),
                )
            )
            continue
        for claim in claims - covered:
            claimed_by[claim] = child
        covered |= claims
    return out


def _listing(names: list[str]) -> str:
    quoted = [f"`{n}`" for n in names]
    return quoted[0] if len(quoted) == 1 else ", ".join(quoted[:-1]) + " and " + quoted[-1]
