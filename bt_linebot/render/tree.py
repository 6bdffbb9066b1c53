"""Pictures of a behaviour tree: text (py_trees' unicode/ascii trees) and graphs (py_trees' DOT, laid out
with pygraphviz, whose wheel bundles Graphviz, so SVG and PNG need no system package).

Both forms show each node's ports and what they are wired to (see :mod:`bt_linebot.render.ports`), and
can show a recorded status per node (a snapshot taken during a run): success, failure, running, or not
visited on that tick. The statuses are passed in, never read from the live tree, so a picture can be
drawn long after the tick it shows.

Node names: the XML parser prefixes each node's name with its parents' names
(``root.wall follow.turn right``) so that names are unique. Pictures show the short name (the part after
the parent's name) and keep the full name as the SVG tooltip.
"""

from __future__ import annotations

import html
import os
import re
import sys
import tempfile
import uuid
from collections.abc import Collection, Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any

import py_trees
from py_trees.common import Status

# The formats live in a light module (the command checks --format before importing py_trees); re-exported.
from bt_linebot.render.formats import FORMATS as FORMATS
from bt_linebot.render.formats import GRAPH_FORMATS as GRAPH_FORMATS
from bt_linebot.render.formats import TEXT_FORMATS as TEXT_FORMATS
from bt_linebot.render.formats import check_format as check_format
from bt_linebot.render.outline import short_name as short_name  # re-exported
from bt_linebot.render.ports import describe_ports


# Fill and font colours per recorded status. Running is blue (the branch the robot is in), not visited
# is a pale grey with grey text so the eye skips it.
STATUS_STYLE: dict[Status, tuple[str, str]] = {
    Status.SUCCESS: ("#8fd48f", "black"),
    Status.FAILURE: ("#f29a9a", "black"),
    Status.RUNNING: ("#8cbcf2", "black"),
    Status.INVALID: ("#ececec", "#8c8c8c"),
}
STATUS_WORDS: dict[Status, str] = {
    Status.SUCCESS: "success",
    Status.FAILURE: "failure",
    Status.RUNNING: "running",
    Status.INVALID: "not visited",
}

_FONT = "Helvetica"

_ANSI = re.compile(r"\x1b\[[0-9;]*m")


@dataclass(frozen=True)
class NodeInfo:
    """One node of a tree in pre-order (the order py_trees' text and DOT renderers emit them).

    Attributes:
        node: The behaviour.
        depth: 0 for the root.
        parent: Index of the parent in the pre-order list (-1 for the root).
        short_name: The name without the parent's prefix.
    """

    node: py_trees.behaviour.Behaviour
    depth: int
    parent: int
    short_name: str


def preorder(root: py_trees.behaviour.Behaviour) -> list[NodeInfo]:
    """List *root*'s nodes in pre-order with depth, parent index and short name."""
    out: list[NodeInfo] = []

    def walk(node: py_trees.behaviour.Behaviour, depth: int, parent: int) -> None:
        parent_name = out[parent].node.name if parent >= 0 else ""
        out.append(NodeInfo(node, depth, parent, short_name(node.name, parent_name)))
        index = len(out) - 1
        for child in node.children:
            walk(child, depth + 1, index)

    walk(root, 0, -1)
    return out


def ports_text(node: py_trees.behaviour.Behaviour) -> str:
    """The node's ports on one line (``kp = 19, base = 60 (default)``), empty when it has none."""
    return ", ".join(view.label() for view in describe_ports(node))


@contextmanager
def _presented(nodes: list[NodeInfo], statuses: Mapping[uuid.UUID, Status] | None) -> Iterator[None]:
    """Temporarily give each node its short name and, when given, its recorded status.

    py_trees' text renderer reads ``name``, ``status`` and ``feedback_message`` from the nodes
    themselves; setting them for the duration of one rendering (and restoring them whatever happens)
    lets it draw a state recorded earlier. The tree must not be ticked meanwhile (rendering happens
    after the run).
    """
    saved = [(info.node.name, info.node.status, info.node.feedback_message) for info in nodes]
    try:
        for info in nodes:
            info.node.name = info.short_name
            if statuses is not None:
                info.node.status = statuses.get(info.node.id, Status.INVALID)
                info.node.feedback_message = ""
        yield
    finally:
        for info, (name, status, feedback) in zip(nodes, saved, strict=True):
            info.node.name = name
            info.node.status = status
            info.node.feedback_message = feedback


def tree_text(
    root: py_trees.behaviour.Behaviour,
    *,
    ascii_only: bool = False,
    statuses: Mapping[uuid.UUID, Status] | None = None,
    show_ports: bool = True,
) -> str:
    """Render *root* as text with py_trees' ``unicode_tree`` (or ``ascii_tree``).

    Args:
        root: The tree.
        ascii_only: Use ASCII symbols only.
        statuses: Recorded status per node id; nodes missing from it (or INVALID) were not visited and
            are shown without a status. None shows the tree's structure only.
        show_ports: Append each node's ports to its line.

    Returns:
        One line per node, pre-order, ending with a newline.
    """
    nodes = preorder(root)
    visited: dict[uuid.UUID, Status] | None = None
    if statuses is not None:
        visited = {node_id: status for node_id, status in statuses.items() if status != Status.INVALID}
    with _presented(nodes, statuses):
        renderer = py_trees.display.ascii_tree if ascii_only else py_trees.display.unicode_tree
        text = renderer(root, visited=visited, previously_visited={})
    # The renderer marks the tip in bold with terminal escapes; files and pipes want plain text.
    lines = [_ANSI.sub("", line) for line in text.splitlines()]
    if len(lines) != len(nodes):  # pragma: no cover - py_trees emits one line per node
        raise RuntimeError("py_trees text tree does not have one line per node")
    if show_ports:
        separator = " : " if ascii_only else " · "
        for i, info in enumerate(nodes):
            ports = ports_text(info.node)
            if ports:
                if ascii_only:
                    ports = ports.replace("←", "<-").replace("→", "->")
                lines[i] += separator + ports
    return "\n".join(lines) + "\n"


def _html_label(title: str, extra_lines: list[str], ports: list[str], port_colour: str) -> str:
    """A Graphviz HTML label: the name in bold, the node's type (smaller, italic), then the ports."""
    parts = [f"<B>{html.escape(title)}</B>"]
    parts += [f'<FONT POINT-SIZE="8"><I>{html.escape(line)}</I></FONT>' for line in extra_lines if line]
    parts += [f'<FONT POINT-SIZE="8" COLOR="{port_colour}">{html.escape(p)}</FONT>' for p in ports]
    return "<" + "<BR/>".join(parts) + ">"


_fontconfig_started = False


@contextmanager
def _without_fontconfig_warnings() -> Iterator[None]:
    """Hide the warnings Graphviz's bundled fontconfig prints about a newer system configuration.

    The pygraphviz wheel bundles an older fontconfig; on machines whose ``/etc/fonts`` uses newer
    elements it prints ``Fontconfig warning: ... unknown element`` once, when it starts, on the
    process's stderr (C level, not Python's). Everything else written there meanwhile is passed on.
    Only the first drawing in a process starts fontconfig, so only that one is filtered.
    """
    global _fontconfig_started
    try:
        fd = sys.stderr.fileno()
    except (AttributeError, OSError, ValueError):  # stderr is not a real file (e.g. captured)
        fd = -1
    if _fontconfig_started or fd < 0:
        yield
        return
    _fontconfig_started = True
    sys.stderr.flush()
    saved = os.dup(fd)
    with tempfile.TemporaryFile() as capture:
        os.dup2(capture.fileno(), fd)
        try:
            yield
        finally:
            os.dup2(saved, fd)
            os.close(saved)
            capture.seek(0)
            for line in capture.read().decode("utf-8", "replace").splitlines(keepends=True):
                if not line.startswith("Fontconfig warning:"):
                    sys.stderr.write(line)
            sys.stderr.flush()


def kind_words(node: py_trees.behaviour.Behaviour) -> str:
    """What a composite or decorator does: ``fallback``, ``sequence, memory``, ``parallel: SuccessOnOne``."""
    if isinstance(node, py_trees.composites.Parallel):
        return f"parallel: {type(node.policy).__name__}"
    if isinstance(node, py_trees.composites.Selector):
        return "fallback, memory" if node.memory else "fallback"
    if isinstance(node, py_trees.composites.Sequence):
        return "sequence, memory" if node.memory else "sequence"
    if isinstance(node, py_trees.decorators.Decorator):
        return f"decorator: {type(node).__name__}"
    return type(node).__name__


class TreeGraph:
    """A tree's graph as built by ``py_trees.display.dot_tree``, decorated with names, ports and statuses.

    py_trees supplies the graph, its edges and the node shapes and colours by kind (octagon =
    selector/fallback, box = sequence, parallelogram = parallel, ellipse = leaf or decorator) and the
    memory/policy prefixes; this adds the short names and the ports and, for a snapshot, colours by
    status and a bold outline on the active branch. The layout is computed once: redrawing with other
    statuses (one SVG per snapshot of a run) reuses it, which is what makes hundreds of snapshots cheap.

    Args:
        root: The tree.
        show_ports: Add each node's ports to its box.
    """

    def __init__(self, root: py_trees.behaviour.Behaviour, *, show_ports: bool = True) -> None:
        self.nodes = preorder(root)
        # DOT node names come from behaviour names, and pydot treats ':' in a name as a port
        # separator; naming the nodes n0, n1, ... for the duration of dot_tree keeps any name safe.
        self.ids = [f"n{i}" for i in range(len(self.nodes))]
        saved = [info.node.name for info in self.nodes]
        try:
            for info, node_id in zip(self.nodes, self.ids, strict=True):
                info.node.name = node_id
            self._graph = py_trees.display.dot_tree(root)
        finally:
            for info, name in zip(self.nodes, saved, strict=True):
                info.node.name = name
        by_name = {node.get_name().strip('"'): node for node in self._graph.get_nodes()}
        self._dot_nodes = [by_name[node_id] for node_id in self.ids]
        # An endpoint may be typed int, float or a subgraph's dict in pydot; here it is always a name.
        self._edges = [
            (int(str(e.get_source()).strip('"')[1:]), int(str(e.get_destination()).strip('"')[1:]), e)
            for e in self._graph.get_edges()
        ]
        self._heading: list[str] = []
        self._extra: list[list[str]] = []
        self._base_style: list[tuple[str, str]] = []
        self._ports: list[list[str]] = []
        for info, dot_node in zip(self.nodes, self._dot_nodes, strict=True):
            # py_trees marks memory and synchronisation with symbols (Ⓜ, ⚡) that common fonts lack,
            # and a parallel's policy on a second line: say the same in words instead.
            self._heading.append(info.short_name)
            # Under the instance name, what the node is: its type (the XML tag) or the composite's kind.
            self._extra.append([kind_words(info.node)])
            self._base_style.append(
                (str(dot_node.get("fillcolor") or "gray"), str(dot_node.get("fontcolor") or "black"))
            )
            self._ports.append([view.label() for view in describe_ports(info.node)] if show_ports else [])
            dot_node.set("fontsize", "10")
        self._laid_out: Any = None  # a pygraphviz.AGraph, imported when first drawn

    def _attributes(
        self, statuses: Mapping[uuid.UUID, Status] | None, active: Collection[uuid.UUID], title: str | None
    ) -> tuple[list[dict[str, str]], list[dict[str, str]], dict[str, str]]:
        """Per-node, per-edge and graph attributes for one picture."""
        active_ids = set(active)
        node_attrs: list[dict[str, str]] = []
        for i, info in enumerate(self.nodes):
            fill, font = self._base_style[i]
            port_colour = "#303030"
            tooltip = info.node.name
            penwidth = "1"
            if statuses is not None:
                status = statuses.get(info.node.id, Status.INVALID)
                fill, font = STATUS_STYLE[status]
                port_colour = font
                tooltip = f"{info.node.name}: {STATUS_WORDS[status]}"
                penwidth = "2.5" if info.node.id in active_ids else "1"
            node_attrs.append(
                {
                    "fillcolor": fill,
                    "fontcolor": font,
                    "tooltip": tooltip,
                    "penwidth": penwidth,
                    "label": _html_label(self._heading[i], self._extra[i], self._ports[i], port_colour),
                }
            )
        edge_attrs: list[dict[str, str]] = []
        for _, target, _ in self._edges:
            attrs = {"color": "black", "penwidth": "1"}
            if statuses is not None:
                node_id = self.nodes[target].node.id
                visited = statuses.get(node_id, Status.INVALID) != Status.INVALID
                attrs = {
                    "color": "black" if visited else "#b4b4b4",
                    "penwidth": "2.5" if node_id in active_ids else "1",
                }
            edge_attrs.append(attrs)
        graph_attrs = {"label": title or "", "labelloc": "b", "fontsize": "11", "fontname": _FONT}
        return node_attrs, edge_attrs, graph_attrs

    def dot(
        self,
        statuses: Mapping[uuid.UUID, Status] | None = None,
        active: Collection[uuid.UUID] = (),
        title: str | None = None,
    ) -> str:
        """DOT source for the tree.

        Args:
            statuses: Recorded status per node id (see :func:`tree_text`); None draws the structure only.
            active: Ids of the nodes on the active branch (root to tip), drawn with a bold outline.
            title: A caption under the graph (e.g. sim time and active leaf).
        """
        node_attrs, edge_attrs, graph_attrs = self._attributes(statuses, active, title)
        for dot_node, attrs in zip(self._dot_nodes, node_attrs, strict=True):
            for key, value in attrs.items():
                dot_node.set(key, value)
        for (_, _, edge), attrs in zip(self._edges, edge_attrs, strict=True):
            for key, value in attrs.items():
                edge.set(key, value)
        for key, value in graph_attrs.items():
            if value:
                self._graph.set(key, f'"{value}"' if key == "label" else value)
        # py_trees sets Times as the graph-wide default font; a sans font reads better in small boxes.
        return str(self._graph.to_string()).replace('fontname="times-roman"', f'fontname="{_FONT}"')

    def draw(
        self,
        fmt: str,
        statuses: Mapping[uuid.UUID, Status] | None = None,
        active: Collection[uuid.UUID] = (),
        title: str | None = None,
    ) -> bytes:
        """Draw the tree as ``"svg"`` or ``"png"``, laying it out on the first call only."""
        if self._laid_out is None:
            import pygraphviz  # bundles Graphviz: only for DOT layout, SVG and PNG

            self._laid_out = pygraphviz.AGraph(string=self.dot(statuses, active, title))
            with _without_fontconfig_warnings():
                self._laid_out.layout(prog="dot")
        else:
            node_attrs, edge_attrs, graph_attrs = self._attributes(statuses, active, title)
            graph = self._laid_out
            for node_id, attrs in zip(self.ids, node_attrs, strict=True):
                graph.get_node(node_id).attr.update(attrs)
            for (source, target, _), attrs in zip(self._edges, edge_attrs, strict=True):
                graph.get_edge(self.ids[source], self.ids[target]).attr.update(attrs)
            graph.graph_attr.update(graph_attrs)
        with _without_fontconfig_warnings():
            data = self._laid_out.draw(format=fmt)
        assert isinstance(data, bytes)
        return data


def render_tree(root: py_trees.behaviour.Behaviour, fmt: str) -> bytes:
    """Render *root* in *fmt* (one of :data:`FORMATS`) as the bytes of the output file.

    Text and DOT are UTF-8 text; SVG and PNG come from Graphviz.
    """
    fmt = check_format(fmt)
    if fmt in TEXT_FORMATS:
        return tree_text(root, ascii_only=fmt == "ascii").encode("utf-8")
    graph = TreeGraph(root)
    if fmt == "dot":
        return graph.dot().encode("utf-8")
    return graph.draw(fmt)
