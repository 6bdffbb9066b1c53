"""The rules of a tree file: check a parsed document completely, and describe every node once.

py_trees would pass an attribute that is not a port on silently (so ``kpp="25"`` would leave ``kp``
at its default) and its errors carry no line numbers; BehaviorTree.CPP stops at the first problem.
:class:`Rules` walks the whole document instead, every ``<SubTree>`` expanded, and collects every
problem as a located :class:`~bt_linebot.errors.Diagnostic`. What it produces, a :class:`NodeSpec`
per node in BT.CPP's order (a ``SubTree`` is a node, its body follows it), is all the builder, the
exporter and the ``.btlog`` writer need: the file is never read again.

A value is a constant or a ``{key}``. Keys resolve through the ``<SubTree>`` remappings to a
constant or to a *port of the main tree* (a mission input: BT.CPP declares them as the ports of
the main tree's ``<SubTree>`` model in ``<TreeNodesModel>``; older files wrote them as attributes of
the main ``<BehaviorTree>``, which still works). Such a value is checked here with the port's
default and again when :meth:`~bt_linebot.agent.tree_file.TreeFile.build` is given the input.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from bt_linebot.agent import vocabulary as vocab
from bt_linebot.agent.control_attributes import control_attribute, parallel_success_count
from bt_linebot.agent.node_names import naming_problems
from bt_linebot.agent.port_values import KEY, convert, type_name
from bt_linebot.agent.tree_spec import MainPort, NodeSpec, Ref, keys_used, subtree_model_ports
from bt_linebot.agent.xml_reader import MAX_DEPTH, Document
from bt_linebot.errors import Diagnostic
from bt_linebot.textio import did_you_mean

if TYPE_CHECKING:
    from typing import TypeAlias

    from bt_linebot.agent.node_models import NodeModel
    from bt_linebot.agent.node_registry import NodeRegistry

    Nodes: TypeAlias = NodeRegistry | Mapping[str, NodeModel]  # the node classes, or their models

MAX_NODES = 2_000
"""Most nodes a tree may have once subtrees are expanded (each use of a subtree copies it)."""

ROOT_ATTRIBUTES = ("BTCPP_format", "main_tree_to_execute")


class Rules:
    """Check a document; :attr:`diagnostics` holds every problem, :attr:`root` the main tree's nodes."""

    def __init__(self, document: Document, registry: Nodes) -> None:
        self.doc = document
        self.registry = registry
        self.diagnostics: list[Diagnostic] = list(document.problems)
        self.trees: dict[str, ET.Element] = {}
        self.models: list[ET.Element] = []
        self.main_id: str | None = None
        self.main_ports: dict[str, MainPort] = {}
        self.root: NodeSpec | None = None
        self.known_tags = sorted({*registry, *vocab.known_tags(), "SubTree"})
        self.nodes = 0
        self.too_many = False

    def error(self, element: ET.Element | None, message: str) -> None:
        self.diagnostics.append(self.doc.diagnostic(element, message))

    # ---------------------------------------------------------------- the document
    def check(self) -> None:
        """Check everything (fills :attr:`diagnostics`, :attr:`main_id`, :attr:`main_ports`, :attr:`root`)."""
        root = self.doc.root
        if root.tag != "root":
            self.error(root, f'the document element must be <root BTCPP_format="4">, not <{root.tag}>')
            return
        for attribute in root.attrib:
            if attribute not in ROOT_ATTRIBUTES:
                self.error(
                    root,
                    f"unknown attribute '{attribute}' on <root>" + did_you_mean(attribute, ROOT_ATTRIBUTES),
                )
        version = root.attrib.get("BTCPP_format")
        if version is None:
            self.error(root, '<root> needs BTCPP_format="4" (the BehaviorTree.CPP v4 format)')
        elif version != "4":
            self.error(root, f'BTCPP_format="{version}" is not supported; this loader reads format 4')
        for child in root:
            if child.tag == "TreeNodesModel":
                self.models.append(child)
            elif child.tag != "BehaviorTree":
                self.error(
                    child,
                    vocab.UNSUPPORTED.get(child.tag.lower())
                    or f"unexpected <{child.tag}> in <root>: expected <BehaviorTree ID=...>"
                    + did_you_mean(child.tag, ["BehaviorTree", "TreeNodesModel"]),
                )
            elif not child.attrib.get("ID"):
                self.error(child, "<BehaviorTree> needs an ID attribute")
            elif child.attrib["ID"] in self.trees:
                self.error(child, f'a <BehaviorTree ID="{child.attrib["ID"]}"> is defined twice')
            else:
                self.trees[child.attrib["ID"]] = child
        if len(self.models) > 1:
            self.error(self.models[1], "only one <TreeNodesModel> is allowed (BehaviorTree.CPP reads one)")
        if not self.trees:
            self.error(root, "no <BehaviorTree ID=...> in the file")
            return
        main_id = root.attrib.get("main_tree_to_execute")
        if main_id is None:
            if len(self.trees) != 1:
                self.error(
                    root,
                    '<root> needs main_tree_to_execute="ID" when the file has several trees '
                    f"({', '.join(sorted(self.trees))})",
                )
                return
            main_id = next(iter(self.trees))
        elif main_id not in self.trees:
            self.error(
                root,
                f'main_tree_to_execute="{main_id}" names no <BehaviorTree>'
                + did_you_mean(main_id, self.trees),
            )
            return
        self.main_id = main_id
        main = self.trees[main_id]
        self.main_ports = subtree_model_ports(self.models, main_id)
        for attribute, value in main.attrib.items():  # the older spelling: ports as attributes
            if attribute not in ("ID", *vocab.METADATA):
                self.main_ports.setdefault(attribute, MainPort(attribute, value))
        scope = {name: Ref(f"{{{name}}}", port.default, name) for name, port in self.main_ports.items()}
        self.root = self._tree(main, scope, (main_id,), 0)

    def _tree(
        self, tree: ET.Element, scope: dict[str, Ref], stack: tuple[str, ...], depth: int
    ) -> NodeSpec | None:
        children = list(tree)
        if len(children) != 1:
            self.error(
                tree,
                f'<BehaviorTree ID="{tree.attrib.get("ID")}"> must hold exactly one root node, '
                f"found {len(children)}",
            )
        specs = [self._node(child, scope, stack, depth + 1) for child in children]
        return specs[0] if specs else None

    # ---------------------------------------------------------------- values
    def _resolve(self, element: ET.Element, attribute: str, raw: str, scope: Mapping[str, Ref]) -> Ref | None:
        """The value an attribute gives; None (reported) when it is malformed or nothing defines it."""
        if ("{" in raw or "}" in raw) and KEY.match(raw) is None:
            self.error(element, f'{attribute}="{raw}" is a malformed key reference: write {{name}}')
            return None
        match = KEY.match(raw)
        if match is None:
            return Ref(raw, raw)
        found = scope.get(match.group(1))
        return None if found is None else Ref(raw, found.text, found.input)

    def convert(self, spec: NodeSpec, attribute: str, ref: Ref, data_type: Any) -> Any:
        """The converted value of a leaf port (None, reported, when it cannot be)."""
        assert ref.text is not None
        value, problem = convert(ref.text, data_type)
        if problem is not None:
            shown = f"'{ref.text}'" if ref.raw == ref.text else f"'{ref.text}' (from {ref.raw})"
            self.error(spec.element, f"port '{attribute}' of <{spec.tag}> {problem}, got {shown}")
        return value

    # ---------------------------------------------------------------- nodes
    def _node(
        self, element: ET.Element, scope: dict[str, Ref], stack: tuple[str, ...], depth: int
    ) -> NodeSpec | None:
        if self.too_many:
            return None
        self.nodes += 1
        if self.nodes > MAX_NODES:
            self.too_many = True
            self.error(
                element,
                f"the tree has more than {MAX_NODES} nodes once its subtrees are expanded "
                "(each <SubTree> use copies its tree)",
            )
            return None
        if depth > MAX_DEPTH:
            self.error(
                element,
                f"<{element.tag}> is nested deeper than {MAX_DEPTH} levels once subtrees are "
                f"expanded ({' -> '.join(stack)})",
            )
            return None
        self._check_common(element)
        tag = element.tag
        found = vocab.lookup(tag) or next(
            (vocab.lookup(k) for k in vocab.KINDS if k.lower() == tag.lower()), None
        )
        spec: NodeSpec | None = None
        if tag in self.registry:
            spec = self._leaf(element, scope)
        elif tag == "SubTree":
            spec = self._subtree(element, scope, stack, depth)
        elif found is not None:
            spec = self._kind(element, found[0], found[1], scope, stack, depth)
        elif tag.lower() in vocab.UNSUPPORTED:
            self.error(element, vocab.UNSUPPORTED[tag.lower()])
        else:
            self.error(element, f"unknown node <{tag}>" + did_you_mean(tag, self.known_tags))
        return spec

    def _check_common(self, element: ET.Element) -> None:
        for problem in naming_problems(element.attrib):
            self.error(element, problem)
        for attribute in element.attrib:
            if attribute in vocab.UNSUPPORTED_ATTRIBUTES:
                self.error(
                    element,
                    f"{attribute} (a BehaviorTree.CPP script condition) is not supported: "
                    "this project has no script language (guard with a behaviour node instead)",
                )
        seen: dict[str, ET.Element] = {}
        for child in element:
            child_name = child.attrib.get("name")
            if child_name and child_name in seen:
                self.error(
                    child, f"two children of one node are both named '{child_name}'; names must differ"
                )
            if child_name:
                seen[child_name] = child

    def _skip(self, attribute: str) -> bool:
        return attribute == "name" or attribute in vocab.METADATA or attribute in vocab.UNSUPPORTED_ATTRIBUTES

    def _leaf(self, element: ET.Element, scope: Mapping[str, Ref]) -> NodeSpec:
        cls = self.registry[element.tag]
        spec = NodeSpec(element, element.tag, element.attrib.get("name"), cls=cls)
        ports, outputs = cls.input_ports(), cls.output_ports()
        if len(element):
            self.error(element, f"<{element.tag}> is a leaf and cannot have child nodes")
        values: dict[str, Any] = {}
        for attribute, raw in element.attrib.items():
            if self._skip(attribute):
                continue
            if attribute not in ports and attribute not in outputs:
                known = sorted([*ports, *outputs])
                self.error(
                    element,
                    f"<{element.tag}> has no port '{attribute}'"
                    + (
                        did_you_mean(attribute, known)
                        or (f" (its ports: {', '.join(known)})" if known else " (it has no ports)")
                    ),
                )
                continue
            ref = self._resolve(element, attribute, raw, scope)
            if attribute in outputs:
                continue
            if ref is None:
                if KEY.match(raw):
                    self.error(
                        element,
                        f"port '{attribute}' of <{element.tag}> refers to {raw}, which nothing "
                        "defines (declare it as a port of the enclosing tree or pass it from the <SubTree>)",
                    )
                continue
            spec.refs[attribute] = ref
            if ref.text is not None:
                value = self.convert(spec, attribute, ref, ports[attribute].data_type)
                if value is not None:
                    values[attribute] = value
        for port_name, info in ports.items():
            if info.required and not info.has_default and port_name not in element.attrib:
                self.error(
                    element, f"<{element.tag}> needs its port '{port_name}' ({type_name(info.data_type)})"
                )
        spec.values = values
        for problem in cls.check_ports(values):
            self.error(element, f"<{element.tag}>: {problem}")
        return spec

    def _kind(
        self,
        element: ET.Element,
        kind: vocab.Kind,
        renames: dict[str, str],
        scope: dict[str, Ref],
        stack: tuple[str, ...],
        depth: int,
    ) -> NodeSpec:
        spec = NodeSpec(element, kind.tag, element.attrib.get("name"), kind=kind)
        for attribute, raw in element.attrib.items():
            if self._skip(attribute):
                continue
            canonical = renames.get(attribute, attribute)
            if canonical not in kind.attrs:
                allowed = sorted(kind.attrs)
                self.error(
                    element,
                    f"<{element.tag}> has no attribute '{attribute}'"
                    + (
                        did_you_mean(attribute, allowed)
                        or (f" (it takes: {', '.join(allowed)})" if allowed else " (it takes none)")
                    ),
                )
                continue
            ref = self._resolve(element, attribute, raw, scope)
            if ref is None or ref.text is None:
                if ref is None and KEY.match(raw) or ref is not None:
                    self.error(element, f"{attribute}={raw} refers to a key nothing defines")
                continue
            value = self.attribute(element, kind.attrs[canonical], attribute, ref.text)
            if value is not None:
                spec.values[canonical] = value
                spec.refs[canonical] = ref
        for name, attr in kind.attrs.items():
            if attr.default is None and name not in spec.values and name != "policy":
                if not any(renames.get(a, a) == name for a in element.attrib):
                    self.error(element, f"<{element.tag}> needs the attribute '{name}'")
            elif name not in spec.values and attr.default is not None:
                spec.values[name] = attr.default
        children = list(element)
        if kind.category == "Decorator" and len(children) != 1:
            self.error(
                element, f"the decorator <{element.tag}> needs exactly one child node, found {len(children)}"
            )
        elif kind.category == "Control" and not children:
            self.error(element, f"<{element.tag}> needs at least one child node")
        elif kind.category == "Action" and children:
            self.error(element, f"<{element.tag}> is a leaf and cannot have child nodes")
        if kind.tag == "Parallel":
            self._parallel(element, spec, len(children))
        for child in children:
            child_spec = self._node(child, scope, stack, depth + 1)
            if child_spec is not None:
                spec.children.append(child_spec)
        return spec

    def attribute(self, element: ET.Element, attr: vocab.Attr, written: str, text: str) -> Any:
        """The converted value of a control's or decorator's attribute (None, reported, when it cannot be)."""
        return control_attribute(element, attr, written, text, self.error)

    def _parallel(self, element: ET.Element, spec: NodeSpec, children: int) -> None:
        parallel_success_count(element, spec, children, self.error)

    def _subtree(
        self, element: ET.Element, scope: dict[str, Ref], stack: tuple[str, ...], depth: int
    ) -> NodeSpec | None:
        subtree_id = element.attrib.get("ID")
        spec = NodeSpec(element, "SubTree", element.attrib.get("name"), subtree_id=subtree_id)
        if len(element):
            self.error(element, "<SubTree> cannot have child nodes: its body is its <BehaviorTree>")
        if not subtree_id:
            self.error(element, "<SubTree> needs an ID attribute naming a <BehaviorTree>")
            return None
        if subtree_id not in self.trees:
            self.error(
                element,
                f'<SubTree ID="{subtree_id}"> names no <BehaviorTree>' + did_you_mean(subtree_id, self.trees),
            )
            return None
        if subtree_id in stack:
            self.error(
                element, f'<SubTree ID="{subtree_id}"> includes itself ({" -> ".join((*stack, subtree_id))})'
            )
            return None
        body = self.trees[subtree_id]
        model = subtree_model_ports(self.models, subtree_id)
        declared = (
            {k for k in body.attrib if k != "ID" and k not in vocab.METADATA} | set(model) | keys_used(body)
        )
        inner: dict[str, Ref] = {}
        autoremap = element.attrib.get("_autoremap", "false").lower()
        if autoremap not in ("true", "false"):
            self.error(element, f'_autoremap="{element.attrib["_autoremap"]}" must be "true" or "false"')
        if autoremap == "true":
            inner.update({k: v for k, v in scope.items() if k in declared})
        for name, port in model.items():
            if port.default is not None and name not in inner:
                inner[name] = Ref(port.default, port.default)
        for attribute, raw in body.attrib.items():
            if attribute != "ID" and attribute not in vocab.METADATA and attribute not in inner:
                ref = self._resolve(body, attribute, raw, scope)
                if ref is not None:
                    inner[attribute] = ref
        for attribute, raw in element.attrib.items():
            if attribute in ("ID", "name", "_autoremap") or self._skip(attribute):
                continue
            if attribute not in declared:
                self.error(
                    element,
                    f"<SubTree ID=\"{subtree_id}\"> has no port '{attribute}'"
                    + (
                        did_you_mean(attribute, sorted(declared))
                        or (f" (its ports: {', '.join(sorted(declared))})" if declared else "")
                    ),
                )
                continue
            ref = self._resolve(element, attribute, raw, scope)
            if ref is not None:
                inner[attribute] = ref
                spec.refs[attribute] = ref
        body_spec = self._tree(body, inner, (*stack, subtree_id), depth)
        if body_spec is not None:
            spec.children.append(body_spec)
        return spec
