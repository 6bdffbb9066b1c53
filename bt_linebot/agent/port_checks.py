"""Checks of a node's converted port values: each port's range, and the checks between ports.

Every check here is a function ``(values, problems so far) -> new problems`` (messages completing
``<Tag>: ...``), named by the nodes that need it in their ``PORT_CHECKS``. They live apart from the
nodes (which import py_trees) so that checking a tree file from the node models
(:mod:`bt_linebot.agent.node_models`) runs exactly the same code without importing any node.
"""

from __future__ import annotations

from typing import Any


def range_problems(name: str, value: Any, low: float | None, high: float | None) -> list[str]:
    """What is wrong with ``value`` (a number, or each number of a list) for the range ``[low, high]``."""
    items = value if isinstance(value, (list, tuple)) else [value]
    found: list[str] = []
    for item in items:
        if isinstance(item, bool) or not isinstance(item, (int, float)):
            continue
        if low is not None and item < low:
            found.append(f"port '{name}' must be at least {low}, got {item}")
        if high is not None and item > high:
            found.append(f"port '{name}' must be at most {high}, got {item}")
    return found


def five_weights(values: dict[str, Any], problems: list[str]) -> list[str]:
    """``FollowLine``: one weight per sensor."""
    weights = values.get("weights")
    if isinstance(weights, list) and len(weights) != 5:
        return [f"port 'weights' needs 5 values (one per sensor, leftmost first), got {len(weights)}"]
    return []


def laps_in_order(values: dict[str, Any], problems: list[str]) -> list[str]:
    """``TurnAround``: the lap counts never decrease (checked once they are in range)."""
    plan = values.get("laps_before_turn")
    if isinstance(plan, list) and not problems and plan != sorted(plan):
        return [f"port 'laps_before_turn' must list lap counts in order, got {plan}"]
    return []


def importable_callable(values: dict[str, Any], problems: list[str]) -> list[str]:
    """``Policy``: the callable must be importable and callable (found at load time, located)."""
    spec = values.get("callable")
    if not isinstance(spec, str):
        return []
    from bt_linebot.agent.behaviours.policy import load_callable  # imports the user's module anyway

    try:
        load_callable(spec)
    except ValueError as error:
        return [f"port 'callable': {error}"]
    return []
