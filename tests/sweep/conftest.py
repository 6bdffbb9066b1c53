"""Small scenarios for sweep tests: a 3 m oval driven for one lap (about 8 sim seconds)."""

from __future__ import annotations

from pathlib import Path

import pytest

OVAL = """version: 1
name: {name}
seed: 3
track:
  line_width: 0.02
  start: {{x: 0, y: 0, heading: 0}}
  path:
    - straight: 0.6
    - arc: {{radius: 0.3, angle: 180}}
    - straight: 0.6
    - arc: {{radius: 0.3, angle: 180}}
  start_line: {{length: 0.30}}
robot:
  start: {{at: 0.10}}
challenge:
  time_limit: {time_limit}
  goal: [{{laps: 1}}]
"""


def write_oval(directory: Path, name: str = "oval", time_limit: float = 30) -> Path:
    """A one-lap oval scenario file; a time limit under 8 s makes every run fail on time."""
    path = directory / f"{name}.yaml"
    path.write_text(OVAL.format(name=name, time_limit=time_limit), encoding="utf-8")
    return path


@pytest.fixture
def oval(tmp_path: Path) -> Path:
    return write_oval(tmp_path)
