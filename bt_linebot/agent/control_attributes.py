"""The attributes of controls and decorators in a tree file: converted and checked, every problem reported."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Callable
from typing import Any

from bt_linebot.agent import vocabulary as vocab
from bt_linebot.agent.port_values import convert
from bt_linebot.agent.tree_spec import NodeSpec
from bt_linebot.textio import did_you_mean

Report = Callable[[ET.Element | None, str], None]
"""Where a problem goes: the rules' located error list."""


def control_attribute(element: ET.Element, attr: vocab.Attr, written: str, text: str, error: Report) -> Any:
    """The converted value of a control's or decorator's attribute (None, reported, when it cannot be)."""
    if attr.data_type is bool:
        if text.lower() not in ("true", "false"):
            error(element, f'{written}="{text}" must be "true" or "false"')
            return None
        return text.lower() == "true"
    if attr.choices:
        if text not in attr.choices:
            what = "a parallel policy" if written == "policy" and element.tag == "Parallel" else "allowed"
            error(
                element,
                f'{written}="{text}" is not {what}: use one of {", ".join(attr.choices)}'
                + did_you_mean(text, attr.choices),
            )
            return None
        return text
    value, problem = convert(text, attr.data_type)
    if problem is not None:
        error(element, f'{written}="{text}" of <{element.tag}> {problem}')
        return None
    if attr.low is not None and value < attr.low or attr.high is not None and value > attr.high:
        error(element, f'{written}="{text}" of <{element.tag}> must be from {attr.low} to {attr.high}')
        return None
    return value


def parallel_success_count(element: ET.Element, spec: NodeSpec, children: int, error: Report) -> None:
    """``success_count`` from either spelling; only what py_trees' parallel can do (one or all)."""
    policy = spec.values.pop("policy", None)
    if policy is not None:
        if "success_count" in element.attrib:
            error(element, "give success_count or the py_trees spelling policy, not both")
        spec.values["success_count"] = 1 if policy == "success_on_one" else -1
    count = spec.values.get("success_count", -1)
    if count not in (1, -1, children):
        error(
            element,
            f'success_count="{count}" is not supported: py_trees\' parallel succeeds on '
            "one child (1) or all of them (-1)",
        )
    elif count == children and count != 1:
        spec.values["success_count"] = -1
