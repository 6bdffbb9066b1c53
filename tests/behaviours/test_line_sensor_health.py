"""LineSensorHealth: a stuck line element is noticed from the others, masked, and its reading inferred."""

from __future__ import annotations

from py_trees.common import Status

from behaviours.helpers import bits, observation, tick
from bt_linebot.agent import blackboard_keys as keys


def feed(board, node, reading: str, step: float = 0.004) -> tuple[bool, ...]:
    """One period: advance the odometry distance, show *reading*, tick; return the bits published."""
    board[keys.DISTANCE] = board[keys.DISTANCE] + step
    board[keys.OBSERVATION] = observation(line=bits(reading))
    assert tick(node) is Status.SUCCESS
    return board[keys.OBSERVATION].line


def beliefs(board) -> list[str]:
    return board[keys.HEALTH].labels()


def test_healthy_readings_pass_unchanged(board, make_node):
    node = make_node("LineSensorHealth")
    for reading in ("00100", "01100", "01000", "00100", "00110", "00010", "00100", "11111", "00100"):
        assert feed(board, node, reading) == bits(reading)
    assert beliefs(board) == []


def test_an_outer_element_stuck_at_1_is_the_odd_one_lit(board, make_node):
    node = make_node("LineSensorHealth", lit_readings="3")
    for _ in range(15):
        feed(board, node, "10100")  # the line under the centre, the outer left always lit
    assert beliefs(board) == ["line_sensor[0] stuck 1"]
    assert feed(board, node, "10100") == bits("00100")  # masked: following sees the centre only


def test_the_centre_stuck_at_1_is_convicted_when_the_line_is_at_the_edge(board, make_node):
    node = make_node("LineSensorHealth")
    for _ in range(20):
        feed(board, node, "00100")  # lit for 8 cm: plausible, a straight
    assert beliefs(board) == []
    for _ in range(3):
        feed(board, node, "00101")  # the line under the outer right, the centre still lit
    assert beliefs(board) == ["line_sensor[2] stuck 1"]


def test_noise_once_is_not_a_stuck_element(board, make_node):
    node = make_node("LineSensorHealth")
    for reading in ("00100",) * 20 + ("10100", "00100", "10100", "00100"):
        feed(board, node, reading)
    assert beliefs(board) == []


def test_a_bar_across_does_not_convict_the_element_lit_longest(board, make_node):
    node = make_node("LineSensorHealth")
    for reading in ("00100",) * 30 + ("11111",) * 5 + ("00100",) * 5:
        feed(board, node, reading)
    assert beliefs(board) == []


def test_an_inner_element_stuck_at_0_is_crossed_unseen(board, make_node):
    node = make_node("LineSensorHealth", dark_events="2")
    # The line swings from under the inner left to under the inner right and back, the centre dark.
    for reading in ("01000", "00000", "00010", "00000", "01000"):
        feed(board, node, reading)
    assert beliefs(board) == ["line_sensor[2] stuck 0"]
    # Masked: with nothing seen right after the inner left, the line is under the centre.
    feed(board, node, "01000")
    assert feed(board, node, "00000") == bits("00100")


def convict_centre_dark(board, node) -> None:
    for reading in ("01000", "00000", "00010", "00000", "01000"):
        feed(board, node, reading)
    assert beliefs(board) == ["line_sensor[2] stuck 0"]


def test_a_masked_centre_does_not_take_a_line_that_went_out_past_its_neighbour(board, make_node):
    # Challenge 3, centre stuck at 0, at the right angle: the corner's paint lit the inner and
    # outer right, then nothing. Inferred under the centre, the line had "passed the centre" since
    # the outer right saw it, so tight-curve recovery (since_centre) forgot the corner: the robot
    # crossed it straight and left the track.
    node = make_node("LineSensorHealth")
    convict_centre_dark(board, node)
    for reading in ("00010",) * 3 + ("00011",) * 4:
        feed(board, node, reading)
    assert feed(board, node, "00000") == bits("00000")


def test_a_masked_centre_does_not_take_the_line_from_one_flipped_bit(board, make_node):
    # Challenge 4, centre stuck at 0, just after the left loop's corner: one flipped inner-right
    # bit, inferred as the line under the centre for 3 cm, hid the corner from tight-curve recovery.
    node = make_node("LineSensorHealth")
    convict_centre_dark(board, node)
    for reading in ("11000", "11000", "00000", "00010"):
        feed(board, node, reading)
    assert feed(board, node, "00000") == bits("00000")
    feed(board, node, "00010")
    feed(board, node, "00010")  # seen twice: the line, and it went on onto the centre
    assert feed(board, node, "00000") == bits("00100")


def test_an_outer_element_stuck_at_0_is_convicted_by_a_bar_and_lit_for_the_lap(board, make_node):
    node = make_node("LineSensorHealth", outer_dark_distance="0.3")
    for _ in range(100):
        feed(board, node, "00100")  # 40 cm with the outer right dark
    assert feed(board, node, "11110") == bits("11110")
    assert beliefs(board) == []  # a bar, or a sharp corner's paint: not known yet
    # The line goes on under the centre: it was a full bar, and the outer right missed it; it
    # reads the bar once, so the lap check sees all five within its window.
    assert feed(board, node, "00100") == bits("00101")
    assert beliefs(board) == ["line_sensor[4] stuck 0"]
    assert feed(board, node, "00100") == bits("00100")


def test_an_outer_element_dark_since_the_start_is_convicted_by_the_start_line(board, make_node):
    node = make_node("LineSensorHealth", outer_dark_distance="0.3")
    for _ in range(20):
        feed(board, node, "00100")  # 8 cm: the robot starts just before the start line
    feed(board, node, "11110")
    assert feed(board, node, "00100") == bits("00101")
    assert beliefs(board) == ["line_sensor[4] stuck 0"]


def test_an_outer_element_lit_lately_is_not_convicted_by_a_bar_it_missed(board, make_node):
    node = make_node("LineSensorHealth", outer_dark_distance="0.3")
    for reading in ("00100", "00110", "00111", "00110") + ("00100",) * 20 + ("11110", "00100"):
        feed(board, node, reading)
    assert beliefs(board) == []  # it saw the line 8 cm ago: healthy, the bar was met at an angle


def test_a_sharp_corner_does_not_convict_the_outer_element(board, make_node):
    node = make_node("LineSensorHealth")
    for reading in ("00100",) * 100 + ("00110", "00111", "01111", "01111", "00000", "00000"):
        assert feed(board, node, reading) == bits(reading)
    assert beliefs(board) == []


def test_a_healthy_outer_element_lit_late_in_the_bar_is_not_convicted(board, make_node):
    node = make_node("LineSensorHealth")
    for reading in ("00100",) * 100 + ("01111", "11111", "00100"):  # crossing the bar at an angle
        feed(board, node, reading)
    assert beliefs(board) == []


def convict_outer_left(board, node) -> None:
    for reading in ("00100",) * 100 + ("01111", "00100"):
        feed(board, node, reading)
    assert beliefs(board) == ["line_sensor[0] stuck 0"]


def test_a_masked_outer_element_sees_the_line_leaving_outward(board, make_node):
    node = make_node("LineSensorHealth")
    convict_outer_left(board, node)
    for reading in ("00100", "01100", "01000"):
        feed(board, node, reading)
    assert feed(board, node, "00000") == bits("10000")  # the line went on out, onto the dead element


def test_a_masked_outer_element_sees_a_sharp_corner_sweep_out(board, make_node):
    node = make_node("LineSensorHealth")
    convict_outer_left(board, node)
    for reading in ("00100",) * 10 + ("01100",) * 5:  # the corner's paint, a line's width
        feed(board, node, reading)
    assert feed(board, node, "00000") == bits("10000")


def convict_outer_right_lit(board, node) -> None:
    for reading in ("00001",) * 10 + ("00101",) * 5:  # lit from the start, the line came later
        feed(board, node, reading)
    assert beliefs(board) == ["line_sensor[4] stuck 1"]


def test_one_reading_on_the_neighbour_before_a_gap_is_no_sweep_out(board, make_node):
    # Challenge 4, seed 4, outer right stuck at 1: the line under the centre stepped onto its right
    # neighbour for one reading where the gap begins; taken as a sweep, the robot turned right
    # into the gap, met the line again across and followed it back.
    node = make_node("LineSensorHealth")
    convict_outer_right_lit(board, node)
    for reading in ("00101",) * 10 + ("00111",):
        feed(board, node, reading)
    assert feed(board, node, "00001") == bits("00000")


def test_a_corner_whose_paint_lasts_a_little_over_cross_distance_is_swept_onto(board, make_node):
    # Challenge 4, seed 1, outer right stuck at 1: the line had drifted right just before the right
    # angle, so the pair lit for 2.2 cm (7 readings); read as a gap, the robot left the track.
    node = make_node("LineSensorHealth")
    convict_outer_right_lit(board, node)
    for reading in ("00101",) * 10 + ("00111",) * 7:
        feed(board, node, reading)
    assert feed(board, node, "00001") == bits("00001")


def test_a_masked_outer_element_does_not_follow_a_corner_the_other_way(board, make_node):
    node = make_node("LineSensorHealth")
    convict_outer_left(board, node)
    for reading in ("00100",) * 10 + ("00110", "00111", "01111"):
        feed(board, node, reading)
    assert feed(board, node, "00000") == bits("00000")


def test_a_masked_outer_element_does_not_follow_a_line_that_ends_in_a_gap(board, make_node):
    node = make_node("LineSensorHealth")
    convict_outer_left(board, node)
    for reading in ("00100",) * 10 + ("01100",) * 20:
        feed(board, node, reading)
    assert feed(board, node, "00000") == bits("00000")


def test_an_element_that_changes_is_healthy_again(board, make_node):
    node = make_node("LineSensorHealth")
    for _ in range(15):
        feed(board, node, "10100")
    assert beliefs(board) == ["line_sensor[0] stuck 1"]
    feed(board, node, "00100")
    assert beliefs(board) == []
    assert feed(board, node, "10100") == bits("10100")


def test_reset_forgets_the_beliefs_of_the_node(board, make_node):
    node = make_node("LineSensorHealth")
    for _ in range(15):
        feed(board, node, "10100")
    node.reset_state()
    assert feed(board, node, "00100") == bits("00100")


def test_an_outer_element_that_once_saw_the_line_is_left_alone_until_convicted(board, make_node):
    node = make_node("LineSensorHealth", outer_dark_distance="0.3")
    for reading in ("10000", "11000", "01100") + ("00100",) * 100 + ("01100", "01100", "01000", "01000"):
        feed(board, node, reading)
    assert beliefs(board) == []  # not convicted: no bar yet, and it lit once
    assert feed(board, node, "00000") == bits("00000")  # a healthy robot's reading, untouched


def test_an_outer_element_dark_since_the_start_that_misses_the_line_drifting_out_is_dead(board, make_node):
    node = make_node("LineSensorHealth")
    for reading in ("00100",) * 100 + ("01100", "01100", "01000", "01000"):
        assert feed(board, node, reading) == bits(reading)
    # The line left past the inner left and the outer left, dark since the start, never saw it.
    assert feed(board, node, "00000") == bits("10000")
    assert beliefs(board) == ["line_sensor[0] stuck 0"]


def test_a_healthy_outer_element_seeing_the_line_drift_out_is_not_convicted(board, make_node):
    node = make_node("LineSensorHealth")
    for reading in ("00100",) * 100 + ("01100", "01100", "01000", "01000", "10000", "10000", "00000"):
        assert feed(board, node, reading) == bits(reading)
    assert beliefs(board) == []


def test_the_drift_out_is_seen_through_a_bit_flipped_as_the_line_leaves(board, make_node):
    node = make_node("LineSensorHealth")
    for reading in ("00100",) * 100 + ("01100", "01100", "01000", "01000", "00010"):
        feed(board, node, reading)
    assert feed(board, node, "00000") == bits("10000")  # the inner right lit once: a flip
    assert beliefs(board) == ["line_sensor[0] stuck 0"]


def test_a_masked_outer_element_keeps_the_line_through_one_flipped_reading(board, make_node):
    node = make_node("LineSensorHealth")
    convict_outer_left(board, node)
    for reading in ("00100", "01100", "01100", "01000", "01000"):
        feed(board, node, reading)
    assert feed(board, node, "00000") == bits("10000")
    assert feed(board, node, "00100") == bits("10100")  # one reading: most likely a flipped bit
    assert feed(board, node, "00000") == bits("10000")  # the line is still out on the left
    feed(board, node, "01000")
    assert feed(board, node, "01000") == bits("01000")  # two in a row: the line is back


def test_two_bits_flipped_in_a_gap_are_no_sharp_corner(board, make_node):
    node = make_node("LineSensorHealth")
    convict_outer_left(board, node)
    for reading in ("00100",) * 10 + ("00000",) * 30 + ("00010", "01000"):
        feed(board, node, reading)
    assert feed(board, node, "00000") == bits("00000")  # the line jumped over the middle: noise


def test_one_bit_flipped_in_a_gap_is_no_sweep_out(board, make_node):
    node = make_node("LineSensorHealth")
    convict_outer_left(board, node)
    for reading in ("00100",) * 10 + ("00000",) * 30 + ("01000",):
        feed(board, node, reading)
    assert feed(board, node, "00000") == bits("00000")


def test_a_sharp_corner_whose_paint_shrank_to_the_inner_element_is_followed(board, make_node):
    node = make_node("LineSensorHealth")
    convict_outer_left(board, node)
    for reading in ("00100",) * 10 + ("01100", "01110", "01000"):
        feed(board, node, reading)
    assert feed(board, node, "00000") == bits("10000")  # the paint reached the left, not the right


def test_a_masked_outer_element_follows_a_drift_through_one_flipped_reading(board, make_node):
    node = make_node("LineSensorHealth", outer_dark_distance="0.3")
    convict_outer_left(board, node)
    for reading in ("00100",) * 10 + ("01100",) * 5 + ("01000",) * 5 + ("01100",):
        feed(board, node, reading)
    assert feed(board, node, "00000") == bits("10000")


def test_an_outer_element_follows_a_sharp_corner_whose_paint_reached_its_side(board, make_node):
    node = make_node("LineSensorHealth")
    convict_outer_left(board, node)
    for reading in ("00100",) * 10 + ("01100", "01110", "01110", "01110"):
        feed(board, node, reading)
    assert feed(board, node, "00000") == bits("10000")


def test_a_sharp_corner_then_a_flipped_bit_does_not_convict_the_far_outer_element(board, make_node):
    node = make_node("LineSensorHealth")
    for reading in ("00100",) * 100 + ("11100", "11110", "00010", "00000"):
        assert feed(board, node, reading) == bits(reading)
    assert beliefs(board) == []
