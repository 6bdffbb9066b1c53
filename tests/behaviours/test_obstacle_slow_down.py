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


def test_side_rangers_slow_down_only_with_side_range(board, make_node):
    plain = make_node("ObstacleSlowDown")
    board[keys.RANGES] = (80, 80, 20)
    tick(plain)
    assert board[keys.SPEED_SCALE] == 1.0
    node = make_node("ObstacleSlowDown", side_range="30")
    board[keys.RANGES] = (80, 80, 29)
    tick(node)
    assert board[keys.SPEED_SCALE] == 0.5
    board[keys.RANGES] = (25, 80, 80)
    tick(node)
    assert board[keys.SPEED_SCALE] == 0.5
    board[keys.RANGES] = (30, 80, 30)
    tick(node)
    assert board[keys.SPEED_SCALE] == 1.0


def test_it_stays_slowed_for_hold_distance_after_the_obstacle_slips_off_the_ray(board, make_node):
    # Coming out of a curve, the front ray slid off a small circle 12 cm ahead: no full speed into it.
    node = make_node("ObstacleSlowDown", hold_distance="0.2")
    board[keys.DISTANCE] = 1.0
    board[keys.RANGES] = (80, 12, 80)
    tick(node)
    board[keys.RANGES] = (80, 80, 80)
    for distance, scale in [(1.05, 0.5), (1.19, 0.5), (1.21, 1.0)]:
        board[keys.DISTANCE] = distance
        tick(node)
        assert board[keys.SPEED_SCALE] == scale, distance
