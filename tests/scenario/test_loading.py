"""Loading: defaults, extends (deep merge, relative paths, located errors), extras, several errors at once."""

from __future__ import annotations

from pathlib import Path

import pytest

from bt_linebot.errors import ScenarioError
from bt_linebot.robot.config import DEFAULT_ROBOT, NoiseConfig
from bt_linebot.scenario import load_world, load_world_from_string

LINE = "track: {path: [{straight: 2.0}], closed: false}\n"


def write(path: Path, text: str) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path


def test_defaults() -> None:
    w = load_world_from_string(LINE)
    assert w.line_width == 0.02
    assert w.seed == 0
    assert w.name == "scenario"
    assert w.description == ""
    assert w.challenge.time_limit == 300
    assert [(g.kind, g.count) for g in w.challenge.goal] == [("laps", 1)]
    assert w.tree is None
    assert w.robot == DEFAULT_ROBOT
    assert w.noise == NoiseConfig()
    assert w.start_pose == (0.0, 0.0, 0.0)
    assert w.start_line.area == pytest.approx(0.30 * 0.02)
    assert w.robot_start == pytest.approx((0.10, 0.0, 0.0))


def test_name_defaults_to_the_file_name(tmp_path: Path) -> None:
    assert load_world(write(tmp_path / "my_track.yaml", LINE)).name == "my_track"


def test_closed_defaults_to_true() -> None:
    with pytest.raises(ScenarioError, match="does not close"):
        load_world_from_string("track: {path: [{straight: 2.0}]}")


@pytest.mark.parametrize("text", ["noise: off", "noise: false"])
def test_noise_off(text: str) -> None:
    assert load_world_from_string(LINE + text).noise == NoiseConfig.off()


def test_noise_levels_and_robot_overrides() -> None:
    w = load_world_from_string(
        LINE
        + "noise: {motor: 0.05, line_flip: 0}\nrobot:\n  wheel_base: 0.2\n  ranger_angles: [60, 0, -60]\n"
    )
    assert w.noise == NoiseConfig(motor=0.05, line_flip=0.0)
    assert w.robot.wheel_base == 0.2
    assert w.robot.ranger_angles == (60.0, 0.0, -60.0)
    assert w.robot.wheel_diameter == DEFAULT_ROBOT.wheel_diameter


def test_robot_override_types_are_checked() -> None:
    with pytest.raises(ScenarioError) as caught:
        load_world_from_string(LINE + "robot:\n  encoder_counts: 10.5\n  ranger_angles: [1, 2]\n")
    messages = [d.message for d in caught.value.diagnostics]
    assert any("robot.encoder_counts must be a whole number" in m for m in messages)
    assert any("robot.ranger_angles must have at least 3" in m for m in messages)


def test_several_errors_at_once_in_file_order() -> None:
    text = """track:
  line_width: -1
  path:
    - straight: 1
    - arc: {radius: 0.5, angel: 90}
  closed: maybe
obstacles:
  - {}
"""
    with pytest.raises(ScenarioError) as caught:
        load_world_from_string(text, source="many.yaml")
    found = [(d.line, d.message) for d in caught.value.diagnostics]
    assert [line for line, _ in found] == [2, 5, 6, 8]
    assert "did you mean `angle`" in found[1][1]
    assert all(d.file == "many.yaml" for d in caught.value.diagnostics)
    assert str(caught.value).splitlines()[0].startswith("many.yaml:2:15: error: ")


def test_geometry_errors_are_reported_together() -> None:
    text = """track:
  closed: false
  path: [{straight: 1.0}]
  gaps: [{at: 0.9, length: 0.5}]
  marks: [{at: 3.0}]
obstacles:
  - circle: {center: [40, 0], radius: 0.1}
"""
    with pytest.raises(ScenarioError) as caught:
        load_world_from_string(text)
    assert [d.line for d in caught.value.diagnostics] == [4, 5, 7]


def test_extends_deep_merges_mappings_and_replaces_lists(tmp_path: Path) -> None:
    write(
        tmp_path / "base" / "track.yaml",
        """name: base
description: the base
track:
  line_width: 0.03
  closed: false
  path: [{straight: 2.0}]
  marks: [{at: 1.0}]
challenge:
  time_limit: 50
  goal: [{laps: 3}, stop_at_start]
""",
    )
    child = write(
        tmp_path / "child.yaml",
        """extends: base/track.yaml
name: child
track:
  marks: [{at: 1.5}]
challenge:
  goal: [{laps: 1}]
""",
    )
    w = load_world(child)
    assert w.name == "child"
    assert w.description == "the base"
    assert w.line_width == 0.03
    assert w.length == pytest.approx(2.0)
    assert [c.s for c in w.crosses] == [(1.5,)]
    assert w.challenge.time_limit == 50
    assert [(g.kind, g.count) for g in w.challenge.goal] == [("laps", 1)]


def test_extends_chain_is_relative_to_each_file(tmp_path: Path) -> None:
    write(tmp_path / "a" / "b" / "root.yaml", LINE)
    write(tmp_path / "a" / "mid.yaml", "extends: b/root.yaml\nseed: 7\n")
    top = write(tmp_path / "top.yaml", "extends: a/mid.yaml\nname: top\n")
    w = load_world(top)
    assert (w.name, w.seed, w.length) == ("top", 7, pytest.approx(2.0))


def test_agent_tree_is_relative_to_the_file_that_names_it(tmp_path: Path) -> None:
    write(tmp_path / "trees" / "mine.xml", "<root/>")
    write(tmp_path / "base" / "base.yaml", LINE + "agent: {tree: ../trees/mine.xml}\n")
    child = write(tmp_path / "scenarios" / "child.yaml", "extends: ../base/base.yaml\n")
    assert load_world(child).tree == (tmp_path / "trees" / "mine.xml").resolve()


def test_agent_tree_null_is_none(tmp_path: Path) -> None:
    assert load_world_from_string(LINE + "agent: {tree: null}").tree is None


def test_string_with_base_dir_resolves_extends(tmp_path: Path) -> None:
    write(tmp_path / "base.yaml", LINE)
    w = load_world_from_string("extends: base.yaml\nseed: 3\n", source="inline", base_dir=tmp_path)
    assert w.seed == 3


def test_error_in_base_is_located_in_the_base(tmp_path: Path) -> None:
    write(tmp_path / "base.yaml", "track:\n  closed: false\n  path:\n    - straight: -1\n")
    child = write(tmp_path / "child.yaml", "extends: base.yaml\nseed: 1\n")
    with pytest.raises(ScenarioError) as caught:
        load_world(child)
    (d,) = caught.value.diagnostics
    assert Path(d.file) == tmp_path / "base.yaml"
    assert (d.line, d.column) == (4, 17)


def test_override_replaces_the_located_value(tmp_path: Path) -> None:
    # The base's bad value is replaced by the child, so nothing is wrong any more.
    write(tmp_path / "base.yaml", "track:\n  closed: false\n  line_width: -1\n  path: [{straight: 1}]\n")
    child = write(tmp_path / "child.yaml", "extends: base.yaml\ntrack: {line_width: 0.03}\n")
    assert load_world(child).line_width == 0.03


def test_extends_cycle_and_self(tmp_path: Path) -> None:
    me = write(tmp_path / "me.yaml", "extends: me.yaml\n")
    with pytest.raises(ScenarioError, match="cycle: me.yaml -> me.yaml"):
        load_world(me)


def test_missing_file_and_directory(tmp_path: Path) -> None:
    with pytest.raises(ScenarioError, match="no such file"):
        load_world(tmp_path / "nope.yaml")
    with pytest.raises(ScenarioError, match="is a directory"):
        load_world(tmp_path)


def test_scenario_error_carries_diagnostics_for_callers() -> None:
    with pytest.raises(ScenarioError) as caught:
        load_world_from_string("track: {path: []}", source="s.yaml")
    d = caught.value.diagnostics[0]
    assert d.to_dict() == {"file": "s.yaml", "line": 1, "column": 9, "message": d.message}
    assert "at least 1 item" in d.message


def test_the_example_in_the_docs_is_valid() -> None:
    docs = (Path(__file__).resolve().parents[2] / "docs" / "scenarios.md").read_text(encoding="utf-8")
    example = docs.split("```yaml\n", 1)[1].split("```", 1)[0]
    w = load_world_from_string(
        example, source="docs.yaml", base_dir=Path(__file__).resolve().parents[2] / "scenarios"
    )
    assert w.name == "stadium"
    assert w.length == pytest.approx(4.913, abs=5e-4)
    assert (len(w.crosses), len(w.gaps), len(w.obstacles)) == (1, 1, 2)


def test_a_path_too_detailed_to_discretise_is_refused() -> None:
    arcs = "\n".join("    - arc: {radius: 99, angle: 360}" for _ in range(300))
    with pytest.raises(ScenarioError) as caught:
        load_world_from_string(f"track:\n  closed: false\n  path:\n{arcs}\n")
    (d,) = caught.value.diagnostics
    assert "too many or too large arcs" in d.message
    assert d.line > 4


def test_agent_tree_naming_a_device_is_not_reported_as_missing() -> None:
    text = "version: 1\ntrack: {path: [{straight: 1}], closed: false}\nagent: {tree: /dev/null}\n"
    with pytest.raises(ScenarioError) as caught:
        load_world_from_string(text, source="s.yaml")
    (diagnostic,) = caught.value.diagnostics
    assert (diagnostic.line, diagnostic.column) == (3, 15)
    assert "is not a regular file" in diagnostic.message
