"""HeadingHistory: the unwrapped odometry heading against travel, and the turn over a window of travel."""

from __future__ import annotations

import math

import pytest

from bt_linebot.agent.behaviours.heading_history import HeadingHistory, wrap


def arc(history: HeadingHistory, curvature: float, metres: float, step: float = 0.01, start=(0.0, 0.0)):
    """Drive an arc of *curvature* (1/m) for *metres*, one sample per *step*, wrapping the heading."""
    distance, heading = start
    for _ in range(round(metres / step)):
        distance += step
        heading = math.remainder(heading + curvature * step, math.tau)
        history.add(distance, heading)
    return distance, heading


def test_wrap_is_in_minus_pi_to_pi():
    assert wrap(math.pi) == pytest.approx(-math.pi)
    assert wrap(3 * math.pi / 2) == pytest.approx(-math.pi / 2)
    assert wrap(-0.25) == pytest.approx(-0.25)


def test_fewer_than_two_samples_measure_nothing():
    history = HeadingHistory()
    assert history.last is None and not history
    assert history.turn_over(0.1) == (0.0, 0.0) and history.turn() == (0.0, 0.0)
    assert history.turn_to(1.0) == 0.0
    history.add(0.5, 1.0)
    assert history.last == (0.5, 1.0)
    assert history.turn_over(0.1) == (0.0, 0.0)


def test_the_turn_over_a_window_unwraps_across_the_heading_wrap():
    history = HeadingHistory()
    history.add(0.0, math.pi - 0.05)
    arc(history, curvature=2.0, metres=0.5, start=(0.0, math.pi - 0.05))  # crosses +pi / -pi
    turn, travel = history.turn_over(0.2)
    assert travel == pytest.approx(0.2)
    assert turn / travel == pytest.approx(2.0)
    assert history.turn() == pytest.approx((1.0, 0.5))  # the whole history
    assert history.last[1] > math.pi  # unwrapped


def test_a_window_longer_than_the_history_measures_all_of_it():
    history = HeadingHistory()
    history.add(0.0, 0.0)
    arc(history, curvature=-3.0, metres=0.05)
    turn, travel = history.turn_over(1.0)
    assert travel == pytest.approx(0.05) and turn == pytest.approx(-0.15)


def test_trim_keeps_the_window_and_turn_is_then_the_window_s_turn():
    history = HeadingHistory()
    history.add(0.0, 0.0)
    arc(history, curvature=1.0, metres=0.3)
    arc(history, curvature=5.0, metres=0.1, start=history.last)
    history.trim(0.1)
    assert len(history) == 11  # the sample 0.1 m back and the ten after it
    assert history.turn() == pytest.approx(history.turn_over(0.1))
    assert history.turn()[0] / 0.1 == pytest.approx(5.0)


def test_restart_measures_from_the_newest_sample():
    history = HeadingHistory()
    history.add(0.0, 0.0)
    arc(history, curvature=4.0, metres=0.2)
    history.restart()
    assert len(history) == 1
    arc(history, curvature=1.0, metres=0.1, start=history.last)
    assert history.turn()[0] == pytest.approx(0.1)


def test_rebase_keeps_the_turns_and_drops_the_jump():
    history = HeadingHistory()
    history.add(0.0, 0.0)
    arc(history, curvature=2.0, metres=0.1)  # turned 0.2 rad
    history.rebase(0.11, -3.0)  # the odometry re-anchored: heading -3 is "the same direction"
    assert history.last == (0.11, -3.0)
    assert history.turn() == pytest.approx((0.2, 0.11))
    history.add(0.12, -2.98)
    assert history.turn()[0] == pytest.approx(0.22)


def test_a_bounded_history_drops_its_oldest_samples():
    history = HeadingHistory(maxlen=5)
    history.add(0.0, 0.0)
    arc(history, curvature=1.0, metres=0.1)
    assert len(history) == 5
    assert history.turn() == pytest.approx((0.04, 0.04))


def test_clear_forgets_everything():
    history = HeadingHistory()
    arc(history, curvature=1.0, metres=0.1)
    history.clear()
    assert history.last is None and len(history) == 0
