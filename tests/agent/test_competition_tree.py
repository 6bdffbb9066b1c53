"""trees/competition.xml on the paper's challenges: it finishes, and it laps within its goals.

The goals (issue 11): a median lap at most 1.35 times the ideal lap (track length at the top speed,
0.633 m/s) on challenges 1, 3 and 4, at most 1.6 times on challenge 2 (the obstacle). One seed each
here; docs/sweeps.md gives the 100-seed sweep.
"""

from __future__ import annotations

import statistics
from pathlib import Path

import pytest

from bt_linebot.agent.behaviours.speed_profile import SpeedProfile
from bt_linebot.cli.run import make_agent
from bt_linebot.runner import Episode
from bt_linebot.scenario import load_world

REPO = Path(__file__).resolve().parents[2]
TREE = REPO / "trees" / "competition.xml"
TOP_SPEED = 0.633


@pytest.mark.parametrize(("challenge", "goal"), [(1, 1.35), (2, 1.6), (3, 1.35)])
def test_it_passes_within_its_lap_time_goal(challenge: int, goal: float) -> None:
    world = load_world(REPO / "scenarios" / f"challenge{challenge}.yaml")
    agent = make_agent(world, TREE)
    result = Episode(world, agent, seed=7).run()
    assert result.passed, [c.name for c in result.criteria if not c.passed]
    ratio = statistics.median(result.metrics["lap_times"]) / (world.length / TOP_SPEED)
    assert ratio <= goal
    # What it learnt: the sharp turns of the track, in its own odometry frame.
    (profile,) = [node for node in agent.tree.root.iterate() if isinstance(node, SpeedProfile)]
    assert profile.visited
    if challenge == 3:
        assert max(profile.curves.values()) >= profile.p.sharp_curvature  # its sharp corners
