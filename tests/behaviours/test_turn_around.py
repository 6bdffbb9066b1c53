"""TurnAround: after the goal's laps, rotate 180 degrees once."""

from __future__ import annotations

import math

import pytest
from py_trees.common import Status

from behaviours.helpers import spin, spin_until_done, tick
from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.errors import TreeError


def test_not_due_before_the_laps(board, make_node):
    node = make_node("TurnAround", laps_before_turn="2")
    board[keys.LAPS] = 1
    assert tick(node) is Status.FAILURE


def test_never_when_the_goal_has_no_turn(board, make_node):
    node = make_node("TurnAround", laps_before_turn="")
    board[keys.LAPS] = 5
    assert tick(node) is Status.FAILURE


def test_zero_laps_turns_right_at_the_start(board, make_node):
    node = make_node("TurnAround", laps_before_turn="0")
    assert tick(node) is Status.RUNNING


def test_several_turns_each_at_its_lap_count(board, make_node):
    node = make_node("TurnAround", laps_before_turn="1;3")
    board[keys.LAPS] = 1
    spin_until_done(board, node, 4.0)
    assert board[keys.TURNED] == 1
    board[keys.LAPS] = 2
    assert tick(node) is Status.FAILURE
    board[keys.LAPS] = 3
    assert tick(node) is Status.RUNNING
    spin_until_done(board, node, 4.0)
    assert board[keys.TURNED] == 2
    board[keys.LAPS] = 4
    assert tick(node) is Status.FAILURE


def test_rotates_half_a_turn_then_counts_it(board, make_node):
    node = make_node("TurnAround", laps_before_turn="2")
    board[keys.LAPS] = 2
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND] == (-60.0, 60.0)  # counter-clockwise
    turned = spin_until_done(board, node, 4.0)
    assert node.status is Status.SUCCESS
    assert math.degrees(turned) == pytest.approx(180.0 - math.degrees(4.0 * 0.07), abs=3.0)
    assert board[keys.TURNED] == 1
    assert tick(node) is Status.FAILURE  # done once


def test_interrupted_it_restarts_the_half_turn(board, make_node):
    node = make_node("TurnAround", laps_before_turn="1")
    board[keys.LAPS] = 1
    spin(board, node, 4.0, 40)  # about 92 degrees
    assert node.status is Status.RUNNING
    node.stop(Status.INVALID)
    spin(board, node, 4.0, 40)
    assert node.status is Status.RUNNING
    assert board[keys.TURNED] == 0


def test_lap_counts_out_of_order_are_a_located_error(make_node):
    with pytest.raises(TreeError) as caught:
        make_node("TurnAround", laps_before_turn="3;1")
    assert "port 'laps_before_turn' must list lap counts in order, got [3, 1]" in str(caught.value)


def test_a_lap_count_out_of_range_is_reported_alone(make_node):
    # The order is only checked on counts that are valid: one message, the range's.
    with pytest.raises(TreeError) as caught:
        make_node("TurnAround", laps_before_turn="2000;3")
    text = str(caught.value)
    assert "port 'laps_before_turn' must be at most 1000, got 2000" in text
    assert "in order" not in text
