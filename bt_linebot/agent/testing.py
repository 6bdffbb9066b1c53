"""Test one behaviour node in isolation, built exactly as a tree file builds it (yours or ours).

>>> board = seeded_board()                       # every blackboard key at its initial value
>>> node = make_node("FollowLine", kp="25")      # one-node tree through the real loader, ports read
>>> board[keys.LINE] = (False, True, False, False, False)
>>> node.tick_once()

``make_node(tag, nodes=["my_nodes.py"], **ports)`` loads your node files the way ``--nodes`` does,
so a test of your node goes through the same port checks and blackboard permissions as a run.
Clear the blackboard between tests (``py_trees.blackboard.Blackboard.clear()``, or an autouse fixture).
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

import py_trees
from py_trees.common import Access

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import LinebotBehaviour
from bt_linebot.agent.node_registry import NodeRegistry, load_registry
from bt_linebot.agent.tree_file import TreeFile
from bt_linebot.robot.config import DEFAULT_ROBOT, RobotConfig

__all__ = ["Board", "keys", "make_node", "seeded_board"]


class Board:
    """A test's window on the blackboard: a client with write access to every key."""

    def __init__(self) -> None:
        self.client = py_trees.blackboard.Client(name="test board")
        for key in keys.ALL_KEYS:
            self.client.register_key(key=key, access=Access.WRITE)

    def __getitem__(self, key: str) -> Any:
        return getattr(self.client, key)

    def __setitem__(self, key: str, value: Any) -> None:
        setattr(self.client, key, value)


def seeded_board(robot: RobotConfig = DEFAULT_ROBOT) -> Board:
    """The blackboard with every key's initial value for ``robot`` (as the agent seeds it on reset)."""
    keys.seed_blackboard(robot)
    return Board()


def make_node(
    tag: str,
    *,
    nodes: Iterable[str] = (),
    registry: NodeRegistry | None = None,
    robot: RobotConfig = DEFAULT_ROBOT,
    **ports: str,
) -> LinebotBehaviour:
    """Build one behaviour from a one-node tree, with its ports read (``setup``), as the agent does.

    Args:
        tag: The node's XML tag.
        nodes: Node files or modules to load first (as ``--nodes``).
        registry: A registry already loaded (instead of ``nodes``).
        robot: The robot whose constants are on the blackboard (``/sensors/robot``).
        **ports: Port values as XML attribute texts (``kp="25"``).

    Raises:
        TreeError: The node or a port value is refused (the loader's own located messages).
    """
    if robot is not DEFAULT_ROBOT:
        Board()[keys.ROBOT] = robot
    attributes = " ".join(f'{name}="{value}"' for name, value in ports.items())
    xml = (
        '<root BTCPP_format="4" main_tree_to_execute="T"><BehaviorTree ID="T">'
        f'<{tag} name="node under test" {attributes}/></BehaviorTree></root>'
    )
    chosen = registry if registry is not None else load_registry(nodes, entry_points=False) if nodes else None
    node = TreeFile.from_string(xml, "<test>", chosen).build()
    assert isinstance(node, LinebotBehaviour), f"<{tag}> is not a behaviour node"
    node.setup()
    return node
