"""RejoinLine: axle over the line found, then turn onto it (the remembered way) until the centre sees it."""

from __future__ import annotations

import math

import pytest
from py_trees.common import Status

from behaviours.helpers import advance, bits, spin, tick
from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.robot.config import DEFAULT_ROBOT

AHEAD = DEFAULT_ROBOT.line_sensor_ahead


@pytest.fixture(autouse=True)
def line_runs_south(board):
    """The robot heads east at the origin; the line found runs south under its bar: a right turn of 90."""
    board[keys.POSE] = (0.0, 0.0, 0.0)
    board[keys.OBSTACLE_LINE_HEADING] = -math.pi / 2


def test_forward_then_right_until_the_centre_sensor(board, make_node):
    node = make_node("RejoinLine")
    board[keys.OBSTACLE_ACTIVE] = True
    board[keys.LINE] = bits("01100")
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND] == (40.0, 40.0)
    advance(board, 0.08, v=0.0)
    board[keys.LINE] = bits("00000")
    tick(node)
    assert board[keys.COMMAND] == (40.0, -40.0)  # turning right
    spin(board, node, -3.0, 20)  # about 34 degrees
    assert node.status is Status.RUNNING
    board[keys.LINE] = bits("00100")
    spin(board, node, -3.0, 1)
    assert node.status is Status.RUNNING  # seen once: not yet confirmed
    spin(board, node, -3.0, 2)  # seen over 3.4 degrees (confirm_turn = 2)
    assert node.status is Status.SUCCESS
    assert board[keys.COMMAND] == (0.0, 0.0)
    assert board[keys.OBSTACLE_ACTIVE] is False


def test_a_flipped_centre_bit_does_not_stop_the_turn(board, make_node):
    node = make_node("RejoinLine", forward="0")
    board[keys.LINE] = bits("00000")
    tick(node)
    spin(board, node, -3.0, 20)
    board[keys.LINE] = bits("00100")
    spin(board, node, -3.0, 1)
    board[keys.LINE] = bits("00000")
    spin(board, node, -3.0, 3)
    assert node.status is Status.RUNNING


def test_the_centre_sensor_does_not_count_before_min_turn(board, make_node):
    node = make_node("RejoinLine", forward="0")
    board[keys.LINE] = bits("00100")
    tick(node)
    spin(board, node, -3.0, 2)
    assert node.status is Status.RUNNING


def test_gives_up_after_max_turn(board, make_node):
    node = make_node("RejoinLine", forward="0", max_turn="90")
    board[keys.LINE] = bits("00000")
    tick(node)
    spin(board, node, -3.0, 60)
    assert board[keys.OBSTACLE_ACTIVE] is False
    assert node.status is not Status.FAILURE


def test_interrupted_it_starts_with_the_forward_stretch(board, make_node):
    node = make_node("RejoinLine", forward="0.02")
    board[keys.LINE] = bits("00000")
    tick(node)
    advance(board, 0.03, v=0.0)
    tick(node)
    assert board[keys.COMMAND] == (40.0, -40.0)
    node.stop(Status.INVALID)
    tick(node)
    assert board[keys.COMMAND] == (40.0, 40.0)


def drive_over(board, node, pattern, metres: float, step: float = 0.0025) -> None:
    """Tick ``node`` while going forward ``metres``, the bits given by ``pattern(travelled)``."""
    travelled = 0.0
    while travelled < metres - 1e-9 and node.status in (Status.RUNNING, Status.INVALID):
        board[keys.LINE] = bits(pattern(travelled))
        tick(node)
        advance(board, step)
        travelled += step


def test_a_line_met_at_a_shallow_angle_is_left_to_line_following(board, make_node):
    # The line stays under the bar all along the forward stretch: it runs along the heading.
    node = make_node("RejoinLine")
    board[keys.OBSTACLE_ACTIVE] = True
    board[keys.OBSTACLE_LINE_HEADING] = math.radians(-20)  # runs 20 degrees right of the heading
    drive_over(board, node, lambda d: "00110" if d < 0.04 else "00011", 0.09)
    assert node.status is Status.SUCCESS
    assert board[keys.OBSTACLE_ACTIVE] is False


def slanted(theta_deg: float, start: float = -0.056):
    """The bits over a 2 cm line ``theta_deg`` clockwise of the heading (-90..90), met at lateral *start*."""
    offsets = DEFAULT_ROBOT.line_sensor_offsets
    slope = math.tan(math.radians(theta_deg))

    def pattern(travelled: float) -> str:
        centre = start + travelled * slope  # where the line crosses the bar, right positive
        half = 0.01 / math.cos(math.radians(theta_deg))
        return "".join("1" if abs(-o - centre) <= half else "0" for o in offsets)

    return pattern


def test_the_turn_is_read_off_the_line_crossing_the_bar(board, make_node):
    # Beyond an obstacle where a curve ends, the remembered arc says the line runs 30 degrees right of
    # the heading; it runs 70. Handed to line following, a line entering the bar from the left was
    # turned onto leftward (backward). Watched crossing the bar, it is turned onto rightward, and
    # the search is not given up before 70 degrees.
    node = make_node("RejoinLine", overshoot="20")
    board[keys.OBSTACLE_LINE_HEADING] = math.radians(-30)
    drive_over(board, node, slanted(70.0), 0.08)
    assert node.status is Status.RUNNING
    board[keys.LINE] = bits("00000")
    spin(board, node, -3.0, 1)
    assert board[keys.COMMAND] == (40.0, -40.0)  # turning right
    assert math.degrees(node._most) > 75.0
    spin(board, node, -3.0, 40)  # 70 degrees
    assert node.status is Status.RUNNING


def test_a_line_moving_left_across_the_bar_runs_back_right_when_the_found_line_says_so(board, make_node):
    # Moving left across the bar: it runs 70 degrees anticlockwise or 110 clockwise of the heading;
    # the line found runs clockwise, so the robot turns right, far.
    node = make_node("RejoinLine")
    board[keys.OBSTACLE_LINE_HEADING] = math.radians(-100)
    drive_over(board, node, slanted(-70.0, start=0.056), 0.08)
    board[keys.LINE] = bits("00000")
    spin(board, node, -3.0, 1)
    assert board[keys.COMMAND] == (40.0, -40.0)
    assert math.degrees(node._most) > 150.0  # 110 + 90, not 70 + 90


def test_a_line_running_to_the_left_is_turned_onto_leftward(board, make_node):
    node = make_node("RejoinLine", forward="0")
    board[keys.OBSTACLE_LINE_HEADING] = math.pi / 2  # the line runs north
    board[keys.LINE] = bits("00000")
    tick(node)
    assert board[keys.COMMAND] == (-40.0, 40.0)  # turning left
    spin(board, node, 3.0, 20)
    board[keys.LINE] = bits("00100")
    spin(board, node, 3.0, 3)
    assert node.status is Status.SUCCESS


def test_on_a_curve_the_turn_follows_the_bend(board, make_node):
    # The line found bends toward the east (it runs 67 degrees right of east there, as beyond an
    # obstacle on a left-hand curve), so the robot (heading east) has less than 90 degrees to turn
    # right, and gives up searching sooner than on a straight.
    node = make_node("RejoinLine", forward="0", overshoot="10")
    board[keys.OBSTACLE_LINE_HEADING] = math.radians(-67)
    board[keys.LINE] = bits("00000")
    tick(node)
    assert board[keys.COMMAND] == (40.0, -40.0)
    spin(board, node, -3.0, 40)  # 69 degrees, nothing seen
    assert node.status is Status.RUNNING
    spin(board, node, -3.0, 5)  # 77 degrees: past 67 + 10
    assert node.status is Status.SUCCESS


def test_not_found_by_the_end_of_the_search_it_turns_back_to_the_direction_chosen(board, make_node):
    # Met at a slant a few centimetres before a gap, the axle stopped beside the line: the centre
    # sensor's circle meets it only in the gap. Turning on past the line's direction and handing
    # over there, gap crossing drove the robot off the track at right angles to the line.
    node = make_node("RejoinLine", forward="0", overshoot="90", near_gaps="true")
    board[keys.LINE] = bits("00000")
    tick(node)
    spin(board, node, -3.0, 106)  # 182 degrees: past 90 + 90
    assert node.status is Status.RUNNING
    assert board[keys.COMMAND] == (-40.0, 40.0)
    spin(board, node, 3.0, 53)  # back to 91 degrees
    assert node.status is Status.RUNNING
    spin(board, node, 3.0, 1)  # 89.4 degrees, heading south along the line
    assert node.status is Status.SUCCESS
    assert abs(math.degrees(board[keys.POSE][2]) + 90.0) < 3.0


def test_a_gap_found_beyond_the_obstacle_is_turned_onto_and_no_further(board, make_node):
    # "Choose the right line" found a gap where the line was expected: nothing to search for.
    node = make_node("RejoinLine", forward="0", overshoot="90")
    board[keys.OBSTACLE_GAP] = True
    board[keys.LINE] = bits("00000")
    tick(node)
    spin(board, node, -3.0, 52)  # 89 degrees
    assert node.status is Status.RUNNING
    spin(board, node, -3.0, 1)  # 91 degrees
    assert node.status is Status.SUCCESS
    assert board[keys.OBSTACLE_ACTIVE] is False


@pytest.mark.parametrize(
    ("line_turn", "command"),
    [(math.pi / 2, (-40.0, 40.0)), (-math.pi / 2, (40.0, -40.0)), (math.radians(45), (-40.0, 40.0))],
)
def test_the_way_to_turn_is_the_line_heading_seen_from_the_robots(board, make_node, line_turn, command):
    # Heading north-west (2 rad): a line found running 90 degrees anticlockwise of that turns it left.
    node = make_node("RejoinLine", forward="0")
    board[keys.POSE] = (0.0, 0.0, 2.0)
    board[keys.OBSTACLE_LINE_HEADING] = 2.0 + line_turn
    board[keys.LINE] = bits("00000")
    tick(node)
    assert board[keys.COMMAND] == command


# Travel in powers of two (2 cm forward stretch of 20 steps, 0.78 cm still_seen), so that where
# the stretch ends and which readings are recent is exact.
STEP = 1.0 / 256
EXACT = {"forward": repr(20 * STEP), "still_seen": repr(2 * STEP), "overshoot": "0"}


def forward_over(board, node, readings: list[str]) -> None:
    """The forward stretch at a crawl (no coast), the bits of each reading given, blank before them."""
    readings = ["00000"] * (21 - len(readings)) + readings
    for i, text in enumerate(readings):
        board[keys.LINE] = bits(text)
        tick(node)
        if i < 20:
            assert board[keys.COMMAND] == (40.0, 40.0)
            advance(board, STEP, v=0.0)


def turn_until_given_up(board, node, omega: float) -> float:
    """Rotate (no line seen) until the node gives up; the degrees turned (overshoot 0: the turn it read)."""
    board[keys.LINE] = bits("00000")
    turned = 0.0
    for _ in range(2000):
        if node.status is not Status.RUNNING:
            return math.degrees(turned)
        spin(board, node, omega, 1)
        turned += abs(omega) * 0.01
    raise AssertionError("the turn never ended")


def test_a_line_still_under_the_bar_over_still_seen_is_left_to_line_following(board, make_node):
    # Seen on the last three readings only (over exactly still_seen metres), not moving across.
    node = make_node("RejoinLine", **EXACT)
    board[keys.OBSTACLE_ACTIVE] = True
    forward_over(board, node, ["00100", "00100", "00100"])
    assert node.status is Status.SUCCESS
    assert board[keys.OBSTACLE_ACTIVE] is False


def test_a_line_still_under_the_bar_but_moving_fast_across_it_is_turned_onto(board, make_node):
    # Moving right across the bar, 4.8 cm in 1.2 cm of travel (76 degrees clockwise of the heading),
    # at the end of the stretch.
    node = make_node("RejoinLine", **EXACT)
    board[keys.OBSTACLE_LINE_HEADING] = math.radians(-30)
    forward_over(board, node, ["10000", "01000", "00100", "00010"])
    assert node.status is Status.RUNNING
    assert 72.0 <= turn_until_given_up(board, node, -1.0) <= 80.0


@pytest.mark.parametrize(
    ("line_heading", "right", "low", "high"), [(-30.0, True, 58.0, 80.0), (120.0, False, 100.0, 122.0)]
)
def test_a_slanted_line_is_turned_onto_by_its_slant(board, make_node, line_heading, right, low, high):
    # A line 75 degrees clockwise of the heading, crossing the bar from left to right: it runs
    # forward-right (a right turn of about its slant) or backward-left (a left turn of the rest of
    # a half turn); the line found says which.
    node = make_node("RejoinLine", overshoot="0")
    board[keys.OBSTACLE_LINE_HEADING] = math.radians(line_heading)
    drive_over(board, node, slanted(75.0), 0.08)
    assert node.status is Status.RUNNING
    board[keys.LINE] = bits("00000")
    spin(board, node, -1.0 if right else 1.0, 1)
    assert board[keys.COMMAND] == ((40.0, -40.0) if right else (-40.0, 40.0))
    assert low <= turn_until_given_up(board, node, -1.0 if right else 1.0) <= high


def test_a_line_moving_left_runs_back_right_by_the_rest_of_a_half_turn(board, make_node):
    node = make_node("RejoinLine", overshoot="0")
    board[keys.OBSTACLE_LINE_HEADING] = math.radians(-100)
    drive_over(board, node, slanted(-75.0, start=0.056), 0.08)
    assert 100.0 <= turn_until_given_up(board, node, -1.0) <= 122.0


@pytest.mark.parametrize("line_heading", [-80.0, 80.0])
def test_a_line_square_across_the_bar_is_a_quarter_turn_the_found_way(board, make_node, line_heading):
    # Under every sensor at once, then gone: it runs square to the heading.
    node = make_node("RejoinLine", **EXACT)
    board[keys.OBSTACLE_LINE_HEADING] = math.radians(line_heading)
    readings = ["00000"] * 10 + ["11111", "11111"] + ["00000"] * 9
    for i, text in enumerate(readings):
        board[keys.LINE] = bits(text)
        tick(node)
        if i < 20:
            advance(board, STEP, v=0.0)
    omega = 1.0 if line_heading > 0 else -1.0
    assert 89.0 <= turn_until_given_up(board, node, omega) <= 91.5


def test_a_line_that_moved_one_sensor_across_is_slanted_not_square(board, make_node):
    # From under sensors 2-3 to under 3-4 in two readings: steeper than 45 degrees, not square.
    node = make_node("RejoinLine", **EXACT)
    board[keys.OBSTACLE_LINE_HEADING] = math.radians(-30)
    forward_over(board, node, ["01100", "01100", "00110", "00000", "00000", "00000"])
    assert 45.0 <= turn_until_given_up(board, node, -1.0) <= 60.0


def test_the_forward_stretch_ends_early_by_the_coast(board, make_node):
    node = make_node("RejoinLine", forward="0.08")
    board[keys.LINE] = bits("00000")
    tick(node)
    advance(board, 0.065, v=0.25)  # 0.065 + 0.25 m/s x 70 ms coast > 0.08
    tick(node)
    assert board[keys.COMMAND] == (40.0, -40.0)


def test_for_a_small_turn_the_centre_sensor_counts_from_half_of_it(board, make_node):
    # The line found runs 30 degrees right of the heading: min_turn (20) would be past most of it.
    node = make_node("RejoinLine", forward="0", min_turn="20", confirm_turn="1")
    board[keys.OBSTACLE_LINE_HEADING] = math.radians(-30)
    board[keys.LINE] = bits("00000")
    tick(node)
    turned = 0.0
    while math.degrees(turned) < 16.0:
        spin(board, node, -1.0, 1)
        turned += 0.01
    board[keys.LINE] = bits("00100")
    spin(board, node, -1.0, 3)  # 1.7 degrees more, all seen
    assert node.status is Status.SUCCESS


def test_a_gap_with_a_line_under_the_bar_after_all_is_searched_for_as_any_line(board, make_node):
    node = make_node("RejoinLine", overshoot="90")
    board[keys.OBSTACLE_GAP] = True
    drive_over(board, node, slanted(80.0), 0.08)
    board[keys.LINE] = bits("00000")
    spin(board, node, -3.0, 60)  # 103 degrees: past 90, still searching
    assert node.status is Status.RUNNING
    assert board[keys.COMMAND] == (40.0, -40.0)


def test_the_sweep_onto_the_line_is_forgotten_by_the_ground_history(board, make_node):
    # The outer sensors swept over the line while turning onto it: kept, a gap met a few
    # centimetres on looked like a tight curve to that side, and tight-curve recovery spun the
    # robot round onto the line it came on.
    history = board[keys.GROUND_HISTORY]
    for k in range(30):
        history.push(bits("10000") if k % 2 else bits("00001"), 0.0, 0.0, 0.001 * k)
    node = make_node("RejoinLine", forward="0", near_gaps="true")
    board[keys.LINE] = bits("00000")
    tick(node)
    spin(board, node, -3.0, 20)
    board[keys.LINE] = bits("00100")
    spin(board, node, -3.0, 3)
    assert node.status is Status.SUCCESS
    assert history.count == 0
    assert history.outer_weights(0.2) == (0, 0)
    assert history.last_seen[0] == pytest.approx(0.029)  # the straight detector's memory is kept


def test_a_line_under_the_bar_that_the_found_line_says_runs_backward_is_turned_onto(board, make_node):
    # Met at a slant where a curve begins beyond the obstacle: the line stays under the bar, moving
    # left across it, while the line found runs 122 degrees right of the heading (generated track 70
    # of seed 2026, the competition tree): line following would have taken it back to the obstacle.
    node = make_node("RejoinLine", overshoot="0")
    board[keys.OBSTACLE_ACTIVE] = True
    board[keys.OBSTACLE_LINE_HEADING] = math.radians(-122)
    drive_over(board, node, lambda d: "00010" if d < 0.04 else "00100", 0.09)
    assert node.status is Status.RUNNING  # not handed to line following
    assert board[keys.OBSTACLE_ACTIVE] is True
    assert 125.0 <= turn_until_given_up(board, node, -1.0) <= 145.0  # right, the rest of a half turn


def test_a_line_under_the_bar_found_square_on_is_still_left_to_line_following(board, make_node):
    # A line only the fan of bends placed is written square on (90 degrees off the heading it was
    # found at); a few degrees of turning since do not say it runs backward (generated track 118).
    node = make_node("RejoinLine", overshoot="0")
    board[keys.OBSTACLE_ACTIVE] = True
    board[keys.OBSTACLE_LINE_HEADING] = math.radians(-92)
    drive_over(board, node, lambda d: "00010" if d < 0.04 else "00100", 0.09)
    assert node.status is Status.SUCCESS
    assert board[keys.OBSTACLE_ACTIVE] is False
