"""Scenario DSL: YAML challenge files, validated and compiled once to a :class:`World`.

Entry points: :func:`load_world` (a file) and :func:`load_world_from_string` (YAML text). Both raise
:class:`bt_linebot.errors.ScenarioError` carrying every located problem. The s <-> (x, y) maps are in
:mod:`bt_linebot.scenario.geometry`.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from bt_linebot.errors import ScenarioError

if TYPE_CHECKING:
    from bt_linebot.scenario.loader import load_scenario, load_world, load_world_from_string
    from bt_linebot.scenario.world import World

__all__ = ["ScenarioError", "World", "load_scenario", "load_world", "load_world_from_string"]

# Imported on first use: a submodule such as ``scenario.models`` (the JSON schema) or ``yamlio`` (the
# tree loader's reading) must not pull in the compiler's shapely and numpy.
_LAZY = {
    "load_scenario": "bt_linebot.scenario.loader",
    "load_world": "bt_linebot.scenario.loader",
    "load_world_from_string": "bt_linebot.scenario.loader",
    "World": "bt_linebot.scenario.world",
}


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
