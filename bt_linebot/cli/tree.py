"""``bt-linebot tree TREE [--format unicode|ascii|dot|svg|png|btcpp] [-o FILE] [--nodes F]``: draw a tree.

Located warnings (``FILE:LINE:COL: warning: ...``, exit status unchanged) flag a motor command written
as a fraction and a fallback child that can never run (:mod:`bt_linebot.agent.tree_warnings`).
Text, DOT and SVG go to stdout unless ``-o`` is given; PNG is binary and needs ``-o``. Without
``--format``, the format is taken from the ending of ``-o`` (``tree.svg``), else ``unicode``.
``btcpp`` (``-o tree.xml``) writes the tree in canonical BehaviorTree.CPP form with its node palette
embedded, for Groot2.

The text formats do not build the tree when only built-in nodes can appear in it: the file is
checked against the nodes' models and drawn from its checked form (:mod:`bt_linebot.render.outline`),
with the same diagnostics, warnings and picture, without importing py_trees.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from bt_linebot.cli.agent_options import add_nodes_option, node_models, node_registry
from bt_linebot.errors import InputError
from bt_linebot.render.formats import FORMATS, check_format

# File endings that name a format, for ``-o`` without ``--format``.
_SUFFIX_FORMATS: dict[str, str] = {
    ".txt": "unicode",
    ".dot": "dot",
    ".gv": "dot",
    ".svg": "svg",
    ".png": "png",
    ".xml": "btcpp",
}

BTCPP = "btcpp"
"""The format that is not a picture: the tree as BehaviorTree.CPP XML with its palette."""


def register(subparsers: Any) -> None:
    """Add the ``tree`` subcommand."""
    parser: argparse.ArgumentParser = subparsers.add_parser(
        "tree",
        help="draw a behaviour tree (text, DOT, SVG or PNG), with each node's ports",
        description="Draw a behaviour-tree XML file. Each node shows its ports and their values.",
    )
    parser.add_argument("tree", metavar="TREE", help="behaviour-tree XML file (BehaviorTree.CPP v4 format)")
    parser.add_argument(
        "--format",
        dest="format",
        default=None,
        metavar="FORMAT",
        help=f"one of {', '.join((*FORMATS, BTCPP))} (default: from the -o file ending, else unicode); "
        "btcpp: canonical BehaviorTree.CPP XML with the node palette, for Groot2",
    )
    parser.add_argument(
        "-o", "--output", dest="output", default=None, metavar="FILE", help="write here, not stdout"
    )
    add_nodes_option(parser)
    parser.set_defaults(handler=run)


def resolve_format(fmt: str | None, output: str | None) -> str:
    """Pick the format: ``--format`` if given, else from the ``-o`` file's ending, else unicode."""
    if fmt is not None:
        return BTCPP if fmt == BTCPP else check_format(fmt)
    if output is not None:
        suffix = Path(output).suffix.lower()
        if suffix not in _SUFFIX_FORMATS:
            raise InputError.single(
                output,
                0,
                0,
                f"-o: cannot tell the format from {suffix or 'a name without an ending'}; give --format "
                f"({', '.join((*FORMATS, BTCPP))}) or end the name in {', '.join(_SUFFIX_FORMATS)}",
            )
        return _SUFFIX_FORMATS[suffix]
    return "unicode"


def run(args: argparse.Namespace) -> int:
    """Handle ``bt-linebot tree``; returns the exit status."""
    # Check where the picture goes before spending time on it.
    target = None
    if args.output is not None:
        from bt_linebot.render.output import check_output_file

        target = check_output_file(args.output)
    fmt = resolve_format(args.format, args.output)
    if target is None and fmt == "png":
        raise InputError.single("--format", 0, 0, "png is a binary format: give -o FILE to write it")
    if target is not None:  # -o must not write over the tree or a node file
        from bt_linebot.cli.outputs import OutputPlan

        plan = OutputPlan()
        plan.output("-o", args.output)
        plan.input(args.tree, "the behaviour tree")
        for node_file in getattr(args, "nodes", None) or []:
            plan.input(node_file, "a node file (--nodes)")
        plan.check()

    data = _outlined(args.tree, fmt, node_models(args)) if fmt in ("unicode", "ascii") else None
    if data is None:
        data = _drawn(args, fmt)
    if target is None:
        text = data.decode("utf-8")
        sys.stdout.write(text)
        sys.stdout.flush()
    else:
        from bt_linebot.render.output import write_bytes

        write_bytes(target, data)
        print(f"wrote {target}", file=sys.stderr)
    return 0


def _outlined(path: str, fmt: str, models: Any) -> bytes | None:
    """The text picture drawn from the checked file (warnings on stderr); None: build the tree instead."""
    if models is None:
        return None
    from bt_linebot.agent.tree_file import TreeFile
    from bt_linebot.agent.tree_warnings import outline_warnings
    from bt_linebot.render.outline import NotOutlined, outline_of_tree, outline_text

    tree = TreeFile.read(path, models)
    given = tree.check()
    try:
        outline = outline_of_tree(tree, given)
    except NotOutlined:
        return None
    _warn(outline_warnings(path, outline))
    return outline_text(outline, ascii_only=fmt == "ascii").encode("utf-8")


def _drawn(args: argparse.Namespace, fmt: str) -> bytes:
    """The tree built from its classes and drawn (or exported), warnings on stderr."""
    from bt_linebot.agent.tree_file import TreeFile  # the agent layer; imported when needed

    tree = TreeFile.read(args.tree, node_registry(args))
    if fmt == BTCPP:
        from bt_linebot.agent.btcpp_export import canonical_xml

        return canonical_xml(tree).encode("utf-8")
    from bt_linebot.agent.tree_warnings import tree_warnings
    from bt_linebot.render.tree import render_tree

    root = tree.build()
    _warn(tree_warnings(args.tree, root))  # valid, but probably not meant
    return render_tree(root, fmt)


def _warn(cautions: list[Any]) -> None:
    sys.stderr.write("".join(caution.format() + "\n" for caution in cautions))
