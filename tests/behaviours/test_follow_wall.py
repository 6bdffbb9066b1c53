"""FollowWall: keep the left ranger within 17-25 cm with P control."""

from __future__ import annotations

import pytest
from py_trees.common import Status

from behaviours.helpers import tick
from bt_linebot.agent import blackboard_keys as keys


@pytest.mark.parametrize(("left", "error"), [(20, 0), (17, 0), (25, 0), (30, 5), (14, -3)])
def test_p_control_outside_the_band(board, make_node, left, error):
    node = make_node("FollowWall")
    board[keys.RANGES] = (left, 80, 80)
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND] == pytest.approx((40.0 - 3.0 * error, 40.0 + 3.0 * error))
    assert board[keys.OBSTACLE_WALL_SEEN] is True


def test_too_far_turns_toward_the_wall_on_the_left(board, make_node):
    node = make_node("FollowWall")
    board[keys.RANGES] = (35, 80, 80)
    tick(node)
    left, right = board[keys.COMMAND]
    assert right > left


def test_the_wall_ending_fails_for_the_corner(board, make_node):
    node = make_node("FollowWall")
    board[keys.RANGES] = (80, 80, 80)
    assert tick(node) is Status.FAILURE
    assert board[keys.OBSTACLE_WALL_SEEN] is False


def test_a_wall_ahead_turns_right_on_the_spot(board, make_node):
    node = make_node("FollowWall")
    board[keys.RANGES] = (20, 10, 80)
    tick(node)
    assert board[keys.COMMAND] == (40.0, -40.0)


def test_interrupted_it_steers_from_the_next_reading(board, make_node):
    node = make_node("FollowWall", kp="2")
    board[keys.RANGES] = (30, 80, 80)
    tick(node)
    node.stop(Status.INVALID)
    board[keys.RANGES] = (21, 80, 80)
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND] == (40.0, 40.0)
