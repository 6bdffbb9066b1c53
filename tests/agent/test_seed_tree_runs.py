"""The seed tree on small inline scenarios, judged by the referee: a gap, a cross, corners, an obstacle.

Each scenario is a short loop (a few metres, a lap or two) so that each run takes a fraction of a
second; default noise is on, with a fixed seed.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from drivers import two_lines_yaml

from bt_linebot.agent.bt_agent import BehaviourTreeAgent, challenge_inputs
from bt_linebot.runner import RunResult, run_episode
from bt_linebot.scenario import load_world_from_string

REPO = Path(__file__).resolve().parents[2]
SEED_TREE = REPO / "trees" / "seed_agent.xml"

OVAL = """
version: 1
name: {name}
track:
  line_width: 0.02
  start: {{x: 0.0, y: 0.0, heading: 0}}
  closed: true
  start_line: {{length: 0.30}}
  path:
    - straight: 1.2
    - arc: {{radius: 0.3, angle: 180}}
    - straight: 1.2
    - arc: {{radius: 0.3, angle: 180}}
{extra}
robot:
  start: {{at: 0.10}}
challenge:
  time_limit: 60
  goal:
{goal}
"""

ONE_LAP = "    - laps: 1\n    - stop_at_start\n"


def run(text: str, seed: int = 1, tree: Path = SEED_TREE) -> RunResult:
    world = load_world_from_string(text, source="inline.yaml")
    agent = BehaviourTreeAgent(tree, challenge_inputs(world))
    return run_episode(world, agent, seed)


def failures(result: RunResult) -> list[str]:
    return [f"{c.name}: {c.actual}" for c in result.criteria if not c.passed]


def test_an_interruption_on_a_straight_is_crossed():
    extra = "  gaps:\n    - {at: 0.5, length: 0.25}\n    - {at: 2.7, length: 0.30}\n"
    result = run(OVAL.format(name="gap", extra=extra, goal=ONE_LAP))
    assert failures(result) == []
    assert result.belief["laps"] == 1


def test_a_crossing_bar_is_not_taken_for_the_start_line():
    extra = "  marks:\n    - {at: 0.6, length: 0.30, angle: 90}\n    - {at: 2.4, length: 0.30, angle: 90}\n"
    goal = "    - laps: 2\n    - stop_at_start\n"
    result = run(OVAL.format(name="cross", extra=extra, goal=goal))
    assert failures(result) == []
    assert result.belief["laps"] == 2


@pytest.mark.parametrize("turn", [90, -90])
def test_sharp_corners_either_way(turn):
    text = f"""
version: 1
name: corners
track:
  line_width: 0.02
  start: {{x: 0.0, y: 0.0, heading: 0}}
  closed: true
  start_line: {{length: 0.30}}
  path:
    - straight: 0.5
    - turn: {turn}
    - straight: 0.8
    - turn: {turn}
    - straight: 1.0
    - turn: {turn}
    - straight: 0.8
    - turn: {turn}
    - straight: 0.5
robot:
  start: {{at: 0.10}}
challenge:
  time_limit: 60
  goal:
{ONE_LAP}"""
    result = run(text)
    assert failures(result) == []


def test_tight_arcs():
    text = f"""
version: 1
name: tight
track:
  line_width: 0.02
  start: {{x: 0.0, y: 0.0, heading: 0}}
  closed: true
  start_line: {{length: 0.30}}
  path:
    - straight: 0.6
    - arc: {{radius: 0.12, angle: 90}}
    - straight: 0.5
    - arc: {{radius: 0.12, angle: 90}}
    - straight: 1.2
    - arc: {{radius: 0.12, angle: 90}}
    - straight: 0.5
    - arc: {{radius: 0.12, angle: 90}}
    - straight: 0.6
robot:
  start: {{at: 0.10}}
challenge:
  time_limit: 60
  goal:
{ONE_LAP}"""
    result = run(text)
    assert failures(result) == []


def test_an_obstacle_on_the_line_is_gone_round_without_touching_it():
    extra = "obstacles:\n  - box: {at: 0.75, offset: 0.0, size: [0.20, 0.20]}\n"
    text = OVAL.format(name="obstacle", extra="", goal=ONE_LAP).replace("robot:", extra + "robot:")
    result = run(text)
    assert failures(result) == []
    assert result.metrics["collisions"] == 0


def test_turn_around_then_lap_back_and_stop():
    goal = "    - laps: 1\n    - turn_around\n    - laps: 1\n    - stop_at_start\n"
    result = run(OVAL.format(name="turn", extra="", goal=goal))
    assert failures(result) == []
    assert result.belief == {**result.belief, "laps": 2, "turned": 1, "done": True}


def test_the_fast_tree_passes_the_same_gap_loop():
    extra = "  gaps:\n    - {at: 0.5, length: 0.25}\n"
    result = run(
        OVAL.format(name="gap", extra=extra, goal=ONE_LAP), tree=REPO / "trees" / "fast_straights.xml"
    )
    assert failures(result) == []


def test_a_robot_placed_farther_from_the_start_line_still_counts_its_laps():
    text = OVAL.format(name="placed", extra="", goal=ONE_LAP).replace("{at: 0.10}", "{at: 0.40}")
    result = run(text)
    assert failures(result) == []


def test_a_goal_that_turns_around_first():
    goal = "    - turn_around\n    - laps: 1\n    - stop_at_start\n"
    result = run(OVAL.format(name="turn first", extra="", goal=goal))
    assert failures(result) == []


TWO_LINES = two_lines_yaml()


def test_an_obstacle_over_two_lines_is_left_on_the_line_it_was_met_on():
    # Clockwise, so going round with the box on its left the robot crosses the other line first
    # (both ways along the box); taking it would send the robot back the way it came.
    result = run(TWO_LINES)
    assert failures(result) == []
    assert not [e for e in result.events if "turned around" in str(e["what"])]
