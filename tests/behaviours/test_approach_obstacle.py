"""ApproachObstacle: confirm the obstacle is close over several readings, remember where."""

from __future__ import annotations

import math

import pytest
from py_trees.common import Status

from behaviours.helpers import bits, tick
from bt_linebot.agent import blackboard_keys as keys


def at(board, time: float, front: int) -> None:
    board[keys.TIME] = time
    board[keys.RANGES] = (80, front, 80)


def test_nothing_close_fails(board, make_node):
    node = make_node("ApproachObstacle")
    at(board, 0.0, 30)
    assert tick(node) is Status.FAILURE
    assert board[keys.OBSTACLE_ACTIVE] is False


def test_close_stops_and_confirms_then_remembers_the_pose(board, make_node):
    node = make_node("ApproachObstacle")
    board[keys.POSE] = (1.0, 1.2, 3.1)
    at(board, 1.00, 11)
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND] == (0.0, 0.0)
    at(board, 1.02, 10)
    assert tick(node) is Status.RUNNING
    at(board, 1.03, 11)
    assert tick(node) is Status.SUCCESS
    assert board[keys.OBSTACLE_MET] == (1.0, 1.2, 3.1)
    assert board[keys.OBSTACLE_ACTIVE] is True
    assert board[keys.OBSTACLE_CORNERS] == 0


def test_a_false_positive_drops_back(board, make_node):
    node = make_node("ApproachObstacle")
    at(board, 1.00, 10)
    assert tick(node) is Status.RUNNING
    at(board, 1.01, 80)
    assert tick(node) is Status.FAILURE
    at(board, 1.02, 10)
    assert tick(node) is Status.RUNNING  # confirmation starts again
    at(board, 1.04, 10)
    assert tick(node) is Status.RUNNING
    assert board[keys.OBSTACLE_ACTIVE] is False


def test_interrupted_it_confirms_afresh(board, make_node):
    node = make_node("ApproachObstacle", confirm_time="0.05")
    at(board, 1.00, 10)
    tick(node)
    node.stop(Status.INVALID)
    at(board, 1.06, 10)
    assert tick(node) is Status.RUNNING


def follow_arc(board, node, curvature: float, metres: float, step: float = 0.005) -> None:
    """Tick ``node`` (nothing close) while the odometry runs along an arc of ``curvature``."""
    x, y, heading = board[keys.POSE]
    distance = board[keys.DISTANCE]
    at(board, 0.0, 60)
    for _ in range(round(metres / step)):
        x += step * math.cos(heading)
        y += step * math.sin(heading)
        heading = math.atan2(math.sin(heading + curvature * step), math.cos(heading + curvature * step))
        distance += step
        board[keys.POSE] = (x, y, heading)
        board[keys.DISTANCE] = distance
        assert tick(node) is Status.FAILURE


def confirm(board, node) -> None:
    at(board, 5.00, 10)
    tick(node)
    at(board, 5.05, 10)
    assert tick(node) is Status.SUCCESS


@pytest.mark.parametrize("curvature", [2.5, -2.5, 0.0])
def test_the_curvature_of_the_line_followed_is_remembered(board, make_node, curvature):
    node = make_node("ApproachObstacle")
    board[keys.POSE] = (0.0, 0.0, 3.0)  # the heading wraps at pi along the way
    follow_arc(board, node, curvature, 0.3)
    confirm(board, node)
    assert board[keys.OBSTACLE_CURVATURE] == pytest.approx(curvature, abs=0.05)


def test_only_the_last_window_counts(board, make_node):
    node = make_node("ApproachObstacle")
    follow_arc(board, node, 2.5, 0.3)
    follow_arc(board, node, 0.0, 0.2)  # the curve ended 20 cm before the obstacle
    confirm(board, node)
    assert board[keys.OBSTACLE_CURVATURE] == pytest.approx(0.0, abs=0.05)


def test_a_turn_on_the_spot_is_not_a_curve(board, make_node):
    node = make_node("ApproachObstacle")
    follow_arc(board, node, 0.0, 0.2)
    x, y, heading = board[keys.POSE]
    board[keys.POSE] = (x, y, heading + 1.5)  # rotated in place (a turn-around, say)
    follow_arc(board, node, 0.0, 0.02)
    confirm(board, node)
    assert board[keys.OBSTACLE_CURVATURE] == 0.0  # too little history since: taken as straight


def test_an_obstacle_met_with_no_path_behind_is_on_a_straight(board, make_node):
    node = make_node("ApproachObstacle")
    board[keys.POSE] = (0.0, 0.0, 1.0)
    confirm(board, node)  # met on the very first tick: one heading sample, no path to measure
    assert board[keys.OBSTACLE_CURVATURE] == 0.0


# Steps and windows in powers of two, so that travel adds up exactly and the window's ends are
# where the test puts them.
STEP = 1.0 / 64


def test_a_curve_that_began_exactly_one_window_back_counts_in_full(board, make_node):
    node = make_node("ApproachObstacle", curvature_window="0.125")
    follow_arc(board, node, 0.0, 0.25, step=STEP)
    follow_arc(board, node, 2.5, 0.125, step=STEP)  # the window holds the curve and nothing else
    confirm(board, node)
    assert board[keys.OBSTACLE_CURVATURE] == pytest.approx(2.5, rel=1e-6)


def test_half_a_window_of_path_is_enough_to_measure(board, make_node):
    """The shortest path that counts is half the window: here two samples, one step apart."""
    node = make_node("ApproachObstacle", curvature_window="0.03125")
    follow_arc(board, node, 2.5, 2 * STEP, step=STEP)
    confirm(board, node)
    assert board[keys.OBSTACLE_CURVATURE] == pytest.approx(2.5, rel=1e-6)


def test_a_curve_across_the_heading_wrap_just_before_the_obstacle(board, make_node):
    # Heading through +-pi 5 cm before the meeting point: the wrap is not a turn on the spot.
    node = make_node("ApproachObstacle")
    board[keys.POSE] = (0.0, 0.0, math.pi - 2.5 * 0.25)
    follow_arc(board, node, 2.5, 0.3)
    confirm(board, node)
    assert board[keys.OBSTACLE_CURVATURE] == pytest.approx(2.5, abs=0.05)


def test_a_stretch_driven_by_another_behaviour_breaks_the_history(board, make_node):
    # 5.5 cm and half a radian went by between two ticks (a recovery turn drove): not the line's curve.
    node = make_node("ApproachObstacle")
    follow_arc(board, node, 0.0, 0.2)
    x, y, heading = board[keys.POSE]
    board[keys.POSE] = (x, y, heading + 0.5)
    board[keys.DISTANCE] = board[keys.DISTANCE] + 0.055
    follow_arc(board, node, 0.0, 0.02)
    confirm(board, node)
    assert board[keys.OBSTACLE_CURVATURE] == 0.0


def test_confirming_starts_a_manoeuvre_with_no_wall_seen_yet(board, make_node):
    node = make_node("ApproachObstacle")
    board[keys.OBSTACLE_WALL_SEEN] = True  # left over from the last obstacle
    confirm(board, node)
    assert board[keys.OBSTACLE_WALL_SEEN] is False


def test_a_side_ranger_counts_only_on_the_inside_of_a_curve(board, make_node):
    # A small circle on the line of a right curve: the right ranger reads it at the body's front
    # corner while the front ray passes beside it. Curving right, the body sweeps over that point.
    node = make_node("ApproachObstacle", side_range="12")
    board[keys.POSE] = (0.0, 0.0, 0.0)
    follow_arc(board, node, -3.0, 0.15)
    board[keys.RANGES] = (80, 80, 11)
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND] == (0.0, 0.0)
    # The same reading on the left, the outside of that curve, is beside the path.
    other = make_node("ApproachObstacle", side_range="12")
    follow_arc(board, other, -3.0, 0.15)
    board[keys.RANGES] = (11, 80, 80)
    assert tick(other) is Status.FAILURE


def test_a_side_ranger_on_a_straight_counts_only_at_the_body(board, make_node):
    node = make_node("ApproachObstacle", side_range="12", side_margin="0.03")
    board[keys.POSE] = (0.0, 0.0, 0.0)
    follow_arc(board, node, 0.0, 0.15)
    board[keys.RANGES] = (11, 80, 80)
    assert tick(node) is Status.FAILURE
    board[keys.RANGES] = (8, 80, 80)  # at most 8 cm: the ray meets it 13 cm off the axis
    assert tick(node) is Status.RUNNING


def test_without_side_range_the_side_rangers_do_not_count(board, make_node):
    node = make_node("ApproachObstacle")
    board[keys.POSE] = (0.0, 0.0, 0.0)
    follow_arc(board, node, -3.0, 0.15)
    board[keys.RANGES] = (80, 80, 8)
    assert tick(node) is Status.FAILURE


def test_an_obstacle_under_clearance_is_backed_away_from_before_going_round(board, make_node):
    node = make_node("ApproachObstacle", clearance="10", max_back="0.05")
    board[keys.POSE] = (1.0, 0.0, 0.0)
    at(board, 1.00, 8)
    assert tick(node) is Status.RUNNING
    at(board, 1.03, 8)
    assert tick(node) is Status.RUNNING  # confirmed, but 8 cm is too near: back away
    assert board[keys.COMMAND] == (-30.0, -30.0)
    assert board[keys.OBSTACLE_ACTIVE] is False
    board[keys.POSE] = (0.98, 0.0, 0.0)
    at(board, 1.10, 9)
    assert tick(node) is Status.RUNNING
    at(board, 1.12, 10)
    assert tick(node) is Status.SUCCESS
    assert board[keys.COMMAND] == (0.0, 0.0)
    assert board[keys.OBSTACLE_MET] == (1.0, 0.0, 0.0)  # where it was met, on the line
    assert board[keys.OBSTACLE_ACTIVE] is True


def test_backing_away_stops_after_max_back(board, make_node):
    node = make_node("ApproachObstacle", clearance="10", max_back="0.05")
    board[keys.POSE] = (1.0, 0.0, 0.0)
    at(board, 1.00, 8)
    tick(node)
    at(board, 1.03, 8)
    assert tick(node) is Status.RUNNING
    board[keys.POSE] = (0.95, 0.0, 0.0)
    at(board, 1.30, 8)
    assert tick(node) is Status.SUCCESS


def drive_on_after_a_glimpse(
    board, node, metres: float = 0.16, step: float = 0.005, line: str = "00100"
) -> float | None:
    """Right curve; the right ranger reads 12 cm once, then nothing: the travel at which ``node`` stops."""
    board[keys.LINE] = bits(line)
    board[keys.POSE] = (0.0, 0.0, 0.0)
    follow_arc(board, node, -4.0, 0.15)
    board[keys.RANGES] = (80, 80, 12)  # a point 6.8 cm off the arc: the body would sweep over it
    assert tick(node) is Status.FAILURE  # 12 cm is over side_range, and the point is not near yet
    x, y, heading = board[keys.POSE]
    board[keys.RANGES] = (80, 80, 80)  # the ray slid off it
    for i in range(1, round(metres / step) + 1):
        x += step * math.cos(heading)
        y += step * math.sin(heading)
        heading -= 4.0 * step
        board[keys.POSE] = (x, y, heading)
        board[keys.DISTANCE] = board[keys.DISTANCE] + step
        if tick(node) is Status.RUNNING:
            assert board[keys.COMMAND] == (0.0, 0.0)
            return i * step
    return None


def test_a_point_a_ray_slid_off_is_remembered_and_stopped_short_of(board, make_node):
    node = make_node("ApproachObstacle", side_range="10", memory_range="30", memory_close="5")
    travelled = drive_on_after_a_glimpse(board, node)
    # The body would meet the point 17 cm on; it stops 5 cm from it, 10 cm on, not at once.
    assert travelled is not None and 0.08 <= travelled <= 0.12
    at(board, 0.05, 80)  # confirm_time after it stopped (the arc was driven at time 0)
    assert tick(node) is Status.SUCCESS  # confirmed on the memory: the rangers still read nothing
    assert board[keys.OBSTACLE_ACTIVE] is True


def test_without_memory_range_a_point_no_ray_meets_is_driven_into(board, make_node):
    node = make_node("ApproachObstacle", side_range="10")
    assert drive_on_after_a_glimpse(board, node) is None


def test_with_the_line_lost_a_remembered_point_does_not_count(board, make_node):
    # Crossing a gap or turning to find the line, the arc measured is not where the body goes, and
    # an obstacle met there is met where the line beyond cannot be found from (generated track 13).
    node = make_node("ApproachObstacle", side_range="10", memory_range="30", memory_close="5")
    assert drive_on_after_a_glimpse(board, node, line="00000") is None


def test_a_remembered_point_beside_the_path_does_not_stop_the_robot(board, make_node):
    # The same glimpse on the left, the outside of the curve: the body passes it by.
    node = make_node("ApproachObstacle", side_range="10", memory_range="30", memory_close="5")
    board[keys.POSE] = (0.0, 0.0, 0.0)
    follow_arc(board, node, -4.0, 0.15)
    board[keys.RANGES] = (12, 80, 80)
    assert tick(node) is Status.FAILURE
    follow_arc(board, node, -4.0, 0.16)
