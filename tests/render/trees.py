"""A small behaviour tree of ported leaves, parsed from XML the way the agent's trees are."""

from __future__ import annotations

from pathlib import Path

import py_trees
from py_trees.common import Status
from py_trees.parsers.behaviour_tree_xml import parse_behaviour_tree_xml
from py_trees.ports import BehaviourWithPorts, PortInformation

SMALL_TREE = Path(__file__).parent / "data" / "small_tree.xml"


# register=False: these test classes must not enter py_trees' global registry, where the agent's own
# behaviours live; the tests pass an explicit registry instead.
class RenderTestFollow(BehaviourWithPorts, register=False):
    """Always running: the default branch."""

    INPUT_PORTS = {
        "kp": PortInformation(data_type=float),
        "base": PortInformation(data_type=float, default_value=60.0),
    }
    OUTPUT_PORTS = {"error": PortInformation(data_type=float, required=False)}

    def update(self) -> Status:
        return Status.RUNNING


class RenderTestClose(BehaviourWithPorts, register=False):
    """Success while the distance on its input port is below the threshold."""

    INPUT_PORTS = {
        "distance": PortInformation(data_type=float),
        "threshold": PortInformation(data_type=float),
    }
    OUTPUT_PORTS: dict[str, PortInformation] = {}

    def update(self) -> Status:
        return Status.SUCCESS if self.get_input("distance") < self.get_input("threshold") else Status.FAILURE


class RenderTestTurn(BehaviourWithPorts, register=False):
    """Always running."""

    INPUT_PORTS = {"speed": PortInformation(data_type=float)}
    OUTPUT_PORTS: dict[str, PortInformation] = {}

    def update(self) -> Status:
        return Status.RUNNING


REGISTRY = {
    "RenderTestFollow": RenderTestFollow,
    "RenderTestClose": RenderTestClose,
    "RenderTestTurn": RenderTestTurn,
}


def small_tree() -> py_trees.behaviour.Behaviour:
    """Parse the small tree (a fallback of an obstacle branch and a line-following leaf)."""
    return parse_behaviour_tree_xml(str(SMALL_TREE), node_registry=REGISTRY)


def set_front(distance: float) -> None:
    """Write the distance the obstacle check reads."""
    py_trees.blackboard.Blackboard.set("/front", distance)
