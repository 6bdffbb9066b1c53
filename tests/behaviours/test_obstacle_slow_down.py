"""ObstacleSlowDown: half speed while something is seen ahead but not yet close."""

from __future__ import annotations

from py_trees.common import Status

from behaviours.helpers import tick
from bt_linebot.agent import blackboard_keys as keys


def test_something_ahead_halves_the_speed(board, make_node):
    node = make_node("ObstacleSlowDown")
    board[keys.RANGES] = (80, 30, 80)
    assert tick(node) is Status.SUCCESS
    assert board[keys.SPEED_SCALE] == 0.5


def test_nothing_ahead_is_full_speed(board, make_node):
    node = make_node("ObstacleSlowDown")
    board[keys.SPEED_SCALE] = 0.5
    board[keys.RANGES] = (12, 80, 12)  # side rangers do not count
    assert tick(node) is Status.SUCCESS
    assert board[keys.SPEED_SCALE] == 1.0


def test_ports(board, make_node):
    node = make_node("ObstacleSlowDown", slow_range="60", factor="0.25")
    board[keys.RANGES] = (80, 55, 80)
    tick(node)
    assert board[keys.SPEED_SCALE] == 0.25


def test_interrupted_it_judges_the_next_reading_alone(board, make_node):
    node = make_node("ObstacleSlowDown")
    board[keys.RANGES] = (80, 30, 80)
    tick(node)
    node.stop(Status.INVALID)
    board[keys.RANGES] = (80, 80, 80)
    tick(node)
    assert board[keys.SPEED_SCALE] == 1.0


def test_at_exactly_slow_range_it_is_not_yet_slowed(board, make_node):
    node = make_node("ObstacleSlowDown", slow_range="40", factor="0.5")
    board[keys.RANGES] = (80, 40, 80)
    tick(node)
    assert board[keys.SPEED_SCALE] == 1.0
    board[keys.RANGES] = (80, 39, 80)
    tick(node)
    assert board[keys.SPEED_SCALE] == 0.5
