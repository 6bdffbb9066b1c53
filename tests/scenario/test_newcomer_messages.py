"""Messages that teach (issue 14): what a newcomer wrote, and the exact words they get back."""

from __future__ import annotations

from pathlib import Path

import pytest

from bt_linebot.errors import ScenarioError
from bt_linebot.scenario import load_world


def write(path: Path, text: str) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path


def messages(path: Path) -> list[str]:
    """Every diagnostic of loading *path*, formatted, with the directory left out."""
    with pytest.raises(ScenarioError) as caught:
        load_world(path)
    return [d.format().replace(f"{path.parent}/", "") for d in caught.value.diagnostics]


OVAL = """version: 1
track:
  path:
    - straight: 1.0
    - arc: {radius: 0.4, angle: 180}
    - straight: 1.0
    - arc: {radius: 0.4, angle: 180}
"""


# ------------------------------------------------------------------------------- 1. radians
def test_angles_that_look_like_radians_are_named_where_they_are(tmp_path: Path) -> None:
    text = OVAL.replace("angle: 180}\n    - straight", "angle: 3.14}\n    - turn: -1.5708\n    - straight", 1)
    text = text.replace("angle: 180}", "angle: 6.28}")
    got = messages(write(tmp_path / "r.yaml", text))
    assert got[1:] == [
        "r.yaml:5:33: error: track.path[1].arc.angle is 3.14: angles are in degrees, and 3.14 looks like pi "
        "radians; for 180 degrees write `angle: 180`",
        "r.yaml:6:13: error: track.path[2].turn is -1.5708: angles are in degrees, and -1.5708 looks like "
        "-pi/2 radians; for -90 degrees write `turn: -90`",
        "r.yaml:8:33: error: track.path[4].arc.angle is 6.28: angles are in degrees, and 6.28 looks like "
        "2 pi radians; for 360 degrees write `angle: 360`",
    ]
    assert got[0].startswith("r.yaml:3:3: error: the path does not close")


def test_degrees_that_do_not_look_like_radians_get_no_hint(tmp_path: Path) -> None:
    text = OVAL.replace("angle: 180}", "angle: 170}", 1)
    (only,) = messages(write(tmp_path / "d.yaml", text))
    assert "radians" not in only and "the path does not close" in only


# ----------------------------------------------------------------- 2. indentation and tabs
def test_keys_level_with_their_parent_are_told_to_go_under_it(tmp_path: Path) -> None:
    text = "version: 1\ntrack:\n  path:\n    - straight: 1\n    - arc:\n      radius: 0.4\n      angle: 180\n"
    assert messages(write(tmp_path / "i.yaml", text)) == [
        "i.yaml:6:7: error: unknown key `radius` in track.path[1]: `arc:` is empty, and `radius` is a key "
        "of `arc`: indent it under `arc:` (further right than `arc` itself), or write `arc: {radius: ...}`",
        "i.yaml:7:7: error: unknown key `angle` in track.path[1]: `arc:` is empty, and `angle` is a key "
        "of `arc`: indent it under `arc:` (further right than `arc` itself), or write `arc: {angle: ...}`",
    ]


def test_an_obstacle_key_level_with_box_is_told_the_same(tmp_path: Path) -> None:
    text = OVAL + "obstacles:\n  - box:\n    at: 0.5\n    size: [0.2, 0.2]\n"
    got = messages(write(tmp_path / "o.yaml", text))
    assert got[0] == (
        "o.yaml:10:5: error: unknown key `at` in obstacles[0]: `box:` is empty, and `at` is a key of `box`: "
        "indent it under `box:` (further right than `box` itself), or write `box: {at: ...}`"
    )


def test_a_tab_in_the_indentation_says_indent_with_spaces(tmp_path: Path) -> None:
    text = "version: 1\ntrack:\n\tpath: []\n"
    assert messages(write(tmp_path / "t.yaml", text)) == [
        "t.yaml:3:1: error: YAML syntax: while scanning for the next token: found character '\\t' that "
        "cannot start any token; YAML does not allow tabs in indentation: indent with spaces"
    ]


# ------------------------------------------------------------- 4. every error in one round
def test_geometric_errors_of_valid_parts_come_with_the_type_errors(tmp_path: Path) -> None:
    text = """version: 1
track:
  line_width: wide
  closed: false
  path:
    - straight: 1
  gaps: [{at: 5, length: 0.2}, {at: x, length: 0.1}]
obstacles:
  - box: {at: 0.5, size: [a, 1]}
  - circle: {at: 9, radius: 0.1}
robot: {start: {at: 0.1}}
challenge: {time_limit: "2 min"}
"""
    assert messages(write(tmp_path / "two.yaml", text)) == [
        "two.yaml:3:15: error: track.line_width must be a number, not the string 'wide'",
        "two.yaml:7:10: error: gap from s = 5 to 5.2 runs off the path (length 1.000 m)",
        "two.yaml:7:37: error: track.gaps[1].at must be a number, not the string 'x'",
        "two.yaml:9:27: error: obstacles[0].box.size[0] must be a number, not the string 'a'",
        "two.yaml:10:18: error: obstacle at s = 9 is off the path (length 1.000 m)",
        "two.yaml:12:25: error: challenge.time_limit must be a number, not the string '2 min'",
    ]


def test_a_broken_path_leaves_no_geometry_to_check(tmp_path: Path) -> None:
    text = (
        "version: 1\ntrack:\n  closed: false\n  path:\n    - straight: long\n  gaps: [{at: 5, length: 0.2}]\n"
    )
    assert messages(write(tmp_path / "p.yaml", text)) == [
        "p.yaml:5:17: error: track.path[0].straight must be a number, not the string 'long'"
    ]


# --------------------------------------------------------------------------- 8. extends
def test_extends_without_name_is_named_after_its_own_file(tmp_path: Path) -> None:
    write(tmp_path / "base.yaml", OVAL + "name: the-base\n")
    child = write(tmp_path / "my_variant.yaml", "extends: base.yaml\nseed: 4\n")
    assert load_world(child).name == "my_variant"
    named = write(tmp_path / "named.yaml", "extends: base.yaml\nname: mine\n")
    assert load_world(named).name == "mine"


def test_a_box_on_an_inherited_start_is_reported_where_the_box_was_written(tmp_path: Path) -> None:
    write(tmp_path / "base.yaml", OVAL + "robot: {start: {at: 0.3}}\n")
    child = write(
        tmp_path / "child.yaml", "extends: base.yaml\nobstacles:\n  - box: {at: 0.3, size: [0.2, 0.2]}\n"
    )
    assert messages(child) == ["child.yaml:3:5: error: the robot starts inside obstacle 1 (a box)"]


def test_a_box_on_the_default_start_is_reported_at_the_box(tmp_path: Path) -> None:
    path = write(tmp_path / "s.yaml", OVAL + "obstacles:\n  - box: {at: 0.1, size: [0.2, 0.2]}\n")
    assert messages(path) == ["s.yaml:9:5: error: the robot starts inside obstacle 1 (a box)"]


def test_a_start_written_onto_an_inherited_box_is_reported_at_the_start(tmp_path: Path) -> None:
    write(tmp_path / "base.yaml", OVAL + "obstacles:\n  - box: {at: 0.6, size: [0.2, 0.2]}\n")
    child = write(tmp_path / "child.yaml", "extends: base.yaml\nrobot:\n  start: {at: 0.6}\n")
    assert messages(child) == ["child.yaml:3:10: error: the robot starts inside obstacle 1 (a box)"]


# ------------------------------------------------------------------- 12. below a millimetre
@pytest.mark.parametrize(
    ("segment", "column", "name", "value"),
    [
        ("straight: 1e-300", 17, "track.path[0].straight", "1e-300"),
        ("arc: {radius: 1.0e-300, angle: 90}", 21, "track.path[0].arc.radius", "1e-300"),
        ("straight: 0.0009", 17, "track.path[0].straight", "0.0009"),
    ],
)
def test_sizes_below_a_millimetre_are_located_errors(
    tmp_path: Path, segment: str, column: int, name: str, value: str
) -> None:
    text = f"version: 1\ntrack:\n  closed: false\n  path:\n    - {segment}\n    - straight: 1\n"
    assert messages(write(tmp_path / "tiny.yaml", text)) == [
        f"tiny.yaml:5:{column}: error: {name}: {value} m is below 1 mm, less than the robot can resolve; "
        "remove the piece or make it at least 0.001"
    ]


def test_a_millimetre_is_enough(tmp_path: Path) -> None:
    text = "version: 1\ntrack:\n  closed: false\n  path:\n    - straight: 0.001\n    - straight: 1\n"
    assert load_world(write(tmp_path / "mm.yaml", text)).length == pytest.approx(1.001)
