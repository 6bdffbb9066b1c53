"""The runner: the agent's belief is read after it has seen what the referee judged."""

from __future__ import annotations

from pathlib import Path

from bt_linebot.cli.run import make_agent, resolve_tree
from bt_linebot.runner import run_episode
from bt_linebot.scenario import load_world_from_string

REPO = Path(__file__).resolve().parent.parent

LAPS_ONLY = """
version: 1
name: laps-only
track:
  path:
    - straight: 1.0
    - arc: {radius: 0.4, angle: 180}
    - straight: 1.0
    - arc: {radius: 0.4, angle: 180}
challenge:
  time_limit: 60
  goal: [{laps: 2}]
"""


def test_a_goal_ending_on_laps_reports_the_agents_count_equal_to_the_referees() -> None:
    world = load_world_from_string(LAPS_ONLY, source="laps-only.yaml", base_dir=REPO)
    result = run_episode(world, make_agent(world, resolve_tree(None, world)))
    assert result.passed
    assert result.metrics["laps"] == 2
    assert result.belief["laps"] == 2
    # The verdict, metrics and trace end with the goal, not with the settle time after it.
    assert result.trace.t[-1] <= float(result.metrics["sim_time"])  # type: ignore[arg-type]
