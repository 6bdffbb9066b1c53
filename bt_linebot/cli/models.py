"""``bt-linebot models [TREE...] [--nodes F] [-o FILE]``: the node palette as a ``<TreeNodesModel>``.

Every registered behaviour (Action / Condition, each port with its type, default and description),
the py_trees decorators BehaviorTree.CPP lacks, and the subtrees of each TREE given (their ports):
the file Groot2's "Import Models" reads. Generated from the registry the tree loader uses.
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

from bt_linebot.cli.agent_options import add_nodes_option, node_registry
from bt_linebot.render.output import check_output_file, write_text


def register(subparsers: Any) -> None:
    """Add the ``models`` subcommand."""
    parser: argparse.ArgumentParser = subparsers.add_parser(
        "models",
        help="write the node palette (BehaviorTree.CPP <TreeNodesModel>) for Groot2",
        description="Write a <TreeNodesModel> of every registered node and of the subtrees of the trees "
        "given, for Groot2's Import Models.",
    )
    parser.add_argument(
        "trees", metavar="TREE", nargs="*", help="tree files whose subtrees (and ports) to include"
    )
    parser.add_argument(
        "-o", "--output", dest="output", default=None, metavar="FILE", help="write here, not stdout"
    )
    add_nodes_option(parser)
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Handle ``bt-linebot models``; returns the exit status."""
    target = check_output_file(args.output, option="-o") if args.output is not None else None
    from bt_linebot.agent.btcpp_export import models_xml
    from bt_linebot.agent.tree_file import TreeFile
    from bt_linebot.cli.outputs import OutputPlan

    plan = OutputPlan()
    plan.output("-o", args.output)
    for tree in args.trees:
        plan.input(tree, "a behaviour tree (TREE)")
    for node_file in getattr(args, "nodes", None) or []:
        plan.input(node_file, "a node file (--nodes)")
    plan.check()
    registry = node_registry(args)
    trees = [TreeFile.read(path, registry) for path in args.trees]
    text = models_xml(registry, trees)
    if target is None:
        sys.stdout.write(text)
        sys.stdout.flush()
    else:
        write_text(target, text)
        print(f"wrote {target}", file=sys.stderr)
    return 0
