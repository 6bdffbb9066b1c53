"""RotateInPlace: spin by an angle measured by odometry, ended early by the motor lag."""

from __future__ import annotations

import math

import pytest
from py_trees.common import Status

from behaviours.helpers import spin, spin_until_done, tick
from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.robot.config import DEFAULT_ROBOT


def test_rotating_right_commands_left_forward_right_back(board, make_node):
    node = make_node("RotateInPlace", angle="-90", speed="50")
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND] == (50.0, -50.0)


def test_succeeds_once_the_angle_less_the_coast_is_reached(board, make_node):
    node = make_node("RotateInPlace", angle="90")
    omega = 2.0
    coast = omega * DEFAULT_ROBOT.motor_time_constant
    steps_needed = math.ceil((math.pi / 2 - coast) / (omega * 0.01))
    spin(board, node, omega, steps_needed - 2)
    assert node.status is Status.RUNNING
    spin(board, node, omega, 3)
    assert node.status is Status.SUCCESS
    assert board[keys.COMMAND] == (0.0, 0.0)


def test_a_half_turn_across_the_heading_wrap(board, make_node):
    board[keys.POSE] = (0.0, 0.0, math.pi - 0.05)
    node = make_node("RotateInPlace", angle="180")
    turned = spin_until_done(board, node, 3.0)
    assert node.status is Status.SUCCESS
    assert turned > math.pi - 3.0 * 0.07 - 0.05


def test_interrupted_it_measures_afresh(board, make_node):
    node = make_node("RotateInPlace", angle="90")
    spin(board, node, 2.0, 50)  # about 57 degrees
    assert node.status is Status.RUNNING
    node.stop(Status.INVALID)
    spin(board, node, 2.0, 50)
    assert node.status is Status.RUNNING  # 57 more, not 114 in total


def test_an_eighth_of_a_turn_left_turns_left_until_done(board, make_node):
    node = make_node("RotateInPlace", angle="45", speed="50")
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND] == (-50.0, 50.0)
    turned = spin_until_done(board, node, 2.0)
    assert node.status is Status.SUCCESS
    assert math.radians(45) - 2.0 * 0.07 - 0.03 <= turned <= math.radians(45)


@pytest.mark.parametrize("angle", [90.0, -90.0])
def test_reaching_the_angle_exactly_is_done(board, make_node, angle):
    node = make_node("RotateInPlace", angle=str(angle))
    tick(node)  # starts at heading 0
    board[keys.POSE] = (0.0, 0.0, math.radians(angle))  # a period later, and no longer turning
    board[keys.SPEED] = (0.0, 0.0)
    assert tick(node) is Status.SUCCESS


def test_a_coast_away_from_the_target_does_not_delay_the_end(board, make_node):
    # Still turning left (from before) when a right turn's angle is reached: only a coast toward
    # the target ends a rotation early, one away from it is not waited out.
    node = make_node("RotateInPlace", angle="-90")
    tick(node)
    board[keys.POSE] = (0.0, 0.0, -math.pi / 2)
    board[keys.SPEED] = (0.0, 2.0)
    assert tick(node) is Status.SUCCESS
