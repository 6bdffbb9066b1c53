"""FollowLine: P control on the mean weight of the sensors that see the line."""

from __future__ import annotations

import py_trees
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from py_trees.common import Status

from behaviours.helpers import Board, bits, tick
from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.blackboard_keys import seed_blackboard
from bt_linebot.agent.tree_loader import load_tree_from_string
from bt_linebot.errors import TreeError
from bt_linebot.robot.config import DEFAULT_ROBOT


@pytest.mark.parametrize(
    ("line", "error"),
    [("00100", 0.0), ("11100", -4.0 / 3.0), ("00001", 3.0), ("01100", -0.5), ("11111", 0.0)],
)
def test_the_command_is_base_plus_and_minus_kp_times_the_mean_weight(board, make_node, line, error):
    node = make_node("FollowLine")
    board[keys.LINE] = bits(line)
    assert tick(node) is Status.RUNNING
    left, right = board[keys.COMMAND]
    assert left == pytest.approx(60.0 + 19.0 * error)
    assert right == pytest.approx(60.0 - 19.0 * error)


def test_line_on_the_left_slows_the_left_wheel(board, make_node):
    node = make_node("FollowLine")
    board[keys.LINE] = bits("10000")
    tick(node)
    left, right = board[keys.COMMAND]
    assert left < right


def test_ports_change_the_gain_and_speed(board, make_node):
    node = make_node("FollowLine", kp="10", base_speed="40")
    board[keys.LINE] = bits("00010")
    tick(node)
    assert board[keys.COMMAND] == pytest.approx((50.0, 30.0))


def test_the_speed_scale_halves_the_whole_command(board, make_node):
    node = make_node("FollowLine")
    board[keys.LINE] = bits("00010")
    board[keys.SPEED_SCALE] = 0.5
    tick(node)
    assert board[keys.COMMAND] == pytest.approx((0.5 * 79.0, 0.5 * 41.0))


def test_no_line_fails_and_writes_nothing(board, make_node):
    node = make_node("FollowLine")
    board[keys.LINE] = bits("00000")
    board[keys.COMMAND] = (1.0, 2.0)
    assert tick(node) is Status.FAILURE
    assert board[keys.COMMAND] == (1.0, 2.0)


def test_interrupted_while_running_it_resumes_cleanly(board, make_node):
    node = make_node("FollowLine")
    board[keys.LINE] = bits("00100")
    assert tick(node) is Status.RUNNING
    node.stop(Status.INVALID)
    assert node.status is Status.INVALID
    board[keys.LINE] = bits("00110")
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND] == pytest.approx((69.5, 50.5))


@settings(max_examples=40, deadline=None)
@given(st.tuples(*[st.booleans()] * 5).filter(any))
def test_a_mirrored_line_mirrors_the_command(line):
    py_trees.blackboard.Blackboard.clear()
    seed_blackboard(DEFAULT_ROBOT)
    board = Board()
    node = load_tree_from_string(
        '<root BTCPP_format="4"><BehaviorTree ID="T"><FollowLine name="f"/></BehaviorTree></root>'
    )
    node.setup()
    board[keys.LINE] = line
    tick(node)
    left, right = board[keys.COMMAND]
    board[keys.LINE] = tuple(reversed(line))
    tick(node)
    assert board[keys.COMMAND] == pytest.approx((right, left))
    assert left + right == pytest.approx(120.0)


def test_ticked_without_setup_it_reads_its_ports_on_the_first_tick(board):
    # A tree ticked without BehaviourTree.setup(): the ports are read on the first tick instead.
    xml = (
        '<root BTCPP_format="4" main_tree_to_execute="T"><BehaviorTree ID="T">'
        '<FollowLine name="f" kp="25" base_speed="50"/></BehaviorTree></root>'
    )
    node = load_tree_from_string(xml, source="t.xml")
    board[keys.LINE] = bits("00001")
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND] == pytest.approx((50.0 + 25.0 * 3.0, 50.0 - 25.0 * 3.0))


@pytest.mark.parametrize("weights", ["-3;-1;0;1", "-3;-1;0;1;3;5"])
def test_one_weight_per_sensor_or_a_located_error(make_node, weights):
    with pytest.raises(TreeError) as caught:
        make_node("FollowLine", weights=weights)
    count = len(weights.split(";"))
    assert f"port 'weights' needs 5 values (one per sensor, leftmost first), got {count}" in str(caught.value)
