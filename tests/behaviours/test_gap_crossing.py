"""GapCrossing: no line, no curve: hold the line's heading by odometry."""

from __future__ import annotations

import math

import pytest
from py_trees.common import Status

from behaviours.helpers import bits, tick
from bt_linebot.agent import blackboard_keys as keys


def drive_along(board, heading: float, metres: float = 0.2, step: float = 0.004) -> None:
    """Record straight travel along ``heading`` with the line under the centre sensor."""
    history = board[keys.GROUND_HISTORY]
    x, y, _ = board[keys.POSE]
    distance = board[keys.DISTANCE]
    for _ in range(int(metres / step)):
        x += step * math.cos(heading)
        y += step * math.sin(heading)
        distance += step
        history.push(bits("00100"), x, y, distance)
    board[keys.POSE] = (x, y, heading)
    board[keys.DISTANCE] = distance


def test_holds_the_direction_the_line_had(board, make_node):
    node = make_node("GapCrossing")
    drive_along(board, heading=0.3)
    x, y, _ = board[keys.POSE]
    board[keys.POSE] = (x, y, 0.3)
    board[keys.LINE] = bits("00000")
    assert tick(node) is Status.RUNNING
    left, right = board[keys.COMMAND]
    assert left == pytest.approx(60.0, abs=1e-6) and right == pytest.approx(60.0, abs=1e-6)


def test_steers_back_when_the_heading_drifts(board, make_node):
    node = make_node("GapCrossing")
    drive_along(board, heading=0.0)
    board[keys.LINE] = bits("00000")
    tick(node)  # the target heading (0) is chosen on the first tick
    x, y, _ = board[keys.POSE]
    board[keys.POSE] = (x, y, -0.1)  # drifted clockwise: turn back counter-clockwise
    assert tick(node) is Status.RUNNING
    left, right = board[keys.COMMAND]
    assert right > left
    assert right - left == pytest.approx(2 * 60.0 * 0.1)


def test_the_line_back_ends_it(board, make_node):
    node = make_node("GapCrossing")
    drive_along(board, heading=0.0)
    board[keys.LINE] = bits("00100")
    assert tick(node) is Status.FAILURE


def test_interrupted_it_takes_the_direction_afresh(board, make_node):
    node = make_node("GapCrossing")
    drive_along(board, heading=0.0)
    board[keys.LINE] = bits("00000")
    tick(node)
    node.stop(Status.INVALID)
    drive_along(board, heading=math.pi / 2, metres=0.3)
    assert tick(node) is Status.RUNNING
    left, right = board[keys.COMMAND]
    assert left == pytest.approx(right, abs=1e-6)  # the new direction, already held


def test_the_remembered_direction_is_the_lines_not_the_current_heading(board, make_node):
    """The robot's nose wobbled off the line's direction just as the line stopped: steer back to it."""
    node = make_node("GapCrossing")
    drive_along(board, heading=0.3)
    x, y, _ = board[keys.POSE]
    board[keys.POSE] = (x, y, 0.1)  # heading 0.2 rad clockwise of the line's direction
    board[keys.LINE] = bits("00000")
    assert tick(node) is Status.RUNNING
    left, right = board[keys.COMMAND]
    assert right - left == pytest.approx(2 * 60.0 * 0.2)


def test_heading_north_it_holds_the_direction_the_line_had(board, make_node):
    # Travel along y only: the displacement over the lookback is as good as along x.
    node = make_node("GapCrossing")
    drive_along(board, heading=math.pi / 2)
    x, y, _ = board[keys.POSE]
    board[keys.POSE] = (x, y, math.pi / 2 + 0.1)  # the controller's wobble at the gap
    board[keys.LINE] = bits("00000")
    tick(node)
    left, right = board[keys.COMMAND]
    assert left - right == pytest.approx(2 * 60.0 * 0.1, rel=1e-6)  # back toward north


def test_with_no_history_it_holds_the_current_heading(board, make_node):
    node = make_node("GapCrossing")
    board[keys.POSE] = (0.0, 0.0, 1.0)
    board[keys.LINE] = bits("00000")
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND] == pytest.approx((60.0, 60.0))


def test_it_crosses_at_the_obstacle_slow_downs_speed(board, make_node):
    node = make_node("GapCrossing", base_speed="60")
    drive_along(board, heading=0.0)
    board[keys.LINE] = bits("00000")
    board[keys.SPEED_SCALE] = 0.5
    tick(node)
    assert board[keys.COMMAND] == pytest.approx((30.0, 30.0), abs=1e-6)
