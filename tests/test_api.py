"""The Python API (issue 14, point 7): the mission comes from the world, and ``bt_linebot.run`` is
the one obvious way to run a challenge from Python."""

from __future__ import annotations

from pathlib import Path

import pytest
from drivers import oval_yaml

import bt_linebot
from bt_linebot.agent.bt_agent import BehaviourTreeAgent
from bt_linebot.errors import ScenarioError, TreeError
from bt_linebot.runner import RunResult, run_episode
from bt_linebot.scenario import load_world

REPO = Path(__file__).resolve().parent.parent
SEED_TREE = REPO / "trees" / "seed_agent.xml"
# One lap then stop: not the mission written in the seed tree's file (2 laps, turn, 1 lap, stop).
ONE_LAP_STOP = oval_yaml(goal="[{laps: 1}, stop_at_start]", time_limit=40)


@pytest.fixture
def one_lap(tmp_path: Path) -> Path:
    path = tmp_path / "one_lap.yaml"
    path.write_text(ONE_LAP_STOP)
    return path


def test_run_episode_takes_the_mission_from_the_world(one_lap: Path) -> None:
    # The trap: this ran the tree file's own mission (challenge 1's) and failed.
    result = run_episode(load_world(one_lap), BehaviourTreeAgent(SEED_TREE))
    assert result.passed, [c.name for c in result.criteria if not c.passed]
    assert result.belief["laps"] == 1 and result.belief["done"]


def test_a_mission_given_to_the_agent_overrides_the_worlds(one_lap: Path) -> None:
    agent = BehaviourTreeAgent(SEED_TREE, {"laps_before_turn": "", "laps_total": "-1"})  # never stop
    result = run_episode(load_world(one_lap), agent)
    assert not result.passed
    assert not next(c for c in result.criteria if c.name == "goal2_stop_at_start").passed


def test_handlers_attached_before_the_run_survive_adopting_the_mission(one_lap: Path) -> None:
    agent = BehaviourTreeAgent(SEED_TREE)
    ticks: list[int] = []
    agent.tree.add_post_tick_handler(lambda tree: ticks.append(tree.count))
    result = run_episode(load_world(one_lap), agent)
    assert result.passed and len(ticks) >= len(result.trace)


def test_bt_linebot_run_is_the_command_in_one_call(one_lap: Path) -> None:
    result = bt_linebot.run(str(one_lap), tree=SEED_TREE, seed=3)
    assert isinstance(result, RunResult)
    assert result.passed and result.seed == 3
    # The same run as the command line's, bit for bit (the command passes the mission explicitly).
    from bt_linebot.cli.run import make_agent

    world = load_world(one_lap)
    assert run_episode(world, make_agent(world, SEED_TREE), 3).trace.digest() == result.trace.digest()
    assert bt_linebot.run(world, seed=3).trace.digest() == result.trace.digest()  # a World, the default tree


def test_bt_linebot_run_raises_located_errors(tmp_path: Path, one_lap: Path) -> None:
    with pytest.raises(ScenarioError) as bad_scenario:
        bt_linebot.run(tmp_path / "missing.yaml")
    assert (
        bad_scenario.value.diagnostics[0].format() == f"{tmp_path / 'missing.yaml'}:0:0: error: no such file"
    )
    with pytest.raises(TreeError) as bad_tree:
        bt_linebot.run(one_lap, tree=tmp_path / "missing.xml")
    assert (
        bad_tree.value.diagnostics[0].format() == f"{tmp_path / 'missing.xml'}:0:0: error: no such tree file"
    )
    with pytest.raises(ValueError, match=r"seed must be a whole number with 0 <= seed < 2\*\*63, not -1"):
        bt_linebot.run(one_lap, seed=-1)
