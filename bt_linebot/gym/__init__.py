"""Gymnasium environments: the challenges of bt-linebot for learning agents.

Importing this module registers ``bt_linebot/LineFollower-v0``::

    import gymnasium
    import bt_linebot.gym  # noqa: F401  (registers the environment)

    env = gymnasium.make("bt_linebot/LineFollower-v0", scenario="scenarios/challenge1.yaml")
    observation, info = env.reset(seed=1)
    observation, reward, terminated, truncated, info = env.step([60.0, 60.0])

The environment is the same simulator and referee as ``bt-linebot run``: an agent sees only what
the robot sees, and ``info`` carries the referee's criteria and metrics, so a learned run is judged
exactly like a tree's. Gymnasium is an extra: ``pip install 'bt-linebot[gym]'``.
"""

from __future__ import annotations

try:
    import gymnasium
except ImportError as error:  # pragma: no cover - exercised only without the extra
    raise ImportError("bt_linebot.gym needs Gymnasium: pip install 'bt-linebot[gym]'") from error

from bt_linebot.gym.env import LineFollowerEnv
from bt_linebot.gym.reward import RewardWeights

ENV_ID = "bt_linebot/LineFollower-v0"
"""The registered id (SPEC section 2b)."""

if ENV_ID not in gymnasium.registry:
    gymnasium.register(id=ENV_ID, entry_point="bt_linebot.gym.env:LineFollowerEnv")

__all__ = ["ENV_ID", "LineFollowerEnv", "RewardWeights"]
