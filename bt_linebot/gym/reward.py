"""The learning signal: progress along the line, penalties for what the referee frowns on, goal bonuses.

The reward is derived from the referee's own bookkeeping, after each step, so that what a learning
agent is paid for is what a competition judge rewards: getting along the path in the direction the
goal asks for, without hitting obstacles or leaving the line, and completing the goal's steps.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, fields

from bt_linebot.referee.referee import Referee


@dataclass(frozen=True)
class RewardWeights:
    """The weights of the reward's terms (documented in ``docs/gym.md``).

    Attributes:
        progress: Per metre of centre line gained in the direction of travel the referee judges
            (negative when the robot goes back along the path).
        collision: Subtracted once per collision (the referee's count: one per contact episode).
        off_line: Subtracted per second spent with the robot's centre farther than 5 cm from the line.
        goal_step: Added each time a step of the goal completes (a ``laps`` step when its last lap
            is counted, a ``turn_around``, a ``stop_at_start``).
        failure: Subtracted once when the run ends in a final failure (a reversal the goal did not
            ask for, off the track, no progress); not at the time limit, which is a truncation.
    """

    progress: float = 10.0
    collision: float = 5.0
    off_line: float = 1.0
    goal_step: float = 20.0
    failure: float = 20.0

    def __post_init__(self) -> None:
        for item in fields(self):
            value = getattr(self, item.name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                raise ValueError(f"reward: {item.name} must be a finite number, got {value!r}")

    @classmethod
    def of(cls, weights: RewardWeights | Mapping[str, float] | None) -> RewardWeights:
        """The weights given as a :class:`RewardWeights`, a mapping of some of its fields, or None (defaults).

        Raises:
            ValueError: An unknown weight, or one that is not a finite number.
        """
        if isinstance(weights, RewardWeights):
            return weights
        given = dict(weights or {})
        known = [item.name for item in fields(cls)]
        unknown = sorted(set(given) - set(known))
        if unknown:
            raise ValueError(f"reward: unknown weight {unknown[0]!r}; expected one of: {', '.join(known)}")
        return cls(**given)


class RewardMeter:
    """Turns the referee's state after each step into that step's reward.

    Args:
        referee: The referee judging the episode (read only).
        weights: The weights of the terms.
    """

    def __init__(self, referee: Referee, weights: RewardWeights) -> None:
        self.referee = referee
        self.weights = weights
        self._u = referee.u
        self._collisions = referee.collisions
        self._off_line = referee.time_off_line
        self._laps = len(referee.lap_times)
        self._direction = referee.direction
        self.goal_steps = 0

    def step(self) -> float:
        """The reward earned since the last call."""
        referee = self.referee
        w = self.weights
        u = referee.u
        # Progress is signed by the direction judged before this step's reversal (if any), so a
        # turn-around costs nothing beyond the ground actually given back.
        reward = w.progress * self._direction * (u - self._u)
        self._u = u
        if referee.collisions != self._collisions:
            reward -= w.collision * (referee.collisions - self._collisions)
            self._collisions = referee.collisions
        off = referee.time_off_line
        if off != self._off_line:
            reward -= w.off_line * (off - self._off_line)
            self._off_line = off
        # A goal step can only complete at a lap, a reversal or the end of the run: read the
        # referee's count (a dictionary of metrics) only then.
        laps = len(referee.lap_times)
        if laps != self._laps or referee.direction != self._direction or referee.done:
            self._laps = laps
            self._direction = referee.direction
            # metrics() types its values as JSON objects; this one is the referee's int count.
            done_steps = int(referee.metrics()["goal_steps_done"])  # type: ignore[call-overload]
            reward += w.goal_step * (done_steps - self.goal_steps)
            self.goal_steps = done_steps
        if referee.done and referee.end_reason not in ("goal complete", "time limit"):
            reward -= w.failure
        return reward
