"""StopOnStartLine at its edges: a goal of no laps, a crawl, and exact distances and speeds."""

from __future__ import annotations

from py_trees.common import Status

from behaviours.helpers import tick
from bt_linebot.agent import blackboard_keys as keys


def after_the_last_lap(board, travelled: float, v: float) -> None:
    board[keys.LAPS] = 1
    board[keys.LAP_DISTANCE] = 10.0
    board[keys.DISTANCE] = 10.0 + travelled
    board[keys.SPEED] = (v, 0.0)
    board[keys.COMMAND] = (50.0, 50.0)


def test_a_goal_of_no_laps_stops_on_the_start_line_from_the_start(board, make_node):
    node = make_node("StopOnStartLine", laps_total="0")
    assert tick(node) is Status.RUNNING  # driving on to the line, at least min_command
    assert board[keys.COMMAND] == (30.0, 30.0)
    board[keys.DISTANCE] = 0.08
    tick(node)
    assert board[keys.COMMAND] == (0.0, 0.0)
    assert tick(node) is Status.SUCCESS
    assert board[keys.DONE] is True


def test_at_a_crawl_it_drives_the_whole_stop_offset(board, make_node):
    node = make_node("StopOnStartLine", laps_total="1", stop_offset="0.08")
    after_the_last_lap(board, 0.02, v=0.0)  # no coast to come
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND] == (50.0, 50.0)


def test_it_brakes_at_exactly_stop_offset(board, make_node):
    node = make_node("StopOnStartLine", laps_total="1", stop_offset="0.0625")
    after_the_last_lap(board, 0.0625, v=0.0)
    tick(node)
    assert board[keys.COMMAND] == (0.0, 0.0)


def test_at_exactly_rest_speed_it_is_still_moving(board, make_node):
    node = make_node("StopOnStartLine", laps_total="1", rest_speed="0.005")
    after_the_last_lap(board, 0.5, v=0.005)
    assert tick(node) is Status.RUNNING
    assert board[keys.DONE] is False
