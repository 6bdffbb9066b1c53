"""Whole runs with a broken robot: the trees notice the fault, believe what the referee states, and pass."""

from __future__ import annotations

from pathlib import Path

import pytest
from drivers import oval_yaml

from bt_linebot.cli.run import make_agent
from bt_linebot.runner import run_episode
from bt_linebot.scenario import load_world_from_string
from bt_linebot.scenario.faults import parse_fault, with_faults

REPO = Path(__file__).resolve().parents[2]
NOISY = "{motor: 0.02, slip: 0.01, line_flip: 0.002, range_sigma: 0.005}"


def run_with(fault: str, tree: str = "seed_agent.xml", seed: int = 1):
    world = load_world_from_string(
        oval_yaml(noise=NOISY, goal="[{laps: 2}, stop_at_start]", time_limit=80.0), source="oval.yaml"
    )
    world = with_faults(world, [parse_fault(fault)])
    return run_episode(world, make_agent(world, REPO / "trees" / tree), seed)


@pytest.mark.parametrize("tree", ["seed_agent.xml", "fast_straights.xml"])
@pytest.mark.parametrize(
    ("fault", "believed"),
    [
        ("line_sensor: {index: 4, stuck: 0}", "line_sensor[4] stuck 0"),  # the start line never a full bar
        ("line_sensor: {index: 0, stuck: 1}", "line_sensor[0] stuck 1"),
        ("line_sensor: {index: 2, stuck: 0}", "line_sensor[2] stuck 0"),
        ("encoder: {side: left, dead: true}", "encoder left dead"),
    ],
)
def test_the_tree_degrades_instead_of_dying(fault: str, believed: str, tree: str) -> None:
    result = run_with(fault, tree)
    failed = [c.name for c in result.criteria if not c.passed]
    assert result.passed, failed
    assert result.belief["faults"] == [believed]
    assert result.to_dict()["faults"][0]["label"] == believed  # the referee's view, the same words
