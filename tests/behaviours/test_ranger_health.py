"""RangerHealth: a ranger whose reading contradicts the robot's motion is noticed and masked."""

from __future__ import annotations

import math

from py_trees.common import Status

from behaviours.helpers import advance, observation, tick
from bt_linebot.agent import blackboard_keys as keys


def feed(board, node, ranges: tuple[int, int, int]) -> tuple[int, int, int]:
    board[keys.OBSERVATION] = observation(ranges=ranges)
    assert tick(node) is Status.SUCCESS
    return board[keys.OBSERVATION].ranges


def turn(board, degrees: float) -> None:
    x, y, heading = board[keys.POSE]
    board[keys.POSE] = (x, y, math.remainder(heading + math.radians(degrees), math.tau))


def beliefs(board) -> list[str]:
    return board[keys.HEALTH].labels()


def test_readings_that_follow_the_motion_pass_unchanged(board, make_node):
    node = make_node("RangerHealth")
    for cm in range(60, 20, -1):  # an obstacle coming nearer as the robot drives on
        advance(board, 0.01)
        assert feed(board, node, (80, cm, 80)) == (80, cm, 80)
    assert beliefs(board) == []


def test_a_front_reading_that_stays_put_while_driving_toward_it_is_stuck(board, make_node):
    node = make_node("RangerHealth", stuck_travel="0.10")
    feed(board, node, (80, 30, 80))
    for _ in range(9):
        advance(board, 0.01)
        assert feed(board, node, (80, 30, 80)) == (80, 30, 80)
    advance(board, 0.011)
    assert feed(board, node, (80, 30, 80)) == (80, 80, 80)  # masked: nothing seen
    assert beliefs(board) == ["ranger[1] stuck 30"]


def test_a_side_reading_that_stays_put_while_turning_is_stuck(board, make_node):
    node = make_node("RangerHealth", stuck_turn="45")
    for _ in range(10):
        turn(board, 5.0)
        feed(board, node, (30, 80, 80))
    assert beliefs(board) == ["ranger[0] stuck 30"]
    assert feed(board, node, (30, 80, 80)) == (80, 80, 80)


def test_a_side_reading_at_its_minimum_while_turning_beside_a_wall_is_believed(board, make_node):
    node = make_node("RangerHealth", stuck_turn="45")
    board[keys.OBSTACLE_ACTIVE] = True
    for _ in range(20):
        turn(board, -5.0)  # turning right on the spot, the wall nearer than the ranger can tell
        assert feed(board, node, (8, 80, 80)) == (8, 80, 80)
    assert beliefs(board) == []


def test_a_side_reading_that_stays_put_while_driving_along_a_wall_is_believed(board, make_node):
    node = make_node("RangerHealth")
    for _ in range(50):
        advance(board, 0.01)
        assert feed(board, node, (21, 80, 80)) == (21, 80, 80)
    assert beliefs(board) == []


def test_a_close_front_reading_that_was_never_approached_is_not_believed(board, make_node):
    node = make_node("RangerHealth", sudden_range="15")
    assert feed(board, node, (80, 8, 80)) == (80, 80, 80)  # stuck at its minimum from the start
    advance(board, 0.01)
    assert feed(board, node, (80, 8, 80)) == (80, 80, 80)
    advance(board, 0.01)
    assert feed(board, node, (80, 9, 80)) == (80, 9, 80)  # it changes: a real reading after all


def test_a_front_stuck_at_its_minimum_from_the_start_is_convicted_by_driving_on(board, make_node):
    node = make_node("RangerHealth", sudden_range="15", stuck_travel="0.10")
    for _ in range(12):  # not believed, so the robot drives on: 12 cm toward something 8 cm away
        assert feed(board, node, (80, 8, 80)) == (80, 80, 80)
        advance(board, 0.01)
    assert beliefs(board) == ["ranger[1] stuck min"]


def test_an_obstacle_entering_the_beam_close_on_a_curve_is_believed(board, make_node):
    node = make_node("RangerHealth", sudden_range="15")
    feed(board, node, (80, 80, 80))
    advance(board, 0.01)
    assert feed(board, node, (80, 9, 80)) == (80, 9, 80)  # from nothing to 9 cm: a box met on a curve


def test_a_close_front_reading_during_the_obstacle_manoeuvre_is_believed(board, make_node):
    node = make_node("RangerHealth")
    board[keys.OBSTACLE_ACTIVE] = True
    assert feed(board, node, (80, 9, 80)) == (80, 9, 80)


def test_a_silent_front_between_two_close_sides_is_blind(board, make_node):
    node = make_node("RangerHealth", blind_side="25")
    feed(board, node, (80, 80, 80))
    assert feed(board, node, (12, 80, 14)) == (12, 12, 14)  # the nearer side stands in for it
    assert beliefs(board) == ["ranger[1] stuck max"]
    advance(board, 0.01)
    feed(board, node, (12, 40, 14))
    assert beliefs(board) == []


def test_a_ranger_that_changes_is_healthy_again(board, make_node):
    node = make_node("RangerHealth")
    for _ in range(10):
        turn(board, 5.0)
        feed(board, node, (20, 80, 80))
    assert beliefs(board) == ["ranger[0] stuck 20"]
    assert feed(board, node, (30, 80, 80)) == (30, 80, 80)
    assert beliefs(board) == []


def test_a_masked_front_with_a_side_touching_the_obstacle_reads_the_side(board, make_node):
    node = make_node("RangerHealth")
    feed(board, node, (80, 8, 80))  # stuck at its minimum: not believed
    for _ in range(11):
        advance(board, 0.01)
        feed(board, node, (80, 8, 80))
    assert beliefs(board) == ["ranger[1] stuck min"]
    assert feed(board, node, (8, 8, 80)) == (8, 8, 80)  # pushing against a box: the left sees it


def test_a_side_touching_during_the_obstacle_manoeuvre_is_not_a_blind_front(board, make_node):
    node = make_node("RangerHealth")
    board[keys.OBSTACLE_ACTIVE] = True
    assert feed(board, node, (8, 80, 80)) == (8, 80, 80)
    assert beliefs(board) == []


def test_a_side_stuck_at_its_minimum_is_not_an_obstacle_touching(board, make_node):
    node = make_node("RangerHealth")
    # Not believed (see below), so not an obstacle at the body's corner: the front is not blind.
    assert feed(board, node, (8, 80, 80)) == (80, 80, 80)
    assert beliefs(board) == []


def test_a_side_at_its_minimum_from_the_first_reading_is_not_believed(board, make_node):
    # Challenge 1, left ranger stuck at its minimum: a side at the body's corner counts as close
    # (ApproachObstacle's side_range), so the robot went round an obstacle that was not there at
    # the start, spun beside the "wall" and never followed the line the side_travel rule needs.
    node = make_node("RangerHealth", side_travel="0.5")
    for _ in range(50):
        assert feed(board, node, (8, 80, 80)) == (80, 80, 80)
        advance(board, 0.01)
    assert beliefs(board) == []
    advance(board, 0.011)
    assert feed(board, node, (8, 80, 80)) == (80, 80, 80)
    assert beliefs(board) == ["ranger[0] stuck min"]
    assert feed(board, node, (30, 80, 80)) == (30, 80, 80)  # it changed: believed again


def test_a_side_at_its_minimum_for_half_a_metre_of_line_following_is_stuck(board, make_node):
    node = make_node("RangerHealth", side_travel="0.5")
    feed(board, node, (80, 60, 80))  # the front has seen something: it is not blind
    feed(board, node, (8, 80, 80))
    for _ in range(49):
        advance(board, 0.01)
        assert feed(board, node, (8, 80, 80)) == (8, 80, 80)  # a box beside the line, perhaps
    assert beliefs(board) == []
    advance(board, 0.011)
    assert feed(board, node, (8, 80, 80)) == (80, 80, 80)  # no box is that long: masked
    assert beliefs(board) == ["ranger[0] stuck min"]


def test_a_side_at_its_minimum_along_a_wall_in_the_manoeuvre_is_believed(board, make_node):
    node = make_node("RangerHealth", side_travel="0.5")
    board[keys.OBSTACLE_ACTIVE] = True
    for _ in range(80):
        advance(board, 0.01)
        assert feed(board, node, (8, 80, 80)) == (8, 80, 80)
    board[keys.OBSTACLE_ACTIVE] = False  # the travel going round counts for nothing
    advance(board, 0.01)
    assert feed(board, node, (8, 80, 80)) == (8, 80, 80)
    assert beliefs(board) == []


def test_a_front_that_never_read_anything_is_blind_when_a_side_touches(board, make_node):
    node = make_node("RangerHealth")
    for _ in range(100):
        advance(board, 0.01)
        feed(board, node, (80, 80, 80))
    # Pushing against a box the front never saw: its corner touches the left ranger's beam.
    assert feed(board, node, (8, 80, 80)) == (8, 8, 80)
    assert beliefs(board) == ["ranger[1] stuck max"]


def test_a_front_that_saw_the_obstacle_is_not_blind_when_a_side_touches(board, make_node):
    node = make_node("RangerHealth")
    for cm in (80, 60, 40, 80, 80):  # it saw a box, then the box went past on a curve
        advance(board, 0.01)
        feed(board, node, (80, cm, 80))
    assert feed(board, node, (8, 80, 80)) == (8, 80, 80)
    assert beliefs(board) == []
