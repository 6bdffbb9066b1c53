"""The health nodes' fast paths are their full rules' ticks: same output, same state, tick by tick.

``LineSensorHealth`` and ``RangerHealth`` take a short path on the usual tick (an unchanged reading
that no rule acts on). Each test drives a node through a long random but seeded sequence — holds,
sweeps, bars, gaps, stuck elements that get convicted and recover, the obstacle mode coming and
going — once with the fast path and once without, and compares what it publishes, what it believes
and every field of its state after every tick. A rule changed so that the fast path no longer
matches it fails here.
"""

from __future__ import annotations

import copy
import math
import random
from collections.abc import Callable, Iterator

import pytest

from behaviours.helpers import bits, observation, tick
from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.robot.config import DEFAULT_ROBOT

PLAIN = (list, tuple, frozenset, float, int, bool, type(None))

ONE_LINE_WALK = ("10000", "01000", "01100", "00100", "00110", "00010", "00001")
"""One line's readings from the far left to the far right of the bar."""


def state(node) -> dict[str, object]:
    """Every field of the node's own state (the ones reset_state and configure set)."""
    return {k: copy.copy(v) for k, v in vars(node).items() if k.startswith("_") and isinstance(v, PLAIN)}


def line_readings(rng: random.Random) -> Iterator[tuple[str, float, bool]]:
    """(reading, travel, obstacle mode) per period: a line wandering under the bar, bars and gaps,
    a stuck element now and then (an outer one dark from the start), bits flipped by noise."""
    position, following = 3, True
    stuck: tuple[int, str] | None = (rng.choice((0, 4)), "0")
    while True:
        roll = rng.random()
        if roll < 0.04:
            burst = [rng.choice(("11111", "11100", "00111", "01110"))] * rng.randint(1, 5)
        elif roll < 0.08:
            burst = ["00000"] * rng.randint(1, 30)
        else:
            position = min(6, max(0, position + rng.choice((-1, 1))))
            burst = [ONE_LINE_WALK[position]] * rng.randint(1, 25)
        if rng.random() < 0.08:
            stuck = None if stuck else (rng.randrange(5), rng.choice("01"))
        for reading in burst:
            if rng.random() < 0.04:
                following = not following
            chars = list(reading)
            if stuck:
                chars[stuck[0]] = stuck[1]
            if rng.random() < 0.01:
                i = rng.randrange(5)
                chars[i] = "1" if chars[i] == "0" else "0"
            yield "".join(chars), rng.choice((0.0, 0.002, 0.004, 0.004, 0.006)), following


def range_readings(rng: random.Random) -> Iterator[tuple[tuple[int, int, int], float, float, bool]]:
    """(ranges, travel, turn, obstacle mode) per period: mostly nothing in sight; obstacles coming
    nearer, walls beside, rangers stuck at a value or at the minimum."""
    following = True
    while True:
        roll = rng.random()
        n = rng.randint(5, 80)
        if roll < 0.6:
            burst = [(80, 80, 80)] * n
        elif roll < 0.75:
            start = rng.randint(20, 79)
            burst = [(80, max(8, start - k // 2), 80) for k in range(n)]
        elif roll < 0.85:
            side = rng.randint(8, 40)
            burst = [(side, 80, 80) if rng.random() < 0.5 else (80, 80, side)] * n
        else:
            value = rng.choice((8, 8, 30, 50))
            k = rng.randrange(3)
            burst = [tuple(value if j == k else 80 for j in range(3))] * n  # type: ignore[misc]
        turning = rng.random() < 0.3
        if rng.random() < 0.1:
            following = not following
        for ranges in burst:
            yield (
                ranges,
                rng.choice((0.0, 0.005, 0.01)),
                (rng.uniform(-0.2, 0.2) if turning else 0.0),
                following,
            )


def run(board, make_node, tag: str, feed: Callable, readings: Iterator, fast: bool, ticks: int):
    keys.seed_blackboard(DEFAULT_ROBOT)  # a fresh health record
    node = make_node(tag)
    node.fast_path = fast
    calls = 0
    steady = node._steady

    def counted(*args):
        nonlocal calls
        calls += 1
        return steady(*args)

    node._steady = counted
    record = []
    for k, item in zip(range(ticks), readings):
        published = feed(board, node, k, item)
        record.append((published, list(board[keys.HEALTH].history), state(node)))
    return record, calls


def feed_line(board, node, k: int, item: tuple[str, float, bool]) -> tuple[bool, ...]:
    reading, step, following = item
    board[keys.DISTANCE] = board[keys.DISTANCE] + step
    board[keys.OBSTACLE_ACTIVE] = not following
    board[keys.OBSERVATION] = observation(time=0.01 * k, line=bits(reading))
    assert tick(node).name == "SUCCESS"
    return board[keys.OBSERVATION].line


def feed_ranges(board, node, k: int, item) -> tuple[int, int, int]:
    ranges, step, turn, following = item
    x, y, heading = board[keys.POSE]
    heading = math.remainder(heading + turn, math.tau)
    board[keys.POSE] = (x + step * math.cos(heading), y + step * math.sin(heading), heading)
    board[keys.DISTANCE] = board[keys.DISTANCE] + step
    board[keys.OBSTACLE_ACTIVE] = not following
    board[keys.OBSERVATION] = observation(time=0.01 * k, ranges=ranges)
    assert tick(node).name == "SUCCESS"
    return board[keys.OBSERVATION].ranges


def compare(board, make_node, tag: str, feed: Callable, readings: Callable, seed: int) -> None:
    """The node's run with its fast path is its run without, tick by tick; both convict and clear."""
    fast, calls = run(board, make_node, tag, feed, readings(random.Random(seed)), True, 3000)
    full, none = run(board, make_node, tag, feed, readings(random.Random(seed)), False, 3000)
    assert none == 0 and calls > 1000  # the fast path is most ticks, and off when told
    labels = [label for _, _, label in fast[-1][1]]
    assert any(labels) and not all(labels)  # sensors believed broken, and healthy again
    for k, (a, b) in enumerate(zip(fast, full)):
        assert a == b, f"tick {k}"


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_the_line_sensor_fast_path_is_the_full_rules(board, make_node, seed):
    compare(board, make_node, "LineSensorHealth", feed_line, line_readings, seed)


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_the_ranger_fast_path_is_the_full_rules(board, make_node, seed):
    compare(board, make_node, "RangerHealth", feed_ranges, range_readings, seed)
