"""StopOnStartLine: after the last lap, drive the axle onto the line and stop."""

from __future__ import annotations

from py_trees.common import Status

from behaviours.helpers import tick
from bt_linebot.agent import blackboard_keys as keys


def test_not_before_the_last_lap(board, make_node):
    node = make_node("StopOnStartLine", laps_total="3")
    board[keys.LAPS] = 2
    assert tick(node) is Status.FAILURE


def test_never_when_the_goal_does_not_stop(board, make_node):
    node = make_node("StopOnStartLine", laps_total="-1")
    board[keys.LAPS] = 9
    assert tick(node) is Status.FAILURE


def test_drives_on_to_the_line_then_stops_and_waits_for_rest(board, make_node):
    node = make_node("StopOnStartLine", laps_total="2")
    board[keys.LAPS] = 2
    board[keys.LAP_DISTANCE] = 10.0
    board[keys.DISTANCE] = 10.01
    board[keys.SPEED] = (0.38, 0.0)
    board[keys.COMMAND] = (70.0, 50.0)
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND] == (60.0, 60.0)  # straight on at the same speed
    # 0.08 m less the lag's coast (0.38 m/s * 70 ms = 2.7 cm): stop at 5.3 cm.
    board[keys.DISTANCE] = 10.06
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND] == (0.0, 0.0)
    assert board[keys.DONE] is False
    board[keys.SPEED] = (0.001, 0.0)
    assert tick(node) is Status.SUCCESS
    assert board[keys.DONE] is True
    board[keys.DISTANCE] = 10.5
    assert tick(node) is Status.SUCCESS
    assert board[keys.COMMAND] == (0.0, 0.0)  # stays stopped


def test_interrupted_while_braking_it_keeps_braking(board, make_node):
    node = make_node("StopOnStartLine", laps_total="1")
    board[keys.LAPS] = 1
    board[keys.DISTANCE] = 0.2
    board[keys.LAP_DISTANCE] = 0.1
    board[keys.SPEED] = (0.2, 0.0)
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND] == (0.0, 0.0)
    node.stop(Status.INVALID)
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND] == (0.0, 0.0)
