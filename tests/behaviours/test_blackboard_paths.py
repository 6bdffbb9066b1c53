"""The blackboard's two paths: direct in the hot loop, checked (py_trees' Client) when watched."""

from __future__ import annotations

import functools
from pathlib import Path

import py_trees
import pytest

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.bt_agent import BehaviourTreeAgent, challenge_inputs
from bt_linebot.runner import run_episode
from bt_linebot.scenario import load_world_from_string

REPO = Path(__file__).resolve().parents[2]
SEED_TREE = REPO / "trees" / "seed_agent.xml"

SHORT = """
version: 1
name: short
track:
  line_width: 0.02
  start: {x: 0.0, y: 0.0, heading: 0}
  closed: false
  path:
    - straight: 0.6
challenge:
  time_limit: 4
  goal:
    - laps: 1
"""


def test_the_direct_path_reads_only_declared_keys(make_node) -> None:
    node = make_node("FollowLine")
    assert node.read(keys.LINE) == py_trees.blackboard.Blackboard.storage[keys.LINE]
    with pytest.raises(KeyError):
        node.read(keys.LAPS)  # FollowLine does not declare it
    with pytest.raises(KeyError):
        node.write(keys.LAPS, 3)


def test_the_checked_path_refuses_undeclared_keys_like_py_trees(make_node) -> None:
    node = make_node("FollowLine")
    node.prepare_blackboard(checked=True)
    with pytest.raises(AttributeError):
        node.read(keys.LAPS)


def test_a_declaration_the_client_lacks_is_refused_at_setup(make_node) -> None:
    node = make_node("FollowLine")
    node.READS = (*node.READS, keys.LAPS)  # declared on the class but never registered
    with pytest.raises(AttributeError, match="reads '/"):
        node.prepare_blackboard(checked=False)


def run(seed: int = 3) -> str:
    world = load_world_from_string(SHORT, source="short.yaml")
    agent = BehaviourTreeAgent(SEED_TREE, challenge_inputs(world))
    return run_episode(world, agent, seed).trace.digest()


def test_with_an_activity_stream_every_access_is_tracked_and_the_run_is_the_same() -> None:
    direct = run()
    py_trees.blackboard.Blackboard.clear()
    py_trees.blackboard.Blackboard.enable_activity_stream(maximum_size=100_000)
    try:
        checked = run()
        stream = py_trees.blackboard.Blackboard.activity_stream
        assert stream is not None
        touched = {item.key for item in stream.data}
    finally:
        py_trees.blackboard.Blackboard.disable_activity_stream()
    assert checked == direct
    assert {keys.OBSERVATION, keys.LINE, keys.COMMAND, keys.OUTPUT} <= touched


def test_a_visitor_switches_the_agent_to_the_checked_path() -> None:
    world = load_world_from_string(SHORT, source="short.yaml")
    agent = BehaviourTreeAgent(SEED_TREE, challenge_inputs(world))
    agent.reset(world.robot)
    node = next(n for n in agent._nodes if n.READS)
    assert not isinstance(node.read, functools.partial)  # direct
    agent.tree.visitors.append(py_trees.visitors.DebugVisitor())
    from bt_linebot.sim.simulation import Simulation

    agent.act(Simulation(world, 1).reset())
    assert node.read.func is getattr  # functools.partial(getattr, client)


def test_a_node_set_up_under_an_activity_stream_is_tracked_under_its_own_name(board, make_node) -> None:
    py_trees.blackboard.Blackboard.enable_activity_stream(maximum_size=1000)
    try:
        node = make_node("FollowLine")
        board[keys.LINE] = (False, False, True, False, False)
        node.tick_once()
        stream = py_trees.blackboard.Blackboard.activity_stream
        assert stream is not None
        mine = {
            (item.key, item.activity_type)
            for item in stream.data
            if item.client_name == "node under test/keys"
        }
    finally:
        py_trees.blackboard.Blackboard.disable_activity_stream()
    assert (keys.LINE, "READ") in mine
    assert (keys.COMMAND, "WRITE") in mine
