"""ApplyMotors: the requested command, clipped, is what the wrapper returns."""

from __future__ import annotations

import pytest
from py_trees.common import Status

from behaviours.helpers import tick
from bt_linebot.agent import blackboard_keys as keys


def test_copies_the_command(board, make_node):
    node = make_node("ApplyMotors")
    board[keys.COMMAND] = (42.0, -17.5)
    assert tick(node) is Status.RUNNING
    assert board[keys.OUTPUT] == (42.0, -17.5)


@pytest.mark.parametrize(
    ("command", "output"), [((250.0, -513.0), (100.0, -100.0)), ((101.0, 99.0), (100.0, 99.0))]
)
def test_clips_to_the_robots_range(board, make_node, command, output):
    node = make_node("ApplyMotors")
    board[keys.COMMAND] = command
    tick(node)
    assert board[keys.OUTPUT] == output


def test_max_command_port(board, make_node):
    node = make_node("ApplyMotors", max_command="50")
    board[keys.COMMAND] = (80.0, -80.0)
    tick(node)
    assert board[keys.OUTPUT] == (50.0, -50.0)
    board[keys.COMMAND] = (-80.0, 80.0)
    tick(node)
    assert board[keys.OUTPUT] == (-50.0, 50.0)


def test_interrupted_it_applies_the_next_command(board, make_node):
    node = make_node("ApplyMotors")
    board[keys.COMMAND] = (10.0, 10.0)
    tick(node)
    node.stop(Status.INVALID)
    board[keys.COMMAND] = (20.0, 30.0)
    assert tick(node) is Status.RUNNING
    assert board[keys.OUTPUT] == (20.0, 30.0)
