"""``bt-linebot schema``: a JSON Schema generated from the validator's own models."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from bt_linebot.cli import main
from bt_linebot.scenario.models import Scenario


def schema(capsys: pytest.CaptureFixture[str]) -> dict:
    assert main(["schema"]) == 0
    return json.loads(capsys.readouterr().out)


def test_schema_is_the_models_schema(capsys: pytest.CaptureFixture[str]) -> None:
    printed = schema(capsys)
    expected = Scenario.model_json_schema()
    assert printed["properties"] == expected["properties"]
    assert printed["$defs"] == expected["$defs"]
    assert printed["$schema"].startswith("https://json-schema.org/")


def test_schema_forbids_unknown_keys_everywhere(capsys: pytest.CaptureFixture[str]) -> None:
    printed = schema(capsys)
    assert printed["additionalProperties"] is False
    for name, definition in printed["$defs"].items():
        if definition.get("type") == "object":
            assert definition.get("additionalProperties") is False, name


def test_schema_names_every_contract_key(capsys: pytest.CaptureFixture[str]) -> None:
    printed = schema(capsys)
    top = set(printed["properties"])
    assert {"version", "name", "description", "seed", "extends", "track", "obstacles", "robot", "agent",
            "challenge", "noise"} <= top
    defs = printed["$defs"]
    assert {"line_width", "start", "path", "closed", "start_line", "gaps", "marks"} <= set(defs["Track"]["properties"])
    assert {"straight", "arc", "turn"} == set(defs["Segment"]["properties"])
    assert {"box", "circle", "polygon"} == set(defs["ObstacleItem"]["properties"])
    assert {"time_limit", "goal"} <= set(defs["Challenge"]["properties"])
    assert "wheel_base" in defs["Robot"]["properties"]
    radius = defs["Arc"]["properties"]["radius"]
    assert radius["exclusiveMinimum"] == 0 and radius["maximum"] == 100


def test_schema_to_file(tmp_path: Path) -> None:
    target = tmp_path / "scenario.schema.json"
    assert main(["schema", "-o", str(target)]) == 0
    assert json.loads(target.read_text())["title"] == "bt-linebot scenario"
