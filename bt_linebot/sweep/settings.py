"""``--set TARGET.PORT=V1,V2,...``: port values written into a tree's XML before it is loaded.

``TARGET`` is a node's ``name`` attribute (``"follow line"``) or a node type (``FollowLine``: every
node of that type, in every ``<BehaviorTree>`` of the file). The transform edits the attributes of
the parsed XML and hands the text to the ordinary loader, so a value is checked exactly like an
attribute written in the file; its problems are reported against the ``--set`` option.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from typing import Any
from collections.abc import Iterable
from dataclasses import dataclass

from bt_linebot.errors import Diagnostic, InputError, TreeError
from bt_linebot.textio import closest

OPTION = "--set"


@dataclass(frozen=True)
class Setting:
    """One ``--set`` option: a target, a port and the values to sweep."""

    target: str
    port: str
    values: tuple[str, ...]

    @property
    def name(self) -> str:
        """``TARGET.PORT``, the key of a run's ``settings``."""
        return f"{self.target}.{self.port}"


def parse_setting(text: str) -> Setting:
    """Parse ``TARGET.PORT=V1,V2,...`` (the port is after the last dot: names may hold dots).

    Raises:
        InputError: Located at ``--set``.
    """
    left, equals, right = text.partition("=")
    target, dot, port = left.rpartition(".")
    if not equals or not dot or not target.strip() or not port.strip():
        raise InputError.single(
            OPTION,
            0,
            0,
            f"expected TARGET.PORT=V1,V2,... (a node name or type, a port, values), got {text!r}",
        )
    values = tuple(v.strip() for v in right.split(","))
    if any(not v for v in values):
        raise InputError.single(
            OPTION, 0, 0, f"{left}: empty value in {right!r} (values are separated by commas)"
        )
    if len(set(values)) != len(values):
        raise InputError.single(OPTION, 0, 0, f"{left}: a value is given twice in {right!r}")
    return Setting(target.strip(), port.strip(), values)


def parse_settings(texts: Iterable[str]) -> list[Setting]:
    """Every ``--set`` option; the same ``TARGET.PORT`` twice is refused."""
    settings: list[Setting] = []
    problems: list[Diagnostic] = []
    for text in texts:
        try:
            setting = parse_setting(text)
        except InputError as error:
            problems.extend(error.diagnostics)
            continue
        if any(s.name == setting.name for s in settings):
            problems.append(
                Diagnostic(OPTION, 0, 0, f"{setting.name} is set twice; give every value in one --set")
            )
            continue
        settings.append(setting)
    if problems:
        raise InputError(problems)
    return settings


def _nodes(root: ET.Element) -> list[ET.Element]:
    """Every node element under every ``<BehaviorTree>`` (not the trees themselves)."""
    return [node for tree in root.findall("BehaviorTree") for node in tree.iter() if node is not tree]


def check_targets(
    tree_source: str, text: str | bytes, settings: Iterable[Setting], option: str = OPTION
) -> None:
    """Refuse a target that is neither a node name nor a node type in the tree.

    Raises:
        InputError: Located at ``--set``, with a "did you mean" from the tree's names and types.
    """
    root = ET.fromstring(text)
    nodes = _nodes(root)
    names = {n.attrib["name"] for n in nodes if "name" in n.attrib}
    types = {n.tag for n in nodes}
    problems = []
    for setting in settings:
        if setting.target in names or setting.target in types:
            continue
        close = closest(setting.target, sorted(names | types))
        hint = f"; did you mean `{close}`?" if close else ""
        problems.append(
            Diagnostic(
                option,
                0,
                0,
                f"{setting.name}: no node named or of type `{setting.target}` in {tree_source}{hint}",
            )
        )
    if problems:
        raise InputError(problems)


def apply_settings(text: str | bytes, values: Iterable[tuple[str, str]]) -> str:
    """The tree XML with each ``TARGET.PORT`` set to its value (comments are not kept).

    Args:
        text: A valid tree file's XML (bytes are decoded as their XML declaration says).
        values: ``("TARGET.PORT", value)`` pairs; targets are assumed checked (:func:`check_targets`).
    """
    root = ET.fromstring(text)
    nodes = _nodes(root)
    for name, value in values:
        target, _, port = name.rpartition(".")
        for node in nodes:
            if node.attrib.get("name") == target or node.tag == target:
                node.set(port, value)
    return ET.tostring(root, encoding="unicode")


def checked_tree_text(
    tree_source: str,
    text: str | bytes,
    values: tuple[tuple[str, str], ...],
    registry: Any = None,
    option: str = OPTION,
) -> str:
    """Apply ``values`` and validate the result with the tree loader; problems located at ``--set``.

    Args:
        tree_source: The tree file's name, for messages.
        text: The tree file's (valid) XML.
        values: The run's settings.
        registry: The behaviour nodes the tree may use (``--nodes``; default: the built-in ones).
    """
    from bt_linebot.agent.tree_loader import validate_tree_text

    modified = apply_settings(text, values)
    try:
        validate_tree_text(modified, tree_source, registry=registry)
    except TreeError as error:
        shown = ", ".join(f"{k}={v}" for k, v in values)
        raise InputError(
            [Diagnostic(option, 0, 0, f"{shown}: {d.message} (in {tree_source})") for d in error.diagnostics]
        ) from None
    return modified
