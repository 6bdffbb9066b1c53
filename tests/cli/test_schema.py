"""``bt-linebot schema``: a JSON Schema generated from the validator's own models."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
import yaml

from bt_linebot.cli import main
from bt_linebot.scenario.models import Scenario


def schema(capsys: pytest.CaptureFixture[str]) -> dict[str, Any]:
    assert main(["schema"]) == 0
    return json.loads(capsys.readouterr().out)


def test_the_shipped_schema_file_is_what_the_models_generate_now(capsys: pytest.CaptureFixture[str]) -> None:
    """``schema`` prints a file generated ahead of time; regenerate it when the models change:
    ``python -c "import json; from bt_linebot.scenario.models import json_schema;
    open('bt_linebot/scenario/scenario.schema.json', 'w').write(
    json.dumps(json_schema(), indent=2) + '\\n')"``
    """
    from bt_linebot.scenario.models import json_schema

    assert main(["schema"]) == 0
    assert capsys.readouterr().out == json.dumps(json_schema(), indent=2) + "\n"


def test_schema_is_the_models_schema(capsys: pytest.CaptureFixture[str]) -> None:
    printed = schema(capsys)
    expected = Scenario.model_json_schema()
    assert printed["properties"] == expected["properties"]
    assert printed["$defs"].keys() == expected["$defs"].keys()
    for name, definition in expected["$defs"].items():
        assert printed["$defs"][name].get("properties") == definition.get("properties"), name
    # The one adjustment: `track` and `track.path` are required only in a file without `extends`.
    assert printed["then"] == {"required": ["track"], "properties": {"track": {"required": ["path"]}}}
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
    assert {
        "version",
        "name",
        "description",
        "seed",
        "extends",
        "track",
        "obstacles",
        "robot",
        "agent",
        "challenge",
        "noise",
    } <= top
    defs = printed["$defs"]
    assert {"line_width", "start", "path", "closed", "start_line", "gaps", "marks"} <= set(
        defs["Track"]["properties"]
    )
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


REPO = Path(__file__).resolve().parents[2]
BAD = REPO / "tests" / "scenario" / "bad"


def _validator(capsys: pytest.CaptureFixture[str]) -> Any:
    jsonschema = pytest.importorskip("jsonschema")
    printed = schema(capsys)
    jsonschema.Draft202012Validator.check_schema(printed)
    return jsonschema.Draft202012Validator(printed)


def test_schema_accepts_every_shipped_scenario(capsys: pytest.CaptureFixture[str]) -> None:
    validator = _validator(capsys)
    for path in sorted((REPO / "scenarios").glob("*.yaml")):
        errors = [e.message for e in validator.iter_errors(yaml.safe_load(path.read_text()))]
        assert errors == [], path.name


@pytest.mark.parametrize(
    "name",
    [
        "unknown_key_deep",
        "unknown_key_top",
        "wrong_type_string",
        "negative_length",
        "absurd_size",
        "zero_radius",
        "segment_two_kinds",
        "obstacle_no_shape",
        "obstacle_two_shapes",
        "goal_laps_zero",
        "unknown_goal_mapping",
        "robot_override_typo",
        "noise_negative",
        "noise_bad",
        "unsupported_version",
    ],
)
def test_schema_rejects_what_the_validator_rejects(name: str, capsys: pytest.CaptureFixture[str]) -> None:
    validator = _validator(capsys)
    data = yaml.safe_load((BAD / f"{name}.yaml").read_text())
    assert list(validator.iter_errors(data)), name
