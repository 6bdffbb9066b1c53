"""A Python controller inside the seed tree: it follows the line, the tree keeps the mission."""

from __future__ import annotations

import re
from pathlib import Path

from bt_linebot.agent.bt_agent import BehaviourTreeAgent, challenge_inputs
from bt_linebot.runner import run_episode
from bt_linebot.scenario import load_world

REPO = Path(__file__).resolve().parents[2]


def test_a_policy_as_the_line_follower_passes_challenge_one(tmp_path):
    seed_tree = (REPO / "trees" / "seed_agent.xml").read_text(encoding="utf-8")
    tree, replaced = re.subn(
        r"<FollowLine [^>]*/>",
        '<Policy name="learned line follower" callable="behaviours.policies:proportional"/>',
        seed_tree,
    )
    assert replaced == 1
    path = tmp_path / "policy_tree.xml"
    path.write_text(tree, encoding="utf-8")
    world = load_world(REPO / "scenarios" / "challenge1.yaml")
    agent = BehaviourTreeAgent(path, challenge_inputs(world))
    result = run_episode(world, agent, seed=1)
    assert result.passed, [c.to_dict() for c in result.criteria if not c.passed]
    assert "learned line follower" in result.trace.labels
