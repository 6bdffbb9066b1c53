"""The text picture of a checked tree file, drawn without building it (no py_trees, no node code).

``bt-linebot tree --format unicode`` (or ``ascii``) should answer at once, so it does not build the
tree to let py_trees draw it: :func:`outline_of_tree` walks the checked nodes of a
:class:`~bt_linebot.agent.tree_file.TreeFile` (read against the node models) into the same
picture, node by node: the names py_trees' parser would give (prefixed with the named ancestors),
py_trees' symbol of each node's kind, and each leaf's ports as
:func:`bt_linebot.render.ports.describe_ports` reads them back from a built node (values converted
as py_trees converts them). A test draws every tree of the test corpus both ways and compares.
When something would not come out the same (a name py_trees would split over two lines, a value
py_trees would refuse to build), :class:`NotOutlined` says to build the tree instead.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from bt_linebot.agent.port_values import convert_str_to_type
from bt_linebot.agent.tree_spec import NodeSpec, joined_name
from bt_linebot.render.ports import PortView, format_value

if TYPE_CHECKING:
    from bt_linebot.agent.tree_file import TreeFile

# py_trees' text symbols by kind of node (the same in its unicode and ascii symbol sets).
SYMBOLS = {
    "sequence_with_memory": "{-}",
    "selector_with_memory": "{o}",
    "sequence_without_memory": "[-]",
    "selector_without_memory": "[o]",
    "parallel": "/_/",
    "decorator": "-^-",
    "behaviour": "-->",
}

# py_trees' parser stores a constant as "__const_" + text with "." replaced, and decodes it back.
_DOT = "__DOT__"
_ANSI = re.compile(r"\x1b\[[0-9;]*m")


class NotOutlined(Exception):
    """This tree's text picture must come from the built tree (py_trees would draw it differently)."""


class OutlineNode:
    """One node as the pictures and the warnings see it, children in order.

    Attributes:
        name: Its full py_trees name (``wall follow.go round the obstacle``).
        short_name: The name without its parent's prefix (what pictures show).
        type_name: A leaf's class name (its tag); a control's or decorator's py_trees class or tag.
        symbol: Its kind, a key of :data:`SYMBOLS`.
        ports: A leaf's ports as the pictures show them.
        port_infos: A leaf's declared input ports (None for controls and decorators).
        fallback: Whether it is a fallback (py_trees' ``Selector``).
        children: Its children.
    """

    def __init__(
        self,
        name: str,
        short_name: str,
        type_name: str,
        symbol: str,
        ports: list[PortView],
        port_infos: Mapping[str, Any] | None,
        fallback: bool,
    ) -> None:
        self.name = name
        self.short_name = short_name
        self.type_name = type_name
        self.symbol = symbol
        self.ports = ports
        self.port_infos = port_infos
        self.fallback = fallback
        self.children: list[OutlineNode] = []

    def iterate(self) -> list[OutlineNode]:
        """Every node below this one and then this one, in py_trees' ``iterate`` order (children first)."""
        out: list[OutlineNode] = []
        for child in self.children:
            out.extend(child.iterate())
        out.append(self)
        return out


def short_name(name: str, parent_name: str) -> str:
    """Strip the ``parent.`` prefix the XML parser adds; names without it are returned unchanged."""
    prefix = parent_name + "."
    if parent_name and name.startswith(prefix) and len(name) > len(prefix):
        return name[len(prefix) :]
    return name


def _symbol(spec: NodeSpec) -> str:
    if spec.cls is not None:
        return "behaviour"
    assert spec.kind is not None
    tag, category = spec.kind.tag, spec.kind.category
    if tag == "Parallel":
        return "parallel"
    if category == "Decorator":
        return "decorator"
    if tag in ("Sequence", "ReactiveSequence", "SequenceWithMemory"):
        memory = tag == "SequenceWithMemory" or (tag == "Sequence" and bool(spec.values.get("memory", True)))
        return "sequence_with_memory" if memory else "sequence_without_memory"
    if tag in ("Fallback", "ReactiveFallback"):
        memory = tag == "Fallback" and bool(spec.values.get("memory", True))
        return "selector_with_memory" if memory else "selector_without_memory"
    return "behaviour"


def _ports(spec: NodeSpec, given: dict[str, Any]) -> list[PortView]:
    """The leaf's ports as :func:`~bt_linebot.render.ports.describe_ports` reads them from the built node."""
    assert spec.cls is not None
    views: list[PortView] = []
    for name, info in spec.cls.input_ports().items():
        ref = spec.refs.get(name)
        text = given.get(name, ref.text) if ref is not None else None
        if text is not None:
            decoded = text.replace(".", _DOT).replace(_DOT, ".")
            try:
                converted, value = convert_str_to_type(decoded, info.data_type)
            except (ValueError, TypeError):
                converted = False
            if not converted:
                raise NotOutlined(f"<{spec.tag}>: port '{name}' would not build")
            views.append(PortView(name, "in", "value", format_value(value)))
        elif info.has_default:
            views.append(PortView(name, "in", "default", format_value(info.default_value)))
        else:
            views.append(PortView(name, "in", "unset", ""))
    for name, info in spec.cls.output_ports().items():  # never wired by the builder: its own key
        if info.has_default:
            views.append(PortView(name, "out", "default", format_value(info.default_value)))
        else:
            views.append(PortView(name, "out", "unset", ""))
    return views


def outline_of_tree(tree: TreeFile, given: dict[int, dict[str, Any]]) -> OutlineNode:
    """The outline of a checked tree file, as :meth:`TreeFile.build` would build it.

    Args:
        tree: The checked file.
        given: What :meth:`TreeFile.check` returned (the values the mission inputs give).

    Raises:
        NotOutlined: The text picture must come from the built tree.
    """

    def node(spec: NodeSpec, prefix: str, parent_name: str) -> OutlineNode:
        if spec.tag == "SubTree":  # not a py_trees node: its body's root takes its place
            return node(
                spec.children[0], joined_name(prefix, spec.name or spec.subtree_id or ""), parent_name
            )
        name = joined_name(prefix, spec.name or spec.tag)
        if len(name.replace("\n", " ").splitlines()) != 1 or _ANSI.search(name):
            raise NotOutlined(f"the name {name!r} does not make one line")
        inner = joined_name(prefix, spec.name) if spec.name else prefix
        leaf = spec.cls is not None
        out = OutlineNode(
            name,
            short_name(name, parent_name),
            spec.cls.__name__ if isinstance(spec.cls, type) else spec.tag,  # a model's tag is its name
            _symbol(spec),
            _ports(spec, given.get(id(spec), {})) if leaf else [],
            spec.cls.input_ports() if spec.cls is not None else None,
            spec.kind is not None and spec.kind.tag in ("Fallback", "ReactiveFallback"),
        )
        out.children = [node(child, inner, name) for child in spec.children]
        return out

    return node(tree.root, "", "")


def outline_text(root: OutlineNode, *, ascii_only: bool = False) -> str:
    """The tree as :func:`bt_linebot.render.tree.tree_text` draws it (structure and ports, no statuses)."""
    lines: list[str] = []

    def walk(node: OutlineNode, depth: int) -> None:
        line = "    " * depth + SYMBOLS[node.symbol] + " " + node.short_name.replace("\n", " ")
        ports = ", ".join(view.label() for view in node.ports)
        if ports:
            if ascii_only:
                ports = ports.replace("←", "<-").replace("→", "->")
            line += (" : " if ascii_only else " · ") + ports
        lines.append(line)
        for child in node.children:
            walk(child, depth + 1)

    walk(root, 0)
    return "\n".join(lines) + "\n"
