"""BehaviorTree.CPP itself (the ``behaviortreepy`` bindings), set up to read this project's trees.

The bindings register a node ID with a Python callback only (``register_simple_action`` /
``_condition`` / ``_decorator``): they cannot declare a node's ports (BT.CPP's ``providedPorts``),
and BT.CPP refuses an attribute that is not a declared port. So each behaviour of the registry is
registered by its ID, and the ports of those nodes are taken off the XML before BT.CPP reads it;
everything else (controls and decorators with their BT.CPP attributes, subtrees, the
``<TreeNodesModel>`` with the subtree models) is read by BT.CPP as written.
"""

from __future__ import annotations

import gc
import time
import xml.etree.ElementTree as ET
from collections.abc import Callable
from pathlib import Path

import pytest

from bt_linebot.agent import vocabulary as vocab
from bt_linebot.agent.btlog import parse
from bt_linebot.agent.node_registry import NodeRegistry

bt = pytest.importorskip("behaviortreepy")


def factory(registry: NodeRegistry, outcome: Callable[[str], object] | None = None) -> object:
    """A BT.CPP factory knowing every node of ``registry`` (and the py_trees-only decorators) by ID."""
    made = bt.BehaviorTreeFactory()
    for tag in registry:
        status = outcome(tag) if outcome else bt.NodeStatus.SUCCESS
        register = (
            made.register_simple_condition
            if registry[tag].NODE_TYPE == "Condition"
            else made.register_simple_action
        )
        register(tag, lambda node, status=status: status)
    for tag, kind in vocab.KINDS.items():
        if not kind.btcpp:
            made.register_simple_decorator(tag, lambda status, node: status)
    return made


def without_custom_ports(xml: str, registry: NodeRegistry) -> str:
    """The XML with the ports of this project's behaviours removed (the bindings cannot declare them)."""
    root = ET.fromstring(xml)
    models = root.find("TreeNodesModel")
    for element in root.iter():
        if element.tag in registry and (models is None or element not in list(models)):
            for attribute in list(element.attrib):
                if attribute not in ("name", "_uid", "_fullpath"):
                    del element.attrib[attribute]
    return ET.tostring(root, encoding="unicode")


def bt_cpp_log(made: object, xml: str, path: Path, ticks: int = 1) -> tuple[bytes, list[object]]:
    """Build ``xml`` in BT.CPP, tick it with BT.CPP's own FileLogger2 on, and return the file's bytes."""
    tree = made.create_tree_from_text(xml)  # type: ignore[attr-defined]
    logger = bt.FileLogger(tree, str(path))
    statuses = [tree.tick_once() for _ in range(ticks)]
    time.sleep(0.05)  # BT.CPP writes from a thread every 10 ms and drops what is queued at destruction
    logger.flush()
    del logger  # the destructor flushes and closes the file
    gc.collect()
    return path.read_bytes(), statuses


def tree_nodes(xml: str) -> list[tuple[str, dict[str, str]]]:
    """Every element outside ``<TreeNodesModel>`` with its attributes, in document order."""
    root = ET.fromstring(xml)
    out: list[tuple[str, dict[str, str]]] = []

    def walk(element: ET.Element) -> None:
        if element.tag == "TreeNodesModel":
            return
        out.append((element.tag, dict(element.attrib)))
        for child in element:
            walk(child)

    walk(root)
    return out


def log_parts(data: bytes) -> tuple[bytes, str, int, list[tuple[int, int, int]]]:
    """The ``.btlog`` fields: magic and protocol (19 bytes), XML, first time stamp, transitions."""
    xml, first, transitions = parse(data)
    return data[:19], xml, first, transitions
