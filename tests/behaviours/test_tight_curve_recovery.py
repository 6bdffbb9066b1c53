"""TightCurveRecovery: recency-weighted outer history, error x9 toward the heavy side."""

from __future__ import annotations

import pytest
from py_trees.common import Status

from behaviours.helpers import bits, tick
from bt_linebot.agent import blackboard_keys as keys


def record(board, readings: list[str], step: float = 0.003) -> None:
    """Push readings (oldest first) into the ground history, one every ``step`` metres."""
    history = board[keys.GROUND_HISTORY]
    distance = board[keys.DISTANCE]
    for text in readings:
        distance += step
        history.push(bits(text), distance, 0.0, distance)
    board[keys.DISTANCE] = distance
    board[keys.LINE] = bits(readings[-1])


def test_line_lost_to_the_left_spins_left(board, make_node):
    node = make_node("TightCurveRecovery")
    record(board, ["00100"] * 20 + ["01100", "11000", "10000", "10000", "00000"])
    assert tick(node) is Status.RUNNING
    left, right = board[keys.COMMAND]
    # error -3 * 9 = -27: (60 - 19*27, 60 + 19*27), clipped later by ApplyMotors.
    assert left == pytest.approx(60.0 - 19.0 * 27.0)
    assert right == pytest.approx(60.0 + 19.0 * 27.0)


def test_line_lost_to_the_right_spins_right(board, make_node):
    node = make_node("TightCurveRecovery")
    record(board, ["00100"] * 20 + ["00110", "00011", "00001", "00001", "00000"])
    assert tick(node) is Status.RUNNING
    left, right = board[keys.COMMAND]
    assert left == pytest.approx(60.0 + 19.0 * 27.0)
    assert right == pytest.approx(60.0 - 19.0 * 27.0)


def test_no_recent_outer_detection_is_not_a_curve(board, make_node):
    node = make_node("TightCurveRecovery")
    record(board, ["00100"] * 30 + ["00000"])
    assert tick(node) is Status.FAILURE


def test_a_single_flipped_outer_bit_is_noise(board, make_node):
    node = make_node("TightCurveRecovery")
    record(board, ["00100"] * 30 + ["10100", "00100", "00000"])
    assert tick(node) is Status.FAILURE


def test_detections_farther_back_than_recent_distance_do_not_count(board, make_node):
    node = make_node("TightCurveRecovery", recent_distance="0.05")
    record(board, ["10000"] * 4 + ["00100"] * 30 + ["00000"], step=0.003)
    assert tick(node) is Status.FAILURE


def test_the_side_is_held_until_the_line_returns(board, make_node):
    node = make_node("TightCurveRecovery")
    record(board, ["00100"] * 20 + ["11000", "10000", "10000", "00000"])
    assert tick(node) is Status.RUNNING
    # Many readings without the line later, the weights have decayed: still the same side.
    record(board, ["00000"] * 90, step=0.0)
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND][0] < board[keys.COMMAND][1]
    board[keys.LINE] = bits("10000")
    assert tick(node) is Status.FAILURE


def test_interrupted_it_chooses_its_side_again(board, make_node):
    node = make_node("TightCurveRecovery")
    record(board, ["00100"] * 20 + ["11000", "10000", "10000", "00000"])
    assert tick(node) is Status.RUNNING
    node.stop(Status.INVALID)
    record(board, ["00100"] * 100 + ["00011", "00001", "00001", "00000"])
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND][0] > board[keys.COMMAND][1]


def test_a_line_across_the_bar_says_nothing_about_a_side(board, make_node):
    node = make_node("TightCurveRecovery")
    record(board, ["00100"] * 10 + ["11111", "11111", "11111", "00111"] + ["00100"] * 10 + ["00000"])
    assert tick(node) is Status.FAILURE


def test_no_clear_side_is_not_a_curve(board, make_node):
    node = make_node("TightCurveRecovery", dominance="2")
    record(board, ["00100"] * 10 + ["11000", "11000", "00100", "00011", "00011", "00000"])
    assert tick(node) is Status.FAILURE


def test_a_start_line_crossed_just_before_a_curve_does_not_hide_it(board, make_node):
    # Both outer sensors saw the start line: that weighs on neither side, so the curve just after counts.
    node = make_node("TightCurveRecovery")
    record(
        board, ["00100"] * 5 + ["11111"] * 6 + ["00100"] * 5 + ["01100", "11000", "10000", "10000", "00000"]
    )
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND][0] < board[keys.COMMAND][1]  # turning left


def test_min_weight_is_the_least_weight_that_counts(board, make_node):
    # Newest reading weighs 100 (the history's size), one older 99...: the left outer sensor saw the
    # line 1, 2 and 3 readings ago, 99 + 98 + 97 = 294.
    readings = ["00100"] * 20 + ["01100", "11000", "10000", "10000", "00000"]
    node = make_node("TightCurveRecovery", min_weight="294")
    record(board, readings)
    assert tick(node) is Status.RUNNING
    board[keys.GROUND_HISTORY].clear()
    node = make_node("TightCurveRecovery", min_weight="295")
    record(board, readings)
    assert tick(node) is Status.FAILURE


# A 90-degree corner to the left, then the line followed centred for 0.12 m, then a gap: the
# corner's outer detections are still recent, but the line ended under the middle of the bar.
CORNER_THEN_GAP = (
    ["00100"] * 10 + ["11110", "00000", "10000", "10000", "01000", "01100"] + ["00100"] * 40 + ["00000"]
)


def test_a_corner_driven_on_past_then_a_gap_is_not_a_curve_with_settled_distance(board, make_node):
    node = make_node("TightCurveRecovery", settled_distance="0.08", since_centre="false")
    record(board, CORNER_THEN_GAP)
    assert tick(node) is Status.FAILURE  # gap crossing holds the heading instead


def test_without_settled_distance_the_paper_spins_toward_the_corner(board, make_node):
    node = make_node("TightCurveRecovery", since_centre="false")
    record(board, CORNER_THEN_GAP)
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND][0] < board[keys.COMMAND][1]  # turning left


def test_with_settled_distance_a_line_leaving_through_the_outer_sensor_is_still_a_curve(board, make_node):
    node = make_node("TightCurveRecovery", settled_distance="0.08", since_centre="false")
    record(board, ["00100"] * 60 + ["01100", "11000", "10000", "10000", "00000"])
    assert tick(node) is Status.RUNNING


def test_a_line_that_swung_back_under_the_middle_left_on_its_newest_side(board, make_node):
    # Challenge 4, seed 3, competition tree at 5x wheel slip: out of a gap the bar met the line on
    # its right, swung over it and lost it on the left; the older right readings outweighed the left.
    texts = "00001 00001 00001 00001 00000 00001 00001 00001 00001 00000 00010 00010 00110 00110"
    texts += " 00100 01100 01100 11100 11100 11000 11000 01000 01000 00000"
    record(board, ["00100"] * 10 + texts.split(), step=0.004)
    assert tick(make_node("TightCurveRecovery")) is Status.RUNNING
    left, right = board[keys.COMMAND]
    assert left < right  # spins left, toward the line
    # The paper's weights alone: the older right readings weigh too much for a side to win.
    assert tick(make_node("TightCurveRecovery", since_centre="false")) is Status.FAILURE
