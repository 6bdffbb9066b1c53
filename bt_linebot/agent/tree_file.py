"""A tree file, read and checked once: its main tree's ports, its nodes, and ``build(inputs)``.

:class:`TreeFile` is what every command works from: ``run`` builds the tree with the challenge's
mission inputs (only those the tree's main ports declare), ``tree`` draws it, ``tree --format
btcpp`` exports it, ``run --btlog`` writes its nodes with their ``_uid``. The file is read, parsed
and checked once (:mod:`~bt_linebot.agent.xml_reader`, :mod:`~bt_linebot.agent.tree_rules`) and
built from that (:mod:`~bt_linebot.agent.tree_builder`), never parsed again.

Checked against the built-in nodes' models (:func:`~bt_linebot.agent.node_models.builtin_models`)
rather than their classes, a file gets the same diagnostics without importing py_trees or any node:
:meth:`TreeFile.check` then says everything :meth:`TreeFile.build` would, and ``bt-linebot tree``
draws the text form from that (:mod:`bt_linebot.render.outline`).
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

from bt_linebot.agent.tree_rules import Rules
from bt_linebot.agent.tree_spec import MainPort, NodeSpec, Ref
from bt_linebot.agent.xml_reader import Document, parse, read_tree_file
from bt_linebot.errors import Diagnostic, TreeError
from bt_linebot.textio import did_you_mean

if TYPE_CHECKING:
    from py_trees.behaviour import Behaviour

    from bt_linebot.agent.tree_rules import Nodes


class TreeFile:
    """A checked tree file.

    Attributes:
        source: The file's name as given.
        document: The parsed XML (elements with positions).
        registry: The behaviour nodes it was checked against (the classes, or their models).
        main_id: The ID of the main tree.
        ports: The main tree's ports (mission inputs) by name, with their defaults.
        root: The main tree's root node, subtrees expanded (each node with its ``_uid``).
    """

    def __init__(self, document: Document, registry: Nodes | None = None) -> None:
        self.document = document
        self.source = document.source
        if registry is None:
            from bt_linebot.agent.node_registry import builtin_registry  # imports every node

            registry = builtin_registry()
        self.registry: Nodes = registry
        self._rules = Rules(document, self.registry)
        self._rules.check()
        if self._rules.diagnostics:
            # A subtree used twice is checked twice: say each problem once, in file order of discovery.
            raise TreeError(list(dict.fromkeys(self._rules.diagnostics)))
        assert self._rules.main_id is not None and self._rules.root is not None
        self.main_id: str = self._rules.main_id
        self.ports: dict[str, MainPort] = self._rules.main_ports
        self.root: NodeSpec = self._rules.root
        self.trees = self._rules.trees
        self.models = self._rules.models
        _number(self.root)

    @classmethod
    def read(cls, path: str | Path, registry: Nodes | None = None) -> TreeFile:
        """Read and check the tree file ``path``.

        Raises:
            TreeError: Missing, unreadable, malformed or invalid: every problem found, located.
        """
        data, source = read_tree_file(path)
        return cls(parse(data, source), registry)

    @classmethod
    def from_string(cls, text: str, source: str = "<string>", registry: Nodes | None = None) -> TreeFile:
        """Check tree XML given as text."""
        return cls(parse(text, source), registry)

    def nodes(self) -> list[NodeSpec]:
        """Every node of the main tree in pre-order (BT.CPP's ``_uid`` order; SubTree nodes included)."""
        return self.root.walk()

    def build(self, inputs: Mapping[str, object] | None = None) -> Behaviour:
        """Build the tree, the main tree's ports set from ``inputs`` (defaults otherwise).

        Args:
            inputs: Mission inputs, e.g. ``{"laps_total": 2}``; each must be a port of the main tree.

        Returns:
            The root behaviour (not yet set up: the agent seeds the blackboard and calls ``setup``).

        Raises:
            TreeError: An input the tree does not declare, or a value its ports refuse; located.
        """
        given = self.check(inputs)
        from bt_linebot.agent.tree_builder import build_node  # py_trees: only to build

        return build_node(self.root, given, self.document)

    def check(self, inputs: Mapping[str, object] | None = None) -> dict[int, dict[str, Any]]:
        """Check the values ``inputs`` give the main tree's ports, as :meth:`build` does first.

        Returns:
            Per node (``id(spec)``), what the inputs give it: port texts of a behaviour, converted
            attribute values of a control or decorator.

        Raises:
            TreeError: An input the tree does not declare, or a value its ports refuse; located.
        """
        texts = self._input_texts(inputs)
        problems: list[Diagnostic] = []
        given: dict[int, dict[str, Any]] = {}
        rules = self._rules
        before = len(rules.diagnostics)
        for spec in self.nodes():
            changed = {
                a: r
                for a, r in spec.refs.items()
                if r.input is not None and (r.input in texts or r.text is None)
            }
            if not changed:
                continue
            values = dict(spec.values)
            for attribute, ref in changed.items():
                text = texts.get(ref.input or "")
                if text is None:
                    rules.error(
                        spec.element,
                        f"port '{attribute}' of <{spec.tag}> refers to {ref.raw}, which nothing "
                        f"defines (the main tree's port '{ref.input}' has no default: pass it as an input)",
                    )
                    continue
                given.setdefault(id(spec), {})[attribute] = text
                if spec.cls is not None:
                    value = rules.convert(
                        spec,
                        attribute,
                        Ref(ref.raw, text, ref.input),
                        spec.cls.input_ports()[attribute].data_type,
                    )
                else:
                    assert spec.kind is not None
                    value = rules.attribute(spec.element, spec.kind.attrs[attribute], attribute, text)
                    given[id(spec)][attribute] = value
                if value is not None:
                    values[attribute] = value
            if spec.cls is not None and len(rules.diagnostics) == before:
                for problem in spec.cls.check_ports(values):
                    rules.error(spec.element, f"<{spec.tag}>: {problem}")
        problems = rules.diagnostics[before:]
        del rules.diagnostics[before:]
        if problems:
            raise TreeError(problems)
        return given

    def _input_texts(self, inputs: Mapping[str, object] | None) -> dict[str, str]:
        texts: dict[str, str] = {}
        main = self.trees[self.main_id]
        for key, value in (inputs or {}).items():
            if isinstance(value, bool):
                texts[str(key)] = "true" if value else "false"
            elif isinstance(value, (int, float, str)):
                texts[str(key)] = str(value)
            else:
                raise TreeError.single(
                    self.source, 0, 0, f"mission input '{key}' must be a number or text, got {value!r}"
                )
        problems = []
        for key in texts:
            if key not in self.ports:
                ports = sorted(self.ports)
                problems.append(
                    self.document.diagnostic(
                        main,
                        f"the mission input '{key}' is not a port of tree '{self.main_id}' (declare "
                        f'it in the <SubTree ID="{self.main_id}"> model of <TreeNodesModel>'
                        + (f"; its ports are: {', '.join(ports)}" if ports else "")
                        + ")"
                        + did_you_mean(key, ports),
                    )
                )
        if problems:
            raise TreeError(problems)
        return texts


def _number(root: NodeSpec) -> None:
    """Give every node BehaviorTree.CPP's ``_uid`` (pre-order from 1) and each SubTree its ``_fullpath``."""
    uid = 0

    def walk(spec: NodeSpec, path: str) -> None:
        nonlocal uid
        uid += 1
        spec.uid = uid
        if spec.tag == "SubTree":
            instance = spec.name or f"{spec.subtree_id}::{spec.uid}"
            spec.path = f"{path}/{instance}" if path else instance
            path = spec.path
        for child in spec.children:
            walk(child, path)

    walk(root, "")
