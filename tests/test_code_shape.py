"""The shape of the code: one concept per module (at most 400 lines), and the import paths that splitting
a module must keep (other code, the docs and users import these names from where they always were)."""

from __future__ import annotations

import importlib
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "bt_linebot"
MAX_MODULE_LINES = 400


def test_no_module_is_over_400_lines() -> None:
    sizes = {
        path.relative_to(PACKAGE.parent).as_posix(): len(path.read_text(encoding="utf-8").splitlines())
        for path in sorted(PACKAGE.rglob("*.py"))
    }
    assert len(sizes) > 100
    assert {name: n for name, n in sizes.items() if n > MAX_MODULE_LINES} == {}


# What the scenario language's modules define, as importable from bt_linebot.scenario.models.
SCENARIO_PARTS = {
    "bt_linebot.scenario.strict": ["Strict"],
    "bt_linebot.scenario.quantities": [
        "MAX_COORD",
        "MAX_ITEMS",
        "MAX_LENGTH",
        "MIN_LENGTH",
        "Coord",
        "Degrees",
        "Distance",
        "Length",
        "Offset",
        "Point",
        "Size",
        "fail",
    ],
    "bt_linebot.scenario.track_model": ["Arc", "Gap", "Mark", "Segment", "StartLine", "StartPose", "Track"],
    "bt_linebot.scenario.obstacle_model": ["Box", "Circle", "ObstacleItem", "Polygon"],
    "bt_linebot.scenario.robot_model": ["Agent", "Noise", "NoiseSetting", "Robot", "RobotBase", "RobotStart"],
    "bt_linebot.scenario.challenge_model": ["GOAL_WORDS", "Challenge", "GoalItem", "LapsStep"],
}

# What bt_linebot.cli.run offered before its steps moved to run_options and run_outputs.
RUN_STEPS = {
    "bt_linebot.cli.run": [
        "DEFAULT_TREE",
        "PROGRESS_AFTER",
        "REPORT_WIDTH",
        "execute",
        "make_agent",
        "progress_reporter",
        "register",
        "report",
        "resolve_tree",
        "run",
        "warn",
        "warn_tree",
    ],
    "bt_linebot.cli.run_options": ["parse_gif_width", "parse_seed", "seed_limit"],
    "bt_linebot.cli.run_outputs": [
        "attach_replay",
        "attach_snapshots",
        "check_outputs",
        "check_picture_outputs",
        "check_snapshot_dir",
        "draw_pictures",
        "guard_outputs",
        "make_snapshot_dir",
        "note",
    ],
}


@pytest.mark.parametrize(
    ("facade", "parts"), [("bt_linebot.scenario.models", SCENARIO_PARTS), ("bt_linebot.cli.run", RUN_STEPS)]
)
def test_a_split_module_still_offers_every_name_of_its_parts(facade: str, parts: dict) -> None:
    front = importlib.import_module(facade)
    for module_name, names in parts.items():
        module = importlib.import_module(module_name)
        for name in names:
            assert getattr(front, name) is getattr(module, name), f"{facade}.{name} is not {module_name}'s"
            assert name in front.__all__, f"{facade}.__all__ lacks {name}"
    assert "Scenario" in importlib.import_module("bt_linebot.scenario.models").__all__
