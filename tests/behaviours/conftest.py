"""Fixtures for ticking one behaviour in isolation: build it from XML, seed the blackboard."""

from __future__ import annotations

from collections.abc import Callable

import pytest

from behaviours.helpers import Board
from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import LinebotBehaviour
from bt_linebot.agent.testing import make_node as build_node
from bt_linebot.robot.config import DEFAULT_ROBOT, RobotConfig


@pytest.fixture
def board() -> Board:
    """The blackboard seeded with every key's initial value for the default robot."""
    keys.seed_blackboard(DEFAULT_ROBOT)
    return Board()


@pytest.fixture
def make_node(board: Board) -> Callable[..., LinebotBehaviour]:
    """Build one behaviour the way a tree file does: ``make_node("FollowLine", kp="25")``.

    The node comes from a one-node XML tree through the project's loader (so port values are
    converted exactly as in a tree file), with its ports read (``setup``), as the agent does.
    """

    def build(tag: str, robot: RobotConfig = DEFAULT_ROBOT, **ports: str) -> LinebotBehaviour:
        return build_node(tag, robot=robot, **ports)

    return build
