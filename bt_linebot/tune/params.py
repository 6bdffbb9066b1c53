"""``--param TARGET.PORT=LOW:HIGH``: the search space of the tuner, and the tuned tree it writes.

``TARGET`` is what ``sweep --set`` takes (a node's ``name`` or a node type: every node of it), so a
trial's values are applied exactly as ``--set`` applies them. A range is refused unless every node
it reaches has that port, the port is a number (``int`` or ``float``), ``LOW <= HIGH`` and both ends
lie within the range the port declares (its ``low`` and ``high``) and load as a tree (the loader's own
checks, e.g. a port that must be below another).

The tuned tree is the original file's *text* with only the chosen attributes rewritten (or added
to the start tag when the file left the port at its default): comments, layout and every other
value stay as they were.
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
import xml.parsers.expat
from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from bt_linebot.errors import Diagnostic, InputError
from bt_linebot.sweep.settings import (
    Setting,
    apply_settings,
    check_targets,
    checked_tree_text,
)

OPTION = "--param"

_NUMBER = re.compile(r"[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)?")


@dataclass(frozen=True)
class Param:
    """One ``--param``: the port, its type and the closed interval searched."""

    target: str
    port: str
    low: float
    high: float
    integer: bool

    @property
    def name(self) -> str:
        """``TARGET.PORT``, as ``--set`` and a sweep record's ``settings`` name it."""
        return f"{self.target}.{self.port}"

    def format(self, value: float) -> str:
        """The value as written into the tree (what a trial runs is what the tuned file holds)."""
        if self.integer:
            return str(round(value))
        text = format(float(value), ".6g")
        return "0" if text in ("-0", "0") else text


def parse_param(text: str) -> tuple[str, str, str, str]:
    """Split ``TARGET.PORT=LOW:HIGH`` (the port is after the last dot: names may hold dots).

    Raises:
        InputError: Located at ``--param``.
    """
    left, equals, right = text.partition("=")
    target, dot, port = left.rpartition(".")
    low, colon, high = right.partition(":")
    if not equals or not dot or not target.strip() or not port.strip() or not colon:
        raise InputError.single(
            OPTION,
            0,
            0,
            f"expected TARGET.PORT=LOW:HIGH (a node name or type, a port, a range), got {text!r}",
        )
    for end, shown in ((low.strip(), "LOW"), (high.strip(), "HIGH")):
        if _NUMBER.fullmatch(end) is None:
            raise InputError.single(OPTION, 0, 0, f"{left}: {shown} must be a number, got {end!r}")
    return target.strip(), port.strip(), low.strip(), high.strip()


def _port_nodes(root: ET.Element, target: str) -> list[ET.Element]:
    return [
        node
        for tree in root.findall("BehaviorTree")
        for node in tree.iter()
        if node is not tree and (node.attrib.get("name") == target or node.tag == target)
    ]


def check_params(tree_source: str, raw: bytes, texts: Iterable[str]) -> list[Param]:
    """Every ``--param``, checked against the tree; every problem at once.

    Args:
        tree_source: The tree file's name, for messages.
        raw: The tree file's (valid) XML.
        texts: The ``--param`` options.

    Raises:
        InputError: Located at ``--param``.
    """
    from bt_linebot.agent.behaviours import REGISTRY

    problems: list[Diagnostic] = []
    params: list[Param] = []
    root = ET.fromstring(raw)
    for text in texts:
        try:
            target, port, low_text, high_text = parse_param(text)
            check_targets(tree_source, raw, [Setting(target, port, ("0",))], option=OPTION)
        except InputError as error:
            problems.extend(error.diagnostics)
            continue
        name = f"{target}.{port}"
        if any(p.name == name for p in params):
            problems.append(Diagnostic(OPTION, 0, 0, f"{name} is given twice"))
            continue
        low, high = float(low_text), float(high_text)
        kinds: set[type] = set()
        bounds = [-math.inf, math.inf]
        problem = None
        for node in _port_nodes(root, target):
            cls = REGISTRY.get(node.tag)
            ports = cls.input_ports() if cls is not None else {}
            if port not in ports:
                known = ", ".join(sorted(ports)) or "none"
                problem = f"{name}: <{node.tag}> has no input port '{port}' (its ports: {known})"
                break
            kind = ports[port].data_type
            if kind not in (int, float):
                problem = (
                    f"{name}: port '{port}' of <{node.tag}> is not a number "
                    f"({getattr(kind, '__name__', kind)}); only numeric ports can be tuned"
                )
                break
            kinds.add(kind)
            lo, hi = getattr(ports[port], "low", None), getattr(ports[port], "high", None)
            bounds = [
                max(bounds[0], -math.inf if lo is None else lo),
                min(bounds[1], math.inf if hi is None else hi),
            ]
        if problem is None and low > high:
            problem = f"{name}: LOW {low_text} is above HIGH {high_text}"
        if problem is None and (low < bounds[0] or high > bounds[1]):
            shown = f"{bounds[0]:g}..{bounds[1]:g}".replace("-inf", "-").replace("inf", "")
            problem = f"{name}: {low_text}:{high_text} is outside the range the port accepts ({shown})"
        integer = kinds == {int}
        if problem is None and integer and (not low.is_integer() or not high.is_integer()):
            problem = (
                f"{name}: port '{port}' is a whole number; give whole-number ends, got {low_text}:{high_text}"
            )
        if problem is not None:
            problems.append(Diagnostic(OPTION, 0, 0, problem))
            continue
        param = Param(target, port, low, high, integer)
        try:
            for end in (low, high):  # the loader's own checks (a port bounded by another, ...)
                checked_tree_text(tree_source, raw, ((name, param.format(end)),), option=OPTION)
        except InputError as error:
            problems.extend(error.diagnostics)
            continue
        params.append(param)
    if problems:
        raise InputError(problems)
    return params


def _start_tags(raw: bytes) -> list[tuple[int, str, dict[str, str], bool]]:
    """``(byte offset of '<', tag, attributes, inside a <BehaviorTree>)`` of every start tag."""
    tags: list[tuple[int, str, dict[str, str], bool]] = []
    depth_in_tree: list[bool] = []
    parser = xml.parsers.expat.ParserCreate()

    def start(tag: str, attributes: dict[str, str]) -> None:
        inside = bool(depth_in_tree) and depth_in_tree[-1]
        tags.append((parser.CurrentByteIndex, tag, attributes, inside))
        depth_in_tree.append(inside or tag == "BehaviorTree")

    def end(tag: str) -> None:
        depth_in_tree.pop()

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parser.Parse(raw, True)
    return tags


def _tag_end(raw: bytes, start: int) -> int:
    """The offset of the ``>`` closing the start tag at ``start`` (quotes may hold '>')."""
    quote = None
    for index in range(start, len(raw)):
        char = raw[index : index + 1]
        if quote is not None:
            if char == quote:
                quote = None
        elif char in (b'"', b"'"):
            quote = char
        elif char == b">":
            return index
    raise ValueError("unterminated start tag")


def tuned_text(raw: bytes, values: Mapping[str, str]) -> bytes:
    """The tree file with each ``TARGET.PORT`` set to its value, and nothing else changed.

    Args:
        raw: The tree file as read.
        values: ``TARGET.PORT`` -> value as written (:meth:`Param.format`).
    """
    edits: list[tuple[int, int, bytes]] = []
    for offset, tag, attributes, inside in _start_tags(raw):
        if not inside or tag == "BehaviorTree":
            continue
        chosen = {
            name.rpartition(".")[2]: value
            for name, value in values.items()
            if name.rpartition(".")[0] in (tag, attributes.get("name"))
        }
        if not chosen:
            continue
        end = _tag_end(raw, offset)
        head = raw[offset:end].decode("utf-8")
        for port, value in chosen.items():
            pattern = re.compile(rf"(\s{re.escape(port)}\s*=\s*)([\"'])(.*?)\2", re.DOTALL)
            found = pattern.search(head)
            if found is not None:
                quote = found.group(2)
                head = f"{head[: found.start()]}{found.group(1)}{quote}{value}{quote}{head[found.end() :]}"
            else:
                stripped = head.rstrip()
                closing = "/" if stripped.endswith("/") else ""
                body = stripped[:-1].rstrip() if closing else stripped
                head = f'{body} {port}="{value}"' + (closing and "/") + head[len(stripped) :]
        edits.append((offset, end, head.encode("utf-8")))
    out = bytearray(raw)
    for offset, end, replacement in reversed(edits):
        out[offset:end] = replacement
    result = bytes(out)
    # The edit must mean exactly what --set means (the same attributes, the same values).
    expected = ET.tostring(ET.fromstring(apply_settings(raw, values.items())), encoding="unicode")
    if ET.tostring(ET.fromstring(result), encoding="unicode") != expected:
        raise RuntimeError("the tuned tree's text does not say what --set would")  # a bug here, not bad input
    return result
