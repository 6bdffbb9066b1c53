"""A node's canonical BehaviorTree.CPP tag and attribute texts (what the export and the models write)."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from bt_linebot.agent.vocabulary import Kind


def attribute_texts(kind: Kind, values: dict[str, Any]) -> tuple[str, dict[str, str]]:
    """The canonical tag and attribute texts of a node of ``kind`` with converted ``values``."""
    tag = kind.tag
    if tag == "Sequence" and values.get("memory") is False:
        tag = "ReactiveSequence"
    elif tag == "Fallback" and values.get("memory") is False:
        tag = "ReactiveFallback"
    texts: dict[str, str] = {}
    for name, attr in kind.attrs.items():
        if name in ("memory", "policy") or name not in values:
            continue
        if values[name] == attr.default and name != "success_count":
            continue
        texts[name] = format_value(values[name])
    return tag, texts


def format_value(value: Any) -> str:
    """A value as BT.CPP writes it: ``true``/``false``, numbers as Python writes them, lists with ';'."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (list, tuple)):
        return ";".join(format_value(v) for v in value)
    return str(value)
