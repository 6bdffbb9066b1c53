"""WheelSlipHealth: odometry turning steadily on a straight is a slipping wheel; its counts are scaled."""

from __future__ import annotations

import math

import pytest
from py_trees.common import Status

from behaviours.helpers import bits, observation, tick
from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.robot.config import DEFAULT_ROBOT

PER_COUNT = DEFAULT_ROBOT.metres_per_count
STEP = 0.004  # metres of ground travel a period


class Robot:
    """Counts for a robot driving on the ground, its left wheel turning ``1 / (1 - slip)`` times too far."""

    def __init__(self, board, node, slip: float = 0.0) -> None:
        self.board, self.node, self.slip = board, node, slip
        self.left = self.right = 0.0
        self.time = 0.0

    def drive(self, metres: float, line: str = "00100", turn_per_metre: float = 0.0) -> tuple[int, int]:
        """Drive ``metres`` on the ground (turning left ``turn_per_metre`` rad/m truly), the line as given."""
        out = (0, 0)
        for _ in range(round(metres / STEP)):
            half = 0.5 * turn_per_metre * STEP * DEFAULT_ROBOT.wheel_base
            self.left += (STEP - half) / (1.0 - self.slip)
            self.right += STEP + half
            self.time += 0.01
            counts = (math.floor(self.left / PER_COUNT), math.floor(self.right / PER_COUNT))
            self.board[keys.OBSERVATION] = observation(time=self.time, line=bits(line), encoders=counts)
            assert tick(self.node) is Status.SUCCESS
            out = self.board[keys.OBSERVATION].encoders
        return out


def beliefs(board) -> list[str]:
    return board[keys.HEALTH].labels()


def test_a_robot_without_slip_passes_its_counts_untouched(board, make_node):
    robot = Robot(board, make_node("WheelSlipHealth"))
    for _ in range(4):
        robot.drive(0.6)
        robot.drive(0.2, line="01000", turn_per_metre=3.0)  # a curve
    assert beliefs(board) == []
    left, right = robot.drive(0.1)
    assert (left, right) == (math.floor(robot.left / PER_COUNT), math.floor(robot.right / PER_COUNT))


def test_a_left_wheel_slipping_five_percent_is_measured_on_the_straights(board, make_node):
    robot = Robot(board, make_node("WheelSlipHealth", evidence_distance="1.0"), slip=0.05)
    robot.drive(0.7)
    robot.drive(0.05, line="00000")  # the straight ends: 0.5 m measured (trimmed), not enough yet
    robot.drive(0.7)
    robot.drive(0.05, line="00000")
    assert beliefs(board) == []  # 1 m, but two straights only
    robot.drive(0.7)
    robot.drive(0.05, line="00000")
    assert beliefs(board) == ["wheel left slip 0.05"]
    # From now on the left counts are the ground's travel: the same as the right's on a straight.
    before = board[keys.OBSERVATION].encoders
    after = robot.drive(0.5)
    assert after[0] - before[0] == pytest.approx(after[1] - before[1], abs=3)


def test_the_pose_since_the_start_is_corrected_when_the_slip_is_believed(board, make_node):
    robot = Robot(board, make_node("WheelSlipHealth"), slip=0.05)
    for _ in range(2):
        robot.drive(0.6)
        robot.drive(0.004, line="00000")
    robot.drive(0.6)
    board[keys.POSE] = (1.7, -0.3, -0.55)  # what odometry made of the 1.8 m: it turned right
    robot.drive(0.004, line="00000")
    x, y, heading = board[keys.POSE]
    assert heading == pytest.approx(0.0, abs=0.02)  # integrated again on the scaled counts
    assert x == pytest.approx(1.81, abs=0.02) and y == pytest.approx(0.0, abs=0.02)


def test_curves_are_not_taken_for_slip(board, make_node):
    robot = Robot(board, make_node("WheelSlipHealth", max_turn_rate="30"))
    for _ in range(4):
        robot.drive(0.6, turn_per_metre=1.0)  # 57 degrees a metre with the line under the centre
        robot.drive(0.05, line="00000")
    assert beliefs(board) == []


def test_reset_forgets_the_slip(board, make_node):
    node = make_node("WheelSlipHealth")
    robot = Robot(board, node, slip=0.05)
    for _ in range(3):
        robot.drive(0.6)
        robot.drive(0.05, line="00000")
    assert beliefs(board) == ["wheel left slip 0.05"]
    node.reset_state()
    fresh = Robot(board, node)
    assert fresh.drive(0.1) == (math.floor(fresh.left / PER_COUNT), math.floor(fresh.right / PER_COUNT))


def test_straights_that_disagree_are_curves_left_in_not_slip(board, make_node):
    robot = Robot(board, make_node("WheelSlipHealth", agreement="4", evidence_distance="1.0"))
    for degrees in (2.0, 10.0, 18.0, 26.0):  # what curves leave in a stretch: it scatters
        robot.drive(0.7, turn_per_metre=math.radians(degrees))
        robot.drive(0.05, line="00000")
    assert beliefs(board) == []  # the median, 10 degrees a metre (slip 0.03), has no straights agreeing


def test_two_stretches_of_one_gentle_arc_are_not_enough(board, make_node):
    robot = Robot(board, make_node("WheelSlipHealth", evidence_distance="1.0"))
    robot.drive(0.7)
    robot.drive(0.05, line="00000")
    for _ in range(2):  # 21 degrees a metre, the line under the centre: a weak motor's easy arc
        robot.drive(1.2, turn_per_metre=math.radians(21.0))
        robot.drive(0.05, line="00000")
    assert beliefs(board) == []
