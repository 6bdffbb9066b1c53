"""Scenario DSL: YAML challenge files, validated and compiled once to a :class:`World`.

Entry points: :func:`load_world` (a file) and :func:`load_world_from_string` (YAML text). Both raise
:class:`bt_linebot.errors.ScenarioError` carrying every located problem. The s <-> (x, y) maps are in
:mod:`bt_linebot.scenario.geometry`.
"""

from bt_linebot.errors import ScenarioError
from bt_linebot.scenario.loader import load_scenario, load_world, load_world_from_string
from bt_linebot.scenario.world import World

__all__ = ["ScenarioError", "World", "load_scenario", "load_world", "load_world_from_string"]
