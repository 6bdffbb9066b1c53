"""Helpers for the behaviour tests: a blackboard window, observations, line bits, one tick."""

from __future__ import annotations

from typing import Any

import py_trees
from py_trees.common import Access

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.sim.observation import Observation


class Board:
    """A test's window on the blackboard: a client with write access to every key."""

    def __init__(self) -> None:
        self.client = py_trees.blackboard.Client(name="test board")
        for key in (*keys.ALL_KEYS,):
            self.client.register_key(key=key, access=Access.WRITE)

    def __getitem__(self, key: str) -> Any:
        return getattr(self.client, key)

    def __setitem__(self, key: str, value: Any) -> None:
        setattr(self.client, key, value)


def observation(
    time: float = 0.0,
    line: tuple[bool, ...] = (False, False, True, False, False),
    ranges: tuple[int, int, int] = (80, 80, 80),
    encoders: tuple[int, int] = (0, 0),
) -> Observation:
    """An observation with readable defaults (centre sensor on the line, nothing seen)."""
    return Observation(time=time, line=tuple(line), ranges=ranges, encoders=encoders)  # type: ignore[arg-type]


def bits(text: str) -> tuple[bool, bool, bool, bool, bool]:
    """``"00100"`` -> the five line bits, leftmost first."""
    assert len(text) == 5
    return tuple(c == "1" for c in text)  # type: ignore[return-value]


def tick(node: py_trees.behaviour.Behaviour) -> py_trees.common.Status:
    """Tick once and return the status."""
    node.tick_once()
    return node.status


def spin(
    board: Board, node: py_trees.behaviour.Behaviour, omega: float, steps: int, dt: float = 0.01
) -> None:
    """Tick ``node`` ``steps`` times while the odometry heading turns at ``omega`` rad/s."""
    import math

    for _ in range(steps):
        x, y, heading = board[keys.POSE]
        heading = math.atan2(math.sin(heading + omega * dt), math.cos(heading + omega * dt))
        board[keys.POSE] = (x, y, heading)
        board[keys.SPEED] = (0.0, omega)
        node.tick_once()


def advance(board: Board, metres: float, v: float = 0.25) -> None:
    """Move the odometry ``metres`` forward along the current heading at speed ``v``."""
    import math

    x, y, heading = board[keys.POSE]
    board[keys.POSE] = (x + metres * math.cos(heading), y + metres * math.sin(heading), heading)
    board[keys.DISTANCE] = board[keys.DISTANCE] + abs(metres)
    board[keys.SPEED] = (v, 0.0)


def spin_until_done(
    board: Board, node: py_trees.behaviour.Behaviour, omega: float, limit: int = 1000
) -> float:
    """Spin (see :func:`spin`) until ``node`` stops running; return the heading change in radians."""
    turned = 0.0
    for _ in range(limit):
        spin(board, node, omega, 1)
        turned += omega * 0.01
        if node.status is not py_trees.common.Status.RUNNING:
            return turned
    raise AssertionError(f"{node.name} still running after {limit} ticks")
