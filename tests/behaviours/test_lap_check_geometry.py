"""LapCheck where the geometry matters: the bar's position at any heading, the re-anchored pose,
the turn-arounds' reverse heading, and the exact ends of the waits between laps."""

from __future__ import annotations

import math

import pytest
from py_trees.common import Status

from behaviours.helpers import bits, tick
from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.robot.config import DEFAULT_ROBOT

AHEAD = DEFAULT_ROBOT.line_sensor_ahead
START = (-0.10, 0.0)  # the start line, start_line_behind = 0.10 behind the start


def bar_over(board, bar: tuple[float, float], heading: float, travelled: float) -> None:
    """The sensor bar at ``bar`` after ``travelled`` metres, just after driving over a perpendicular line."""
    history = board[keys.GROUND_HISTORY]
    x, y = bar[0] - AHEAD * math.cos(heading), bar[1] - AHEAD * math.sin(heading)
    for i, text in enumerate(["00100", "11111", "11111", "01110"]):
        history.push(bits(text), x, y, travelled - 0.02 + 0.005 * i)
    board[keys.DISTANCE] = travelled
    board[keys.POSE] = (x, y, heading)


def test_a_lap_at_a_heading_off_the_start_direction_places_the_bar_by_that_heading(board, make_node):
    # Heading 1 rad (more than snap_heading off; heading_tolerance widened to let it count): the
    # bar, 8 cm ahead along it, is on the start line.
    node = make_node(
        "LapCheck", start_tolerance="0.05", drift_per_metre="0", heading_tolerance="90", snap_heading="20"
    )
    bar_over(board, START, 1.0, 6.5)
    assert tick(node) is Status.SUCCESS
    assert board[keys.LAPS] == 1
    # Re-anchored with the heading kept: the axle 8 cm behind the start line along it.
    assert board[keys.POSE] == pytest.approx((START[0] - AHEAD * math.cos(1.0), -AHEAD * math.sin(1.0), 1.0))


def test_a_cross_beside_the_start_line_is_not_it(board, make_node):
    # With the paper's fixed tolerance (no allowance for odometry drift) 30 cm to the side is a cross.
    node = make_node("LapCheck", drift_per_metre="0")
    bar_over(board, (START[0], 0.30), 0.0, 6.5)  # level with the start line, 30 cm to the side
    tick(node)
    assert board[keys.LAPS] == 0
    # With the default allowance (0.45 m after 6.5 m of travel): beyond max_tolerance, 0.6 m.
    node = make_node("LapCheck")
    bar_over(board, (START[0], 0.60), 0.0, 6.5)
    tick(node)
    assert board[keys.LAPS] == 0


def test_after_two_turn_arounds_the_heading_snaps_to_the_start_direction(board, make_node):
    node = make_node("LapCheck")
    board[keys.TURNED] = 2
    bar_over(board, START, 0.1, 6.5)
    tick(node)
    assert board[keys.LAPS] == 1
    assert board[keys.POSE][2] == 0.0


def test_after_three_turn_arounds_it_snaps_to_the_reverse(board, make_node):
    node = make_node("LapCheck")
    board[keys.TURNED] = 3
    bar_over(board, START, math.pi - 0.1, 6.5)
    tick(node)
    assert board[keys.LAPS] == 1
    assert board[keys.POSE][2] == pytest.approx(math.pi)


def test_turning_around_on_the_start_line_counts_it_once(board, make_node):
    # The bar really over the line both times: before the turn heading east, after it heading west.
    node = make_node("LapCheck")
    bar_over(board, START, 0.0, 6.5)
    tick(node)
    board[keys.TURNED] = 1
    bar_over(board, START, math.pi, 6.7)
    tick(node)
    assert board[keys.LAPS] == 1


# Travel in powers of two, so the ends of the waits are exact.
def test_a_lap_counts_from_exactly_min_lap_distance_after_the_last(board, make_node):
    node = make_node("LapCheck", min_lap_distance="1.0")
    bar_over(board, START, 0.0, 6.5)
    tick(node)
    bar_over(board, START, 0.0, 7.5)
    tick(node)
    assert board[keys.LAPS] == 2


def test_a_lap_counts_from_exactly_after_obstacle_past_the_manoeuvre(board, make_node):
    node = make_node("LapCheck", after_obstacle="0.125")
    board[keys.OBSTACLE_ACTIVE] = True
    bar_over(board, START, 0.0, 6.5)
    tick(node)
    board[keys.OBSTACLE_ACTIVE] = False
    bar_over(board, START, 0.0, 6.625)
    tick(node)
    assert board[keys.LAPS] == 1
