"""bt_linebot/LineFollower-v0: the standard API, judged exactly like a run of ``bt-linebot run``."""

from __future__ import annotations

from pathlib import Path

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from gymnasium.wrappers import FlattenObservation

import bt_linebot.gym  # noqa: F401  (registers the environment)
from bt_linebot.errors import ScenarioError
from bt_linebot.gym import ENV_ID, LineFollowerEnv, RewardWeights
from bt_linebot.runner import run_episode
from bt_linebot.scenario import load_world_from_string
from bt_linebot.sim.reference_driver import ProportionalLineFollower

REPO = Path(__file__).resolve().parents[2]
SCENARIOS = REPO / "scenarios"
CHALLENGE1 = str(SCENARIOS / "challenge1.yaml")
WEIGHTS = np.array([-3.0, -1.0, 0.0, 1.0, 3.0])

ONE_LAP = """
version: 1
extends: track1.yaml
name: one-lap
seed: 4
robot: {start: {at: 0.10}}
challenge:
  time_limit: 25
  goal: [{laps: 1}]
"""


def one_lap(**changes: str) -> object:
    text = ONE_LAP
    for old, new in changes.items():
        text = text.replace(old, new)
    return load_world_from_string(text, source="one-lap.yaml", base_dir=SCENARIOS)


class PController:
    """The reference driver's rule on the environment's arrays: P control, hold when the line is lost."""

    def __init__(self) -> None:
        self.command = np.array([60.0, 60.0])

    def __call__(self, observation: dict[str, np.ndarray]) -> np.ndarray:
        line = observation["line"]
        if line.any():
            error = float(WEIGHTS @ line) / float(line.sum())
            self.command = np.array([60.0 + 19.0 * error, 60.0 - 19.0 * error])
        return self.command


def play(env: gymnasium.Env, policy, seed: int | None = None, limit: int = 100_000):
    observation, info = env.reset(seed=seed)
    rewards, observations = [], [observation]
    for _ in range(limit):
        observation, reward, terminated, truncated, info = env.step(policy(observation))
        rewards.append(reward)
        observations.append(observation)
        if terminated or truncated:
            return rewards, observations, terminated, truncated, info
    raise AssertionError("the episode did not end")


def test_passes_gymnasiums_checker():
    env = gymnasium.make(ENV_ID, scenario=CHALLENGE1)
    check_env(env.unwrapped, skip_render_check=True)
    check_env(LineFollowerEnv(CHALLENGE1, render_mode="rgb_array"))


def test_spaces_are_what_the_robot_senses():
    env = gymnasium.make(ENV_ID, scenario=CHALLENGE1)
    observation, info = env.reset(seed=1)
    assert set(observation) == {"line", "ranges", "encoders", "time"}
    assert observation["line"].tolist() == [0, 0, 1, 0, 0]
    assert observation["ranges"].tolist() == [80.0, 80.0, 80.0]
    assert observation["encoders"].tolist() == [0, 0]
    assert env.action_space.shape == (2,) and env.action_space.low.tolist() == [-100.0, -100.0]
    assert info["seed"] == 1
    observation, *_ = env.step(np.array([100.0, 100.0], dtype=np.float32))
    # One period at full command: the wheels turn some counts (first-order motors), never a pose.
    assert 0 < observation["encoders"][0] < 30
    assert observation["time"][0] == pytest.approx(0.01)


def test_judged_exactly_like_a_run_of_the_same_driver():
    """The environment and the runner drive the same simulator and referee: same verdict, same metrics."""
    world = one_lap()
    result = run_episode(world, ProportionalLineFollower(), seed=4)
    env = LineFollowerEnv(world)
    _, _, terminated, truncated, info = play(env, PController(), seed=4)
    assert result.passed and info["passed"]
    assert terminated and not truncated
    assert info["end_reason"] == "goal complete"
    assert info["metrics"] == result.metrics
    assert info["criteria"] == [c.to_dict() for c in result.criteria]


def test_reset_with_a_seed_is_reproducible_bit_for_bit():
    env = LineFollowerEnv(one_lap())
    first = play(env, PController(), seed=7)
    second = play(env, PController(), seed=7)
    other = play(env, PController(), seed=8)
    assert first[0] == second[0]
    assert all(all(np.array_equal(a[k], b[k]) for k in a) for a, b in zip(first[1], second[1]))
    assert first[0] != other[0]


def test_episodes_without_a_seed_follow_from_the_first():
    def seeds(env: LineFollowerEnv) -> list[int]:
        return [env.reset(seed=3)[1]["seed"]] + [env.reset()[1]["seed"] for _ in range(3)]

    a, b = seeds(LineFollowerEnv(CHALLENGE1)), seeds(LineFollowerEnv(CHALLENGE1))
    assert a == b and len(set(a)) == 4
    assert LineFollowerEnv(CHALLENGE1, seed=11).reset()[1]["seed"] == 11
    assert LineFollowerEnv(CHALLENGE1).reset()[1]["seed"] == 1  # the scenario's seed


def test_reward_pays_progress_along_the_line():
    env = LineFollowerEnv(one_lap(), noise="off")
    rewards, _, _, _, info = play(env, PController(), seed=1)
    lap = float(env.world.length)
    # A lap's worth of progress (10 a metre, from 0.10 m to the start line less its tolerance) and
    # the goal step's bonus; time off the line costs a little.
    progress = 10.0 * (lap - 0.10 - 0.10)
    assert sum(rewards) == pytest.approx(progress + 20.0 - info["metrics"]["time_off_line"], abs=0.6)
    assert info["goal_steps_done"] == 1


def test_reward_weights_are_parameters():
    env = LineFollowerEnv(one_lap(), noise="off", reward={"progress": 1.0, "goal_step": 0.0, "off_line": 0.0})
    rewards, *_ = play(env, PController(), seed=1)
    assert sum(rewards) == pytest.approx(float(env.world.length) - 0.2, abs=0.06)
    assert env.weights == RewardWeights(progress=1.0, goal_step=0.0, off_line=0.0)


@pytest.mark.parametrize(
    ("reward", "message"),
    [
        ({"progres": 1.0}, "unknown weight 'progres'; expected one of: progress,"),
        ({"progress": "fast"}, "progress must be a finite number, got 'fast'"),
        ({"collision": float("nan")}, "collision must be a finite number"),
    ],
)
def test_bad_reward_weights_are_refused_when_the_env_is_made(reward, message):
    with pytest.raises(ValueError, match=message):
        gymnasium.make(ENV_ID, scenario=CHALLENGE1, reward=reward)


def test_a_final_failure_terminates_with_a_penalty():
    env = LineFollowerEnv(one_lap())
    rewards, _, terminated, truncated, info = play(env, lambda obs: np.array([100.0, 20.0]), seed=1)
    assert terminated and not truncated
    assert info["end_reason"] in {"reversed", "left the track", "no progress"}
    assert not info["passed"]
    assert rewards[-1] < -10.0


def test_the_time_limit_truncates():
    env = LineFollowerEnv(one_lap(**{"time_limit: 25": "time_limit: 2"}))
    rewards, observations, terminated, truncated, info = play(env, PController(), seed=1)
    assert truncated and not terminated
    assert info["end_reason"] == "time limit" and len(rewards) == 200
    failed = [c["name"] for c in info["criteria"] if not c["passed"]]
    assert failed == ["goal1_laps", "time_limit"]
    with pytest.raises(RuntimeError, match="the episode is over"):
        env.step(np.zeros(2))


@pytest.mark.parametrize(
    ("action", "message"),
    [
        (np.zeros(3), r"the action must be two motor commands, shape \(2,\).*got ndarray of shape \(3,\)"),
        (np.zeros((2, 1)), r"got ndarray of shape \(2, 1\)"),
        ([1.0], r"got list of shape \(1,\)"),
        ("go", r"got str of shape \(\)"),
        (np.array([np.nan, 1.0]), r"the motor commands must be finite numbers, got \[nan, 1.0\]"),
        ([1.0, float("inf")], r"finite numbers, got \[1.0, inf\]"),
    ],
)
def test_bad_actions_are_refused_clearly(action, message):
    env = LineFollowerEnv(CHALLENGE1)
    env.reset(seed=1)
    with pytest.raises(ValueError, match=message):
        env.step(action)


def test_step_before_reset():
    with pytest.raises(RuntimeError, match=r"call reset\(\) before step\(\)"):
        LineFollowerEnv(CHALLENGE1).step(np.zeros(2))


def test_an_invalid_scenario_is_the_located_scenario_error(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("version: 1\nname: bad\ntrack:\n  line_widht: 0.02\n")
    with pytest.raises(ScenarioError) as caught:
        gymnasium.make(ENV_ID, scenario=str(bad))
    assert any(
        "bad.yaml:4:3: error: unknown key `line_widht`" in d.format() for d in caught.value.diagnostics
    )


@pytest.mark.parametrize(
    ("noise", "message"),
    [
        (-1.0, "a scale must be a finite number >= 0"),
        ({"slipp": 0.1}, "unknown source 'slipp'"),
        ("loud", "expected None"),
        (600, "600 makes the line-flip probability 1.2, more than 1"),
        ({"line_flip": 5}, "makes the line-flip probability 5, more than 1"),
    ],
)
def test_bad_noise_is_refused(noise, message):
    with pytest.raises(ValueError, match=message):
        LineFollowerEnv(CHALLENGE1, noise=noise)


def test_noise_can_be_scaled_or_switched_off():
    base = LineFollowerEnv(CHALLENGE1).world.noise
    assert LineFollowerEnv(CHALLENGE1, noise=2.0).world.noise.slip == pytest.approx(2 * base.slip)
    assert not LineFollowerEnv(CHALLENGE1, noise="off").world.noise.enabled
    assert LineFollowerEnv(CHALLENGE1, noise={"slip": 0.05}).world.noise.slip == 0.05


def test_rgb_array_frames_show_the_robot_moving():
    env = LineFollowerEnv(CHALLENGE1, render_mode="rgb_array")
    env.reset(seed=1)
    first = env.render()
    assert first.ndim == 3 and first.shape[2] == 3 and first.dtype == np.uint8
    for _ in range(150):
        env.step(np.array([60.0, 60.0]))
    later = env.render()
    assert later.shape == first.shape
    assert np.count_nonzero(np.any(first != later, axis=2)) > 200  # the robot moved and left a trail
    env.close()


def test_human_mode_draws_in_a_window(monkeypatch):
    import matplotlib

    matplotlib.use("Agg")
    env = LineFollowerEnv(one_lap(), render_mode="human")
    env.reset(seed=1)
    for _ in range(3):
        env.step(np.array([60.0, 60.0]))
    assert env._frames is not None and env._frames._window is not None
    env.close()


def test_flattening_wrapper():
    env = FlattenObservation(gymnasium.make(ENV_ID, scenario=CHALLENGE1))
    observation, _ = env.reset(seed=1)
    assert observation.shape == (5 + 3 + 2 + 1,)


def test_vector_env_over_several_scenarios():
    scenarios = [CHALLENGE1, str(SCENARIOS / "challenge3.yaml")]
    envs = gymnasium.vector.AsyncVectorEnv(
        [lambda path=path: gymnasium.make(ENV_ID, scenario=path) for path in scenarios]
    )
    try:
        observations, infos = envs.reset(seed=[1, 2])
        assert observations["line"].shape == (2, 5)
        driver = [PController(), PController()]
        for _ in range(300):
            actions = np.stack([driver[i]({k: v[i] for k, v in observations.items()}) for i in range(2)])
            observations, rewards, terminated, truncated, infos = envs.step(actions)
        assert rewards.shape == (2,) and not terminated.any()
        assert np.all(observations["time"][:, 0] == pytest.approx(3.0))
    finally:
        envs.close()
