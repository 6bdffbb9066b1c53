"""SpeedUpOnStraights: faster where the outer sensors have been quiet, slower elsewhere."""

from __future__ import annotations

import pytest
from py_trees.common import Status

from behaviours.helpers import bits, tick
from bt_linebot.agent import blackboard_keys as keys


def record(board, readings: list[str], step: float = 0.01) -> None:
    history = board[keys.GROUND_HISTORY]
    distance = board[keys.DISTANCE]
    for text in readings:
        distance += step
        history.push(bits(text), 0.0, 0.0, distance)
    board[keys.DISTANCE] = distance


def test_a_straight_speeds_up(board, make_node):
    node = make_node("SpeedUpOnStraights")
    record(board, ["10000"] + ["00100"] * 40)
    assert tick(node) is Status.SUCCESS
    assert board[keys.SPEED_SCALE] == pytest.approx(1.5)


def test_a_recent_outer_detection_slows_down(board, make_node):
    node = make_node("SpeedUpOnStraights")
    record(board, ["00100"] * 40 + ["00001", "00100"])
    tick(node)
    assert board[keys.SPEED_SCALE] == pytest.approx(0.9)


def test_it_multiplies_the_obstacle_slow_down(board, make_node):
    node = make_node("SpeedUpOnStraights", straight_scale="1.2")
    record(board, ["00100"] * 40)
    board[keys.SPEED_SCALE] = 0.5
    tick(node)
    assert board[keys.SPEED_SCALE] == pytest.approx(0.6)


def test_interrupted_it_scales_the_next_period_alone(board, make_node):
    node = make_node("SpeedUpOnStraights")
    record(board, ["00100"] * 40)
    tick(node)
    node.stop(Status.INVALID)
    board[keys.SPEED_SCALE] = 1.0
    record(board, ["00001"])
    tick(node)
    assert board[keys.SPEED_SCALE] == pytest.approx(0.9)


@pytest.mark.parametrize("outer", ["10000", "00001"])
def test_either_outer_sensor_marks_a_curve(board, make_node, outer):
    node = make_node("SpeedUpOnStraights")
    record(board, ["00100"] * 40 + [outer] + ["00100"] * 5)
    tick(node)
    assert board[keys.SPEED_SCALE] == pytest.approx(0.9)


def test_quiet_for_exactly_the_straight_distance_is_a_straight(board, make_node):
    node = make_node("SpeedUpOnStraights", straight_distance="0.25")
    record(board, ["00100", "10000", "00100", "00100"], step=0.125)  # exact in binary
    tick(node)
    assert board[keys.SPEED_SCALE] == pytest.approx(1.5)
    board[keys.SPEED_SCALE] = 1.0
    record(board, ["10000", "00100"], step=0.125)  # quiet for half of it
    tick(node)
    assert board[keys.SPEED_SCALE] == pytest.approx(0.9)
