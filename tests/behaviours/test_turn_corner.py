"""TurnCorner: forward a bit (less at a blind corner), then turn left."""

from __future__ import annotations

import math

import pytest
from py_trees.common import Status

from behaviours.helpers import advance, spin, tick
from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.robot.config import DEFAULT_ROBOT


def test_after_a_wall_it_goes_forward_then_turns_left(board, make_node):
    node = make_node("TurnCorner", forward="0.20")
    board[keys.OBSTACLE_WALL_SEEN] = True
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND] == (40.0, 40.0)
    advance(board, 0.10, v=0.25)
    tick(node)
    assert board[keys.COMMAND] == (40.0, 40.0)
    advance(board, 0.09, v=0.25)  # 0.19 + 0.25 m/s * 70 ms coast > 0.20: turn
    tick(node)
    assert board[keys.COMMAND] == (-40.0, 40.0)
    assert board[keys.OBSTACLE_CORNERS] == 1
    assert board[keys.OBSTACLE_WALL_SEEN] is False


def test_a_blind_corner_goes_forward_less(board, make_node):
    node = make_node("TurnCorner", forward="0.20", blind_forward="0.10")
    board[keys.OBSTACLE_WALL_SEEN] = False
    tick(node)
    advance(board, 0.09, v=0.0)
    tick(node)
    assert board[keys.COMMAND] == (40.0, 40.0)
    advance(board, 0.02, v=0.0)
    tick(node)
    assert board[keys.COMMAND] == (-40.0, 40.0)


def test_a_whole_turn_without_a_wall_goes_forward_again(board, make_node):
    node = make_node("TurnCorner", forward="0.0", max_turn="90")
    board[keys.OBSTACLE_WALL_SEEN] = True
    tick(node)
    spin(board, node, 3.0, 60)  # well past 90 degrees
    assert board[keys.COMMAND] == (40.0, 40.0)
    assert board[keys.OBSTACLE_CORNERS] == 1
    assert node.status is Status.RUNNING


def test_interrupted_it_starts_with_the_forward_stretch(board, make_node):
    node = make_node("TurnCorner", forward="0.05")
    board[keys.OBSTACLE_WALL_SEEN] = True
    tick(node)
    advance(board, 0.06, v=0.0)
    tick(node)
    assert board[keys.COMMAND] == (-40.0, 40.0)
    node.stop(Status.INVALID)
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND] == (40.0, 40.0)
    assert DEFAULT_ROBOT.motor_time_constant == pytest.approx(0.07)


def test_the_turn_is_measured_from_where_it_began(board, make_node):
    node = make_node("TurnCorner", forward="0.0", max_turn="90")
    board[keys.OBSTACLE_WALL_SEEN] = True
    board[keys.POSE] = (0.0, 0.0, 0.5)
    tick(node)  # no forward stretch: the turn starts at heading 0.5 rad
    assert board[keys.COMMAND] == (-40.0, 40.0)
    board[keys.POSE] = (0.0, 0.0, 0.5 + math.radians(85))  # odometry one period later, not turning now
    tick(node)
    assert board[keys.COMMAND] == (-40.0, 40.0)
    board[keys.POSE] = (0.0, 0.0, 0.5 + math.radians(91))
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND] == (40.0, 40.0)  # a whole turn without a wall: forward again
    assert board[keys.OBSTACLE_CORNERS] == 1


def test_with_the_left_ranger_broken_each_stretch_is_longer_than_the_last(board, make_node):
    node = make_node("TurnCorner", forward="0.20", blind_forward="0.10", max_turn="90")
    board[keys.HEALTH].believe("ranger[0]", "ranger[0] stuck min", 0.0)
    board[keys.OBSTACLE_WALL_SEEN] = False
    board[keys.OBSTACLE_CORNERS] = 1  # one corner already turned: the next stretch is 2 x 0.20
    tick(node)
    advance(board, 0.39, v=0.0)
    tick(node)
    assert board[keys.COMMAND] == (40.0, 40.0)  # not the blind 0.10, not 0.20: a spiral out
    advance(board, 0.02, v=0.0)
    tick(node)
    assert board[keys.COMMAND] == (-40.0, 40.0)
