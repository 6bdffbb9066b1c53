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

The checks read the tree's outline (:class:`~bt_linebot.render.outline.OutlineNode`: each node's
type and converted port values), taken from the built nodes or, without building, from the checked
file (``bt-linebot tree --format unicode``); the places come from a light pass of expat over the
file (the loader does not keep positions in the nodes).
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, NamedTuple
from xml.parsers import expat

from bt_linebot.errors import Diagnostic, warning
from bt_linebot.render.outline import OutlineNode, short_name

if TYPE_CHECKING:
    import py_trees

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


class _Element(NamedTuple):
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


def _element_of(node: OutlineNode, shown: str, elements: list[_Element]) -> _Element | None:
    tag = node.type_name
    same_tag = [e for e in elements if e.tag == tag]
    named = [e for e in same_tag if e.name and (e.name == shown or shown.endswith("." + e.name))]
    if named:
        return named[0]
    return same_tag[0] if len(same_tag) == 1 else None


def outline_of_behaviour(root: py_trees.behaviour.Behaviour) -> OutlineNode:
    """The outline of a built tree: each node's type, ports (read back from it) and children."""
    import py_trees

    from bt_linebot.render.ports import describe_ports

    def kind(node: py_trees.behaviour.Behaviour) -> str:  # py_trees' own test, display.py
        if isinstance(node, py_trees.composites.Parallel):
            return "parallel"
        if isinstance(node, py_trees.decorators.Decorator):
            return "decorator"
        if isinstance(node, (py_trees.composites.Sequence, py_trees.composites.Selector)):
            which = "sequence" if isinstance(node, py_trees.composites.Sequence) else "selector"
            return f"{which}_with_memory" if node.memory else f"{which}_without_memory"
        return "behaviour"

    def outline(node: py_trees.behaviour.Behaviour, parent_name: str) -> OutlineNode:
        ports = getattr(node, "INPUT_PORTS", None)
        out = OutlineNode(
            node.name,
            short_name(node.name, parent_name),
            type(node).__name__,
            kind(node),
            describe_ports(node),
            ports if isinstance(ports, dict) else None,
            isinstance(node, py_trees.composites.Selector),
        )
        out.children = [outline(child, node.name) for child in node.children]
        return out

    return outline(root, "")


def tree_warnings(path: str | Path, root: py_trees.behaviour.Behaviour) -> list[Diagnostic]:
    """Every warning for the tree *root* loaded from *path*, in file order, each place once."""
    return outline_warnings(path, outline_of_behaviour(root))


def outline_warnings(path: str | Path, root: OutlineNode) -> list[Diagnostic]:
    """Every warning for the tree outlined by *root*, read from *path*, in file order, each place once."""
    source = str(path)
    elements = _elements(Path(path))
    found: dict[tuple[int, int, str], Diagnostic] = {}

    def add(node: OutlineNode, message: str) -> None:
        element = _element_of(node, node.short_name, elements)
        line, column = (element.line, element.column) if element is not None else (0, 0)
        found.setdefault((line, column, message), warning(source, line, column, message))

    for node in root.iterate():
        for text in _fraction_commands(node):
            add(node, text)
        if node.fallback:
            for child, message in _shadowed(node):
                add(child, message)
    return sorted(found.values(), key=lambda d: (d.line, d.column))


def _fraction_commands(node: OutlineNode) -> list[str]:
    ports = node.port_infos
    if not isinstance(ports, dict):
        return []
    out: list[str] = []
    for view in node.ports:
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


def _shadowed(fallback: OutlineNode) -> list[tuple[OutlineNode, str]]:
    out: list[tuple[OutlineNode, str]] = []
    covered: set[str] = set()
    claimed_by: dict[str, OutlineNode] = {}
    for child in fallback.children:
        claims = CLAIMS.get(child.type_name)
        if claims is None:
            continue
        if claims <= covered:
            first = claimed_by[min(claims)]
            others = sorted({claimed_by[c].short_name for c in claims})
            out.append(
                (
                    child,
                    (
                        f"`{child.short_name}` ({child.type_name}) can never run: in fallback "
                        f"`{fallback.short_name}`, {_listing(others)} before it already "
                        f"answer{'s' * (len(others) == 1)} every tick it would "
                        f"({', '.join(sorted(claims))}); move it before `{first.short_name}` (see "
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
