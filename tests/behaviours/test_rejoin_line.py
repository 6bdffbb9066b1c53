"""RejoinLine: axle over the line found, then turn onto it (the way the remembered line runs) until the centre sensor sees it."""

from __future__ import annotations

import math

import pytest
from py_trees.common import Status

from behaviours.helpers import advance, bits, spin, tick
from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.robot.config import DEFAULT_ROBOT

AHEAD = DEFAULT_ROBOT.line_sensor_ahead


@pytest.fixture(autouse=True)
def line_runs_south(board):
    """The robot heads east at the origin; the remembered line runs south under its bar: a right turn of 90."""
    board[keys.POSE] = (0.0, 0.0, 0.0)
    board[keys.OBSTACLE_MET] = (AHEAD, 0.5, -math.pi / 2)
    board[keys.OBSTACLE_CURVATURE] = 0.0


def test_forward_then_right_until_the_centre_sensor(board, make_node):
    node = make_node("RejoinLine")
    board[keys.OBSTACLE_ACTIVE] = True
    board[keys.LINE] = bits("01100")
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND] == (40.0, 40.0)
    advance(board, 0.08, v=0.0)
    board[keys.LINE] = bits("00000")
    tick(node)
    assert board[keys.COMMAND] == (40.0, -40.0)  # turning right
    spin(board, node, -3.0, 20)  # about 34 degrees
    assert node.status is Status.RUNNING
    board[keys.LINE] = bits("00100")
    spin(board, node, -3.0, 1)
    assert node.status is Status.RUNNING  # seen once: not yet confirmed
    spin(board, node, -3.0, 2)  # seen over 3.4 degrees (confirm_turn = 2)
    assert node.status is Status.SUCCESS
    assert board[keys.COMMAND] == (0.0, 0.0)
    assert board[keys.OBSTACLE_ACTIVE] is False


def test_a_flipped_centre_bit_does_not_stop_the_turn(board, make_node):
    node = make_node("RejoinLine", forward="0")
    board[keys.LINE] = bits("00000")
    tick(node)
    spin(board, node, -3.0, 20)
    board[keys.LINE] = bits("00100")
    spin(board, node, -3.0, 1)
    board[keys.LINE] = bits("00000")
    spin(board, node, -3.0, 3)
    assert node.status is Status.RUNNING


def test_the_centre_sensor_does_not_count_before_min_turn(board, make_node):
    node = make_node("RejoinLine", forward="0")
    board[keys.LINE] = bits("00100")
    tick(node)
    spin(board, node, -3.0, 2)
    assert node.status is Status.RUNNING


def test_gives_up_after_max_turn(board, make_node):
    node = make_node("RejoinLine", forward="0", max_turn="90")
    board[keys.LINE] = bits("00000")
    tick(node)
    spin(board, node, -3.0, 60)
    assert board[keys.OBSTACLE_ACTIVE] is False
    assert node.status is not Status.FAILURE


def test_interrupted_it_starts_with_the_forward_stretch(board, make_node):
    node = make_node("RejoinLine", forward="0.02")
    board[keys.LINE] = bits("00000")
    tick(node)
    advance(board, 0.03, v=0.0)
    tick(node)
    assert board[keys.COMMAND] == (40.0, -40.0)
    node.stop(Status.INVALID)
    tick(node)
    assert board[keys.COMMAND] == (40.0, 40.0)


def test_a_line_met_at_a_shallow_angle_is_left_to_line_following(board, make_node):
    node = make_node("RejoinLine")
    board[keys.OBSTACLE_ACTIVE] = True
    board[keys.OBSTACLE_MET] = (-0.5, 0.1, math.radians(-20))  # runs 20 degrees right of the heading
    board[keys.LINE] = bits("00110")
    assert tick(node) is Status.SUCCESS
    assert board[keys.OBSTACLE_ACTIVE] is False


def test_a_line_running_to_the_left_is_turned_onto_leftward(board, make_node):
    node = make_node("RejoinLine", forward="0")
    board[keys.OBSTACLE_MET] = (AHEAD, -0.5, math.pi / 2)  # the line runs north
    board[keys.LINE] = bits("00000")
    tick(node)
    assert board[keys.COMMAND] == (-40.0, 40.0)  # turning left
    spin(board, node, 3.0, 20)
    board[keys.LINE] = bits("00100")
    spin(board, node, 3.0, 3)
    assert node.status is Status.SUCCESS


def test_on_a_curve_the_turn_follows_the_bend(board, make_node):
    # Met heading south 0.5 m north of the bar on a left-hand curve of radius 0.4: the line bends
    # toward the east (it runs 67 degrees right of east there), so the robot (heading east) has less
    # than 90 degrees to turn right, and gives up searching sooner than on a straight.
    node = make_node("RejoinLine", forward="0", overshoot="10")
    board[keys.OBSTACLE_MET] = (AHEAD - 0.1, 0.5, -math.pi / 2)
    board[keys.OBSTACLE_CURVATURE] = 2.5
    board[keys.LINE] = bits("00000")
    tick(node)
    assert board[keys.COMMAND] == (40.0, -40.0)
    spin(board, node, -3.0, 40)  # 69 degrees, nothing seen
    assert node.status is Status.RUNNING
    spin(board, node, -3.0, 10)  # 86 degrees: past 67 + 10
    assert node.status is Status.SUCCESS
