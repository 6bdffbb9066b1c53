"""Tree pictures: text and graphs show every node, its ports, and recorded statuses."""

from __future__ import annotations

import io

import pytest
from PIL import Image
from py_trees.common import Status

from bt_linebot.errors import InputError
from bt_linebot.render.ports import describe_ports
from bt_linebot.render.tree import FORMATS, TreeGraph, check_format, preorder, render_tree, tree_text

from .trees import small_tree


def test_ports_show_constants_keys_and_defaults() -> None:
    root = small_tree()
    by_name = {info.short_name: info.node for info in preorder(root)}
    follow = {view.name: view for view in describe_ports(by_name["follow line"])}
    assert (follow["kp"].kind, follow["kp"].text) == ("value", "19")
    assert (follow["base"].kind, follow["base"].text) == ("default", "60")
    assert (follow["error"].kind, follow["error"].text, follow["error"].direction) == (
        "key",
        "{/error}",
        "out",
    )
    close = {view.name: view for view in describe_ports(by_name["obstacle close"])}
    assert close["distance"].label() == "distance ← {/front}"
    assert close["threshold"].label() == "threshold = 0.11"
    assert describe_ports(root) == []  # a composite without ports


def test_unicode_text_names_every_node_with_ports() -> None:
    text = tree_text(small_tree())
    lines = text.splitlines()
    assert len(lines) == 5
    assert lines[0].endswith("root")
    assert "follow line · kp = 19, base = 60 (default), error → {/error}" in text
    assert "turn right · speed = 40" in text
    assert "\x1b[" not in text


def test_ascii_text_is_ascii() -> None:
    text = tree_text(small_tree(), ascii_only=True)
    text.encode("ascii")
    assert "error -> {/error}" in text


def test_text_with_statuses_marks_only_visited_nodes() -> None:
    root = small_tree()
    nodes = {info.short_name: info.node for info in preorder(root)}
    statuses = {
        nodes["root"].id: Status.RUNNING,
        nodes["wall follow.avoid"].id: Status.FAILURE,
        nodes["obstacle close"].id: Status.FAILURE,
        nodes["follow line"].id: Status.RUNNING,
    }
    before = {node.name: node.status for node in root.iterate()}
    lines = tree_text(root, statuses=statuses).splitlines()
    assert "obstacle close [✕]" in lines[2]
    assert "[" not in lines[3].split("·")[0]  # turn right: not visited, no status mark
    assert "follow line [*]" in lines[4]
    # The live tree is left as it was: names and statuses are restored after drawing.
    assert {node.name: node.status for node in root.iterate()} == before


def test_svg_names_every_node_and_shows_ports() -> None:
    root = small_tree()
    svg = render_tree(root, "svg").decode("utf-8")
    assert svg.lstrip().startswith("<?xml")
    for info in preorder(root):
        assert info.short_name in svg
        assert info.node.name in svg  # the full name, as the tooltip
    assert "kp = 19" in svg and "threshold = 0.11" in svg


def test_png_decodes() -> None:
    image = Image.open(io.BytesIO(render_tree(small_tree(), "png")))
    image.load()
    assert image.format == "PNG"
    assert image.width > 200 and image.height > 150


def test_dot_is_graphviz_source_from_py_trees() -> None:
    dot = render_tree(small_tree(), "dot").decode("utf-8")
    assert dot.startswith("digraph")
    assert "octagon" in dot  # py_trees' shape for a fallback/selector
    assert dot.count("->") == 4


def test_snapshot_colours_and_reused_layout() -> None:
    root = small_tree()
    nodes = {info.short_name: info.node for info in preorder(root)}
    graph = TreeGraph(root)
    first = graph.draw(
        "svg",
        statuses={nodes["root"].id: Status.RUNNING, nodes["follow line"].id: Status.RUNNING},
        active=[nodes["root"].id, nodes["follow line"].id],
        title="t = 0.00 s",
    ).decode()
    second = graph.draw(
        "svg",
        statuses={nodes["root"].id: Status.RUNNING, nodes["obstacle close"].id: Status.FAILURE},
        title="t = 1.00 s",
    ).decode()
    assert "#8cbcf2" in first and "#ececec" in first  # running blue, not visited grey
    assert "#f29a9a" in second  # failure red
    assert "t = 1.00 s" in second


@pytest.mark.parametrize("fmt", ["jpeg", "", "svgz"])
def test_unknown_format_is_a_located_error(fmt: str) -> None:
    with pytest.raises(InputError, match="unknown tree format"):
        check_format(fmt)


def test_formats_listed() -> None:
    assert FORMATS == ("unicode", "ascii", "dot", "svg", "png")


def test_graph_nodes_show_the_instance_name_and_the_node_type_smaller() -> None:
    from pathlib import Path

    from bt_linebot.agent.tree_loader import load_tree

    root = load_tree(Path(__file__).resolve().parents[2] / "trees" / "seed_agent.xml")
    dot = TreeGraph(root).dot()
    assert '<B>follow line</B><BR/><FONT POINT-SIZE="8"><I>FollowLine</I></FONT>' in dot
    assert '<B>drive</B><BR/><FONT POINT-SIZE="8"><I>fallback</I></FONT>' in dot
