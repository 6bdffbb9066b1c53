"""Build py_trees behaviours from checked node descriptions (:class:`~bt_linebot.agent.tree_rules.NodeSpec`).

Names follow py_trees' XML parser: a node's name is prefixed with the names its named ancestors
and subtree instances were given, joined with ``.`` (``wall follow.go round the obstacle``), so
that names are unique; an unnamed node is called by its tag, as BehaviorTree.CPP does. A
``SubTree`` is not a py_trees node: its body's root takes its place. A behaviour's ports are set up
the way py_trees' parser sets up constants (``setup_ports`` with a constant key per port), so
``get_input`` works in user nodes as in py_trees.
"""

from __future__ import annotations

from py_trees.behaviour import Behaviour
from py_trees.ports import CONST_PREFIX, DOT_REPLACEMENT
from py_trees.ports_utils import NOOP_LOGGER

from bt_linebot.agent.tree_spec import NodeSpec, joined_name
from bt_linebot.agent.xml_reader import Document
from bt_linebot.errors import TreeError


def build_node(
    spec: NodeSpec, texts: dict[int, dict[str, str]], document: Document, prefix: str = ""
) -> Behaviour:
    """The py_trees behaviour for ``spec`` and everything below it.

    Args:
        spec: The node.
        texts: Per node (``id(spec)``), what mission inputs give: port texts of a behaviour, converted
            attribute values of a control or decorator.
        document: The parsed file, for located messages.
        prefix: The names of the named ancestors, joined with ``.``.

    Raises:
        TreeError: A node's constructor raised (located at the node).
    """
    own = spec.name or spec.tag
    name = joined_name(prefix, own)
    try:
        if spec.tag == "SubTree":
            return build_node(
                spec.children[0], texts, document, joined_name(prefix, spec.name or spec.subtree_id or "")
            )
        inner = joined_name(prefix, spec.name) if spec.name else prefix
        children = [build_node(child, texts, document, inner) for child in spec.children]
        given = texts.get(id(spec), {})
        if spec.kind is not None:
            return spec.kind.make(name, {**spec.values, **given}, children)
        assert isinstance(spec.cls, type), "building needs the node classes, not their models"
        node = spec.cls(name=name)
        remaps = {}
        for port, ref in spec.refs.items():
            text = given.get(port, ref.text)
            if text is not None:
                remaps[port] = CONST_PREFIX + text.replace(".", DOT_REPLACEMENT)
        node.setup_ports(
            port_remappings=remaps, logger=NOOP_LOGGER
        )  # py_trees' debug lines cost 1/5 of a build
        return node
    except TreeError:
        raise
    except Exception as error:  # noqa: BLE001 - a node's own code: whatever it raises is located at it
        raise TreeError.single(
            document.source,
            *document.where(spec.element),
            f"<{spec.tag}> could not be built: {type(error).__name__}: {error}",
        ) from None
