"""What a replay needs from the agent during a run, beyond the trace: node statuses and its beliefs.

Attached to the agent's tree only when a replay is asked for (``--html``); otherwise nothing of this
module runs, or is even imported. Per tick it does two cheap things:

- the statuses of the nodes ticked (the snapshot machinery's visitor) are packed into one byte per
  node, and kept **only when they differ** from the previous tick's: a steady stretch of line
  following is stored once, however long it lasts;
- the blackboard values the replay shows (odometry, lap count, turn-arounds, obstacle mode, ...) are
  read from the blackboard's storage, a dictionary look-up each.

Ticks are counted by the recorder itself from the first tick after it was attached, so tick k is the
trace's row k (one tick per control step).
"""

from __future__ import annotations

import math

import numpy as np
import py_trees

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.render.snapshots import CODE_OF, TickWatcher

BELIEF_FIELDS: tuple[str, ...] = (
    "odom_x",
    "odom_y",
    "odom_heading",
    "odom_distance",
    "laps",
    "turned",
    "done",
    "obstacle",
    "corners",
    "speed_scale",
)
"""The columns of :attr:`ReplayRecorder.beliefs`, one row per tick (NaN when the agent has no such key)."""


_NUMBER_KEYS = (
    keys.DISTANCE,
    keys.LAPS,
    keys.TURNED,
    keys.DONE,
    keys.OBSTACLE_ACTIVE,
    keys.OBSTACLE_CORNERS,
    keys.SPEED_SCALE,
)
_NAN3 = (math.nan, math.nan, math.nan)


def _belief_row(storage: dict[str, object]) -> tuple[float, ...]:
    """One tick's values of :data:`BELIEF_FIELDS`, read from the blackboard's storage."""
    pose = storage.get(keys.POSE)
    if not (isinstance(pose, (tuple, list)) and len(pose) == 3):
        pose = _NAN3
    values = [storage.get(key) for key in _NUMBER_KEYS]
    return (*pose, *[v if isinstance(v, (int, float)) else math.nan for v in values])


class ReplayRecorder(TickWatcher):
    """Records status changes and blackboard values of an agent's tree, tick by tick.

    Args:
        tree: The agent's :class:`py_trees.trees.BehaviourTree` (a visitor and a post-tick handler
            are added to it; :meth:`detach` removes them).

    Attributes:
        nodes: The tree's nodes in pre-order (the index used by every status string).
        changes: ``(tick, statuses)`` each time the statuses differ from the tick before; statuses
            hold one byte per node: 0 not visited, 1 success, 2 failure, 3 running.
        ticks: Ticks recorded so far.
    """

    def __init__(self, tree: py_trees.trees.BehaviourTree) -> None:
        super().__init__(tree)
        self._last = bytes(len(self.nodes))
        self.changes: list[tuple[int, bytes]] = []
        self._beliefs: list[tuple[float, ...]] = []
        self.ticks = 0

    def _after_tick(self, tree: py_trees.trees.BehaviourTree) -> None:
        packed = bytearray(len(self.nodes))
        index = self._index
        for node, status in self._visitor.ticked:
            packed[index[node.id]] = CODE_OF[status]
        if packed != self._last:
            self._last = bytes(packed)
            self.changes.append((self.ticks, self._last))
        self._beliefs.append(_belief_row(py_trees.blackboard.Blackboard.storage))
        self.ticks += 1

    def beliefs(self, rows: int | None = None) -> np.ndarray:
        """``(ticks, len(BELIEF_FIELDS))`` float array of the recorded values (the first *rows* only)."""
        data = self._beliefs if rows is None else self._beliefs[:rows]
        return np.array(data, dtype=float).reshape(-1, len(BELIEF_FIELDS))

    def statuses_at(self, tick: int) -> bytes:
        """The packed statuses in force at *tick* (all 0 before the first tick)."""
        current = bytes(len(self.nodes))
        for changed_at, statuses in self.changes:
            if changed_at > tick:
                break
            current = statuses
        return current
