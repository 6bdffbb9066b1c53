"""BehaviourTreeAgent: the Agent protocol around a tree, its label, belief, reset and handlers."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import py_trees
import pytest

from bt_linebot.agent.bt_agent import BehaviourTreeAgent, challenge_inputs, declared_inputs, mission_inputs
from bt_linebot.agent.protocol import Agent
from bt_linebot.robot.config import DEFAULT_ROBOT
from bt_linebot.runner import run_episode
from bt_linebot.scenario import load_world_from_string
from bt_linebot.scenario.world import GoalStep
from bt_linebot.sim.observation import Observation

REPO = Path(__file__).resolve().parents[2]
SEED_TREE = REPO / "trees" / "seed_agent.xml"

LOOP = """
version: 1
name: loop
track:
  line_width: 0.02
  start: {x: 0.0, y: 0.0, heading: 0}
  closed: true
  start_line: {length: 0.30}
  path:
    - straight: 0.8
    - arc: {radius: 0.25, angle: 180}
    - straight: 0.8
    - arc: {radius: 0.25, angle: 180}
robot:
  start: {at: 0.10}
challenge:
  time_limit: 30
  goal:
    - laps: 1
    - stop_at_start
"""


def seen(line: str) -> Observation:
    return Observation(time=0.0, line=tuple(c == "1" for c in line), ranges=(80, 80, 80), encoders=(0, 0))  # type: ignore[arg-type]


def test_it_is_an_agent():
    assert isinstance(BehaviourTreeAgent(SEED_TREE), Agent)


def test_act_before_reset_is_an_error():
    agent = BehaviourTreeAgent(SEED_TREE)
    with pytest.raises(RuntimeError, match="reset"):
        agent.act(seen("00100"))


def test_one_tick_follows_the_line_and_reports_the_active_leaf():
    agent = BehaviourTreeAgent(SEED_TREE)
    agent.reset(DEFAULT_ROBOT)
    assert agent.label == "idle"
    assert agent.act(seen("00100")) == (60.0, 60.0)
    assert agent.label == "follow line"
    agent.act(seen("00011"))
    left, right = agent.act(seen("00001"))
    assert (left, right) == (100.0, 3.0)  # 60 + 19*3 clipped to 100
    agent.act(seen("00000"))
    assert agent.label == "tight-curve recovery"
    assert agent.act(seen("00000")) == (100.0, -100.0)


def test_belief_is_the_agents_own_count():
    agent = BehaviourTreeAgent(SEED_TREE)
    agent.reset(DEFAULT_ROBOT)
    agent.act(seen("00100"))
    assert agent.belief() == {
        "laps": 0,
        "turned": 0,
        "done": False,
        "mode": "follow_line",
        "activity": "follow line",
        "faults": [],
        "fault_beliefs": [],
        "fault_history": [],
    }


def test_post_tick_handlers_run_every_act():
    agent = BehaviourTreeAgent(SEED_TREE)
    assert isinstance(agent.tree, py_trees.trees.BehaviourTree)
    ticks: list[int] = []
    agent.tree.add_post_tick_handler(lambda tree: ticks.append(tree.count))
    agent.reset(DEFAULT_ROBOT)
    for _ in range(3):
        agent.act(seen("00100"))
    assert ticks == [0, 1, 2]


def test_reset_makes_a_second_run_identical():
    world = load_world_from_string(LOOP, source="loop.yaml")
    agent = BehaviourTreeAgent(SEED_TREE, challenge_inputs(world))
    first = run_episode(world, agent, 5)
    second = run_episode(world, agent, 5)
    assert first.passed and second.passed
    n = len(first.trace.t)
    assert n == len(second.trace.t)
    assert np.array_equal(first.trace.cmd_left[:n], second.trace.cmd_left[:n])
    assert first.belief == second.belief


def test_mission_inputs_from_the_goal():
    laps = GoalStep("laps", 2)
    assert mission_inputs(
        (laps, GoalStep("turn_around"), GoalStep("laps", 1), GoalStep("stop_at_start"))
    ) == {
        "laps_before_turn": "2",
        "laps_total": "3",
    }
    assert mission_inputs((laps, GoalStep("stop_at_start"))) == {"laps_before_turn": "", "laps_total": "2"}
    assert mission_inputs((GoalStep("laps", 4),)) == {"laps_before_turn": "", "laps_total": "-1"}
    twice = (GoalStep("laps", 1), GoalStep("turn_around"), GoalStep("laps", 1), GoalStep("turn_around"))
    assert mission_inputs(twice)["laps_before_turn"] == "1;2"


def test_challenge_inputs_add_where_the_start_line_is():
    world = load_world_from_string(LOOP.replace("{at: 0.10}", "{at: 0.25}"), source="loop.yaml")
    inputs = challenge_inputs(world)
    assert float(inputs["start_line_behind"]) == pytest.approx(0.25)
    assert declared_inputs(SEED_TREE) == frozenset({"laps_before_turn", "laps_total", "start_line_behind"})


def test_the_docs_describe_every_node_and_port():
    from bt_linebot.agent.behaviours import REGISTRY

    text = (REPO / "docs" / "agent.md").read_text()
    for tag, cls in REGISTRY.items():
        section = text.split(f"### `{tag}`", 1)
        assert len(section) == 2, f"docs/agent.md has no section for {tag}"
        body = section[1].split("### ", 1)[0]
        for port_name in cls.INPUT_PORTS:
            assert f"`{port_name}`" in body, f"docs/agent.md: {tag} lacks its port {port_name}"


def test_a_tree_without_mission_ports_gets_no_mission_inputs(tmp_path):
    from bt_linebot.cli.run import make_agent

    plain = tmp_path / "plain.xml"
    plain.write_text(
        '<root BTCPP_format="4"><BehaviorTree ID="Plain">'
        '<Parallel name="step" policy="success_on_one">'
        '<Sequence name="sense" memory="false"><UpdateOdometry name="odometry"/><ReadSensors name="read"/>'
        '<FollowLine name="follow line"/></Sequence><ApplyMotors name="apply"/></Parallel>'
        "</BehaviorTree></root>"
    )
    world = load_world_from_string(LOOP, source="loop.yaml")
    agent = make_agent(world, plain)
    agent.reset(world.robot)
    assert agent.act(seen("00100")) == (60.0, 60.0)
