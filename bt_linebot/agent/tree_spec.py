"""What the rules produce: one :class:`NodeSpec` per node of the expanded tree, and how values arrive.

A value is a constant or a ``{key}``. Keys resolve through the ``<SubTree>`` remappings to a
constant or to a *port of the main tree* (a mission input, :class:`MainPort`): a :class:`Ref`
records which, so that :meth:`~bt_linebot.agent.tree_file.TreeFile.build` can give it a value.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from typing import TYPE_CHECKING, Any, NamedTuple

from bt_linebot.agent import vocabulary as vocab
from bt_linebot.agent.port_values import KEY

if TYPE_CHECKING:
    from bt_linebot.agent.behaviours.base import LinebotBehaviour
    from bt_linebot.agent.node_models import NodeModel


class Ref(NamedTuple):
    """A value as a node gets it: constant text, or text from a main-tree port (a mission input).

    Attributes:
        raw: As written on the node (``{laps_total}`` or ``3``).
        text: The value (None: a main-tree port without a default).
        input: The main-tree port it comes from, if any.
    """

    raw: str
    text: str | None
    input: str | None = None


class MainPort(NamedTuple):
    """A port of the main tree: its name, default text and description (from its model)."""

    name: str
    default: str | None
    description: str = ""
    type_name: str | None = None


class NodeSpec:
    """One node of the expanded tree, checked.

    Attributes:
        element: Its XML element (for positions and messages).
        tag: Canonical tag (a behaviour's tag, a control's BT.CPP tag, or ``SubTree``).
        name: The ``name`` attribute (None when absent).
        cls: The behaviour class of a leaf node (its model, when the tree was checked against the
            models: :mod:`bt_linebot.agent.node_models`).
        kind: The control, decorator or built-in leaf.
        refs: Attribute (canonical name) -> value, for ports and kind attributes.
        values: The converted values (defaults included for kinds).
        children: Child nodes (a SubTree's child is its body's root).
        subtree_id: The ``ID`` of a SubTree node.
        uid: BT.CPP's ``_uid`` (1 for the root, in pre-order), set by the tree file.
        path: BT.CPP's ``_fullpath`` of a SubTree node (instance names joined with ``/``), idem.
    """

    def __init__(
        self,
        element: ET.Element,
        tag: str,
        name: str | None,
        cls: type[LinebotBehaviour] | NodeModel | None = None,
        kind: vocab.Kind | None = None,
        subtree_id: str | None = None,
    ) -> None:
        self.element = element
        self.tag = tag
        self.name = name
        self.cls = cls
        self.kind = kind
        self.refs: dict[str, Ref] = {}
        self.values: dict[str, Any] = {}
        self.children: list[NodeSpec] = []
        self.subtree_id = subtree_id
        self.uid = 0
        self.path = ""

    def walk(self) -> list[NodeSpec]:
        """This node and all below it, in pre-order (BehaviorTree.CPP's ``_uid`` order)."""
        out = [self]
        for child in self.children:
            out.extend(child.walk())
        return out


def subtree_model_ports(models: list[ET.Element], tree_id: str) -> dict[str, MainPort]:
    """The ports the ``<TreeNodesModel>`` declares for the subtree ``tree_id`` (with their defaults)."""
    ports: dict[str, MainPort] = {}
    for model in models:
        for sub in model.findall("SubTree"):
            if sub.attrib.get("ID") == tree_id:
                for port in sub:
                    if port.tag.endswith("_port") and port.attrib.get("name"):
                        ports[port.attrib["name"]] = MainPort(
                            port.attrib["name"],
                            port.attrib.get("default"),
                            (port.text or "").strip(),
                            port.attrib.get("type"),
                        )
    return ports


def keys_used(element: ET.Element) -> set[str]:
    """Names of every ``{key}`` referenced by attributes below ``element`` (its subtree's ports)."""
    used: set[str] = set()
    for node in element.iter():
        for value in node.attrib.values():
            match = KEY.match(value)
            if match:
                used.add(match.group(1))
    return used


def joined_name(prefix: str, name: str) -> str:
    """A node's py_trees name: its named ancestors' names and its own, joined with ``.``."""
    return f"{prefix}.{name}" if prefix else name
