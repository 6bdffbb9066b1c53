"""GroundHistory: the paper's 100-entry ring buffer of line readings, with odometry."""

from __future__ import annotations

import math

import pytest

from bt_linebot.agent.ground_history import ONE_LINE, GroundHistory


def b(text: str) -> tuple[bool, ...]:
    return tuple(c == "1" for c in text)


def test_a_ring_of_the_last_size_readings_newest_first():
    history = GroundHistory(3)
    for i, text in enumerate(["10000", "01000", "00100", "00010"]):
        history.push(b(text), float(i), 0.0, float(i))
    assert history.count == 3
    assert [history.newest(a) for a in range(3)] == [b("00010"), b("00100"), b("01000")]
    with pytest.raises(IndexError):
        history.newest(3)


def test_outer_weights_follow_the_papers_recency_formula():
    history = GroundHistory(100)
    for text in ["10000", "00000", "00001", "00000"]:
        history.push(b(text), 0.0, 0.0, 0.0)
    # ages: 00000 -> 0, 00001 -> 1, 00000 -> 2, 10000 -> 3; weight = 100 - age
    assert history.outer_weights() == (97, 99)


def test_outer_weights_within_a_distance_and_without_isolated_bits():
    history = GroundHistory(100)
    history.push(b("11000"), 0.0, 0.0, 0.00)
    history.push(b("10000"), 0.0, 0.0, 0.01)
    history.push(b("00100"), 0.0, 0.0, 0.50)
    history.push(b("00101"), 0.0, 0.0, 0.51)  # isolated: the inner neighbour never saw it
    history.push(b("00100"), 0.0, 0.0, 0.52)
    assert history.outer_weights(within=0.1, ignore_isolated=True) == (0, 0)
    assert history.outer_weights(within=None, ignore_isolated=True) == (96 + 97, 0)
    assert history.outer_weights(within=0.1) == (0, 99)


def test_one_line_lights_side_by_side_sensors_only():
    assert all(ONE_LINE[b(t)] for t in ["00000", "10000", "11000", "01110", "00011", "11111"])
    assert not any(ONE_LINE[b(t)] for t in ["10100", "00101", "10001", "11011", "01010"])
    assert len(ONE_LINE) == 32


def test_an_outer_bit_flipped_twice_beside_the_centre_is_not_a_curve():
    # The centre sensor holds the line; the outer left bit reads 1 twice in a row (noise): the two
    # readings support each other, but no single line lights the outer sensor and the centre
    # with the sensor between them dark.
    history = GroundHistory(100)
    for i, text in enumerate(["00100"] * 5 + ["10100", "10100"] + ["00100"] * 5 + ["00000"]):
        history.push(b(text), 0.0, 0.0, 0.004 * i)
    assert history.outer_weights(within=0.2, ignore_isolated=True) == (0, 0)
    # A real line leaving to the left, by way of the inner sensor, still counts.
    history = GroundHistory(100)
    for i, text in enumerate(["00100", "01100", "01000", "11000", "10000", "10000", "00000"]):
        history.push(b(text), 0.0, 0.0, 0.004 * i)
    assert history.outer_weights(within=0.2, ignore_isolated=True) == (99 + 98 + 97, 0)


def test_an_outer_bit_flipped_twice_in_a_gap_is_not_a_curve():
    # In a track interruption no sensor sees the line; the outer right bit reads 1 twice in a row.
    history = GroundHistory(100)
    texts = ["00100"] * 5 + ["00000"] * 10 + ["00001", "00001"] + ["00000"] * 2
    for i, text in enumerate(texts):
        history.push(b(text), 0.0, 0.0, 0.004 * i)
    assert history.outer_weights(within=0.2, ignore_isolated=True) == (0, 0)
    assert history.outer_weights(within=0.2) == (0, 98 + 97)
    # Three in a row is still noise at five times the default flip rate (challenge 4, seed 13).
    for k in range(3):
        history.push(b("00001"), 0.0, 0.0, 0.08 + 0.004 * k)
    history.push(b("00000"), 0.0, 0.0, 0.092)
    assert history.outer_weights(within=0.2, ignore_isolated=True) == (0, 0)
    # Four in a row is a line (the gap ended off to the side), inner neighbour or not.
    for k in range(4):
        history.push(b("00001"), 0.0, 0.0, 0.10 + 0.004 * k)
    history.push(b("00000"), 0.0, 0.0, 0.116)
    assert history.outer_weights(within=0.2, ignore_isolated=True) == (0, 99 + 98 + 97 + 96)


def test_detections_parted_from_the_line_by_darkness_are_not_a_curve():
    # Noise in an interruption: inner, then outer twice, scattered among dark readings.
    history = GroundHistory(100)
    texts = ["00100"] * 5 + ["00000"] * 20 + ["01000", "00000", "10000", "00000", "00000", "10000", "00000"]
    for i, text in enumerate(texts):
        history.push(b(text), 0.0, 0.0, 0.004 * i)
    assert history.outer_weights(within=0.2, ignore_isolated=True) == (0, 0)
    # The same readings right after the line followed (no dark stretch between): a curve.
    history = GroundHistory(100)
    texts = ["00100"] * 5 + ["01000", "00000", "10000", "00000", "00000", "10000", "00000"]
    for i, text in enumerate(texts):
        history.push(b(text), 0.0, 0.0, 0.004 * i)
    assert history.outer_weights(within=0.2, ignore_isolated=True) == (99 + 96, 0)


def test_a_line_leaving_across_the_dark_band_between_inner_and_outer_still_counts():
    # The line (2 cm) is lost between the inner and the outer sensor for a reading or two.
    history = GroundHistory(100)
    for i, text in enumerate(["00100", "00110", "00010", "00000", "00001", "00000"]):
        history.push(b(text), 0.0, 0.0, 0.004 * i)
    assert history.outer_weights(within=0.2, ignore_isolated=True) == (0, 99)


def test_all_seen_within_a_travel_window():
    history = GroundHistory(100)
    history.push(b("11100"), 0.0, 0.0, 1.00)
    history.push(b("00111"), 0.0, 0.0, 1.02)
    assert history.all_seen_within(1.02, 0.05)
    assert not history.all_seen_within(1.10, 0.05)


def test_position_back_by_travel():
    history = GroundHistory(100)
    for i in range(30):
        history.push(b("00100"), 0.01 * i, 0.0, 0.01 * i)
    assert history.position_back(0.095) == pytest.approx((0.19, 0.0))
    assert history.position_back(1.0) is None


def test_reanchor_moves_the_recorded_path_with_the_odometry():
    history = GroundHistory(10)
    for i in range(5):
        history.push(b("00100"), 0.1 * i, 0.0, 0.1 * i)
    history.reanchor((0.4, 0.0, 0.0), (0.0, 1.0, math.pi / 2))
    assert history.position_back(0.0) == pytest.approx((0.0, 1.0))
    assert history.position_back(0.4) == pytest.approx((0.0, 0.6))


def test_the_local_sweep_search_agrees_with_a_scan_of_the_whole_history() -> None:
    """``_swept`` walks out from the run; on any history of growing distances it answers as a full scan."""
    import random

    from bt_linebot.agent.ground_history import SWEEP_DISTANCE, GroundHistory

    rng = random.Random(13)
    for _ in range(300):
        n = rng.randint(1, 60)
        entries = [tuple(rng.random() < 0.3 for _ in range(5)) for _ in range(n)]
        dists = sorted((rng.uniform(0.0, 0.3) for _ in range(n)), reverse=True)  # newest first
        if rng.random() < 0.3:
            dists = [round(d, 2) for d in dists]  # ties: the robot turning on the spot
        newest = rng.randrange(n)
        oldest = rng.randrange(newest, min(n, newest + 3))
        inner = rng.choice((1, 3))
        low, high = dists[oldest] - SWEEP_DISTANCE, dists[newest] + SWEEP_DISTANCE
        full = any(e[inner] and low <= d <= high for e, d in zip(entries, dists, strict=True))
        assert GroundHistory._swept(entries, dists, newest, oldest, inner) == full


def test_most_lit_within_counts_one_reading_at_a_time() -> None:
    history = GroundHistory(10)
    for i, text in enumerate(["11111", "00100", "11000", "00011", "10001"]):
        history.push(tuple(c == "1" for c in text), 0.0, 0.0, 0.01 * i)
    assert history.all_seen_within(0.04, 0.035)  # every sensor, spread over several readings ...
    assert history.most_lit_within(0.04, 0.035) == 2  # ... never more than two at once
    assert history.most_lit_within(0.04, 0.05) == 5  # the window reaches the full bar


def test_forgetting_the_readings_keeps_where_each_sensor_last_saw_the_line():
    history = GroundHistory(10)
    history.push((True, False, False, False, True), 0.1, 0.0, 0.5)
    history.push((False, False, True, False, False), 0.2, 0.0, 0.6)
    history.forget_readings()
    assert history.count == 0
    assert history.outer_weights() == (0, 0)
    assert history.position_back(0.0) is None
    assert history.last_seen == [0.5, -math.inf, 0.6, -math.inf, 0.5]
    history.push((False, True, False, False, False), 0.3, 0.0, 0.7)
    assert history.count == 1 and history.newest() == (False, True, False, False, False)


def test_outer_readings_the_line_came_back_from_under_the_centre_do_not_count():
    # Challenge 4, seed 3, competition tree at 5x wheel slip, out of the 30 cm interruption: the bar
    # met the line on its right (00001 x8), swung over it and lost it on the left (11000). The
    # older right readings outweighed the newer left ones: the recovery spun right, the wrong way.
    texts = "00010 00000 00001 00001 00001 00001 00000 00001 00001 00001 00001 00001 00001 00001 00001"
    texts += " 00000 00010 00010 00110 00110 00100 01100 01100 11100 11100 11000 11000 01000 01000 00000"
    history = GroundHistory(100)
    for i, text in enumerate(texts.split()):
        history.push(b(text), 0.0, 0.0, 0.004 * i)
    left, right = history.outer_weights(within=0.2, ignore_isolated=True, ignore_crossings=True)
    assert right > 2 * left  # the paper's weights alone: right
    left, right = history.outer_weights(0.2, ignore_isolated=True, ignore_crossings=True, since_centre=True)
    assert (left, right) == (97 + 96 + 95 + 94, 0)
    # A flipped centre bit (one reading) after a line left on the right does not hide it.
    history = GroundHistory(100)
    for i, text in enumerate("00100 00100 00110 00011 00001 00001 00100 00000".split()):
        history.push(b(text), 0.0, 0.0, 0.004 * i)
    assert history.outer_weights(0.2, True, True, since_centre=True) == (0, 98 + 97 + 96)
    # A sharp corner's leg across the bar (11110: the centre lit with the outer left) still says
    # the line went left: only the middle alone (no outer sensor) marks the line's return.
    history = GroundHistory(100)
    for i, text in enumerate("00110 00110 11110 11110 11110 01100 00000".split()):
        history.push(b(text), 0.0, 0.0, 0.004 * i)
    assert history.outer_weights(0.2, True, True, since_centre=True) == (98 + 97 + 96, 0)
