"""The `faults:` key: compiled records, labels, the JSON Schema, and `extends`."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from bt_linebot.errors import ScenarioError
from bt_linebot.scenario import load_world, load_world_from_string
from bt_linebot.scenario.faults import Fault, parse_fault
from bt_linebot.scenario.models import json_schema

REPO = Path(__file__).resolve().parents[2]
TRACK = "track:\n  closed: false\n  path: [{straight: 2.0}]\n"


def test_every_device_compiles_to_a_fault_record_in_file_order() -> None:
    world = load_world_from_string(
        TRACK
        + """faults:
  - line_sensor: {index: 4, stuck: 0}
  - {from: 20, until: 40, ranger: {index: 1, stuck: min}}
  - ranger: {index: 0, dropout: 0.1}
  - motor: {side: left, gain: 0.8}
  - motor: {side: right, deadband: 15}
  - wheel: {side: right, slip: 0.05}
  - encoder: {side: left, dead: true}
  - encoder: {side: right, missed: 0.01}
  - line_sensor: {index: 0, flip_rate: 0.05}
"""
    )
    assert [f.label for f in world.faults] == [
        "line_sensor[4] stuck 0",
        "ranger[1] stuck min",
        "ranger[0] dropout 0.1",
        "motor left gain 0.8",
        "motor right deadband 15",
        "wheel right slip 0.05",
        "encoder left dead",
        "encoder right missed 0.01",
        "line_sensor[0] flip_rate 0.05",
    ]
    assert world.faults[1] == Fault("ranger", 1, "stuck", "min", 20.0, 40.0)
    assert world.faults[0].end == math.inf and world.faults[0].active(1e6)
    assert not world.faults[1].active(40.0) and world.faults[1].active(20.0)


def test_a_scenario_without_faults_has_none() -> None:
    assert load_world_from_string(TRACK).faults == ()


def test_extends_the_same_track_with_a_dead_sensor(tmp_path: Path) -> None:
    mine = tmp_path / "broken.yaml"
    mine.write_text(
        f"version: 1\nextends: {REPO / 'scenarios' / 'challenge3.yaml'}\nfaults:\n  - line_sensor: "
        "{index: 4, stuck: 0}\n"
    )
    world = load_world(mine)
    assert world.challenge == load_world(REPO / "scenarios" / "challenge3.yaml").challenge
    assert [f.label for f in world.faults] == ["line_sensor[4] stuck 0"]


def test_the_json_schema_describes_faults() -> None:
    schema = json_schema()
    assert schema["properties"]["faults"]["type"] == "array"
    item = schema["$defs"]["FaultItem"]
    assert {"from", "until", "line_sensor", "ranger", "motor", "wheel", "encoder"} <= set(item["properties"])
    assert item["additionalProperties"] is False
    assert schema["$defs"]["LineSensorFault"]["properties"]["index"]["maximum"] == 4


def test_a_fault_as_a_command_line_item() -> None:
    assert parse_fault("{from: 3, encoder: {side: left, dead: true}}") == Fault(
        "encoder", "left", "dead", True, 3.0
    )
    with pytest.raises(ScenarioError) as caught:
        parse_fault("ranger: {index: 1, stuck: far}")
    (d,) = caught.value.diagnostics
    assert (
        d.format().startswith("--fault:1:")
        and "`stuck` of a ranger must be `max`, `min` or whole cm" in d.message
    )
