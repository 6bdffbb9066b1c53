"""LapCheck: a perpendicular line near the start position counts a lap and re-anchors odometry."""

from __future__ import annotations

import math

import pytest
from py_trees.common import Status

from behaviours.helpers import bits, tick
from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.robot.config import DEFAULT_ROBOT

AHEAD = DEFAULT_ROBOT.line_sensor_ahead


def cross_bar(board, x: float, y: float, heading: float, travelled: float) -> None:
    """The robot at (x, y) after ``travelled`` metres has just driven over a perpendicular bar."""
    history = board[keys.GROUND_HISTORY]
    base = travelled - 0.02
    for i, text in enumerate(["00100", "11111", "11111", "01110"]):
        history.push(bits(text), x, y, base + 0.005 * i)
    board[keys.DISTANCE] = travelled
    board[keys.POSE] = (x, y, heading)


def test_the_start_line_counts_a_lap_and_reanchors(board, make_node):
    node = make_node("LapCheck")
    # The start line is 0.10 m behind the start; the bar is over it with odometry 3 cm off.
    cross_bar(board, x=-0.10 - AHEAD + 0.03, y=0.02, heading=0.05, travelled=6.5)
    assert tick(node) is Status.SUCCESS
    assert board[keys.LAPS] == 1
    assert board[keys.LAP_DISTANCE] == 6.5
    x, y, heading = board[keys.POSE]
    assert (x, y, heading) == pytest.approx((-0.10 - AHEAD, 0.0, 0.0))


def test_a_cross_elsewhere_is_not_a_lap(board, make_node):
    node = make_node("LapCheck")
    cross_bar(board, x=1.5, y=0.8, heading=0.0, travelled=3.0)
    tick(node)
    assert board[keys.LAPS] == 0
    assert board[keys.POSE] == (1.5, 0.8, 0.0)


def test_without_drift_the_tolerance_is_the_papers_12_5_cm(board, make_node):
    node = make_node("LapCheck", drift_per_metre="0")
    cross_bar(board, x=-0.10 - AHEAD + 0.13, y=0.0, heading=0.0, travelled=6.5)
    tick(node)
    assert board[keys.LAPS] == 0
    node = make_node("LapCheck", start_tolerance="0.20", drift_per_metre="0")
    tick(node)
    assert board[keys.LAPS] == 1


def test_a_lap_counts_with_the_odometry_drifted_by_wheel_slip(board, make_node):
    """At 5x wheel slip the odometry heading turns about 10 degrees in a lap of 8 m, and the position
    it reports on the start line is 0.2-0.3 m off: the tolerance grows with the travel since the last
    anchor (0.125 m + 0.05 m per metre, at most 0.5 m)."""
    node = make_node("LapCheck")
    cross_bar(board, x=-0.10 - AHEAD + 0.05, y=0.28, heading=math.radians(-10), travelled=7.9)
    tick(node)
    assert board[keys.LAPS] == 1
    assert board[keys.POSE] == pytest.approx((-0.10 - AHEAD, 0.0, 0.0))  # re-anchored, heading snapped


def test_the_tolerance_grows_with_the_travel_since_the_last_lap(board, make_node):
    node = make_node("LapCheck")
    board[keys.LAP_DISTANCE] = 5.0
    # 0.25 m off: beyond the 0.175 m that 1.0 m of travel allows ...
    cross_bar(board, x=-0.10 - AHEAD + 0.25, y=0.0, heading=0.0, travelled=6.0)
    tick(node)
    assert board[keys.LAPS] == 0
    # ... within the 0.30 m of 3.5 m.
    cross_bar(board, x=-0.10 - AHEAD + 0.25, y=0.0, heading=0.0, travelled=8.5)
    tick(node)
    assert board[keys.LAPS] == 1


def test_a_missed_lap_is_not_the_last_one_counted(board, make_node):
    """The start line missed once (odometry 0.55 m off after 8 m, beyond the 0.525 m allowed), the next
    pass still counts: the tolerance keeps growing until the next anchor."""
    node = make_node("LapCheck", max_tolerance="0.6")
    cross_bar(board, x=-0.10 - AHEAD + 0.55, y=0.0, heading=0.0, travelled=8.0)
    tick(node)
    assert board[keys.LAPS] == 0
    cross_bar(board, x=-0.10 - AHEAD, y=0.55, heading=0.2, travelled=16.0)
    tick(node)
    assert board[keys.LAPS] == 1


def test_the_tolerance_stops_growing_at_max_tolerance(board, make_node):
    node = make_node("LapCheck")
    cross_bar(board, x=-0.10 - AHEAD + 0.55, y=0.0, heading=0.0, travelled=40.0)
    tick(node)
    assert board[keys.LAPS] == 0


@pytest.mark.parametrize("heading", [math.radians(50), math.radians(-90), math.radians(135), math.pi])
def test_a_line_crossed_another_way_is_a_cross_not_the_start_line(board, make_node, heading):
    """A diagonal crossing (45/135 degrees), a bar on a side of the track or the start line crossed the
    wrong way: not a lap, however close the odometry puts it to the start line."""
    node = make_node("LapCheck")
    cross_bar(
        board,
        x=-0.10 - AHEAD * math.cos(heading),
        y=-AHEAD * math.sin(heading),
        heading=heading,
        travelled=7.0,
    )
    tick(node)
    assert board[keys.LAPS] == 0


def test_not_all_sensors_is_not_a_perpendicular_line(board, make_node):
    node = make_node("LapCheck")
    history = board[keys.GROUND_HISTORY]
    for i, text in enumerate(["00100", "11100", "11100", "00100"]):  # a branch to the left only
        history.push(bits(text), 0.0, 0.0, 6.48 + 0.005 * i)
    board[keys.DISTANCE] = 6.5
    board[keys.POSE] = (-0.10 - AHEAD, 0.0, 0.0)
    tick(node)
    assert board[keys.LAPS] == 0


def test_a_second_detection_right_after_a_lap_is_ignored(board, make_node):
    node = make_node("LapCheck")
    cross_bar(board, x=-0.10 - AHEAD, y=0.0, heading=0.0, travelled=6.5)
    tick(node)
    cross_bar(board, x=-0.10 - AHEAD, y=0.0, heading=math.pi, travelled=6.7)  # turned around on it
    tick(node)
    assert board[keys.LAPS] == 1


def test_after_turning_around_the_heading_snaps_to_the_reverse(board, make_node):
    node = make_node("LapCheck")
    board[keys.TURNED] = 1
    cross_bar(board, x=-0.10 + AHEAD, y=0.01, heading=math.pi - 0.1, travelled=6.5)
    tick(node)
    assert board[keys.LAPS] == 1
    assert board[keys.POSE] == pytest.approx((-0.10 + AHEAD, 0.0, math.pi))


def test_interrupted_it_still_counts_the_next_lap(board, make_node):
    node = make_node("LapCheck")
    tick(node)
    node.stop(Status.INVALID)
    cross_bar(board, x=-0.10 - AHEAD, y=0.0, heading=0.0, travelled=6.5)
    tick(node)
    assert board[keys.LAPS] == 1


def test_nothing_counts_round_an_obstacle_and_just_after(board, make_node):
    node = make_node("LapCheck", after_obstacle="0.15")
    board[keys.OBSTACLE_ACTIVE] = True
    cross_bar(board, x=-0.10 - AHEAD, y=0.0, heading=0.0, travelled=6.5)
    tick(node)
    assert board[keys.LAPS] == 0
    board[keys.OBSTACLE_ACTIVE] = False
    cross_bar(board, x=-0.10 - AHEAD, y=0.0, heading=0.0, travelled=6.6)
    tick(node)
    assert board[keys.LAPS] == 0  # 0.10 m after: still waiting
    cross_bar(board, x=-0.10 - AHEAD, y=0.0, heading=0.0, travelled=6.7)
    tick(node)
    assert board[keys.LAPS] == 1


def test_the_ground_history_moves_with_the_re_anchored_pose(board, make_node):
    """Positions recorded before the lap are carried into the new frame (the same rigid motion)."""
    node = make_node("LapCheck")
    history = board[keys.GROUND_HISTORY]
    x, y, heading = -0.10 - AHEAD + 0.03, 0.02, 0.05
    # 10 cm of travel along the old heading, then the bar.
    for i in range(20):
        back = 0.10 - 0.005 * i
        history.push(
            bits("00100"), x - back * math.cos(heading), y - back * math.sin(heading), 6.38 + 0.005 * i
        )
    cross_bar(board, x=x, y=y, heading=heading, travelled=6.5)
    before = history.position_back(0.10)
    assert before is not None
    assert tick(node) is Status.SUCCESS
    new_x, new_y, new_heading = board[keys.POSE]
    assert new_heading == 0.0
    turn = new_heading - heading
    rx, ry = before[0] - x, before[1] - y
    expected = (
        new_x + rx * math.cos(turn) - ry * math.sin(turn),
        new_y + rx * math.sin(turn) + ry * math.cos(turn),
    )
    assert history.position_back(0.10) == pytest.approx(expected, abs=1e-9)
    assert expected != pytest.approx(before, abs=1e-3)  # the frame did move


def test_a_sharp_corner_swept_with_flipped_bits_is_not_a_perpendicular_line(board, make_node):
    """Challenge 3 at 5x line flips: coming down the last side, the bar meets the corner's leg
    (``11110``), turns onto it seeing one sensor at a time, and a flipped bit lights the last one;
    every sensor saw the line within the window, never more than four... here three at once."""
    node = make_node("LapCheck", min_lit="4")
    history = board[keys.GROUND_HISTORY]
    x, y = -0.10 - AHEAD + 0.30, 0.0  # within the tolerance that 8 m of travel allows
    for i, text in enumerate(["00100", "11100", "11100", "00000", "10000", "10001", "11000"]):
        history.push(bits(text), x, y, 7.96 + 0.005 * i)
    board[keys.DISTANCE] = 7.99
    board[keys.POSE] = (x, y, 0.0)
    tick(node)
    assert board[keys.LAPS] == 0
    history.push(bits("11110"), x, y, 7.995)  # four at once: the start line, one bit flipped off
    history.push(bits("11111"), x, y, 7.999)
    board[keys.DISTANCE] = 7.999
    tick(node)
    assert board[keys.LAPS] == 1


def test_four_sensors_at_a_corner_and_one_flipped_bit_are_not_a_perpendicular_line(board, make_node):
    """Challenge 3, seed 13 at 5x line flips: 0.4 m before the start line the bar sweeps the last
    sharp corner, four sensors at once (``11110``), and a flipped bit lights the fifth once: every
    sensor within the window and four in one reading, but the fifth in one reading only."""
    node = make_node("LapCheck")
    history = board[keys.GROUND_HISTORY]
    x, y = -0.10 - AHEAD - 0.38, 0.0  # within the tolerance that 8 m of travel allows
    for i, text in enumerate(["00110", "11110", "11100", "11100", "11110", "11110", "00001"]):
        history.push(bits(text), x, y, 7.96 + 0.004 * i)
    board[keys.DISTANCE] = 7.96 + 0.004 * 6
    board[keys.POSE] = (x, y, 0.0)
    tick(node)
    assert board[keys.LAPS] == 0
    node = make_node("LapCheck", min_readings="1")  # the flip counted: a lap 0.4 m early
    tick(node)
    assert board[keys.LAPS] == 1


def test_the_heading_must_be_within_30_degrees_of_the_start_lines_normal(board, make_node):
    node = make_node("LapCheck")
    heading = math.radians(40)  # mid-turn out of a corner: not how the start line is crossed
    cross_bar(
        board,
        x=-0.10 - AHEAD * math.cos(heading),
        y=-AHEAD * math.sin(heading),
        heading=heading,
        travelled=7.0,
    )
    tick(node)
    assert board[keys.LAPS] == 0
    node = make_node("LapCheck", heading_tolerance="45")
    tick(node)
    assert board[keys.LAPS] == 1
