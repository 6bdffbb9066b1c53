"""Load a behaviour tree from a BehaviorTree.CPP v4 XML file: the functions callers have always used.

The work is done by :class:`bt_linebot.agent.tree_file.TreeFile` (read and check the file once,
then ``build(inputs)``); these are thin wrappers around it, kept for the code that calls them:
``load_tree(path, input_mappings)``, ``load_tree_from_string(text, source, input_mappings)``,
``main_tree_ports(path)``, ``validate_tree_text(text, source, input_mappings)``.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import py_trees

from bt_linebot.agent.node_registry import NodeRegistry
from bt_linebot.agent.tree_file import TreeFile
from bt_linebot.agent.tree_rules import MAX_NODES
from bt_linebot.agent.xml_reader import MAX_DEPTH, NO_SUCH_FILE, check_tree_file

__all__ = [
    "MAX_DEPTH",
    "MAX_NODES",
    "NO_SUCH_FILE",
    "TreeFile",
    "check_tree_file",
    "load_tree",
    "load_tree_from_string",
    "main_tree_ports",
    "validate_tree_text",
]


def load_tree(
    path: str | Path, input_mappings: Mapping[str, object] | None = None, registry: NodeRegistry | None = None
) -> py_trees.behaviour.Behaviour:
    """Load, check and build the behaviour tree in ``path``.

    Args:
        path: A BehaviorTree.CPP v4 XML file.
        input_mappings: Values for the main tree's ports, e.g. ``{"laps_total": 2}``; each must be declared.
        registry: The behaviour nodes the tree may use (default: the built-in ones).

    Returns:
        The root behaviour (not yet set up).

    Raises:
        TreeError: The file is missing, unreadable, malformed or invalid; every problem found, located.
    """
    return TreeFile.read(path, registry).build(input_mappings)


def load_tree_from_string(
    text: str,
    source: str = "<string>",
    input_mappings: Mapping[str, object] | None = None,
    registry: NodeRegistry | None = None,
) -> py_trees.behaviour.Behaviour:
    """Check and build a tree from XML text (see :func:`load_tree`)."""
    return TreeFile.from_string(text, source, registry).build(input_mappings)


def validate_tree_text(
    text: str,
    source: str,
    input_mappings: Mapping[str, object] | None = None,
    registry: NodeRegistry | None = None,
) -> str:
    """Check tree XML without building it; return the ID of the main tree.

    Raises:
        TreeError: Every problem found, located.
    """
    tree = TreeFile.from_string(text, source, registry)
    tree._input_texts(input_mappings)
    return tree.main_id


def main_tree_ports(path: str | Path, registry: NodeRegistry | None = None) -> frozenset[str]:
    """Names of the main tree's ports (the mission inputs it accepts).

    Raises:
        TreeError: The file is missing, unreadable, malformed or invalid.
    """
    return frozenset(TreeFile.read(path, registry).ports)
