"""Trees and node palettes in BehaviorTree.CPP's own XML, as Groot2 opens them.

* :func:`models_xml`: a ``<TreeNodesModel>`` of every registered behaviour (``Action`` /
  ``Condition``, each port with its C++ type, default and description), of every control and
  decorator a tree may use (``Control`` / ``Decorator``: BT.CPP's built-in ones this project
  supports, and the py_trees decorators BT.CPP lacks), and of the subtrees of the given trees
  (their ports) — the palette Groot2's "Import Models" reads.
* :func:`canonical_xml`: a tree in canonical BT.CPP form: BT.CPP's tags and attributes (synonyms
  translated: ``Sequence memory="false"`` is written ``ReactiveSequence``), the main tree's ports
  in its ``<SubTree>`` model, and the palette embedded.
* :func:`instance_xml`: what BT.CPP's ``WriteTreeToXML(tree, true, true)`` writes for a built tree
  (one ``<BehaviorTree>`` per subtree instance, ``_uid`` and ``_fullpath`` on every node), the
  header of a ``.btlog``.

All are generated from the registry the loader checks trees against, so the palette and the
loader cannot disagree.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from collections.abc import Iterable

from bt_linebot.agent import vocabulary as vocab
from bt_linebot.agent.node_registry import NodeRegistry
from bt_linebot.agent.port_values import KEY, btcpp_type
from bt_linebot.agent.tree_file import TreeFile
from bt_linebot.agent.tree_spec import MainPort, NodeSpec, subtree_model_ports

_INDENT = "    "  # BT.CPP's (tinyxml2) indentation
_EMPTY_TAG = re.compile(r"(<[^<>]*?) />")


def _text(root: ET.Element) -> str:
    ET.indent(root, space=_INDENT)
    text = ET.tostring(root, encoding="unicode", short_empty_elements=True)
    return _EMPTY_TAG.sub(r"\1/>", text) + "\n"  # tinyxml2 writes <X/>, ElementTree <X />


def _port(
    parent: ET.Element, name: str, data_type: str | None, default: str | None, description: str
) -> None:
    attrs = {"name": name}
    if data_type:
        attrs["type"] = data_type
    if default is not None:
        attrs["default"] = default
    element = ET.SubElement(parent, "input_port", attrs)
    if description:
        element.text = description


def _node_models(parent: ET.Element, registry: NodeRegistry) -> None:
    for tag in sorted(registry):
        cls = registry[tag]
        model = ET.SubElement(parent, getattr(cls, "NODE_TYPE", "Action"), {"ID": tag})
        for name, info in cls.input_ports().items():
            default = vocab.format_value(info.default_value) if info.has_default else None
            _port(model, name, btcpp_type(info.data_type), default, info.description)
    # The controls and decorators a tree may use, BT.CPP's built-in ones included (as its FileLogger2
    # writes them): the palette shows what this project supports, and only that.
    for tag, kind in sorted(vocab.KINDS.items()):
        model = ET.SubElement(parent, kind.category, {"ID": tag})
        for attr in kind.attrs.values():
            if attr.name in ("memory", "policy"):  # py_trees spellings, not BT.CPP ports
                continue
            default = None if attr.default is None else vocab.format_value(attr.default)
            _port(model, attr.name, btcpp_type(attr.data_type), default, attr.description)


def _subtree_ports(tree: TreeFile) -> dict[str, dict[str, MainPort]]:
    """The ports of every subtree reachable from the main tree (the main tree's first)."""
    ports: dict[str, dict[str, MainPort]] = {tree.main_id: dict(tree.ports)}
    types: dict[tuple[str, str], str] = {}
    descriptions: dict[tuple[str, str], str] = {}

    def walk(spec: NodeSpec, owner: str) -> None:
        if spec.tag == "SubTree" and spec.subtree_id:
            owner = spec.subtree_id
            ports.setdefault(owner, {})
        if spec.cls is not None:
            for attribute, ref in spec.refs.items():
                match = KEY.match(ref.raw)
                if match:
                    info = spec.cls.input_ports()[attribute]
                    types.setdefault((owner, match.group(1)), btcpp_type(info.data_type))
                    descriptions.setdefault((owner, match.group(1)), info.description)
        for child in spec.children:
            walk(child, owner)

    walk(tree.root, tree.main_id)
    for owner in ports:
        body = tree.trees[owner]
        declared = subtree_model_ports(tree.models, owner)
        for name, value in body.attrib.items():
            if name != "ID" and name not in vocab.METADATA:
                declared.setdefault(name, MainPort(name, value))
        if owner == tree.main_id:
            declared.update(tree.ports)
        for name, port in declared.items():
            ports[owner][name] = MainPort(
                name,
                port.default,
                port.description or descriptions.get((owner, name), ""),
                port.type_name or types.get((owner, name)),
            )
    return ports


def models_xml(registry: NodeRegistry, trees: Iterable[TreeFile] = ()) -> str:
    """``<root BTCPP_format="4"><TreeNodesModel>...`` for every node, and the subtrees of ``trees``."""
    root = ET.Element("root", {"BTCPP_format": "4"})
    _models(root, registry, trees)
    return _text(root)


def _classes(tree: TreeFile) -> NodeRegistry:
    """The node classes the tree was checked against (the palette needs them, not their models)."""
    if not isinstance(tree.registry, NodeRegistry):
        raise TypeError("exporting needs the tree read with the node classes (TreeFile.read(path))")
    return tree.registry


def _models(root: ET.Element, registry: NodeRegistry, trees: Iterable[TreeFile]) -> None:
    model_root = ET.SubElement(root, "TreeNodesModel")
    _node_models(model_root, registry)
    for tree in trees:
        for subtree_id, ports in _subtree_ports(tree).items():
            model = ET.SubElement(model_root, "SubTree", {"ID": subtree_id})
            for port in ports.values():
                _port(model, port.name, port.type_name, port.default, port.description)


def _canonical_attributes(spec: NodeSpec) -> dict[str, str]:
    """The attributes of a node as BT.CPP spells them (values as written, ``{key}`` references kept)."""
    attrs: dict[str, str] = {}
    if spec.tag == "SubTree":
        attrs["ID"] = spec.subtree_id or ""
    if spec.name:
        attrs["name"] = spec.name
    if "_description" in spec.element.attrib:
        attrs["_description"] = spec.element.attrib["_description"]
    if spec.kind is not None:
        _, texts = vocab.attribute_texts(spec.kind, spec.values)
        texts.update({a: r.raw for a, r in spec.refs.items() if KEY.match(r.raw) and a in texts})
        attrs.update(texts)
    else:
        attrs.update({a: r.raw for a, r in spec.refs.items()})
        if spec.tag == "SubTree" and spec.element.attrib.get("_autoremap"):
            attrs["_autoremap"] = spec.element.attrib["_autoremap"].lower()
    return attrs


def _canonical_tag(spec: NodeSpec) -> str:
    return vocab.attribute_texts(spec.kind, spec.values)[0] if spec.kind is not None else spec.tag


def canonical_xml(tree: TreeFile, registry: NodeRegistry | None = None) -> str:
    """The tree in canonical BehaviorTree.CPP form, with its palette and subtree models embedded."""
    root = ET.Element("root", {"BTCPP_format": "4", "main_tree_to_execute": tree.main_id})
    written: set[str] = set()

    def element(spec: NodeSpec, parent: ET.Element) -> None:
        node = ET.SubElement(parent, _canonical_tag(spec), _canonical_attributes(spec))
        if spec.tag == "SubTree":
            body(spec.subtree_id or "", spec.children[0])
            return
        for child in spec.children:
            element(child, node)

    def body(tree_id: str, spec: NodeSpec) -> None:
        if tree_id in written:
            return
        written.add(tree_id)
        element(spec, ET.SubElement(root, "BehaviorTree", {"ID": tree_id}))

    body(tree.main_id, tree.root)
    order = {
        element.attrib["ID"]: index
        for index, element in enumerate(tree.document.root)
        if element.tag == "BehaviorTree"
    }
    root[:] = sorted(root, key=lambda e: order.get(e.attrib.get("ID", ""), 0))
    _models(root, registry or _classes(tree), [tree])
    return _text(root)


def instance_xml(tree: TreeFile, registry: NodeRegistry | None = None) -> str:
    """What BT.CPP's ``WriteTreeToXML(tree, add_metadata=true, add_builtin_models=true)`` writes."""
    root = ET.Element("root", {"BTCPP_format": "4"})

    def element(spec: NodeSpec, parent: ET.Element) -> None:
        if spec.tag == "SubTree":
            attrs = {"ID": spec.subtree_id or "", "_fullpath": spec.path, "_uid": str(spec.uid)}
            attrs.update({a: r.raw for a, r in spec.refs.items()})
            ET.SubElement(parent, "SubTree", attrs)
            return
        attrs = {"name": spec.name or _canonical_tag(spec), "_uid": str(spec.uid)}
        ports = {k: v for k, v in _canonical_attributes(spec).items() if k not in ("name", "_description")}
        if spec.kind is not None and spec.kind.btcpp:  # BT.CPP lists a built-in's every port, defaults too
            ports = {
                name: ports.get(name, vocab.format_value(spec.values[name]))
                for name in sorted(spec.kind.attrs)
                if name not in ("memory", "policy") and name in spec.values
            }
        attrs.update(ports)
        node = ET.SubElement(parent, _canonical_tag(spec), attrs)
        for child in spec.children:
            element(child, node)

    # BT.CPP lists the main tree, then each subtree instance in the order it was created (pre-order).
    instances = [(tree.main_id, "", tree.root)] + [
        (s.subtree_id or "", s.path, s.children[0]) for s in tree.nodes() if s.tag == "SubTree"
    ]
    for tree_id, path, spec in instances:
        element(spec, ET.SubElement(root, "BehaviorTree", {"ID": tree_id, "_fullpath": path}))
    _models(root, registry or _classes(tree), [tree])
    return _text(root)
