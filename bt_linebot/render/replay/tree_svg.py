"""The tree's picture for the replay: the same Graphviz layout as ``bt-linebot tree``, made scriptable.

:class:`~bt_linebot.render.tree.TreeGraph` draws the SVG (py_trees' DOT, names, ports, shapes by
kind). For the page to recolour nodes tick by tick, each node's group gets ``data-node="I"`` (its
pre-order index) and each edge ``data-from`` / ``data-to``; Graphviz's ``<title>`` elements and
tooltip links are removed, because the page shows its own hover panel (with the status at the
current tick) and a browser would otherwise show ``n7`` as a second tooltip.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET

import py_trees

from bt_linebot.render.tree import TreeGraph

SVG = "http://www.w3.org/2000/svg"
XLINK = "http://www.w3.org/1999/xlink"
_NODE_ID = re.compile(r"^n(\d+)$")
_EDGE_ID = re.compile(r"^n(\d+)->n(\d+)$")


def _unwrap_links(parent: ET.Element) -> None:
    """Replace every tooltip link (``<a xlink:title=...>``) under *parent* by its content."""
    position = 0
    for child in list(parent):
        _unwrap_links(child)
        if child.tag == f"{{{SVG}}}a":
            parent.remove(child)
            for grandchild in list(child):
                parent.insert(position, grandchild)
                position += 1
        else:
            position += 1


def tree_svg(root: py_trees.behaviour.Behaviour) -> str:
    """The tree as inline SVG markup (no XML prolog) with ``data-node`` / ``data-from`` / ``data-to``.

    Statuses are all "not visited"; the page colours them for the tick it shows.
    """
    data = TreeGraph(root).draw("svg", statuses={})
    ET.register_namespace("", SVG)
    ET.register_namespace("xlink", XLINK)
    svg = ET.fromstring(data)
    for group in list(svg.iter(f"{{{SVG}}}g")):
        kind = group.get("class")
        title = group.find(f"{{{SVG}}}title")
        if kind not in ("node", "edge") or title is None or title.text is None:
            continue
        text = title.text.strip()
        group.remove(title)
        group.attrib.pop("id", None)
        if kind == "node" and (match := _NODE_ID.match(text)):
            group.set("data-node", match.group(1))
        elif kind == "edge" and (match := _EDGE_ID.match(text)):
            group.set("data-from", match.group(1))
            group.set("data-to", match.group(2))
        _unwrap_links(group)
        for inner in group.iter(f"{{{SVG}}}g"):
            inner.attrib.pop("id", None)
    graph = svg.find(f"{{{SVG}}}g")
    graph_title = graph.find(f"{{{SVG}}}title") if graph is not None else None
    if graph is not None and graph_title is not None:  # "pastafarianism", py_trees' graph name
        graph.remove(graph_title)
    svg.set("id", "tree-svg")
    return ET.tostring(svg, encoding="unicode")
