"""Options several subcommands share about the agent: ``--nodes`` (your own behaviours) and ``--btlog``.

``--nodes`` is on ``run``, ``sweep``, ``tree``, ``check`` and ``models``.

``--nodes FILE.py|MODULE`` (repeatable) loads behaviour nodes from a Python file or an importable
module, besides the built-in ones and those installed packages register under the entry-point
group ``bt_linebot.nodes``; a rule a node breaks is a located error in its file (exit status 2).
``--btlog FILE.btlog`` records the run in BehaviorTree.CPP's FileLogger2 format for Groot2.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING, Any

from bt_linebot.errors import InputError

if TYPE_CHECKING:
    from bt_linebot.agent.btlog import BtLog
    from bt_linebot.agent.node_models import NodeModel
    from bt_linebot.agent.node_registry import NodeRegistry


def add_nodes_option(parser: argparse._ActionsContainer) -> None:
    """Add ``--nodes FILE.py|MODULE`` (repeatable) to a parser or an argument group."""
    parser.add_argument(
        "--nodes",
        metavar="FILE.py|MODULE",
        action="append",
        default=[],
        help="load your own behaviour nodes from a Python file or module (repeatable); "
        "packages add theirs with the entry-point group bt_linebot.nodes",
    )


def node_registry(args: argparse.Namespace) -> NodeRegistry:
    """The nodes a tree may use: built in, installed packages', and each ``--nodes``."""
    from bt_linebot.agent.node_registry import load_registry

    return load_registry(getattr(args, "nodes", None) or [])


def node_models(args: argparse.Namespace) -> dict[str, NodeModel] | None:
    """The built-in nodes' models, when they are all the nodes a tree may use; None otherwise.

    None when ``--nodes`` is given or an installed package may register nodes: then only the
    classes (:func:`node_registry`) know every node.
    """
    from bt_linebot.agent.node_packages import may_register_nodes

    if getattr(args, "nodes", None) or may_register_nodes():
        return None
    from bt_linebot.agent.node_models import builtin_models

    return builtin_models()


def add_btlog_option(parser: Any) -> None:
    """Add ``--btlog FILE.btlog``."""
    parser.add_argument(
        "--btlog",
        metavar="FILE.btlog",
        default=None,
        help="record every node's status changes on the sim clock in BehaviorTree.CPP's "
        "FileLogger2 format (Groot2's log replay)",
    )


def check_btlog(path: str | None) -> Path | None:
    """Check the ``--btlog`` target before the run (Groot2 opens only ``.btlog`` files)."""
    if path is None:
        return None
    from bt_linebot.render.output import check_output_file

    return check_output_file(path, (".btlog",), option="--btlog")


def attach_btlog(agent: Any, target: Path | None) -> BtLog | None:
    """Start recording the agent's tree for ``--btlog`` (None when not asked for)."""
    if target is None:
        return None
    tree_file = getattr(agent, "tree_file", None)
    if tree_file is None:
        raise InputError.single("--btlog", 0, 0, "needs a behaviour-tree agent (this agent has no tree)")
    from bt_linebot.agent.btlog import BtLog

    log = BtLog(tree_file, agent.tree.root)
    log.attach(agent.tree)
    return log


def write_btlog(log: BtLog | None, target: Path | None) -> str | None:
    """Write the recorded ``.btlog``; returns the note to show."""
    if log is None or target is None:
        return None
    from bt_linebot.render.output import write_bytes

    write_bytes(target, log.to_bytes())
    return f"wrote {target} ({len(log.records) // 9} transitions)"
