"""EncoderHealth: an encoder that stands still while its wheel is driven is dead; the model counts for it."""

from __future__ import annotations

import math

import pytest
from py_trees.common import Status

from behaviours.helpers import observation, tick
from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.robot.config import DEFAULT_ROBOT

PER_COUNT = DEFAULT_ROBOT.metres_per_count


def feed(board, node, time: float, encoders: tuple[int, int], commands=(60.0, 60.0)) -> tuple[int, int]:
    board[keys.OUTPUT] = commands  # what the tree sent last period
    board[keys.OBSERVATION] = observation(time=time, encoders=encoders)
    assert tick(node) is Status.SUCCESS
    return board[keys.OBSERVATION].encoders


def drive(board, node, steps: int, left_dead: bool, start: int = 0) -> tuple[int, int]:
    """Drive at command 60 both sides; the right encoder counts 15 a period, the left maybe not."""
    out = (0, 0)
    for k in range(start, start + steps):
        right = 15 * k
        out = feed(board, node, 0.01 * k, (0 if left_dead else right, right))
    return out


def test_both_encoders_counting_pass_unchanged(board, make_node):
    node = make_node("EncoderHealth")
    assert drive(board, node, 100, left_dead=False) == (15 * 99, 15 * 99)
    assert board[keys.HEALTH].labels() == []


def test_a_wheel_commanded_to_stand_still_is_not_a_dead_encoder(board, make_node):
    node = make_node("EncoderHealth")
    for k in range(100):
        feed(board, node, 0.01 * k, (0, 15 * k), commands=(0.0, 60.0))
    assert board[keys.HEALTH].labels() == []


def test_a_dead_encoder_is_noticed_and_counted_from_the_commands(board, make_node):
    node = make_node("EncoderHealth", dead_distance="0.02")
    left, right = drive(board, node, 100, left_dead=True)
    assert board[keys.HEALTH].labels() == ["encoder left dead"]
    # The model wheel at command 60 turns 0.38 m/s once spun up: about 15 counts a period, like the right.
    model_counts = 0.633 * 0.6 * 0.99 / PER_COUNT
    assert left == pytest.approx(model_counts, rel=0.1)
    assert right == 15 * 99


def test_an_encoder_that_counts_again_is_healthy_and_goes_on_without_a_jump(board, make_node):
    node = make_node("EncoderHealth")
    left, _ = drive(board, node, 100, left_dead=True)
    # It comes back, counting on from where it stopped (0).
    after = feed(board, node, 1.0, (15, 1500))
    assert board[keys.HEALTH].labels() == []
    assert after[0] == pytest.approx(left + 15, abs=20)


def test_a_dead_right_encoder_counts_its_own_wheel_s_model_travel(board, make_node):
    # Left at command 80 counting, right at 40 dead: the right count is the right model wheel's travel
    # (first order from rest: target * (t - tau * (1 - exp(-t / tau))), the model's exact response).
    node = make_node("EncoderHealth", dead_distance="0.02", min_counts="20")
    robot = DEFAULT_ROBOT
    for k in range(101):
        left, right = feed(board, node, 0.01 * k, (20 * k, 0), commands=(80.0, 40.0))
        assert left == 20 * k  # the healthy one passes untouched
    assert board[keys.HEALTH].labels() == ["encoder right dead"]
    t, tau, target = 1.0, robot.motor_time_constant, 0.4 * robot.speed_at_100
    assert right == pytest.approx(target * (t - tau * (1 - math.exp(-t / tau))) / PER_COUNT, abs=2)


def test_after_a_recovery_the_counts_go_on_from_the_estimate_every_period(board, make_node):
    node = make_node("EncoderHealth")
    drive(board, node, 100, left_dead=True)
    back = feed(board, node, 1.0, (15, 1500))  # counting again, from where it stopped
    assert board[keys.HEALTH].history[-1] == (1.0, "encoder left", "")  # healthy again, then
    for k in range(1, 20):  # both count: the left one's counts continue from the estimate
        assert feed(board, node, 1.0 + 0.01 * k, (15 + 15 * k, 1500 + 15 * k)) == (
            back[0] + 15 * k,
            1500 + 15 * k,
        )
    assert back[0] > 1000  # the estimate, not the raw count (15)
