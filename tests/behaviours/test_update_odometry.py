"""UpdateOdometry: (x, y, heading) from encoder counts and the nominal constants."""

from __future__ import annotations

import math

import pytest
from py_trees.common import Status

from behaviours.helpers import observation, tick
from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.robot.config import DEFAULT_ROBOT

COUNTS_PER_METRE = 1.0 / DEFAULT_ROBOT.metres_per_count


def feed(board, node, encoders: tuple[int, int], time: float) -> Status:
    board[keys.OBSERVATION] = observation(time=time, encoders=encoders)
    return tick(node)


def test_the_first_reading_is_the_reference(board, make_node):
    node = make_node("UpdateOdometry")
    assert feed(board, node, (500, 700), 0.0) is Status.SUCCESS
    assert board[keys.POSE] == (0.0, 0.0, 0.0)
    assert board[keys.DISTANCE] == 0.0


def test_equal_counts_drive_straight(board, make_node):
    node = make_node("UpdateOdometry")
    feed(board, node, (0, 0), 0.0)
    counts = round(0.1 * COUNTS_PER_METRE)
    feed(board, node, (counts, counts), 0.01)
    x, y, heading = board[keys.POSE]
    assert x == pytest.approx(0.1, abs=1e-3)
    assert y == pytest.approx(0.0) and heading == pytest.approx(0.0)
    assert board[keys.DISTANCE] == pytest.approx(0.1, abs=1e-3)
    assert board[keys.SPEED][0] == pytest.approx(10.0, rel=1e-2)


def test_opposite_counts_rotate_in_place(board, make_node):
    node = make_node("UpdateOdometry")
    feed(board, node, (0, 0), 0.0)
    # A quarter turn counter-clockwise: each wheel travels wheel_base * pi / 4.
    arc = DEFAULT_ROBOT.wheel_base * math.pi / 4
    counts = round(arc * COUNTS_PER_METRE)
    for i in range(1, 11):
        feed(board, node, (-(counts * i // 10), counts * i // 10), 0.01 * i)
    x, y, heading = board[keys.POSE]
    assert heading == pytest.approx(math.pi / 2, abs=0.01)
    assert math.hypot(x, y) < 1e-6


def test_a_circle_comes_back_to_the_start(board, make_node):
    node = make_node("UpdateOdometry")
    feed(board, node, (0, 0), 0.0)
    left = right = 0
    for i in range(1, 401):  # left wheel slower: a counter-clockwise circle
        left += 10
        right += 14
        feed(board, node, (left, right), 0.01 * i)
    radius = DEFAULT_ROBOT.wheel_base / 2 * (14 + 10) / (14 - 10)
    circumference = 2 * math.pi * radius
    travelled = board[keys.DISTANCE]
    assert travelled == pytest.approx(400 * 12 * DEFAULT_ROBOT.metres_per_count)
    x, y, _ = board[keys.POSE]
    angle = travelled / radius
    assert (x, y) == pytest.approx((radius * math.sin(angle), radius * (1 - math.cos(angle))), abs=1e-4)
    assert circumference > 0


def test_interrupted_it_keeps_integrating_from_the_last_counts(board, make_node):
    node = make_node("UpdateOdometry")
    feed(board, node, (0, 0), 0.0)
    node.stop(Status.INVALID)
    counts = round(0.05 * COUNTS_PER_METRE)
    feed(board, node, (counts, counts), 0.01)
    assert board[keys.POSE][0] == pytest.approx(0.05, abs=1e-3)


def test_reset_state_forgets_the_previous_run(board, make_node):
    node = make_node("UpdateOdometry")
    feed(board, node, (1000, 1000), 0.0)
    node.reset_state()
    feed(board, node, (5000, 5000), 0.01)  # a new run's first reading: only a reference
    assert board[keys.POSE] == (0.0, 0.0, 0.0)


@pytest.mark.parametrize("omega_sign", [1, -1])
def test_the_heading_stays_within_a_half_turn_either_side(board, make_node, omega_sign):
    # Spinning past +-pi (anticlockwise and clockwise): the heading wraps into (-pi, pi].
    node = make_node("UpdateOdometry")
    board[keys.POSE] = (0.0, 0.0, omega_sign * (math.pi - 0.05))
    feed(board, node, (0, 0), 0.0)
    counts = round(DEFAULT_ROBOT.wheel_base * 0.05 * COUNTS_PER_METRE)  # 0.1 rad a period
    feed(board, node, (-omega_sign * counts, omega_sign * counts), 0.01)
    heading = board[keys.POSE][2]
    assert -math.pi < heading <= math.pi
    assert heading == pytest.approx(-omega_sign * (math.pi - 0.05), abs=0.01)


@pytest.mark.parametrize("start", [math.pi, -math.pi])
def test_a_heading_of_a_half_turn_is_pi_not_minus_pi(board, make_node, start):
    node = make_node("UpdateOdometry")
    board[keys.POSE] = (0.0, 0.0, start)
    feed(board, node, (0, 0), 0.0)
    feed(board, node, (10, 10), 0.01)  # straight on: no change of heading
    assert board[keys.POSE][2] == math.pi


def test_the_speeds_are_per_second_of_the_period(board, make_node):
    # A run whose clock does not start at zero; a quarter turn in half a second.
    node = make_node("UpdateOdometry")
    feed(board, node, (0, 0), 3.0)
    arc = DEFAULT_ROBOT.wheel_base * math.pi / 4
    counts = round(arc * COUNTS_PER_METRE)
    feed(board, node, (-counts, counts), 3.5)
    v, omega = board[keys.SPEED]
    assert v == pytest.approx(0.0, abs=1e-9)
    assert omega == pytest.approx((math.pi / 2) / 0.5, rel=0.01)


def test_a_repeated_time_stamp_leaves_the_speeds(board, make_node):
    node = make_node("UpdateOdometry")
    feed(board, node, (0, 0), 0.0)
    feed(board, node, (100, 100), 0.01)
    speeds = board[keys.SPEED]
    feed(board, node, (100, 100), 0.01)
    assert board[keys.SPEED] == speeds
