"""FollowWall: keep the left ranger within 17-25 cm with P control."""

from __future__ import annotations

import math

import pytest
from py_trees.common import Status

from behaviours.helpers import spin, tick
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


def test_a_wall_nearer_than_back_off_turns_right_on_the_spot(board, make_node):
    # The left ranger looks 45 degrees left of ahead: at its minimum this may be a corner at the
    # body's left front, which steering right while going forward would sweep into.
    node = make_node("FollowWall", back_off="10")
    board[keys.RANGES] = (9, 80, 80)
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND] == (40.0, -40.0)
    assert board[keys.OBSTACLE_WALL_SEEN] is True


def lose_the_wall_and_spin_until_it_fails(board, node, max_steps: int = 200) -> float:
    """After the current tick, the wall is out of range: spin right, return degrees turned at the failure."""
    board[keys.RANGES] = (80, 80, 80)
    start = board[keys.POSE][2]
    for _ in range(max_steps):
        spin(board, node, omega=-1.0, steps=1)
        if node.status is Status.FAILURE:
            return math.degrees(start - board[keys.POSE][2])
        assert board[keys.COMMAND] == (40.0, -40.0)
    raise AssertionError("the clearing turn never ended")


def test_a_too_near_wall_lost_turns_right_clear_turn_more_then_fails(board, make_node):
    node = make_node("FollowWall", back_off="10", clear_turn="18")
    board[keys.RANGES] = (8, 80, 80)
    tick(node)
    turned = lose_the_wall_and_spin_until_it_fails(board, node)
    # Ended early by what the motors' lag will still add (omega * tau: 1 rad/s x 70 ms = 4 degrees).
    assert 18.0 - math.degrees(0.07) - 1.0 <= turned <= 18.0


def test_after_the_clearing_turn_the_wall_lost_is_a_corner(board, make_node):
    node = make_node("FollowWall", back_off="10", clear_turn="18")
    board[keys.RANGES] = (8, 80, 80)
    tick(node)
    lose_the_wall_and_spin_until_it_fails(board, node)
    assert tick(node) is Status.FAILURE


def test_a_wall_lost_from_the_band_fails_at_once(board, make_node):
    node = make_node("FollowWall", back_off="10")
    board[keys.RANGES] = (15, 80, 80)
    tick(node)
    board[keys.RANGES] = (80, 80, 80)
    assert tick(node) is Status.FAILURE


def test_a_too_near_wall_from_before_a_pre_emption_is_forgotten(board, make_node):
    # The line found again pre-empts the wall follower; at the next obstacle a lost wall is a
    # corner (the corner step's), not a clearing turn.
    node = make_node("FollowWall", back_off="10")
    board[keys.RANGES] = (8, 80, 80)
    tick(node)
    node.stop(Status.INVALID)
    board[keys.RANGES] = (80, 80, 80)
    assert tick(node) is Status.FAILURE


def test_a_wall_at_exactly_lost_range_has_ended(board, make_node):
    node = make_node("FollowWall", lost_range="40")
    board[keys.RANGES] = (39, 80, 80)
    assert tick(node) is Status.RUNNING
    board[keys.RANGES] = (40, 80, 80)
    assert tick(node) is Status.FAILURE


def test_a_wall_at_exactly_back_off_is_followed(board, make_node):
    node = make_node("FollowWall", back_off="10", min_distance="17", kp="3")
    board[keys.RANGES] = (10, 80, 80)
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND] == (40.0 + 3.0 * 7, 40.0 - 3.0 * 7)  # steering right, still going forward


def test_a_wall_ahead_at_exactly_front_min_is_not_in_the_way(board, make_node):
    node = make_node("FollowWall", front_min="12")
    board[keys.RANGES] = (20, 12, 80)
    tick(node)
    assert board[keys.COMMAND] == (40.0, 40.0)
    board[keys.RANGES] = (20, 11, 80)
    tick(node)
    assert board[keys.COMMAND] == (40.0, -40.0)
