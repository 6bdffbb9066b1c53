"""FindRememberedLine: accept only the line the obstacle was met on, confirmed over a few mm."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from py_trees.common import Status

from behaviours.helpers import bits, tick
from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.robot.config import DEFAULT_ROBOT

AHEAD = DEFAULT_ROBOT.line_sensor_ahead
REPO = Path(__file__).resolve().parents[2]


def place_bar(board, bar_x: float, bar_y: float, heading: float, distance: float) -> None:
    """Put the robot so that its sensor bar is at (bar_x, bar_y)."""
    board[keys.POSE] = (bar_x - AHEAD * math.cos(heading), bar_y - AHEAD * math.sin(heading), heading)
    board[keys.DISTANCE] = distance


def met_heading_west(board) -> None:
    board[keys.OBSTACLE_MET] = (0.30, 1.20, math.pi)
    board[keys.OBSTACLE_CORNERS] = 2
    board[keys.LINE] = bits("00100")


def test_the_line_beyond_the_obstacle_is_accepted_once_confirmed(board, make_node):
    node = make_node("FindRememberedLine")
    met_heading_west(board)
    place_bar(board, -0.20, 1.21, -math.pi / 2, 3.000)
    assert tick(node) is Status.FAILURE  # first reading: not yet confirmed
    place_bar(board, -0.20, 1.207, -math.pi / 2, 3.005)
    assert tick(node) is Status.SUCCESS


def test_another_line_is_not_the_one(board, make_node):
    node = make_node("FindRememberedLine")
    met_heading_west(board)
    for i in range(3):
        place_bar(board, -0.20, 1.45, -math.pi / 2, 3.0 + 0.005 * i)  # 25 cm to the side
        assert tick(node) is Status.FAILURE


def test_the_line_behind_the_meeting_point_is_not_the_one(board, make_node):
    node = make_node("FindRememberedLine")
    met_heading_west(board)
    for i in range(3):
        place_bar(board, 0.45, 1.20, 0.0, 3.0 + 0.005 * i)
        assert tick(node) is Status.FAILURE


def test_not_armed_before_a_corner(board, make_node):
    node = make_node("FindRememberedLine")
    met_heading_west(board)
    board[keys.OBSTACLE_CORNERS] = 0
    for i in range(3):
        place_bar(board, -0.20, 1.20, -math.pi / 2, 3.0 + 0.005 * i)
        assert tick(node) is Status.FAILURE


def test_a_flipped_bit_is_not_a_line(board, make_node):
    node = make_node("FindRememberedLine")
    met_heading_west(board)
    place_bar(board, -0.20, 1.20, -math.pi / 2, 3.000)
    tick(node)
    board[keys.LINE] = bits("00000")
    place_bar(board, -0.20, 1.20, -math.pi / 2, 3.005)
    assert tick(node) is Status.FAILURE
    board[keys.LINE] = bits("00100")
    place_bar(board, -0.20, 1.20, -math.pi / 2, 3.006)
    assert tick(node) is Status.FAILURE  # the confirmation started again


def shipped_confirm_distance(tree: str) -> str:
    """The ``confirm_distance`` the shipped tree gives its FindRememberedLine."""
    root = ET.parse(REPO / "trees" / tree).getroot()
    (node,) = root.iter("FindRememberedLine")
    return node.attrib["confirm_distance"]


@pytest.mark.parametrize("tree", ["seed_agent.xml", "fast_straights.xml"])
def test_the_shipped_trees_do_not_take_three_flipped_bits_for_a_line(board, make_node, tree):
    """Challenge 2 at 5x line flips (1% a bit a period): going round the box at 0.25 m/s (2.5 mm a
    period), three readings in a row each with some bit flipped on happen about once an obstacle
    pass; with 4 mm to confirm they were taken for the line 20 cm beyond the real one, and the
    rejoin turned the robot round. A real line under the bar stays seen for 2 cm of travel or more."""
    node = make_node("FindRememberedLine", confirm_distance=shipped_confirm_distance(tree))
    met_heading_west(board)
    for i, reading in enumerate(["00100", "10000", "00010", "00000"]):
        board[keys.LINE] = bits(reading)
        place_bar(board, -0.20, 1.20, -math.pi / 2, 3.0 + 0.0025 * i)
        assert tick(node) is Status.FAILURE
    for i, reading in enumerate(["00100", "00110", "00100", "01100", "00100", "00100", "01000", "00100"]):
        board[keys.LINE] = bits(reading)  # the line itself, crossed square on: 2 cm under the bar
        place_bar(board, -0.20, 1.20, -math.pi / 2, 3.1 + 0.0025 * i)
        if tick(node) is Status.SUCCESS:
            break
    else:
        pytest.fail("the line itself was never confirmed")


def test_interrupted_it_confirms_afresh(board, make_node):
    node = make_node("FindRememberedLine")
    met_heading_west(board)
    place_bar(board, -0.20, 1.20, -math.pi / 2, 3.000)
    tick(node)
    node.stop(Status.INVALID)
    board[keys.OBSTACLE_CORNERS] = 0
    tick(node)  # disarmed: forgets the line being confirmed
    board[keys.OBSTACLE_CORNERS] = 2
    place_bar(board, -0.20, 1.20, -math.pi / 2, 3.010)
    assert tick(node) is Status.FAILURE


def met_on_a_left_curve(board) -> None:
    """Met at the origin heading east on a left-hand curve of radius 0.4 (centre (0, 0.4))."""
    board[keys.OBSTACLE_MET] = (0.0, 0.0, 0.0)
    board[keys.OBSTACLE_CURVATURE] = 2.5
    board[keys.OBSTACLE_CORNERS] = 2
    board[keys.LINE] = bits("00100")


def on_the_curve(angle: float) -> tuple[float, float]:
    """The point of the curve ``angle`` radians round from the meeting point."""
    return 0.4 * math.sin(angle), 0.4 - 0.4 * math.cos(angle)


def test_beyond_an_obstacle_on_a_curve_the_line_is_looked_for_on_the_curve(board, make_node):
    node = make_node("FindRememberedLine")
    met_on_a_left_curve(board)
    x, y = on_the_curve(1.4)  # 0.56 m round, 0.33 m left of the tangent
    place_bar(board, x, y, math.pi, 3.000)
    tick(node)
    place_bar(board, x, y + 0.005, math.pi, 3.005)
    assert tick(node) is Status.SUCCESS


def test_a_curve_may_straighten_under_the_obstacle(board, make_node):
    # The curve ends 0.8 rad round and the line goes straight on: between the tangent and the arc.
    node = make_node("FindRememberedLine")
    met_on_a_left_curve(board)
    x, y = on_the_curve(0.8)
    x, y = x + 0.3 * math.cos(0.8), y + 0.3 * math.sin(0.8)
    place_bar(board, x, y, math.pi, 3.000)
    tick(node)
    place_bar(board, x - 0.005, y, math.pi, 3.005)
    assert tick(node) is Status.SUCCESS


def test_on_a_curve_a_line_outside_the_fan_is_not_the_one(board, make_node):
    node = make_node("FindRememberedLine")
    met_on_a_left_curve(board)
    for i in range(3):
        place_bar(board, 0.50, -0.20, math.pi / 2, 3.0 + 0.005 * i)  # right of the tangent
        assert tick(node) is Status.FAILURE
    x, y = on_the_curve(1.4)
    for i in range(3):
        place_bar(board, x * 0.5, y * 0.5 + 0.25, 0.0, 3.1 + 0.005 * i)  # inside the curve
        assert tick(node) is Status.FAILURE


def test_the_line_between_the_meeting_point_and_the_obstacle_is_not_the_one(board, make_node):
    node = make_node("FindRememberedLine")
    met_heading_west(board)
    for i in range(3):
        place_bar(board, 0.30 - 0.15, 1.20, math.pi / 2, 3.0 + 0.005 * i)  # 15 cm ahead: short of min_ahead
        assert tick(node) is Status.FAILURE


def met_on_a_straight(board) -> None:
    """Met at the origin heading east after a straight (curvature 0)."""
    board[keys.OBSTACLE_MET] = (0.0, 0.0, 0.0)
    board[keys.OBSTACLE_CURVATURE] = 0.0
    board[keys.OBSTACLE_CORNERS] = 2
    board[keys.LINE] = bits("00100")


def confirm(board, node, x: float, y: float, heading: float) -> Status:
    place_bar(board, x, y, heading, 3.000)
    tick(node)
    place_bar(board, x, y, heading, 3.005)
    return tick(node)


def test_a_curve_that_begins_under_the_obstacle_is_accepted_within_bend(board, make_node):
    # 0.35 m ahead and 0.15 m right: on an arc of radius 0.48 m turning right (the line beyond a box
    # at the start of a clockwise curve), crossed heading east: 45 degrees clockwise of the robot.
    met_on_a_straight(board)
    assert (
        confirm(board, make_node("FindRememberedLine"), 0.35, -0.15, 0.0) is Status.FAILURE
    )  # the tangent only
    met_on_a_straight(board)
    assert confirm(board, make_node("FindRememberedLine", bend="5"), 0.35, -0.15, 0.0) is Status.SUCCESS
    assert board[keys.OBSTACLE_LINE_HEADING] == pytest.approx(
        -0.5 * math.pi
    )  # admitted by bend only: square across


def test_a_line_crossed_the_wrong_way_runs_toward_the_obstacle(board, make_node):
    # The same place, crossed heading west-south-west: the arc there would run nearly opposite the
    # robot (125 degrees anticlockwise of it), as the other line of an obstacle over two lines does.
    met_on_a_straight(board)
    assert (
        confirm(board, make_node("FindRememberedLine", bend="5"), 0.35, -0.15, math.radians(-170))
        is Status.FAILURE
    )


def test_the_other_of_two_parallel_lines_crossed_steeply_is_not_the_one(board, make_node):
    # An obstacle over two lines, met on its far side: going round, the robot comes back across the
    # other line, 0.3 m to the right of the tangent, heading 75 degrees. A gentle arc of the bend fan
    # (radius 0.65 m) puts a line there running 130 degrees clockwise of the robot: only the bend
    # places it, and that steep a crossing is not a curve that began under the obstacle (55-100).
    met_on_a_straight(board)
    assert (
        confirm(board, make_node("FindRememberedLine", bend="5"), 0.55, -0.30, math.radians(75))
        is Status.FAILURE
    )
    met_on_a_straight(board)  # the limit for lines the measured arcs place is wider: this one passed it
    node = make_node("FindRememberedLine", bend="5", bend_max_crossing="135")
    assert confirm(board, node, 0.55, -0.30, math.radians(75)) is Status.SUCCESS


def test_on_the_measured_arc_the_line_heading_is_the_arcs(board, make_node):
    node = make_node("FindRememberedLine", bend="5")
    met_on_a_left_curve(board)
    x, y = on_the_curve(1.4)
    assert confirm(board, node, x, y, math.pi) is Status.SUCCESS
    assert board[keys.OBSTACLE_LINE_HEADING] == pytest.approx(1.4, abs=0.05)


def turned_by(angle: float, point: tuple[float, float]) -> tuple[float, float]:
    """``point`` rotated by ``angle`` about the origin, then moved to (1, -0.5)."""
    c, s = math.cos(angle), math.sin(angle)
    return 1.0 + c * point[0] - s * point[1], -0.5 + s * point[0] + c * point[1]


@pytest.mark.parametrize("angle", [0.9, 2.0, -2.5])
def test_the_match_does_not_depend_on_which_way_the_map_is_drawn(board, make_node, angle):
    # The left-curve scenario, turned and moved: the same line is accepted, the others refused.
    def met_turned():
        met_on_a_left_curve(board)
        board[keys.OBSTACLE_MET] = (*turned_by(angle, (0.0, 0.0)), angle)

    met_turned()
    node = make_node("FindRememberedLine", bend="5")
    assert confirm(board, node, *turned_by(angle, on_the_curve(1.4)), math.pi + angle) is Status.SUCCESS
    assert board[keys.OBSTACLE_LINE_HEADING] == pytest.approx(1.4 + angle, abs=0.05)
    for point, heading in (
        ((0.50, -0.20), math.pi / 2),
        ((-0.20, 0.0), math.pi / 2),
        ((0.15, 0.0), math.pi / 2),
    ):
        met_turned()  # right of the tangent, behind the meeting point, short of min_ahead
        node = make_node("FindRememberedLine")
        assert confirm(board, node, *turned_by(angle, point), heading + angle) is Status.FAILURE


def test_a_curve_the_other_way_is_looked_for_on_its_own_side(board, make_node):
    # The left-curve scenario mirrored: met heading east on a right-hand curve of radius 0.4.
    node = make_node("FindRememberedLine")
    met_on_a_left_curve(board)
    board[keys.OBSTACLE_CURVATURE] = -2.5
    x, y = on_the_curve(1.4)
    # Going round with the obstacle on its left, the robot crosses this line heading north-east.
    assert confirm(board, node, x, -y, math.radians(10)) is Status.SUCCESS
    assert board[keys.OBSTACLE_LINE_HEADING] == pytest.approx(-1.4, abs=0.05)


def test_on_a_straight_a_line_left_of_the_tangent_is_not_the_one(board, make_node):
    # 15 cm left: the arcs a curve beginning under the obstacle could take reach it, the tangent does not.
    met_on_a_straight(board)
    assert confirm(board, make_node("FindRememberedLine"), 0.60, 0.15, math.pi / 2) is Status.FAILURE
    met_on_a_straight(board)
    assert (
        confirm(board, make_node("FindRememberedLine", bend="5"), 0.60, 0.15, math.pi / 2) is Status.SUCCESS
    )
    assert board[keys.OBSTACLE_LINE_HEADING] == pytest.approx(0.0)  # admitted by bend only: square across


def test_the_bar_right_over_the_meeting_point_is_not_the_line(board, make_node):
    met_on_a_straight(board)
    assert (
        confirm(board, make_node("FindRememberedLine", min_ahead="0"), 0.0, 0.0, -math.pi / 2)
        is Status.FAILURE
    )


def test_armed_from_the_min_corners_th_corner(board, make_node):
    met_heading_west(board)
    board[keys.OBSTACLE_CORNERS] = 1
    assert (
        confirm(board, make_node("FindRememberedLine", min_corners="1"), -0.20, 1.21, -math.pi / 2)
        is Status.SUCCESS
    )


def test_a_line_on_the_measured_arc_may_be_crossed_up_to_max_crossing(board, make_node):
    # 125 degrees clockwise of the robot: past bend_max_crossing (120), which only binds lines the
    # bend alone places.
    met_heading_west(board)
    node = make_node("FindRememberedLine", bend="5")
    assert confirm(board, node, -0.20, 1.21, math.pi + math.radians(125)) is Status.SUCCESS


def test_a_reading_off_the_line_then_the_line_confirms(board, make_node):
    node = make_node("FindRememberedLine")
    met_heading_west(board)
    place_bar(board, -0.20, 1.45, -math.pi / 2, 2.995)  # another line first
    assert tick(node) is Status.FAILURE
    assert confirm(board, node, -0.20, 1.21, -math.pi / 2) is Status.SUCCESS


def test_after_a_success_the_next_line_is_confirmed_afresh(board, make_node):
    node = make_node("FindRememberedLine")
    met_heading_west(board)
    assert confirm(board, node, -0.20, 1.21, -math.pi / 2) is Status.SUCCESS
    place_bar(board, -0.20, 1.21, -math.pi / 2, 3.010)
    assert tick(node) is Status.FAILURE


# Boundaries, placed exactly: the bar at (x, 0) with the robot heading north, or at (x, -0.1)
# heading east, is computed without rounding; travel in powers of two adds up exactly.
def exactly(board, x: float, y: float, heading: float, distance: float) -> None:
    board[keys.POSE] = (x, y - AHEAD, heading) if heading else (x - AHEAD, y, heading)
    board[keys.DISTANCE] = distance


def test_exactly_min_ahead_along_is_not_past_the_obstacle(board, make_node):
    met_on_a_straight(board)
    node = make_node("FindRememberedLine", min_ahead="0.25", confirm_distance="0")
    exactly(board, 0.25, 0.0, math.pi / 2, 3.0)
    assert tick(node) is Status.FAILURE
    exactly(board, 0.2500001, 0.0, math.pi / 2, 3.0)
    assert tick(node) is Status.SUCCESS


def test_exactly_tolerance_off_the_measured_line_is_on_it(board, make_node):
    met_on_a_straight(board)
    node = make_node("FindRememberedLine", tolerance="0.1", confirm_distance="0")
    exactly(board, 0.5, -0.1, 0.0, 3.0)
    assert tick(node) is Status.SUCCESS
    assert board[keys.OBSTACLE_LINE_HEADING] == 0.0  # on the measured line: its direction


def test_confirmed_after_exactly_confirm_distance(board, make_node):
    node = make_node("FindRememberedLine", confirm_distance="0.0078125")
    met_heading_west(board)
    place_bar(board, -0.20, 1.21, -math.pi / 2, 3.0)
    assert tick(node) is Status.FAILURE
    place_bar(board, -0.20, 1.21, -math.pi / 2, 3.0 + 0.0078125)
    assert tick(node) is Status.SUCCESS


# ------------------------------------------------------------------ a gap just beyond the obstacle
def cross_southward(
    board, node, x: float, lit=lambda y: False, heading: float = -math.pi / 2
) -> list[Status]:
    """Move the bar south across y = 1.20 (the remembered line, met heading west) at ``x``, every 5 mm."""
    statuses = []
    for i in range(31):
        y = 1.30 - 0.005 * i
        board[keys.LINE] = bits("00100") if lit(y) else bits("00000")
        place_bar(board, x, y, heading, 3.0 + 0.005 * i)
        statuses.append(tick(node))
        if statuses[-1] is Status.SUCCESS:
            break
    return statuses


def test_the_expected_line_crossed_with_no_line_there_is_a_gap(board, make_node):
    # Where a gap begins just beyond the obstacle the robot crossed the line's expected place with
    # nothing to see, went on round the obstacle and came back along the line it came on.
    node = make_node("FindRememberedLine", gap_margin="0.03")
    met_heading_west(board)
    board[keys.OBSTACLE_LINE_HEADING] = 0.0
    statuses = cross_southward(board, node, -0.20)
    assert statuses[-1] is Status.SUCCESS
    assert len(statuses) == 27  # at y = 1.17: 3 cm past the line
    assert board[keys.OBSTACLE_GAP] is True
    assert board[keys.OBSTACLE_LINE_HEADING] == pytest.approx(math.pi)


def test_a_line_found_is_not_a_gap(board, make_node):
    node = make_node("FindRememberedLine", gap_margin="0.03")
    met_heading_west(board)
    board[keys.OBSTACLE_GAP] = True
    statuses = cross_southward(board, node, -0.20, lit=lambda y: abs(y - 1.20) < 0.01)
    assert statuses[-1] is Status.SUCCESS
    assert board[keys.OBSTACLE_GAP] is False


@pytest.mark.parametrize(
    "case", ["off", "behind the meeting point", "crossed the wrong way", "on a curve", "a line seen near"]
)
def test_no_gap_where_the_line_cannot_be_one(board, make_node, case: str):
    ports = {"gap_margin": "0.0" if case == "off" else "0.03"}
    if case == "a line seen near":
        ports["confirm_distance"] = "0.05"  # seen, not yet confirmed
    node = make_node("FindRememberedLine", **ports)
    met_heading_west(board)
    x, heading = (0.45 if case == "behind the meeting point" else -0.20), -math.pi / 2
    if case == "crossed the wrong way":
        heading = math.pi / 2
    if case == "on a curve":
        board[keys.OBSTACLE_CURVATURE] = 2.5
    lit = (lambda y: 1.205 <= y <= 1.215) if case == "a line seen near" else (lambda y: False)
    statuses = cross_southward(board, node, x, lit, heading)
    assert Status.SUCCESS not in statuses
    assert board[keys.OBSTACLE_GAP] is False
