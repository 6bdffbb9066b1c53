"""RejoinLine: axle over the line found, then turn right until the centre sensor sees it."""

from __future__ import annotations

from py_trees.common import Status

from behaviours.helpers import advance, bits, spin, tick
from bt_linebot.agent import blackboard_keys as keys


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
