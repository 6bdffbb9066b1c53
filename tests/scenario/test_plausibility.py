"""Warnings for valid but implausible scenarios (issue 14, point 6): located, the exit status unchanged."""

from __future__ import annotations

from pathlib import Path

import pytest

from bt_linebot.cli import main
from bt_linebot.scenario import load_world

OVAL = """version: 1
track:
  path:
    - straight: 1.0
    - arc: {radius: RADIUS, angle: 180}
    - straight: 1.0
    - arc: {radius: RADIUS, angle: 180}
"""


def write(tmp_path: Path, text: str, radius: float = 0.4) -> Path:
    path = tmp_path / "w.yaml"
    path.write_text(text.replace("RADIUS", str(radius)), encoding="utf-8")
    return path


def warnings_of(path: Path) -> list[str]:
    return [d.format().replace(f"{path.parent}/", "") for d in load_world(path).warnings]


def test_a_robot_length_in_centimetres_is_a_warning(tmp_path: Path) -> None:
    path = write(tmp_path, OVAL + "robot:\n  wheel_base: 16.5\n  speed_at_100: 63.3\n")
    assert warnings_of(path) == [
        "w.yaml:9:15: warning: robot.wheel_base is 16.5 m, 100 times the Micro-Rato's 0.165 m; lengths "
        "are in metres: for 16.5 cm write 0.165",
        "w.yaml:10:17: warning: robot.speed_at_100 is 63.3 m/s, 100 times the Micro-Rato's 0.633 m/s; the "
        "robot can hardly work with it; is the unit right?",
    ]


def test_a_time_limit_below_the_ideal_time_is_a_warning(tmp_path: Path) -> None:
    path = write(tmp_path, OVAL + "challenge: {time_limit: 5, goal: [{laps: 2}]}\n")
    assert warnings_of(path) == [
        "w.yaml:8:25: warning: challenge.time_limit is 5 s, less than the ideal time of 14.3 s (2 laps of "
        "the 4.51 m path at full speed, 0.633 m/s): no robot can finish in time"
    ]


def test_an_obstacle_on_an_arc_too_tight_to_go_round_is_a_warning(tmp_path: Path) -> None:
    text = OVAL + "obstacles:\n  - box: {at: 1.3, size: [0.1, 0.1]}\n"
    assert warnings_of(write(tmp_path, text, radius=0.2)) == [
        "w.yaml:9:5: warning: obstacle 1 is on an arc of radius 0.20 m (track.path[1]), tighter than the "
        "0.27 m the robot needs to go round it (17 cm from the wall, a 10 cm body): the challenge is "
        "likely infeasible"
    ]
    assert warnings_of(write(tmp_path, text, radius=0.3)) == []  # the seed agent goes round at 0.3 m


def test_radians_on_an_open_path_are_a_warning(tmp_path: Path) -> None:
    path = tmp_path / "open.yaml"
    path.write_text(
        "version: 1\ntrack:\n  closed: false\n  path:\n    - straight: 1\n    - turn: 1.57\n"
        "    - straight: 1\n",
        encoding="utf-8",
    )
    assert warnings_of(path) == [
        "open.yaml:6:13: warning: track.path[1].turn is 1.57: angles are in degrees, and 1.57 looks like "
        "pi/2 radians; for 90 degrees write `turn: 90`"
    ]


def test_the_shipped_challenges_have_no_warnings() -> None:
    for path in sorted((Path(__file__).resolve().parents[2] / "scenarios").glob("*.yaml")):
        assert load_world(path).warnings == (), path.name


def test_check_prints_warnings_and_still_exits_0(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = write(tmp_path, OVAL + "robot:\n  wheel_base: 16.5\n")
    assert main(["check", str(path), "--json"]) == 0
    captured = capsys.readouterr()
    assert captured.err.startswith(f"{path}:9:15: warning: robot.wheel_base is 16.5 m")
    assert '"severity": "warning"' in captured.out
