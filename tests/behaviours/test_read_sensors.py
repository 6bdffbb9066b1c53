"""ReadSensors: the observation becomes line bits, ranges, time and a history entry."""

from __future__ import annotations

from py_trees.common import Status

from behaviours.helpers import bits, observation, tick
from bt_linebot.agent import blackboard_keys as keys


def test_publishes_the_readings(board, make_node):
    node = make_node("ReadSensors")
    board[keys.OBSERVATION] = observation(time=1.25, line=bits("01100"), ranges=(30, 12, 80))
    assert tick(node) is Status.SUCCESS
    assert board[keys.TIME] == 1.25
    assert board[keys.LINE] == bits("01100")
    assert board[keys.RANGES] == (30, 12, 80)


def test_pushes_the_bits_with_the_odometry_into_the_history(board, make_node):
    node = make_node("ReadSensors")
    board[keys.POSE] = (0.5, -0.2, 1.0)
    board[keys.DISTANCE] = 0.7
    board[keys.OBSERVATION] = observation(line=bits("10001"))
    tick(node)
    history = board[keys.GROUND_HISTORY]
    assert history.count == 1
    assert history.newest() == bits("10001")
    assert history.last_seen[0] == 0.7 and history.last_seen[4] == 0.7
    assert history.position_back(0.0) == (0.5, -0.2)


def test_the_history_keeps_the_configured_number_of_readings(board, make_node):
    node = make_node("ReadSensors", history_size="3")
    for i in range(5):
        board[keys.OBSERVATION] = observation(line=bits("00100" if i < 4 else "11111"))
        tick(node)
    history = board[keys.GROUND_HISTORY]
    assert history.size == 3 and history.count == 3
    assert history.newest() == bits("11111")


def test_interrupted_it_keeps_the_history(board, make_node):
    node = make_node("ReadSensors")
    board[keys.OBSERVATION] = observation(line=bits("10000"))
    tick(node)
    node.stop(Status.INVALID)
    board[keys.OBSERVATION] = observation(line=bits("00001"))
    tick(node)
    history = board[keys.GROUND_HISTORY]
    assert history.count == 2 and history.newest(1) == bits("10000")


def test_reset_state_starts_an_empty_history(board, make_node):
    node = make_node("ReadSensors")
    tick_with = observation(line=bits("10000"))
    board[keys.OBSERVATION] = tick_with
    tick(node)
    node.reset_state()
    assert board[keys.GROUND_HISTORY].count == 0
