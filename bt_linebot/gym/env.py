"""``bt_linebot/LineFollower-v0``: one challenge, the robot's senses in, two motor commands out.

One ``step`` is one control period of the simulator (10 ms by default): the action is the two motor
commands, the simulator applies them, the referee judges the new ground-truth state exactly as in
``bt-linebot run``, and the observation is what the robot senses at the end of the period. The
episode is ``terminated`` when the referee's verdict is final (goal complete, or a final failure)
and ``truncated`` at the challenge's time limit.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import fields, replace
from pathlib import Path
from typing import Any, SupportsFloat

import gymnasium
import numpy as np
from gymnasium import spaces

from bt_linebot.agent.learned import ENCODERS, LINE, RANGES, TIME, ObservationArrays
from bt_linebot.gym.frames import LiveFrames
from bt_linebot.gym.reward import RewardMeter, RewardWeights
from bt_linebot.referee.criteria import verdict
from bt_linebot.referee.referee import Referee
from bt_linebot.robot.config import NoiseConfig
from bt_linebot.scenario import load_world
from bt_linebot.scenario.world import World
from bt_linebot.sim.simulation import COMMAND_LIMIT, Simulation
from bt_linebot.sim.trace import Trace

MAX_TIME = 100_000.0
"""Upper bound of the ``time`` observation: the longest time limit a scenario may set."""
MAX_COUNTS = 1 << 15
"""Bound of the per-step encoder counts (a wheel at full speed turns some 25 counts a period)."""
SEED_BOUND = 1 << 63
"""Episode seeds drawn after the first reset lie below this (the scenario seed's bound)."""

ObsType = dict[str, np.ndarray]
ActType = np.ndarray


def noise_for(world: World, noise: object) -> NoiseConfig:
    """The noise levels an environment runs with.

    Args:
        world: The compiled scenario (its own noise levels are the default).
        noise: None or True (the scenario's), False or ``"off"`` (none), a number (every source of
            the scenario's noise multiplied by it), a mapping of :class:`NoiseConfig` fields, or a
            :class:`NoiseConfig`.

    Raises:
        ValueError: Any other value.
    """
    if noise is None or noise is True:
        return world.noise
    if noise is False or noise == "off":
        return NoiseConfig.off()
    if isinstance(noise, NoiseConfig):
        return _probability_checked(noise, noise)
    if isinstance(noise, (int, float)):
        scale = float(noise)
        if not np.isfinite(scale) or scale < 0:
            raise ValueError(f"noise: a scale must be a finite number >= 0, got {noise!r}")
        scaled = NoiseConfig(**{f.name: getattr(world.noise, f.name) * scale for f in fields(NoiseConfig)})
        return _probability_checked(scaled, noise)
    if isinstance(noise, Mapping):
        known = {f.name for f in fields(NoiseConfig)}
        unknown = sorted(set(noise) - known)
        if unknown:
            raise ValueError(
                f"noise: unknown source {unknown[0]!r}; expected one of: {', '.join(sorted(known))}"
            )
        values = {name: float(value) for name, value in noise.items()}
        bad = [name for name, value in values.items() if not np.isfinite(value) or value < 0]
        if bad:
            raise ValueError(f"noise: {bad[0]} must be a finite number >= 0, got {noise[bad[0]]!r}")
        return _probability_checked(replace(world.noise, **values), noise)
    raise ValueError(
        f"noise: expected None, True, False, 'off', a scale, or a mapping of levels; got {noise!r}"
    )


def _probability_checked(levels: NoiseConfig, given: object) -> NoiseConfig:
    """*levels*, unless its line-flip probability exceeds 1 (a scenario's may not; ``sweep`` refuses it)."""
    if levels.line_flip > 1.0:
        raise ValueError(
            f"noise: {given!r} makes the line-flip probability {levels.line_flip:g}, more than 1"
        )
    return levels


class LineFollowerEnv(gymnasium.Env[ObsType, ActType]):
    """A bt-linebot challenge as a Gymnasium environment.

    Args:
        scenario: A scenario file (or a compiled :class:`World`); an invalid file raises the same
            located :class:`~bt_linebot.errors.ScenarioError` as ``bt-linebot check`` prints.
        seed: The seed of the first episode when ``reset`` is called without one (default: the
            scenario's ``seed``). ``reset(seed=N)`` runs the same episode as ``bt-linebot run
            --seed N`` would for the same commands.
        noise: The noise levels (see :func:`noise_for`); default the scenario's.
        reward: The reward's weights (a :class:`RewardWeights` or a mapping of its fields).
        render_mode: ``"rgb_array"`` (frames drawn like the GIF of ``bt-linebot run --gif``),
            ``"human"`` (a matplotlib window), or None.

    Observation: a ``Dict`` of ``line`` (``MultiBinary(5)``, leftmost first), ``ranges``
    (``Box``, whole cm, 80 = nothing seen), ``encoders`` (counts of the last period, left and
    right) and ``time`` (sim seconds). ``gymnasium.wrappers.FlattenObservation`` makes it a vector.

    Action: ``Box(-100, 100, (2,))``, the left and right motor commands.
    """

    metadata = {"render_modes": ["rgb_array", "human"], "render_fps": 10}

    def __init__(
        self,
        scenario: str | Path | World,
        seed: int | None = None,
        noise: object = None,
        reward: RewardWeights | Mapping[str, float] | None = None,
        render_mode: str | None = None,
    ) -> None:
        world = scenario if isinstance(scenario, World) else load_world(scenario)
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(
                f"render_mode must be one of {self.metadata['render_modes']} or None, got {render_mode!r}"
            )
        self.world = replace(world, noise=noise_for(world, noise))
        self.weights = RewardWeights.of(reward)
        self.render_mode = render_mode
        self._first_seed = int(self.world.seed if seed is None else seed)
        robot = self.world.robot
        # gymnasium types a Dict space by its sub-spaces (Space[dict[str, Space]]), not by the
        # observations it holds, so it does not match Env[ObsType, ...]'s Space[ObsType].
        self.observation_space = spaces.Dict(  # type: ignore[assignment]
            {
                LINE: spaces.MultiBinary(5),
                RANGES: spaces.Box(0.0, float(round(robot.ranger_max * 100)), shape=(3,), dtype=np.float32),
                ENCODERS: spaces.Box(-MAX_COUNTS, MAX_COUNTS, shape=(2,), dtype=np.int32),
                TIME: spaces.Box(0.0, MAX_TIME, shape=(1,), dtype=np.float32),
            }
        )
        self.action_space = spaces.Box(-COMMAND_LIMIT, COMMAND_LIMIT, shape=(2,), dtype=np.float32)
        self.sim: Simulation | None = None
        self.referee: Referee | None = None
        self.trace: Trace | None = None
        self._frames: LiveFrames | None = None

    # ------------------------------------------------------------------ episodes
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[ObsType, dict[str, Any]]:
        """Start an episode.

        Args:
            seed: The episode's simulation seed. Without one, the first episode uses the
                constructor's seed and later ones draw theirs from the environment's generator
                (seeded by the first), so a sequence of episodes is reproducible too.
            options: Unused.

        Returns:
            The first observation and an info dict (``seed``).
        """
        if seed is None and self.sim is None:
            seed = self._first_seed
        super().reset(seed=seed)
        episode_seed = int(seed) if seed is not None else int(self.np_random.integers(SEED_BOUND))
        self.sim = Simulation(self.world, episode_seed)
        self.referee = Referee(self.world)
        self._meter = RewardMeter(self.referee, self.weights)
        observation = self.sim.observation
        self._observation = observation
        self._arrays = ObservationArrays(observation)
        self.trace = Trace() if self.render_mode is not None else None
        self._frames = None
        return self._arrays(observation), {"seed": episode_seed, "sim_time": 0.0}

    def step(self, action: ActType) -> tuple[ObsType, SupportsFloat, bool, bool, dict[str, Any]]:
        """Apply the two motor commands for one control period.

        Raises:
            ValueError: An action that is not two finite numbers.
            RuntimeError: A step before ``reset`` or after the episode ended.
        """
        sim, referee = self.sim, self.referee
        if sim is None or referee is None:
            raise RuntimeError("call reset() before step()")
        if referee.done:
            raise RuntimeError("the episode is over (terminated or truncated): call reset() before step()")
        left, right = _commands(action)
        if self.trace is not None:
            obs = self._observation
            pose = sim.pose
            self.trace.append(obs.time, pose[0], pose[1], pose[2], left, right, obs.line, obs.ranges, "agent")
        observation = sim.step(left, right)
        self._observation = observation
        referee.update(sim.time, sim.pose, sim.speed, sim.contacts)
        reward = self._meter.step()
        done = referee.done
        truncated = done and referee.end_reason == "time limit"
        terminated = done and not truncated
        info: dict[str, Any] = {
            "sim_time": sim.time,
            "laps": len(referee.lap_times),
            "collisions": referee.collisions,
            "goal_steps_done": self._meter.goal_steps,
        }
        if done:
            criteria = referee.criteria()
            info["passed"] = verdict(criteria)
            info["end_reason"] = referee.end_reason
            info["criteria"] = [c.to_dict() for c in criteria]
            info["metrics"] = referee.metrics()
        if self.render_mode == "human":
            self.render()
        return self._arrays(observation), reward, terminated, truncated, info

    # ------------------------------------------------------------------ pictures
    def render(self) -> np.ndarray | None:
        """The current frame (``rgb_array``), or draw it in a window (``human``)."""
        if self.render_mode is None or self.sim is None or self.trace is None:
            return None
        if self._frames is None:
            self._frames = LiveFrames(self.world)
        frame = self._frames.frame(self.trace, self.sim.pose, self._observation)
        if self.render_mode == "human":
            self._frames.show(frame)
            return None
        return frame

    def close(self) -> None:
        """Close the window of ``human`` rendering, if any."""
        if self._frames is not None:
            self._frames.close()
            self._frames = None


def _commands(action: Any) -> tuple[float, float]:
    """Two finite motor commands from *action* (clipped to the command range by the simulator).

    An array of shape (2,) or a pair of numbers; unpacked without building an array, since this
    runs every step.
    """
    shape = getattr(action, "shape", None)
    try:
        if shape is not None and tuple(shape) != (2,):
            raise ValueError
        first, second = action
        left, right = float(first), float(second)
    except (TypeError, ValueError):
        got = np.shape(action) if shape is None else tuple(shape)
        raise ValueError(
            f"the action must be two motor commands, shape (2,), as action_space Box(-100.0, 100.0, (2,)) "
            f"says; got {type(action).__name__} of shape {got}"
        ) from None
    if not (math.isfinite(left) and math.isfinite(right)):
        raise ValueError(f"the motor commands must be finite numbers, got [{left}, {right}]")
    return left, right
