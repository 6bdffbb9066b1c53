"""A short oval for tuning tests: one lap of about 3 m (a trial of one seed takes a second or two)."""

from __future__ import annotations

from pathlib import Path

import pytest

OVAL = """version: 1
name: short oval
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

REPO = Path(__file__).resolve().parents[2]
SEED_TREE = REPO / "trees" / "seed_agent.xml"


def write_oval(directory: Path, time_limit: float = 30) -> Path:
    """The oval; a time limit under its lap time makes every run fail."""
    path = directory / "oval.yaml"
    path.write_text(OVAL.format(time_limit=time_limit), encoding="utf-8")
    return path


@pytest.fixture
def oval(tmp_path: Path) -> Path:
    return write_oval(tmp_path)
