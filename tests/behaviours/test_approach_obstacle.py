"""ApproachObstacle: confirm the obstacle is close over several readings, remember where."""

from __future__ import annotations

from py_trees.common import Status

from behaviours.helpers import tick
from bt_linebot.agent import blackboard_keys as keys


def at(board, time: float, front: int) -> None:
    board[keys.TIME] = time
    board[keys.RANGES] = (80, front, 80)


def test_nothing_close_fails(board, make_node):
    node = make_node("ApproachObstacle")
    at(board, 0.0, 30)
    assert tick(node) is Status.FAILURE
    assert board[keys.OBSTACLE_ACTIVE] is False


def test_close_stops_and_confirms_then_remembers_the_pose(board, make_node):
    node = make_node("ApproachObstacle")
    board[keys.POSE] = (1.0, 1.2, 3.1)
    at(board, 1.00, 11)
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND] == (0.0, 0.0)
    at(board, 1.02, 10)
    assert tick(node) is Status.RUNNING
    at(board, 1.03, 11)
    assert tick(node) is Status.SUCCESS
    assert board[keys.OBSTACLE_MET] == (1.0, 1.2, 3.1)
    assert board[keys.OBSTACLE_ACTIVE] is True
    assert board[keys.OBSTACLE_CORNERS] == 0


def test_a_false_positive_drops_back(board, make_node):
    node = make_node("ApproachObstacle")
    at(board, 1.00, 10)
    assert tick(node) is Status.RUNNING
    at(board, 1.01, 80)
    assert tick(node) is Status.FAILURE
    at(board, 1.02, 10)
    assert tick(node) is Status.RUNNING  # confirmation starts again
    at(board, 1.04, 10)
    assert tick(node) is Status.RUNNING
    assert board[keys.OBSTACLE_ACTIVE] is False


def test_interrupted_it_confirms_afresh(board, make_node):
    node = make_node("ApproachObstacle", confirm_time="0.05")
    at(board, 1.00, 10)
    tick(node)
    node.stop(Status.INVALID)
    at(board, 1.06, 10)
    assert tick(node) is Status.RUNNING
