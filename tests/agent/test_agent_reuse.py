"""An agent reused for another run (as a sweep's workers do) runs it exactly as a fresh agent would."""

from __future__ import annotations

from pathlib import Path

from bt_linebot.agent.bt_agent import BehaviourTreeAgent, mission_inputs
from bt_linebot.runner import run_episode
from bt_linebot.scenario import load_world_from_string

REPO = Path(__file__).resolve().parents[2]


def test_a_run_cut_short_mid_bypass_leaves_nothing_behind() -> None:
    # Cut at 10 s, the robot is going round the box: the wall-follow sequence (memory="true") is
    # running at its corner step when the run ends.
    world = load_world_from_string(
        f"version: 1\nextends: {REPO / 'scenarios' / 'challenge2.yaml'}\nname: cut\nchallenge: "
        "{time_limit: 10}\n",
        source="<cut>",
        base_dir=REPO / "scenarios",
    )

    def agent() -> BehaviourTreeAgent:
        return BehaviourTreeAgent(REPO / "trees" / "seed_agent.xml", mission_inputs(world.challenge.goal))

    fresh = run_episode(world, agent(), 1).trace.digest()
    reused = agent()
    first = run_episode(world, reused, 2)
    assert first.belief["mode"] == "obstacle", (
        "the first run must end mid-bypass for this test to mean anything"
    )
    assert run_episode(world, reused, 1).trace.digest() == fresh
